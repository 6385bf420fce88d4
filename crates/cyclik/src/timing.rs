//! The least period a closed motion can run at within its joints' velocity
//! and acceleration limits.
//!
//! For the velocity and kinetic costs without posture terms the optimal
//! joint path does not depend on the period, only its timing: at period T'
//! the motion is q(t·T/T'), its rates scale by T/T' and its accelerations
//! by (T/T')². So T_min = T · max(maxᵢ,ₜ |q̇ᵢ(t)|/vᵢ, (maxᵢ,ₜ |q̈ᵢ(t)|/aᵢ)^½)
//! is the least period at which the same path meets every limit, exactly.
//! The maxima are the true ones over the period, not a sample's
//! (`peaks.rs`).

use crate::{Error, SpecProblem};
use cyclik_kinematics::Chain;
use cyclik_periodic::{PeriodicError, Task};

/// Which limit sets the least period.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Binding {
    /// a joint's velocity limit (the URDF's `velocity`)
    Velocity,
    /// a joint's acceleration limit (`accel_limits`)
    Acceleration,
}

impl Binding {
    /// "velocity" or "acceleration".
    pub fn name(self) -> &'static str {
        match self {
            Binding::Velocity => "velocity",
            Binding::Acceleration => "acceleration",
        }
    }
}

/// The least period of a motion within its limits, and what sets it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MinPeriod {
    /// T_min
    pub period: f64,
    /// the joint whose limit binds (0-based)
    pub joint: usize,
    /// which of its limits
    pub binding: Binding,
    /// its peak |q̇ᵢ| or |q̈ᵢ| at the problem's period
    pub peak: f64,
}

/// The limits a least period is taken against: per joint, a velocity limit
/// (`None`: none) and, when given, an acceleration limit each.
#[derive(Clone, Copy, Debug)]
pub struct RateLimits<'a> {
    /// vᵢ, the URDF's `velocity` (positive), or `None`
    pub velocity: &'a [Option<f64>],
    /// aᵢ (positive), or no acceleration limits
    pub acceleration: Option<&'a [f64]>,
}

/// The least period at which the motion of `p` from μ meets `limits` (see
/// the module's essay); `None` when no joint has a limit.
pub fn min_period(
    p: &SpecProblem,
    mu: &[f64],
    limits: RateLimits<'_>,
) -> Result<Option<MinPeriod>, PeriodicError> {
    min_period_with(p, mu, &[], limits)
}

/// [`min_period`] of a motion with arcs on the limits: its path, with the
/// arcs, retimed as well.
pub fn min_period_with(
    p: &SpecProblem,
    mu: &[f64],
    arcs: &[cyclik_periodic::LimitArc],
    limits: RateLimits<'_>,
) -> Result<Option<MinPeriod>, PeriodicError> {
    let n = p.chain().dof();
    let velocity = |i: usize| limits.velocity.get(i).copied().flatten();
    let accel = |i: usize| limits.acceleration.map(|a| a[i]);
    if (0..n).all(|i| velocity(i).is_none() && accel(i).is_none()) {
        return Ok(None);
    }
    let period = p.task().period();
    let grid = crate::peaks::Grid::of(p, mu, arcs)?;
    // each limit's ratio from the samples; only those near the largest,
    // which could bind, are refined (a peak rises between samples by a
    // relative h²·ω²/8, some 1e-6 for these periods: 1e-3 is far beyond)
    let ratio = |binding: Binding, peak: f64, limit: f64| match binding {
        Binding::Velocity => peak / limit,
        Binding::Acceleration => (peak / limit).sqrt(),
    };
    let mut each: Vec<(usize, Binding, f64, f64)> = vec![];
    for i in 0..n {
        if let Some(v) = velocity(i) {
            each.push((i, Binding::Velocity, v, grid.sampled(|s| s.qd[i].abs())));
        }
        if let Some(a) = accel(i) {
            each.push((
                i,
                Binding::Acceleration,
                a,
                grid.sampled(|s| s.qdd[i].abs()),
            ));
        }
    }
    let top = each
        .iter()
        .map(|&(_, b, l, p)| ratio(b, p, l))
        .fold(0.0, f64::max);
    let mut best: Option<(f64, MinPeriod)> = None;
    for (i, binding, limit, sampled) in each {
        if ratio(binding, sampled, limit) < top * (1.0 - 1e-3) {
            continue;
        }
        let peak = match binding {
            Binding::Velocity => grid.peak_abs(|s| s.qd[i])?,
            Binding::Acceleration => grid.peak_abs(|s| s.qdd[i])?,
        };
        let r = ratio(binding, peak, limit);
        if best.is_none_or(|(b, _)| r > b) {
            best = Some((
                r,
                MinPeriod {
                    period: period * r,
                    joint: i,
                    binding,
                    peak,
                },
            ));
        }
    }
    Ok(best.map(|(_, m)| m))
}

impl crate::ProblemSpec {
    /// The spec's `accel_limits` for `n` joints, each finite and positive.
    pub(crate) fn accel_limits_of(&self, n: usize) -> Result<Option<Vec<f64>>, Error> {
        let Some(a) = &self.accel_limits else {
            return Ok(None);
        };
        check_accel_limits(a, n)?;
        Ok(Some(a.clone()))
    }
}

fn check_accel_limits(a: &[f64], n: usize) -> Result<(), Error> {
    if a.len() != n || a.iter().any(|v| !(v.is_finite() && *v > 0.0)) {
        return Err(Error::BadInput {
            what: "accel_limits",
            message: format!(
                "are {}: give {n} finite positive numbers A1,...,A{n} in rad/s² (m/s² for a prismatic joint), one per joint",
                cyclik_periodic::human_vec(a)
            ),
        });
    }
    Ok(())
}

impl crate::StartInfo {
    /// The velocity and acceleration limits the least period is taken
    /// against ([`crate::min_period`]).
    pub fn rate_limits(&self) -> RateLimits<'_> {
        RateLimits {
            velocity: &self.velocity_limits,
            acceleration: self.accel_limits.as_deref(),
        }
    }
}
