//! The fully periodic optimum inside the joint limits, for any redundancy:
//! the walk along the self-motion loop (redundancy 1,
//! `periodic_within.rs`) or the search near the free optimum's start (above
//! it, `periodic_local.rs`).

use crate::{
    JointBounds, Metric, PeriodicError, PeriodicReached, PeriodicWithin, PeriodicWithinOptions,
    Problem, Start, Task,
};
use cyclik_kinematics::Chain;

/// The least-cost fully periodic motion inside `bounds`, from `from` (the
/// free periodic optimum's start, `mu` its fixed-start extremal): for
/// redundancy 1 over the starts on the self-motion loop of x(t0), the least
/// cost of a closed motion inside the bounds; above redundancy 1, where the
/// self-motion set is no loop, the stationary point near `from`
/// ([`crate::solve_periodic_within_near`]). `Ok(Err(reached))` when no
/// start gives one.
pub fn solve_periodic_within<C, T, K>(
    problem: &Problem<C, T, K>,
    bounds: &JointBounds,
    from: Start,
    mu: &[f64],
    opts: &PeriodicWithinOptions,
) -> Result<Result<PeriodicWithin, PeriodicReached>, PeriodicError>
where
    C: Chain + Clone + Sync,
    T: Task + Clone + Sync,
    K: Metric + Clone + Sync,
{
    if problem.redundancy() == 1 {
        crate::periodic_within::walk_within(problem, bounds, from, mu, opts)
    } else {
        crate::solve_periodic_within_near(problem, bounds, from, mu, opts)
    }
}
