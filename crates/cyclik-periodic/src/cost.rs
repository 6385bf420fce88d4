//! Costs p = ½q̇ᵀMq̇ + ρg(q) (the paper's eq. 1, 6): a metric for the kinetic
//! part and an optional posture term.

use crate::{PeriodicError, PostureCost};
use cyclik_dynamics::{Inertia, PointMasses};
use cyclik_kinematics::{Chain, MAX_DOF, Real, Square, TaskKinematics};
use std::sync::Arc;

/// What a metric evaluates at (q, q̇): the task kinematics, and M(q) with
/// V(q, q̇) unless M = I.
pub struct MetricEval<T> {
    /// J and J̇q̇ of the task point, and x as far as [`Chain::motion_in`]
    /// gives it (the right-hand side needs no x)
    pub kinematics: TaskKinematics<T>,
    /// M(q) and V(q, q̇) = C(q, q̇)q̇, or `None` for M = I, V = 0
    pub inertia: Option<(Square<T>, [T; MAX_DOF])>,
}

/// The metric M of the kinetic part ½q̇ᵀMq̇ of the cost.
///
/// [`VelocityNorm`] (M = I) and [`Kinetic`] (any [`Inertia`] of
/// `cyclik-dynamics`) are the two the crate ships; implement the trait for a
/// metric of your own.
pub trait Metric: Send + Sync + std::fmt::Debug {
    /// A short name for reports.
    fn name(&self) -> &str;
    /// Checks that the metric fits the chain.
    fn check<C: Chain>(&self, chain: &C) -> Result<(), PeriodicError>;
    /// The task kinematics and M, V at (q, q̇), in one pass over the chain.
    fn evaluate_in<C: Chain, T: Real>(&self, chain: &C, q: &[T], qd: &[T]) -> MetricEval<T>;
}

/// M = I: the joint-velocity norm (the paper's eq. 27).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct VelocityNorm;

impl Metric for VelocityNorm {
    fn name(&self) -> &str {
        "velocity"
    }
    fn check<C: Chain>(&self, _: &C) -> Result<(), PeriodicError> {
        Ok(())
    }
    #[inline(always)]
    fn evaluate_in<C: Chain, T: Real>(&self, chain: &C, q: &[T], qd: &[T]) -> MetricEval<T> {
        MetricEval {
            kinematics: chain.motion_in(q, qd),
            inertia: None,
        }
    }
}

/// M = M(q) of a mass model: the kinetic energy.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Kinetic<I: Inertia = PointMasses>(pub I);

impl<I: Inertia> Metric for Kinetic<I> {
    fn name(&self) -> &str {
        "kinetic"
    }
    fn check<C: Chain>(&self, chain: &C) -> Result<(), PeriodicError> {
        Ok(self.0.check(chain)?)
    }
    #[inline(always)]
    fn evaluate_in<C: Chain, T: Real>(&self, chain: &C, q: &[T], qd: &[T]) -> MetricEval<T> {
        let (kinematics, m, v) = self.0.evaluate_in(chain, q, qd);
        MetricEval {
            kinematics,
            inertia: Some((m, v)),
        }
    }
}

/// The whole-path cost r = ∫ ½q̇ᵀMq̇ + ρg(q) dt.
#[derive(Clone, Debug)]
pub struct Cost<K: Metric = VelocityNorm> {
    metric: K,
    posture: Option<(f64, Arc<dyn PostureCost>)>,
}

impl Cost<VelocityNorm> {
    /// The joint-velocity norm, no posture term.
    pub fn velocity() -> Self {
        Self::new(VelocityNorm)
    }
}

impl<I: Inertia> Cost<Kinetic<I>> {
    /// The kinetic energy of a mass model, no posture term.
    pub fn kinetic(inertia: I) -> Self {
        Self::new(Kinetic(inertia))
    }
}

impl<K: Metric> Cost<K> {
    /// A cost with the given metric and no posture term.
    pub fn new(metric: K) -> Self {
        Self {
            metric,
            posture: None,
        }
    }
    /// Adds ρ·g(q); ρ must be finite.
    pub fn with_posture(
        mut self,
        rho: f64,
        g: Arc<dyn PostureCost>,
    ) -> Result<Self, PeriodicError> {
        crate::task::finite("rho", rho)?;
        self.posture = Some((rho, g));
        Ok(self)
    }
    /// The metric.
    pub fn metric(&self) -> &K {
        &self.metric
    }
    /// ρ and g, if any.
    pub fn posture(&self) -> Option<(f64, &dyn PostureCost)> {
        self.posture.as_ref().map(|(r, g)| (*r, g.as_ref()))
    }
    /// The metric's name: "velocity" or "kinetic" for the shipped ones.
    pub fn name(&self) -> &str {
        self.metric.name()
    }
}
