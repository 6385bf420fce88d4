//! The fully periodic optimum (beyond the paper): the start posture moves
//! along the self-motion manifold of x(t0) too, and q(t1) = q(t0),
//! q̇(t1) = q̇(t0) are solved together, so there is no velocity jump at the
//! cycle boundary.

use crate::newton::solve_newton;
use crate::periodic_newton::{PeriodicOptions, PeriodicSolution, periodic_newton};
use crate::search::SearchOptions;
use crate::start::{Basis, Start};
use crate::stationary::{StationaryKind, settle};
use crate::{Metric, PeriodicError, Problem, Task};
use cyclik_kinematics::{Chain, wrap_angle};
use rayon::prelude::*;

/// Newton on (α, μ) for the fully periodic optimum, from the problem's start
/// posture and μ0. The residual G = (Nᵀ(q(t1) − q0), Nᵀ(q̇(t1) − q̇0)); its
/// Jacobian from the variational equations, with the tangents of the start
/// (∂q0/∂α, ∂q̇0/∂α) by central differences at t0 (no whole shot is
/// differenced). The start at α is q_ref + N_ref α projected back onto x(t0),
/// its basis continued from N_ref.
///
/// Its zeros are the stationary points of r*(α), the cost of the fixed-start
/// extremal from the start at α: minima, maxima and saddles alike. A
/// converged solution is classified ([`crate::classify_periodic`]), and one
/// that is a maximum or a saddle is left downhill and solved again, at most
/// `opts.descents` times (`stationary` and `descents` say what came of it).
pub fn solve_periodic<C: Chain + Clone, T: Task + Clone, K: Metric + Clone>(
    problem: &Problem<C, T, K>,
    mu0: &[f64],
    opts: PeriodicOptions,
) -> Result<PeriodicSolution, PeriodicError> {
    let g_tol = opts.checked_g_tol(problem.tol())?;
    let sol = periodic_newton(problem, mu0, opts, g_tol)?;
    settle(problem, sol, opts, g_tol)
}

/// The least-cost fully periodic optimum over the self-motion manifold of
/// x(t0) (redundancy 1) that a screened multistart finds: the manifold is
/// walked from the start posture along N
/// (steps of 0.2 rad, re-projected) until it closes, and `opts.seeds`
/// postures evenly spread along it are screened: r* at each, the fixed-start
/// Newton from μ = 0 (at most 30 shots, one tangent pair each).
/// The periodic Newton starts from the 3 lowest local minima
/// of r* round the loop (warm-started from their μ), and the converged
/// solution of least cost is classified like [`solve_periodic`]'s (and,
/// should it be no minimum, left downhill, with the whole budget: it can only
/// get lower). When none converges, or that is still no minimum, the periodic
/// Newton runs from every other seed at μ = 0 too, and the least cost of all
/// wins. Each seed's shots are held to a step budget of 20 free motions from
/// the start (at least 1000): a seed that wanders near a singular posture
/// fails fast.
pub fn solve_periodic_global<C: Chain + Clone, T: Task + Clone, K: Metric + Clone>(
    problem: &Problem<C, T, K>,
    opts: PeriodicOptions,
) -> Result<PeriodicSolution, PeriodicError> {
    problem.require_scalar("the global periodic search")?;
    let g_tol = opts.checked_g_tol(problem.tol())?;
    let loop_pts = walk_loop(problem, *problem.start(), 0.2)?;
    // exactly `opts.seeds` starts (or every posture of a shorter loop),
    // evenly spread round the loop (a step of ⌊len/seeds⌋ took up to
    // 2·seeds − 1)
    let seeds = opts.seeds.max(1).min(loop_pts.len());
    let candidates: Vec<&Start> = (0..seeds)
        .map(|k| &loop_pts[k * loop_pts.len() / seeds])
        .collect();
    // each seed's shots within a step budget of 20 free motions from the
    // start (at least 1000), as the constrained searches' trials: a seed
    // whose Newton wanders near a singular posture, where one shot can take
    // seventy times the steps, fails fast instead of taking the search's time
    let budget = match crate::shoot(problem, &[0.0], crate::ShotOptions::default()) {
        Ok(free) => (20 * (free.stats.accepted + free.stats.rejected)).max(1000),
        Err(_) => problem.max_steps(),
    };
    // r* at each seed: the fixed-start Newton from μ = 0, the extremal a
    // seed's periodic Newton starts beside (one tangent pair a shot, not two)
    let h_tol = crate::default_h_tol(problem.tol());
    let screen = SearchOptions::new(h_tol).max_shots(SCREEN_SHOTS);
    let screened: Vec<Option<(f64, Vec<f64>)>> = candidates
        .par_iter()
        .map(|s| {
            let p = problem.with_start(s.q0()).ok()?.with_step_budget(budget);
            let sol = solve_newton(&p, &[0.0], screen).ok()?;
            sol.converged.then_some((sol.shot.cost, sol.shot.mu))
        })
        .collect();
    // the periodic Newton first from the lowest local minima of r* round
    // the loop (warm-started from their μ), then, should none converge,
    // from every other seed at μ = 0
    let r = |i: usize| screened[i].as_ref().map_or(f64::INFINITY, |s| s.0);
    let m = candidates.len();
    // neighbours round the loop; a walk that did not close has two ends
    let closed = loop_pts.len() < WALK_MAX;
    let below = |i: usize, j: Option<usize>| j.is_none_or(|j| r(i) <= r(j));
    let before = |i: usize| (i > 0 || closed).then(|| (i + m - 1) % m);
    let after = |i: usize| (i + 1 < m || closed).then(|| (i + 1) % m);
    let mut minima: Vec<usize> = (0..m)
        .filter(|&i| r(i).is_finite() && (m < 3 || (below(i, before(i)) && below(i, after(i)))))
        .collect();
    minima.sort_by(|&a, &b| r(a).total_cmp(&r(b)));
    minima.truncate(SCREENED_MINIMA);
    let run = |i: &usize| -> Result<PeriodicSolution, PeriodicError> {
        let p = problem
            .with_start(candidates[*i].q0())?
            .with_step_budget(budget);
        let mu0 = screened[*i]
            .as_ref()
            .filter(|_| minima.contains(i))
            .map_or(vec![0.0], |s| s.1.clone());
        periodic_newton(&p, &mu0, opts, g_tol)
    };
    let rest: Vec<usize> = (0..m).filter(|i| !minima.contains(i)).collect();
    let mut results: Vec<Result<PeriodicSolution, PeriodicError>> =
        minima.par_iter().map(run).collect();
    if !results
        .iter()
        .any(|r| r.as_ref().is_ok_and(|s| s.converged))
    {
        results.extend(rest.par_iter().map(run).collect::<Vec<_>>());
        return settle(problem, least(results, m)?, opts, g_tol);
    }
    let first = settle(problem, least(results, m)?, opts, g_tol)?;
    let minimum = first
        .stationary
        .as_ref()
        .is_some_and(|st| st.kind == StationaryKind::Minimum);
    if minimum || rest.is_empty() {
        return Ok(first);
    }
    // the minima of r* led to no minimum: every other seed, as a search
    // without the screening would
    let mut results: Vec<Result<PeriodicSolution, PeriodicError>> =
        rest.par_iter().map(run).collect();
    let first_cost = first.shot.cost;
    results.push(Ok(first));
    let winner = least(results, m)?;
    if winner.shot.cost == first_cost && winner.stationary.is_some() {
        return Ok(winner);
    }
    settle(problem, winner, opts, g_tol)
}

/// The converged solution of least cost, or why there is none (of `seeds`).
fn least(
    results: Vec<Result<PeriodicSolution, PeriodicError>>,
    seeds: usize,
) -> Result<PeriodicSolution, PeriodicError> {
    let best = results
        .iter()
        .filter_map(|r| r.as_ref().ok())
        .map(|s| s.residual)
        .fold(f64::INFINITY, f64::min);
    results
        .into_iter()
        .filter_map(|r| r.ok().filter(|s| s.converged))
        .min_by(|a, b| a.shot.cost.total_cmp(&b.shot.cost))
        .ok_or(PeriodicError::NoPeriodicSolution { seeds, best })
}

/// The most shots of a seed's fixed-start Newton solve (r* at the seed).
const SCREEN_SHOTS: usize = 30;
/// The local minima of r* round the loop the periodic Newton starts from
/// first, the lowest.
const SCREENED_MINIMA: usize = 3;

/// The most postures [`walk_loop`] takes: a walk this long did not close.
pub(crate) const WALK_MAX: usize = 400;

/// The self-motion loop of x(t0) (redundancy 1) from `first`: steps of
/// `step` rad along the continued basis, each re-projected onto x(t0), until
/// the walk comes back within 1.5 steps of `first` (at most [`WALK_MAX`]
/// postures).
pub(crate) fn walk_loop<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    first: Start,
    step: f64,
) -> Result<Vec<Start>, PeriodicError> {
    let n = problem.chain().dof();
    let mut loop_pts = vec![];
    let mut cur = first;
    for i in 0..WALK_MAX {
        if i > 5 {
            let d = (0..n)
                .map(|j| wrap_angle(cur.q0()[j] - first.q0()[j]).powi(2))
                .sum::<f64>()
                .sqrt();
            if d < 1.5 * step {
                break;
            }
        }
        loop_pts.push(cur);
        let shift = cur.null().mul(&[step]);
        let guess: Vec<f64> = (0..n).map(|j| cur.q0()[j] + shift[j]).collect();
        let basis = Basis::ContinuedFrom(cur.null());
        cur = Start::new(
            problem.chain(),
            problem.task(),
            &guess,
            basis,
            f64::INFINITY,
        )?;
    }
    Ok(loop_pts)
}
