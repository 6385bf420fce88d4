//! `cyclik solve`: the periodic extremal from μ0.

use super::{Ran, build, mu0_of, start_note, trajectory};
use crate::args::{MethodArg, SolveArgs};
use crate::failure::Failure;
use crate::format::{human, human_vec, one_line};
use crate::json::{FailureJson, OtherExtremalJson, SearchFailedJson, SolveJson, norm};
use cyclik::Algorithms;
use cyclik::periodic::{Stop, default_h_tol};
use cyclik::{SearchOptions, Solution, SpecProblem};
use serde::Serialize;
use std::fmt::Write;

/// The JSON of `solve`: a solution, or a search that failed at once.
#[derive(Serialize)]
#[serde(untagged)]
pub(crate) enum SolveOut {
    /// the search ran
    Solved(Box<SolveJson>),
    /// its first shot failed
    Failed(SearchFailedJson),
}

pub(crate) fn compute(a: &SolveArgs) -> Result<Ran<SolveOut>, Failure> {
    if !a.problem.auto_period()? {
        return compute_at(a);
    }
    // period auto: a first solve at T = 1, then again at its least period
    let at = |t: f64| {
        let mut b = a.clone();
        b.problem = a.problem.at_period(t);
        b
    };
    let first = compute_at(&at(1.0))?;
    let t = match &first.json {
        SolveOut::Solved(j) if first.failed.is_none() => j.min_period,
        _ => return Ok(first),
    };
    compute_at(&at(t.ok_or_else(super::no_rate_limits)?))
}

fn compute_at(a: &SolveArgs) -> Result<Ran<SolveOut>, Failure> {
    let (p, info) = build(&a.problem)?;
    let mu0 = mu0_of(&p, &a.mu0)?;
    let mut opts = SearchOptions::default()
        .sigma(a.sigma)
        .max_iterations(a.max_iterations)
        .max_shots(a.max_shots);
    opts.h_tol = a.h_tol;
    // the gradient search is closed by Newton (without --method), finished
    // by Newton only where it stops short (--method gradient: the paper's
    // search with its fallback, h_tol its own), or left as it stopped
    // (--no-fallback); Newton alone closes as far as the default
    let closed_with = |opts: SearchOptions| {
        p.solve_closed(&mu0, opts).map(|c| {
            let gradient_iterations = Some(c.gradient.iterations);
            let before = c.closed_by_newton().then_some(c.gradient);
            (c.solution, before, gradient_iterations)
        })
    };
    let result = match (a.method, a.no_fallback) {
        (None | Some(MethodArg::Gradient), true) => p.solve_gradient(&mu0, opts).map(|s| {
            let it = s.iterations;
            (s, None, Some(it))
        }),
        (None, false) => closed_with(opts),
        (Some(MethodArg::Gradient), false) => {
            let mut paper = opts;
            paper.h_tol = Some(opts.h_tol.unwrap_or(default_h_tol(p.tol())));
            closed_with(paper)
        }
        (Some(MethodArg::Newton), _) => p.solve_newton_closed(&mu0, opts).map(|s| (s, None, None)),
    };
    let (sol, before, gradient_iterations) = match result {
        Ok(s) => s,
        Err(e) if e.is_search_failure() => {
            let why = format!(
                "the first shot from mu0 = {} failed: {}",
                human_vec(&mu0),
                one_line(&e.to_string())
            );
            return Ok(Ran {
                json: SolveOut::Failed(SearchFailedJson {
                    converged: false,
                    mu: mu0.clone(),
                    iterations: 0,
                    shots: 1,
                    error: one_line(&e.to_string()),
                    failure: FailureJson::of(&e),
                }),
                human: format!("search failed: {why}\n"),
                failed: Some(why),
            });
        }
        Err(e) => return Err(e.into()),
    };
    // what Newton did after the gradient search: closed a converged one,
    // or finished one that stopped short
    let (mut fallback, mut closed) = (None, None);
    if let Some(g) = &before {
        if g.converged {
            closed = Some(format!(
                "H {} -> {} by Newton from the gradient search's mu ({} iterations, then {})",
                human(g.shot.h),
                human(sol.shot.h),
                g.iterations,
                sol.iterations - g.iterations
            ));
        } else {
            fallback = Some(format!(
                "the gradient search stopped ({}, H = {}); Newton from its last mu {}",
                g.stop,
                human(g.shot.h),
                if sol.converged {
                    "converged".to_string()
                } else {
                    format!("reached H = {}", human(sol.shot.h))
                }
            ));
        }
    }
    // the joint limits: respect replaces a free motion that leaves them
    let free_cost = sol.shot.cost;
    let (sol, arcs, other) = match cyclik::bounds::respect_solve(&p, &info, &sol.shot.mu)? {
        cyclik::bounds::SolveRespected::Unchanged => (sol, vec![], None),
        cyclik::bounds::SolveRespected::Inside {
            mu,
            arcs,
            shots,
            other,
        } => {
            let mut s = sol;
            s.shot = p.shot_within(&mu, &arcs)?;
            s.shots += shots;
            (s, arcs, other)
        }
        cyclik::bounds::SolveRespected::NotFound {
            first,
            tried,
            shots,
        } => {
            let why = super::limits::not_inside(&info, &first, free_cost, tried);
            return Ok(Ran {
                json: SolveOut::Failed(SearchFailedJson {
                    converged: false,
                    mu: sol.shot.mu.clone(),
                    iterations: sol.iterations,
                    shots: sol.shots + shots,
                    error: why.clone(),
                    failure: FailureJson {
                        kind: "outside_limits",
                        t: None,
                        q: None,
                        manipulability: None,
                        max_steps: None,
                        message: why.clone(),
                    },
                }),
                human: format!("no motion inside the limits: {why}\n"),
                failed: Some(why),
            });
        }
    };
    let sampled = trajectory::run(
        &p,
        &info,
        (&sol.shot.mu, &arcs),
        Some(&sol.shot),
        trajectory::Request {
            wanted: trajectory::Wanted::of(&a.trajectory),
            rate: a.rate,
            cycles: a.trajectory_cycles,
        },
    )?;
    let (seam, tr) = (sampled.seam, sampled.rows);
    let mut json = SolveJson::of(&p, &sol);
    json.start_source = info.source.name();
    json.joint_names = info.joint_names.clone();
    json.warnings = super::warnings(&info);
    json.warnings.extend(sampled.warning);
    json.fallback = fallback.as_ref().map(|_| "newton");
    json.closed_by = closed.as_ref().map(|_| "newton");
    json.gradient_iterations = gradient_iterations;
    json.max_limit_violation = super::limit_violation(&p, &info, (&sol.shot.mu, &arcs))?;
    json.min_period = super::min_period(&p, &info, (&sol.shot.mu, &arcs))?;
    super::limits::fill(
        &mut json.limits,
        &mut json.active_limits,
        &p,
        &info,
        (&sol.shot.mu, &arcs),
    )?;
    // the price of the limits: against the free extremal the motion came
    // from (another one's, when respect took another)
    json.unconstrained_cost = match &other {
        Some(o) => Some(o.free_cost),
        None => (!arcs.is_empty()).then_some(free_cost),
    };
    json.respect_other_extremal = other.as_ref().map(|o| OtherExtremalJson {
        first_mu: o.first_mu.clone(),
        extremal_mu: o.extremal_mu.clone(),
        free_cost: o.free_cost,
        tried: o.tried,
    });
    if let Some(w) = super::limits::report_warning(&info, json.max_limit_violation) {
        eprintln!("cyclik: warning: {w}");
        json.warnings.push(w);
    }
    json.seam = Some(seam);
    if let Some(tr) = tr {
        json.trajectory_columns = Some(tr.columns);
        json.trajectory = Some(tr.rows);
    }
    let mut text = summary(
        &p,
        &sol,
        &start_note(&p, &info),
        fallback.as_deref(),
        closed.as_deref(),
    );
    text.push_str(&super::period_lines(json.period, json.min_period, 18));
    text.push_str(&super::limit_line(json.max_limit_violation, 18));
    text.push_str(&super::limits::arcs_text(
        &info,
        &arcs,
        json.unconstrained_cost,
        18,
    ));
    if let Some(o) = &other {
        let r = &o.first_reached;
        let _ = writeln!(
            text,
            "  {:<18}mu = {} (free cost {}): from the free extremal at mu = {} no motion inside was found (joint {} stayed {} rad beyond its {} limit); the least inside of the {} other extremals of the default range",
            "other extremal",
            human_vec(&o.extremal_mu),
            human(o.free_cost),
            human_vec(&o.first_mu),
            r.joint + 1,
            human(r.excess.max(0.0)),
            r.side.name(),
            o.tried
        );
        if arcs.is_empty() {
            let _ = writeln!(
                text,
                "  {:<18}{}  (the free extremal solve found, which leaves the limits)",
                "free cost",
                human(free_cost)
            );
        }
    }
    let failed = (!sol.converged).then(|| {
        format!(
            "the {} search did not converge: {} (H = {}, mu = {})",
            sol.method.name(),
            sol.stop,
            human(sol.shot.h),
            human_vec(&sol.shot.mu)
        )
    });
    Ok(Ran {
        json: SolveOut::Solved(Box::new(json)),
        human: text,
        failed,
    })
}

fn summary(
    p: &SpecProblem,
    s: &Solution,
    note: &str,
    fallback: Option<&str>,
    closed: Option<&str>,
) -> String {
    let shot = &s.shot;
    let mut o = String::new();
    // writing into a String cannot fail
    let search = match (closed, fallback) {
        (Some(_), _) => "gradient search closed by Newton".to_string(),
        (None, Some(_)) => "gradient search finished by Newton".to_string(),
        _ => format!("{} search", s.method.name()),
    };
    let _ = writeln!(o, "cyclik solve: {} cost, {search}", p.cost().name());
    let _ = writeln!(o, "  converged         {}", s.converged);
    if s.stop != Stop::Converged {
        let _ = writeln!(o, "  stopped because   {}", s.stop);
    }
    if let Some(f) = fallback {
        let _ = writeln!(o, "  fallback          {f}");
    }
    if let Some(c) = closed {
        let _ = writeln!(o, "  closed            {c}");
    }
    let start = p.start();
    let _ = writeln!(o, "  start posture q0  {} rad{note}", human_vec(&shot.q0));
    let _ = writeln!(o, "  manipulability w  {}", human(start.manipulability()));
    let _ = writeln!(o, "  mu                {} rad/s", human_vec(&shot.mu));
    let _ = writeln!(o, "  qd(t0)            {} rad/s", human_vec(&shot.qd0));
    let _ = writeln!(o, "  H = |e|^2/2       {} rad^2", human(shot.h));
    let _ = writeln!(o, "  cost r            {}", human(shot.cost));
    let _ = writeln!(
        o,
        "  iterations        {}  ({} shots)",
        s.iterations, s.shots
    );
    let mism = norm(&shot.qd_mismatch);
    // a jump is there when it is well above what the integrator can resolve
    let remark = if mism > 1e3 * p.tol() {
        "the velocity jumps at the cycle boundary"
    } else {
        "no velocity jump at the cycle boundary"
    };
    let _ = writeln!(o, "  |qd(t1) - qd(t0)| {} rad/s  ({remark})", human(mism));
    let _ = match shot.winding {
        Some(w) => writeln!(o, "  winding (θ2, θ3)  {w}"),
        None => writeln!(o, "  winding (θ2, θ3)  n/a (not a 3-link arm)"),
    };
    o
}
