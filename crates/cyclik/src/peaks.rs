//! The true maxima of a quantity along a motion, not a sample's: bracketed
//! on [`PEAK_SAMPLES`] samples of the period, then refined twice by the
//! vertex of the parabola through three states of the motion around the
//! best sample, each time at a tenth of the spacing. The result is never
//! below the largest sample; on a smooth quantity it is the maximum to
//! round-off (the parabola's error falls with the cube of its spacing).

use crate::{MotionSample, SpecProblem, sample_motion_with};
use cyclik_periodic::{LimitArc, PeriodicError, Task, linspace};

/// Samples of the period on which each peak is bracketed.
pub const PEAK_SAMPLES: usize = 2001;

/// The motion of a problem from μ, sampled on [`PEAK_SAMPLES`] equal steps.
pub(crate) struct Grid<'a> {
    p: &'a SpecProblem,
    mu: &'a [f64],
    arcs: &'a [LimitArc],
    times: Vec<f64>,
    samples: Vec<MotionSample>,
}

impl<'a> Grid<'a> {
    /// Samples the motion of `p` from `mu` with `arcs` on the limits.
    pub(crate) fn of(
        p: &'a SpecProblem,
        mu: &'a [f64],
        arcs: &'a [LimitArc],
    ) -> Result<Self, PeriodicError> {
        let times = linspace(0.0, p.task().period(), PEAK_SAMPLES);
        let samples = sample_motion_with(p, mu, arcs, &times)?;
        Ok(Self {
            p,
            mu,
            arcs,
            times,
            samples,
        })
    }

    /// maxₜ g(t) over the period (see the module's essay).
    pub(crate) fn peak(&self, g: impl Fn(&MotionSample) -> f64) -> Result<f64, PeriodicError> {
        let (times, samples) = (&self.times, &self.samples);
        let len = samples.len();
        let k = (0..len)
            .max_by(|&a, &b| g(&samples[a]).total_cmp(&g(&samples[b])))
            .expect("a grid has samples");
        let mut best = g(&samples[k]);
        let c = k.clamp(1, len - 2);
        let period = times[len - 1];
        let (mut fm, mut f0, mut fp) = (g(&samples[c - 1]), g(&samples[c]), g(&samples[c + 1]));
        let (mut t, mut d) = (times[c], times[1] - times[0]);
        for _ in 0..2 {
            let curv = fp - 2.0 * f0 + fm;
            if !(curv < 0.0) {
                break;
            }
            t = (t + (0.5 * d * (fm - fp) / curv).clamp(-d, d)).clamp(0.0, period);
            d *= 0.1;
            if t - d < 0.0 || t + d > period {
                // at an end of the period: the vertex alone
                let s = sample_motion_with(self.p, self.mu, self.arcs, &[t])?;
                best = best.max(g(&s[0]));
                break;
            }
            let s = sample_motion_with(self.p, self.mu, self.arcs, &[t - d, t, t + d])?;
            (fm, f0, fp) = (g(&s[0]), g(&s[1]), g(&s[2]));
            let curv = fp - 2.0 * f0 + fm;
            let vertex = if curv < 0.0 {
                f0 - (fp - fm).powi(2) / (8.0 * curv)
            } else {
                f0
            };
            best = best.max(vertex).max(f0).max(fm).max(fp);
        }
        Ok(best)
    }

    /// maxₜ |g(t)| over the period.
    pub(crate) fn peak_abs(&self, g: impl Fn(&MotionSample) -> f64) -> Result<f64, PeriodicError> {
        Ok(self.peak(&g)?.max(self.peak(|s| -g(s))?))
    }

    /// The largest sample of g, without refinement.
    pub(crate) fn sampled(&self, g: impl Fn(&MotionSample) -> f64) -> f64 {
        self.samples.iter().map(g).fold(f64::NEG_INFINITY, f64::max)
    }

    /// How far joint i's angle can rise between two samples above the
    /// larger of them: h²/8 · max|q̈ᵢ|, the most the parabola of the
    /// largest curvature rises over a step h, with max|q̈ᵢ| taken twice
    /// its largest sample (q̈ between samples can exceed them a little).
    pub(crate) fn rise_of_q(&self, i: usize) -> f64 {
        let h = self.times[1] - self.times[0];
        let qdd = self.sampled(|s| s.qdd[i].abs());
        h * h / 8.0 * 2.0 * qdd
    }
}

/// The most any joint leaves its [lower, upper] limits along the motion of
/// `p` from μ, the true maximum over the period (see the module's essay):
/// 0 inside; `None` when no joint has limits (`limits[i]`, `None` for a
/// continuous joint).
pub fn max_limit_violation(
    p: &SpecProblem,
    mu: &[f64],
    limits: &[Option<(f64, f64)>],
) -> Result<Option<f64>, PeriodicError> {
    max_limit_violation_with(p, mu, &[], limits)
}

/// [`max_limit_violation`] of a motion with arcs on the limits.
pub fn max_limit_violation_with(
    p: &SpecProblem,
    mu: &[f64],
    arcs: &[LimitArc],
    limits: &[Option<(f64, f64)>],
) -> Result<Option<f64>, PeriodicError> {
    if limits.iter().all(Option::is_none) {
        return Ok(None);
    }
    let grid = Grid::of(p, mu, arcs)?;
    let mut worst = 0.0f64;
    for (i, l) in limits.iter().enumerate() {
        let Some((lo, hi)) = *l else { continue };
        // a side the motion cannot reach between samples needs no refining
        let rise = grid.rise_of_q(i);
        if grid.sampled(|s| s.q[i]) + rise >= hi {
            worst = worst.max(grid.peak(|s| s.q[i])? - hi);
        }
        if grid.sampled(|s| -s.q[i]) + rise >= -lo {
            worst = worst.max(lo + grid.peak(|s| -s.q[i])?);
        }
    }
    Ok(Some(worst))
}
