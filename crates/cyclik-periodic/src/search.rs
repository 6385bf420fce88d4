//! What the searches on μ share: their options and their result.

use crate::{PeriodicError, Shot};

/// The default H tolerance for an integrator tolerance `tol`: 1e6·tol², i.e.
/// ‖e‖ ≤ √2·10³·tol (1.4e-7 at tol 1e-10). The error of μ is then ‖e‖ over the
/// slope of Nᵀe, about 1e-9 for the paper's solutions, well inside the
/// reference tolerances, and the paper's search from μ0 = 0 with σ = 0.5 takes
/// the reference's 8 iterations for solution A. Newton reaches far smaller H in
/// one more shot; ask for it with an explicit H tolerance.
pub fn default_h_tol(tol: f64) -> f64 {
    1e6 * tol * tol
}

/// Options of the searches on μ ([`crate::solve_gradient`],
/// [`crate::solve_newton`]). Start from `Default` and change what differs.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct SearchOptions {
    /// the paper's step σ in (0, 1) (the gradient search only)
    pub sigma: f64,
    /// stop when H = ½‖e‖² is at most this; `None`: [`default_h_tol`] of the
    /// problem's integrator tolerance
    pub h_tol: Option<f64>,
    /// most accepted iterations
    pub max_iterations: usize,
    /// most shots in all (accepted and rejected)
    pub max_shots: usize,
    /// the line search gives up when the step is cut below 2^−max_halvings of
    /// the Newton step (each cut is by a factor in [0.25, 0.5]), or sooner
    /// when its trials show the merit rising linearly along the step
    pub max_halvings: usize,
}

impl Default for SearchOptions {
    /// σ = 0.5, the default H tolerance, at most 200 iterations, 2000 shots
    /// and 30 halvings.
    fn default() -> Self {
        Self {
            sigma: 0.5,
            h_tol: None,
            max_iterations: 200,
            max_shots: 2000,
            max_halvings: 30,
        }
    }
}

impl SearchOptions {
    /// The defaults with H ≤ `h_tol`.
    pub fn new(h_tol: f64) -> Self {
        Self {
            h_tol: Some(h_tol),
            ..Self::default()
        }
    }
    /// With the paper's step σ.
    pub fn sigma(mut self, sigma: f64) -> Self {
        self.sigma = sigma;
        self
    }
    /// With at most this many accepted iterations.
    pub fn max_iterations(mut self, n: usize) -> Self {
        self.max_iterations = n;
        self
    }
    /// With at most this many shots.
    pub fn max_shots(mut self, n: usize) -> Self {
        self.max_shots = n;
        self
    }

    /// The H tolerance for a problem with integrator tolerance `tol`, after
    /// checking the options.
    pub(crate) fn checked_h_tol(&self, tol: f64) -> Result<f64, PeriodicError> {
        if !(self.sigma > 0.0 && self.sigma < 1.0) {
            return Err(PeriodicError::BadValue {
                what: "sigma",
                value: self.sigma,
                want: "in (0, 1)",
            });
        }
        let h_tol = self.h_tol.unwrap_or(default_h_tol(tol));
        if !(h_tol > 0.0 && h_tol.is_finite()) {
            return Err(PeriodicError::BadValue {
                what: "H tolerance",
                value: h_tol,
                want: "finite and positive",
            });
        }
        if self.max_shots == 0 {
            return Err(PeriodicError::BadCount {
                what: "max_shots",
                value: 0,
                want: "at least 1",
            });
        }
        Ok(h_tol)
    }
}

/// Which search produced a solution.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum SearchMethod {
    /// the paper's reduced-gradient iteration (eq. 23)
    Gradient,
    /// damped Newton on Nᵀe(μ) = 0 with the variational equations
    Newton,
}

impl SearchMethod {
    /// "gradient" or "newton".
    pub fn name(self) -> &'static str {
        match self {
            SearchMethod::Gradient => "gradient",
            SearchMethod::Newton => "newton",
        }
    }
}

/// Why a search stopped.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum Stop {
    /// the tolerance was met
    Converged,
    /// the iteration limit was reached
    IterationLimit {
        /// iterations made
        iterations: usize,
    },
    /// the shot limit was reached
    ShotLimit {
        /// shots made
        shots: usize,
    },
    /// the gradient step σ fell below 1e-12 without H falling
    StepVanished {
        /// the last σ
        sigma: f64,
    },
    /// the Newton matrix is zero or not finite (a singular one takes the
    /// least-squares step of least norm instead)
    SingularNewtonMatrix,
    /// no damped Newton step lowered the residual
    LineSearchFailed {
        /// the residual (H, or ½‖G‖² for the fully periodic search) reached
        residual: f64,
    },
}

impl std::fmt::Display for Stop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Stop::Converged => write!(f, "converged"),
            Stop::IterationLimit { iterations } => write!(f, "{iterations} iterations made"),
            Stop::ShotLimit { shots } => write!(f, "{shots} shots made"),
            Stop::StepVanished { sigma } => {
                write!(f, "step sigma fell to {}", crate::human(*sigma))
            }
            Stop::SingularNewtonMatrix => write!(f, "the Newton matrix is singular"),
            Stop::LineSearchFailed { residual } => {
                write!(
                    f,
                    "the line search failed at residual {}",
                    crate::human(*residual)
                )
            }
        }
    }
}

/// How a search on μ ended.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    /// H ≤ h_tol reached
    pub converged: bool,
    /// the last accepted shot (its μ, H, cost, …), with its winding
    pub shot: Shot,
    /// accepted iterations
    pub iterations: usize,
    /// shots the search made, rejected steps included (the one extra shot that
    /// counts the winding of the result is not a search step and not counted)
    pub shots: usize,
    /// which search
    pub method: SearchMethod,
    /// why it stopped ([`Stop::Converged`] when it converged)
    pub stop: Stop,
    /// H after each accepted iteration (the first entry is H(μ0))
    pub history: Vec<f64>,
    /// the last shot that failed on the way (a singular posture met, the step
    /// budget exceeded); the search treated it as a step that made H grow
    pub last_failure: Option<PeriodicError>,
}
