//! Newton on μ (beyond the paper): Nᵀe(μ) = 0 solved with the Jacobian from
//! the variational equations, and the damped Newton iteration it shares with
//! the fully periodic search.

use crate::search::{SearchMethod, SearchOptions, Solution, Stop};
use crate::shot::{ShotOptions, shoot, shoot_sensitive};
use crate::{Metric, PeriodicError, Problem, Task};
use cyclik_kinematics::Chain;
use cyclik_kinematics::linalg::solve_dense;

/// One evaluation of a residual G(z) for [`damped_newton`].
pub(crate) struct NewtonPoint<E> {
    /// G(z)
    pub g: Vec<f64>,
    /// the merit the line search lowers
    pub merit: f64,
    /// ∂G/∂z, by rows
    pub jac: Vec<Vec<f64>>,
    /// what the caller keeps of the evaluation
    pub data: E,
}

/// Where [`damped_newton`] ended.
pub(crate) struct NewtonRun<E> {
    pub z: Vec<f64>,
    pub point: NewtonPoint<E>,
    pub iterations: usize,
    pub shots: usize,
    pub stop: Stop,
    pub history: Vec<f64>,
    pub last_failure: Option<PeriodicError>,
}

/// Damped Newton from z0: the step solves ∂G/∂z · s = −G (faer's LU), and is
/// halved (at most `opts.max_halvings` times) until the merit falls; stops
/// when the merit is at most `tol`, or at the limits of `opts`.
pub(crate) fn damped_newton<E>(
    z0: Vec<f64>,
    tol: f64,
    opts: &SearchOptions,
    mut eval: impl FnMut(&[f64]) -> Result<NewtonPoint<E>, PeriodicError>,
) -> Result<NewtonRun<E>, PeriodicError> {
    let mut run = NewtonRun {
        point: eval(&z0)?,
        z: z0,
        iterations: 0,
        shots: 1,
        stop: Stop::Converged,
        history: vec![],
        last_failure: None,
    };
    run.history.push(run.point.merit);
    while run.point.merit > tol {
        if run.iterations >= opts.max_iterations {
            run.stop = Stop::IterationLimit {
                iterations: run.iterations,
            };
            break;
        }
        if run.shots >= opts.max_shots {
            run.stop = Stop::ShotLimit { shots: run.shots };
            break;
        }
        let minus_g: Vec<f64> = run.point.g.iter().map(|v| -v).collect();
        let Some(step) = solve_dense(&run.point.jac, &minus_g) else {
            run.stop = Stop::SingularNewtonMatrix;
            break;
        };
        let mut lambda = 1.0;
        let mut accepted = None;
        for _ in 0..=opts.max_halvings {
            let cand: Vec<f64> = run
                .z
                .iter()
                .zip(&step)
                .map(|(a, s)| a + lambda * s)
                .collect();
            run.shots += 1;
            match eval(&cand) {
                Ok(p) if p.merit < run.point.merit => {
                    accepted = Some((cand, p));
                    break;
                }
                Ok(_) => {}
                Err(e) => run.last_failure = Some(e),
            }
            lambda *= 0.5;
            if run.shots >= opts.max_shots {
                break;
            }
        }
        match accepted {
            Some((z, p)) => {
                run.z = z;
                run.point = p;
                run.iterations += 1;
                run.history.push(run.point.merit);
            }
            None => {
                run.stop = if run.shots >= opts.max_shots {
                    Stop::ShotLimit { shots: run.shots }
                } else {
                    Stop::LineSearchFailed {
                        residual: run.point.merit,
                    }
                };
                break;
            }
        }
    }
    Ok(run)
}

/// Damped Newton on Nᵀe(μ) = 0 from μ0: the Jacobian Nᵀ∂q(t1)/∂μ from the
/// variational equations, the step halved until H falls; stops when
/// H ≤ h_tol (`opts.sigma` is not used).
pub fn solve_newton<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    mu0: &[f64],
    opts: SearchOptions,
) -> Result<Solution, PeriodicError> {
    let h_tol = opts.checked_h_tol(problem.tol())?;
    let k = problem.redundancy();
    let start = problem.start();
    let null = start.null();
    let run = damped_newton(mu0.to_vec(), h_tol, &opts, |mu| {
        let s = shoot_sensitive(problem, start, mu)?;
        // dF/dμ = Nᵀ ∂q(t1)/∂μ (q0 is fixed)
        let jac = (0..k)
            .map(|r| (0..k).map(|c| null.mul_t(&s.dq1[c])[r]).collect())
            .collect();
        Ok(NewtonPoint {
            g: s.shot.nte.clone(),
            merit: s.shot.h,
            jac,
            data: (),
        })
    })?;
    let shot = shoot(problem, &run.z, ShotOptions { winding: true })?;
    Ok(Solution {
        converged: run.point.merit <= h_tol,
        shot,
        iterations: run.iterations,
        shots: run.shots,
        method: SearchMethod::Newton,
        stop: run.stop,
        history: run.history,
        last_failure: run.last_failure,
    })
}
