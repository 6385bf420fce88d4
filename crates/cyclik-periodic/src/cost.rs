//! Costs p = ½q̇ᵀMq̇ + ρg(q) (SPEC eq. 1, 6).

use cyclik_dynamics::PointMasses;
use cyclik_kinematics::{Chain, Dual, MAX_DOF, Real, Vector, manipulability};
use std::sync::Arc;

/// The metric of the kinetic part ½q̇ᵀMq̇.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Metric {
    /// M = I: the joint-velocity norm (the paper's eq. 27).
    Velocity,
    /// M = M(q) of point masses at the link ends: the kinetic energy.
    Kinetic(PointMasses),
}

/// A posture term g(q) of the cost, weighted by ρ. g is a cost: ρ > 0 keeps the
/// optimum away from postures where g is large.
pub trait PostureCost: Send + Sync + std::fmt::Debug {
    /// g(q).
    fn value(&self, chain: &dyn Chain, q: &[f64]) -> f64;
    /// g_q = ∂g/∂q. The default is a central difference with step 1e-6
    /// (error about 1e-12 relative to g's second derivative).
    fn gradient(&self, chain: &dyn Chain, q: &[f64]) -> Vector {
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
    fn value(&self, chain: &dyn Chain, q: &[f64]) -> f64 {
        -manipulability(&chain.jacobian(q))
    }
    /// Exact: w = √det(JJᵀ) evaluated in dual numbers seeded along each joint
    /// (a difference quotient here would be differenced again by the
    /// variational equations, and their noise would stall the integrator).
    fn gradient(&self, chain: &dyn Chain, q: &[f64]) -> Vector {
        let n = chain.dof();
        let mut g = [0.0; MAX_DOF];
        for k in 0..n {
            let mut qq = [Dual::default(); MAX_DOF];
            for i in 0..n {
                qq[i] = Dual::new(q[i], if i == k { 1.0 } else { 0.0 });
            }
            let j = chain.jacobian_dual(&qq[..n]);
            let gm = j.gram();
            let det = match j.rows {
                1 => gm[0][0],
                2 => gm[0][0] * gm[1][1] - gm[0][1] * gm[1][0],
                _ => {
                    gm[0][0] * (gm[1][1] * gm[2][2] - gm[1][2] * gm[2][1])
                        - gm[0][1] * (gm[1][0] * gm[2][2] - gm[1][2] * gm[2][0])
                        + gm[0][2] * (gm[1][0] * gm[2][1] - gm[1][1] * gm[2][0])
                }
            };
            g[k] = -det.sqrt().eps;
        }
        g
    }
}

/// g = Σ ((qᵢ − cᵢ)/hᵢ)²: a smooth penalty growing towards the joint limits
/// cᵢ ± hᵢ (equal to 1 per joint at a limit).
#[derive(Clone, Debug, PartialEq)]
pub struct JointLimits {
    /// centres cᵢ of the joint ranges
    pub center: Vec<f64>,
    /// half-ranges hᵢ > 0
    pub half_range: Vec<f64>,
}

impl PostureCost for JointLimits {
    fn value(&self, chain: &dyn Chain, q: &[f64]) -> f64 {
        (0..chain.dof())
            .map(|i| ((q[i] - self.center[i]) / self.half_range[i]).powi(2))
            .sum()
    }
    fn gradient(&self, chain: &dyn Chain, q: &[f64]) -> Vector {
        let mut g = [0.0; MAX_DOF];
        for i in 0..chain.dof() {
            g[i] = 2.0 * (q[i] - self.center[i]) / self.half_range[i].powi(2);
        }
        g
    }
}

/// The whole-path cost r = ∫ ½q̇ᵀMq̇ + ρg(q) dt.
#[derive(Clone, Debug)]
pub struct Cost {
    /// the kinetic part
    pub metric: Metric,
    /// ρ and g, if any
    pub posture: Option<(f64, Arc<dyn PostureCost>)>,
}

impl Cost {
    /// The joint-velocity norm, no posture term.
    pub fn velocity() -> Self {
        Self {
            metric: Metric::Velocity,
            posture: None,
        }
    }
    /// The kinetic energy of the given masses, no posture term.
    pub fn kinetic(masses: PointMasses) -> Self {
        Self {
            metric: Metric::Kinetic(masses),
            posture: None,
        }
    }
    /// Adds ρ·g(q).
    pub fn with_posture(mut self, rho: f64, g: Arc<dyn PostureCost>) -> Self {
        self.posture = Some((rho, g));
        self
    }
    /// A name for reports: "velocity" or "kinetic".
    pub fn name(&self) -> &'static str {
        match self.metric {
            Metric::Velocity => "velocity",
            Metric::Kinetic(_) => "kinetic",
        }
    }
}
