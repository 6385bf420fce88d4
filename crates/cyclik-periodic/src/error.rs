//! The errors of the periodic crate: bad problems and failed shots.

use crate::{human, human_vec};
use cyclik_dynamics::DynamicsError;
use cyclik_kinematics::KinematicsError;
use cyclik_ode::OdeError;
use thiserror::Error;

/// Errors of the periodic crate. Indices in payloads are 1-based.
#[derive(Error, Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum PeriodicError {
    /// From the kinematics.
    #[error(transparent)]
    Kinematics(#[from] KinematicsError),
    /// [`crate::Problem::map_chain`] was given a chain that is not the same arm.
    #[error(
        "the wrapped chain differs from the problem's in its {what}: map_chain must wrap the same arm"
    )]
    ChainChanged {
        /// what differs: "degrees of freedom", "task dimension", "reach" or "forward kinematics"
        what: &'static str,
    },
    /// From the dynamics.
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
    /// A value out of range (printed as a person reads it: 1e300, not 300
    /// digits).
    #[error("{what} is {}, it must be {want}", shown(*.value))]
    BadValue {
        /// which input
        what: &'static str,
        /// its value
        value: f64,
        /// what it must be
        want: &'static str,
    },
    /// A count out of range.
    #[error("{what} is {value}, it must be {want}")]
    BadCount {
        /// which input
        what: &'static str,
        /// its value
        value: usize,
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
    /// Two consecutive waypoints coincide.
    #[error("waypoint {index} repeats the one before it: consecutive waypoints must differ")]
    RepeatedWaypoint {
        /// 1-based index of the repeated waypoint
        index: usize,
    },
    /// A waypoint's orientation turns too far from the first waypoint's.
    #[error(
        "the orientation of waypoint {index} turns {turn} rad from the first waypoint's, at most {max} rad (just under π, where the spline's logarithm is unique): split the loop, or give orientations closer to the first"
    )]
    TurnTooLarge {
        /// 1-based waypoint
        index: usize,
        /// ‖log(R₀ᵀRₖ)‖
        turn: f64,
        /// the most it may turn
        max: f64,
    },
    /// The path leaves the arm's workspace.
    #[error(
        "the path leaves the workspace at t = {} (x = {}): the arm cannot reach it; move or shrink the path",
        human(*.t), human_vec(.x)
    )]
    Unreachable {
        /// the first time sampled out of reach
        t: f64,
        /// the task point there
        x: Vec<f64>,
    },
    /// No start posture was given to the builder.
    #[error("no start posture: give q0, {dof} joint values on the path's start")]
    MissingStart {
        /// n, the values needed
        dof: usize,
    },
    /// The start posture is too far from x(t0) to be a rounding of a point on it.
    #[error(
        "the start posture puts the tip at {}, {} from the path start {} (allowed {}): give a posture whose tip is at the path start",
        human_vec(.tip), human(*.residual), human_vec(.start), human(*.limit)
    )]
    OffPath {
        /// ‖x(t0) − f(q0)‖
        residual: f64,
        /// the allowed residual, a fraction of the reach
        limit: f64,
        /// f(q0): where the given posture puts the tip
        tip: Vec<f64>,
        /// x(t0): where the path starts
        start: Vec<f64>,
    },
    /// The start posture is singular.
    #[error("start posture {} is singular (manipulability {})", human_vec(.q), human(*.w))]
    SingularStart {
        /// the projected posture
        q: Vec<f64>,
        /// its manipulability
        w: f64,
    },
    /// The motion met a singular posture.
    #[error(
        "the motion meets a singular posture at t = {} (q = {}, manipulability {})",
        human(*.t), human_vec(.q), human(*.w)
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
    /// A fixed-step integrator was chosen for shots that must meet a tolerance.
    #[error(
        "shots are integrated to a tolerance: choose an adaptive method (DOP853, DOPRI5), not fixed-step RK4"
    )]
    FixedStepMethod,
    /// A method that needs a scalar μ on an arm with more redundancy.
    #[error("{what} needs redundancy 1 (a scalar mu); this arm has redundancy {redundancy}")]
    NotScalar {
        /// the method
        what: &'static str,
        /// n − m
        redundancy: usize,
    },
    /// No seed of the global periodic search converged.
    #[error(
        "no periodic solution converged from {seeds} seeds on the self-motion manifold (least residual reached {best:e})"
    )]
    NoPeriodicSolution {
        /// seeds tried
        seeds: usize,
        /// the least ½‖G‖² any seed reached (∞ when every seed failed)
        best: f64,
    },
}

impl PeriodicError {
    /// Whether this error is a failure of the motion or of a search (exit 1
    /// on the command line) rather than bad input (exit 2).
    pub fn is_search_failure(&self) -> bool {
        matches!(
            self,
            PeriodicError::SingularOnPath { .. }
                | PeriodicError::Integration { .. }
                | PeriodicError::NoPeriodicSolution { .. }
        )
    }
}

/// A value in a message: NaN and infinities by name, a finite one as a
/// person reads it ([`crate::human`]: 1e300, not 300 digits).
fn shown(v: f64) -> String {
    if v.is_finite() {
        crate::human(v)
    } else {
        format!("{v}")
    }
}
