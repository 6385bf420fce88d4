//! Posture terms g(q) of the cost, weighted by ρ.

use crate::PeriodicError;
use cyclik_kinematics::{ArmView, Dual, MAX_DOF, Vector, manipulability, manipulability_in};

/// A posture term g(q) of the cost, weighted by ρ. g is a cost: ρ > 0 keeps the
/// optimum away from postures where g is large.
pub trait PostureCost: Send + Sync + std::fmt::Debug {
    /// Checks that the term fits an arm of `dof` joints (the problem
    /// builder calls it once).
    fn check(&self, dof: usize) -> Result<(), PeriodicError> {
        let _ = dof;
        Ok(())
    }
    /// g(q).
    fn value(&self, chain: &dyn ArmView, q: &[f64]) -> f64;
    /// g_q = ∂g/∂q. The default is a central difference with step 1e-6
    /// (error about 1e-12 relative to g's second derivative).
    fn gradient(&self, chain: &dyn ArmView, q: &[f64]) -> Vector {
        let n = chain.dof();
        let mut g = [0.0; MAX_DOF];
        let mut qq = [0.0; MAX_DOF];
        qq[..n].copy_from_slice(&q[..n]);
        let h = 1e-6;
        for i in 0..n {
            let v = qq[i];
            qq[i] = v + h;
            let fp = self.value(chain, &qq[..n]);
            qq[i] = v - h;
            let fm = self.value(chain, &qq[..n]);
            qq[i] = v;
            g[i] = (fp - fm) / (2.0 * h);
        }
        g
    }
}

/// g = −w(q) = −√det(JJᵀ): with ρ > 0 it favours manipulable postures.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct NegManipulability;

impl PostureCost for NegManipulability {
    fn value(&self, chain: &dyn ArmView, q: &[f64]) -> f64 {
        -manipulability(&chain.jacobian(q))
    }
    /// Exact: w = √det(JJᵀ) evaluated in dual numbers seeded along each joint
    /// (a difference quotient here would be differenced again by the
    /// variational equations, and their noise would stall the integrator).
    fn gradient(&self, chain: &dyn ArmView, q: &[f64]) -> Vector {
        let n = chain.dof();
        let mut g = [0.0; MAX_DOF];
        for k in 0..n {
            let mut qq = [Dual::default(); MAX_DOF];
            for i in 0..n {
                qq[i] = Dual::new(q[i], if i == k { 1.0 } else { 0.0 });
            }
            let j = chain.jacobian_dual(&qq[..n]);
            g[k] = -manipulability_in(&j).eps;
        }
        g
    }
}

/// g = Σ ((qᵢ − cᵢ)/hᵢ)²: a smooth penalty growing towards the joint limits
/// cᵢ ± hᵢ (equal to 1 per joint at a limit), a [`PostureCost`]. (The limits
/// themselves, a URDF joint's, are `cyclik_urdf::JointLimits`; the hard
/// bounds a motion keeps inside are [`crate::JointBounds`].)
#[derive(Clone, Debug, PartialEq)]
pub struct LimitPenalty {
    center: Vec<f64>,
    half_range: Vec<f64>,
}

/// The former name of [`LimitPenalty`].
#[deprecated(
    since = "0.1.0",
    note = "renamed LimitPenalty (a posture cost); cyclik_urdf::JointLimits is a URDF joint's limits"
)]
pub type JointLimits = LimitPenalty;

impl LimitPenalty {
    /// The penalty for ranges [cᵢ − hᵢ, cᵢ + hᵢ]: finite centres, finite
    /// positive half-ranges, one each per joint.
    pub fn new(center: &[f64], half_range: &[f64]) -> Result<Self, PeriodicError> {
        if center.len() != half_range.len() {
            return Err(PeriodicError::Mismatch {
                what: "joint-limit half-ranges",
                expected: center.len(),
                got: half_range.len(),
            });
        }
        for &c in center {
            crate::task::finite("joint-limit centre", c)?;
        }
        for &h in half_range {
            crate::task::positive("joint-limit half-range", h)?;
        }
        Ok(Self {
            center: center.to_vec(),
            half_range: half_range.to_vec(),
        })
    }
}

impl PostureCost for LimitPenalty {
    fn check(&self, dof: usize) -> Result<(), PeriodicError> {
        if self.center.len() != dof {
            return Err(PeriodicError::Mismatch {
                what: "joint-limit centres",
                expected: dof,
                got: self.center.len(),
            });
        }
        Ok(())
    }
    fn value(&self, chain: &dyn ArmView, q: &[f64]) -> f64 {
        (0..chain.dof())
            .map(|i| ((q[i] - self.center[i]) / self.half_range[i]).powi(2))
            .sum()
    }
    fn gradient(&self, chain: &dyn ArmView, q: &[f64]) -> Vector {
        let mut g = [0.0; MAX_DOF];
        for i in 0..chain.dof() {
            g[i] = 2.0 * (q[i] - self.center[i]) / self.half_range[i].powi(2);
        }
        g
    }
}
