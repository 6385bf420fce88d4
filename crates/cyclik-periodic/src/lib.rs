//! Globally optimal cyclic motion of a redundant arm, by shooting.
//!
//! A cyclic task x(t) (period T) is followed by a redundant arm, n > m. Among all
//! joint motions on the path, the optimum of r = ∫ ½q̇ᵀMq̇ + ρg(q) dt satisfies the
//! Euler–Lagrange equation (the paper's eq. 11, [`EulerLagrange`]). Fixing the
//! start posture q0, every admissible start velocity is q̇(t0) = J⁺ẋ(t0) − Nμ with
//! N an orthonormal null-space basis (eq. 19, 22); the periodic boundary condition
//! q(t1) = q0 becomes a root-finding problem in μ ∈ R^(n−m): [`shoot`] integrates
//! one period and measures e = q(t1) − q0 and H = ½‖e‖², [`solve_gradient`] is the
//! paper's search (eq. 23), [`solve_newton`] Newton's with the variational
//! equations, [`extremals`] finds every periodic extremal of a scalar μ,
//! [`solve_periodic`] frees the start posture too, [`drift`] measures the local
//! method's drift. See docs/method.md for the equations.
//!
//! The extension points are traits a user implements outside the crates: an
//! arm ([`Chain`](cyclik_kinematics::Chain)), a task ([`Task`]), a metric ([`Metric`]) or a posture term
//! ([`PostureCost`]). A [`Problem`] is built once by its builder, which checks
//! every part against every other.
//!
//! ```
//! use cyclik_kinematics::PlanarChain;
//! use cyclik_periodic::{Circle, Problem, SearchOptions, solve_gradient};
//! let arm = PlanarChain::new(&[3.0, 2.5, 2.0]).unwrap();
//! let p = Problem::builder(arm, Circle::paper())
//!     .start(&[0.7854, -0.8488, -1.3143])
//!     .tol(1e-10)
//!     .build()
//!     .unwrap();
//! let sol = solve_gradient(&p, &[0.0], SearchOptions::default()).unwrap();
//! assert!(sol.converged);
//! assert!((sol.shot.mu[0] + 0.03451039).abs() < 1e-6);
//! ```
//!
//! Architecture invariant: this crate is the only one that knows about time and
//! tasks together with the arm; it reaches the arm through `Chain` and the
//! integrator through `cyclik_ode::System`, and knows nothing of files or the
//! command line.
#![deny(missing_docs)]

mod bounds;
mod bracket;
mod broyden;
mod close;
mod cost;
mod display;
mod drift;
mod error;
mod extremals;
mod extremals_multi;
mod gradient;
mod held;
mod inside;
mod integrate;
mod isa;
mod lanes;
mod linspace;
mod newton;
mod observe;
mod orientation;
mod periodic;
mod periodic_local;
mod periodic_newton;
mod periodic_within;
mod posture;
mod problem;
mod rhs;
mod routes;
mod search;
mod shot;
mod spline;
mod start;
mod stationary;
mod stationary_kind;
mod sweep;
mod task;
mod task3;
mod within;

pub use close::{Closed, closing_h_tol, solve_closed, solve_newton_closed};
pub use cost::{Cost, Kinetic, Metric, VelocityNorm, WeightedVelocity};
pub use display::{human, human_vec};
pub use drift::{drift, local_motion, repeat_solution};
pub use error::PeriodicError;
pub use extremals::{
    Extremal, ExtremalMethod, ExtremalOptions, ExtremalSearch, extremals, search_extremals,
};
pub use gradient::solve_gradient;
pub use inside::solve_periodic_within;
pub use integrate::{Variational, integrate_sensitive, integrate_state};
pub use isa::{InstructionSet, lane_instruction_set};
pub use lanes::{LANES, shoot_lanes};
pub use linspace::{linspace, linspace_at};
pub use newton::solve_newton;
pub use observe::{PathIntegral, WindingCounter, path_integral, trajectory};
pub use orientation::{MAX_TURN, OrientationSpline};
pub use periodic::{solve_periodic, solve_periodic_global};
pub use periodic_local::solve_periodic_within_near;
pub use periodic_newton::{PeriodicOptions, PeriodicSolution};
pub use periodic_within::{PeriodicReached, PeriodicWithin, PeriodicWithinOptions};
#[allow(deprecated)]
pub use posture::JointLimits;
pub use posture::{LimitPenalty, NegManipulability, PostureCost};
pub use problem::{
    DEFAULT_MAX_STEPS, OFF_PATH_LIMIT, Problem, ProblemBuilder, REACH_SAMPLES, check_reach,
};
pub use rhs::{EulerLagrange, RhsFailure};
pub use routes::Route;
pub use search::{SearchMethod, SearchOptions, Solution, Stop, default_h_tol};
pub use shot::{SensitiveShot, Shot, ShotOptions, shoot, shoot_from, shoot_sensitive};
pub use spline::{MAX_WAYPOINTS, Spline, Spline3, solve_cyclic_tridiagonal};
pub use start::{Basis, Start};
pub use stationary::{
    FIRST_WALK_STEP, FLAT_PROBES, MAX_WALK_STEP, Stationary, StationaryKind, classify_periodic,
    difference_step, resolution,
};
pub use sweep::{SweepSample, sweep};
pub use task::{Circle, Ellipse, Task, finite, positive};
pub use task3::{Circle3, Ellipse3, HoldOrientation};
pub use within::{
    JointBounds, LimitArc, Side, WithinOptions, WithinReached, WithinSolution, accel_within,
    least_holding_force, shot_within, solve_within, trajectory_within,
};
