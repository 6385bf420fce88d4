//! `cyclik extremals`: every periodic extremal in a μ range.

use super::{Ran, build};
use crate::args::ExtremalsArgs;
use crate::failure::Failure;
use crate::format::{human, human_vec, one_line};
use crate::json::{ExtremalJson, ExtremalsJson};
use cyclik::Algorithms;
use cyclik::periodic::{ExtremalMethod, ExtremalOptions, LimitArc};
use cyclik::{Error, LimitsMode, Shot};

/// An extremal as returned: the free one, or under respect the motion
/// inside the limits from it.
struct Motion {
    shot: Shot,
    arcs: Vec<LimitArc>,
    /// the free extremal's cost, when respect replaced it
    free_cost: Option<f64>,
    /// what respect did (null in the other modes)
    respect: Option<&'static str>,
}
use std::fmt::Write;

pub(crate) fn compute(a: &ExtremalsArgs) -> Result<Ran<ExtremalsJson>, Failure> {
    let (p, info) = build(&a.problem)?;
    let range = cyclik::bounds::mu_range(&p, &info, a.mu_min, a.mu_max)?;
    let (lo, hi) = (range.lo, range.hi);
    if a.samples < 3 {
        return Err(Error::BadInput {
            what: "samples",
            message: format!("{} is too few, at least 3", a.samples),
        }
        .into());
    }
    if a.seeds < 1 {
        return Err(Error::BadInput {
            what: "seeds",
            message: format!("{} is too few, at least 1", a.seeds),
        }
        .into());
    }
    let mut opts = ExtremalOptions::default()
        .range(lo, hi)
        .samples(a.samples)
        .seeds(a.seeds);
    opts.h_tol = a.h_tol;
    let search = p.search_extremals(opts)?;
    let found = &search.extremals;
    // under respect, each extremal that leaves the limits is replaced by the
    // least-cost closed motion inside them from it
    let mut motions: Vec<Motion> = Vec::with_capacity(found.len());
    for e in found {
        let respected = cyclik::bounds::respect_limits(&p, &info, &e.shot.mu)?;
        let respect = (info.limits_mode == LimitsMode::Respect
            && info.limits.iter().any(Option::is_some))
        .then_some("unchanged");
        motions.push(match respected {
            Some(cyclik::bounds::Respected::Inside(w)) => Motion {
                shot: cyclik::bounds::within_shot(&p, &w)?,
                arcs: w.arcs,
                free_cost: Some(e.shot.cost),
                respect: Some("inside"),
            },
            Some(cyclik::bounds::Respected::Reached(_)) => Motion {
                shot: e.shot.clone(),
                arcs: vec![],
                free_cost: None,
                respect: Some("not_found"),
            },
            None => Motion {
                shot: e.shot.clone(),
                arcs: vec![],
                free_cost: None,
                respect,
            },
        });
    }
    // the least cost of the motions returned (under respect, those inside)
    let least = motions
        .iter()
        .filter(|m| m.respect != Some("not_found"))
        .map(|m| m.shot.cost)
        .fold(f64::INFINITY, f64::min);
    let mut list: Vec<ExtremalJson> = Vec::with_capacity(found.len());
    for m in &motions {
        let motion = (&m.shot.mu[..], &m.arcs[..]);
        let (mut limits, mut active_limits) = (None, vec![]);
        super::limits::fill(&mut limits, &mut active_limits, &p, &info, motion)?;
        list.push(ExtremalJson {
            max_limit_violation: super::limit_violation(&p, &info, motion).ok().flatten(),
            min_period: super::min_period(&p, &info, motion).ok().flatten(),
            mu: m.shot.mu.clone(),
            cost: m.shot.cost,
            winding: m.shot.winding,
            h: m.shot.h,
            global: m.respect != Some("not_found") && m.shot.cost == least,
            qd0: m.shot.qd0.clone(),
            qd_mismatch: m.shot.qd_mismatch.clone(),
            limits,
            active_limits,
            unconstrained_cost: m.free_cost,
            respect: m.respect,
        });
    }
    let mut warnings = super::warnings(&info);
    for j in list.iter().filter(|j| j.respect == Some("not_found")) {
        let w = format!(
            "the extremal at mu = {} leaves the joints' limits by {} rad and no closed motion inside them was found from it: it is returned free (limits report returns every extremal free)",
            mu_text(&j.mu),
            human(j.max_limit_violation.unwrap_or(0.0))
        );
        eprintln!("cyclik: warning: {w}");
        warnings.push(w);
    }
    for w in list
        .iter()
        .filter_map(|j| super::limits::report_warning(&info, j.max_limit_violation))
        .take(1)
    {
        eprintln!("cyclik: warning: {w}");
        warnings.push(w);
    }
    let mut o = String::new();
    // writing into a String cannot fail
    let k = p.redundancy();
    let cube = if k > 1 {
        format!("^{k}")
    } else {
        String::new()
    };
    let _ = writeln!(
        o,
        "cyclik extremals: {} periodic extremals for mu in [{}, {}]{cube} rad/s ({})",
        found.len(),
        human(lo),
        human(hi),
        range.source.reason()
    );
    let starts = starts_text(&search.method, a.samples, a.seeds);
    if let Some(starts) = &starts
        && !found.is_empty()
    {
        let _ = writeln!(
            o,
            "  found by Newton from {starts}: a zero no start leads to is missed"
        );
    }
    // an arm with joint limits: how far each extremal leaves them
    let limited = list
        .iter()
        .any(|e: &ExtremalJson| e.max_limit_violation.is_some());
    // the μ column as wide as its widest entry (a vector μ)
    let wmu = motions
        .iter()
        .map(|m| mu_text(&m.shot.mu).chars().count())
        .fold(12, usize::max);
    let _ = writeln!(
        o,
        "  {:>wmu$}  {:>14}  {:>8}  {:>10}  global{}",
        "mu (rad/s)",
        "cost",
        "winding",
        "H (rad^2)",
        if limited {
            "  outside limits (rad)"
        } else {
            ""
        }
    );
    for (e, j) in motions.iter().zip(&list) {
        let w = e.shot.winding.map_or("-".to_string(), |w| w.to_string());
        let outside = match j.max_limit_violation {
            Some(v) if limited => format!("  {:>6}{}", "", human(v)),
            _ => String::new(),
        };
        let _ = writeln!(
            o,
            "  {:>wmu$}  {:>14}  {:>8}  {:>10}  {:<6}{outside}",
            mu_text(&e.shot.mu),
            human(e.shot.cost),
            w,
            human(e.shot.h),
            if j.global { "yes" } else { "" }
        );
        if let Some(c) = e.free_cost {
            let _ = writeln!(
                o,
                "  {:>wmu$}  inside the limits: {} (the free extremal costs {})",
                "",
                cyclik::bounds::arcs_line(&e.arcs, &info.joint_names),
                human(c)
            );
        }
        if e.respect == Some("not_found") {
            let _ = writeln!(
                o,
                "  {:>wmu$}  no closed motion inside the limits was found from this extremal: it is shown free, with its violation",
                ""
            );
        }
    }
    // none found is a search that failed: exit 1, and why
    let failed = found.is_empty().then(|| match search.method {
        ExtremalMethod::NewtonFromSeeds { .. } => format!(
            "no periodic extremal found in [{}, {}]^{k} ({}): Newton from {} reached no zero inside; give more --seeds or --samples, or a wider --mu-min/--mu-max",
            human(lo),
            human(hi),
            range.source.reason(),
            starts.as_deref().unwrap_or("its starts"),
        ),
        _ => {
        let (count, first) = failed_samples(&p, lo, hi, a.samples);
        let why = match &first {
            None => "Nᵀe changes sign nowhere, or every refinement stopped above the H tolerance"
                .to_string(),
            Some((mu, e)) => format!(
                "{count} of the {} samples failed, the first at mu = {}: {}",
                a.samples,
                human(*mu),
                one_line(e)
            ),
        };
        let way_out = if first.is_none() {
            "; give a wider --mu-min/--mu-max"
        } else {
            ""
        };
        format!(
            "no periodic extremal found in [{}, {}] ({}) with {} samples: {why}{way_out}",
            human(lo),
            human(hi),
            range.source.reason(),
            a.samples
        )
        }
    });
    Ok(Ran {
        json: ExtremalsJson {
            extremals: list,
            mu_range: [lo, hi],
            mu_range_source: range.source.name(),
            samples: a.samples,
            search: match search.method {
                ExtremalMethod::NewtonFromSeeds { .. } => "newton_from_seeds",
                _ => "brackets",
            },
            seeds: match search.method {
                ExtremalMethod::NewtonFromSeeds { seeds, .. } => Some(seeds),
                _ => None,
            },
            joint_names: info.joint_names.clone(),
            warnings,
        },
        human: o,
        failed,
    })
}

/// How many of the samples' shots fail, and the first failure (μ, why), in
/// chunks of 1024 samples: memory does not grow with `samples`.
fn failed_samples(
    p: &cyclik::SpecProblem,
    lo: f64,
    hi: f64,
    samples: usize,
) -> (usize, Option<(f64, String)>) {
    let (mut count, mut first) = (0, None);
    let mut start = 0;
    while start < samples {
        let end = (start + 1024).min(samples);
        let mus: Vec<f64> = (start..end)
            .map(|k| cyclik::periodic::linspace_at(lo, hi, samples, k))
            .collect();
        for s in p.sweep(&mus).unwrap_or_default() {
            if let Err(e) = &s.result {
                count += 1;
                first.get_or_insert((s.mu, e.to_string()));
            }
        }
        start = end;
    }
    (count, first)
}

/// μ for a person: the number for a scalar μ, the vector otherwise.
fn mu_text(mu: &[f64]) -> String {
    match mu {
        [m] => human(*m),
        m => human_vec(m),
    }
}

/// The Newton starts of a vector μ's search, as they were this run: "3
/// starts (mu = 0, the centre and 1 of the lowest of 401 samples of H, 399
/// of them shot)", with why fewer than --seeds ran when they did. None for
/// brackets.
fn starts_text(method: &ExtremalMethod, samples: usize, asked: usize) -> Option<String> {
    let ExtremalMethod::NewtonFromSeeds {
        seeds,
        from_zero,
        from_centre,
        samples_shot,
    } = *method
    else {
        return None;
    };
    let from_samples = seeds - usize::from(from_zero) - usize::from(from_centre);
    let mut kinds = vec![];
    if from_zero {
        kinds.push("mu = 0".to_string());
    }
    if from_centre {
        kinds.push("the centre of the range".to_string());
    }
    if from_samples > 0 {
        let shot = if samples_shot < samples {
            format!(", {samples_shot} of them shot")
        } else {
            String::new()
        };
        kinds.push(format!(
            "{from_samples} of the lowest of {samples} samples of H{shot}, spread apart"
        ));
    }
    let list = match kinds.as_slice() {
        [one] => one.clone(),
        [a, b] => format!("{a} and {b}"),
        [a, b, c] => format!("{a}, {b} and {c}"),
        _ => "no start".to_string(),
    };
    let plural = if seeds == 1 { "start" } else { "starts" };
    let fewer = if seeds < asked {
        format!(
            "; fewer than the {asked} of --seeds: no other sample lay apart, more --samples give more"
        )
    } else {
        String::new()
    };
    Some(format!("{seeds} {plural} ({list}{fewer})"))
}
