//! The paper's search on μ: the reduced-gradient iteration (eq. 22–23).

use crate::search::{SearchMethod, SearchOptions, Solution, Stop};
use crate::shot::{ShotOptions, shoot};
use crate::{Metric, PeriodicError, Problem, Task};
use cyclik_kinematics::Chain;

/// The paper's search (eq. 23): μ ← μ + σNᵀe, a step accepted only when H does
/// not grow, σ halved otherwise; stops when H ≤ h_tol. A shot that fails
/// (singular posture, integrator failure) counts as a growing H.
pub fn solve_gradient<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    mu0: &[f64],
    opts: SearchOptions,
) -> Result<Solution, PeriodicError> {
    let h_tol = opts.checked_h_tol(problem.tol())?;
    let mut best = shoot(problem, mu0, ShotOptions::default())?;
    let mut shots = 1;
    let mut iterations = 0;
    let mut sigma = opts.sigma;
    let mut history = vec![best.h];
    let mut stop = Stop::Converged;
    let mut last_failure = None;
    while best.h > h_tol {
        if iterations >= opts.max_iterations {
            stop = Stop::IterationLimit { iterations };
            break;
        }
        if shots >= opts.max_shots {
            stop = Stop::ShotLimit { shots };
            break;
        }
        if sigma < 1e-12 {
            stop = Stop::StepVanished { sigma };
            break;
        }
        let cand: Vec<f64> = best
            .mu
            .iter()
            .zip(&best.nte)
            .map(|(m, g)| m + sigma * g)
            .collect();
        shots += 1;
        match shoot(problem, &cand, ShotOptions::default()) {
            Ok(s) if s.h <= best.h => {
                best = s;
                iterations += 1;
                history.push(best.h);
            }
            Ok(_) => sigma *= 0.5,
            Err(e) => {
                last_failure = Some(e);
                sigma *= 0.5
            }
        }
    }
    let converged = best.h <= h_tol;
    let shot = shoot(problem, &best.mu, ShotOptions { winding: true })?;
    Ok(Solution {
        converged,
        shot,
        iterations,
        shots,
        method: SearchMethod::Gradient,
        stop,
        history,
        last_failure,
    })
}
