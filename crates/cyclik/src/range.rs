//! The μ range a search over μ samples when none is given: [−w, w] for a
//! planar arm (the paper's scale, w the manipulability at q0), and for a
//! robot with velocity limits the μ for which every joint's |q̇ᵢ(t0)| stays
//! within its URDF `velocity` limit, widened by 5 % on each side so that a
//! sign change at its edge is bracketed. The manipulability is no scale for
//! μ on a 7-joint arm (w = 0.06 where extremals lie at 0.08 and −2.2).

use crate::{Error, SpecProblem, StartInfo};

/// Where a μ range came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum RangeSource {
    /// both ends given
    Given,
    /// [−w, w], w the manipulability at q0 (planar arms, robots without
    /// velocity limits)
    Manipulability,
    /// the joints' velocity limits at t0
    VelocityLimits,
}

impl RangeSource {
    /// "given", "manipulability" or "velocity_limits".
    pub fn name(self) -> &'static str {
        match self {
            RangeSource::Given => "given",
            RangeSource::Manipulability => "manipulability",
            RangeSource::VelocityLimits => "velocity_limits",
        }
    }

    /// Why the range is what it is, for a person.
    pub fn reason(self) -> &'static str {
        match self {
            RangeSource::Given => "as given",
            RangeSource::Manipulability => "±w, the manipulability at q0",
            RangeSource::VelocityLimits => {
                "every joint within its velocity limit at t0, widened by 5 %"
            }
        }
    }
}

/// A μ range and where it came from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MuRange {
    /// lower end (rad/s)
    pub lo: f64,
    /// upper end
    pub hi: f64,
    /// where it came from
    pub source: RangeSource,
}

/// The μ range of a scalar-μ problem: `lo`, `hi` where given, the module's
/// default otherwise. Bad input when the ends are not finite, not ordered, or
/// so far apart that their width overflows.
pub fn mu_range(
    p: &SpecProblem,
    info: &StartInfo,
    lo: Option<f64>,
    hi: Option<f64>,
) -> Result<MuRange, Error> {
    let (dlo, dhi, dsource) = match velocity_range(p, info) {
        Some((a, b)) => (a, b, RangeSource::VelocityLimits),
        None => {
            let w = p.start().manipulability();
            (-w, w, RangeSource::Manipulability)
        }
    };
    checked(lo, hi, (dlo, dhi, dsource))
}

/// The μ range of a sweep: `lo`, `hi` where given, [−w, w] otherwise (the
/// paper's scale, that of Fig. 9's Panda sweep too), checked as
/// [`mu_range`]'s.
pub fn manipulability_range(
    p: &SpecProblem,
    lo: Option<f64>,
    hi: Option<f64>,
) -> Result<MuRange, Error> {
    let w = p.start().manipulability();
    checked(lo, hi, (-w, w, RangeSource::Manipulability))
}

/// The given ends, else the default's; checked.
fn checked(
    lo: Option<f64>,
    hi: Option<f64>,
    (dlo, dhi, dsource): (f64, f64, RangeSource),
) -> Result<MuRange, Error> {
    let source = if lo.is_some() && hi.is_some() {
        RangeSource::Given
    } else {
        dsource
    };
    let (lo, hi) = (lo.unwrap_or(dlo), hi.unwrap_or(dhi));
    if !(lo.is_finite() && hi.is_finite() && lo < hi && (hi - lo).is_finite()) {
        return Err(Error::BadInput {
            what: "mu range",
            message: format!(
                "[{}, {}] must be finite with mu-min < mu-max and a finite width mu-max − mu-min: give a narrower range",
                crate::human(lo),
                crate::human(hi)
            ),
        });
    }
    Ok(MuRange { lo, hi, source })
}

/// The μ (redundancy 1) with |q̇ᵢ(t0)| ≤ vᵢ for every joint with a velocity
/// limit, q̇(t0) = J⁺ẋ − Nμ affine in μ; widened by 5 % of its width on each
/// side. None without limits, or when no μ meets them all.
fn velocity_range(p: &SpecProblem, info: &StartInfo) -> Option<(f64, f64)> {
    if p.redundancy() != 1 || info.velocity_limits.iter().all(Option::is_none) {
        return None;
    }
    let a = p.start().initial_velocity(&[0.0]);
    let b1 = p.start().initial_velocity(&[1.0]);
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    for (i, v) in info.velocity_limits.iter().enumerate() {
        let Some(v) = *v else { continue };
        let slope = b1[i] - a[i];
        if slope.abs() < 1e-12 {
            if a[i].abs() > v {
                return None;
            }
            continue;
        }
        let (x, y) = ((-v - a[i]) / slope, (v - a[i]) / slope);
        lo = lo.max(x.min(y));
        hi = hi.min(x.max(y));
    }
    if !(lo < hi && lo.is_finite() && hi.is_finite()) {
        return None;
    }
    let pad = 0.05 * (hi - lo);
    Some((lo - pad, hi + pad))
}
