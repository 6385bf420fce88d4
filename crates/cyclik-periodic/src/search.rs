//! The searches on μ: the paper's reduced-gradient iteration (eq. 22–23).

use crate::shoot::{Shot, ShotOptions, shoot};
use crate::{PeriodicError, Problem};
use cyclik_kinematics::Chain;

/// Options of the searches.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SearchOptions {
    /// the paper's step σ in (0, 1)
    pub sigma: f64,
    /// stop when H = ½‖e‖² is at most this
    pub h_tol: f64,
    /// most accepted iterations
    pub max_iterations: usize,
    /// most shots in all (accepted and rejected)
    pub max_shots: usize,
}

impl SearchOptions {
    /// σ = 0.5 and H ≤ `h_tol`, at most 200 iterations and 2000 shots.
    pub fn new(h_tol: f64) -> Self {
        Self {
            sigma: 0.5,
            h_tol,
            max_iterations: 200,
            max_shots: 2000,
        }
    }

    pub(crate) fn validate(&self) -> Result<(), PeriodicError> {
        if !(self.sigma > 0.0 && self.sigma < 1.0) {
            return Err(PeriodicError::BadValue {
                what: "sigma",
                value: self.sigma,
                want: "in (0, 1)",
            });
        }
        if !(self.h_tol > 0.0 && self.h_tol.is_finite()) {
            return Err(PeriodicError::BadValue {
                what: "H tolerance",
                value: self.h_tol,
                want: "finite and positive",
            });
        }
        Ok(())
    }
}

/// The default H tolerance for an integrator tolerance `tol`: 1e6·tol², i.e.
/// ‖e‖ ≤ √2·10³·tol (1.4e-7 at tol 1e-10). The error of μ is then ‖e‖ over the
/// slope of Nᵀe, about 1e-9 for the paper's solutions, well inside the
/// reference tolerances, and the paper's search from μ0 = 0 with σ = 0.5 takes
/// the reference's 8 iterations for solution A. Newton reaches far smaller H in
/// one more shot; ask for it with an explicit H tolerance.
pub fn default_h_tol(tol: f64) -> f64 {
    1e6 * tol * tol
}

/// How a search ended.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    /// H ≤ h_tol reached
    pub converged: bool,
    /// the last accepted shot (its μ, H, cost, …)
    pub shot: Shot,
    /// accepted iterations
    pub iterations: usize,
    /// shots the search made, rejected steps included (the one extra shot that
    /// counts the winding of the result is not a search step and not counted)
    pub shots: usize,
    /// "gradient" or "newton"
    pub method: &'static str,
    /// why it stopped, when it did not converge
    pub stop: Option<String>,
    /// H after each accepted iteration (the first entry is H(μ0))
    pub history: Vec<f64>,
    /// the last shot that failed on the way (a singular posture met, the step
    /// budget exceeded); the search treated it as a step that made H grow
    pub last_failure: Option<PeriodicError>,
}

/// The paper's search (eq. 23): μ ← μ + σNᵀe, a step accepted only when H does
/// not grow, σ halved otherwise; stops when H ≤ h_tol. A shot that fails
/// (singular posture, integrator failure) counts as a growing H.
pub fn solve_gradient<C: Chain>(
    problem: &Problem<C>,
    mu0: &[f64],
    opts: SearchOptions,
) -> Result<Solution, PeriodicError> {
    opts.validate()?;
    let mut best = shoot(problem, mu0, ShotOptions::default())?;
    let mut shots = 1;
    let mut iterations = 0;
    let mut sigma = opts.sigma;
    let mut history = vec![best.h];
    let mut stop = None;
    let mut last_failure = None;
    while best.h > opts.h_tol {
        if iterations >= opts.max_iterations {
            stop = Some(format!("{} iterations made", opts.max_iterations));
            break;
        }
        if shots >= opts.max_shots {
            stop = Some(format!("{} shots made", opts.max_shots));
            break;
        }
        if sigma < 1e-12 {
            stop = Some(format!("step sigma fell to {sigma:e}"));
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
    let converged = best.h <= opts.h_tol;
    let shot = shoot(problem, &best.mu, ShotOptions { winding: true })?;
    Ok(Solution {
        converged,
        shot,
        iterations,
        shots,
        method: "gradient",
        stop: if converged { None } else { stop },
        history,
        last_failure,
    })
}
