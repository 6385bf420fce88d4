//! One file per command.

mod animate;
mod drift;
mod extremals;
mod periodic;
mod reproduce;
mod solve;
mod sweep;

use crate::app::Failure;
use crate::args::Cmd;
use cyclik::{Error, PlanarProblem};

/// Runs one command.
pub(crate) fn dispatch(cmd: Cmd) -> Result<(), Failure> {
    match cmd {
        Cmd::Solve(a) => solve::run(a),
        Cmd::Sweep(a) => sweep::run(a),
        Cmd::Extremals(a) => extremals::run(a),
        Cmd::Periodic(a) => periodic::run(a),
        Cmd::Drift(a) => drift::run(a),
        Cmd::Reproduce(a) => reproduce::run(a),
        Cmd::Animate(a) => animate::run(a),
    }
}

/// μ0 given or zeros, checked against the redundancy.
fn mu0_of(p: &PlanarProblem, given: &Option<Vec<f64>>) -> Result<Vec<f64>, Failure> {
    let k = p.redundancy();
    let mu0 = given.clone().unwrap_or_else(|| vec![0.0; k]);
    if mu0.len() != k {
        return Err(Error::BadInput {
            what: "mu0",
            message: format!(
                "has {} values, the arm's redundancy is {k}: give {k}",
                mu0.len()
            ),
        }
        .into());
    }
    Ok(mu0)
}

/// The μ range [lo, hi], by default [−w, w] with w the manipulability at q0.
fn mu_range(p: &PlanarProblem, lo: Option<f64>, hi: Option<f64>) -> Result<(f64, f64), Failure> {
    let w = p.start().manipulability();
    let (lo, hi) = (lo.unwrap_or(-w), hi.unwrap_or(w));
    if !(lo.is_finite() && hi.is_finite() && lo < hi) {
        return Err(Error::BadInput {
            what: "mu range",
            message: format!("[{lo}, {hi}] must be finite with mu-min < mu-max"),
        }
        .into());
    }
    Ok((lo, hi))
}
