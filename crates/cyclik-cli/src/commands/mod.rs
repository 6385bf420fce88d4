//! One file per command.

mod animate;
pub mod batch;
pub(crate) mod drift;
pub(crate) mod extremals;
mod inspect;
mod limits;
pub(crate) mod periodic;
mod reproduce;
mod ros;
pub(crate) mod solve;
pub(crate) mod sweep;
mod table;
mod trajectory;

use crate::args::{Cmd, ProblemArgs};
use crate::failure::Failure;
use cyclik::{Error, SpecProblem, StartInfo};
use serde::Serialize;

/// What a command computed: its JSON object, its human summary, and, when a
/// search failed, why (exit 1). Nothing is printed: the command line prints
/// one or the other, a batch collects the JSON.
pub(crate) struct Ran<J> {
    /// the `--json` object
    pub(crate) json: J,
    /// the human summary, lines ending in newlines
    pub(crate) human: String,
    /// why a search failed, in one line
    pub(crate) failed: Option<String>,
}

impl<J: Serialize> Ran<J> {
    /// Prints the JSON or the summary; a failed search becomes its failure.
    pub(crate) fn print(self, json: bool) -> Result<(), Failure> {
        if json {
            crate::format::outln(&crate::json::line(&self.json))?;
        } else {
            crate::format::out(&self.human)?;
        }
        match self.failed {
            Some(why) => Err(Failure::Search(why)),
            None => Ok(()),
        }
    }
}

/// The problem and where its start posture came from.
pub(crate) fn build(a: &ProblemArgs) -> Result<(SpecProblem, StartInfo), Failure> {
    let spec = a.spec()?;
    let built = spec.build_any().map_err(|e| match e {
        Error::Periodic(pe) if pe.is_search_failure() => Failure::Search(format!(
            "no best start posture: {}",
            crate::format::one_line(&pe.to_string())
        )),
        e => e.into(),
    })?;
    for w in warnings(&built.1) {
        eprintln!("cyclik: warning: {w}");
    }
    Ok(built)
}

/// The warnings of a run (stderr's lines, and the JSON's `warnings`).
pub(crate) fn warnings(info: &StartInfo) -> Vec<String> {
    info.outside_limits
        .iter()
        .map(|o| format!("{}; running anyway (allow_outside_limits)", o.summary()))
        .chain(info.warnings.iter().cloned())
        .collect()
}

/// How the human output names where the start posture came from.
pub(crate) fn start_note(p: &SpecProblem, info: &StartInfo) -> String {
    use cyclik::StartSource;
    match (info.source, &info.seed) {
        (StartSource::Seed, Some(seed)) => {
            format!(
                "  [found from the seed {}]",
                cyclik::periodic::human_vec(seed)
            )
        }
        (StartSource::Best, _) => {
            "  [best: the start of the least-cost fully periodic optimum]".to_string()
        }
        _ if p.start().first_residual() > 0.0 => format!(
            "  [projected, was {} off the path]",
            cyclik::periodic::human(p.start().first_residual())
        ),
        _ => String::new(),
    }
}

/// Runs one command.
pub(crate) fn dispatch(cmd: Cmd) -> Result<(), Failure> {
    match cmd {
        Cmd::Solve(a) => solve::compute(&a)?.print(a.json),
        Cmd::Sweep(a) => sweep::run(a),
        Cmd::Extremals(a) => extremals::compute(&a)?.print(a.json),
        Cmd::Periodic(a) => periodic::compute(&a)?.print(a.json),
        Cmd::Drift(a) => drift::compute(&a)?.print(a.json),
        Cmd::Batch(a) => batch::run(a),
        Cmd::Reproduce(a) => reproduce::run(a),
        Cmd::Animate(a) => animate::run(a),
        Cmd::Inspect(a) => inspect::run(a),
    }
}

/// μ0 given or zeros, checked against the redundancy.
fn mu0_of<C: cyclik::Chain, T: cyclik::Task, K: cyclik::periodic::Metric>(
    p: &cyclik::Problem<C, T, K>,
    given: &Option<Vec<f64>>,
) -> Result<Vec<f64>, Failure> {
    let k = p.redundancy();
    let mu0 = given.clone().unwrap_or_else(|| vec![0.0; k]);
    if mu0.len() != k {
        return Err(Error::BadInput {
            what: "mu0",
            message: format!(
                "has {} values, the arm's redundancy is {k}: give {k}",
                mu0.len()
            ),
        }
        .into());
    }
    Ok(mu0)
}

/// The period and the least period, as lines of a summary whose values
/// labels are `width` wide.
fn period_lines(period: f64, min_period: Option<f64>, width: usize) -> String {
    let h = crate::format::human;
    let mut o = format!("  {:<w$}{} s\n", "period T", h(period), w = width);
    if let Some(t) = min_period {
        o.push_str(&format!(
            "  {:<w$}{} s  (the least within the joints' velocity and acceleration limits)\n",
            "min period",
            h(t),
            w = width
        ));
    }
    o
}

/// The joint-limit line of a summary (labels `width` wide): how far the
/// motion leaves the joints' limits; nothing for an arm without limits.
fn limit_line(violation: Option<f64>, width: usize) -> String {
    match violation {
        None => String::new(),
        Some(v) if v > 0.0 && v <= 1e-9 => format!(
            "  {:<width$}{} rad  (on a limit, past it by round-off only)\n",
            "limit violation",
            crate::format::human(v)
        ),
        Some(v) if v > 0.0 => format!(
            "  {:<width$}{} rad  (the motion leaves the joints' limits)\n",
            "limit violation",
            crate::format::human(v)
        ),
        Some(_) => format!(
            "  {:<width$}0  (inside the joints' limits at every instant)\n",
            "limit violation"
        ),
    }
}

/// `period = auto` with no limit to meet.
fn no_rate_limits() -> Failure {
    Error::BadInput {
        what: "period",
        message: "is auto, but no joint has a velocity limit (the URDF's) or an acceleration limit: give accel_limits (--accel-limits A1,...), or the period in seconds".into(),
    }
    .into()
}

/// The least period of the motion from μ within the joints' velocity and
/// acceleration limits ([`cyclik::bounds::min_period`]), or `None` without limits.
fn min_period(
    p: &SpecProblem,
    info: &StartInfo,
    (mu, arcs): trajectory::Motion<'_>,
) -> Result<Option<f64>, Failure> {
    Ok(cyclik::bounds::min_period_with(p, mu, arcs, info.rate_limits())?.map(|m| m.period))
}

/// The most any joint leaves its limits along the motion from μ, the true
/// maximum over the period ([`cyclik::bounds::max_limit_violation`]), or `None`
/// when no joint has limits.
fn limit_violation(
    p: &SpecProblem,
    info: &StartInfo,
    (mu, arcs): trajectory::Motion<'_>,
) -> Result<Option<f64>, Failure> {
    Ok(cyclik::bounds::max_limit_violation_with(
        p,
        mu,
        arcs,
        &info.limits,
    )?)
}
