//! K solves in lock-step: [`LaneIntegrator`] integrates K initial values of
//! the same system side by side with one shared step size, so that every stage
//! combination and every right-hand side runs over K lanes at once (SIMD).
//!
//! The state is stored component-major, lane-minor: row i of the caller's
//! `[[f64; K]]` holds component i of every lane. The methods' stage loops run
//! unchanged over the flattened state (the tableaux are the scalar methods'
//! own); what differs from [`Integrator`] is the step control:
//!
//! - the error of a step is the largest of the lanes' error norms (each the
//!   scalar method's norm over that lane's components), so no lane is
//!   integrated less accurately than it would be alone;
//! - a lane the system cannot evaluate ([`LaneStops::stop`]), or whose state
//!   or derivative is not finite, is masked: from then on its values are
//!   ignored (its inputs replaced by a live lane's, its derivatives by 0) and
//!   the others go on; when no lane is live the solve ends;
//! - the step budget and the step-size floor end every live lane.
//!
//! A lane's result is its own: `Ok` with the end state, or the error that
//! masked it. A masked lane took different steps than it would have taken
//! alone, so a caller that needs the exact failure of a single solve solves
//! that lane again alone (failures are rare; that keeps the lanes simple).

use crate::adaptive::{Pair, StepControl, initial_step};
use crate::lane_system::{ByLanes, LaneStops, LaneSystem};
use crate::sizes::sized;
use crate::work::Work;
use crate::{Flow, Integrator, Method, OdeError, Options, Stats, System};

/// What a lane solve returns: the shared statistics and each lane's outcome.
#[derive(Debug)]
pub struct LaneRun<S, const K: usize> {
    /// evaluations and steps of the lock-step solve (every lane shares them)
    pub stats: Stats,
    /// `Ok` when the lane reached t1 (its end state is in the caller's
    /// buffer), else why it was masked
    pub lanes: [Result<(), OdeError<S>>; K],
}

/// The buffers of one method for K lanes of one dimension, reusable.
pub struct LaneIntegrator<const K: usize> {
    inner: Integrator,
    scratch: Vec<[f64; K]>,
}

/// The [`System`] the scalar stage loops see: the flattened lanes, masked
/// lanes substituted and zeroed, non-finite lanes masked.
struct Adapter<'a, L: LaneSystem<K>, const K: usize> {
    sys: &'a mut L,
    stops: LaneStops<L::Stop, K>,
    scratch: &'a mut [[f64; K]],
}

/// Every lane is masked: the solve ends.
struct AllMasked;

impl<L: LaneSystem<K>, const K: usize> Adapter<'_, L, K> {
    /// Masks the live lanes with a non-finite value in `rows`.
    fn mask_non_finite(&mut self, t: f64, rows: &[[f64; K]]) {
        let mut bad = [false; K];
        for r in rows {
            for l in 0..K {
                bad[l] |= !r[l].is_finite();
            }
        }
        for l in 0..K {
            if bad[l] {
                self.stops.end(l, OdeError::NonFinite { t });
            }
        }
    }
}

/// Whether every value of every row is finite: x − x is 0 for a finite x
/// and NaN otherwise, compared and and-ed lane-wise (SIMD, no branch per
/// value, and no chain of additions: each row's test is independent).
#[inline(always)]
fn all_finite<const K: usize>(rows: &[[f64; K]]) -> bool {
    let mut ok = [true; K];
    for r in rows {
        for l in 0..K {
            // x − x: the finiteness test, not a zero
            #[allow(clippy::eq_op)]
            let d = r[l] - r[l];
            ok[l] &= d == 0.0;
        }
    }
    ok.iter().all(|&v| v)
}

impl<L: LaneSystem<K>, const K: usize> System for Adapter<'_, L, K> {
    type Stop = AllMasked;
    #[inline(always)]
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Flow<AllMasked> {
        let (yc, _) = y.as_chunks::<K>();
        let (dc, _) = dy.as_chunks_mut::<K>();
        self.stops.t = t;
        // the common case: every lane live, nothing to substitute. The state
        // is not tested here: the integrator tests each step's new state, and
        // a stage's state is finite when that state and the derivatives
        // before it are (tested below), unless it overflows, which makes the
        // derivative non-finite, masked below, or the new state, masked by
        // the step
        let all_live = self.stops.live.iter().all(|&v| v);
        if all_live {
            self.sys.rhs(t, yc, dc, &mut self.stops);
            if self.stops.live.iter().all(|&v| v) && all_finite(dc) {
                return Flow::Continue;
            }
        } else {
            self.mask_non_finite(t, yc);
            let Some(live) = self.stops.first_live() else {
                return Flow::Stop(AllMasked);
            };
            // masked lanes see a live lane's state, so that they cannot fail
            for (s, r) in self.scratch.iter_mut().zip(yc) {
                for l in 0..K {
                    s[l] = if self.stops.live[l] { r[l] } else { r[live] };
                }
            }
            self.sys.rhs(t, self.scratch, dc, &mut self.stops);
        }
        self.mask_non_finite(t, dc);
        for r in dc.iter_mut() {
            for l in 0..K {
                if !self.stops.live[l] {
                    r[l] = 0.0;
                }
            }
        }
        if self.stops.any_live() {
            Flow::Continue
        } else {
            Flow::Stop(AllMasked)
        }
    }
}

impl<const K: usize> LaneIntegrator<K> {
    /// Buffers for `method` on K lanes of a system of dimension `dim`.
    pub fn new(method: Method, dim: usize) -> Self {
        Self {
            inner: Integrator::new(method, dim * K),
            scratch: vec![[0.0; K]; dim],
        }
    }

    /// The method.
    pub fn method(&self) -> Method {
        self.inner.method()
    }

    /// Integrates every lane of `y` (row i: component i of each lane) from t0
    /// to t1 in lock-step. The outer error is for the whole solve (bad options
    /// or problem, or a method without step control); each lane's outcome is
    /// in [`LaneRun::lanes`], and a masked lane's values in `y` are unspecified.
    pub fn integrate<L: LaneSystem<K>>(
        &mut self,
        sys: &mut L,
        t0: f64,
        y: &mut [[f64; K]],
        t1: f64,
        opts: &Options,
    ) -> Result<LaneRun<L::Stop, K>, OdeError<L::Stop>> {
        let dim = self.scratch.len();
        if y.len() != dim {
            return Err(OdeError::BadProblem {
                what: "state length differs from the integrator's dimension",
            });
        }
        if !(t0.is_finite() && t1.is_finite() && t1 > t0) {
            return Err(OdeError::BadProblem {
                what: "the interval must be finite with t1 > t0",
            });
        }
        opts.validate(dim)?;
        let mut ad = Adapter {
            sys,
            stops: LaneStops::new(),
            scratch: &mut self.scratch,
        };
        let method = self.inner.method();
        let w = &mut self.inner.w;
        if L::DIM != 0 && L::DIM != dim {
            return Err(OdeError::BadProblem {
                what: "state length differs from the system's compile-time dimension",
            });
        }
        let stats = match method {
            Method::Dopri5 => {
                drive::<_, _, K, 0>(&crate::dopri5::Dopri5, w, &mut ad, t0, y, t1, opts)
            }
            Method::Dop853 => sized_drive(&crate::dop853::Dop853, w, &mut ad, t0, y, t1, opts),
            Method::Vern7 => {
                drive::<_, _, K, 0>(&crate::verner::VERN7, w, &mut ad, t0, y, t1, opts)
            }
            Method::Vern9 => sized_drive(&crate::verner::VERN9, w, &mut ad, t0, y, t1, opts),
            _ => {
                return Err(OdeError::BadProblem {
                    what: "lanes need a method with step control",
                });
            }
        };
        let LaneStops { why, .. } = ad.stops;
        Ok(LaneRun {
            stats,
            lanes: why.map(|e| match e {
                None => Ok(()),
                Some(e) => Err(e),
            }),
        })
    }
}

/// [`drive`] compiled for the flattened length `L::DIM · K` when the system
/// fixes `L::DIM` (see [`crate::sizes`]), else sized at run time.
fn sized_drive<P: Pair, L: LaneSystem<K>, const K: usize>(
    pair: &P,
    w: &mut Work,
    ad: &mut Adapter<'_, L, K>,
    t0: f64,
    y: &mut [[f64; K]],
    t1: f64,
    opts: &Options,
) -> Stats {
    if const { L::DIM != 0 && L::DIM * K <= crate::sizes::LONGEST } {
        sized!(N => L::DIM * K == N, L::DIM * K, drive::<P, L, K, N>(pair, w, ad, t0, y, t1, opts));
    }
    drive::<P, L, K, 0>(pair, w, ad, t0, y, t1, opts)
}

/// The step loop of `adaptive::integrate` with the lanes' step control (see
/// the module's essay); no observer, no dense output. `N` is the flattened
/// state's length (dimension × K) when fixed at compile time, else 0.
fn drive<P: Pair, L: LaneSystem<K>, const K: usize, const N: usize>(
    pair: &P,
    w: &mut Work,
    ad: &mut Adapter<'_, L, K>,
    t0: f64,
    y: &mut [[f64; K]],
    t1: f64,
    opts: &Options,
) -> Stats {
    #[cfg(test)]
    crate::sizes::CHOSEN.with(|c| c.set(Some(N)));
    let n = w.n::<N>();
    debug_assert_eq!(n, y.len() * K);
    let control = StepControl::new(pair, opts);
    let mut stats = Stats::default();
    ad.mask_non_finite(t0, y);
    let substitute = |ad: &Adapter<'_, L, K>, y: &mut [[f64; K]]| {
        if let Some(live) = ad.stops.first_live() {
            for r in y.iter_mut() {
                for l in 0..K {
                    if !ad.stops.live[l] {
                        r[l] = r[live];
                    }
                }
            }
        }
    };
    // whatever stops here stops the lanes: the stage-0 evaluation and the
    // initial step see every lane, masked ones through a live lane's values
    if crate::system::eval(ad, t0, y.as_flattened(), &mut w.k[..n]).is_err() {
        return stats;
    }
    stats.evaluations += 1;
    substitute(ad, y);
    let mut h = match opts.first_step {
        Some(h) => h.min(t1 - t0),
        None => match initial_step::<N, K, _>(
            w,
            ad,
            t0,
            y.as_flattened(),
            t1,
            opts,
            pair.err_order(),
            &mut stats,
        ) {
            Ok(h) => h,
            Err(_) => return stats,
        },
    };
    let mut t = t0;
    let mut attempts = 0usize;
    'steps: while t < t1 {
        let min_step = 10.0 * (t.next_up() - t);
        let mut rejected = false;
        loop {
            attempts += 1;
            let budget = attempts > opts.max_steps;
            if budget || h < min_step {
                for l in 0..K {
                    ad.stops.end(
                        l,
                        if budget {
                            OdeError::StepBudget {
                                t,
                                max_steps: opts.max_steps,
                            }
                        } else {
                            OdeError::StepSizeUnderflow { t, h }
                        },
                    );
                }
                break 'steps;
            }
            let t_new = (t + h).min(t1);
            let hh = t_new - t;
            let flat = y.as_flattened();
            let used = match pair.stages::<N, _, ByLanes<L, K>>(w, ad, t, flat, hh) {
                Ok(e) => e,
                Err(_) => break 'steps,
            };
            stats.evaluations += used;
            for i in 0..n {
                w.scale[i] = opts.atol.get(i / K) + flat[i].abs().max(w.y_new[i].abs()) * opts.rtol;
            }
            // each lane's own norm, over its components of the stages
            let errs = pair.errors::<N, K>(w, hh);
            let mut bad = [false; K];
            for r in w.y_new[..n].as_chunks::<K>().0 {
                for l in 0..K {
                    bad[l] |= !r[l].is_finite();
                }
            }
            let mut err = 0.0f64;
            for l in 0..K {
                if !ad.stops.live[l] {
                    continue;
                }
                if errs[l].is_nan() || bad[l] {
                    ad.stops.end(l, OdeError::NonFinite { t });
                } else {
                    err = err.max(errs[l]);
                }
            }
            if !ad.stops.any_live() {
                break 'steps;
            }
            let last = t_new >= t1;
            if err < 1.0 {
                // a lane that is not finite at the new point is masked there,
                // and the step stands for the others
                if pair
                    .accept::<N, _>(w, ad, t, flat, hh, false, last, &mut stats)
                    .is_err()
                {
                    break 'steps;
                }
                stats.accepted += 1;
                y.as_flattened_mut().copy_from_slice(&w.y_new);
                pair.advance::<N>(w, last);
                t = t_new;
                h = control.after_accept(hh, err, rejected);
                break;
            }
            h = control.after_reject(hh, err, false);
            rejected = true;
            stats.rejected += 1;
        }
    }
    stats
}

#[cfg(test)]
mod tests {
    use super::*;

    /// y' = a·y per lane, one lane stopped at t > 0.5.
    struct Decay {
        a: [f64; 4],
    }
    impl LaneSystem<4> for Decay {
        type Stop = &'static str;
        fn rhs(
            &mut self,
            t: f64,
            y: &[[f64; 4]],
            dy: &mut [[f64; 4]],
            stops: &mut LaneStops<&'static str, 4>,
        ) {
            for l in 0..4 {
                dy[0][l] = self.a[l] * y[0][l];
                dy[1][l] = -y[1][l] * y[0][l];
            }
            if t > 0.5 && stops.live(2) {
                stops.stop(2, "lane 2 stops");
            }
        }
    }

    #[test]
    fn lanes_match_single_solves_to_the_tolerance_and_mask_a_stopped_lane() {
        let a = [-1.0, 0.5, -2.0, 1.5];
        let tol = 1e-10;
        let mut y = [[1.0; 4], [2.0; 4]];
        let mut int = LaneIntegrator::<4>::new(Method::Vern9, 2);
        let run = int
            .integrate(&mut Decay { a }, 0.0, &mut y, 1.0, &Options::tol(tol))
            .unwrap();
        assert!(
            matches!(run.lanes[2], Err(OdeError::Stopped { t, reason: "lane 2 stops" }) if t > 0.5)
        );
        for l in [0, 1, 3] {
            assert!(run.lanes[l].is_ok());
            let mut ys = [1.0, 2.0];
            let mut sys = |_t: f64, y: &[f64], dy: &mut [f64]| {
                dy[0] = a[l] * y[0];
                dy[1] = -y[1] * y[0];
            };
            let mut one = Integrator::new(Method::Vern9, 2);
            one.integrate(
                &mut sys,
                0.0,
                &mut ys,
                1.0,
                &Options::tol(tol),
                &mut crate::NoObserver,
            )
            .unwrap();
            // both within the tolerance's reach of the exact solution
            let exact = a[l].exp();
            assert!((y[0][l] - exact).abs() < 100.0 * tol * exact);
            assert!((y[0][l] - ys[0]).abs() < 100.0 * tol * exact, "lane {l}");
            assert!(
                (y[1][l] - ys[1]).abs() < 100.0 * tol * ys[1].abs().max(1.0),
                "lane {l}"
            );
        }
    }

    /// A 7-dimensional system (the 3-joint chains' state size), with its
    /// dimension fixed at compile time or not.
    struct Chain7<const FIXED: bool>;
    impl<const FIXED: bool> LaneSystem<4> for Chain7<FIXED> {
        type Stop = &'static str;
        const DIM: usize = if FIXED { 7 } else { 0 };
        fn rhs(
            &mut self,
            t: f64,
            y: &[[f64; 4]],
            dy: &mut [[f64; 4]],
            _: &mut LaneStops<&'static str, 4>,
        ) {
            for l in 0..4 {
                for i in 0..7 {
                    dy[i][l] = -(i as f64 + 1.0) * y[(i + 1) % 7][l] + t.cos();
                }
            }
        }
    }

    #[test]
    fn the_sized_driver_gives_the_unsized_bits_for_every_method() {
        for method in [Method::Dop853, Method::Vern9, Method::Vern7, Method::Dopri5] {
            let y0: Vec<[f64; 4]> = (0..7)
                .map(|i| [0.1 * i as f64, -0.2, 0.3, 1.0 / (i as f64 + 1.0)])
                .collect();
            let (mut a, mut b) = (y0.clone(), y0.clone());
            let opts = Options::tol(1e-11);
            let ra = LaneIntegrator::<4>::new(method, 7)
                .integrate(&mut Chain7::<true>, 0.0, &mut a, 2.0, &opts)
                .unwrap();
            let rb = LaneIntegrator::<4>::new(method, 7)
                .integrate(&mut Chain7::<false>, 0.0, &mut b, 2.0, &opts)
                .unwrap();
            assert_eq!(ra.stats, rb.stats, "{method:?}");
            assert_eq!(a, b, "{method:?}");
            // DOP853 and Vern9 ran the driver of 7 · 4 components, the others
            // (and every method on the unsized system) the run-time one
            let sized = matches!(method, Method::Dop853 | Method::Vern9);
            LaneIntegrator::<4>::new(method, 7)
                .integrate(&mut Chain7::<true>, 0.0, &mut y0.clone(), 2.0, &opts)
                .unwrap();
            let chosen = crate::sizes::CHOSEN.with(|c| c.get());
            assert_eq!(chosen, Some(if sized { 28 } else { 0 }), "{method:?}");
            LaneIntegrator::<4>::new(method, 7)
                .integrate(&mut Chain7::<false>, 0.0, &mut y0.clone(), 2.0, &opts)
                .unwrap();
            assert_eq!(
                crate::sizes::CHOSEN.with(|c| c.get()),
                Some(0),
                "{method:?}"
            );
            assert!(ra.lanes.iter().all(|r| r.is_ok()));
        }
        // a fixed dimension that the state does not have is refused
        let mut y = vec![[0.0; 4]; 6];
        let r = LaneIntegrator::<4>::new(Method::Vern9, 6).integrate(
            &mut Chain7::<true>,
            0.0,
            &mut y,
            1.0,
            &Options::tol(1e-8),
        );
        assert!(matches!(r, Err(OdeError::BadProblem { .. })));
    }

    #[test]
    fn a_per_component_atol_applies_to_every_lane() {
        let mut y = [[1.0; 4], [2.0; 4]];
        let opts = Options {
            atol: crate::Atol::PerComponent(vec![1e-12, 1e-6]),
            ..Options::tol(1e-10)
        };
        let run = LaneIntegrator::<4>::new(Method::Vern9, 2)
            .integrate(
                &mut Decay {
                    a: [-1.0, 0.5, -2.0, 1.5],
                },
                0.0,
                &mut y,
                0.4,
                &opts,
            )
            .unwrap();
        assert!(run.lanes.iter().all(|r| r.is_ok()));
        for (l, a) in [-1.0f64, 0.5, -2.0, 1.5].into_iter().enumerate() {
            assert!((y[0][l] - (a * 0.4).exp()).abs() < 1e-9);
        }
    }

    #[test]
    fn budget_ends_every_lane() {
        let mut y = [[1.0; 4], [2.0; 4]];
        let mut int = LaneIntegrator::<4>::new(Method::Dop853, 2);
        let opts = Options {
            max_steps: 3,
            ..Options::tol(1e-12)
        };
        let run = int
            .integrate(&mut Decay { a: [1.0; 4] }, 0.0, &mut y, 10.0, &opts)
            .unwrap();
        assert!(
            run.lanes
                .iter()
                .all(|r| matches!(r, Err(OdeError::StepBudget { max_steps: 3, .. })))
        );
    }
}
