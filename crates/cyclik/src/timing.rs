//! The least period a closed motion can run at within its joints' velocity
//! and acceleration limits.
//!
//! For the velocity and kinetic costs without posture terms the optimal
//! joint path does not depend on the period, only its timing: at period T'
//! the motion is q(t·T/T'), its rates scale by T/T' and its accelerations
//! by (T/T')². So T_min = T · max(maxᵢ,ₜ |q̇ᵢ(t)|/vᵢ, (maxᵢ,ₜ |q̈ᵢ(t)|/aᵢ)^½)
//! is the least period at which the same path meets every limit, exactly.
//! The maxima are the true ones over the period, not a sample's: each is
//! bracketed on [`PEAK_SAMPLES`] samples and refined twice by the vertex of
//! the parabola through three states of the motion around it.

use crate::{Error, SpecProblem, sample_motion};
use cyclik_kinematics::Chain;
use cyclik_periodic::{PeriodicError, Task, linspace};

/// Samples of the period on which each peak rate is bracketed.
pub const PEAK_SAMPLES: usize = 2001;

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
    let n = p.chain().dof();
    let velocity = |i: usize| limits.velocity.get(i).copied().flatten();
    let accel = |i: usize| limits.acceleration.map(|a| a[i]);
    if (0..n).all(|i| velocity(i).is_none() && accel(i).is_none()) {
        return Ok(None);
    }
    let period = p.task().period();
    let times = linspace(0.0, period, PEAK_SAMPLES);
    let samples = sample_motion(p, mu, &times)?;
    let h = times[1] - times[0];
    // (joint, binding, limit, the rate of a sample)
    let mut candidates: Vec<(usize, Binding, f64, fn(&crate::MotionSample, usize) -> f64)> = vec![];
    for i in 0..n {
        if let Some(v) = velocity(i) {
            candidates.push((i, Binding::Velocity, v, |s, i| s.qd[i]));
        }
        if let Some(a) = accel(i) {
            candidates.push((i, Binding::Acceleration, a, |s, i| s.qdd[i]));
        }
    }
    let mut best: Option<(f64, MinPeriod)> = None;
    for (i, binding, limit, rate) in candidates {
        let k = (0..samples.len())
            .max_by(|&a, &b| {
                rate(&samples[a], i)
                    .abs()
                    .total_cmp(&rate(&samples[b], i).abs())
            })
            .expect("samples");
        let mut peak = rate(&samples[k], i).abs();
        // refine an inner peak: the vertex of the parabola through three
        // states of the motion, twice, each time at a tenth of the spacing
        if k > 0 && k + 1 < samples.len() {
            let (mut t, mut d) = (times[k], h);
            let (mut f0, mut fm, mut fp) = (
                rate(&samples[k], i),
                rate(&samples[k - 1], i),
                rate(&samples[k + 1], i),
            );
            for _ in 0..2 {
                let curv = fp - 2.0 * f0 + fm;
                if curv == 0.0 {
                    break;
                }
                let shift = (0.5 * d * (fm - fp) / curv).clamp(-d, d);
                t += shift;
                d *= 0.1;
                let at = [t - d, t, t + d];
                if at[0] < 0.0 || at[2] > period {
                    break;
                }
                let s = sample_motion(p, mu, &at)?;
                (fm, f0, fp) = (rate(&s[0], i), rate(&s[1], i), rate(&s[2], i));
                let curv = fp - 2.0 * f0 + fm;
                let vertex = if curv == 0.0 {
                    f0
                } else {
                    f0 - (fp - fm).powi(2) / (8.0 * curv)
                };
                peak = peak.max(vertex.abs()).max(f0.abs());
            }
        }
        let ratio = match binding {
            Binding::Velocity => peak / limit,
            Binding::Acceleration => (peak / limit).sqrt(),
        };
        if best.is_none_or(|(r, _)| ratio > r) {
            best = Some((
                ratio,
                MinPeriod {
                    period: period * ratio,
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
