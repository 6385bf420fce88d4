//! The library's algorithms as methods of the problems a problem file
//! describes ([`SpecProblem`]) and of the paper's planar problems
//! ([`PlanarProblem`]), compiled once, in this crate.
//!
//! Generic code is compiled where it is used with concrete types. Called as
//! the free functions (`solve_closed(&p, …)`), every one of the integrator's
//! twins (a fixed-size chain per common size, in plain, lane and dual
//! arithmetic) is compiled again in the calling crate: about five minutes of
//! optimised code generation on two cores. These methods are not generic:
//! the command line and the Python package call them and compile none of it.
//!
//! Architecture invariant: each method is the free function of the same
//! name (or [`EulerLagrange::accel`]), nothing else; a library user's own
//! chain, task or cost calls the free functions.

use crate::{PlanarProblem, SpecProblem};
use cyclik_kinematics::Vector;
use cyclik_periodic::{
    Closed, EulerLagrange, Extremal, ExtremalOptions, ExtremalSearch, JointBounds, LimitArc,
    PeriodicError, PeriodicOptions, PeriodicReached, PeriodicSolution, PeriodicWithin,
    PeriodicWithinOptions, SearchOptions, Shot, Solution, Start, SweepSample, WithinOptions,
    WithinReached, WithinSolution,
};

/// The searches, sweeps and samplings of a problem, compiled once in the
/// facade (see the module's text). Implemented for [`SpecProblem`] and
/// [`PlanarProblem`].
///
/// ```
/// use cyclik::{Algorithms, ProblemSpec, SearchOptions};
/// let p = ProblemSpec::default().build_any().unwrap().0;
/// let a = p.solve_gradient(&[0.0], SearchOptions::default()).unwrap();
/// assert!((a.shot.mu[0] + 0.0345).abs() < 1e-3);
/// ```
pub trait Algorithms {
    /// [`solve_gradient`](crate::solve_gradient): the paper's search.
    fn solve_gradient(&self, mu0: &[f64], opts: SearchOptions) -> Result<Solution, PeriodicError>;
    /// [`solve_newton`](crate::solve_newton).
    fn solve_newton(&self, mu0: &[f64], opts: SearchOptions) -> Result<Solution, PeriodicError>;
    /// [`solve_closed`](crate::solve_closed): the gradient search closed by
    /// Newton.
    fn solve_closed(&self, mu0: &[f64], opts: SearchOptions) -> Result<Closed, PeriodicError>;
    /// [`solve_newton_closed`](crate::solve_newton_closed).
    fn solve_newton_closed(
        &self,
        mu0: &[f64],
        opts: SearchOptions,
    ) -> Result<Solution, PeriodicError>;
    /// [`solve_periodic`](crate::solve_periodic): the fully periodic
    /// optimum from μ0.
    fn solve_periodic(
        &self,
        mu0: &[f64],
        opts: PeriodicOptions,
    ) -> Result<PeriodicSolution, PeriodicError>;
    /// [`solve_periodic_global`](crate::solve_periodic_global).
    fn solve_periodic_global(
        &self,
        opts: PeriodicOptions,
    ) -> Result<PeriodicSolution, PeriodicError>;
    /// [`sweep`](crate::sweep): H and the cost at each μ.
    fn sweep(&self, mus: &[f64]) -> Result<Vec<SweepSample>, PeriodicError>;
    /// [`extremals`](crate::extremals): every periodic extremal in a range.
    fn extremals(&self, opts: ExtremalOptions) -> Result<Vec<Extremal>, PeriodicError> {
        self.search_extremals(opts).map(|s| s.extremals)
    }
    /// [`search_extremals`](crate::periodic::search_extremals): the
    /// extremals in a range, and how they were looked for.
    fn search_extremals(&self, opts: ExtremalOptions) -> Result<ExtremalSearch, PeriodicError>;
    /// [`trajectory`](crate::trajectory): the states (q, q̇, r) at `times`.
    fn trajectory(&self, mu: &[f64], times: &[f64]) -> Result<Vec<Vec<f64>>, PeriodicError>;
    /// [`local_motion`](crate::local_motion): the pseudo-inverse control's
    /// postures at `times`.
    fn local_motion(&self, times: &[f64]) -> Result<Vec<Vec<f64>>, PeriodicError>;
    /// [`drift`](crate::drift): the local method's drift per cycle.
    fn drift(&self, cycles: usize) -> Result<Vec<f64>, PeriodicError>;
    /// [`repeat_solution`](crate::repeat_solution): the drift of a solution
    /// repeated `cycles` times.
    fn repeat_solution(
        &self,
        mu: &[f64],
        cycles: usize,
        h_tol: f64,
    ) -> Result<Vec<f64>, PeriodicError>;
    /// [`path_integral`](crate::path_integral) of `f(t, q, q̇)` over the
    /// motion from μ.
    fn path_integral(
        &self,
        mu: &[f64],
        f: &mut dyn FnMut(f64, &[f64], &[f64]) -> f64,
    ) -> Result<f64, PeriodicError>;
    /// q̈ (and ṙ) of the Euler–Lagrange equation at (t, q, q̇)
    /// ([`EulerLagrange::accel`]); `None` at a singular posture.
    fn acceleration(&self, t: f64, q: &[f64], qd: &[f64]) -> Option<(Vector, f64)>;
    /// [`solve_within`](crate::solve_within): the least-cost closed motion
    /// inside `bounds`, continued from the free extremal at μ.
    fn solve_within(
        &self,
        bounds: &JointBounds,
        mu: &[f64],
        opts: &WithinOptions,
    ) -> Result<Result<WithinSolution, WithinReached>, PeriodicError>;
    /// [`trajectory_within`](crate::trajectory_within): the states of a
    /// motion with arcs on the limits.
    fn trajectory_within(
        &self,
        mu: &[f64],
        arcs: &[LimitArc],
        times: &[f64],
    ) -> Result<Vec<Vec<f64>>, PeriodicError>;
    /// [`shot_within`](crate::shot_within): the shot of a motion with arcs.
    fn shot_within(&self, mu: &[f64], arcs: &[LimitArc]) -> Result<Shot, PeriodicError>;
    /// [`accel_within`](crate::accel_within): q̈ on a motion with arcs.
    fn accel_within(&self, arcs: &[LimitArc], t: f64, q: &[f64], qd: &[f64]) -> Option<Vector>;
    /// [`solve_periodic_within`](crate::solve_periodic_within).
    fn solve_periodic_within(
        &self,
        bounds: &JointBounds,
        from: Start,
        mu: &[f64],
        opts: &PeriodicWithinOptions,
    ) -> Result<Result<PeriodicWithin, PeriodicReached>, PeriodicError>;
}

macro_rules! compiled_here {
    ($problem:ty) => {
        impl Algorithms for $problem {
            fn solve_gradient(
                &self,
                mu0: &[f64],
                opts: SearchOptions,
            ) -> Result<Solution, PeriodicError> {
                cyclik_periodic::solve_gradient(self, mu0, opts)
            }
            fn solve_newton(
                &self,
                mu0: &[f64],
                opts: SearchOptions,
            ) -> Result<Solution, PeriodicError> {
                cyclik_periodic::solve_newton(self, mu0, opts)
            }
            fn solve_closed(
                &self,
                mu0: &[f64],
                opts: SearchOptions,
            ) -> Result<Closed, PeriodicError> {
                cyclik_periodic::solve_closed(self, mu0, opts)
            }
            fn solve_newton_closed(
                &self,
                mu0: &[f64],
                opts: SearchOptions,
            ) -> Result<Solution, PeriodicError> {
                cyclik_periodic::solve_newton_closed(self, mu0, opts)
            }
            fn solve_periodic(
                &self,
                mu0: &[f64],
                opts: PeriodicOptions,
            ) -> Result<PeriodicSolution, PeriodicError> {
                cyclik_periodic::solve_periodic(self, mu0, opts)
            }
            fn solve_periodic_global(
                &self,
                opts: PeriodicOptions,
            ) -> Result<PeriodicSolution, PeriodicError> {
                cyclik_periodic::solve_periodic_global(self, opts)
            }
            fn sweep(&self, mus: &[f64]) -> Result<Vec<SweepSample>, PeriodicError> {
                cyclik_periodic::sweep(self, mus)
            }
            fn search_extremals(
                &self,
                opts: ExtremalOptions,
            ) -> Result<ExtremalSearch, PeriodicError> {
                cyclik_periodic::search_extremals(self, opts)
            }
            fn trajectory(
                &self,
                mu: &[f64],
                times: &[f64],
            ) -> Result<Vec<Vec<f64>>, PeriodicError> {
                cyclik_periodic::trajectory(self, mu, times)
            }
            fn local_motion(&self, times: &[f64]) -> Result<Vec<Vec<f64>>, PeriodicError> {
                cyclik_periodic::local_motion(self, times)
            }
            fn drift(&self, cycles: usize) -> Result<Vec<f64>, PeriodicError> {
                cyclik_periodic::drift(self, cycles)
            }
            fn repeat_solution(
                &self,
                mu: &[f64],
                cycles: usize,
                h_tol: f64,
            ) -> Result<Vec<f64>, PeriodicError> {
                cyclik_periodic::repeat_solution(self, mu, cycles, h_tol)
            }
            fn path_integral(
                &self,
                mu: &[f64],
                f: &mut dyn FnMut(f64, &[f64], &[f64]) -> f64,
            ) -> Result<f64, PeriodicError> {
                cyclik_periodic::path_integral(self, mu, f)
            }
            fn acceleration(&self, t: f64, q: &[f64], qd: &[f64]) -> Option<(Vector, f64)> {
                EulerLagrange::new(self.chain(), self.task(), self.cost()).accel(t, q, qd)
            }
            fn solve_within(
                &self,
                bounds: &JointBounds,
                mu: &[f64],
                opts: &WithinOptions,
            ) -> Result<Result<WithinSolution, WithinReached>, PeriodicError> {
                cyclik_periodic::solve_within(self, bounds, mu, opts)
            }
            fn trajectory_within(
                &self,
                mu: &[f64],
                arcs: &[LimitArc],
                times: &[f64],
            ) -> Result<Vec<Vec<f64>>, PeriodicError> {
                cyclik_periodic::trajectory_within(self, mu, arcs, times)
            }
            fn shot_within(&self, mu: &[f64], arcs: &[LimitArc]) -> Result<Shot, PeriodicError> {
                cyclik_periodic::shot_within(self, mu, arcs)
            }
            fn accel_within(
                &self,
                arcs: &[LimitArc],
                t: f64,
                q: &[f64],
                qd: &[f64],
            ) -> Option<Vector> {
                cyclik_periodic::accel_within(self, arcs, t, q, qd)
            }
            fn solve_periodic_within(
                &self,
                bounds: &JointBounds,
                from: Start,
                mu: &[f64],
                opts: &PeriodicWithinOptions,
            ) -> Result<Result<PeriodicWithin, PeriodicReached>, PeriodicError> {
                cyclik_periodic::solve_periodic_within(self, bounds, from, mu, opts)
            }
        }
    };
}

compiled_here!(SpecProblem);
compiled_here!(PlanarProblem);
