//! The costs a problem file can name, as one type.

use cyclik_dynamics::PointMasses;
use cyclik_kinematics::{Chain, Real};
use cyclik_periodic::{Kinetic, Metric, MetricEval, PeriodicError, VelocityNorm};

/// The metrics a problem file or the command line can name. A library user
/// passes any [`Metric`] of their own to `Cost::new` instead.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum AnyMetric {
    /// the joint-velocity norm
    Velocity(VelocityNorm),
    /// the kinetic energy of point masses at the link ends
    Kinetic(Kinetic<PointMasses>),
}

impl Metric for AnyMetric {
    fn name(&self) -> &str {
        match self {
            AnyMetric::Velocity(m) => m.name(),
            AnyMetric::Kinetic(m) => m.name(),
        }
    }
    fn check<C: Chain>(&self, chain: &C) -> Result<(), PeriodicError> {
        match self {
            AnyMetric::Velocity(m) => m.check(chain),
            AnyMetric::Kinetic(m) => m.check(chain),
        }
    }
    #[inline(always)]
    fn evaluate_in<C: Chain, T: Real>(&self, chain: &C, q: &[T], qd: &[T]) -> MetricEval<T> {
        match self {
            AnyMetric::Velocity(m) => m.evaluate_in(chain, q, qd),
            AnyMetric::Kinetic(m) => m.evaluate_in(chain, q, qd),
        }
    }
}
