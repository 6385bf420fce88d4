//! Observers of a motion: the winding of (θ2, θ3), path integrals over the
//! dense output, and samples of the trajectory.

use crate::integrate::integrate_state;
use crate::{Metric, PeriodicError, Problem, Task};
use cyclik_kinematics::{Chain, MAX_DOF};
use cyclik_ode::{Observer, StepView};
use std::f64::consts::TAU;

/// Counts the turns of (q_a, q_b) about (0, 0) from the dense output (the
/// paper's (θ2, θ3): [`cyclik_kinematics::Chain::winding_joints`]): the
/// angle is unwrapped over sub-samples of each step, fine enough that no
/// sample pair spans half a turn unless the path passes within round-off of
/// (0, 0).
pub struct WindingCounter {
    joints: (usize, usize),
    last: Option<f64>,
    total: f64,
}

impl WindingCounter {
    const SUB: usize = 8;

    /// A counter for the angles of joints `a` and `b` (0-based).
    pub fn new(a: usize, b: usize) -> Self {
        Self {
            joints: (a, b),
            last: None,
            total: 0.0,
        }
    }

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
            self.push(s.y_old[self.joints.0], s.y_old[self.joints.1]);
        }
        let mut buf = [0.0; 2 * MAX_DOF + 1];
        let dim = s.y.len().min(buf.len());
        for k in 1..=Self::SUB {
            let t = s.t_old + (s.t - s.t_old) * k as f64 / Self::SUB as f64;
            if s.interpolate(t, &mut buf[..dim]) {
                self.push(buf[self.joints.0], buf[self.joints.1]);
            } else {
                self.push(s.y[self.joints.0], s.y[self.joints.1]);
            }
        }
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
pub fn path_integral<C: Chain, T: Task, K: Metric, F: FnMut(f64, &[f64], &[f64]) -> f64>(
    problem: &Problem<C, T, K>,
    mu: &[f64],
    f: F,
) -> Result<f64, PeriodicError> {
    problem.check_mu(mu)?;
    let n = problem.chain().dof();
    let mut obs = PathIntegral::new(n, f);
    integrate_state(problem, &mut initial_state(problem, mu), 0, &mut obs)?;
    Ok(obs.value)
}

/// The state (q, q̇, r) at the given times (ascending, within the period) of the
/// motion that starts with μ, from the dense output.
pub fn trajectory<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    mu: &[f64],
    times: &[f64],
) -> Result<Vec<Vec<f64>>, PeriodicError> {
    problem.check_mu(mu)?;
    let mut sampler = cyclik_ode::Sampler::new(times.to_vec());
    let mut y = initial_state(problem, mu);
    integrate_state(problem, &mut y, 0, &mut sampler)?;
    let mut out = sampler.values;
    // times past the last step's end (round-off at t1) take the final state
    out.resize(times.len(), y);
    Ok(out)
}

/// (q0, q̇0 for μ, 0).
fn initial_state<C: Chain, T: Task, K: Metric>(problem: &Problem<C, T, K>, mu: &[f64]) -> Vec<f64> {
    let n = problem.chain().dof();
    let qd0 = problem.start().initial_velocity(mu);
    let mut y = vec![0.0; 2 * n + 1];
    y[..n].copy_from_slice(problem.start().q0());
    y[n..2 * n].copy_from_slice(&qd0[..n]);
    y
}
