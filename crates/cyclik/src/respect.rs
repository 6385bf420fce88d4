//! The joint limits and what a result does with them: `limits = respect`
//! (the least-cost closed motion inside them, [`respect_limits`]), `report`
//! (the free motion, with a warning when it leaves them) or `ignore`; and
//! the limits of a planar arm (`lower`, `upper`) and the margin.

use crate::{Algorithms, Error, LimitsMode, ProblemSpec, SpecProblem, StartInfo};
use cyclik_periodic::{
    JointBounds, LimitArc, PeriodicError, PeriodicReached, PeriodicWithin, PeriodicWithinOptions,
    Shot, Side, WithinOptions, WithinReached, WithinSolution, human_vec,
};

impl ProblemSpec {
    /// The mode of the joint limits (default: respect).
    pub fn limits_mode(&self) -> LimitsMode {
        self.limits.unwrap_or_default()
    }

    /// `limit_margin`, finite and at least 0 (default 0).
    pub(crate) fn limit_margin_of(&self) -> Result<f64, Error> {
        let m = self.limit_margin.unwrap_or(0.0);
        if !(m.is_finite() && m >= 0.0) {
            return Err(Error::BadInput {
                what: "limit_margin",
                message: format!(
                    "is {m}: give a finite margin of at least 0 rad (how far inside its limits each joint must stay)"
                ),
            });
        }
        Ok(m)
    }

    /// A planar arm's limits from `lower` and `upper` (both or neither, n
    /// finite values each, lower < upper); none without them.
    pub(crate) fn planar_limits_of(&self, n: usize) -> Result<Vec<Option<(f64, f64)>>, Error> {
        let bad = |message: String| Error::BadInput {
            what: "lower/upper",
            message,
        };
        match (&self.lower, &self.upper) {
            (None, None) => Ok(vec![]),
            (Some(_), None) | (None, Some(_)) => Err(bad(
                "are given alone: give both lower L1,...,Ln and upper U1,...,Un (rad), or neither"
                    .into(),
            )),
            (Some(l), Some(u)) => {
                if l.len() != n || u.len() != n {
                    return Err(bad(format!(
                        "have {} and {} entries: give {n} of each, one per joint",
                        l.len(),
                        u.len()
                    )));
                }
                if let Some(i) =
                    (0..n).find(|&i| !(l[i].is_finite() && u[i].is_finite() && l[i] < u[i]))
                {
                    return Err(bad(format!(
                        "give joint {} the limits [{}, {}]: each must be finite with lower < upper",
                        i + 1,
                        l[i],
                        u[i]
                    )));
                }
                Ok(l.iter().zip(u).map(|(&a, &b)| Some((a, b))).collect())
            }
        }
    }

    /// `lower` and `upper` belong to planar arms: a robot's limits are its
    /// URDF's.
    pub(crate) fn refuse_planar_limits(&self) -> Result<(), Error> {
        if self.lower.is_some() || self.upper.is_some() {
            return Err(Error::BadInput {
                what: "lower/upper",
                message: "are for planar arms; a robot's joint limits are its URDF's: drop lower and upper (limit_margin keeps a robot away from its limits)".into(),
            });
        }
        Ok(())
    }
}

impl StartInfo {
    /// The bounds respect keeps the joints in: the limits narrowed by the
    /// margin, ±∞ where a joint has none; `None` when no joint has limits.
    pub fn joint_bounds(&self) -> Option<Result<JointBounds, Error>> {
        if self.limits.iter().all(Option::is_none) {
            return None;
        }
        let m = self.limit_margin;
        let lower: Vec<f64> = self
            .limits
            .iter()
            .map(|l| l.map_or(f64::NEG_INFINITY, |l| l.0 + m))
            .collect();
        let upper: Vec<f64> = self
            .limits
            .iter()
            .map(|l| l.map_or(f64::INFINITY, |l| l.1 - m))
            .collect();
        Some(JointBounds::new(&lower, &upper).map_err(|_| Error::BadInput {
            what: "limit_margin",
            message: format!(
                "{m} rad leaves a joint no room between its limits: give a margin under half of the narrowest joint range"
            ),
        }))
    }

    /// The limits narrowed by the margin, as the limits are given.
    pub fn narrowed_limits(&self) -> Vec<Option<(f64, f64)>> {
        let m = self.limit_margin;
        self.limits
            .iter()
            .map(|l| l.map(|(a, b)| (a + m, b - m)))
            .collect()
    }
}

/// What respect did to a free extremal that leaves the bounds.
#[derive(Clone, Debug, PartialEq)]
pub enum Respected {
    /// the motion inside, with its arcs on the bounds
    Inside(WithinSolution),
    /// no motion inside was found: how far the search came
    Reached(WithinReached),
}

/// The least-cost closed motion inside the bounds of `info` (the limits
/// narrowed by the margin), continued from the free extremal at μ; `None`
/// when respect has nothing to do: the mode is not respect, the arm has no
/// limits, or the free motion already stays inside (then it is the result,
/// unchanged).
pub fn respect_limits(
    p: &SpecProblem,
    info: &StartInfo,
    mu: &[f64],
) -> Result<Option<Respected>, Error> {
    let Some(bounds) = bounds_to_keep(p, info, mu)? else {
        return Ok(None);
    };
    let q0 = p.start().q0();
    if let Some(i) =
        (0..q0.len()).find(|&i| !(q0[i] > bounds.lower()[i] && q0[i] < bounds.upper()[i]))
    {
        return Err(Error::BadInput {
            what: "q0",
            message: format!(
                "joint {} ({}) starts at {}, not strictly inside its limits narrowed by the margin [{}, {}]: the closed motion cannot stay inside; move q0 inside, or lower limit_margin",
                i + 1,
                info.joint_names[i],
                cyclik_periodic::human(q0[i]),
                cyclik_periodic::human(bounds.lower()[i]),
                cyclik_periodic::human(bounds.upper()[i]),
            ),
        });
    }
    Ok(Some(
        match p.solve_within(&bounds, mu, &WithinOptions::default())? {
            Ok(w) => Respected::Inside(w),
            Err(r) => Respected::Reached(r),
        },
    ))
}

/// A motion inside the limits found from another extremal of the default
/// μ range, when the free extremal's own continuation found none.
#[derive(Clone, Debug, PartialEq)]
pub struct FromOtherExtremal {
    /// μ of the free extremal first continued
    pub first_mu: Vec<f64>,
    /// how far its continuation came
    pub first_reached: WithinReached,
    /// μ of the free extremal the motion was found from
    pub extremal_mu: Vec<f64>,
    /// that free extremal's cost
    pub free_cost: f64,
    /// the other extremals of the range tried
    pub tried: usize,
}

/// What respect made of `solve`'s free extremal.
#[derive(Clone, Debug, PartialEq)]
pub enum SolveRespected {
    /// the free motion is the result: respect has nothing to do
    Unchanged,
    /// the motion inside: μ, its arcs on the bounds (none when it is
    /// another extremal that stays inside as it is), the shots of every
    /// constrained search tried (not the sweep's samples), and where it came
    /// from another extremal
    Inside {
        /// μ of the motion
        mu: Vec<f64>,
        /// its arcs on the bounds
        arcs: Vec<LimitArc>,
        /// the shots the constrained searches integrated
        shots: usize,
        /// set where it came from another extremal
        other: Option<FromOtherExtremal>,
    },
    /// none was found
    NotFound {
        /// how far the free extremal's continuation came
        first: WithinReached,
        /// the other extremals of the default range tried after it
        tried: usize,
        /// the shots of every constrained search tried
        shots: usize,
    },
}

/// The least-cost closed motion inside the limits for `solve` (and
/// `animate`): continued from the free extremal at μ ([`respect_limits`]);
/// where that finds none, the least inside from the other free extremals of
/// the default μ range (redundancy 1), each taken as it is when it stays
/// inside, else continued inside.
pub fn respect_solve(
    p: &SpecProblem,
    info: &StartInfo,
    mu: &[f64],
) -> Result<SolveRespected, Error> {
    let first = match respect_limits(p, info, mu)? {
        None => return Ok(SolveRespected::Unchanged),
        Some(Respected::Inside(w)) => {
            return Ok(SolveRespected::Inside {
                mu: w.mu,
                arcs: w.arcs,
                shots: w.shots,
                other: None,
            });
        }
        Some(Respected::Reached(r)) => r,
    };
    let mut shots = first.shots;
    let not_found = |first: WithinReached, tried, shots| SolveRespected::NotFound {
        first,
        tried,
        shots,
    };
    if p.redundancy() != 1 {
        return Ok(not_found(first, 0, shots));
    }
    // the other extremals of the default range; a range or a sweep that
    // fails leaves none to try
    let found = match crate::mu_range(p, info, None, None).and_then(|range| {
        p.extremals(cyclik_periodic::ExtremalOptions::default().range(range.lo, range.hi))
            .map_err(Error::from)
    }) {
        Ok(found) => found,
        Err(_) => return Ok(not_found(first, 0, shots)),
    };
    // the same extremal (to the search's accuracy in μ) is not tried again
    let same = |m: &[f64]| (m[0] - mu[0]).abs() <= 1e-6 * (1.0 + mu[0].abs());
    let mut best = None::<(f64, Vec<f64>, Vec<LimitArc>, usize)>;
    let mut tried = 0;
    for (k, e) in found.iter().enumerate().filter(|(_, e)| !same(&e.shot.mu)) {
        tried += 1;
        // a continuation that fails, or errs, gives no motion inside
        let (m, arcs, cost) = match respect_limits(p, info, &e.shot.mu) {
            Ok(None) => (e.shot.mu.clone(), vec![], e.shot.cost),
            Ok(Some(Respected::Inside(w))) => {
                shots += w.shots;
                (w.mu, w.arcs, w.cost)
            }
            Ok(Some(Respected::Reached(r))) => {
                shots += r.shots;
                continue;
            }
            Err(_) => continue,
        };
        if best.as_ref().is_none_or(|b| cost < b.0) {
            best = Some((cost, m, arcs, k));
        }
    }
    Ok(match best {
        None => not_found(first, tried, shots),
        Some((_, m, arcs, k)) => SolveRespected::Inside {
            mu: m,
            arcs,
            shots,
            other: Some(FromOtherExtremal {
                first_mu: mu.to_vec(),
                first_reached: first,
                extremal_mu: found[k].shot.mu.clone(),
                free_cost: found[k].shot.cost,
                tried,
            }),
        },
    })
}

/// What respect did to a fully periodic optimum that leaves the bounds.
#[derive(Clone, Debug)]
pub enum PeriodicRespected {
    /// the least-cost fully periodic motion inside: its problem (from its
    /// start), μ in that problem's basis, and how it was found
    Inside(Box<(SpecProblem, Vec<f64>, PeriodicWithin)>),
    /// no start on the loop gave a closed motion inside
    Reached(PeriodicReached),
}

/// The least-cost fully periodic motion inside the bounds of `info`, from
/// the free fully periodic optimum (`from` starts at it, μ its fixed-start
/// extremal there) along the self-motion loop (redundancy 1,
/// [`crate::solve_periodic_within`]; above it, near that start); `None`
/// when respect has nothing to do (as for [`respect_limits`]).
pub fn respect_periodic(
    from: &SpecProblem,
    info: &StartInfo,
    mu: &[f64],
) -> Result<Option<PeriodicRespected>, Error> {
    let Some(bounds) = bounds_to_keep(from, info, mu)? else {
        return Ok(None);
    };
    let opts = PeriodicWithinOptions::default();
    Ok(Some(
        match from.solve_periodic_within(&bounds, *from.start(), mu, &opts)? {
            Ok(w) => {
                // the start again with its own basis, μ in it (q̇0 = J⁺ẋ − Nμ)
                let p = from.with_start(w.start.q0())?;
                let qd0 = w.start.initial_velocity(&w.within.mu);
                let n = cyclik_kinematics::Chain::dof(from.chain());
                let nt = p.start().null().mul_t(&qd0[..n]);
                let mu = (0..from.redundancy()).map(|c| -nt[c]).collect();
                PeriodicRespected::Inside(Box::new((p, mu, w)))
            }
            Err(r) => PeriodicRespected::Reached(r),
        },
    ))
}

/// The bounds respect keeps the motion from μ in, when it has something
/// to do: the mode is respect, the start is not one allowed outside the
/// limits (allow_outside_limits, warned already: its free motion is
/// reported), the arm has limits and the free motion leaves them.
fn bounds_to_keep(
    p: &SpecProblem,
    info: &StartInfo,
    mu: &[f64],
) -> Result<Option<JointBounds>, Error> {
    if info.limits_mode != LimitsMode::Respect || info.outside_limits.is_some() {
        return Ok(None);
    }
    let Some(bounds) = info.joint_bounds() else {
        return Ok(None);
    };
    let bounds = bounds?;
    // a sample outside settles it (the motion's q alone, on the chain's fast
    // twin); the true maxima between samples are refined only where every
    // sample is inside
    let times = cyclik_periodic::linspace(
        0.0,
        cyclik_periodic::Task::period(p.task()),
        OUTSIDE_SAMPLES,
    );
    let out = |q: &[f64]| {
        (0..q.len().min(bounds.lower().len()))
            .any(|j| q[j] < bounds.lower()[j] || q[j] > bounds.upper()[j])
    };
    if p.trajectory(mu, &times)?.iter().any(|y| out(y)) {
        return Ok(Some(bounds));
    }
    let outside = crate::max_limit_violation(p, mu, &info.narrowed_limits())?.unwrap_or(0.0);
    Ok((outside > 0.0).then_some(bounds))
}

/// Samples of the period on which [`bounds_to_keep`] looks for a posture
/// outside before it refines the maxima between them.
const OUTSIDE_SAMPLES: usize = 2001;

/// The shot of a motion inside the bounds: its start, end, e, H, cost and
/// velocity mismatch, as a free search's shot reports them.
pub fn within_shot(p: &SpecProblem, w: &WithinSolution) -> Result<Shot, PeriodicError> {
    p.shot_within(&w.mu, &w.arcs)
}

/// The arcs in one line: "joint 2 (q2) on its upper limit over [0.484,
/// 0.537]", joined by "; ".
pub fn arcs_line(arcs: &[LimitArc], names: &[String]) -> String {
    arcs.iter()
        .map(|a| {
            format!(
                "joint {} ({}) on its {} limit over {}",
                a.joint + 1,
                names.get(a.joint).map_or("?", String::as_str),
                a.side.name(),
                human_vec(&[a.enter, a.leave])
            )
        })
        .collect::<Vec<_>>()
        .join("; ")
}

/// A joint that touches its limit: when it first comes within 1e-6 of it,
/// and the arc it rests on it over, when respect made one.
#[derive(Clone, Debug, PartialEq)]
pub struct ActiveLimit {
    /// the joint, 0-based along the chain
    pub joint: usize,
    /// which limit
    pub side: Side,
    /// the first time within 1e-6 of the limit
    pub t: f64,
    /// the arc on it: entry and exit times
    pub arc: Option<(f64, f64)>,
}

/// How close to a limit counts as touching it.
pub const TOUCH: f64 = 1e-6;

/// The joints of the motion from μ with `arcs` that come within [`TOUCH`]
/// of `limits` (the narrowed limits of [`StartInfo::narrowed_limits`]),
/// each side once, by joint: the first such time found on
/// [`crate::PEAK_SAMPLES`] samples and refined by bisection between the
/// sample before and it.
pub fn active_limits(
    p: &SpecProblem,
    mu: &[f64],
    arcs: &[LimitArc],
    limits: &[Option<(f64, f64)>],
) -> Result<Vec<ActiveLimit>, PeriodicError> {
    if limits.iter().all(Option::is_none) {
        return Ok(vec![]);
    }
    let period = cyclik_periodic::Task::period(p.task());
    let times = cyclik_periodic::linspace(0.0, period, crate::PEAK_SAMPLES);
    let samples = crate::sample_motion_with(p, mu, arcs, &times)?;
    let mut out = vec![];
    for (j, l) in limits.iter().enumerate() {
        let Some((lo, hi)) = *l else { continue };
        for (side, bound) in [(Side::Lower, lo), (Side::Upper, hi)] {
            let gap = |q: f64| match side {
                Side::Lower => q - bound,
                Side::Upper => bound - q,
            };
            let Some(k) = samples.iter().position(|s| gap(s.q[j]) <= TOUCH) else {
                continue;
            };
            let mut t = times[k];
            if k > 0 {
                let (mut a, mut b) = (times[k - 1], times[k]);
                for _ in 0..40 {
                    let c = 0.5 * (a + b);
                    let s = crate::sample_motion_with(p, mu, arcs, &[c])?;
                    if gap(s[0].q[j]) <= TOUCH {
                        b = c;
                    } else {
                        a = c;
                    }
                }
                t = b;
            }
            let arc = arcs
                .iter()
                .find(|a| a.joint == j && a.side == side)
                .map(|a| (a.enter, a.leave));
            out.push(ActiveLimit {
                joint: j,
                side,
                t,
                arc,
            });
        }
    }
    Ok(out)
}
