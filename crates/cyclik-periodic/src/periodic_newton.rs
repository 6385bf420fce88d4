//! Newton on (α, μ) for the fully periodic optimum: its options, its
//! solution, and the iteration itself, which [`crate::solve_periodic`] and
//! the descents of `stationary.rs` run.

use crate::integrate::integrate_sensitive;
use crate::newton::{NewtonPoint, damped_newton};
use crate::search::{SearchOptions, Stop};
use crate::shot::{Shot, ShotOptions, measure, shoot};
use crate::start::{Basis, Start};
use crate::stationary_kind::Stationary;
use crate::{Metric, PeriodicError, Problem, Task};
use cyclik_kinematics::{Chain, MAX_DOF, Vector};

/// Options of [`solve_periodic`](crate::solve_periodic) and [`solve_periodic_global`](crate::solve_periodic_global).
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct PeriodicOptions {
    /// stop when ½‖G‖² is at most this (`None`: 50·tol²)
    pub g_tol: Option<f64>,
    /// most shots of one search (each with its sensitivities)
    pub max_shots: usize,
    /// seeds along the manifold for [`solve_periodic_global`](crate::solve_periodic_global)
    pub seeds: usize,
    /// the most descents from a converged solution that is not a minimum of
    /// r* along the self-motion set (0: classify only)
    pub descents: usize,
}

impl Default for PeriodicOptions {
    /// ½‖G‖² ≤ 50·tol², 200 shots, 16 seeds, 3 descents.
    fn default() -> Self {
        Self {
            g_tol: None,
            max_shots: 200,
            seeds: 16,
            descents: 3,
        }
    }
}

impl PeriodicOptions {
    /// With this tolerance on ½‖G‖².
    pub fn g_tol(mut self, g_tol: f64) -> Self {
        self.g_tol = Some(g_tol);
        self
    }
    /// With at most this many shots per search.
    pub fn max_shots(mut self, n: usize) -> Self {
        self.max_shots = n;
        self
    }
    /// With this many seeds for the global search.
    pub fn seeds(mut self, n: usize) -> Self {
        self.seeds = n;
        self
    }
    /// With at most this many descents (0: classify the result only).
    pub fn descents(mut self, n: usize) -> Self {
        self.descents = n;
        self
    }
    pub(crate) fn checked_g_tol(&self, tol: f64) -> Result<f64, PeriodicError> {
        let g = self.g_tol.unwrap_or(50.0 * tol * tol);
        if !(g > 0.0 && g.is_finite()) {
            return Err(PeriodicError::BadValue {
                what: "g-tol",
                value: g,
                want: "finite and positive",
            });
        }
        Ok(g)
    }
}

/// The fully periodic optimum.
#[derive(Clone, Debug, PartialEq)]
pub struct PeriodicSolution {
    /// ½‖G‖² ≤ g_tol, with G = (Nᵀe, Nᵀ(q̇(t1) − q̇(t0)))
    pub converged: bool,
    /// coordinates of the start posture along the manifold, from the given
    /// one (after a descent, the sum of the legs' coordinates, each along the
    /// basis continued from the one before; for the global search, from the
    /// seed that won)
    pub alpha: Vec<f64>,
    /// the periodic start (its q0 is the periodic start posture)
    pub start: Start,
    /// the final shot from that start, with its winding
    pub shot: Shot,
    /// ½‖G‖²
    pub residual: f64,
    /// accepted Newton iterations (of every leg, after a descent)
    pub iterations: usize,
    /// shots the periodic Newton made (each with its sensitivities; of every
    /// leg, after a descent; not the fixed-start solves of the check and the
    /// descents)
    pub shots: usize,
    /// why it stopped
    pub stop: Stop,
    /// the second-order condition along the self-motion set
    /// ([`crate::classify_periodic`]); `None` when the search did not
    /// converge or a fixed-start solve of the check did not
    pub stationary: Option<Stationary>,
    /// how many times the search walked down r* from a maximum or a saddle
    /// and converged again, lower ([`PeriodicOptions::descents`] at most)
    pub descents: usize,
}

impl PeriodicSolution {
    /// The one line a surface prints when the search did not converge
    /// (`None` when it did): why it stopped and the residual it reached;
    /// after a search from one start at redundancy 1, also that `global`
    /// (the surface's name for [`solve_periodic_global`](crate::solve_periodic_global))
    /// searches the whole self-motion set.
    pub fn failure_line(&self, global: Option<&str>) -> Option<String> {
        if self.converged {
            return None;
        }
        // a failed line search names its residual itself
        let residual = match self.stop {
            Stop::LineSearchFailed { .. } => String::new(),
            _ => format!(" (residual {})", crate::human(self.residual)),
        };
        let hint = match global {
            Some(g) if self.alpha.len() == 1 => {
                format!("; {g} searches the whole self-motion set for the least")
            }
            _ => String::new(),
        };
        Some(format!(
            "the periodic search did not converge: {}{residual}{hint}",
            self.stop
        ))
    }
}

/// [`solve_periodic`](crate::solve_periodic)'s Newton alone: no classification, no descent.
pub(crate) fn periodic_newton<C: Chain + Clone, T: Task + Clone, K: Metric + Clone>(
    problem: &Problem<C, T, K>,
    mu0: &[f64],
    opts: PeriodicOptions,
    g_tol: f64,
) -> Result<PeriodicSolution, PeriodicError> {
    problem.check_mu(mu0)?;
    let k = problem.redundancy();
    let n = problem.chain().dof();
    let reference = *problem.start();
    let start_at = |alpha: &[f64]| -> Result<Start, PeriodicError> {
        let shift = reference.null().mul(alpha);
        let guess: Vec<f64> = (0..n).map(|i| reference.q0()[i] + shift[i]).collect();
        let basis = Basis::ContinuedFrom(reference.null());
        Start::new(
            problem.chain(),
            problem.task(),
            &guess,
            basis,
            f64::INFINITY,
        )
    };
    let evaluate = |z: &[f64]| -> Result<NewtonPoint<(Start, Shot)>, PeriodicError> {
        let (alpha, mu) = z.split_at(k);
        let start = start_at(alpha)?;
        let qd0 = start.initial_velocity(mu);
        let mut dirs: Vec<(Vector, Vector)> = vec![];
        // α directions: central differences of the start at t0
        let h = 1e-6;
        for c in 0..k {
            let (mut ap, mut am) = (alpha.to_vec(), alpha.to_vec());
            ap[c] += h;
            am[c] -= h;
            let (sp, sm) = (start_at(&ap)?, start_at(&am)?);
            let (vp, vm) = (sp.initial_velocity(mu), sm.initial_velocity(mu));
            let (mut dq, mut dqd) = ([0.0; MAX_DOF], [0.0; MAX_DOF]);
            for i in 0..n {
                dq[i] = (sp.q0()[i] - sm.q0()[i]) / (2.0 * h);
                dqd[i] = (vp[i] - vm[i]) / (2.0 * h);
            }
            dirs.push((dq, dqd));
        }
        // μ directions
        for c in 0..k {
            let mut d = [0.0; MAX_DOF];
            for i in 0..n {
                d[i] = -start.null().cols[c][i];
            }
            dirs.push(([0.0; MAX_DOF], d));
        }
        let (y, tangents, stats) = integrate_sensitive(problem, start.q0(), &qd0, &dirs)?;
        let null = start.null();
        let e: Vec<f64> = (0..n).map(|i| y[i] - start.q0()[i]).collect();
        let de: Vec<f64> = (0..n).map(|i| y[n + i] - qd0[i]).collect();
        let (g1, g2) = (null.mul_t(&e), null.mul_t(&de));
        let g: Vec<f64> = g1[..k].iter().chain(&g2[..k]).copied().collect();
        let mut jac = vec![vec![0.0; 2 * k]; 2 * k];
        for (c, ((dq0, dqd0), (dq1, dqd1))) in dirs.iter().zip(&tangents).enumerate() {
            let a: Vec<f64> = (0..n).map(|i| dq1[i] - dq0[i]).collect();
            let b: Vec<f64> = (0..n).map(|i| dqd1[i] - dqd0[i]).collect();
            let (ja, jb) = (null.mul_t(&a), null.mul_t(&b));
            for r in 0..k {
                jac[r][c] = ja[r];
                jac[k + r][c] = jb[r];
            }
        }
        let shot = measure(&start, mu, &qd0[..n], &y, stats, None);
        Ok(NewtonPoint {
            merit: 0.5 * g.iter().map(|v| v * v).sum::<f64>(),
            g,
            jac,
            data: (start, shot),
        })
    };
    let z0: Vec<f64> = std::iter::repeat_n(0.0, k)
        .chain(mu0.iter().copied())
        .collect();
    let newton = SearchOptions::default().max_shots(opts.max_shots);
    let run = damped_newton(z0, g_tol, &newton, evaluate)?;
    let (start, last) = run.point.data;
    // the final shot with its winding, from the periodic start
    let shot = shoot(
        &problem.with_prepared_start(start),
        &run.z[k..],
        ShotOptions { winding: true },
    )
    .unwrap_or(last);
    Ok(PeriodicSolution {
        converged: run.point.merit <= g_tol,
        alpha: run.z[..k].to_vec(),
        start,
        shot,
        residual: run.point.merit,
        iterations: run.iterations,
        shots: run.shots,
        stop: run.stop,
        stationary: None,
        descents: 0,
    })
}
