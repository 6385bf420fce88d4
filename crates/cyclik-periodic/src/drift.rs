//! The local baseline: resolved-rate control q̇ = J⁺ẋ over repeated cycles.

use crate::RhsFailure;
use crate::{Metric, PeriodicError, Problem, SearchOptions, Task};
use cyclik_kinematics::{Chain, MAX_DOF, manipulability, pinv_apply};
use cyclik_ode::{Flow, Integrator, NoObserver, Sampler, System};

/// q̇ = J⁺(q)ẋ(t): the minimal-norm velocity at every instant. It is not
/// conservative: after a cycle the arm is not where it started.
struct ResolvedRate<'a, C: Chain, T: Task + ?Sized> {
    chain: &'a C,
    task: &'a T,
}

impl<C: Chain, T: Task + ?Sized> System for ResolvedRate<'_, C, T> {
    type Stop = RhsFailure;
    /// q
    const SIZES: &'static [usize] = if C::FIXED_DOF == 0 {
        &[]
    } else {
        &[C::FIXED_DOF]
    };
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Flow<RhsFailure> {
        let n = self.chain.dof();
        let m = self.chain.task_dim();
        let j = self.chain.jacobian(y);
        let (_, xd, _) = self.task.eval(t);
        match pinv_apply(&j, &xd[..m]) {
            Ok(v) => {
                dy.copy_from_slice(&v[..n]);
                Flow::Continue
            }
            Err(_) => {
                let mut q = [0.0; MAX_DOF];
                q[..n].copy_from_slice(&y[..n]);
                Flow::Stop(RhsFailure {
                    t,
                    q,
                    w: manipulability(&j),
                })
            }
        }
    }
}

/// ‖q(kT) − q0‖ after each of `cycles` cycles of resolved-rate control from
/// the problem's (projected) start posture, integrated by the problem's
/// method ([`Problem::method`]) at its tolerance cycle after cycle,
/// stopping at the task's knots.
pub fn drift<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    cycles: usize,
) -> Result<Vec<f64>, PeriodicError> {
    if cycles == 0 || cycles > 100_000 {
        return Err(PeriodicError::BadCount {
            what: "cycles",
            value: cycles,
            want: "between 1 and 100000",
        });
    }
    let n = problem.chain().dof();
    let q0 = problem.start().q0();
    let mut y = q0.to_vec();
    let mut sys = ResolvedRate {
        chain: problem.chain(),
        task: problem.task(),
    };
    let period = problem.task().period();
    let mut int = Integrator::new(problem.method(), n);
    let opts = problem.ode_options();
    let mut out = Vec::with_capacity(cycles);
    for k in 0..cycles {
        let span = (k as f64 * period, (k + 1) as f64 * period);
        crate::task::over_pieces(
            problem.task(),
            problem.method(),
            span,
            &opts,
            |t0, t1, o| int.integrate(&mut sys, t0, &mut y, t1, o, &mut NoObserver),
        )
        .map_err(|e| crate::integrate::ode_error(e, n))?;
        let mut d = [0.0; MAX_DOF];
        for i in 0..n {
            d[i] = y[i] - q0[i];
        }
        out.push(d[..n].iter().map(|v| v * v).sum::<f64>().sqrt());
    }
    Ok(out)
}

/// The postures of resolved-rate control from the problem's (projected)
/// start posture at `times` (ascending, from 0, possibly over many periods):
/// one run of the problem's method at its tolerance over all of them (stopping at
/// the task's knots, as [`drift`] does), sampled from its dense output. What
/// an animation of the local method plays.
pub fn local_motion<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    times: &[f64],
) -> Result<Vec<Vec<f64>>, PeriodicError> {
    let t1 = times.last().copied().unwrap_or(f64::NAN);
    let ascending = times.windows(2).all(|w| w[1] > w[0]);
    if !(times.first().is_some_and(|t| *t >= 0.0) && ascending && t1 > 0.0 && t1.is_finite()) {
        return Err(PeriodicError::BadValue {
            what: "the last time of the local motion",
            value: t1,
            want: "finite and positive, the times ascending from 0",
        });
    }
    let n = problem.chain().dof();
    let mut y = problem.start().q0().to_vec();
    let mut sys = ResolvedRate {
        chain: problem.chain(),
        task: problem.task(),
    };
    let mut sampler = Sampler::new(times.to_vec());
    let mut int = Integrator::new(problem.method(), n);
    let (task, method) = (problem.task(), problem.method());
    crate::task::over_pieces(
        task,
        method,
        (0.0, t1),
        &problem.ode_options(),
        |a, b, o| int.integrate(&mut sys, a, &mut y, b, o, &mut sampler),
    )
    .map_err(|e| crate::integrate::ode_error(e, n))?;
    let mut out = sampler.values;
    out.resize(times.len(), y);
    Ok(out)
}

/// The same measure for the global method: each cycle starts where the last
/// one ended, the periodic extremal is solved again there (Newton from the last
/// μ, to H ≤ `h_tol`), and ‖q(kT) − q0‖ is recorded. Solving once and
/// re-integrating with a fixed μ would not do: the return map is unstable along
/// the self-motion manifold, so the 1e-8 closure error of one plan would grow
/// about twofold per cycle.
pub fn repeat_solution<C: Chain + Clone, T: Task + Clone, K: Metric + Clone>(
    problem: &Problem<C, T, K>,
    mu: &[f64],
    cycles: usize,
    h_tol: f64,
) -> Result<Vec<f64>, PeriodicError> {
    let n = problem.chain().dof();
    let q0 = problem.start().q0().to_vec();
    let mut p = problem.clone();
    let mut mu = mu.to_vec();
    let mut out = vec![];
    for _ in 0..cycles {
        let s = crate::solve_newton(&p, &mu, SearchOptions::new(h_tol))?;
        out.push(
            (0..n)
                .map(|i| (s.shot.q1[i] - q0[i]).powi(2))
                .sum::<f64>()
                .sqrt(),
        );
        mu = s.shot.mu.clone();
        p = p.with_start(&s.shot.q1)?;
    }
    Ok(out)
}
