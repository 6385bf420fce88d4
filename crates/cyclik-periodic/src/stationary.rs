//! The second-order condition of a fully periodic solution (beyond the
//! paper): what kind of stationary point of r*(α) it is, and the descent
//! from one that is not a minimum.
//!
//! r*(α) is the cost of the fixed-start extremal from the start posture at α
//! on the self-motion set of x(t0), continued from the converged μ. Its
//! gradient is Nᵀ(q̇(t1) − q̇(t0)) (the boundary term of the first variation),
//! so the fully periodic search converges to its stationary points: minima,
//! but maxima and saddles too. The Hessian of r* tells them apart.

use crate::newton::solve_newton;
use crate::periodic_newton::{PeriodicOptions, PeriodicSolution, periodic_newton};
use crate::search::SearchOptions;
use crate::start::{Basis, Start};
pub use crate::stationary_kind::{Stationary, StationaryKind};
use crate::{Metric, PeriodicError, Problem, Task};
use cyclik_kinematics::Chain;

/// The first step of the descent along the self-motion set (rad); each next
/// step doubles, up to [`MAX_WALK_STEP`].
pub const FIRST_WALK_STEP: f64 = 0.05;
/// The longest step of the descent (rad): the fixed-start Newton is warm
/// started from the μ of the step before, which this keeps close.
pub const MAX_WALK_STEP: f64 = 0.4;
/// The most steps of one descent (at most 0.05 + 0.1 + 0.2 + 21 · 0.4 =
/// 8.75 rad along the set).
const MAX_WALK: usize = 24;
/// How far along a direction too flat to resolve the check probes r*, on
/// both sides (rad in β): the nearer first, as far as the walk's longest
/// step. r* within 10·tol·max(1, |r*|) of the solution's at all four is
/// constant along it ([`Stationary::constant`]); lower at one, the
/// direction is a way down.
pub const FLAT_PROBES: [f64; 2] = [4.0 * FIRST_WALK_STEP, MAX_WALK_STEP];
/// The most shots of one fixed-start Newton solve of the check or the walk.
const PROBE_SHOTS: usize = 50;

/// The step δ of the central differences of r*: 2000·√tol, within [1e-3,
/// [`FIRST_WALK_STEP`]] (0.02 rad at tol = 1e-10).
///
/// The cost is integrated with the state to the tolerance, so each r* is
/// taken to be in error by ε = tol·max(1, |r*|); the second difference
/// (r*(δ) − 2r*(0) + r*(−δ))/δ² then errs by up to 4ε/δ², which at this step
/// is 1e-6·max(1, |r*|) per rad², while its truncation error δ²/12·r*⁗ is
/// 3e-5·r*⁗ (Task 1: r*⁗ ≈ 0.3, curvature 0.76; the noise measured there is
/// below 1e-6 even at δ = 0.002). A curvature is resolved when it exceeds
/// ten times the noise bound: [`resolution`].
pub fn difference_step(tol: f64) -> f64 {
    (2000.0 * tol.sqrt()).clamp(1e-3, FIRST_WALK_STEP)
}

/// The least |curvature| the step δ resolves for a cost r at tolerance tol:
/// 10 · 4ε/δ² with ε = tol·max(1, |r|) (see [`difference_step`]).
pub fn resolution(tol: f64, cost: f64, step: f64) -> f64 {
    40.0 * tol * cost.abs().max(1.0) / (step * step)
}

/// The kind of a stationary point from the Hessian's eigenvalues.
pub(crate) fn kind_of(curvature: &[f64], resolved: f64) -> StationaryKind {
    let falls = curvature.iter().filter(|c| **c < -resolved).count();
    let rises = curvature.iter().filter(|c| **c > resolved).count();
    match (falls, rises) {
        (0, r) if r == curvature.len() => StationaryKind::Minimum,
        (0, _) => StationaryKind::Flat,
        (f, _) if f == curvature.len() => StationaryKind::Maximum,
        _ => StationaryKind::Saddle,
    }
}

/// The start at β along the self-motion set from `center`: q_c + N_c β
/// projected back onto x(t0), its basis continued from N_c.
pub(crate) fn start_near<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    center: &Start,
    beta: &[f64],
) -> Result<Start, PeriodicError> {
    let shift = center.null().mul(beta);
    let guess: Vec<f64> = (0..center.q0().len())
        .map(|i| center.q0()[i] + shift[i])
        .collect();
    Start::new(
        problem.chain(),
        problem.task(),
        &guess,
        Basis::ContinuedFrom(center.null()),
        f64::INFINITY,
    )
}

/// r* at a start and its μ: fixed-start Newton from μ0 to H ≤ `h_tol`
/// (`None` when it does not converge).
fn fixed_cost<C: Chain + Clone, T: Task + Clone, K: Metric + Clone>(
    problem: &Problem<C, T, K>,
    start: Start,
    mu0: &[f64],
    h_tol: f64,
) -> Result<Option<(f64, Vec<f64>)>, PeriodicError> {
    let p = problem.with_prepared_start(start);
    let s = solve_newton(&p, mu0, SearchOptions::new(h_tol).max_shots(PROBE_SHOTS))?;
    Ok(s.converged.then_some((s.shot.cost, s.shot.mu)))
}

/// A classification with what the descent needs: the direction along which
/// r* falls (in the coordinates of the start's basis), when it does.
pub(crate) struct Check {
    pub stationary: Stationary,
    pub downhill: Option<Vec<f64>>,
}

/// The second-order condition at a fully periodic solution: the Hessian of
/// r*(β), β the coordinates along the orthonormal null-space basis N at its
/// start posture (q0 + Nβ projected back onto x(t0), the basis continued),
/// by central differences of fixed-start Newton solves warm-started from the
/// solution's μ (to H ≤ the periodic tolerance): r*(±δeᵢ) for the diagonal,
/// r*(±δeᵢ ± δeⱼ) for the rest, 1 + 2k² solves for redundancy k (3 for
/// k = 1), δ from [`difference_step`]. Its eigenvalues (Jacobi's method)
/// give the kind, each resolved beyond [`resolution`]; a direction too flat
/// to resolve is probed at [`FLAT_PROBES`] on both sides (up to four more
/// solves each; one that does not converge counts neither way), and the
/// point is a minimum when r* is lower at none of them (a dip nearer than
/// the first probe is not seen). `Ok(None)` when the
/// solution did not converge or a fixed-start solve of the check did not.
pub fn classify_periodic<C: Chain + Clone, T: Task + Clone, K: Metric + Clone>(
    problem: &Problem<C, T, K>,
    solution: &PeriodicSolution,
    opts: PeriodicOptions,
) -> Result<Option<Stationary>, PeriodicError> {
    if !solution.converged {
        return Ok(None);
    }
    let g_tol = opts.checked_g_tol(problem.tol())?;
    Ok(check(problem, &solution.start, &solution.shot.mu, g_tol)?.map(|c| c.stationary))
}

/// [`classify_periodic`] at a start and its μ, with the downhill direction.
pub(crate) fn check<C: Chain + Clone, T: Task + Clone, K: Metric + Clone>(
    problem: &Problem<C, T, K>,
    center: &Start,
    mu: &[f64],
    h_tol: f64,
) -> Result<Option<Check>, PeriodicError> {
    let k = problem.redundancy();
    let delta = difference_step(problem.tol());
    let cost_at = |beta: &[f64]| -> Result<Option<f64>, PeriodicError> {
        let start = start_near(problem, center, beta)?;
        Ok(fixed_cost(problem, start, mu, h_tol)?.map(|(r, _)| r))
    };
    let at = |signs: &[(usize, f64)]| {
        let mut beta = vec![0.0; k];
        for &(i, s) in signs {
            beta[i] += s * delta;
        }
        cost_at(&beta)
    };
    let Some(r0) = cost_at(&vec![0.0; k])? else {
        return Ok(None);
    };
    let mut hess = vec![vec![0.0; k]; k];
    let mut grad = vec![0.0; k];
    for i in 0..k {
        let (Some(rp), Some(rm)) = (at(&[(i, 1.0)])?, at(&[(i, -1.0)])?) else {
            return Ok(None);
        };
        hess[i][i] = (rp - 2.0 * r0 + rm) / (delta * delta);
        grad[i] = (rp - rm) / (2.0 * delta);
        for j in 0..i {
            let mut four = [0.0; 4];
            for (v, (si, sj)) in
                four.iter_mut()
                    .zip([(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)])
            {
                let Some(r) = at(&[(i, si), (j, sj)])? else {
                    return Ok(None);
                };
                *v = r;
            }
            let h = (four[0] - four[1] - four[2] + four[3]) / (4.0 * delta * delta);
            hess[i][j] = h;
            hess[j][i] = h;
        }
    }
    let (curvature, vectors) = symmetric_eigen(hess);
    let resolved = resolution(problem.tol(), r0, delta);
    let mut kind = kind_of(&curvature, resolved);
    let mut downhill =
        matches!(kind, StationaryKind::Maximum | StationaryKind::Saddle).then(|| {
            // the eigenvector of the most negative curvature, turned to where
            // the differences have r* falling
            let v = &vectors[0];
            let slope: f64 = v.iter().zip(&grad).map(|(a, b)| a * b).sum();
            let sign = if slope > 0.0 { -1.0 } else { 1.0 };
            v.iter().map(|x| sign * x).collect()
        });
    let mut constant = 0;
    if kind == StationaryKind::Flat {
        // each direction too flat to resolve, probed farther out: r* the
        // same there (a symmetry), higher, or lower (a way down)
        let noise = 10.0 * problem.tol() * r0.abs().max(1.0);
        let mut lower = None;
        for (c, v) in curvature.iter().zip(&vectors) {
            if c.abs() > resolved {
                continue;
            }
            let mut same = true;
            'probe: for d in FLAT_PROBES {
                for sign in [1.0, -1.0] {
                    let beta: Vec<f64> = v.iter().map(|x| sign * d * x).collect();
                    // a probe that cannot be solved shows neither way
                    let Ok(Some(r)) = cost_at(&beta) else {
                        same = false;
                        continue;
                    };
                    if r < r0 - noise {
                        lower = Some(v.iter().map(|x| sign * x).collect());
                        break 'probe;
                    }
                    same &= r <= r0 + noise;
                }
            }
            if lower.is_some() {
                break;
            }
            constant += usize::from(same);
        }
        match lower {
            // still flat: the count is of no family
            Some(dir) => (downhill, constant) = (Some(dir), 0),
            None => kind = StationaryKind::Minimum,
        }
    }
    Ok(Some(Check {
        stationary: Stationary {
            kind,
            curvature,
            step: delta,
            constant,
        },
        downhill,
    }))
}

/// Where a walk down r* ended: the lowest start found, its μ, and how
/// far it went along the direction (in β).
struct Walked {
    start: Start,
    mu: Vec<f64>,
    distance: f64,
}

/// Walks down r* from `center` along `dir` (unit, in the coordinates of its
/// basis, kept as the basis is continued step by step): steps of 0.05 rad,
/// doubling to at most 0.4, each a fixed-start Newton solve warm-started
/// from the μ before, while r* keeps falling below `r0`. `None` when the
/// first step does not lower it. A step whose posture is singular or whose
/// solve fails ends the walk where it is.
fn walk<C: Chain + Clone, T: Task + Clone, K: Metric + Clone>(
    problem: &Problem<C, T, K>,
    center: &Start,
    mu: &[f64],
    r0: f64,
    dir: &[f64],
    h_tol: f64,
) -> Option<Walked> {
    let (mut cur, mut cur_mu, mut low) = (*center, mu.to_vec(), r0);
    let mut step = FIRST_WALK_STEP;
    let mut distance = 0.0;
    for _ in 0..MAX_WALK {
        let beta: Vec<f64> = dir.iter().map(|d| d * step).collect();
        let Ok(next) = start_near(problem, &cur, &beta) else {
            break;
        };
        let Ok(Some((r, m))) = fixed_cost(problem, next, &cur_mu, h_tol) else {
            break;
        };
        if !(r < low) {
            break;
        }
        (cur, cur_mu, low) = (next, m, r);
        distance += step;
        step = (2.0 * step).min(MAX_WALK_STEP);
    }
    (distance > 0.0).then_some(Walked {
        start: cur,
        mu: cur_mu,
        distance,
    })
}

/// Classifies a converged fully periodic solution and, while it is a
/// maximum or a saddle, walks down r* along the eigenvector of the most
/// negative curvature ([`walk`]) and restarts the periodic Newton from the
/// lowest point found (its start posture and μ), at most `opts.descents`
/// times. A restart is kept only when it converges to a lower cost; its α is
/// the sum of the legs' coordinates (each along the basis continued from the
/// one before). Iterations and shots add up the periodic Newton's legs.
pub(crate) fn settle<C: Chain + Clone, T: Task + Clone, K: Metric + Clone>(
    problem: &Problem<C, T, K>,
    mut sol: PeriodicSolution,
    opts: PeriodicOptions,
    g_tol: f64,
) -> Result<PeriodicSolution, PeriodicError> {
    if !sol.converged {
        return Ok(sol);
    }
    loop {
        // a check that cannot be made says nothing: the solution stands
        let Ok(Some(c)) = check(problem, &sol.start, &sol.shot.mu, g_tol) else {
            return Ok(sol);
        };
        sol.stationary = Some(c.stationary);
        let Some(dir) = c.downhill.filter(|_| sol.descents < opts.descents) else {
            return Ok(sol);
        };
        let r0 = sol.shot.cost;
        let Some(w) = walk(problem, &sol.start, &sol.shot.mu, r0, &dir, g_tol) else {
            return Ok(sol);
        };
        let from = problem.with_prepared_start(w.start);
        let next = match periodic_newton(&from, &w.mu, opts, g_tol) {
            Ok(n) if n.converged && n.shot.cost < r0 => n,
            _ => return Ok(sol),
        };
        let alpha = (0..sol.alpha.len())
            .map(|i| sol.alpha[i] + w.distance * dir[i] + next.alpha[i])
            .collect();
        sol = PeriodicSolution {
            alpha,
            iterations: sol.iterations + next.iterations,
            shots: sol.shots + next.shots,
            descents: sol.descents + 1,
            stationary: None,
            ..next
        };
    }
}

/// Eigenvalues (ascending) and unit eigenvectors of a small symmetric
/// matrix by the cyclic Jacobi method (rotations until the off-diagonal part
/// is below 1e-15 of the whole, at most 50 sweeps).
pub(crate) fn symmetric_eigen(mut a: Vec<Vec<f64>>) -> (Vec<f64>, Vec<Vec<f64>>) {
    let n = a.len();
    let mut v: Vec<Vec<f64>> = (0..n)
        .map(|i| (0..n).map(|j| if i == j { 1.0 } else { 0.0 }).collect())
        .collect();
    let norm: f64 = a.iter().flatten().map(|x| x * x).sum::<f64>().sqrt();
    for _ in 0..50 {
        let off: f64 = (0..n)
            .flat_map(|i| (0..n).filter(move |&j| j != i).map(move |j| (i, j)))
            .map(|(i, j)| a[i][j] * a[i][j])
            .sum::<f64>()
            .sqrt();
        if off <= 1e-15 * norm {
            break;
        }
        for p in 0..n {
            for q in p + 1..n {
                if a[p][q] == 0.0 {
                    continue;
                }
                // the rotation that zeroes a[p][q] (Golub and Van Loan, 8.5.2)
                let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for k in 0..n {
                    let (akp, akq) = (a[k][p], a[k][q]);
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for k in 0..n {
                    let (apk, aqk) = (a[p][k], a[q][k]);
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for row in v.iter_mut() {
                    let (vp, vq) = (row[p], row[q]);
                    row[p] = c * vp - s * vq;
                    row[q] = s * vp + c * vq;
                }
            }
        }
    }
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| a[i][i].total_cmp(&a[j][j]));
    let values = order.iter().map(|&i| a[i][i]).collect();
    let vectors = order
        .iter()
        .map(|&i| (0..n).map(|r| v[r][i]).collect())
        .collect();
    (values, vectors)
}

#[cfg(test)]
mod tests {
    use super::{StationaryKind, kind_of, symmetric_eigen};

    #[test]
    fn jacobi_gives_the_eigenpairs_of_a_symmetric_matrix() {
        let a = vec![
            vec![4.0, 1.0, -2.0],
            vec![1.0, 2.0, 0.5],
            vec![-2.0, 0.5, -3.0],
        ];
        let (values, vectors) = symmetric_eigen(a.clone());
        assert!(values.windows(2).all(|w| w[0] <= w[1]), "{values:?}");
        let trace: f64 = values.iter().sum();
        assert!((trace - 3.0).abs() < 1e-12);
        for (l, v) in values.iter().zip(&vectors) {
            let norm: f64 = v.iter().map(|x| x * x).sum::<f64>().sqrt();
            assert!((norm - 1.0).abs() < 1e-12);
            for i in 0..3 {
                let av: f64 = (0..3).map(|j| a[i][j] * v[j]).sum();
                assert!((av - l * v[i]).abs() < 1e-12, "A v = λ v for {l}");
            }
        }
        let (one, e) = symmetric_eigen(vec![vec![-2.5]]);
        assert_eq!((one, e), (vec![-2.5], vec![vec![1.0]]));
    }

    #[test]
    fn the_kind_follows_the_resolved_signs() {
        let r = 1e-5;
        assert_eq!(kind_of(&[0.7], r), StationaryKind::Minimum);
        assert_eq!(kind_of(&[-2.9], r), StationaryKind::Maximum);
        assert_eq!(kind_of(&[1e-6], r), StationaryKind::Flat);
        assert_eq!(kind_of(&[-1e-6], r), StationaryKind::Flat);
        assert_eq!(kind_of(&[-1.0, 2.0], r), StationaryKind::Saddle);
        assert_eq!(kind_of(&[-1.0, 1e-7], r), StationaryKind::Saddle);
        assert_eq!(kind_of(&[1e-7, 2.0], r), StationaryKind::Flat);
        assert_eq!(kind_of(&[-3.0, -1.0], r), StationaryKind::Maximum);
        assert_eq!(StationaryKind::Saddle.name(), "saddle");
    }
}
