//! A system that names its state's length runs the driver compiled for that
//! length: the same bits, the same counts, as the one sized at run time.

use cyclik_ode::{Integrator, Method, Observer, OfLength, Options, Sampler, StepView};

/// A nonlinear 7-component system (coupled pendulums with a damped tail).
fn pendulums(t: f64, y: &[f64], dy: &mut [f64]) {
    for i in 0..3 {
        dy[i] = y[3 + i];
        let left = if i > 0 { y[i - 1] } else { 0.0 };
        let right = if i < 2 { y[i + 1] } else { 0.0 };
        dy[3 + i] = -y[i].sin() + 0.3 * (left + right - 2.0 * y[i]) + 0.1 * (2.0 * t).cos();
    }
    dy[6] = -0.5 * y[6] + y[3] * y[3];
}

/// Counts the accepted steps and records the last state it saw.
#[derive(Default)]
struct Last {
    steps: usize,
    y: Vec<f64>,
}

impl Observer for Last {
    fn step(&mut self, s: &StepView<'_>) {
        self.steps += 1;
        self.y = s.y.to_vec();
    }
}

/// The pendulums from `y0` over [0, 3] with `method`, once as a plain closure
/// (the run-time length) and once as `OfLength::<7, _>`, each watched by its
/// own observer: the two end states and the two solves' statistics.
fn both<O: Observer>(
    method: Method,
    tol: f64,
    obs: (&mut O, &mut O),
) -> ([f64; 7], [f64; 7], cyclik_ode::Stats, cyclik_ode::Stats) {
    let y0 = [0.3, -0.2, 0.5, 0.0, 0.1, -0.4, 0.0];
    let opts = Options::tol(tol);
    let (mut a, mut b) = (y0, y0);
    let sa = Integrator::new(method, 7)
        .integrate(&mut pendulums, 0.0, &mut a, 3.0, &opts, obs.0)
        .unwrap();
    let sb = Integrator::new(method, 7)
        .integrate(
            &mut OfLength::<7, _>(pendulums),
            0.0,
            &mut b,
            3.0,
            &opts,
            obs.1,
        )
        .unwrap();
    (a, b, sa, sb)
}

#[test]
fn a_named_length_gives_the_same_bits_as_the_run_time_length() {
    for method in [
        Method::Rk4 { steps: 50 },
        Method::Dopri5,
        Method::Dop853,
        Method::Vern7,
        Method::Vern9,
    ] {
        let (mut oa, mut ob) = (Last::default(), Last::default());
        let (a, b, sa, sb) = both(method, 1e-11, (&mut oa, &mut ob));
        assert_eq!(a, b, "{method:?}: the end states differ");
        assert_eq!(sa, sb, "{method:?}: the statistics differ");
        assert_eq!(
            (oa.steps, &oa.y),
            (ob.steps, &ob.y),
            "{method:?}: the observers differ"
        );
        assert!(oa.steps > 0 && a.iter().all(|v| v.is_finite()));
    }
}

#[test]
fn a_named_length_samples_the_dense_output_as_the_run_time_length_does() {
    let times: Vec<f64> = (1..30).map(|i| 0.1 * i as f64).collect();
    for method in [Method::Dopri5, Method::Dop853, Method::Vern9] {
        let mut sa = Sampler::new(times.clone());
        let mut sb = Sampler::new(times.clone());
        both(method, 1e-10, (&mut sa, &mut sb));
        assert_eq!(sa.values, sb.values, "{method:?}: the samples differ");
        assert_eq!(sa.values.len(), times.len());
    }
}
