//! `cyclik extremals`: every periodic extremal in a μ range.

use super::{Ran, build};
use crate::app::Failure;
use crate::args::ExtremalsArgs;
use crate::format::{human, one_line};
use crate::json::{ExtremalJson, ExtremalsJson};
use cyclik::Algorithms;
use cyclik::{Error, ExtremalOptions};
use std::fmt::Write;

pub(crate) fn compute(a: &ExtremalsArgs) -> Result<Ran<ExtremalsJson>, Failure> {
    let (p, info) = build(&a.problem)?;
    p.require_scalar("extremals")?;
    let range = cyclik::mu_range(&p, &info, a.mu_min, a.mu_max)?;
    let (lo, hi) = (range.lo, range.hi);
    if a.samples < 3 {
        return Err(Error::BadInput {
            what: "samples",
            message: format!("{} is too few, at least 3", a.samples),
        }
        .into());
    }
    let mut opts = ExtremalOptions::default().range(lo, hi).samples(a.samples);
    opts.h_tol = a.h_tol;
    let found = p.extremals(opts)?;
    let list: Vec<ExtremalJson> = found
        .iter()
        .map(|e| ExtremalJson {
            max_limit_violation: super::limit_violation(&p, &info, (&e.shot.mu, &[]))
                .ok()
                .flatten(),
            min_period: super::min_period(&p, &info, (&e.shot.mu, &[]))
                .ok()
                .flatten(),
            mu: e.shot.mu.clone(),
            cost: e.shot.cost,
            winding: e.shot.winding,
            h: e.shot.h,
            global: e.global,
            qd0: e.shot.qd0.clone(),
            qd_mismatch: e.shot.qd_mismatch.clone(),
        })
        .collect();
    let mut o = String::new();
    // writing into a String cannot fail
    let _ = writeln!(
        o,
        "cyclik extremals: {} periodic extremals for mu in [{}, {}] rad/s ({})",
        found.len(),
        human(lo),
        human(hi),
        range.source.reason()
    );
    // an arm with joint limits: how far each extremal leaves them
    let limited = list
        .iter()
        .any(|e: &ExtremalJson| e.max_limit_violation.is_some());
    let _ = writeln!(
        o,
        "  {:>12}  {:>14}  {:>8}  {:>10}  global{}",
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
    for (e, j) in found.iter().zip(&list) {
        let w = e.shot.winding.map_or("-".to_string(), |w| w.to_string());
        let outside = match j.max_limit_violation {
            Some(v) if limited => format!("  {:>6}{}", "", human(v)),
            _ => String::new(),
        };
        let _ = writeln!(
            o,
            "  {:>12}  {:>14}  {:>8}  {:>10}  {:<6}{outside}",
            human(e.shot.mu[0]),
            human(e.shot.cost),
            w,
            human(e.shot.h),
            if e.global { "yes" } else { "" }
        );
    }
    // none found is a search that failed: exit 1, and why
    let failed = found.is_empty().then(|| {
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
    });
    Ok(Ran {
        json: ExtremalsJson {
            extremals: list,
            mu_range: [lo, hi],
            mu_range_source: range.source.name(),
            samples: a.samples,
            joint_names: info.joint_names.clone(),
            warnings: super::warnings(&info),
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
            .map(|k| cyclik::linspace_at(lo, hi, samples, k))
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
