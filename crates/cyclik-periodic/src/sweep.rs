//! Samples of H(μ) and r(μ) over a range of scalar μ (the paper's Fig. 2).

use crate::lanes::{LANES, shoot_lanes};
use crate::shot::Shot;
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

/// H(μ) and r(μ) at each μ (redundancy 1), in parallel over the cores, in
/// the order of `mus`, [`LANES`] neighbouring samples at a time in lock-step
/// with [`Problem::sampling_method`] ([`shoot_lanes`]). A failed shot is a
/// sample with an error, and the sweep goes on.
pub fn sweep<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    mus: &[f64],
) -> Result<Vec<SweepSample>, PeriodicError> {
    problem.require_scalar("a sweep")?;
    Ok(sample_shots(problem, mus)
        .into_iter()
        .zip(mus)
        .map(|(r, &mu)| SweepSample {
            mu,
            result: r.map(|s| (s.h, s.cost)),
        })
        .collect())
}

/// One shot per scalar μ, in parallel over chunks of [`LANES`] samples, in the
/// order of `mus`; the same whatever the number of threads.
pub(crate) fn sample_shots<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    mus: &[f64],
) -> Vec<Result<Shot, PeriodicError>> {
    mus.par_chunks(LANES)
        .flat_map_iter(|c| {
            let mu: Vec<&[f64]> = c.iter().map(std::slice::from_ref).collect();
            shoot_lanes(problem, &mu)
        })
        .collect()
}
