//! Step-control options of the adaptive methods, and their validation.

use crate::OdeError;

/// Absolute tolerance: one for all components, or one per component.
#[derive(Clone, Debug, PartialEq)]
pub enum Atol {
    /// the same for every component
    Scalar(f64),
    /// one per component
    PerComponent(Vec<f64>),
}

impl Atol {
    #[inline]
    pub(crate) fn get(&self, i: usize) -> f64 {
        match self {
            Atol::Scalar(a) => *a,
            Atol::PerComponent(v) => v[i],
        }
    }
}

/// Step-control options of the adaptive methods.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// relative tolerance
    pub rtol: f64,
    /// absolute tolerance
    pub atol: Atol,
    /// safety factor on the optimal step (0.9)
    pub safety: f64,
    /// smallest step-size factor; `None` for the default of the method
    /// (DOPRI5 0.2, DOP853 1/3, as in Hairer's dopri5.f and dop853.f; the
    /// Verner pairs 1/3, as DOP853)
    pub min_factor: Option<f64>,
    /// largest step-size factor; `None` for the default of the method
    /// (DOPRI5 10, DOP853 6, the Verner pairs 6)
    pub max_factor: Option<f64>,
    /// largest step size (∞)
    pub max_step: f64,
    /// first step; `None` for Hairer's heuristic
    pub first_step: Option<f64>,
    /// largest number of attempted steps before [`OdeError::StepBudget`]
    pub max_steps: usize,
}

impl Options {
    /// rtol = atol = `tol`, the other options at their defaults.
    pub fn tol(tol: f64) -> Self {
        Self {
            rtol: tol,
            atol: Atol::Scalar(tol),
            safety: 0.9,
            min_factor: None,
            max_factor: None,
            max_step: f64::INFINITY,
            first_step: None,
            max_steps: 100_000,
        }
    }

    pub(crate) fn validate<S>(&self, dim: usize) -> Result<(), OdeError<S>> {
        let bad = |what: &'static str, value: f64| Err(OdeError::BadOption { what, value });
        if !(self.rtol.is_finite() && self.rtol > 0.0) {
            return bad("rtol", self.rtol);
        }
        match &self.atol {
            Atol::Scalar(a) if !(a.is_finite() && *a >= 0.0) => return bad("atol", *a),
            Atol::PerComponent(v) => {
                if v.len() != dim {
                    return bad("atol length", v.len() as f64);
                }
                if let Some(a) = v.iter().find(|a| !(a.is_finite() && **a >= 0.0)) {
                    return bad("atol", *a);
                }
            }
            _ => {}
        }
        if !(self.safety > 0.0 && self.safety < 1.0) {
            return bad("safety", self.safety);
        }
        if let Some(f) = self.min_factor
            && !(f > 0.0 && f < 1.0)
        {
            return bad("min_factor", f);
        }
        if let Some(f) = self.max_factor
            && !(f > 1.0 && f.is_finite())
        {
            return bad("max_factor", f);
        }
        if !(self.max_step > 0.0) {
            return bad("max_step", self.max_step);
        }
        if let Some(h) = self.first_step
            && !(h > 0.0 && h.is_finite())
        {
            return bad("first_step", h);
        }
        Ok(())
    }
}
