//! Joint limits respected by the fully periodic optimum (redundancy 1,
//! beyond the paper): the start moves along the self-motion loop of x(t0)
//! too, and the result is the least-cost closed motion inside the bounds
//! over every start on the loop that is itself inside.
//!
//! At a start s on the loop, r_c(s) is the cost of the least-cost closed
//! motion inside the bounds from there ([`crate::solve_within`], continued
//! from the fixed-start extremal a solve from μ = 0 finds there). The
//! constrained periodic optimum is the least r_c over the starts inside the
//! bounds: the loop is walked in steps of 0.05 rad (a turning joint moved by
//! whole turns into its bounds where that brings it there), r_c evaluated at
//! every start inside, in parallel, and the least refined by Brent's
//! minimisation between its neighbours. Where the least lies inside the
//! loop's feasible part, r_c is stationary there, and its derivative along
//! the loop is the null-space part g of q̇(t1) − q̇(t0): the cost places its
//! least only to the square root of its accuracy, so the result is the root
//! of g beside it (regula falsi), where the velocity is continuous across
//! the cycle boundary. Where the least lies at the edge, the start rests on
//! a bound and the velocity jumps (the result says so).

use crate::periodic::walk_loop;
use crate::routes::{Route, routes_of};
use crate::search::SearchOptions;
use crate::within::{JointBounds, WithinOptions, WithinReached, WithinSolution, solve_within};
use crate::{Basis, Metric, PeriodicError, Problem, Start, Task, solve_newton};
use cyclik_kinematics::Chain;
use rayon::prelude::*;

/// Options of [`solve_periodic_within`](crate::solve_periodic_within).
#[derive(Clone, Debug)]
#[non_exhaustive]
pub struct PeriodicWithinOptions {
    /// the step of the walk along the loop, in rad
    pub step: f64,
    /// the constrained search at each start
    pub within: WithinOptions,
    /// the fixed-start Newton search at each start
    pub search: SearchOptions,
    /// the most evaluations of r_c in the refinement
    pub refine: usize,
}

impl Default for PeriodicWithinOptions {
    /// Steps of 0.05 rad, [`WithinOptions::default`], Newton to 50·tol² in
    /// at most 10 iterations, 40 evaluations of the refinement.
    fn default() -> Self {
        Self {
            step: 0.05,
            within: WithinOptions::default(),
            search: SearchOptions::default().max_iterations(10),
            refine: 40,
        }
    }
}

/// The fully periodic optimum inside the bounds.
#[derive(Clone, Debug, PartialEq)]
pub struct PeriodicWithin {
    /// its start (the basis continued along the loop: `within.mu` is in it)
    pub start: Start,
    /// the closed motion inside the bounds from there
    pub within: WithinSolution,
    /// the cost of the free fixed-start extremal from the same start
    pub free_cost: f64,
    /// the least lies at the edge of the loop's part inside the bounds: the
    /// start rests on a bound and the velocity jumps at the cycle boundary
    pub at_edge: bool,
    /// the starts walked along the loop
    pub points: usize,
    /// of them inside the bounds, with a closed motion inside found
    pub feasible: usize,
    /// constrained searches run (walk and refinement)
    pub evaluations: usize,
    /// the routes: the runs of consecutive starts with a motion inside,
    /// ordered by where they begin along the loop
    pub routes: Vec<Route>,
    /// what kind of stationary point of the constrained cost along the
    /// self-motion set the start is: the walk's least is a minimum (at the
    /// edge where `at_edge`); the search near a start classifies its root by
    /// the Hessian there; `None` where that search stopped before g = 0
    /// away from the bounds (then `g_norm` says how far)
    pub kind: Option<crate::StationaryKind>,
    /// ‖g‖ at the result of the search near a start (0 for the walk, whose
    /// result is the root of g or at the edge)
    pub g_norm: f64,
    /// the route the result lies on (an index into `routes`); `None` for
    /// the search near a start ([`crate::solve_periodic_within_near`]),
    /// which walks no routes
    pub route: Option<usize>,
}

/// The furthest [`solve_periodic_within`](crate::solve_periodic_within) came when no start gave a closed
/// motion inside the bounds.
#[derive(Clone, Debug, PartialEq)]
pub struct PeriodicReached {
    /// the starts walked along the loop
    pub points: usize,
    /// of them inside the bounds
    pub inside: usize,
    /// the constrained search that came closest, from a start inside (its
    /// least excess); `None` when no start on the loop is inside
    pub closest: Option<WithinReached>,
}

/// One start on the loop, with the fixed-start extremal's μ there.
pub(crate) struct Point {
    pub(crate) start: Start,
    pub(crate) mu: Option<Vec<f64>>,
}

/// A refinement's evaluation: u, the start, its motion inside (with the
/// free cost) and g = Nᵀ(q̇(t1) − q̇(t0)).
type Found = (f64, Point, (WithinSolution, f64), f64);

/// The result of the constrained search at a start.
pub(crate) type Eval = Option<Result<(WithinSolution, f64), WithinReached>>;

/// The joints a whole turn (2π) of which leaves the tool where it is: the
/// revolute joints, found from the chain's own forward kinematics at `q`.
fn turning_joints<C: Chain>(chain: &C, q: &[f64]) -> Vec<bool> {
    let x = chain.forward(q);
    let m = chain.task_dim();
    let scale = 1e-9 * (1.0 + chain.reach());
    (0..q.len())
        .map(|j| {
            let mut turned = q.to_vec();
            turned[j] += std::f64::consts::TAU;
            let y = chain.forward(&turned);
            (0..m).all(|i| (x[i] - y[i]).abs() <= scale)
        })
        .collect()
}

/// The start with each turning joint moved by whole turns into its bounds
/// where a turn brings it there (the walk along the loop winds them).
fn wrapped<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    start: Start,
    bounds: &JointBounds,
    turns: &[bool],
) -> Start {
    let tau = std::f64::consts::TAU;
    let mut q = start.q0().to_vec();
    let mut moved = false;
    for (j, v) in q.iter_mut().enumerate() {
        let (lo, hi) = (bounds.lower()[j], bounds.upper()[j]);
        if !(turns[j] && lo.is_finite() && hi.is_finite()) || (*v > lo && *v < hi) {
            continue;
        }
        let k = ((lo - *v) / tau).ceil();
        let w = *v + k * tau;
        if w > lo && w < hi {
            *v = w;
            moved = true;
        }
    }
    if !moved {
        return start;
    }
    // the same posture (a turning joint turned whole turns): no projection
    // moves it, and the null space is the same
    Start::new(
        problem.chain(),
        problem.task(),
        &q,
        Basis::ContinuedFrom(start.null()),
        f64::INFINITY,
    )
    .unwrap_or(start)
}

/// Whether every joint of `q` lies strictly inside `bounds`.
pub(crate) fn inside(bounds: &JointBounds, q: &[f64]) -> bool {
    q.iter()
        .enumerate()
        .all(|(j, &v)| v > bounds.lower()[j] && v < bounds.upper()[j])
}

/// The constrained search at a start: `None` when the start is outside the
/// bounds or has no fixed-start extremal, else its motion inside (with the
/// free cost) or how close it came.
pub(crate) fn evaluate<C, T, K>(
    problem: &Problem<C, T, K>,
    bounds: &JointBounds,
    point: &Point,
    opts: &PeriodicWithinOptions,
) -> Result<Eval, PeriodicError>
where
    C: Chain + Clone,
    T: Task + Clone,
    K: Metric + Clone,
{
    let Some(mu) = &point.mu else {
        return Ok(None);
    };
    if !inside(bounds, point.start.q0()) {
        return Ok(None);
    }
    let p = problem.with_prepared_start(point.start);
    let free = crate::shoot(&p, mu, crate::ShotOptions::default())?;
    Ok(Some(
        solve_within(&p, bounds, mu, &opts.within)?.map(|w| (w, free.cost)),
    ))
}

/// The fixed-start extremal at `start`, continued from μ; `None` when
/// Newton does not converge there.
pub(crate) fn extremal_at<C, T, K>(
    problem: &Problem<C, T, K>,
    start: Start,
    mu: &[f64],
    opts: &PeriodicWithinOptions,
) -> Result<Option<Vec<f64>>, PeriodicError>
where
    C: Chain + Clone,
    T: Task + Clone,
    K: Metric + Clone,
{
    let p = problem.with_prepared_start(start);
    match solve_newton(&p, mu, opts.search) {
        Ok(s) if s.converged => Ok(Some(s.shot.mu)),
        Ok(_) => Ok(None),
        Err(e) if e.is_search_failure() => Ok(None),
        Err(e) => Err(e),
    }
}

/// The least-cost fully periodic motion inside `bounds` for redundancy 1:
/// over the starts on the self-motion loop of x(t0) from `from` (the free
/// periodic optimum's start, `mu` its fixed-start extremal), the least cost
/// of a closed motion inside the bounds (see the module's essay).
/// `Ok(Err(reached))` when no start gives one.
pub(crate) fn walk_within<C, T, K>(
    problem: &Problem<C, T, K>,
    bounds: &JointBounds,
    from: Start,
    mu: &[f64],
    opts: &PeriodicWithinOptions,
) -> Result<Result<PeriodicWithin, PeriodicReached>, PeriodicError>
where
    C: Chain + Clone + Sync,
    T: Task + Clone + Sync,
    K: Metric + Clone + Sync,
{
    problem.require_scalar("joint limits respected by the fully periodic optimum")?;
    problem.check_mu(mu)?;
    let n = problem.chain().dof();
    bounds.check_len(n)?;
    if !(opts.step > 0.0 && opts.step.is_finite()) {
        return Err(PeriodicError::BadValue {
            what: "the loop's step",
            value: opts.step,
            want: "finite and positive",
        });
    }
    // the loop; at each start inside the bounds, the fixed-start extremal
    // from μ = 0 (as a fixed-start solve from there finds it) and the
    // constrained search from it, the starts in parallel; the trial shots
    // within a step budget of 20 free motions (at least 1000)
    let turns = turning_joints(problem.chain(), from.q0());
    let free = crate::shoot(problem, mu, crate::ShotOptions::default())?;
    let budget = (20 * (free.stats.accepted + free.stats.rejected)).max(1000);
    let trial = problem.with_step_budget(budget);
    let points: Vec<Point> = walk_loop(problem, from, opts.step)?
        .into_iter()
        .map(|s| Point {
            start: wrapped(problem, s, bounds, &turns),
            mu: None,
        })
        .collect();
    let (points, evals): (Vec<Point>, Vec<Eval>) = points
        .into_par_iter()
        .map(|mut pt| {
            if inside(bounds, pt.start.q0()) {
                pt.mu = extremal_at(&trial, pt.start, &[0.0], opts)?;
            }
            let e = evaluate(problem, bounds, &pt, opts)?;
            Ok((pt, e))
        })
        .collect::<Result<Vec<_>, PeriodicError>>()?
        .into_iter()
        .unzip();
    let mut evaluations = evals.iter().filter(|e| e.is_some()).count();
    let cost_of = |e: &Eval| match e {
        Some(Ok((w, _))) => w.cost,
        _ => f64::INFINITY,
    };
    let feasible = evals.iter().filter(|e| matches!(e, Some(Ok(_)))).count();
    let Some(best) = (0..points.len())
        .filter(|&i| cost_of(&evals[i]).is_finite())
        .min_by(|&a, &b| cost_of(&evals[a]).total_cmp(&cost_of(&evals[b])))
    else {
        let closest = evals
            .iter()
            .filter_map(|e| match e {
                Some(Err(r)) => Some(r.clone()),
                _ => None,
            })
            .min_by(|a, b| a.excess.total_cmp(&b.excess));
        return Ok(Err(PeriodicReached {
            points: points.len(),
            inside: evals.iter().filter(|e| e.is_some()).count(),
            closest,
        }));
    };
    let costs: Vec<f64> = evals.iter().map(cost_of).collect();
    let closed = points.len() < crate::periodic::WALK_MAX;
    let (routes, route_of) = routes_of(&costs, opts.step, closed);
    let route = route_of[best].expect("the best start has a motion inside");
    // refine between the neighbours: u ∈ [−1, 1] about the best point,
    // each side the chord to the neighbour projected onto x(t0)
    let len = points.len();
    let (prev, next) = ((best + len - 1) % len, (best + 1) % len);
    let at = |u: f64| -> Result<Option<Point>, PeriodicError> {
        let (i, other) = if u < 0.0 { (best, prev) } else { (best, next) };
        let (a, b) = (&points[i], &points[other]);
        let f = u.abs();
        let guess: Vec<f64> = (0..n)
            .map(|j| {
                let d = cyclik_kinematics::wrap_angle(b.start.q0()[j] - a.start.q0()[j]);
                a.start.q0()[j] + f * d
            })
            .collect();
        let start = match Start::new(
            problem.chain(),
            problem.task(),
            &guess,
            Basis::ContinuedFrom(a.start.null()),
            f64::INFINITY,
        ) {
            Ok(s) => s,
            // a trial start that cannot be projected or is singular is
            // no start of a motion
            Err(_) => return Ok(None),
        };
        let start = wrapped(problem, start, bounds, &turns);
        let mu0 = a.mu.clone().unwrap_or_else(|| vec![0.0]);
        let mu = extremal_at(&trial, start, &mu0, opts)?;
        Ok(Some(Point { start, mu }))
    };
    // each evaluation with g = Nᵀ(q̇(t1) − q̇(t0)) of its motion, in the
    // basis continued from the best point's (the derivative of r_c along u,
    // up to a positive factor)
    let mut found: Vec<Found> = vec![];
    let mut f = |u: f64, found: &mut Vec<Found>| -> Result<f64, PeriodicError> {
        let Some(pt) = at(u)? else {
            return Ok(f64::INFINITY);
        };
        evaluations += 1;
        match evaluate(problem, bounds, &pt, opts)? {
            Some(Ok(w)) => {
                let c = w.0.cost;
                let p = problem.with_prepared_start(pt.start);
                let shot = crate::shot_within(&p, &w.0.mu, &w.0.arcs)?;
                let g = p.start().null().mul_t(&shot.qd_mismatch)[0];
                found.push((u, pt, w, g));
                Ok(c)
            }
            _ => Ok(f64::INFINITY),
        }
    };
    // the feasible interval: an infeasible neighbour's side ends where the
    // start leaves the bounds (or the search its feasibility), by bisection
    let mut edge = |side: f64, neighbour: usize, found: &mut Vec<_>| {
        if cost_of(&evals[neighbour]).is_finite() {
            return Ok::<_, PeriodicError>((side, false));
        }
        let (mut good, mut bad) = (0.0f64, side);
        for _ in 0..20 {
            let c = 0.5 * (good + bad);
            if f(c, found)?.is_finite() {
                good = c;
            } else {
                bad = c;
            }
        }
        Ok((good, true))
    };
    let (lo, lo_edge) = edge(-1.0, prev, &mut found)?;
    let (hi, hi_edge) = edge(1.0, next, &mut found)?;
    f(0.0, &mut found)?;
    brent_min(lo, hi, 0.0, cost_of(&evals[best]), 1e-6, opts.refine, |u| {
        f(u, &mut found)
    })?;
    // the cost cannot place its least closer than its own accuracy allows;
    // where g changes sign beside it, the root of g can (regula falsi,
    // Illinois): there the velocity is continuous across the cycle boundary
    let g_tol = 10.0 * problem.tol();
    let least = found
        .iter()
        .min_by(|a, b| a.2.0.cost.total_cmp(&b.2.0.cost))
        .map_or(0.0, |x| x.0);
    let mut sorted: Vec<(f64, f64)> = found.iter().map(|x| (x.0, x.3)).collect();
    sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
    let bracket = sorted
        .windows(2)
        .filter(|w| w[0].1 * w[1].1 < 0.0)
        .min_by(|a, b| {
            let d = |w: &[(f64, f64)]| (0.5 * (w[0].0 + w[1].0) - least).abs();
            d(a).total_cmp(&d(b))
        })
        .map(|w| (w[0], w[1]));
    let mut root = None;
    if let Some((mut a, mut b)) = bracket {
        let mut side = 0i8;
        for _ in 0..12 {
            let u = b.0 - b.1 * (b.0 - a.0) / (b.1 - a.1);
            if !f(u, &mut found)?.is_finite() {
                break;
            }
            let g = found[found.len() - 1].3;
            root = Some(found.len() - 1);
            if g.abs() <= g_tol {
                break;
            }
            if g * b.1 < 0.0 {
                a = b;
                b = (u, g);
                side = 0;
            } else {
                b = (u, g);
                // the end that stays: its g halved (Illinois)
                if side == 1 {
                    a.1 *= 0.5;
                }
                side = 1;
            }
        }
    }
    // the root of g where found, else the least evaluated
    let chosen = root.filter(|&i| found[i].3.abs() <= g_tol).or_else(|| {
        (0..found.len())
            .filter(|&i| found[i].2.0.cost.is_finite())
            .min_by(|&a, &b| found[a].2.0.cost.total_cmp(&found[b].2.0.cost))
    });
    let (win_u, start, (within, free_cost)) = chosen
        .map(|i| found.swap_remove(i))
        .map(|(u, pt, w, _)| (u, pt.start, w))
        .unwrap_or_else(|| {
            let Some(Ok(w)) = &evals[best] else {
                unreachable!("the best point is feasible")
            };
            (0.0, points[best].start, w.clone())
        });
    let width = 1e-3 * (hi - lo);
    let at_edge = (lo_edge && win_u - lo <= width) || (hi_edge && hi - win_u <= width);
    Ok(Ok(PeriodicWithin {
        start,
        within,
        free_cost,
        at_edge,
        points: len,
        feasible,
        evaluations,
        kind: Some(crate::StationaryKind::Minimum),
        g_norm: 0.0,
        routes,
        route: Some(route),
    }))
}

/// Brent's minimisation of `f` on [a, b] from the point x with f(x) = fx,
/// to a relative tolerance `tol` in x, in at most `max` evaluations; the
/// least point found (`f` sees every point it evaluates).
fn brent_min(
    mut a: f64,
    mut b: f64,
    x0: f64,
    fx0: f64,
    tol: f64,
    max: usize,
    mut f: impl FnMut(f64) -> Result<f64, PeriodicError>,
) -> Result<f64, PeriodicError> {
    const GOLD: f64 = 0.381_966_011_250_105;
    let (mut x, mut w, mut v) = (x0, x0, x0);
    let (mut fx, mut fw, mut fv) = (fx0, fx0, fx0);
    let (mut d, mut e) = (0.0f64, 0.0f64);
    for _ in 0..max {
        let m = 0.5 * (a + b);
        let t = tol * x.abs() + 1e-10;
        if (x - m).abs() <= 2.0 * t - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > t {
            // a parabola through x, w, v
            let r = (x - w) * (fx - fv);
            let q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            let mut q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            if p.abs() < (0.5 * q * e).abs() && p > q * (a - x) && p < q * (b - x) {
                e = d;
                d = p / q;
                let u = x + d;
                if u - a < 2.0 * t || b - u < 2.0 * t {
                    d = if x < m { t } else { -t };
                }
                golden = false;
            }
        }
        if golden {
            e = if x < m { b - x } else { a - x };
            d = GOLD * e;
        }
        let u = if d.abs() >= t {
            x + d
        } else {
            x + t.copysign(d)
        };
        let fu = f(u)?;
        if fu <= fx {
            if u < x {
                b = x;
            } else {
                a = x;
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    Ok(x)
}

#[cfg(test)]
mod tests {
    use super::brent_min;

    #[test]
    fn brent_finds_the_least_of_a_parabola_and_of_a_kink() {
        let x = brent_min(-1.0, 1.0, 0.0, 0.09, 1e-8, 60, |u| Ok((u - 0.3).powi(2))).unwrap();
        assert!((x - 0.3).abs() < 1e-6, "{x}");
        let x = brent_min(-1.0, 1.0, 0.0, 0.7, 1e-8, 80, |u| Ok((u + 0.7).abs())).unwrap();
        assert!((x + 0.7).abs() < 1e-6, "{x}");
    }
}
