//! `cyclik animate`: the solution as an animated SVG, alone or beside the
//! local method; a planar arm in one panel, a robot in three orthographic
//! views.

use super::mu0_of;
use crate::args::{AnimateArgs, CompareWith};
use crate::failure::Failure;
use crate::format::{human, one_line};
use cyclik::Algorithms;
use cyclik::output::write_atomic;
use cyclik::periodic::{Metric, default_h_tol};
use cyclik::{Chain, Error, Problem, SearchOptions, Solution, Task};

pub(super) fn run(a: AnimateArgs) -> Result<(), Failure> {
    use crate::reproduce::motion;
    if let Some(ext) = a.out.extension()
        && !ext.eq_ignore_ascii_case("svg")
    {
        return Err(Error::BadInput {
            what: "out",
            message: format!(
                "{} names a .{} file, but animate writes SVG: give --out NAME.svg",
                a.out.display(),
                ext.to_string_lossy()
            ),
        }
        .into());
    }
    let spec = a.problem.spec()?;
    if spec.robot.is_some() {
        return run_spatial(a);
    }
    // the planar drawing has no joint limits to keep
    if spec.lower.is_some() || spec.upper.is_some() {
        return Err(Error::BadInput {
            what: "lower/upper",
            message: "animate draws a planar arm's free motion and keeps no limits: drop lower and upper (solve --lower … --upper … --trajectory FILE.csv gives the motion inside them)".into(),
        }
        .into());
    }
    let p = spec.build()?;
    let mu0 = mu0_of(&p, &a.mu0)?;
    let cycles = cycles_of(&a)?;
    let sol = search(&p, &mu0, false)?;
    let doc = match a.compare {
        Some(CompareWith::Local) => motion::compare_svg(&p, &sol.shot.mu, cycles)?,
        None => motion::motion_svg(&p, &sol.shot.mu, cycles, "periodic optimum")?,
    };
    write_atomic(&a.out, doc.svg.as_bytes())?;
    crate::format::outln(&format!(
        "wrote {} ({} cycles, mu = {} rad/s)",
        a.out.display(),
        cycles,
        crate::format::human_vec(&sol.shot.mu)
    ))?;
    Ok(())
}

/// A robot: three orthographic views (front, side, top), the local method
/// overlaid with `--compare local`. The search is `solve`'s default: the
/// gradient search, finished by Newton where it stops short.
fn run_spatial(a: AnimateArgs) -> Result<(), Failure> {
    let (p, info) = super::build(&a.problem)?;
    let mu0 = mu0_of(&p, &a.mu0)?;
    let cycles = cycles_of(&a)?;
    let sol = search(&p, &mu0, true)?;
    // the joint limits, as solve keeps them: the motion drawn is the one
    // inside them (the comparison with the local method draws the free one
    // and says so)
    let (mu, arcs, changed) = match cyclik::bounds::respect_solve(&p, &info, &sol.shot.mu)? {
        cyclik::bounds::SolveRespected::Unchanged => (sol.shot.mu.clone(), vec![], false),
        cyclik::bounds::SolveRespected::Inside { mu, arcs, .. } => (mu, arcs, true),
        cyclik::bounds::SolveRespected::NotFound { first, tried, .. } => {
            return Err(Failure::Search(super::limits::not_inside(
                &info,
                &first,
                sol.shot.cost,
                tried,
            )));
        }
    };
    let doc = match a.compare {
        Some(CompareWith::Local) => {
            if changed {
                let inside = if arcs.is_empty() {
                    format!(
                        "takes the extremal at mu = {}",
                        crate::format::human_vec(&mu)
                    )
                } else {
                    format!(
                        "rests {}",
                        cyclik::bounds::arcs_line(&arcs, &info.joint_names)
                    )
                };
                let w = format!(
                    "the free motion drawn beside the local method leaves the joints' limits (respect {inside} in solve and in animate without --compare)"
                );
                eprintln!("cyclik: warning: {w}");
            }
            crate::views::compare_views(&p, &sol.shot.mu, cycles)?
        }
        None => crate::views::motion_views(&p, (&mu, &arcs), cycles, &info)?,
    };
    if a.compare.is_none() && !arcs.is_empty() {
        crate::format::outln(&format!(
            "inside the limits: {}",
            cyclik::bounds::arcs_line(&arcs, &info.joint_names)
        ))?;
    }
    write_atomic(&a.out, doc.svg.as_bytes())?;
    // what is drawn: the free search's motion, or respect's inside the limits
    let what = if changed && a.compare.is_none() {
        format!(
            "the motion inside the limits from the {} search's, mu = {} rad/s",
            sol.method.name(),
            crate::format::human_vec(&mu)
        )
    } else {
        format!(
            "{} search, H = {}, mu = {} rad/s",
            sol.method.name(),
            human(sol.shot.h),
            crate::format::human_vec(&sol.shot.mu)
        )
    };
    crate::format::outln(&format!(
        "wrote {} (three views, {} cycle{}, {what})",
        a.out.display(),
        cycles,
        if cycles == 1 { "" } else { "s" },
    ))?;
    Ok(())
}

/// `--cycles`, by default 1 (10 with `--compare`), at most 100.
fn cycles_of(a: &AnimateArgs) -> Result<usize, Failure> {
    let cycles = a.cycles.unwrap_or(if a.compare.is_some() { 10 } else { 1 });
    if !(1..=100).contains(&cycles) {
        return Err(Error::BadInput {
            what: "cycles",
            message: format!("{cycles} must be between 1 and 100"),
        }
        .into());
    }
    Ok(cycles)
}

/// The gradient search from μ0, finished by Newton when it stops short and
/// `fallback` says so; a search that does not converge writes nothing.
fn search<C: Chain, T: Task, K: Metric>(
    p: &Problem<C, T, K>,
    mu0: &[f64],
    fallback: bool,
) -> Result<Solution, Failure>
where
    Problem<C, T, K>: Algorithms,
{
    let result = if fallback {
        // the paper's search, finished by Newton where it stops short
        p.solve_closed(mu0, SearchOptions::new(default_h_tol(p.tol())))
            .map(|c| c.solution)
    } else {
        p.solve_gradient(mu0, SearchOptions::default())
    };
    match result {
        Ok(s) if s.converged => Ok(s),
        Ok(s) => {
            let why = format!("the search did not converge ({}): nothing written", s.stop);
            crate::format::outln(&why)?;
            Err(Failure::Search(why))
        }
        Err(e) if e.is_search_failure() => {
            let why = format!("the search failed: {}", one_line(&e.to_string()));
            crate::format::outln(&why)?;
            Err(Failure::Search(why))
        }
        Err(e) => Err(e.into()),
    }
}
