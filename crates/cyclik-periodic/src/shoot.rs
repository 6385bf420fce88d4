//! One shot: integrate the Euler–Lagrange equation over a period from
//! q̇(t0) = J⁺ẋ(t0) − Nμ and measure how far the arm is from home (eq. 20, 21).

use crate::rhs::{ChainVisitor, EulerLagrange, with_fast_chain};
use crate::task::Task;
use crate::{PeriodicError, Problem};
use cyclik_kinematics::{Chain, MAX_DOF, Vector};
use cyclik_ode::{Integrator, Method, NoObserver, Observer, Stats, StepView};
use std::f64::consts::TAU;

/// What one shot measured.
#[derive(Clone, Debug, PartialEq)]
pub struct Shot {
    /// the null-space parameter μ (length n − m)
    pub mu: Vec<f64>,
    /// q(t0), the projected start posture
    pub q0: Vec<f64>,
    /// q̇(t0) = J⁺ẋ(t0) − Nμ: basis-free
    pub qd0: Vec<f64>,
    /// q(t1)
    pub q1: Vec<f64>,
    /// q̇(t1)
    pub qd1: Vec<f64>,
    /// e = q(t1) − q(t0) (eq. 21)
    pub e: Vec<f64>,
    /// Nᵀe, the reduced gradient of H (eq. 23)
    pub nte: Vec<f64>,
    /// H = ½‖e‖² (eq. 20)
    pub h: f64,
    /// the cost r = ∫p dt over the period
    pub cost: f64,
    /// q̇(t1) − q̇(t0)
    pub qd_mismatch: Vec<f64>,
    /// turns of (θ2, θ3) about (0, 0) for 3-link arms, when asked for
    pub winding: Option<i64>,
    /// integrator statistics
    pub stats: Stats,
}

/// What a shot should record besides the end state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ShotOptions {
    /// count the winding of (θ2, θ3) about (0, 0) (3-link arms; needs dense output)
    pub winding: bool,
}

/// Counts the turns of (θ2, θ3) about (0, 0) from the dense output: the angle
/// is unwrapped over sub-samples of each step, fine enough that no sample
/// pair spans half a turn unless the path passes within round-off of (0, 0).
#[derive(Default)]
pub struct WindingCounter {
    last: Option<f64>,
    total: f64,
}

impl WindingCounter {
    const SUB: usize = 8;

    fn push(&mut self, th2: f64, th3: f64) {
        let a = th3.atan2(th2);
        if let Some(prev) = self.last {
            let mut d = a - prev;
            if d > std::f64::consts::PI {
                d -= TAU;
            } else if d < -std::f64::consts::PI {
                d += TAU;
            }
            self.total += d;
        }
        self.last = Some(a);
    }

    /// Whole turns so far (rounded).
    pub fn turns(&self) -> i64 {
        (self.total / TAU).round() as i64
    }
}

impl Observer for WindingCounter {
    fn wants_dense(&self) -> bool {
        true
    }
    fn step(&mut self, s: &StepView<'_>) {
        if self.last.is_none() {
            self.push(s.y_old[1], s.y_old[2]);
        }
        let mut buf = [0.0; 2 * MAX_DOF + 1];
        let dim = s.y.len().min(buf.len());
        for k in 1..=Self::SUB {
            let t = s.t_old + (s.t - s.t_old) * k as f64 / Self::SUB as f64;
            if s.interpolate(t, &mut buf[..dim]) {
                self.push(buf[1], buf[2]);
            } else {
                self.push(s.y[1], s.y[2]);
            }
        }
    }
}

/// Integrates one period from q0 with q̇(t0) = J⁺ẋ(t0) − Nμ (DOP853 at the
/// problem's tolerance), observing every accepted step with `obs`.
pub fn integrate_from<C: Chain, O: Observer + ?Sized>(
    problem: &Problem<C>,
    q0: &[f64],
    qd0: &[f64],
    obs: &mut O,
) -> Result<(Vec<f64>, Stats), PeriodicError> {
    let n = problem.chain.dof();
    let mut y = vec![0.0; 2 * n + 1];
    y[..n].copy_from_slice(&q0[..n]);
    y[n..2 * n].copy_from_slice(&qd0[..n]);
    let stats = integrate_state(problem, &mut y, 0, obs)?;
    Ok((y, stats))
}

/// Integrates the state y = (q, q̇, r, k tangent pairs) over one period, on the
/// fastest twin of the chain ([`with_fast_chain`]); a failure names the
/// singular posture when the right-hand side met one.
pub(crate) fn integrate_state<C: Chain, O: Observer + ?Sized>(
    problem: &Problem<C>,
    y: &mut [f64],
    k: usize,
    obs: &mut O,
) -> Result<Stats, PeriodicError> {
    struct Run<'a, C: Chain, O: Observer + ?Sized> {
        problem: &'a Problem<C>,
        y: &'a mut [f64],
        k: usize,
        obs: &'a mut O,
    }
    impl<C: Chain, O: Observer + ?Sized> ChainVisitor for Run<'_, C, O> {
        type Out = Result<Stats, cyclik_ode::OdeError<crate::RhsFailure>>;
        fn visit<C2: Chain>(self, chain: &C2) -> Self::Out {
            let p = self.problem;
            let el = EulerLagrange::new(chain, &p.path, &p.cost);
            // with k = 0 this is the plain Euler–Lagrange system
            let mut sys = crate::Variational::new(el, self.k);
            let mut int = Integrator::new(Method::Dop853, self.y.len());
            int.integrate(
                &mut sys,
                0.0,
                self.y,
                p.path.period(),
                &p.ode_options(),
                self.obs,
            )
        }
    }
    let n = problem.chain.dof();
    with_fast_chain(&problem.chain, Run { problem, y, k, obs })
        .map_err(|e| crate::rhs::shot_error(e, n))
}

/// One shot for μ (length n − m): e, H, Nᵀe, the cost and the velocity mismatch.
pub fn shoot<C: Chain>(
    problem: &Problem<C>,
    mu: &[f64],
    opts: ShotOptions,
) -> Result<Shot, PeriodicError> {
    problem.check_mu(mu)?;
    let n = problem.chain.dof();
    let q0: Vector = problem.start.q0;
    let qd0 = problem.initial_velocity(mu);
    let (y, stats, winding) = if opts.winding && n == 3 {
        let mut w = WindingCounter::default();
        let (y, s) = integrate_from(problem, &q0, &qd0, &mut w)?;
        (y, s, Some(w.turns()))
    } else {
        let (y, s) = integrate_from(problem, &q0, &qd0, &mut NoObserver)?;
        (y, s, None)
    };
    Ok(measure(
        problem,
        mu,
        &q0[..n],
        &qd0[..n],
        &y,
        stats,
        winding,
    ))
}

pub(crate) fn measure<C: Chain>(
    problem: &Problem<C>,
    mu: &[f64],
    q0: &[f64],
    qd0: &[f64],
    y: &[f64],
    stats: Stats,
    winding: Option<i64>,
) -> Shot {
    let n = problem.chain.dof();
    let e: Vec<f64> = (0..n).map(|i| y[i] - q0[i]).collect();
    let nte = problem.start.null.mul_t(&e)[..problem.redundancy()].to_vec();
    Shot {
        mu: mu.to_vec(),
        q0: q0.to_vec(),
        qd0: qd0.to_vec(),
        q1: y[..n].to_vec(),
        qd1: y[n..2 * n].to_vec(),
        h: 0.5 * e.iter().map(|v| v * v).sum::<f64>(),
        e,
        nte,
        cost: y[2 * n],
        qd_mismatch: (0..n).map(|i| y[n + i] - qd0[i]).collect(),
        winding,
        stats,
    }
}

/// Gauss–Legendre quadrature over the dense output of each accepted step, of
/// an integrand of (t, q, q̇). Five nodes per step: exact for polynomials of
/// degree 9, beyond the 7th-order continuous extension of DOP853.
pub struct PathIntegral<F: FnMut(f64, &[f64], &[f64]) -> f64> {
    n: usize,
    f: F,
    /// the integral so far
    pub value: f64,
}

impl<F: FnMut(f64, &[f64], &[f64]) -> f64> PathIntegral<F> {
    /// Integrates `f(t, q, q̇)` for a chain of n joints.
    pub fn new(n: usize, f: F) -> Self {
        Self { n, f, value: 0.0 }
    }
}

const GL5_X: [f64; 5] = [
    -0.906_179_845_938_664,
    -0.538_469_310_105_683_1,
    0.0,
    0.538_469_310_105_683_1,
    0.906_179_845_938_664,
];
const GL5_W: [f64; 5] = [
    0.236_926_885_056_189_08,
    0.478_628_670_499_366_47,
    0.568_888_888_888_888_9,
    0.478_628_670_499_366_47,
    0.236_926_885_056_189_08,
];

impl<F: FnMut(f64, &[f64], &[f64]) -> f64> Observer for PathIntegral<F> {
    fn wants_dense(&self) -> bool {
        true
    }
    fn step(&mut self, s: &StepView<'_>) {
        let n = self.n;
        let half = 0.5 * (s.t - s.t_old);
        let mid = 0.5 * (s.t + s.t_old);
        let mut buf = [0.0; 2 * MAX_DOF + 1];
        let dim = s.y.len().min(buf.len());
        let mut acc = 0.0;
        for k in 0..5 {
            let t = mid + half * GL5_X[k];
            s.interpolate(t, &mut buf[..dim]);
            acc += GL5_W[k] * (self.f)(t, &buf[..n], &buf[n..2 * n]);
        }
        self.value += half * acc;
    }
}

/// ∫ f(t, q, q̇) dt over one period of the motion that starts with μ.
pub fn path_integral<C: Chain, F: FnMut(f64, &[f64], &[f64]) -> f64>(
    problem: &Problem<C>,
    mu: &[f64],
    f: F,
) -> Result<f64, PeriodicError> {
    let n = problem.chain.dof();
    let qd0 = problem.initial_velocity(mu);
    let mut obs = PathIntegral::new(n, f);
    integrate_from(problem, &problem.start.q0[..n], &qd0[..n], &mut obs)?;
    Ok(obs.value)
}

/// The state (q, q̇, r) at the given times (ascending, within the period) of the
/// motion that starts with μ, from the dense output.
pub fn trajectory<C: Chain>(
    problem: &Problem<C>,
    mu: &[f64],
    times: &[f64],
) -> Result<Vec<Vec<f64>>, PeriodicError> {
    let n = problem.chain.dof();
    let qd0 = problem.initial_velocity(mu);
    let mut sampler = cyclik_ode::Sampler::new(times.to_vec());
    let (y1, _) = integrate_from(problem, &problem.start.q0[..n], &qd0[..n], &mut sampler)?;
    let mut out = sampler.values;
    // times past the last step's end (round-off at t1) take the final state
    out.resize(times.len(), y1);
    Ok(out)
}
