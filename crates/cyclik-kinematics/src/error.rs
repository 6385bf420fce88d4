//! The errors of the kinematics crate.

use crate::placement::UNIT_TOL;
use crate::vec3::V3;
use thiserror::Error;

/// Errors of the kinematics crate. Indices in payloads are 1-based, as
/// people count links and joints.
#[derive(Error, Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum KinematicsError {
    /// A chain needs at least one link.
    #[error("the chain has no links: give at least one link length")]
    EmptyChain,
    /// More links than the fixed-size path holds.
    #[error("the chain has {links} links, at most {max} are supported")]
    TooManyLinks {
        /// links given
        links: usize,
        /// the limit, [`crate::MAX_DOF`]
        max: usize,
    },
    /// A link length is not a finite positive number.
    #[error("link length {link} is {value}, it must be finite and positive")]
    BadLength {
        /// 1-based link number
        link: usize,
        /// the offending value
        value: f64,
    },
    /// A vector has the wrong number of entries.
    #[error("{what} has {got} entries, expected {expected}")]
    WrongLength {
        /// which vector
        what: &'static str,
        /// entries needed
        expected: usize,
        /// entries given
        got: usize,
    },
    /// A value that must be finite is not.
    #[error("{what} entry {entry} is {value}, it must be finite")]
    NonFinite {
        /// which vector
        what: &'static str,
        /// 1-based entry
        entry: usize,
        /// the value
        value: f64,
    },
    /// The Jacobian is (numerically) singular.
    #[error(
        "the Jacobian is singular: det(JJᵀ) ratio {ratio:e} is below {limit:e} (manipulability {w:e})"
    )]
    Singular {
        /// det Ĝ, the determinant of JJᵀ equilibrated unit by unit
        /// ([`crate::SINGULAR_RATIO`]; det(JJᵀ)/(tr(JJᵀ)/m)^m in one unit)
        ratio: f64,
        /// [`crate::SINGULAR_RATIO`]
        limit: f64,
        /// manipulability √det(JJᵀ)
        w: f64,
    },
    /// A weighting matrix is not positive definite.
    #[error("the weighting matrix is not positive definite (pivot {pivot} is {value:e})")]
    NotPositiveDefinite {
        /// 1-based pivot that failed
        pivot: usize,
        /// its value before the square root
        value: f64,
    },
    /// The chain is not redundant for this task.
    #[error("the chain has {dof} joints for a {task}-dimensional task: it is not redundant")]
    NotRedundant {
        /// n
        dof: usize,
        /// m
        task: usize,
    },
    /// The projection onto a task point did not converge.
    #[error(
        "projection onto the task point stalled at residual {residual:e} after {iterations} iterations"
    )]
    ProjectionFailed {
        /// ‖x − f(q)‖ reached
        residual: f64,
        /// iterations made
        iterations: usize,
    },
    /// The search for a posture on a task point from a seed stalled.
    #[error(
        "no posture found on the task point from the seed: the closest posture reached is {residual:e} from it (task-space residual) after {iterations} steps; give another seed, or move the task point within reach"
    )]
    SeekStalled {
        /// ‖x ⊖ f(q)‖ reached
        residual: f64,
        /// steps accepted
        iterations: usize,
        /// the closest posture reached (n entries used)
        q: crate::Vector,
    },
    /// The SVD of faer failed to converge.
    #[error("the SVD of the Jacobian did not converge")]
    Svd,
}

/// Checks that a slice has the length a chain expects and finite entries.
pub fn check_len(what: &'static str, v: &[f64], expected: usize) -> Result<(), KinematicsError> {
    if v.len() != expected {
        return Err(KinematicsError::WrongLength {
            what,
            expected,
            got: v.len(),
        });
    }
    if let Some((i, &value)) = v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
        return Err(KinematicsError::NonFinite {
            what,
            entry: i + 1,
            value,
        });
    }
    Ok(())
}

/// Errors of [`crate::SpatialChain::new`]. Joints are named 1-based.
#[derive(Error, Debug, Clone, PartialEq)]
pub enum SpatialError {
    /// A chain needs at least one moving joint.
    #[error(
        "the chain has no moving joints: give a base and a tip with at least one joint between"
    )]
    NoJoints,
    /// More joints than the fixed-size path holds.
    #[error("the chain has {joints} moving joints, at most {max} are supported")]
    TooManyJoints {
        /// joints given
        joints: usize,
        /// [`crate::MAX_DOF`]
        max: usize,
    },
    /// An axis is not a unit vector.
    #[error("the axis of joint {joint} is {axis:?}, it must be a unit vector (normalise it)")]
    BadAxis {
        /// 1-based joint
        joint: usize,
        /// the axis given
        axis: V3<f64>,
    },
    /// A placement rotation is not orthonormal.
    #[error(
        "the placement of {what} is not a rotation: |RᵀR − I| reaches {defect:e} (limit {UNIT_TOL:e})"
    )]
    NotRotation {
        /// "joint 3" or "the tip"
        what: String,
        /// the largest entry of |RᵀR − I|
        defect: f64,
    },
    /// A number is NaN or infinite.
    #[error("the placement or axis of {what} is not finite")]
    NonFinite {
        /// "joint 3" or "the tip"
        what: String,
    },
    /// A coupling ([`crate::Spatial::with_coupling`]) of another number of joints.
    #[error("the coupling maps {coupling} joints, the chain has {joints}")]
    CouplingJoints {
        /// the coupling's joints
        coupling: usize,
        /// the chain's joints
        joints: usize,
    },
}
