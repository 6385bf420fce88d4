//! Joint limits respected by the fully periodic optimum for any redundancy:
//! the start moves on the self-motion manifold of x(t0) (of dimension r)
//! from the free periodic optimum's, to the nearest stationary point of the
//! constrained cost r_c (a local search; for redundancy 1 the walk along
//! the whole loop, [`crate::solve_periodic_within`], finds the least).
//!
//! A start is σ ∈ ℝʳ: the posture q_b + N_b σ projected onto x(t0) (N_b the
//! base start's null-space basis, continued to each start). First the start
//! is moved inside the bounds if it is not (least-squares steps on the
//! joints outside, each to 1e-3 of its range inside). Then Newton's method
//! solves g(σ) = 0, g the null-space part of q̇(t1) − q̇(t0) of the motion
//! inside from that start (r_c's gradient along the manifold, up to a
//! positive factor: the same condition the walk's refinement solves), with
//! a forward-difference Jacobian; a step is halved until ‖g‖ falls and the
//! start stays inside. At the root the velocity is continuous across the
//! cycle boundary.

use crate::periodic_within::{PeriodicWithin, PeriodicWithinOptions, Point, evaluate, inside};
use crate::within::{JointBounds, WithinSolution};
use crate::{Metric, PeriodicError, PeriodicReached, Problem, Start, Task};
use cyclik_kinematics::linalg::solve_dense;
use cyclik_kinematics::{Chain, MAX_DOF};
use std::cell::{Cell, RefCell};

/// A start tried: σ, its motion inside (with the free cost) and g there.
struct Tried {
    sigma: Vec<f64>,
    start: Start,
    within: (WithinSolution, f64),
    g: Vec<f64>,
}

/// The least-cost fully periodic motion inside `bounds` near the free
/// periodic optimum's start `from` (`mu` its fixed-start extremal there),
/// any redundancy (see the module's essay). `Ok(Err(reached))` when no
/// start tried gives a closed motion inside.
pub fn solve_periodic_within_near<C, T, K>(
    problem: &Problem<C, T, K>,
    bounds: &JointBounds,
    from: Start,
    mu: &[f64],
    opts: &PeriodicWithinOptions,
) -> Result<Result<PeriodicWithin, PeriodicReached>, PeriodicError>
where
    C: Chain + Clone,
    T: Task + Clone,
    K: Metric + Clone,
{
    problem.check_mu(mu)?;
    let n = problem.chain().dof();
    bounds.check_len(n)?;
    let r = problem.redundancy();
    let base = from;
    let tried = Cell::new(0usize);
    let feasible = Cell::new(0usize);
    let closest: RefCell<Option<crate::WithinReached>> = RefCell::new(None);
    let mut last_mu = mu.to_vec();
    // the start at σ: projected, its basis continued from the base's
    let start_at = |sigma: &[f64]| crate::stationary::start_near(problem, &base, sigma).ok();
    // into the bounds: each joint outside to 1e-3 of its range inside
    let mut sigma = vec![0.0; r];
    let mut start = base;
    for _ in 0..30 {
        let q = start.q0();
        let rows: Vec<(usize, f64)> = (0..n)
            .filter_map(|j| {
                let (lo, hi) = (bounds.lower()[j], bounds.upper()[j]);
                let pad = 1e-3 * (hi - lo).min(1.0);
                if q[j] <= lo {
                    Some((j, lo + pad - q[j]))
                } else if q[j] >= hi {
                    Some((j, hi - pad - q[j]))
                } else {
                    None
                }
            })
            .collect();
        if rows.is_empty() {
            break;
        }
        // the σ step moving those joints by their gaps (the rows A of N at
        // them): least norm when it can, else least squares
        let null = start.null();
        let a: Vec<Vec<f64>> = rows
            .iter()
            .map(|&(j, _)| (0..r).map(|c| null.cols[c][j]).collect())
            .collect();
        let gaps: Vec<f64> = rows.iter().map(|&(_, d)| d).collect();
        let dot = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(u, v)| u * v).sum::<f64>();
        let d: Option<Vec<f64>> = if rows.len() <= r {
            let aat: Vec<Vec<f64>> = a
                .iter()
                .map(|x| a.iter().map(|y| dot(x, y)).collect())
                .collect();
            solve_dense(&aat, &gaps).map(|w| {
                (0..r)
                    .map(|c| a.iter().zip(&w).map(|(x, wi)| x[c] * wi).sum())
                    .collect()
            })
        } else {
            let col = |c: usize| a.iter().map(|x| x[c]).collect::<Vec<f64>>();
            let ata: Vec<Vec<f64>> = (0..r)
                .map(|c| (0..r).map(|e| dot(&col(c), &col(e))).collect())
                .collect();
            let atb: Vec<f64> = (0..r).map(|c| dot(&col(c), &gaps)).collect();
            solve_dense(&ata, &atb)
        };
        let Some(d) = d else {
            break;
        };
        for (s, v) in sigma.iter_mut().zip(&d) {
            *s += v;
        }
        match start_at(&sigma) {
            Some(s) => start = s,
            None => break,
        }
    }
    // the motion inside from σ, with g
    let at = |sigma: &[f64], mu0: &[f64]| -> Result<Option<Tried>, PeriodicError> {
        let Some(start) = start_at(sigma) else {
            return Ok(None);
        };
        if !inside(bounds, start.q0()) {
            return Ok(None);
        }
        tried.set(tried.get() + 1);
        let mu = crate::periodic_within::extremal_at(problem, start, mu0, opts)?;
        let pt = Point { start, mu };
        match evaluate(problem, bounds, &pt, opts)? {
            Some(Ok(w)) => {
                feasible.set(feasible.get() + 1);
                let p = problem.with_prepared_start(pt.start);
                let shot = crate::shot_within(&p, &w.0.mu, &w.0.arcs)?;
                let g = p.start().null().mul_t(&shot.qd_mismatch)[..r].to_vec();
                Ok(Some(Tried {
                    sigma: sigma.to_vec(),
                    start: pt.start,
                    within: w,
                    g,
                }))
            }
            Some(Err(reached)) => {
                let mut c = closest.borrow_mut();
                if c.as_ref().is_none_or(|c| reached.excess < c.excess) {
                    *c = Some(reached);
                }
                Ok(None)
            }
            None => Ok(None),
        }
    };
    let Some(mut here) = at(&sigma, &last_mu)? else {
        return Ok(Err(PeriodicReached {
            points: tried.get(),
            inside: usize::from(inside(bounds, start.q0())),
            closest: closest.take(),
        }));
    };
    last_mu.clone_from(&here.within.0.mu);
    let g_tol = 10.0 * problem.tol();
    let norm = |g: &[f64]| g.iter().map(|v| v * v).sum::<f64>().sqrt();
    let h = 1e-4;
    // the Jacobian of g in σ at `t`, forward differences; `None` when a
    // probe leaves the bounds or gives no motion inside
    let jacobian = |t: &Tried, mu0: &[f64]| -> Result<Option<Vec<Vec<f64>>>, PeriodicError> {
        let mut jac = vec![vec![0.0; r]; r];
        for c in 0..r {
            let mut s = t.sigma.clone();
            s[c] += h;
            let Some(probe) = at(&s, mu0)? else {
                return Ok(None);
            };
            for (row, (a, b)) in jac.iter_mut().zip(probe.g.iter().zip(&t.g)) {
                row[c] = (a - b) / h;
            }
        }
        Ok(Some(jac))
    };
    for _ in 0..opts.search.max_iterations {
        if norm(&here.g) <= g_tol {
            break;
        }
        let Some(jac) = jacobian(&here, &last_mu)? else {
            break;
        };
        let minus: Vec<f64> = here.g.iter().map(|v| -v).collect();
        let Some(step) = solve_dense(&jac, &minus) else {
            break;
        };
        let mut lambda = 1.0;
        let mut next = None;
        while lambda >= 1.0 / 64.0 {
            let s: Vec<f64> = here
                .sigma
                .iter()
                .zip(&step)
                .map(|(a, d)| a + lambda * d)
                .collect();
            if let Some(t) = at(&s, &last_mu)?
                && norm(&t.g) < norm(&here.g)
            {
                next = Some(t);
                break;
            }
            lambda *= 0.5;
        }
        match next {
            Some(t) => {
                last_mu.clone_from(&t.within.0.mu);
                here = t;
            }
            None => break,
        }
    }
    // the root's kind: the gradient of r_c along σ is A g with A = NᵀMN
    // (M the cost's metric at q0, positive definite: the same roots), so
    // its Hessian there is A·J, J the Jacobian of g; away from a root no kind
    let converged = norm(&here.g) <= g_tol;
    let kind = if converged {
        let jac = jacobian(&here, &last_mu)?;
        let resolved = jac.is_some();
        let jac = jac.unwrap_or_else(|| vec![vec![0.0; r]; r]);
        let a = metric_on_null(problem, &here.start);
        let hess: Vec<Vec<f64>> = (0..r)
            .map(|i| {
                (0..r)
                    .map(|j| (0..r).map(|k| a[i][k] * jac[k][j]).sum())
                    .collect()
            })
            .collect();
        let sym: Vec<Vec<f64>> = (0..r)
            .map(|i| (0..r).map(|j| 0.5 * (hess[i][j] + hess[j][i])).collect())
            .collect();
        let (eig, _) = crate::stationary::symmetric_eigen(sym);
        // a curvature the difference step cannot tell from zero: g's own
        // accuracy (10·tol) over the step, times A's size
        let big_a = a.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
        resolved.then(|| crate::stationary::kind_of(&eig, 10.0 * g_tol / h * big_a))
    } else {
        None
    };
    // Newton stopped short of g = 0 where the start meets the bounds
    let q = here.start.q0();
    let near = (0..n).any(|j| {
        let (lo, hi) = (bounds.lower()[j], bounds.upper()[j]);
        let pad = 1e-2 * (hi - lo).min(1.0);
        q[j] - lo <= pad || hi - q[j] <= pad
    });
    let at_edge = !converged && near;
    let (within, free_cost) = here.within;
    Ok(Ok(PeriodicWithin {
        start: here.start,
        within,
        free_cost,
        at_edge,
        points: tried.get(),
        feasible: feasible.get(),
        evaluations: tried.get(),
        kind,
        g_norm: norm(&here.g),
        routes: vec![],
        route: None,
    }))
}

/// A = NᵀM(q0)N at `start`: the cost's metric on the null space (I for the
/// velocity norm).
fn metric_on_null<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    start: &Start,
) -> Vec<Vec<f64>> {
    let (n, r) = (problem.chain().dof(), problem.redundancy());
    let metric = problem.cost().metric();
    let mut m = [[0.0; MAX_DOF]; MAX_DOF];
    if metric.identity() {
        for (i, row) in m.iter_mut().enumerate().take(n) {
            row[i] = 1.0;
        }
    } else {
        let mut v = [0.0; MAX_DOF];
        let qd = [0.0; MAX_DOF];
        metric.evaluate_in(problem.chain(), start.q0(), &qd[..n], &mut m, &mut v);
    }
    let null = start.null();
    (0..r)
        .map(|c| {
            (0..r)
                .map(|d| {
                    (0..n)
                        .map(|i| {
                            (0..n)
                                .map(|j| null.cols[c][i] * m[i][j] * null.cols[d][j])
                                .sum::<f64>()
                        })
                        .sum()
                })
                .collect()
        })
        .collect()
}
