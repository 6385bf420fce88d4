//! Costs p = ½q̇ᵀMq̇ + ρg(q) (the paper's eq. 1, 6): a metric for the kinetic
//! part and an optional posture term.

use crate::{PeriodicError, PostureCost};
use cyclik_dynamics::{Inertia, PointMasses};
use cyclik_kinematics::{Chain, MAX_DOF, Real, Square, TaskKinematics};
use std::sync::Arc;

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
    /// The task kinematics at (q, q̇) (J, J̇q̇, and x as far as
    /// [`Chain::motion_in`] gives it: the right-hand side needs no x) and,
    /// in the same pass over the chain, M(q) and V(q, q̇) = C(q, q̇)q̇
    /// written into `m` and `v`, which arrive zero. Writing into the
    /// caller's buffers keeps the n×n matrix from being copied at every step.
    fn evaluate_in<C: Chain, T: Real>(
        &self,
        chain: &C,
        q: &[T],
        qd: &[T],
        m: &mut Square<T>,
        v: &mut [T; MAX_DOF],
    ) -> TaskKinematics<T>;
    /// M = I and V = 0 at every posture. The right-hand side then solves
    /// with J⁺ and calls the chain's kinematics alone, never
    /// `evaluate_in`; false by default.
    fn identity(&self) -> bool {
        false
    }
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
    fn evaluate_in<C: Chain, T: Real>(
        &self,
        chain: &C,
        q: &[T],
        qd: &[T],
        m: &mut Square<T>,
        _v: &mut [T; MAX_DOF],
    ) -> TaskKinematics<T> {
        for (i, row) in m.iter_mut().enumerate().take(chain.dof()) {
            row[i] = T::from_f64(1.0);
        }
        chain.motion_in(q, qd)
    }
    #[inline(always)]
    fn identity(&self) -> bool {
        true
    }
}

/// M = W = diag(w), constant: the weighted joint-velocity norm ½q̇ᵀWq̇
/// (V = 0). Weights equal to one give the optimum of [`VelocityNorm`]; a
/// common factor c scales the cost by c and leaves the motion as it is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WeightedVelocity {
    w: [f64; MAX_DOF],
    n: usize,
}

impl WeightedVelocity {
    /// The weights, one per joint, each finite and positive.
    pub fn new(w: &[f64]) -> Result<Self, PeriodicError> {
        if w.is_empty() || w.len() > MAX_DOF {
            return Err(PeriodicError::BadCount {
                what: "weights",
                value: w.len(),
                want: "one weight per joint of the chain",
            });
        }
        let mut out = [0.0; MAX_DOF];
        for (o, &v) in out.iter_mut().zip(w) {
            if !(v.is_finite() && v > 0.0) {
                return Err(PeriodicError::BadValue {
                    what: "weights",
                    value: v,
                    want: "finite and positive",
                });
            }
            *o = v;
        }
        Ok(Self { w: out, n: w.len() })
    }
    /// The weights.
    pub fn weights(&self) -> &[f64] {
        &self.w[..self.n]
    }
}

impl Metric for WeightedVelocity {
    fn name(&self) -> &str {
        "velocity"
    }
    fn check<C: Chain>(&self, chain: &C) -> Result<(), PeriodicError> {
        if self.n != chain.dof() {
            return Err(PeriodicError::Mismatch {
                what: "weights",
                expected: chain.dof(),
                got: self.n,
            });
        }
        Ok(())
    }
    #[inline(always)]
    fn evaluate_in<C: Chain, T: Real>(
        &self,
        chain: &C,
        q: &[T],
        qd: &[T],
        m: &mut Square<T>,
        _v: &mut [T; MAX_DOF],
    ) -> TaskKinematics<T> {
        for (i, row) in m.iter_mut().enumerate().take(self.n) {
            row[i] = T::from_f64(self.w[i]);
        }
        chain.motion_in(q, qd)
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
    fn evaluate_in<C: Chain, T: Real>(
        &self,
        chain: &C,
        q: &[T],
        qd: &[T],
        m: &mut Square<T>,
        v: &mut [T; MAX_DOF],
    ) -> TaskKinematics<T> {
        self.0.evaluate_in(chain, q, qd, m, v)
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
