//! Arguments from Python: numbers, vectors (any array-like) and names.

use crate::errors::bad_input;
use ::cyclik::{CostKind, SpecProblem as PlanarProblem};
use numpy::{AllowTypeChange, PyArrayLike1};
use pyo3::prelude::*;

/// A float or a one-dimensional array-like of floats.
#[derive(FromPyObject)]
pub(crate) enum Floats<'py> {
    /// one number
    One(f64),
    /// an array-like (list, tuple, numpy array)
    Many(PyArrayLike1<'py, f64, AllowTypeChange>),
}

impl Floats<'_> {
    /// The values.
    pub fn to_vec(&self) -> Vec<f64> {
        match self {
            Floats::One(v) => vec![*v],
            Floats::Many(a) => a.as_array().to_vec(),
        }
    }
}

/// An array-like of floats as a vector.
pub(crate) fn vec_of(a: &PyArrayLike1<'_, f64, AllowTypeChange>) -> Vec<f64> {
    a.as_array().to_vec()
}

/// μ0 given or zeros, checked against the redundancy (as the command line).
pub(crate) fn mu0_of(p: &PlanarProblem, given: Option<Floats<'_>>) -> PyResult<Vec<f64>> {
    let k = p.redundancy();
    let mu0 = given.map_or_else(|| vec![0.0; k], |g| g.to_vec());
    if mu0.len() != k {
        return Err(bad_input(
            "mu0",
            format!(
                "has {} values, the arm's redundancy is {k}: give {k}",
                mu0.len()
            ),
        ));
    }
    Ok(mu0)
}

/// At least `min` samples.
pub(crate) fn check_samples(samples: usize, min: usize) -> PyResult<()> {
    check_at_least("samples", samples, min)
}

/// A count of at least `min`, else bad input naming it.
pub(crate) fn check_at_least(what: &'static str, n: usize, min: usize) -> PyResult<()> {
    if n < min {
        return Err(bad_input(what, format!("{n} is too few, at least {min}")));
    }
    Ok(())
}

/// The name of a cost kind.
pub(crate) fn cost_name(c: CostKind) -> &'static str {
    match c {
        CostKind::Velocity => "velocity",
        CostKind::Kinetic => "kinetic",
    }
}

/// Which search `solve(method=…)` runs.
#[derive(Clone, Copy)]
pub(crate) enum Search {
    /// the default: the gradient search closed by Newton
    Closed,
    /// the paper's search alone
    Gradient,
    /// Newton alone
    Newton,
}

/// `method`: None, "gradient" or "newton".
pub(crate) fn search_of(method: Option<&str>) -> PyResult<Search> {
    match method {
        None => Ok(Search::Closed),
        Some("gradient") => Ok(Search::Gradient),
        Some("newton") => Ok(Search::Newton),
        Some(other) => Err(bad_input(
            "method",
            format!(
                "'{other}' is not a search: choose gradient or newton, or leave it out (the gradient search closed by Newton)"
            ),
        )),
    }
}
