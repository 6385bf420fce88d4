//! Accuracy, order, dense output and failures of RK4, DOPRI5 and DOP853 (the
//! Verner pairs join the failure tests; their own tests are in verner.rs).

use cyclik_ode::{Integrator, Method, NoObserver, Observer, OdeError, Options, Sampler, StepView};

fn solve(
    method: Method,
    f: &mut dyn FnMut(f64, &[f64], &mut [f64]),
    y0: &[f64],
    t1: f64,
    tol: f64,
) -> (Vec<f64>, cyclik_ode::Stats) {
    let mut y = y0.to_vec();
    let mut int = Integrator::new(method, y.len());
    let stats = int
        .integrate(f, 0.0, &mut y, t1, &Options::tol(tol), &mut NoObserver)
        .unwrap();
    (y, stats)
}

fn oscillator(_t: f64, y: &[f64], dy: &mut [f64]) {
    dy[0] = y[1];
    dy[1] = -y[0];
}

#[test]
fn exponential_decay_all_methods() {
    let exact = (-2.0f64).exp();
    for (m, bound) in [
        (Method::Rk4 { steps: 200 }, 1e-9),
        (Method::Dopri5, 1e-8),
        (Method::Dop853, 1e-9),
    ] {
        let (y, _) = solve(m, &mut |_t, y, dy| dy[0] = -y[0], &[1.0], 2.0, 1e-10);
        assert!((y[0] - exact).abs() < bound, "{m:?}: {}", y[0] - exact);
    }
}

#[test]
fn harmonic_oscillator_all_methods() {
    let t1 = 10.0;
    for (m, bound) in [
        (Method::Rk4 { steps: 2000 }, 1e-9),
        (Method::Dopri5, 1e-7),
        (Method::Dop853, 1e-8),
    ] {
        let (y, _) = solve(m, &mut oscillator, &[1.0, 0.0], t1, 1e-10);
        assert!(
            (y[0] - t1.cos()).abs() < bound && (y[1] + t1.sin()).abs() < bound,
            "{m:?}"
        );
    }
}

#[test]
fn rk4_is_fourth_order() {
    let err = |steps| {
        let (y, _) = solve(
            Method::Rk4 { steps },
            &mut oscillator,
            &[1.0, 0.0],
            5.0,
            0.0,
        );
        (y[0] - 5.0f64.cos()).abs()
    };
    for steps in [50, 100, 200] {
        let ratio = err(steps) / err(2 * steps);
        assert!(
            (ratio - 16.0).abs() < 1.0,
            "halving from {steps} steps: ratio {ratio}"
        );
    }
}

#[test]
fn adaptive_global_error_follows_the_tolerance() {
    for m in [Method::Dopri5, Method::Dop853] {
        let mut prev = f64::INFINITY;
        for tol in [1e-6, 1e-8, 1e-10, 1e-12] {
            let (y, _) = solve(m, &mut oscillator, &[1.0, 0.0], 10.0, tol);
            let e = ((y[0] - 10f64.cos()).powi(2) + (y[1] + 10f64.sin()).powi(2)).sqrt();
            // within a modest multiple of the tolerance over ~1.6 periods ...
            assert!(e < 50.0 * tol, "{m:?} tol {tol}: error {e}");
            // ... and falling with it
            assert!(
                e < prev,
                "{m:?} tol {tol}: error {e} did not fall from {prev}"
            );
            prev = e;
        }
    }
}

const ARENSTORF_MU: f64 = 0.012277471;
const ARENSTORF_T: f64 = 17.0652165601579625588917206249;
const ARENSTORF_Y0: [f64; 4] = [0.994, 0.0, 0.0, -2.00158510637908252240537862224];

fn arenstorf(_t: f64, y: &[f64], dy: &mut [f64]) {
    let mu = ARENSTORF_MU;
    let mp = 1.0 - mu;
    let d1 = ((y[0] + mu).powi(2) + y[1].powi(2)).powf(1.5);
    let d2 = ((y[0] - mp).powi(2) + y[1].powi(2)).powf(1.5);
    dy[0] = y[2];
    dy[1] = y[3];
    dy[2] = y[0] + 2.0 * y[3] - mp * (y[0] + mu) / d1 - mu * (y[0] - mp) / d2;
    dy[3] = y[1] - 2.0 * y[2] - mp * y[1] / d1 - mu * y[1] / d2;
}

fn arenstorf_return(m: Method) -> (f64, cyclik_ode::Stats) {
    let (y, stats) = solve(m, &mut arenstorf, &ARENSTORF_Y0, ARENSTORF_T, 1e-10);
    let e = (0..4)
        .map(|i| (y[i] - ARENSTORF_Y0[i]).powi(2))
        .sum::<f64>()
        .sqrt();
    (e, stats)
}

#[test]
fn arenstorf_orbit_closes_dop853() {
    // Hairer's DOP853 step control (factors in [1/3, 6]). Measured: 8.9e-7 off,
    // 176 accepted and 61 rejected steps, 2846 evaluations (scipy's factors
    // [0.2, 10] give 1.3e-6, as scipy itself does).
    let (e, stats) = arenstorf_return(Method::Dop853);
    assert!(e < 1e-6, "DOP853 returns {e} off");
    assert!(
        stats.accepted < 400 && stats.evaluations < 5000,
        "{stats:?}"
    );
}

#[test]
fn arenstorf_orbit_closes_dopri5() {
    // Stated bound 1e-5 (a 5th-order pair at 1e-10 around a near-collision).
    // Measured: 3.49e-6 off, 794 accepted and 1 rejected step, 4772 evaluations;
    // scipy's RK45 at the same tolerance gives the same 3.49e-6.
    let (e, stats) = arenstorf_return(Method::Dopri5);
    assert!(e < 1e-5, "DOPRI5 returns {e} off");
    assert!(stats.accepted < 3000, "{stats:?}");
}

#[test]
fn dense_output_matches_the_exact_solution() {
    for (m, bound) in [(Method::Dopri5, 1e-7), (Method::Dop853, 1e-7)] {
        let times: Vec<f64> = (0..=100).map(|k| 0.1 * k as f64).collect();
        let mut sampler = Sampler::new(times.clone());
        let mut y = vec![1.0, 0.0];
        let mut int = Integrator::new(m, 2);
        // tol 1e-8: steps are long, so most samples fall inside steps; the dense
        // error must stay within the global error scale, 10·tol
        int.integrate(
            &mut oscillator,
            0.0,
            &mut y,
            10.0,
            &Options::tol(1e-8),
            &mut sampler,
        )
        .unwrap();
        assert_eq!(sampler.values.len(), times.len());
        let worst = times
            .iter()
            .zip(&sampler.values)
            .map(|(t, v)| (v[0] - t.cos()).abs().max((v[1] + t.sin()).abs()))
            .fold(0.0, f64::max);
        assert!(worst < bound, "{m:?}: worst dense error {worst}");
    }
}

#[test]
fn dense_output_order_follows_the_method() {
    // One fixed step of length h, interpolated at its middle: the error of a
    // p-th order interpolant falls about 2^(p+1)-fold per halving of h.
    struct Mid(f64, f64);
    impl Observer for Mid {
        fn wants_dense(&self) -> bool {
            true
        }
        fn step(&mut self, s: &StepView<'_>) {
            let mut v = [0.0; 2];
            let t = 0.5 * (s.t_old + s.t);
            s.interpolate(t, &mut v);
            self.0 = (v[0] - t.cos()).abs();
            self.1 = t;
        }
    }
    for (m, order) in [(Method::Dopri5, 4), (Method::Dop853, 7)] {
        let mut errs = vec![];
        for h in [0.4, 0.2] {
            let mut o = Mid(0.0, 0.0);
            let mut y = vec![1.0, 0.0];
            let mut opts = Options::tol(1.0);
            opts.first_step = Some(h);
            let mut int = Integrator::new(m, 2);
            int.integrate(&mut oscillator, 0.0, &mut y, h, &opts, &mut o)
                .unwrap();
            errs.push(o.0);
        }
        let ratio = errs[0] / errs[1];
        let want = 2f64.powi(order + 1);
        assert!(
            ratio > want / 3.0,
            "{m:?}: ratio {ratio}, want about {want}"
        );
    }
}

#[test]
fn agrees_with_the_differential_equations_crate() {
    use differential_equations::prelude::*;
    struct Logistic;
    impl ODE for Logistic {
        fn diff(&self, t: f64, y: &f64, dydt: &mut f64) {
            *dydt = (1.0 + t.sin()) * *y * (1.0 - *y);
        }
    }
    let theirs = IVP::ode(&Logistic, 0.0, 10.0, 0.1)
        .method(ExplicitRungeKutta::dop853().rtol(1e-12).atol(1e-12))
        .solve()
        .unwrap();
    let theirs = *theirs.y.last().unwrap();
    for m in [Method::Dopri5, Method::Dop853] {
        let (y, _) = solve(
            m,
            &mut |t, y, dy| dy[0] = (1.0 + t.sin()) * y[0] * (1.0 - y[0]),
            &[0.1],
            10.0,
            1e-12,
        );
        assert!((y[0] - theirs).abs() < 1e-10, "{m:?}: {} vs {theirs}", y[0]);
    }
}

#[test]
fn step_budget_is_an_error_with_the_time_reached() {
    let mut y = vec![1.0, 0.0];
    let mut opts = Options::tol(1e-12);
    opts.max_steps = 10;
    let r = Integrator::new(Method::Dop853, 2).integrate(
        &mut oscillator,
        0.0,
        &mut y,
        100.0,
        &opts,
        &mut NoObserver,
    );
    match r {
        Err(OdeError::StepBudget { t, max_steps: 10 }) => assert!(t > 0.0 && t < 100.0),
        other => panic!("{other:?}"),
    }
}

#[test]
fn blow_up_is_an_error_not_a_nan() {
    // y' = y², y(0) = 1 blows up at t = 1.
    for m in [Method::Dopri5, Method::Dop853, Method::Vern7, Method::Vern9] {
        let mut y = vec![1.0];
        let r = Integrator::new(m, 1).integrate(
            &mut |_t: f64, y: &[f64], dy: &mut [f64]| dy[0] = y[0] * y[0],
            0.0,
            &mut y,
            2.0,
            &Options::tol(1e-10),
            &mut NoObserver,
        );
        match r {
            Err(
                OdeError::StepSizeUnderflow { t, .. }
                | OdeError::NonFinite { t }
                | OdeError::StepBudget { t, .. },
            ) => {
                assert!((t - 1.0).abs() < 1e-2, "{m:?} stopped at {t}")
            }
            other => panic!("{m:?}: {other:?}"),
        }
        assert!(y[0].is_finite());
    }
}

#[test]
fn nan_derivative_is_an_error() {
    for m in [Method::Rk4 { steps: 10 }, Method::Dopri5, Method::Dop853] {
        let mut y = vec![1.0];
        let r = Integrator::new(m, 1).integrate(
            &mut |t: f64, _y: &[f64], dy: &mut [f64]| dy[0] = if t > 0.5 { f64::NAN } else { 1.0 },
            0.0,
            &mut y,
            1.0,
            &Options::tol(1e-8),
            &mut NoObserver,
        );
        match r {
            Err(OdeError::NonFinite { t }) => assert!((0.4..=0.6).contains(&t), "{m:?}: {t}"),
            other => panic!("{m:?}: {other:?}"),
        }
    }
}

#[test]
fn bad_options_and_problems_are_refused() {
    let mut y = vec![1.0, 0.0];
    let mut opts = Options::tol(1e-8);
    opts.rtol = -1.0;
    for m in [Method::Dopri5, Method::Vern7, Method::Vern9] {
        assert!(matches!(
            Integrator::new(m, 2).integrate(
                &mut oscillator,
                0.0,
                &mut y,
                1.0,
                &opts,
                &mut NoObserver
            ),
            Err(OdeError::BadOption { what: "rtol", .. })
        ));
    }
    let mut int = Integrator::new(Method::Dop853, 2);
    assert!(matches!(
        int.integrate(&mut oscillator, 0.0, &mut y, 1.0, &opts, &mut NoObserver),
        Err(OdeError::BadOption { what: "rtol", .. })
    ));
    let opts = Options::tol(f64::NAN);
    assert!(matches!(
        int.integrate(&mut oscillator, 0.0, &mut y, 1.0, &opts, &mut NoObserver),
        Err(OdeError::BadOption { .. })
    ));
    let opts = Options::tol(1e-8);
    assert!(matches!(
        int.integrate(&mut oscillator, 1.0, &mut y, 0.0, &opts, &mut NoObserver),
        Err(OdeError::BadProblem { .. })
    ));
    let mut short = vec![1.0];
    assert!(matches!(
        int.integrate(
            &mut oscillator,
            0.0,
            &mut short,
            1.0,
            &opts,
            &mut NoObserver
        ),
        Err(OdeError::BadProblem { .. })
    ));
    let mut nan = vec![f64::NAN, 0.0];
    assert!(matches!(
        int.integrate(&mut oscillator, 0.0, &mut nan, 1.0, &opts, &mut NoObserver),
        Err(OdeError::NonFinite { t: 0.0 })
    ));
    assert!(matches!(
        Integrator::new(Method::Rk4 { steps: 0 }, 2).integrate(
            &mut oscillator,
            0.0,
            &mut y,
            1.0,
            &opts,
            &mut NoObserver
        ),
        Err(OdeError::BadOption { .. })
    ));
}

#[test]
fn statistics_add_up() {
    let (_, s) = solve(Method::Dop853, &mut oscillator, &[1.0, 0.0], 10.0, 1e-10);
    // 12 evaluations per attempted step, plus the initial f and Hairer's probe
    assert_eq!(s.evaluations, 12 * (s.accepted + s.rejected) + 2);
    let (_, s) = solve(Method::Dopri5, &mut oscillator, &[1.0, 0.0], 10.0, 1e-10);
    assert_eq!(s.evaluations, 6 * (s.accepted + s.rejected) + 2);
}
