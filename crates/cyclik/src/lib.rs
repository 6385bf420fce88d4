//! cyclik: globally optimal motion of a redundant arm through a cyclic task.
//!
//! This is the facade: it re-exports the types a user needs from the
//! kinematics, dynamics, ode and periodic crates, and reads problem files
//! ([`ProblemSpec`], TOML with the keys of the command line) into checked
//! problems. It compiles no command line and no plotting: the `cyclik`
//! binary, its JSON and the figures live in the `cyclik-cli` crate.
//!
//! ```
//! use cyclik::periodic::solve_gradient;
//! use cyclik::{ProblemSpec, SearchOptions};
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

// The door: a problem described (a file, flags, Python's keywords), built,
// solved through `Algorithms`, and what comes back. The rest is grouped in
// the modules below; its former root paths stay, hidden, so that nothing a
// user wrote stops compiling.
pub use algorithms::Algorithms;
pub use chain::AnyChain;
pub use cyclik_kinematics::Chain;
pub use cyclik_ode::Method;
pub use cyclik_periodic::{
    Extremal, PeriodicOptions, PeriodicSolution, Problem, ProblemBuilder, SearchOptions, Shot,
    Solution, SweepSample, Task,
};
pub use cyclik_urdf::{ChainOptions, Robot};
pub use inspect::Inspection;
pub use metric::AnyMetric;
pub use path::Path;
pub use range::{MuRange, RangeSource};
pub use robot::SpecProblem;
pub use spec::{CostKind, LimitsMode, POSTURE_A, ProblemSpec, StartSource, TaskSpaceKind};
pub use start_info::StartInfo;
pub use waypoints::Waypoints;

pub mod kinematics {
    //! The arms: the [`Chain`] trait a user's own arm implements, the planar
    //! and URDF chains, Jacobians, null spaces and the small linear algebra
    //! they are read with (`cyclik-kinematics`).
    pub use cyclik_kinematics::{
        ArmView, Chain, ChainVisitor, Jacobian, KinematicsError, LinkFrames, MAX_DOF, MAX_TASK,
        PlanarChain, Projection, Real, SpatialChain, Square, TaskKinematics, TaskSpace, TaskVector,
        Vector, check_len as check_len_of, manipulability, null_basis, pinv_apply, project_onto,
        seek, wrap_angle,
    };
}

pub mod dynamics {
    //! Masses and inertias: M(q), the Coriolis and gravity terms
    //! (`cyclik-dynamics`).
    pub use cyclik_dynamics::{Cholesky, DynamicsError, Inertia, PointMasses, RigidBodies};
}

pub mod ode {
    //! The integrators (`cyclik-ode`).
    pub use cyclik_ode::{Integrator, Method, OdeError, Options, Stats};
}

pub mod urdf {
    //! Chains read from a URDF (`cyclik-urdf`).
    pub use cyclik_urdf::{ChainOptions, Robot, UrdfError, UrdfErrorKind};
}

pub mod periodic {
    //! The method as free functions over any [`Problem`]:
    //! shots, searches, sweeps, extremals, the fully periodic optimum, the
    //! motions inside joint limits, and their costs, tasks and options
    //! (`cyclik-periodic`). The command line and Python call them through
    //! [`Algorithms`](crate::Algorithms), compiled once in this crate.
    #[allow(deprecated)]
    pub use cyclik_periodic::JointLimits;
    pub use cyclik_periodic::{
        Basis, Circle, Closed, Cost, Ellipse, Extremal, ExtremalMethod, ExtremalOptions,
        ExtremalSearch, FLAT_PROBES, InstructionSet, JointBounds, Kinetic, LimitArc, LimitPenalty,
        Metric, NegManipulability, PeriodicError, PeriodicOptions, PeriodicReached,
        PeriodicSolution, PeriodicWithin, PeriodicWithinOptions, PostureCost, Problem,
        ProblemBuilder, SearchMethod, SearchOptions, Shot, ShotOptions, Side, Solution, Spline,
        Start, Stationary, StationaryKind, Stop, SweepSample, Task, VelocityNorm, WeightedVelocity,
        WithinOptions, WithinReached, WithinSolution, accel_within, closing_h_tol, default_h_tol,
        drift, extremals, human, human_vec, lane_instruction_set, linspace, linspace_at,
        local_motion, path_integral, repeat_solution, search_extremals, shoot, shoot_from,
        shoot_sensitive, shot_within, solve_closed, solve_gradient, solve_newton,
        solve_newton_closed, solve_periodic, solve_periodic_global, solve_periodic_within,
        solve_within, sweep, trajectory, trajectory_within,
    };
}

pub mod paths {
    //! The paths a problem file can name in space: circles, ellipses,
    //! splines through waypoints, with the orientation held or following
    //! them, and the waypoint files they are read from.
    pub use crate::files::{
        Waypoints3, read_waypoints, read_waypoints_of, read_waypoints_space, read_waypoints3,
    };
    pub use crate::path::{Orientation, Path, Position3, SpacePath};
    pub use cyclik_periodic::{Circle3, Ellipse3, HoldOrientation, OrientationSpline, Spline3};
}

pub mod sampling {
    //! A solved motion sampled in time, its period, and the ROS 2
    //! `trajectory_msgs/JointTrajectory` it is written as.
    pub use crate::joint_trajectory::{
        JointSample, JointTrajectory, JointTrajectoryPoint, RosHeader, RosTime,
    };
    pub use crate::motion::{
        MotionSample, sample_intervals, sample_motion, sample_motion_with, sample_time,
        sample_times, samples_at, samples_at_with,
    };
    pub use crate::period::Period;
}

pub mod bounds {
    //! Joint limits and rate limits: a motion's true peak violation, the
    //! least-cost motion inside the limits, the shortest period the rate
    //! limits allow, and the range of μ the velocity limits give.
    pub use crate::limits::OutsideLimits;
    pub use crate::peaks::{PEAK_SAMPLES, max_limit_violation, max_limit_violation_with};
    pub use crate::range::{manipulability_range, mu_range};
    pub use crate::respect::{
        ActiveLimit, FromOtherExtremal, PeriodicRespected, Respected, SolveRespected, TOUCH,
        active_limits, arcs_line, respect_limits, respect_periodic, respect_solve, within_shot,
    };
    pub use crate::timing::{Binding, MinPeriod, RateLimits, min_period, min_period_with};
}

// the former root paths of everything in the modules above
#[doc(hidden)]
pub use crate::{
    bounds::*, dynamics::*, kinematics::*, ode::*, paths::*, periodic::*, sampling::*, urdf::*,
};
#[doc(hidden)]
pub use output::Output;
#[doc(hidden)]
pub use output::write_atomic;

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

#[cfg(test)]
mod tests {
    use std::any::TypeId;

    /// Every name the root held before it was narrowed to its door (176 of
    /// them) is still there: a name dropped fails to compile.
    #[allow(unused_imports, deprecated)]
    mod former_root {
        use crate::{
            ActiveLimit, Algorithms, AnyChain, AnyMetric, ArmView, Basis, Binding, Chain,
            ChainOptions, ChainVisitor, Cholesky, Circle, Circle3, Closed, Cost, CostKind,
            DynamicsError, Ellipse, Ellipse3, Extremal, ExtremalOptions, FromOtherExtremal,
            HoldOrientation, Inertia, Inspection, InstructionSet, Integrator, Jacobian,
            JointBounds, JointLimits, JointSample, JointTrajectory, JointTrajectoryPoint,
            KinematicsError, Kinetic, LimitArc, LimitPenalty, LimitsMode, LinkFrames, MAX_DOF,
            MAX_TASK, Method, Metric, MinPeriod, MotionSample, MuRange, NegManipulability,
            OdeError, Options, Orientation, OrientationSpline, Output, OutsideLimits, PEAK_SAMPLES,
            POSTURE_A, Path, Period, PeriodicError, PeriodicOptions, PeriodicReached,
            PeriodicRespected, PeriodicSolution, PeriodicWithin, PeriodicWithinOptions,
            PlanarChain, PointMasses, Position3, PostureCost, Problem, ProblemBuilder, ProblemSpec,
            Projection, RangeSource, RateLimits, Real, Respected, RigidBodies, Robot, RosHeader,
            RosTime, SearchMethod, SearchOptions, Shot, ShotOptions, Side, Solution,
            SolveRespected, SpacePath, SpatialChain, SpecProblem, Spline, Spline3, Square, Start,
            StartInfo, StartSource, Stationary, StationaryKind, Stats, Stop, SweepSample, TOUCH,
            Task, TaskKinematics, TaskSpace, TaskSpaceKind, TaskVector, UrdfError, UrdfErrorKind,
            Vector, VelocityNorm, Waypoints, Waypoints3, WeightedVelocity, WithinOptions,
            WithinReached, WithinSolution, accel_within, active_limits, arcs_line, check_len_of,
            closing_h_tol, default_h_tol, drift, extremals, human, human_vec, lane_instruction_set,
            linspace, linspace_at, local_motion, manipulability, manipulability_range,
            max_limit_violation, max_limit_violation_with, min_period, min_period_with, mu_range,
            null_basis, path_integral, pinv_apply, project_onto, read_waypoints, read_waypoints_of,
            read_waypoints_space, read_waypoints3, repeat_solution, respect_limits,
            respect_periodic, respect_solve, sample_intervals, sample_motion, sample_motion_with,
            sample_time, sample_times, samples_at, samples_at_with, seek, shoot, shoot_from,
            shoot_sensitive, shot_within, solve_closed, solve_gradient, solve_newton,
            solve_newton_closed, solve_periodic, solve_periodic_global, solve_periodic_within,
            solve_within, sweep, trajectory, trajectory_within, within_shot, wrap_angle,
            write_atomic,
        };
    }

    /// Code written against the former root paths compiles, and each names
    /// the same item as its module's path.
    #[test]
    fn the_former_root_paths_name_the_modules_items() {
        assert_eq!(
            crate::linspace(0.0, 1.0, 5),
            crate::periodic::linspace(0.0, 1.0, 5)
        );
        assert_eq!(crate::human(0.125), crate::periodic::human(0.125));
        assert_eq!(crate::PEAK_SAMPLES, crate::bounds::PEAK_SAMPLES);
        assert_eq!(crate::MAX_DOF, crate::kinematics::MAX_DOF);
        assert_eq!(
            TypeId::of::<crate::JointTrajectory>(),
            TypeId::of::<crate::sampling::JointTrajectory>()
        );
        assert_eq!(
            TypeId::of::<crate::Circle3>(),
            TypeId::of::<crate::paths::Circle3>()
        );
        assert_eq!(
            TypeId::of::<crate::RigidBodies>(),
            TypeId::of::<crate::dynamics::RigidBodies>()
        );
        assert_eq!(
            TypeId::of::<crate::Integrator>(),
            TypeId::of::<crate::ode::Integrator>()
        );
        assert_eq!(
            TypeId::of::<crate::UrdfError>(),
            TypeId::of::<crate::urdf::UrdfError>()
        );
        assert_eq!(
            TypeId::of::<crate::Output>(),
            TypeId::of::<crate::output::Output>()
        );
    }
}
