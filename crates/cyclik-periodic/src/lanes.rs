//! Shots in SIMD lanes: [`LANES`] neighbouring values of μ integrated in
//! lock-step ([`cyclik_ode::LaneIntegrator`]), the Euler–Lagrange right-hand
//! side evaluated once for all of them in the lane scalar
//! [`Lanes`](cyclik_kinematics::Lanes) — the same generic `accel_in` as a
//! single shot, no second copy of the formulas. The task's x, ẋ, ẍ at t are
//! computed once per evaluation for every lane.
//!
//! A lane that fails the regularity test is found by evaluating each lane
//! alone (in `f64`, the same formulas) and masked; a lane that failed for any
//! reason is shot again alone, so that a failed sample reports exactly the
//! error a single shot reports. Lanes take one shared step size from the worst
//! lane's error, so their results agree with single shots to the integrator's
//! tolerance, not bit for bit.
//!
//! Problems with a posture term in the cost are shot one by one: its gradient
//! is an `f64` function behind `dyn`, not a lane-wise one.
//!
//! The right-hand side and the integrator's stage sums run as kernels under
//! the instruction set detected at run time (`isa.rs`: AVX2 and FMA where the
//! CPU has them), with the same bits as compiled.

use crate::isa::Isa;
use crate::rhs::{EulerLagrange, RhsFailure};
use crate::shot::{Shot, ShotOptions, measure, shoot_by};
use crate::{Metric, PeriodicError, Problem, Task};
use cyclik_kinematics::{Chain, ChainVisitor, Lanes, MAX_DOF};
use cyclik_ode::{Kernel, LaneIntegrator, LaneRun, LaneStops, LaneSystem, Method, OdeError};

/// Lanes per batch: 8 when the build targets AVX-512 (`-C target-cpu=native`
/// on such a machine), else 4: AVX2's width, which the default build's
/// kernels use when the CPU has it ([`crate::lane_instruction_set`]), two
/// SSE2 instructions each otherwise.
pub const LANES: usize = if cfg!(target_feature = "avx512f") {
    8
} else {
    4
};

/// The Euler–Lagrange right-hand side on lanes.
struct LaneEl<'a, C: Chain, T: Task + ?Sized, K: Metric> {
    el: EulerLagrange<'a, C, T, K>,
    isa: Isa,
}

impl<C: Chain, T: Task + ?Sized, K: Metric, const L: usize> LaneSystem<L> for LaneEl<'_, C, T, K> {
    type Stop = RhsFailure;
    /// q, q̇ and the cost's integrand
    const DIM: usize = if C::FIXED_DOF == 0 {
        0
    } else {
        2 * C::FIXED_DOF + 1
    };
    #[inline]
    fn rhs(
        &mut self,
        t: f64,
        y: &[[f64; L]],
        dy: &mut [[f64; L]],
        stops: &mut LaneStops<RhsFailure, L>,
    ) {
        let isa = self.isa;
        isa.run(RhsKernel {
            sys: self,
            t,
            y,
            dy,
            stops,
        });
    }
    #[inline(always)]
    fn run_kernel<F: Kernel>(kernel: F) -> F::Output {
        Isa::detect().run(kernel)
    }
}

/// One evaluation of [`LaneEl`] as a kernel for [`Isa::run`].
struct RhsKernel<'s, 'a, C: Chain, T: Task + ?Sized, K: Metric, const L: usize> {
    sys: &'s mut LaneEl<'a, C, T, K>,
    t: f64,
    y: &'s [[f64; L]],
    dy: &'s mut [[f64; L]],
    stops: &'s mut LaneStops<RhsFailure, L>,
}

impl<C: Chain, T: Task + ?Sized, K: Metric, const L: usize> Kernel
    for RhsKernel<'_, '_, C, T, K, L>
{
    type Output = ();
    #[inline(always)]
    fn run(self) {
        self.sys.rhs_in(self.t, self.y, self.dy, self.stops);
    }
    #[inline(always)]
    fn run_as_compiled(self) {
        self.sys
            .rhs_as_compiled(self.t, self.y, self.dy, self.stops);
    }
}

impl<C: Chain, T: Task + ?Sized, K: Metric> LaneEl<'_, C, T, K> {
    /// [`LaneSystem::rhs`] as compiled, in a function of its own.
    #[inline(never)]
    fn rhs_as_compiled<const L: usize>(
        &mut self,
        t: f64,
        y: &[[f64; L]],
        dy: &mut [[f64; L]],
        stops: &mut LaneStops<RhsFailure, L>,
    ) {
        self.rhs_in(t, y, dy, stops);
    }

    /// [`LaneSystem::rhs`], inlined into the instruction set's kernel.
    #[inline(always)]
    fn rhs_in<const L: usize>(
        &mut self,
        t: f64,
        y: &[[f64; L]],
        dy: &mut [[f64; L]],
        stops: &mut LaneStops<RhsFailure, L>,
    ) {
        let n = self.el.chain().dof();
        let mut q = [Lanes::<L>::splat(0.0); MAX_DOF];
        let mut qd = q;
        for i in 0..n {
            q[i] = Lanes(y[i]);
            qd[i] = Lanes(y[n + i]);
        }
        if let Some((qdd, rdot)) = self.el.accel_in(t, &q[..n], &qd[..n]) {
            for i in 0..n {
                dy[i] = y[n + i];
                dy[n + i] = qdd[i].0;
            }
            dy[2 * n] = rdot.0;
            return;
        }
        // some lane failed the regularity test: each live lane alone
        for l in 0..L {
            if !stops.live(l) {
                continue;
            }
            let (mut ql, mut qdl) = ([0.0; MAX_DOF], [0.0; MAX_DOF]);
            for i in 0..n {
                ql[i] = y[i][l];
                qdl[i] = y[n + i][l];
            }
            match self.el.accel(t, &ql[..n], &qdl[..n]) {
                Some((qdd, rdot)) => {
                    for i in 0..n {
                        dy[i][l] = qdl[i];
                        dy[n + i][l] = qdd[i];
                    }
                    dy[2 * n][l] = rdot;
                }
                None => stops.stop(l, self.el.failure_at(t, &ql[..n])),
            }
        }
    }
}

/// Whether shots of this problem can go in lanes.
pub(crate) fn lanes_apply<C: Chain, T: Task, K: Metric>(problem: &Problem<C, T, K>) -> bool {
    problem.cost().posture().is_none()
}

/// One shot per μ (each of length n − m) from the problem's start with
/// [`Problem::sampling_method`], [`LANES`] at a time in lock-step (one by one
/// when the cost has a posture term), in the order of `mus`. Each result is a
/// single shot's to the integrator's tolerance; a failed one is the single
/// shot's error exactly.
pub fn shoot_lanes<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    mus: &[&[f64]],
) -> Vec<Result<Shot, PeriodicError>> {
    let method = problem.sampling_method();
    if !lanes_apply(problem) {
        return mus
            .iter()
            .map(|mu| shoot_by(problem, problem.start(), mu, ShotOptions::default(), method))
            .collect();
    }
    mus.chunks(LANES)
        .flat_map(|c| batch::<C, T, K, LANES>(problem, c, method))
        .collect()
}

/// At most L shots in one lock-step solve.
fn batch<C: Chain, T: Task, K: Metric, const L: usize>(
    problem: &Problem<C, T, K>,
    mus: &[&[f64]],
    method: Method,
) -> Vec<Result<Shot, PeriodicError>> {
    let start = problem.start();
    let n = problem.chain().dof();
    let single = |mu: &[f64]| shoot_by(problem, start, mu, ShotOptions::default(), method);
    // a bad μ is its own (single-shot) error; its lane repeats a good one
    let Some(good) = mus.iter().position(|mu| problem.check_mu(mu).is_ok()) else {
        return mus.iter().map(|mu| single(mu)).collect();
    };
    let lane_mu = |l: usize| match mus.get(l) {
        Some(mu) if problem.check_mu(mu).is_ok() => *mu,
        _ => mus[good],
    };
    let qd0: Vec<_> = (0..L).map(|l| start.initial_velocity(lane_mu(l))).collect();
    let mut y = vec![[0.0; L]; 2 * n + 1];
    for l in 0..L {
        for i in 0..n {
            y[i][l] = start.q0()[i];
            y[n + i][l] = qd0[l][i];
        }
    }
    let run = problem.chain().with_twin(Run {
        problem,
        method,
        y: &mut y,
    });
    let mut out = Vec::with_capacity(mus.len());
    for (l, mu) in mus.iter().enumerate() {
        let shot = match &run {
            Ok(r) if r.lanes[l].is_ok() && problem.check_mu(mu).is_ok() => {
                let yl: Vec<f64> = y.iter().map(|row| row[l]).collect();
                Ok(measure(start, mu, &qd0[l][..n], &yl, r.stats, None))
            }
            _ => single(mu),
        };
        out.push(shot);
    }
    out
}

/// The lock-step solve on the chain's fastest twin.
struct Run<'a, C: Chain, T: Task, K: Metric, const L: usize> {
    problem: &'a Problem<C, T, K>,
    method: Method,
    y: &'a mut [[f64; L]],
}

impl<C: Chain, T: Task, K: Metric, const L: usize> ChainVisitor for Run<'_, C, T, K, L> {
    type Out = Result<LaneRun<RhsFailure, L>, OdeError<RhsFailure>>;
    fn visit<C2: Chain>(self, chain: &C2) -> Self::Out {
        let p = self.problem;
        let mut sys = LaneEl {
            el: EulerLagrange::new(chain, p.task(), p.cost()),
            isa: Isa::detect(),
        };
        let mut int = LaneIntegrator::<L>::new(self.method, self.y.len());
        // piece by piece (the task's knots), one step budget for the period
        let opts = p.ode_options();
        let mut run: Option<LaneRun<RhsFailure, L>> = None;
        for (t0, t1) in crate::task::intervals(p.task(), self.method) {
            let mut o = opts.clone();
            if let Some(r) = &run {
                o.max_steps = opts
                    .max_steps
                    .saturating_sub(r.stats.accepted + r.stats.rejected);
            }
            let piece = match int.integrate(&mut sys, t0, self.y, t1, &o) {
                Err(OdeError::StepBudget { t, .. }) => {
                    return Err(OdeError::StepBudget {
                        t,
                        max_steps: opts.max_steps,
                    });
                }
                other => other?,
            };
            let r = match run {
                None => piece,
                Some(mut r) => {
                    r.stats += piece.stats;
                    // a lane that failed on an earlier piece keeps that failure
                    for (l, res) in piece.lanes.into_iter().enumerate() {
                        if r.lanes[l].is_ok() {
                            r.lanes[l] = res;
                        }
                    }
                    r
                }
            };
            // a failed lane goes on as a copy of a live one (the same error
            // estimate, so it does not drag the shared steps; its result is
            // not read); none live: the period is over for every lane
            let Some(live) = r.lanes.iter().position(|x| x.is_ok()) else {
                run = Some(r);
                break;
            };
            for l in 0..L {
                if r.lanes[l].is_err() {
                    for row in self.y.iter_mut() {
                        row[l] = row[live];
                    }
                }
            }
            run = Some(r);
        }
        Ok(run.expect("a period has at least one piece"))
    }
}
