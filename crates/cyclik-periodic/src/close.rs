//! The default search on μ: the paper's gradient iteration, its result closed
//! by Newton to [`closing_h_tol`], so that the motion returns to its start to
//! the integrator's tolerance and not only to the paper's H ≤ 1e6·tol².

use crate::search::{SearchOptions, Solution};
use crate::{Metric, PeriodicError, Problem, Task, default_h_tol, solve_gradient, solve_newton};
use cyclik_kinematics::Chain;

/// The H a closed motion reaches: 50·tol², i.e. ‖e‖ = ‖q(t1) − q(t0)‖ ≤ 10·tol
/// (1e-9 rad at tol 1e-10), the fully periodic search's tolerance too. The
/// paper's [`default_h_tol`] stops at ‖e‖ ≈ 1.4e-7, which a user's
/// `allclose(q[-1], q[0])` calls open.
pub fn closing_h_tol(tol: f64) -> f64 {
    50.0 * tol * tol
}

/// The gradient search and, where it ran, the Newton search that closed it.
#[derive(Clone, Debug, PartialEq)]
pub struct Closed {
    /// the result: Newton's ([`solve_newton_closed`]) where it ran and
    /// reached a lower H (then `method` is Newton, and `iterations`, `shots`
    /// and `history` cover both searches), else the gradient search's
    pub solution: Solution,
    /// the gradient search as it stopped
    pub gradient: Solution,
    /// the Newton search from where the gradient search stopped, when it ran
    pub newton: Option<Solution>,
}

impl Closed {
    /// Whether Newton's result was taken.
    pub fn closed_by_newton(&self) -> bool {
        self.newton
            .as_ref()
            .is_some_and(|n| n.shot.h < self.gradient.shot.h)
    }
}

/// The paper's search from μ0 ([`solve_gradient`]), then, when its H is above
/// `opts.h_tol` (default [`closing_h_tol`]), [`solve_newton_closed`] from
/// where it stopped: the closing step of a converged search, and the finish
/// of one that stopped short. With an explicit `opts.h_tol` the gradient
/// search stops there and Newton runs only if it stopped short (the
/// paper's search with its fallback: `h_tol` = [`default_h_tol`]).
pub fn solve_closed<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    mu0: &[f64],
    opts: SearchOptions,
) -> Result<Closed, PeriodicError> {
    let gradient = solve_gradient(problem, mu0, opts)?;
    if gradient.shot.h <= opts.h_tol.unwrap_or(closing_h_tol(problem.tol())) {
        return Ok(Closed {
            solution: gradient.clone(),
            gradient,
            newton: None,
        });
    }
    let newton = solve_newton_closed(problem, &gradient.shot.mu, opts).ok();
    let solution = match &newton {
        Some(n) if n.shot.h < gradient.shot.h => {
            let mut both = n.clone();
            both.iterations += gradient.iterations;
            both.shots += gradient.shots;
            both.history = gradient.history.clone();
            both.history.extend(&n.history[1.min(n.history.len())..]);
            both
        }
        _ => gradient.clone(),
    };
    Ok(Closed {
        solution,
        gradient,
        newton,
    })
}

/// Damped Newton from μ0 to `opts.h_tol` (default [`closing_h_tol`]),
/// counted converged when H ≤ the paper's [`default_h_tol`] even where the
/// line search stalls above the closing tolerance (at the integrator's floor:
/// a waypoint spline's kinks at tol 1e-12, say). An explicit `opts.h_tol` is
/// the one tolerance.
pub fn solve_newton_closed<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    mu0: &[f64],
    opts: SearchOptions,
) -> Result<Solution, PeriodicError> {
    let target = opts.h_tol.unwrap_or(closing_h_tol(problem.tol()));
    let accept = opts.h_tol.unwrap_or(default_h_tol(problem.tol()));
    let mut s = solve_newton(
        problem,
        mu0,
        SearchOptions {
            h_tol: Some(target),
            ..opts
        },
    )?;
    if !s.converged && s.shot.h <= accept {
        s.converged = true;
        s.stop = crate::Stop::Converged;
    }
    Ok(s)
}
