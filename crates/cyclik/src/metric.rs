//! The costs a problem file can name, as one type.

use cyclik_dynamics::{PointMasses, RigidBodies};
use cyclik_kinematics::{Chain, MAX_DOF, Real, Square, TaskKinematics};
use cyclik_periodic::{Kinetic, Metric, PeriodicError, VelocityNorm, WeightedVelocity};

/// The metrics a problem file or the command line can name. A library user
/// passes any [`Metric`] of their own to `Cost::new` instead.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
// unboxed on purpose: built once per problem, read on every step
#[allow(clippy::large_enum_variant)]
pub enum AnyMetric {
    /// the joint-velocity norm
    Velocity(VelocityNorm),
    /// the kinetic energy of point masses at the link ends
    Kinetic(Kinetic<PointMasses>),
    /// the kinetic energy of a URDF's rigid bodies
    Rigid(Kinetic<RigidBodies>),
    /// the weighted joint-velocity norm ½q̇ᵀWq̇ (`weights`)
    Weighted(WeightedVelocity),
}

impl AnyMetric {
    /// The velocity cost: weighted by `weights` when given.
    pub fn velocity(weights: Option<&[f64]>) -> Result<AnyMetric, PeriodicError> {
        Ok(match weights {
            None => AnyMetric::Velocity(VelocityNorm),
            Some(w) => AnyMetric::Weighted(WeightedVelocity::new(w)?),
        })
    }
}

impl Metric for AnyMetric {
    fn name(&self) -> &str {
        match self {
            AnyMetric::Velocity(m) => m.name(),
            AnyMetric::Kinetic(m) => m.name(),
            AnyMetric::Rigid(m) => m.name(),
            AnyMetric::Weighted(m) => m.name(),
        }
    }
    fn check<C: Chain>(&self, chain: &C) -> Result<(), PeriodicError> {
        match self {
            AnyMetric::Velocity(m) => m.check(chain),
            AnyMetric::Kinetic(m) => m.check(chain),
            AnyMetric::Rigid(m) => m.check(chain),
            AnyMetric::Weighted(m) => m.check(chain),
        }
    }
    #[inline(always)]
    fn evaluate_in<C: Chain, T: Real>(
        &self,
        chain: &C,
        q: &[T],
        qd: &[T],
        mm: &mut Square<T>,
        v: &mut [T; MAX_DOF],
    ) -> TaskKinematics<T> {
        match self {
            AnyMetric::Velocity(m) => m.evaluate_in(chain, q, qd, mm, v),
            AnyMetric::Kinetic(m) => m.evaluate_in(chain, q, qd, mm, v),
            AnyMetric::Rigid(m) => m.evaluate_in(chain, q, qd, mm, v),
            AnyMetric::Weighted(m) => m.evaluate_in(chain, q, qd, mm, v),
        }
    }
    #[inline(always)]
    fn identity(&self) -> bool {
        matches!(self, AnyMetric::Velocity(_))
    }
}
