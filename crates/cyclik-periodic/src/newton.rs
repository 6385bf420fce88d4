//! Beyond the paper: the variational equations, Newton on μ, every extremal,
//! and the fully periodic optimum (SPEC §6).

use crate::rhs::EulerLagrange;
use crate::search::{SearchOptions, Solution};
use crate::shoot::{Shot, ShotOptions, measure, shoot};
use crate::task::Task;
use crate::{PeriodicError, Problem, linspace};
use cyclik_kinematics::{
    Chain, Dual, MAX_DOF, NullBasis, PROJECTION_TOL, Vector, check_regular, manipulability,
    pinv_apply, project_onto,
};
use cyclik_ode::{Flow, NoObserver, Stats, System};
use rayon::prelude::*;

/// The Euler–Lagrange system with its variational equations: the state is
/// (q, q̇, r) followed by k tangent pairs (δq_c, δq̇_c), each obeying
/// δq̇' = ∂q̈/∂q δq + ∂q̈/∂q̇ δq̇, evaluated exactly by dual numbers.
pub struct Variational<'a, C: Chain, T: Task + ?Sized> {
    el: EulerLagrange<'a, C, T>,
    k: usize,
}

impl<'a, C: Chain, T: Task + ?Sized> Variational<'a, C, T> {
    /// The variational system of `el` with `k` tangent directions (k = 0:
    /// the plain Euler–Lagrange system).
    pub fn new(el: EulerLagrange<'a, C, T>, k: usize) -> Self {
        Self { el, k }
    }
}

impl<C: Chain, T: Task + ?Sized> System for Variational<'_, C, T> {
    type Stop = crate::RhsFailure;
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Flow<crate::RhsFailure> {
        let n = self.el.chain.dof();
        if self.k == 0 {
            return self.el.rhs(t, y, dy);
        }
        for c in 0..self.k {
            let base = 2 * n + 1 + 2 * n * c;
            let mut q = [Dual::default(); MAX_DOF];
            let mut qd = [Dual::default(); MAX_DOF];
            for i in 0..n {
                q[i] = Dual::new(y[i], y[base + i]);
                qd[i] = Dual::new(y[n + i], y[base + n + i]);
            }
            match self.el.accel_in(t, &q[..n], &qd[..n]) {
                Some((qdd, rdot)) => {
                    if c == 0 {
                        dy[..n].copy_from_slice(&y[n..2 * n]);
                        for i in 0..n {
                            dy[n + i] = qdd[i].re;
                        }
                        dy[2 * n] = rdot.re;
                    }
                    dy[base..base + n].copy_from_slice(&y[base + n..base + 2 * n]);
                    for i in 0..n {
                        dy[base + n + i] = qdd[i].eps;
                    }
                }
                None => return Flow::Stop(self.el.failure_at(t, &y[..n])),
            }
        }
        Flow::Continue
    }
}

/// A shot with the sensitivities of the end state to k initial directions.
pub struct SensitiveShot {
    /// the shot
    pub shot: Shot,
    /// ∂q(t1) along each direction
    pub dq1: Vec<Vector>,
    /// ∂q̇(t1) along each direction
    pub dqd1: Vec<Vector>,
}

/// Integrates one period from (q0, q̇0) together with the tangents (δq0, δq̇0)
/// of `dirs`; the end state and the tangents at t1.
pub fn integrate_sensitive<C: Chain>(
    problem: &Problem<C>,
    q0: &[f64],
    qd0: &[f64],
    dirs: &[(Vector, Vector)],
) -> Result<(Vec<f64>, Vec<Vector>, Vec<Vector>, Stats), PeriodicError> {
    let n = problem.chain.dof();
    let k = dirs.len();
    let mut y = vec![0.0; 2 * n + 1 + 2 * n * k];
    y[..n].copy_from_slice(&q0[..n]);
    y[n..2 * n].copy_from_slice(&qd0[..n]);
    for (c, (dq, dqd)) in dirs.iter().enumerate() {
        let base = 2 * n + 1 + 2 * n * c;
        y[base..base + n].copy_from_slice(&dq[..n]);
        y[base + n..base + 2 * n].copy_from_slice(&dqd[..n]);
    }
    let stats = crate::shoot::integrate_state(problem, &mut y, k, &mut NoObserver)?;
    let mut dq1 = vec![];
    let mut dqd1 = vec![];
    for c in 0..k {
        let base = 2 * n + 1 + 2 * n * c;
        let mut a = [0.0; MAX_DOF];
        let mut b = [0.0; MAX_DOF];
        a[..n].copy_from_slice(&y[base..base + n]);
        b[..n].copy_from_slice(&y[base + n..base + 2 * n]);
        dq1.push(a);
        dqd1.push(b);
    }
    Ok((y, dq1, dqd1, stats))
}

/// A shot for μ with ∂q(t1)/∂μ and ∂q̇(t1)/∂μ (initial tangents δq = 0,
/// δq̇ = −N_c for each column c of N).
pub fn shoot_sensitive<C: Chain>(
    problem: &Problem<C>,
    mu: &[f64],
) -> Result<SensitiveShot, PeriodicError> {
    problem.check_mu(mu)?;
    let k = problem.redundancy();
    let n = problem.chain.dof();
    let q0 = problem.start.q0;
    let qd0 = problem.initial_velocity(mu);
    let dirs: Vec<(Vector, Vector)> = (0..k)
        .map(|c| {
            let mut d = [0.0; MAX_DOF];
            for i in 0..n {
                d[i] = -problem.start.null.cols[c][i];
            }
            ([0.0; MAX_DOF], d)
        })
        .collect();
    let (y, dq1, dqd1, stats) = integrate_sensitive(problem, &q0, &qd0, &dirs)?;
    Ok(SensitiveShot {
        shot: measure(problem, mu, &q0[..n], &qd0[..n], &y, stats, None),
        dq1,
        dqd1,
    })
}

/// Solves A x = b (k×k, k ≤ 2·MAX_DOF) by Gaussian elimination with partial
/// pivoting; None when A is singular to working precision.
pub(crate) fn solve_dense(a: &[Vec<f64>], b: &[f64]) -> Option<Vec<f64>> {
    let k = b.len();
    let mut m: Vec<Vec<f64>> = a.to_vec();
    let mut x = b.to_vec();
    let scale = m.iter().flatten().fold(0.0f64, |s, v| s.max(v.abs()));
    if !(scale > 0.0 && scale.is_finite()) {
        return None;
    }
    for col in 0..k {
        let piv = (col..k).max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs()))?;
        if m[piv][col].abs() <= 1e-13 * scale {
            return None;
        }
        m.swap(col, piv);
        x.swap(col, piv);
        for r in (col + 1)..k {
            let f = m[r][col] / m[col][col];
            for c in col..k {
                m[r][c] -= f * m[col][c];
            }
            x[r] -= f * x[col];
        }
    }
    for r in (0..k).rev() {
        let s: f64 = ((r + 1)..k).map(|c| m[r][c] * x[c]).sum();
        x[r] = (x[r] - s) / m[r][r];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// Damped Newton on Nᵀe(μ) = 0: the Jacobian Nᵀ∂q(t1)/∂μ from the
/// variational equations, the step halved (at most 30 times) until H falls.
/// Stops when H ≤ h_tol; `opts.sigma` is unused.
pub fn solve_newton<C: Chain>(
    problem: &Problem<C>,
    mu0: &[f64],
    opts: SearchOptions,
) -> Result<Solution, PeriodicError> {
    opts.validate()?;
    let k = problem.redundancy();
    let null = &problem.start.null;
    let mut cur = shoot_sensitive(problem, mu0)?;
    let mut shots = 1;
    let mut iterations = 0;
    let mut history = vec![cur.shot.h];
    let mut stop = None;
    let mut last_failure = None;
    while cur.shot.h > opts.h_tol {
        if iterations >= opts.max_iterations || shots >= opts.max_shots {
            stop = Some(format!("{iterations} iterations, {shots} shots made"));
            break;
        }
        // dF/dμ = Nᵀ ∂q(t1)/∂μ (q0 is fixed)
        let jac: Vec<Vec<f64>> = (0..k)
            .map(|r| (0..k).map(|c| null.mul_t(&cur.dq1[c])[r]).collect())
            .collect();
        let f = cur.shot.nte.clone();
        let step = match solve_dense(&jac, &f.iter().map(|v| -v).collect::<Vec<_>>()) {
            Some(s) => s,
            None => {
                stop = Some("the Newton matrix is singular".into());
                break;
            }
        };
        let mut lambda = 1.0;
        let mut accepted = None;
        for _ in 0..30 {
            let cand: Vec<f64> = cur
                .shot
                .mu
                .iter()
                .zip(&step)
                .map(|(m, s)| m + lambda * s)
                .collect();
            shots += 1;
            match shoot_sensitive(problem, &cand) {
                Ok(s) if s.shot.h < cur.shot.h => {
                    accepted = Some(s);
                    break;
                }
                Ok(_) => {}
                Err(e) => last_failure = Some(e),
            }
            lambda *= 0.5;
            if shots >= opts.max_shots {
                break;
            }
        }
        match accepted {
            Some(s) => {
                cur = s;
                iterations += 1;
                history.push(cur.shot.h);
            }
            None => {
                stop = Some(format!("the line search failed at H = {:e}", cur.shot.h));
                break;
            }
        }
    }
    let converged = cur.shot.h <= opts.h_tol;
    let shot = shoot(problem, &cur.shot.mu, ShotOptions { winding: true })?;
    Ok(Solution {
        converged,
        shot,
        iterations,
        shots,
        method: "newton",
        stop: if converged { None } else { stop },
        history,
        last_failure,
    })
}

/// One periodic extremal found by [`extremals`].
#[derive(Clone, Debug, PartialEq)]
pub struct Extremal {
    /// the converged shot (with its winding)
    pub shot: Shot,
    /// least cost of all found
    pub global: bool,
}

/// Every periodic extremal for μ in [lo, hi] (redundancy 1): H sampled at
/// `samples` points, each sign change of Nᵀe bracketed and refined by a
/// bracket-safeguarded Newton iteration, the refinements with H above `h_tol`
/// (maxima of H, not zeros) dropped, duplicates merged, sorted by μ, and the
/// least cost labelled global.
pub fn extremals<C: Chain + Sync>(
    problem: &Problem<C>,
    lo: f64,
    hi: f64,
    samples: usize,
    h_tol: f64,
) -> Result<Vec<Extremal>, PeriodicError> {
    if problem.redundancy() != 1 {
        return Err(PeriodicError::Unsupported {
            what: format!(
                "extremals bracket the zeros of a scalar Nᵀe; this arm has redundancy {}",
                problem.redundancy()
            ),
        });
    }
    if !(lo.is_finite() && hi.is_finite() && lo < hi) || samples < 3 {
        return Err(PeriodicError::BadValue {
            what: "extremal range",
            value: hi - lo,
            want: "finite, with lo < hi and at least 3 samples",
        });
    }
    let mus = linspace(lo, hi, samples);
    let g: Vec<Option<f64>> = mus
        .par_iter()
        .map(|&m| {
            shoot(problem, &[m], ShotOptions::default())
                .ok()
                .map(|s| s.nte[0])
        })
        .collect();
    let mut brackets = vec![];
    for i in 0..samples - 1 {
        if let (Some(a), Some(b)) = (g[i], g[i + 1])
            && (a == 0.0 || a.signum() != b.signum())
        {
            brackets.push((mus[i], a, mus[i + 1], b));
        }
    }
    let found: Vec<Shot> = brackets
        .par_iter()
        .filter_map(|&(a, fa, b, fb)| refine_in_bracket(problem, a, fa, b, fb, h_tol))
        .collect();
    let mut found = found;
    found.sort_by(|x, y| x.mu[0].total_cmp(&y.mu[0]));
    found.dedup_by(|x, y| (x.mu[0] - y.mu[0]).abs() < 1e-6 * (1.0 + y.mu[0].abs()));
    let best = found.iter().map(|s| s.cost).fold(f64::INFINITY, f64::min);
    found
        .into_iter()
        .map(|s| {
            let shot = shoot(problem, &s.mu, ShotOptions { winding: true })?;
            Ok(Extremal {
                global: s.cost == best,
                shot,
            })
        })
        .collect()
}

fn refine_in_bracket<C: Chain>(
    problem: &Problem<C>,
    mut a: f64,
    mut fa: f64,
    mut b: f64,
    fb: f64,
    h_tol: f64,
) -> Option<Shot> {
    let mut mu = if fa.abs() < fb.abs() { a } else { b };
    for _ in 0..60 {
        let s = shoot_sensitive(problem, &[mu]).ok()?;
        if s.shot.h <= h_tol {
            return Some(s.shot);
        }
        let f = s.shot.nte[0];
        // keep the sign change inside [a, b]
        if f.signum() == fa.signum() {
            a = mu;
            fa = f;
        } else {
            b = mu;
        }
        let slope = problem.start.null.mul_t(&s.dq1[0])[0];
        let newton = mu - f / slope;
        mu = if newton.is_finite() && newton > a.min(b) && newton < a.max(b) {
            newton
        } else {
            0.5 * (a + b)
        };
        if (b - a).abs() < 1e-14 * (1.0 + mu.abs()) {
            break;
        }
    }
    None
}

/// The fully periodic optimum (SPEC §6): the start posture moves along the
/// self-motion manifold of x(t0) too, and q(t1) = q(t0), q̇(t1) = q̇(t0) are
/// solved together.
#[derive(Clone, Debug, PartialEq)]
pub struct PeriodicSolution {
    /// G = (Nᵀe, Nᵀ(q̇(t1) − q̇(t0))) small enough
    pub converged: bool,
    /// coordinates of the start posture along the manifold, from the given one
    pub alpha: Vec<f64>,
    /// the final shot: its q0 is the periodic start posture
    pub shot: Shot,
    /// ½‖G‖²
    pub residual: f64,
    /// accepted Newton iterations
    pub iterations: usize,
    /// shots made
    pub shots: usize,
    /// why it stopped, when it did not converge
    pub stop: Option<String>,
}

/// The start of a fully periodic search: the posture at manifold coordinates α
/// from `reference` (q_ref + N_ref α, projected back onto x(t0)), its null
/// basis continued from N_ref (projected and orthonormalised, so that it varies
/// smoothly with α) and J⁺ẋ(t0) there.
fn start_at<C: Chain>(
    problem: &Problem<C>,
    q_ref: &Vector,
    n_ref: &NullBasis,
    alpha: &[f64],
) -> Result<(Vector, NullBasis, Vector), PeriodicError> {
    let n = problem.chain.dof();
    let m = problem.chain.task_dim();
    let (x0, xd0, _) = problem.path.eval(0.0);
    let shift = n_ref.mul(alpha);
    let guess: Vec<f64> = (0..n).map(|i| q_ref[i] + shift[i]).collect();
    let p = project_onto(&problem.chain, &x0[..m], &guess, PROJECTION_TOL)?;
    let j = problem.chain.jacobian(&p.q[..n]);
    check_regular(&j).map_err(|_| PeriodicError::SingularStart {
        q: p.q[..n].to_vec(),
        w: manipulability(&j),
    })?;
    let mut null = *n_ref;
    for c in 0..n_ref.dim {
        // (I − J⁺J) N_ref,c, then Gram–Schmidt against the earlier columns
        let jn = j.mul(&n_ref.cols[c]);
        let corr = pinv_apply(&j, &jn)?;
        let mut v = [0.0; MAX_DOF];
        for i in 0..n {
            v[i] = n_ref.cols[c][i] - corr[i];
        }
        for d in 0..c {
            let dot: f64 = (0..n).map(|i| v[i] * null.cols[d][i]).sum();
            for i in 0..n {
                v[i] -= dot * null.cols[d][i];
            }
        }
        let norm = v[..n].iter().map(|x| x * x).sum::<f64>().sqrt();
        for i in 0..n {
            null.cols[c][i] = v[i] / norm;
        }
    }
    let qd_p = pinv_apply(&j, &xd0[..m])?;
    Ok((p.q, null, qd_p))
}

/// Newton on (α, μ) for the fully periodic optimum, from the problem's start
/// posture and μ0. The residual G = (Nᵀ(q(t1) − q0), Nᵀ(q̇(t1) − q̇0)); its
/// Jacobian from the variational equations, with the tangents of the start
/// (∂q0/∂α, ∂q̇0/∂α) by central differences at t0 (no whole shot is
/// differenced). Stops when ½‖G‖² ≤ g_tol.
pub fn solve_periodic<C: Chain + Clone>(
    problem: &Problem<C>,
    mu0: &[f64],
    g_tol: f64,
    max_shots: usize,
) -> Result<PeriodicSolution, PeriodicError> {
    let k = problem.redundancy();
    let n = problem.chain.dof();
    if mu0.len() != k {
        return Err(PeriodicError::Mismatch {
            what: "mu0",
            expected: k,
            got: mu0.len(),
        });
    }
    let q_ref = problem.start.q0;
    let n_ref = problem.start.null;
    struct Eval {
        g: Vec<f64>,
        res: f64,
        jac: Vec<Vec<f64>>,
        shot: Shot,
        q0: Vector,
        null: NullBasis,
    }
    let evaluate = |alpha: &[f64], mu: &[f64]| -> Result<Eval, PeriodicError> {
        let (q0, null, qd_p) = start_at(problem, &q_ref, &n_ref, alpha)?;
        let vel = |qd_p: &Vector, null: &NullBasis| {
            let nm = null.mul(mu);
            let mut v = [0.0; MAX_DOF];
            for i in 0..n {
                v[i] = qd_p[i] - nm[i];
            }
            v
        };
        let qd0 = vel(&qd_p, &null);
        let mut dirs: Vec<(Vector, Vector)> = vec![];
        // α directions: central differences of the start at t0
        let h = 1e-6;
        for c in 0..k {
            let mut ap = alpha.to_vec();
            let mut am = alpha.to_vec();
            ap[c] += h;
            am[c] -= h;
            let (qp, np, pp) = start_at(problem, &q_ref, &n_ref, &ap)?;
            let (qm, nm, pm) = start_at(problem, &q_ref, &n_ref, &am)?;
            let (vp, vm) = (vel(&pp, &np), vel(&pm, &nm));
            let mut dq = [0.0; MAX_DOF];
            let mut dqd = [0.0; MAX_DOF];
            for i in 0..n {
                dq[i] = (qp[i] - qm[i]) / (2.0 * h);
                dqd[i] = (vp[i] - vm[i]) / (2.0 * h);
            }
            dirs.push((dq, dqd));
        }
        // μ directions
        for c in 0..k {
            let mut d = [0.0; MAX_DOF];
            for i in 0..n {
                d[i] = -null.cols[c][i];
            }
            dirs.push(([0.0; MAX_DOF], d));
        }
        let (y, dq1, dqd1, stats) = integrate_sensitive(problem, &q0, &qd0, &dirs)?;
        let e: Vec<f64> = (0..n).map(|i| y[i] - q0[i]).collect();
        let de: Vec<f64> = (0..n).map(|i| y[n + i] - qd0[i]).collect();
        let g1 = null.mul_t(&e);
        let g2 = null.mul_t(&de);
        let g: Vec<f64> = g1[..k].iter().chain(&g2[..k]).copied().collect();
        let res = 0.5 * g.iter().map(|v| v * v).sum::<f64>();
        let mut jac = vec![vec![0.0; 2 * k]; 2 * k];
        for (c, (dq0, dqd0)) in dirs.iter().enumerate() {
            let a: Vec<f64> = (0..n).map(|i| dq1[c][i] - dq0[i]).collect();
            let b: Vec<f64> = (0..n).map(|i| dqd1[c][i] - dqd0[i]).collect();
            let ja = null.mul_t(&a);
            let jb = null.mul_t(&b);
            for r in 0..k {
                jac[r][c] = ja[r];
                jac[k + r][c] = jb[r];
            }
        }
        let mut p = problem.clone();
        p.start.q0 = q0;
        p.start.null = null;
        p.start.qd_particular = qd_p;
        let shot = measure(&p, mu, &q0[..n], &qd0[..n], &y, stats, None);
        Ok(Eval {
            g,
            res,
            jac,
            shot,
            q0,
            null,
        })
    };
    let mut z: Vec<f64> = vec![0.0; k]
        .into_iter()
        .chain(mu0.iter().copied())
        .collect();
    let mut cur = evaluate(&z[..k], &z[k..])?;
    let mut shots = 1;
    let mut iterations = 0;
    let mut stop = None;
    while cur.res > g_tol {
        if shots >= max_shots {
            stop = Some(format!("{shots} shots made"));
            break;
        }
        let rhs: Vec<f64> = cur.g.iter().map(|v| -v).collect();
        let Some(step) = solve_dense(&cur.jac, &rhs) else {
            stop = Some("the Newton matrix is singular".into());
            break;
        };
        let mut lambda = 1.0;
        let mut accepted = None;
        for _ in 0..30 {
            let cand: Vec<f64> = z.iter().zip(&step).map(|(a, s)| a + lambda * s).collect();
            shots += 1;
            if let Ok(ev) = evaluate(&cand[..k], &cand[k..])
                && ev.res < cur.res
            {
                accepted = Some((cand, ev));
                break;
            }
            lambda *= 0.5;
            if shots >= max_shots {
                break;
            }
        }
        match accepted {
            Some((cand, ev)) => {
                z = cand;
                cur = ev;
                iterations += 1;
            }
            None => {
                stop = Some(format!("the line search failed at ½‖G‖² = {:e}", cur.res));
                break;
            }
        }
    }
    let converged = cur.res <= g_tol;
    // the final shot with its winding, from the periodic start
    let mut p = problem.clone();
    p.start.q0 = cur.q0;
    p.start.null = cur.null;
    let (_, _, qd_p) = start_at(problem, &q_ref, &n_ref, &z[..k])?;
    p.start.qd_particular = qd_p;
    p.start.w = manipulability(&p.chain.jacobian(&cur.q0[..n]));
    let shot = shoot(&p, &z[k..], ShotOptions { winding: true }).unwrap_or(cur.shot);
    Ok(PeriodicSolution {
        converged,
        alpha: z[..k].to_vec(),
        shot,
        residual: cur.res,
        iterations,
        shots,
        stop: if converged { None } else { stop },
    })
}

/// The least-cost fully periodic optimum over the whole self-motion manifold of
/// x(t0) (redundancy 1): the manifold is walked from the start posture along N
/// (steps of 0.2 rad, re-projected) until it closes, `seeds` postures along it
/// start [`solve_periodic`], and the converged solution of least cost wins.
pub fn solve_periodic_global<C: Chain + Clone + Sync>(
    problem: &Problem<C>,
    seeds: usize,
    g_tol: f64,
    max_shots: usize,
) -> Result<PeriodicSolution, PeriodicError> {
    if problem.redundancy() != 1 {
        return Err(PeriodicError::Unsupported {
            what: format!(
                "--global walks a one-dimensional self-motion manifold; this arm has redundancy {}",
                problem.redundancy()
            ),
        });
    }
    let n = problem.chain.dof();
    // walk the loop: a step along the continued basis, re-projected, each time
    let mut loop_pts = vec![];
    let q_start = problem.start.q0;
    let (mut cur, mut basis) = (q_start, problem.start.null);
    let step = 0.2;
    for i in 0..400 {
        if i > 5 {
            let d = (0..n)
                .map(|j| wrap(cur[j] - q_start[j]).powi(2))
                .sum::<f64>()
                .sqrt();
            if d < 1.5 * step {
                break;
            }
        }
        loop_pts.push(cur);
        let (q, null, _) = start_at(problem, &cur, &basis, &[step])?;
        cur = q;
        basis = null;
    }
    let every = (loop_pts.len() / seeds.max(1)).max(1);
    let candidates: Vec<Vector> = loop_pts.iter().step_by(every).copied().collect();
    let results: Vec<PeriodicSolution> = candidates
        .par_iter()
        .filter_map(|q| {
            let p = problem.with_start(&q[..n]).ok()?;
            solve_periodic(&p, &[0.0], g_tol, max_shots)
                .ok()
                .filter(|s| s.converged)
        })
        .collect();
    results
        .into_iter()
        .min_by(|a, b| a.shot.cost.total_cmp(&b.shot.cost))
        .ok_or_else(|| PeriodicError::Unsupported {
            what: format!(
                "no periodic solution converged from {} seeds on the manifold",
                candidates.len()
            ),
        })
}

fn wrap(a: f64) -> f64 {
    (a + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI
}
