//! Dynamics of serial chains: what a kinetic-energy cost needs.
//!
//! Everything about mass lives here. An [`Inertia`] turns the link frames of
//! a chain ([`Chain::link_frames_in`]) into the inertia matrix M(q) and the
//! Coriolis/centrifugal vector V(q, q̇) = C(q, q̇)q̇, in any [`Real`] scalar, on
//! fixed arrays, without allocation: the hot path of the Euler–Lagrange
//! right-hand side. [`PointMasses`] is the paper's model, a point mass at the
//! end of each link (it gives no values; cyclik takes unit masses by
//! default). With link-point Jacobians Jᵢ = ∂pᵢ/∂q the kinetic energy is
//! T = ½ Σ mᵢ‖ṗᵢ‖² = ½q̇ᵀMq̇ with
//!
//! - the inertia matrix M(q) = Σ mᵢ JᵢᵀJᵢ (symmetric positive definite);
//! - V(q, q̇) = Σ mᵢ Jᵢᵀ(J̇ᵢq̇), equal to Ṁq̇ − ∂/∂q(½q̇ᵀMq̇) (the V_cc of the
//!   paper's eq. 10–11);
//! - the Coriolis matrix C(q, q̇) = Σ mᵢ JᵢᵀJ̇ᵢ, with V = Cq̇ and Ṁ − 2C skew;
//! - the gravity vector G(q) = −Σ mᵢ Jᵢᵀ g.
//!
//! [`Cholesky`] solves with M on the same arrays.
//!
//! ```
//! use cyclik_kinematics::PlanarChain;
//! use cyclik_dynamics::{Cholesky, PointMasses};
//! let arm = PlanarChain::new(&[3.0, 2.5, 2.0]).unwrap();
//! let masses = PointMasses::new(&arm, &[1.0, 1.0, 1.0]).unwrap();
//! let q = [0.3, -0.8, 1.2];
//! let m = masses.inertia(&arm, &q);
//! let chol = Cholesky::factor(&m, 3).unwrap();
//! let mut b = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
//! chol.solve_in_place(&mut b);
//! ```
//!
//! Architecture invariant: dynamics depends on kinematics only, through the
//! [`Chain`] trait; it knows nothing of time, tasks or costs.
#![deny(missing_docs)]

mod cholesky;
mod point;
mod rigid;

pub use cholesky::Cholesky;
pub use point::PointMasses;
pub use rigid::{
    BodySpec, INERTIA_TOL, InertiaDefect, RigidBodies, RigidBodyError, check_body, check_inertia,
};

use cyclik_kinematics::{Chain, MAX_DOF, Real, Square, TaskKinematics};
use thiserror::Error;

/// Errors of the dynamics crate. Indices are 1-based.
#[derive(Error, Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum DynamicsError {
    /// One mass per link is needed.
    #[error("{got} masses given for {expected} links: give one mass per link")]
    WrongCount {
        /// links of the chain
        expected: usize,
        /// masses given
        got: usize,
    },
    /// A mass is not a finite positive number.
    #[error("mass {link} is {value}, it must be finite and positive")]
    BadMass {
        /// 1-based link number
        link: usize,
        /// the offending value
        value: f64,
    },
    /// A rigid-body model that is not valid.
    #[error(transparent)]
    Rigid(#[from] RigidBodyError),
    /// The mass model needs body frames the chain does not give.
    #[error(
        "this mass model needs the chain's body frames (joint axes and body rotations), which this chain does not give: use point masses"
    )]
    NoBodyFrames,
    /// The mass model's joints follow other coordinates than the chain's
    /// (a coupling, URDF's `<mimic>`, on one and not the other).
    #[error(
        "the chain has {chain} coordinates, the mass model {model}: give both the same coupling of joints to coordinates"
    )]
    Coordinates {
        /// the chain's coordinates
        chain: usize,
        /// the mass model's
        model: usize,
    },
    /// Point masses on a chain whose joints are not all its coordinates.
    #[error(
        "point masses need a chain whose joints are its coordinates ({links} links, {dof} coordinates): use rigid bodies"
    )]
    CoupledLinks {
        /// the chain's links (one per joint)
        links: usize,
        /// its coordinates
        dof: usize,
    },
    /// The matrix to factor is not positive definite.
    #[error("the inertia matrix is not positive definite (pivot {pivot} is {value:e})")]
    NotPositiveDefinite {
        /// the first failing pivot, 1-based
        pivot: usize,
        /// its value before the square root
        value: f64,
    },
}

/// A mass model of a chain: M(q) and V(q, q̇), with the task kinematics
/// from the same pass over the chain.
///
/// Implement it for a mass model of your own; the periodic crate's kinetic
/// cost takes any `Inertia`.
pub trait Inertia: Send + Sync + std::fmt::Debug {
    /// Checks that the model fits the chain (one body per joint, and what
    /// the model needs from the chain).
    fn check<C: Chain>(&self, chain: &C) -> Result<(), DynamicsError>;
    /// The task kinematics (J, J̇q̇, and x as far as `Chain::motion_in`
    /// gives it: the right-hand side needs no x) at (q, q̇), with M(q)
    /// (symmetric, n×n) and V(q, q̇) = C(q, q̇)q̇ written into the caller's
    /// `m` and `v`, which arrive zero.
    fn evaluate_in<C: Chain, T: Real>(
        &self,
        chain: &C,
        q: &[T],
        qd: &[T],
        m: &mut Square<T>,
        v: &mut [T; MAX_DOF],
    ) -> TaskKinematics<T>;
}

/// Rigid bodies take the chain's body frames: CRBA for M, RNEA for V, and
/// the task kinematics from the same frames.
impl Inertia for RigidBodies {
    fn check<C: Chain>(&self, chain: &C) -> Result<(), DynamicsError> {
        let zero = [0.0; MAX_DOF];
        let Some(f) = chain.body_frames_in(&zero[..chain.dof()]) else {
            return Err(DynamicsError::NoBodyFrames);
        };
        // a body per joint, and q̇ the chain's coordinates
        if self.len() != f.joints {
            return Err(DynamicsError::WrongCount {
                expected: f.joints,
                got: self.len(),
            });
        }
        if self.dof() != chain.dof() {
            return Err(DynamicsError::Coordinates {
                chain: chain.dof(),
                model: self.dof(),
            });
        }
        Ok(())
    }
    // a call, not inlined: CRBA and RNEA are long, and inlined into every
    // right-hand side that might take them they slow the velocity-norm path
    #[inline(never)]
    fn evaluate_in<C: Chain, T: Real>(
        &self,
        chain: &C,
        q: &[T],
        qd: &[T],
        m: &mut Square<T>,
        v: &mut [T; MAX_DOF],
    ) -> TaskKinematics<T> {
        // `check` made sure the chain has frames; an empty carrier otherwise
        let f = chain
            .body_frames_in(q)
            .unwrap_or_else(|| cyclik_kinematics::Frames::empty(chain.dof()));
        // J and J̇q̇: what the right-hand side needs of the task kinematics
        let k = chain.motion_with_frames_in(&f, q, qd);
        (*m, *v) = self.mass_and_bias_in(&f, qd);
        k
    }
}
