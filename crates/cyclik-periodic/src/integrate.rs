//! Integration of one period, with or without the sensitivities: the one
//! entry every shot goes through.

use crate::rhs::{EulerLagrange, RhsFailure};
use crate::{Metric, PeriodicError, Problem, Task};
use cyclik_kinematics::{Chain, ChainVisitor, Dual, Duals, MAX_DOF, Real, Vector};
use cyclik_ode::{Flow, Integrator, Observer, OdeError, Stats, System};

/// The Euler–Lagrange system with its variational equations: the state is
/// (q, q̇, r) followed by k tangent pairs (δq_c, δq̇_c), each obeying
/// δq̇' = ∂q̈/∂q δq + ∂q̈/∂q̇ δq̇, evaluated exactly by dual numbers. With
/// k = 0 it is the plain Euler–Lagrange system.
pub struct Variational<'a, C: Chain, T: Task + ?Sized, K: Metric> {
    el: EulerLagrange<'a, C, T, K>,
    k: usize,
}

impl<'a, C: Chain, T: Task + ?Sized, K: Metric> Variational<'a, C, T, K> {
    /// The variational system of `el` with `k` tangent directions.
    pub fn new(el: EulerLagrange<'a, C, T, K>, k: usize) -> Self {
        Self { el, k }
    }
}

impl<C: Chain, T: Task + ?Sized, K: Metric> Variational<'_, C, T, K> {
    /// The derivatives of tangent pairs c … c + D − 1 (and of the state
    /// itself when c = 0) from one evaluation in the scalar `R`, which
    /// carries D directions; false at a singular posture. Each part is
    /// what a [`Dual`] seeded with that direction alone gives, bit for bit.
    #[inline(always)]
    fn directions<R: Real, const D: usize>(
        &self,
        t: f64,
        y: &[f64],
        dy: &mut [f64],
        c: usize,
    ) -> bool {
        let n = self.el.chain().dof();
        let base = |d: usize| 2 * n + 1 + 2 * n * (c + d);
        let mut q = [R::zero(); MAX_DOF];
        let mut qd = [R::zero(); MAX_DOF];
        for i in 0..n {
            let dq: [f64; D] = std::array::from_fn(|d| y[base(d) + i]);
            let dqd: [f64; D] = std::array::from_fn(|d| y[base(d) + n + i]);
            q[i] = R::with_tangents(y[i], &dq);
            qd[i] = R::with_tangents(y[n + i], &dqd);
        }
        let Some((qdd, rdot)) = self.el.accel_in(t, &q[..n], &qd[..n]) else {
            return false;
        };
        if c == 0 {
            dy[..n].copy_from_slice(&y[n..2 * n]);
            for i in 0..n {
                dy[n + i] = qdd[i].re();
            }
            dy[2 * n] = rdot.re();
        }
        for d in 0..D {
            let b = base(d);
            dy[b..b + n].copy_from_slice(&y[b + n..b + 2 * n]);
            for i in 0..n {
                dy[b + n + i] = qdd[i].tangent_at(d);
            }
        }
        true
    }
}

impl<C: Chain, T: Task + ?Sized, K: Metric> System for Variational<'_, C, T, K> {
    type Stop = RhsFailure;
    /// the state with no, one or two tangent pairs: a plain shot, a
    /// redundancy-1 Newton step, a fully periodic Newton step (redundancy 1)
    const SIZES: &'static [usize] = if C::FIXED_DOF == 0 {
        &[]
    } else {
        let n = C::FIXED_DOF;
        &[2 * n + 1, 4 * n + 1, 6 * n + 1]
    };
    #[inline]
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Flow<RhsFailure> {
        let n = self.el.chain().dof();
        if self.k == 0 {
            return self.el.rhs(t, y, dy);
        }
        // two directions per evaluation ([`Duals`]), the odd one alone
        let mut c = 0;
        while c < self.k {
            let two = c + 1 < self.k;
            let ok = if two {
                self.directions::<Duals<2>, 2>(t, y, dy, c)
            } else {
                self.directions::<Dual, 1>(t, y, dy, c)
            };
            if !ok {
                return Flow::Stop(self.el.failure_at(t, &y[..n]));
            }
            c += if two { 2 } else { 1 };
        }
        Flow::Continue
    }
}

/// Integrates the state y = (q, q̇, r, k tangent pairs) over one period, on
/// the fastest twin of the chain ([`Chain::with_twin`]), observing every
/// accepted step; a singular posture met on the way is named.
pub fn integrate_state<C: Chain, T: Task, K: Metric, O: Observer + ?Sized>(
    problem: &Problem<C, T, K>,
    y: &mut [f64],
    k: usize,
    obs: &mut O,
) -> Result<Stats, PeriodicError> {
    integrate_state_by(problem, problem.method(), y, k, obs)
}

/// [`integrate_state`] with another method than the problem's.
pub(crate) fn integrate_state_by<C: Chain, T: Task, K: Metric, O: Observer + ?Sized>(
    problem: &Problem<C, T, K>,
    method: cyclik_ode::Method,
    y: &mut [f64],
    k: usize,
    obs: &mut O,
) -> Result<Stats, PeriodicError> {
    struct Run<'a, C: Chain, T: Task, K: Metric, O: Observer + ?Sized> {
        problem: &'a Problem<C, T, K>,
        method: cyclik_ode::Method,
        y: &'a mut [f64],
        k: usize,
        obs: &'a mut O,
    }
    impl<C: Chain, T: Task, K: Metric, O: Observer + ?Sized> ChainVisitor for Run<'_, C, T, K, O> {
        type Out = Result<Stats, OdeError<RhsFailure>>;
        fn visit<C2: Chain>(self, chain: &C2) -> Self::Out {
            let p = self.problem;
            let el = EulerLagrange::new(chain, p.task(), p.cost());
            let mut sys = Variational::new(el, self.k);
            let mut int = Integrator::new(self.method, self.y.len());
            let span = (0.0, p.task().period());
            let (y, obs) = (self.y, self.obs);
            crate::task::over_pieces(
                p.task(),
                self.method,
                span,
                &p.ode_options(),
                |t0, t1, o| int.integrate(&mut sys, t0, y, t1, o, obs),
            )
        }
    }
    let n = problem.chain().dof();
    problem
        .chain()
        .with_twin(Run {
            problem,
            method,
            y,
            k,
            obs,
        })
        .map_err(|e| ode_error(e, n))
}

/// A shot of `n` joints that failed: the singular posture when the system
/// stopped at one, the integrator's own failure otherwise.
pub(crate) fn ode_error(e: OdeError<RhsFailure>, n: usize) -> PeriodicError {
    use cyclik_ode::OdeError as E;
    let source = match e {
        E::Stopped { reason: f, .. } => {
            return PeriodicError::SingularOnPath {
                t: f.t,
                q: f.q[..n].to_vec(),
                w: f.w,
            };
        }
        E::StepSizeUnderflow { t, h } => E::StepSizeUnderflow { t, h },
        E::StepBudget { t, max_steps } => E::StepBudget { t, max_steps },
        E::NonFinite { t } => E::NonFinite { t },
        E::BadOption { what, value } => E::BadOption { what, value },
        E::BadProblem { what } => E::BadProblem { what },
    };
    PeriodicError::Integration { source }
}

/// Integrates one period from (q0, q̇0) together with the tangents
/// (δq0, δq̇0) of `dirs`: the end state y(t1), the tangents at t1 (∂q, ∂q̇),
/// and the integrator's statistics.
pub fn integrate_sensitive<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    q0: &[f64],
    qd0: &[f64],
    dirs: &[(Vector, Vector)],
) -> Result<(Vec<f64>, Vec<(Vector, Vector)>, Stats), PeriodicError> {
    let n = problem.chain().dof();
    let k = dirs.len();
    let mut y = vec![0.0; 2 * n + 1 + 2 * n * k];
    y[..n].copy_from_slice(&q0[..n]);
    y[n..2 * n].copy_from_slice(&qd0[..n]);
    for (c, (dq, dqd)) in dirs.iter().enumerate() {
        let base = 2 * n + 1 + 2 * n * c;
        y[base..base + n].copy_from_slice(&dq[..n]);
        y[base + n..base + 2 * n].copy_from_slice(&dqd[..n]);
    }
    let stats = integrate_state(problem, &mut y, k, &mut cyclik_ode::NoObserver)?;
    let tangents = (0..k)
        .map(|c| {
            let base = 2 * n + 1 + 2 * n * c;
            let (mut a, mut b) = ([0.0; MAX_DOF], [0.0; MAX_DOF]);
            a[..n].copy_from_slice(&y[base..base + n]);
            b[..n].copy_from_slice(&y[base + n..base + 2 * n]);
            (a, b)
        })
        .collect();
    Ok((y, tangents, stats))
}
