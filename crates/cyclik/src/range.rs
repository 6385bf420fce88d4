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

/// The μ range of a problem (of every coordinate, for a vector μ): `lo`, `hi` where given, the module's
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

/// The μ with |q̇ᵢ(t0)| ≤ vᵢ for every joint with a velocity limit,
/// q̇(t0) = a + Bμ affine in μ; widened by 5 % of its width on each side.
/// For redundancy 1 the interval itself; above it the smallest cube [lo, hi]ᵏ
/// holding that polytope, from its vertices (each the meeting of k of the
/// 2·(limited joints) planes, inside all of them). None without limits,
/// when no μ meets them all, or when they leave μ unbounded (the limited
/// rows of B of rank below k).
fn velocity_range(p: &SpecProblem, info: &StartInfo) -> Option<(f64, f64)> {
    let k = p.redundancy();
    if info.velocity_limits.iter().all(Option::is_none) {
        return None;
    }
    let a = p.start().initial_velocity(&vec![0.0; k]);
    // the columns of B, one per coordinate of μ
    let cols: Vec<Vec<f64>> = (0..k)
        .map(|c| {
            let mut e = vec![0.0; k];
            e[c] = 1.0;
            let v = p.start().initial_velocity(&e);
            (0..a.len()).map(|i| v[i] - a[i]).collect()
        })
        .collect();
    // the planes B_i·μ = ±vᵢ − aᵢ, and the test that μ lies inside all
    let mut planes: Vec<(Vec<f64>, f64)> = vec![];
    for (i, v) in info.velocity_limits.iter().enumerate() {
        let Some(v) = *v else { continue };
        let row: Vec<f64> = cols.iter().map(|c| c[i]).collect();
        if row.iter().all(|x| x.abs() < 1e-12) {
            if a[i].abs() > v {
                return None;
            }
            continue;
        }
        planes.push((row.clone(), v - a[i]));
        planes.push((row, -v - a[i]));
    }
    let inside = |mu: &[f64]| {
        planes.chunks(2).all(|pair| {
            let d: f64 = pair[0].0.iter().zip(mu).map(|(x, y)| x * y).sum();
            let (hi, lo) = (pair[0].1, pair[1].1);
            let slack = 1e-9 * (1.0 + hi.abs().max(lo.abs()));
            d >= lo.min(hi) - slack && d <= lo.max(hi) + slack
        })
    };
    // two-sided bounds on Bμ bound μ when the limited rows of B have rank k
    let gram: Vec<Vec<f64>> = (0..k)
        .map(|r| {
            (0..k)
                .map(|c| {
                    planes
                        .iter()
                        .step_by(2)
                        .map(|(row, _)| row[r] * row[c])
                        .sum()
                })
                .collect()
        })
        .collect();
    cyclik_kinematics::linalg::solve_dense(&gram, &vec![1.0; k])?;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut pick: Vec<usize> = (0..k).collect();
    loop {
        let m: Vec<Vec<f64>> = pick.iter().map(|&j| planes[j].0.clone()).collect();
        let b: Vec<f64> = pick.iter().map(|&j| planes[j].1).collect();
        if let Some(mu) = cyclik_kinematics::linalg::solve_dense(&m, &b)
            && inside(&mu)
        {
            for x in mu {
                lo = lo.min(x);
                hi = hi.max(x);
            }
        }
        // the next k-subset of the planes, in lexicographic order
        let Some(c) = (0..k).rev().find(|&c| pick[c] < planes.len() - k + c) else {
            break;
        };
        pick[c] += 1;
        for d in c + 1..k {
            pick[d] = pick[d - 1] + 1;
        }
    }
    if !(lo < hi && lo.is_finite() && hi.is_finite()) {
        return None;
    }
    let pad = 0.05 * (hi - lo);
    Some((lo - pad, hi + pad))
}

#[cfg(test)]
mod tests {
    use super::velocity_range;
    use crate::ProblemSpec;

    /// The UR5's position circle (redundancy 3): every μ that keeps each
    /// joint within its velocity limit at t0 lies in the cube, and the cube
    /// is no wider than that set's extent plus the 5 % pads.
    #[test]
    fn a_vector_mus_range_is_the_cube_round_the_velocity_limited_set() {
        let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
        let spec = ProblemSpec::from_toml(&format!(
            "robot = \"{root}/data/robots/corpus/ur5.urdf\"\nbase = \"world\"\ntip = \"tool0\"\n\
             task_space = \"position\"\n\
             circle3 = [-0.6360789482670557, 0.09700157605892804, -0.12111425081947383, 0.05]\n\
             q0 = [-0.019, -2.711, -1.174, -2.985, -1.882, 0.581]\nlimits = \"report\"\n"
        ))
        .unwrap();
        let (p, info) = spec.build_any().unwrap();
        assert_eq!(p.redundancy(), 3);
        let (lo, hi) = velocity_range(&p, &info).expect("a bounded range");
        let (a, b) = (lo + (hi - lo) / 22.0, hi - (hi - lo) / 22.0);
        let within = |mu: &[f64]| {
            let v = p.start().initial_velocity(mu);
            info.velocity_limits
                .iter()
                .enumerate()
                .all(|(i, l)| l.is_none_or(|l| v[i].abs() <= l))
        };
        // a grid over a box twice as wide: the points within the limits,
        // and the extent they reach in each coordinate
        let (mut seen_lo, mut seen_hi, mut inside) = (f64::INFINITY, f64::NEG_INFINITY, 0);
        let steps = 24;
        for i in 0..=steps {
            for j in 0..=steps {
                for k in 0..=steps {
                    let at = |s: usize| 2.0 * lo + (2.0 * hi - 2.0 * lo) * s as f64 / steps as f64;
                    let mu = [at(i), at(j), at(k)];
                    if within(&mu) {
                        inside += 1;
                        assert!(
                            mu.iter().all(|m| (a..=b).contains(m)),
                            "{mu:?} outside [{a}, {b}]"
                        );
                        for m in mu {
                            seen_lo = seen_lo.min(m);
                            seen_hi = seen_hi.max(m);
                        }
                    }
                }
            }
        }
        assert!(inside > 10, "{inside}");
        // the grid's spacing is (hi − lo)/12: the cube reaches no farther
        // than a spacing beyond what the grid saw
        let spacing = 2.0 * (hi - lo) / steps as f64;
        assert!(
            seen_lo - a <= spacing && b - seen_hi <= spacing,
            "[{a}, {b}] vs [{seen_lo}, {seen_hi}]"
        );
    }
}
