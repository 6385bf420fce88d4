//! Kinematics of serial chains, for the redundancy resolution of cyclik.
//!
//! A chain maps joint angles q ∈ Rⁿ to a task point x = f(q) ∈ Rᵐ with n > m.
//! Everything a redundancy-resolution method needs from the geometry lives here:
//! the [`Chain`] trait (x, J = ∂f/∂q and J̇q̇ in one pass, the link points for
//! the dynamics), an orthonormal basis N of the null space of J
//! ([`null_basis`]), the pseudo-inverses J⁺ and J_M⁺, the manipulability
//! w = √det(JJᵀ), the projection of a posture onto a task point, and the one
//! home of the workspace's small dense linear algebra ([`linalg`]).
//!
//! A chain is written once over a scalar type [`Real`]: `f64` on the hot path,
//! the dual numbers [`Dual`] for exact directional derivatives. The per-step
//! hot path works on fixed-capacity arrays ([`Vector`], [`Jacobian`]) with a
//! runtime length: no allocation, static dispatch. [faer] is used where sizes
//! are general and speed does not matter: the SVD of [`null_basis_svd`]
//! (once per shot) and the Newton steps ([`linalg::solve_dense`]).
//!
//! ```
//! use cyclik_kinematics::{Chain, PlanarChain, null_basis, manipulability};
//! let arm = PlanarChain::new(&[3.0, 2.5, 2.0]).unwrap();
//! let q = [0.78539528, -0.84882415, -1.31432019];
//! let x = arm.forward(&q);
//! assert!((x[0] - 5.0).abs() < 1e-6 && x[1].abs() < 1e-6);
//! let j = arm.jacobian(&q);
//! let n = null_basis(&j).unwrap();
//! assert!((n.col(0)[0] - 0.317381).abs() < 1e-3);
//! assert!((manipulability(&j) - 15.2385).abs() < 1e-3);
//! ```
//!
//! Architecture invariant: kinematics knows nothing of time, tasks, costs or
//! masses. It answers questions about one posture (and one joint velocity).
#![deny(missing_docs)]

mod chain;
mod coupling;
mod duals;
mod error;
mod frames;
mod jacobian;
mod lanes;
pub mod linalg;
mod null;
mod pinv;
mod placement;
mod planar;
mod project;
mod real;
mod seek;
mod so3;
mod spatial;
mod spatial_chain;
mod tip;
mod tool_axis;
mod trig;
pub mod vec3;

pub use chain::{ArmView, Chain, ChainVisitor, LinkFrames, TaskKinematics};
pub use coupling::{Coupling, CouplingError, Follow};
pub use duals::Duals;
pub use error::{KinematicsError, check_len};
pub use frames::{Frames, JointKind};
pub use jacobian::{Jacobian, NullBasis, POINT_ROWS};
pub use lanes::Lanes;
pub use linalg::{RowUnits, SINGULAR_RATIO, Square, wrap_angle};
pub use null::{null_basis, null_basis_svd};
pub use pinv::{
    check_regular, manipulability, manipulability_in, pinv, pinv_apply, pinv_apply_in,
    pinv_apply_sized, regular_solve_gram_in_place, solve_gram_in_place, weighted_pinv,
};
pub use planar::{Planar, PlanarChain};
pub use project::{PROJECTION_MAX_ITER, PROJECTION_TOL, Projection, project_onto};
pub use real::{Dual, Real};
pub use seek::{SEEK_MAX_STEP, SEEK_MAX_TRIALS, seek};
pub use so3::{exp_so3, exp_so3_rates, log_so3};
pub use spatial::{
    JointSpec, Placement, Spatial, SpatialChain, SpatialError, TaskSpace, ToolAxis, UNIT_TOL,
};
pub use tip::Tip;
pub use trig::{sin_cos, sin_cos_lanes};

/// Largest number of joints the fixed-size path supports.
pub const MAX_DOF: usize = 8;
/// Largest task dimension the fixed-size path supports (a 6-D pose).
pub const MAX_TASK: usize = 6;

/// A joint-space vector with room for [`MAX_DOF`] entries; the chain's `dof()`
/// says how many are used, the rest stay zero.
pub type Vector = [f64; MAX_DOF];
/// A task-space vector with room for [`MAX_TASK`] entries.
pub type TaskVector = [f64; MAX_TASK];
