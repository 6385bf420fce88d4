//! `cyclik periodic`: the fully periodic optimum, and what kind of
//! stationary point of r* along the self-motion set it is.

use super::{Ran, build, mu0_of, start_note, trajectory};
use crate::args::PeriodicArgs;
use crate::failure::Failure;
use crate::format::{human, human_vec, one_line};
use crate::json::{FailureJson, PeriodicJson, SearchFailedJson, norm};
use cyclik::Algorithms;
use cyclik::PeriodicOptions;
use cyclik::periodic::StationaryKind;
use serde::Serialize;
use std::fmt::Write;

/// The JSON of `periodic`: a solution, or a search that failed at once.
#[derive(Serialize)]
#[serde(untagged)]
pub(crate) enum PeriodicOut {
    /// the search ran
    Solved(Box<PeriodicJson>),
    /// it failed outright
    Failed(SearchFailedJson),
}

pub(crate) fn compute(a: &PeriodicArgs) -> Result<Ran<PeriodicOut>, Failure> {
    if !a.problem.auto_period()? {
        return compute_at(a);
    }
    // period auto: a first search at T = 1, then again at its least period
    let at = |t: f64| {
        let mut b = a.clone();
        b.problem = a.problem.at_period(t);
        b
    };
    let first = compute_at(&at(1.0))?;
    let t = match &first.json {
        PeriodicOut::Solved(j) if first.failed.is_none() => j.min_period,
        _ => return Ok(first),
    };
    compute_at(&at(t.ok_or_else(super::no_rate_limits)?))
}

fn compute_at(a: &PeriodicArgs) -> Result<Ran<PeriodicOut>, Failure> {
    let (p, info) = build(&a.problem)?;
    let mu0 = mu0_of(&p, &a.mu0)?;
    if a.global {
        // a one-dimensional manifold only: bad input otherwise
        p.require_scalar("the global periodic search (--global)")?;
    }
    let mut opts = PeriodicOptions::default().max_shots(a.max_shots);
    opts.g_tol = a.g_tol;
    let result = if a.global {
        p.solve_periodic_global(opts)
    } else {
        p.solve_periodic(&mu0, opts)
    };
    let s = match result {
        Ok(s) => s,
        Err(e) if e.is_search_failure() => {
            let why = format!("the periodic search failed: {}", one_line(&e.to_string()));
            return Ok(Ran {
                json: PeriodicOut::Failed(SearchFailedJson {
                    converged: false,
                    mu: mu0.clone(),
                    iterations: 0,
                    shots: 0,
                    error: one_line(&e.to_string()),
                    failure: FailureJson::of(&e),
                }),
                human: format!("periodic search failed: {}\n", one_line(&e.to_string())),
                failed: Some(why),
            });
        }
        Err(e) => return Err(e.into()),
    };
    // the motion again from the periodic start, μ in that start's own basis
    // (q̇0 = J⁺ẋ − Nμ with J⁺ẋ ⟂ N, so μ = −Nᵀq̇0)
    let free_from = p.with_start(&s.shot.q0)?;
    let mu = free_from.start().null().mul_t(&s.shot.qd0);
    let mu: Vec<f64> = mu[..p.redundancy()].iter().map(|v| -v).collect();
    // under respect, the least-cost periodic motion inside the limits when
    // the free one leaves them
    let (from, mu, inside) = match cyclik::bounds::respect_periodic(&free_from, &info, &mu)? {
        None => (free_from, mu, None),
        Some(cyclik::bounds::PeriodicRespected::Inside(b)) => {
            let (q, m, w) = *b;
            (q, m, Some(w))
        }
        Some(cyclik::bounds::PeriodicRespected::Reached(r)) => {
            return Err(Failure::Search(super::limits::periodic_not_inside(
                &info,
                &r,
                s.shot.cost,
            )));
        }
    };
    let arcs: Vec<cyclik::periodic::LimitArc> = inside
        .as_ref()
        .map(|w| w.within.arcs.clone())
        .unwrap_or_default();
    let shot = match &inside {
        Some(_) => from.shot_within(&mu, &arcs)?,
        None => s.shot.clone(),
    };
    let residual = match &inside {
        // ½‖G‖² of the constrained motion, G = (Nᵀe, Nᵀ(q̇(t1) − q̇0))
        Some(_) => {
            let g = from.start().null().mul_t(&shot.qd_mismatch);
            let g2: f64 = g[..from.redundancy()].iter().map(|v| v * v).sum();
            0.5 * (shot.nte.iter().map(|v| v * v).sum::<f64>() + g2)
        }
        None => s.residual,
    };
    let sampled = trajectory::run(
        &from,
        &info,
        (&mu, &arcs),
        None,
        trajectory::Request {
            wanted: trajectory::Wanted::of(&a.trajectory),
            rate: a.rate,
            cycles: a.trajectory_cycles,
        },
    )?;
    let seam = sampled.seam;
    let mism = norm(&shot.qd_mismatch);
    let (columns, rows) = match sampled.rows {
        Some(t) => (Some(t.columns), Some(t.rows)),
        None => (None, None),
    };
    let max_limit_violation = super::limit_violation(&from, &info, (&mu, &arcs))?;
    let min_period = super::min_period(&from, &info, (&mu, &arcs))?;
    let (mut limits, mut active_limits) = (None, vec![]);
    super::limits::fill(&mut limits, &mut active_limits, &from, &info, (&mu, &arcs))?;
    let mut warnings = super::warnings(&info);
    if let Some(w) = super::limits::report_warning(&info, max_limit_violation) {
        eprintln!("cyclik: warning: {w}");
        warnings.push(w);
    }
    warnings.extend(sampled.warning);
    let (kind_line, not_minimum) = match &inside {
        Some(w) => (
            Some(super::limits::periodic_kind_line(w)),
            match w.kind {
                Some(cyclik::periodic::StationaryKind::Minimum) => None,
                Some(k) => Some(format!(
                    "the motion inside the limits is a {} of the constrained cost along the self-motion set, not a minimum: a start nearby may cost less (give another --q0 or --seed to search from)",
                    k.name()
                )),
                None if w.at_edge => None,
                None => Some(format!(
                    "the search near the free optimum's start stopped at |g| = {} before g = 0, so the velocity jumps at the cycle boundary: give another --q0 or --seed to search from",
                    human(w.g_norm)
                )),
            },
        ),
        None => stationary_lines(&s),
    };
    if let Some(w) = not_minimum {
        eprintln!("cyclik: warning: {w}");
        warnings.push(w);
    }
    let (json_period, json_min_period, json_violation) = (
        cyclik::Task::period(from.task()),
        min_period,
        max_limit_violation,
    );
    let json = PeriodicJson {
        warnings,
        max_limit_violation,
        limits,
        active_limits,
        unconstrained_cost: inside.as_ref().map(|_| s.shot.cost),
        respect_search: inside.as_ref().map(|w| crate::json::RespectSearchJson {
            starts: w.points,
            inside: w.feasible,
            evaluations: w.evaluations,
            at_edge: w.at_edge,
            fixed_start_free_cost: w.free_cost,
            routes: w
                .routes
                .iter()
                .map(|r| crate::json::RouteJson {
                    from: r.from,
                    to: r.to,
                    starts: r.starts,
                    least_cost: r.least_cost,
                })
                .collect(),
            route: w.route,
        }),
        min_period,
        period: cyclik::Task::period(from.task()),
        converged: s.converged,
        q0: shot.q0.clone(),
        alpha: if inside.is_some() {
            vec![]
        } else {
            s.alpha.clone()
        },
        mu: shot.mu.clone(),
        qd0: shot.qd0.clone(),
        cost: shot.cost,
        h: shot.h,
        residual,
        qd_mismatch: shot.qd_mismatch.clone(),
        qd_mismatch_norm: mism,
        winding: shot.winding.or(s.shot.winding.filter(|_| inside.is_none())),
        iterations: s.iterations,
        shots: s.shots,
        global_search: a.global,
        stop: (!s.converged).then(|| s.stop.to_string()),
        kind: match &inside {
            Some(w) => w.kind.map(|k| k.name()),
            None => s.stationary.as_ref().map(|st| st.kind.name()),
        },
        curvature: match &inside {
            Some(_) => vec![],
            None => s
                .stationary
                .as_ref()
                .map(|st| st.curvature.clone())
                .unwrap_or_default(),
        },
        constant_directions: match &inside {
            Some(_) => 0,
            None => s.stationary.as_ref().map_or(0, |st| st.constant),
        },
        descents: s.descents,
        start_source: info.source.name(),
        joint_names: info.joint_names.clone(),
        seam: Some(seam),
        trajectory_columns: columns,
        trajectory: rows,
    };
    let mut o = String::new();
    // writing into a String cannot fail
    let _ = writeln!(
        o,
        "cyclik periodic: fully periodic motion ({} cost{})",
        p.cost().name(),
        if a.global { ", whole manifold" } else { "" }
    );
    let _ = writeln!(o, "  converged          {}", s.converged);
    if !s.converged {
        let _ = writeln!(o, "  stopped because    {}", s.stop);
    }
    let _ = writeln!(
        o,
        "  searched from      {} rad{}",
        human_vec(p.start().q0()),
        start_note(&p, &info)
    );
    let _ = writeln!(o, "  start posture q0   {} rad", human_vec(&shot.q0));
    let _ = writeln!(o, "  mu                 {} rad/s", human_vec(&shot.mu));
    let _ = writeln!(o, "  qd(t0)             {} rad/s", human_vec(&shot.qd0));
    let _ = writeln!(o, "  cost r             {}", human(shot.cost));
    let _ = writeln!(
        o,
        "  |q(t1) - q(t0)|    {} rad",
        human((2.0 * shot.h).sqrt())
    );
    let remark = if mism <= 1e3 * p.tol() {
        "  (no velocity jump at the cycle boundary)"
    } else {
        "  (the velocity jumps at the cycle boundary)"
    };
    let _ = writeln!(o, "  |qd(t1) - qd(t0)|  {} rad/s{remark}", human(mism));
    if let Some(line) = kind_line {
        let _ = writeln!(o, "  stationary kind    {line}");
    }
    o.push_str(&super::limits::arcs_text(
        &info,
        &arcs,
        inside.as_ref().map(|_| s.shot.cost),
        19,
    ));
    if s.descents > 0 {
        let _ = writeln!(
            o,
            "  descents           {}  (downhill from a stationary point that was no minimum, then solved again)",
            s.descents
        );
    }
    let _ = writeln!(
        o,
        "  iterations         {}  ({} shots)",
        s.iterations, s.shots
    );
    o.push_str(&super::period_lines(json_period, json_min_period, 19));
    o.push_str(&super::limit_line(json_violation, 19));
    let failed = s.failure_line((!a.global).then_some("--global"));
    Ok(Ran {
        json: PeriodicOut::Solved(Box::new(json)),
        human: o,
        failed,
    })
}

/// The human line of the second-order check (none when the search did not
/// converge), and the warning when the result is not a minimum of r* along
/// the self-motion set.
fn stationary_lines(s: &cyclik::PeriodicSolution) -> (Option<String>, Option<String>) {
    if !s.converged {
        return (None, None);
    }
    let Some(st) = &s.stationary else {
        return (
            Some("not checked (a fixed-start solve of the check did not converge)".into()),
            None,
        );
    };
    let curv = match st.curvature.as_slice() {
        [c] => format!("curvature {}", human(*c)),
        cs => format!("curvatures {}", human_vec(cs)),
    };
    let line = format!("{} ({curv} along the self-motion set)", st.kind.name());
    let (what, why) = match st.kind {
        StationaryKind::Minimum if st.constant > 0 => {
            let dirs = match st.constant {
                1 => "1 direction".to_string(),
                c => format!("{c} directions"),
            };
            let far = cyclik::periodic::FLAT_PROBES[cyclik::periodic::FLAT_PROBES.len() - 1];
            return (
                Some(format!(
                    "{line}; r* is the same along {dirs} of the set (probed to ±{far} rad): one of a family of equal optima"
                )),
                None,
            );
        }
        StationaryKind::Minimum => return (Some(line), None),
        StationaryKind::Flat => (
            "flat",
            "too small to resolve, and r* lower farther along it: not shown to be a minimum",
        ),
        StationaryKind::Maximum => ("a maximum", "not a minimum: r* falls on every side"),
        _ => ("a saddle", "not a minimum: r* falls along some direction"),
    };
    // --global takes a scalar μ only
    let global = if s.alpha.len() == 1 {
        "; --global searches the whole set"
    } else {
        ""
    };
    let after = match s.descents {
        0 => String::new(),
        1 => ", after 1 descent".into(),
        d => format!(", after {d} descents"),
    };
    (
        Some(format!("{line}, {why}")),
        Some(format!(
            "the periodic solution is {what} of the fixed-start cost r* along the self-motion set ({curv}{after}): {why}{global}"
        )),
    )
}

#[cfg(test)]
mod tests {
    use super::stationary_lines;
    use cyclik::{Algorithms, PeriodicOptions, ProblemSpec};

    #[test]
    fn a_maximum_left_as_it_is_says_so_in_one_warning_line() {
        // beside a maximum of Task 1's r*, without the descent
        let (p, _) = ProblemSpec::default()
            .q0(&[0.455, -1.769, 1.896])
            .build_any()
            .unwrap();
        let mu = p.solve_newton(&[0.0], Default::default()).unwrap().shot.mu;
        let s = p
            .solve_periodic(&mu, PeriodicOptions::default().descents(0))
            .unwrap();
        let (line, warning) = stationary_lines(&s);
        let line = line.unwrap();
        assert!(
            line.starts_with("maximum (curvature -2.94")
                && line
                    .ends_with("along the self-motion set), not a minimum: r* falls on every side"),
            "{line}"
        );
        let warning = warning.unwrap();
        assert!(!warning.contains('\n'), "{warning}");
        assert!(
            warning.starts_with("the periodic solution is a maximum of the fixed-start cost r*"),
            "{warning}"
        );
        // converged to the minimum: a line, no warning
        let s = p.solve_periodic(&mu, PeriodicOptions::default()).unwrap();
        let (line, warning) = stationary_lines(&s);
        assert!(line.unwrap().starts_with("minimum (curvature 0.7587"));
        assert_eq!(warning, None);
    }
}
