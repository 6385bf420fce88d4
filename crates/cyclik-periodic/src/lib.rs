//! Globally optimal cyclic motion of a redundant arm, by shooting.
//!
//! A cyclic task x(t) (period T) is followed by a redundant arm, n > m. Among all
//! joint motions on the path, the optimum of r = ∫ ½q̇ᵀMq̇ + ρg(q) dt satisfies the
//! Euler–Lagrange equation (SPEC eq. 11, [`EulerLagrange`]). Fixing the start
//! posture q0, every admissible start velocity is q̇(t0) = J⁺ẋ(t0) − Nμ with N an
//! orthonormal null-space basis (eq. 19, 22); the periodic boundary condition
//! q(t1) = q0 becomes a root-finding problem in μ ∈ R^(n−m): [`shoot`] integrates
//! one period and measures e = q(t1) − q0 and H = ½‖e‖², [`solve_gradient`] is the
//! paper's search (eq. 23), [`sweep`] samples H(μ) and r(μ) over a range in
//! parallel.
//!
//! ```
//! use cyclik_kinematics::PlanarChain;
//! use cyclik_periodic::{Circle, Cost, Path, Problem, SearchOptions, default_h_tol, solve_gradient};
//! let arm = PlanarChain::new(&[3.0, 2.5, 2.0]).unwrap();
//! let p = Problem::new(arm, Path::Circle(Circle::paper()), Cost::velocity(),
//!                      &[0.7854, -0.8488, -1.3143], 1e-10).unwrap();
//! let sol = solve_gradient(&p, &[0.0], SearchOptions::new(default_h_tol(1e-10))).unwrap();
//! assert!(sol.converged);
//! assert!((sol.shot.mu[0] + 0.03451039).abs() < 1e-6);
//! ```
//!
//! Architecture invariant: this crate is the only one that knows about time and
//! tasks together with the arm; it reaches the arm through `Chain` and the
//! integrator through `cyclik_ode::System`, and knows nothing of files or the
//! command line.
#![deny(missing_docs)]

mod cost;
mod drift;
mod newton;
mod problem;
mod rhs;
mod search;
mod shoot;
mod task;

pub use cost::{Cost, JointLimits, Metric, NegManipulability, PostureCost};
pub use drift::{drift, repeat_solution};
pub use newton::{
    Extremal, PeriodicSolution, SensitiveShot, Variational, extremals, integrate_sensitive,
    shoot_sensitive, solve_newton, solve_periodic, solve_periodic_global,
};
pub use problem::{DEFAULT_MAX_STEPS, OFF_PATH_LIMIT, Path, Problem, Start};
pub use rhs::{EulerLagrange, RhsFailure};
pub use search::{SearchOptions, Solution, default_h_tol, solve_gradient};
pub use shoot::{
    PathIntegral, Shot, ShotOptions, WindingCounter, integrate_from, path_integral, shoot,
    trajectory,
};
pub use task::{Circle, Ellipse, MAX_WAYPOINTS, Spline, Task};

use cyclik_dynamics::DynamicsError;
use cyclik_kinematics::{Chain, KinematicsError};
use cyclik_ode::OdeError;
use rayon::prelude::*;
use thiserror::Error;

/// Errors of the periodic crate: bad problems and failed shots.
#[derive(Error, Debug, Clone, PartialEq)]
pub enum PeriodicError {
    /// From the kinematics.
    #[error(transparent)]
    Kinematics(#[from] KinematicsError),
    /// From the dynamics.
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
    /// A value out of range.
    #[error("{what} is {value}, it must be {want}")]
    BadValue {
        /// which input
        what: &'static str,
        /// its value
        value: f64,
        /// what it must be
        want: &'static str,
    },
    /// Lengths that do not fit together.
    #[error("{what} has {got} entries, expected {expected}")]
    Mismatch {
        /// which input
        what: &'static str,
        /// entries needed
        expected: usize,
        /// entries given
        got: usize,
    },
    /// The start posture is too far from x(t0) to be a rounding of a point on it.
    #[error("start posture is {residual:.3e} off the path (allowed {limit:.3e})")]
    OffPath {
        /// ‖x(t0) − f(q0)‖
        residual: f64,
        /// [`OFF_PATH_LIMIT`]·Σlᵢ
        limit: f64,
    },
    /// The start posture is singular.
    #[error("start posture {q:?} is singular (manipulability {w:.3e})")]
    SingularStart {
        /// the projected posture
        q: Vec<f64>,
        /// its manipulability
        w: f64,
    },
    /// The motion met a singular posture.
    #[error(
        "the motion meets a singular posture at t = {t:.6} (q = {q:?}, manipulability {w:.3e})"
    )]
    SingularOnPath {
        /// time
        t: f64,
        /// posture
        q: Vec<f64>,
        /// manipulability
        w: f64,
    },
    /// The integrator failed.
    #[error("integration failed: {source}")]
    Integration {
        /// what the integrator said
        source: OdeError,
    },
    /// A feature that does not apply to this problem.
    #[error("{what}")]
    Unsupported {
        /// what and why
        what: String,
    },
}

/// One sample of a [`sweep`].
#[derive(Clone, Debug, PartialEq)]
pub struct SweepSample {
    /// μ
    pub mu: f64,
    /// H and r, or why the shot failed
    pub result: Result<(f64, f64), PeriodicError>,
}

/// `count` equally spaced values from `lo` to `hi` inclusive.
pub fn linspace(lo: f64, hi: f64, count: usize) -> Vec<f64> {
    match count {
        0 => vec![],
        1 => vec![lo],
        _ => (0..count)
            .map(|k| lo + (hi - lo) * k as f64 / (count - 1) as f64)
            .collect(),
    }
}

/// H(μ) and r(μ) at each μ (redundancy 1), in parallel over the cores.
/// A failed shot is a sample with an error, and the sweep goes on.
pub fn sweep<C: Chain + Sync>(
    problem: &Problem<C>,
    mus: &[f64],
) -> Result<Vec<SweepSample>, PeriodicError> {
    if problem.redundancy() != 1 {
        return Err(PeriodicError::Unsupported {
            what: format!(
                "a sweep samples a scalar mu; this arm has redundancy {}",
                problem.redundancy()
            ),
        });
    }
    Ok(mus
        .par_iter()
        .map(|&mu| SweepSample {
            mu,
            result: shoot(problem, &[mu], ShotOptions::default()).map(|s| (s.h, s.cost)),
        })
        .collect())
}
