//! Point-mass dynamics of a serial chain: what a kinetic-energy cost needs.
//!
//! The paper puts a point mass at the end of each link and gives no values;
//! cyclik takes unit masses by default (SPEC §4). With link-end positions pᵢ(q)
//! and Jacobians Jᵢ = ∂pᵢ/∂q the kinetic energy is T = ½ Σ mᵢ‖ṗᵢ‖² = ½q̇ᵀMq̇ with
//!
//! - the inertia matrix M(q) = Σ mᵢ JᵢᵀJᵢ (symmetric positive definite);
//! - the Coriolis/centrifugal vector V(q, q̇) = Σ mᵢ Jᵢᵀ(J̇ᵢq̇), equal to
//!   Ṁq̇ − ∂/∂q(½q̇ᵀMq̇) (the V_cc of the paper's eq. 10–11);
//! - the Coriolis matrix C(q, q̇) = Σ mᵢ JᵢᵀJ̇ᵢ, with V = Cq̇ and Ṁ − 2C skew;
//! - the gravity vector G(q) = −Σ mᵢ Jᵢᵀ g.
//!
//! [`PointMasses::inertia_and_coriolis`] is the hot path of the Euler–Lagrange
//! right-hand side: one call to [`Chain::link_frames`], fixed arrays, no
//! allocation. [`Cholesky`] solves with M on the same arrays.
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

mod rigid;
pub use rigid::{
    BodySpec, INERTIA_TOL, InertiaDefect, RigidBodies, RigidBodyError, check_body, check_inertia,
};

use cyclik_kinematics::{
    Chain, MAX_DOF, MAX_TASK, Real, Square, Vector, cholesky_in_place, cholesky_solve_in_place,
};
use thiserror::Error;

/// Errors of the dynamics crate.
#[derive(Error, Debug, Clone, PartialEq)]
pub enum DynamicsError {
    /// One mass per link is needed.
    #[error("{got} masses given for {expected} links")]
    WrongCount {
        /// links of the chain
        expected: usize,
        /// masses given
        got: usize,
    },
    /// A mass is not a finite positive number.
    #[error("mass {index} is {value}, it must be finite and positive")]
    BadMass {
        /// 0-based link index
        index: usize,
        /// the offending value
        value: f64,
    },
    /// The matrix to factor is not positive definite.
    #[error("the inertia matrix is not positive definite (pivot {pivot})")]
    NotPositiveDefinite {
        /// the first failing pivot, 0-based
        pivot: usize,
    },
}

/// Point masses at the link ends.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointMasses {
    links: usize,
    m: [f64; MAX_DOF],
}

impl PointMasses {
    /// One finite positive mass per link of `chain`.
    pub fn new<C: Chain + ?Sized>(chain: &C, masses: &[f64]) -> Result<Self, DynamicsError> {
        if masses.len() != chain.links() {
            return Err(DynamicsError::WrongCount {
                expected: chain.links(),
                got: masses.len(),
            });
        }
        let mut m = [0.0; MAX_DOF];
        for (i, &v) in masses.iter().enumerate() {
            if !(v.is_finite() && v > 0.0) {
                return Err(DynamicsError::BadMass { index: i, value: v });
            }
            m[i] = v;
        }
        Ok(Self {
            links: masses.len(),
            m,
        })
    }

    /// Unit masses, one per link (the paper's example).
    pub fn unit<C: Chain + ?Sized>(chain: &C) -> Self {
        let mut m = [0.0; MAX_DOF];
        m[..chain.links()].fill(1.0);
        Self {
            links: chain.links(),
            m,
        }
    }

    /// The masses.
    pub fn masses(&self) -> &[f64] {
        &self.m[..self.links]
    }

    /// M(q) = Σ mᵢ JᵢᵀJᵢ.
    pub fn inertia<C: Chain>(&self, chain: &C, q: &[f64]) -> Square {
        let zero = [0.0; MAX_DOF];
        self.inertia_and_coriolis(chain, q, &zero[..chain.dof()]).0
    }

    /// V(q, q̇) = Σ mᵢ Jᵢᵀ(J̇ᵢq̇).
    pub fn coriolis<C: Chain>(&self, chain: &C, q: &[f64], qd: &[f64]) -> Vector {
        self.inertia_and_coriolis(chain, q, qd).1
    }

    /// M(q) and V(q, q̇) together: [`Chain::weighted_link_sums_in`] with the
    /// masses as weights.
    #[inline]
    pub fn inertia_and_coriolis<C: Chain>(
        &self,
        chain: &C,
        q: &[f64],
        qd: &[f64],
    ) -> (Square, Vector) {
        self.inertia_and_coriolis_in(chain, q, qd)
    }

    /// The masses as weights for [`Chain::weighted_link_sums_in`].
    pub fn weights(&self) -> &[f64] {
        &self.m[..self.links]
    }

    /// [`PointMasses::inertia_and_coriolis`] in any [`Real`] scalar (exact
    /// directional derivatives with dual numbers).
    #[inline]
    pub fn inertia_and_coriolis_in<T: Real, C: Chain>(
        &self,
        chain: &C,
        q: &[T],
        qd: &[T],
    ) -> ([[T; MAX_DOF]; MAX_DOF], [T; MAX_DOF]) {
        chain.weighted_link_sums_in(self.weights(), q, qd)
    }

    /// The Coriolis matrix C(q, q̇) = Σ mᵢ JᵢᵀJ̇ᵢ: V = Cq̇ and Ṁ − 2C is skew.
    pub fn coriolis_matrix<C: Chain + ?Sized>(&self, chain: &C, q: &[f64], qd: &[f64]) -> Square {
        let n = chain.dof();
        let d = chain.space_dim();
        let mut c = [[0.0; MAX_DOF]; MAX_DOF];
        for i in 0..self.links {
            let jac = chain.link_jacobian(i, q);
            let jd = chain.link_jacobian_dot(i, q, qd);
            for r in 0..n {
                for s in 0..n {
                    let mut acc = 0.0;
                    for k in 0..d {
                        acc += jac.a[k][r] * jd.a[k][s];
                    }
                    c[r][s] += self.m[i] * acc;
                }
            }
        }
        c
    }

    /// Kinetic energy ½ Σ mᵢ‖Jᵢq̇‖² = ½q̇ᵀMq̇.
    pub fn kinetic_energy<C: Chain + ?Sized>(&self, chain: &C, q: &[f64], qd: &[f64]) -> f64 {
        let mut t = 0.0;
        for i in 0..self.links {
            let v = chain.link_jacobian(i, q).mul(qd);
            t += 0.5 * self.m[i] * v.iter().map(|x| x * x).sum::<f64>();
        }
        t
    }

    /// Gravity vector G(q) = ∂U/∂q for U = −Σ mᵢ g·pᵢ, with `g` the
    /// gravitational acceleration in the chain's space (e.g. (0, −9.81)).
    pub fn gravity<C: Chain + ?Sized>(&self, chain: &C, q: &[f64], g: &[f64]) -> Vector {
        let mut out = [0.0; MAX_DOF];
        let mut gv = [0.0; MAX_TASK];
        for k in 0..chain.space_dim() {
            gv[k] = -g[k];
        }
        for i in 0..self.links {
            let t = chain.link_jacobian(i, q).mul_t(&gv);
            for r in 0..chain.dof() {
                out[r] += self.m[i] * t[r];
            }
        }
        out
    }
}

/// A Cholesky factor M = LLᵀ on the fixed-size path, in any [`Real`] scalar.
#[derive(Clone, Copy, Debug)]
pub struct Cholesky<T = f64> {
    n: usize,
    l: [[T; MAX_DOF]; MAX_DOF],
}

impl<T: Real> Cholesky<T> {
    /// Factors the leading n×n block of a symmetric positive definite matrix.
    #[inline]
    pub fn factor(m: &[[T; MAX_DOF]; MAX_DOF], n: usize) -> Result<Self, DynamicsError> {
        let mut l = *m;
        if !cholesky_in_place(&mut l, n) {
            let pivot = (0..n).find(|&i| !(l[i][i].re() > 0.0)).unwrap_or(0);
            return Err(DynamicsError::NotPositiveDefinite { pivot });
        }
        Ok(Self { n, l })
    }

    /// Overwrites b with M⁻¹b.
    #[inline]
    pub fn solve_in_place(&self, b: &mut [T]) {
        cholesky_solve_in_place(&self.l, self.n, b);
    }
}
