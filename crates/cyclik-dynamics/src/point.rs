//! Point masses at the link ends: the paper's mass model.

use crate::{DynamicsError, Inertia};
use cyclik_kinematics::{Chain, Dual, LinkFrames, MAX_DOF, Real, Square, TaskKinematics, Vector};

/// Point masses at the link points of a chain (one per link).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointMasses {
    links: usize,
    m: [f64; MAX_DOF],
}

impl PointMasses {
    /// One finite positive mass per link of `chain`.
    pub fn new<C: Chain>(chain: &C, masses: &[f64]) -> Result<Self, DynamicsError> {
        let links = chain.dof();
        if masses.len() != links {
            return Err(DynamicsError::WrongCount {
                expected: links,
                got: masses.len(),
            });
        }
        let mut m = [0.0; MAX_DOF];
        for (i, &v) in masses.iter().enumerate() {
            if !(v.is_finite() && v > 0.0) {
                return Err(DynamicsError::BadMass {
                    link: i + 1,
                    value: v,
                });
            }
            m[i] = v;
        }
        Ok(Self { links, m })
    }

    /// Unit masses, one per link (the paper's example).
    pub fn unit<C: Chain>(chain: &C) -> Self {
        let mut m = [0.0; MAX_DOF];
        m[..chain.dof()].fill(1.0);
        Self {
            links: chain.dof(),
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

    /// M(q) and V(q, q̇) together.
    #[inline]
    pub fn inertia_and_coriolis<C: Chain>(
        &self,
        chain: &C,
        q: &[f64],
        qd: &[f64],
    ) -> (Square, Vector) {
        let (mut m, mut v) = ([[0.0; MAX_DOF]; MAX_DOF], [0.0; MAX_DOF]);
        chain.kinematics_and_point_sums_in(self.masses(), q, qd, &mut m, &mut v);
        (m, v)
    }

    /// The Coriolis matrix C(q, q̇) = Σ mᵢ JᵢᵀJ̇ᵢ: V = Cq̇ and Ṁ − 2C is skew.
    /// J̇ᵢ is the ε part of Jᵢ evaluated at the dual posture q + εq̇ (exact).
    pub fn coriolis_matrix<C: Chain>(&self, chain: &C, q: &[f64], qd: &[f64]) -> Square {
        let n = chain.dof();
        let mut qq = [Dual::default(); MAX_DOF];
        for i in 0..n {
            qq[i] = Dual::new(q[i], qd[i]);
        }
        let zero = [Dual::default(); MAX_DOF];
        let f = chain.link_frames_in(&qq[..n], &zero[..n]);
        let mut c = [[0.0; MAX_DOF]; MAX_DOF];
        for i in 0..self.links {
            let jac = &f.jac[i];
            for r in 0..n {
                for s in 0..n {
                    let mut acc = 0.0;
                    for k in 0..f.dim {
                        acc += jac.a[k][r].re * jac.a[k][s].eps;
                    }
                    c[r][s] += self.m[i] * acc;
                }
            }
        }
        c
    }

    /// Kinetic energy ½ Σ mᵢ‖Jᵢq̇‖² = ½q̇ᵀMq̇.
    pub fn kinetic_energy<C: Chain>(&self, chain: &C, q: &[f64], qd: &[f64]) -> f64 {
        let f = chain.link_frames_in(q, qd);
        let mut t = 0.0;
        for i in 0..self.links {
            let v = f.jac[i].mul(qd);
            t += 0.5 * self.m[i] * v.iter().map(|x| x * x).sum::<f64>();
        }
        t
    }

    /// Gravity vector G(q) = ∂U/∂q for U = −Σ mᵢ g·pᵢ, with `g` the
    /// gravitational acceleration in the chain's space (e.g. (0, −9.81)).
    pub fn gravity<C: Chain>(&self, chain: &C, q: &[f64], g: &[f64]) -> Vector {
        let zero = [0.0; MAX_DOF];
        let f = chain.link_frames_in(q, &zero[..chain.dof()]);
        let mut out = [0.0; MAX_DOF];
        let mut gv = [0.0; cyclik_kinematics::MAX_TASK];
        for k in 0..f.dim {
            gv[k] = -g[k];
        }
        for i in 0..self.links {
            let t = f.jac[i].mul_t(&gv);
            for r in 0..chain.dof() {
                out[r] += self.m[i] * t[r];
            }
        }
        out
    }
}

impl Inertia for PointMasses {
    fn check<C: Chain>(&self, chain: &C) -> Result<(), DynamicsError> {
        let zero = [0.0; MAX_DOF];
        let n = chain.dof();
        let links = chain.link_frames_in(&zero[..n], &zero[..n]).links;
        if links != n {
            return Err(DynamicsError::CoupledLinks { links, dof: n });
        }
        if self.links != chain.dof() {
            return Err(DynamicsError::WrongCount {
                expected: chain.dof(),
                got: self.links,
            });
        }
        Ok(())
    }

    /// The tip kinematics and M, V in one pass over the chain
    /// ([`Chain::kinematics_and_point_sums_in`] with the masses as weights).
    #[inline(always)]
    fn evaluate_in<C: Chain, T: Real>(
        &self,
        chain: &C,
        q: &[T],
        qd: &[T],
        m: &mut Square<T>,
        v: &mut [T; MAX_DOF],
    ) -> TaskKinematics<T> {
        chain.kinematics_and_point_sums_in(self.masses(), q, qd, m, v)
    }
}

impl PointMasses {
    /// M = Σ mᵢ JᵢᵀJᵢ and V = Σ mᵢ Jᵢᵀ(J̇ᵢq̇) from the link frames
    /// ([`LinkFrames::weighted_sums`] with the masses as weights).
    #[inline(always)]
    pub fn sums_in<T: Real>(&self, f: &LinkFrames<T>) -> (Square<T>, [T; MAX_DOF]) {
        f.weighted_sums(self.masses(), f.jac[0].cols)
    }
}
