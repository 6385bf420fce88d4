//! Samples of H(μ) and r(μ) over a range of scalar μ (the paper's Fig. 2).

use crate::shot::{ShotOptions, shoot};
use crate::{Metric, PeriodicError, Problem, Task};
use cyclik_kinematics::Chain;
use rayon::prelude::*;

/// One sample of a [`sweep`].
#[derive(Clone, Debug, PartialEq)]
pub struct SweepSample {
    /// μ
    pub mu: f64,
    /// H and r, or why the shot failed
    pub result: Result<(f64, f64), PeriodicError>,
}

/// `count` equally spaced values from `lo` to `hi` inclusive.
pub fn linspace(lo: f64, hi: f64, count: usize) -> Vec<f64> {
    match count {
        0 => vec![],
        1 => vec![lo],
        _ => (0..count)
            .map(|k| lo + (hi - lo) * k as f64 / (count - 1) as f64)
            .collect(),
    }
}

/// H(μ) and r(μ) at each μ (redundancy 1), in parallel over the cores, in
/// the order of `mus`. A failed shot is a sample with an error, and the sweep
/// goes on.
pub fn sweep<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    mus: &[f64],
) -> Result<Vec<SweepSample>, PeriodicError> {
    problem.require_scalar("a sweep")?;
    Ok(mus
        .par_iter()
        .map(|&mu| SweepSample {
            mu,
            result: shoot(problem, &[mu], ShotOptions::default()).map(|s| (s.h, s.cost)),
        })
        .collect())
}
