//! Verner pairs: stops, failures, evaluation counts and reuse (the numbers are in verner.rs).
//! convergence order, orbits, dense output, agreement with the
//! `differential-equations` crate, and failures.

use cyclik_ode::{Flow, Integrator, Method, NoObserver, OdeError, Options, Sampler, Stats, System};

const VERNER: [Method; 2] = [Method::Vern7, Method::Vern9];

fn solve(
    method: Method,
    f: &mut dyn FnMut(f64, &[f64], &mut [f64]),
    y0: &[f64],
    t1: f64,
    opts: &Options,
) -> (Vec<f64>, Stats) {
    let mut y = y0.to_vec();
    let mut int = Integrator::new(method, y.len());
    let stats = int
        .integrate(f, 0.0, &mut y, t1, opts, &mut NoObserver)
        .unwrap();
    (y, stats)
}

#[derive(Debug, PartialEq)]
struct Wall(f64);

/// y' = 1 until y reaches 0.5, where the right-hand side refuses.
struct Walled {
    stopped_at: Option<f64>,
}

impl System for Walled {
    type Stop = Wall;
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Flow<Wall> {
        if y[0] > 0.5 {
            self.stopped_at = Some(t);
            return Flow::Stop(Wall(y[0]));
        }
        dy[0] = 1.0;
        Flow::Continue
    }
}

fn kepler(_t: f64, y: &[f64], dy: &mut [f64]) {
    let r3 = (y[0] * y[0] + y[1] * y[1]).powf(1.5);
    dy[0] = y[2];
    dy[1] = y[3];
    dy[2] = -y[0] / r3;
    dy[3] = -y[1] / r3;
}

fn kepler_start(e: f64) -> [f64; 4] {
    [1.0 - e, 0.0, 0.0, ((1.0 + e) / (1.0 - e)).sqrt()]
}

#[test]
fn a_stop_is_reported_with_its_time_and_reason() {
    for m in VERNER {
        let mut sys = Walled { stopped_at: None };
        let mut y = [0.0];
        let r = Integrator::new(m, 1).integrate(
            &mut sys,
            0.0,
            &mut y,
            1.0,
            &Options::tol(1e-10),
            &mut NoObserver,
        );
        let t = sys.stopped_at.expect("the system stopped");
        match r {
            Err(OdeError::Stopped {
                t: te,
                reason: Wall(v),
            }) => {
                assert_eq!(te, t, "{m:?}");
                assert!(v > 0.5, "{m:?}");
            }
            other => panic!("{m:?}: {other:?}"),
        }
        // y holds the last accepted state, before the wall
        assert!(y[0] <= 0.5 && y[0] < t + 1e-12, "{m:?}: {y:?} at {t}");
    }
}

#[test]
fn nan_derivative_is_an_error_not_a_nan() {
    for m in VERNER {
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
            Err(OdeError::NonFinite { t }) => assert!((0.49..=0.5).contains(&t), "{m:?}: t = {t}"),
            other => panic!("{m:?}: {other:?}"),
        }
        assert!(y[0].is_finite());
    }
}

#[test]
fn evaluations_are_counted_as_documented() {
    // per solve: f(t0), one for the initial step; per attempted step s − 1;
    // per accepted step but the last, f at the new point; with dense output,
    // that one after the last step too, and the interpolant's extra stages
    for (m, s, extra) in [(Method::Vern7, 10, 5), (Method::Vern9, 16, 9)] {
        let (_, st) = solve(m, &mut kepler, &kepler_start(0.6), 6.0, &Options::tol(1e-9));
        let (a, r) = (st.accepted, st.rejected);
        assert!(r > 0, "{m:?}: want a rejection in the count: {st:?}");
        assert_eq!(
            st.evaluations,
            2 + (s - 1) * (a + r) + (a - 1),
            "{m:?}: {st:?}"
        );
        let mut y = kepler_start(0.6);
        let mut sampler = Sampler::new(vec![1.0, 2.0]);
        let sd = Integrator::new(m, 4)
            .integrate(
                &mut kepler,
                0.0,
                &mut y,
                6.0,
                &Options::tol(1e-9),
                &mut sampler,
            )
            .unwrap();
        assert_eq!(
            (sd.accepted, sd.rejected),
            (a, r),
            "dense output changes no step"
        );
        assert_eq!(
            sd.evaluations,
            2 + (s - 1) * (a + r) + a * (1 + extra),
            "{m:?}: {sd:?}"
        );
    }
}

#[test]
fn a_reused_integrator_repeats_itself() {
    // stage 0 is rebuilt at every solve, whatever the last step left behind
    for m in VERNER {
        let mut int = Integrator::new(m, 4);
        let run = |int: &mut Integrator, dense: bool| {
            let mut y = kepler_start(0.6);
            let opts = Options::tol(1e-9);
            let s = if dense {
                int.integrate(
                    &mut kepler,
                    0.0,
                    &mut y,
                    4.0,
                    &opts,
                    &mut Sampler::new(vec![2.0]),
                )
            } else {
                int.integrate(&mut kepler, 0.0, &mut y, 4.0, &opts, &mut NoObserver)
            };
            (y, s.unwrap().accepted)
        };
        let first = run(&mut int, false);
        assert_eq!(run(&mut int, true), first, "{m:?}");
        assert_eq!(run(&mut int, false), first, "{m:?}");
    }
}
