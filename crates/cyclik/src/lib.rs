//! cyclik: globally optimal motion of a redundant arm through a cyclic task.
//!
//! This is the facade: it re-exports the types a user needs from the
//! kinematics, dynamics, ode and periodic crates, and reads problem files
//! ([`ProblemSpec`], TOML with the keys of the command line) into checked
//! problems. It compiles no command line and no plotting: the `cyclik`
//! binary, its JSON and the figures live in the `cyclik-cli` crate.
//!
//! ```
//! use cyclik::{ProblemSpec, SearchOptions, solve_gradient};
//! let spec = ProblemSpec::default(); // the paper's Task 1 from posture A
//! let problem = spec.build().unwrap();
//! let sol = solve_gradient(&problem, &[0.0], SearchOptions::default()).unwrap();
//! assert!((sol.shot.cost - 2.6339636).abs() < 1e-6);
//! ```
//!
//! A task, a cost or an arm of your own goes straight to
//! [`Problem::builder`]; see the `examples/` folder.
//!
//! Architecture invariant: the facade adds files and formats; it holds no
//! numerics of its own beyond assembling the crates below it.
#![deny(missing_docs)]

mod algorithms;
mod chain;
mod files;
mod inspect;
mod joint_trajectory;
mod limits;
mod metric;
mod motion;
pub mod output;
mod path;
mod peaks;
mod period;
mod planar;
mod problem_file;
mod range;
mod respect;
mod robot;
mod space;
mod spec;
mod start_info;
mod timing;
mod waypoints;

pub use algorithms::Algorithms;
pub use chain::AnyChain;
pub use cyclik_dynamics::RigidBodies;
pub use cyclik_kinematics::{SpatialChain, TaskSpace, check_len as check_len_of, wrap_angle};
pub use cyclik_periodic::{
    Circle3, Ellipse3, HoldOrientation, OrientationSpline, Spline3, local_motion,
};
pub use cyclik_urdf::{ChainOptions, Robot, UrdfError, UrdfErrorKind};
pub use files::{
    Waypoints3, read_waypoints, read_waypoints_of, read_waypoints_space, read_waypoints3,
};
pub use inspect::Inspection;
pub use joint_trajectory::{
    JointSample, JointTrajectory, JointTrajectoryPoint, RosHeader, RosTime,
};
pub use limits::OutsideLimits;
pub use metric::AnyMetric;
pub use motion::{
    MotionSample, sample_intervals, sample_motion, sample_motion_with, sample_time, sample_times,
    samples_at, samples_at_with,
};
pub use output::{Output, write_atomic};
pub use path::{Orientation, Path, Position3, SpacePath};
pub use peaks::{PEAK_SAMPLES, max_limit_violation, max_limit_violation_with};
pub use period::Period;
pub use range::{MuRange, RangeSource, manipulability_range, mu_range};
pub use respect::{
    ActiveLimit, FromOtherExtremal, PeriodicRespected, Respected, SolveRespected, TOUCH,
    active_limits, arcs_line, respect_limits, respect_periodic, respect_solve, within_shot,
};
pub use robot::SpecProblem;
pub use spec::{CostKind, LimitsMode, POSTURE_A, ProblemSpec, StartSource, TaskSpaceKind};
pub use start_info::StartInfo;
pub use timing::{Binding, MinPeriod, RateLimits, min_period, min_period_with};
pub use waypoints::Waypoints;

pub use cyclik_dynamics::{Cholesky, DynamicsError, Inertia, PointMasses};
pub use cyclik_kinematics::{
    ArmView, Chain, ChainVisitor, Jacobian, KinematicsError, LinkFrames, MAX_DOF, MAX_TASK,
    PlanarChain, Projection, Real, Square, TaskKinematics, TaskVector, Vector, manipulability,
    null_basis, pinv_apply, project_onto, seek,
};
pub use cyclik_ode::{Integrator, Method, OdeError, Options, Stats};
#[allow(deprecated)]
pub use cyclik_periodic::JointLimits;
pub use cyclik_periodic::{
    Basis, Circle, Closed, Cost, Ellipse, Extremal, ExtremalOptions, InstructionSet, Kinetic,
    LimitPenalty, Metric, NegManipulability, PeriodicError, PeriodicOptions, PeriodicSolution,
    PostureCost, Problem, ProblemBuilder, SearchMethod, SearchOptions, Shot, ShotOptions, Solution,
    Spline, Start, Stationary, StationaryKind, Stop, SweepSample, Task, VelocityNorm,
    WeightedVelocity, closing_h_tol, default_h_tol, drift, extremals, human, human_vec,
    lane_instruction_set, linspace, linspace_at, path_integral, repeat_solution, shoot, shoot_from,
    shoot_sensitive, solve_closed, solve_gradient, solve_newton, solve_newton_closed,
    solve_periodic, solve_periodic_global, sweep, trajectory,
};
pub use cyclik_periodic::{
    JointBounds, LimitArc, PeriodicReached, PeriodicWithin, PeriodicWithinOptions, Side,
    WithinOptions, WithinReached, WithinSolution, accel_within, shot_within, solve_periodic_within,
    solve_within, trajectory_within,
};

use std::path::PathBuf;
use thiserror::Error;

/// A planar problem as problem files describe it.
pub type PlanarProblem = Problem<PlanarChain, Path, AnyMetric>;

/// Errors of the facade: files, formats, and everything below.
#[derive(Error, Debug)]
#[non_exhaustive]
pub enum Error {
    /// A problem that does not make sense.
    #[error(transparent)]
    Periodic(#[from] PeriodicError),
    /// From the kinematics.
    #[error(transparent)]
    Kinematics(#[from] KinematicsError),
    /// From the dynamics.
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// the file
        path: PathBuf,
        /// what the system said
        source: std::io::Error,
    },
    /// A problem file is not valid TOML for a problem.
    #[error("{path}: {message}")]
    ProblemFile {
        /// the file
        path: PathBuf,
        /// the parser's message, with line and column, on one line
        message: String,
    },
    /// A URDF that cannot be read, or has no chain from base to tip as
    /// asked ([`UrdfError`]: the file and the kind, typed).
    #[error(transparent)]
    Urdf(#[from] UrdfError),
    /// A robot's start posture outside its joint limits (and
    /// `allow_outside_limits` not set).
    #[error(transparent)]
    OutsideLimits(#[from] OutsideLimits),
    /// An input value out of range, or inputs that do not fit together.
    #[error("{what}: {message}")]
    BadInput {
        /// which input
        what: &'static str,
        /// what is wrong
        message: String,
    },
}
