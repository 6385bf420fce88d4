//! One shot: integrate the Euler–Lagrange equation over a period from
//! q̇(t0) = J⁺ẋ(t0) − Nμ and measure how far the arm is from home (eq. 20, 21).

use crate::integrate::{integrate_sensitive, integrate_state_by};
use crate::observe::WindingCounter;
use crate::{Metric, PeriodicError, Problem, Start, Task};
use cyclik_kinematics::{Chain, MAX_DOF, Vector};
use cyclik_ode::{NoObserver, Stats};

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

/// One shot for μ (length n − m) from the problem's start: e, H, Nᵀe, the
/// cost and the velocity mismatch.
pub fn shoot<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    mu: &[f64],
    opts: ShotOptions,
) -> Result<Shot, PeriodicError> {
    shoot_from(problem, problem.start(), mu, opts)
}

/// [`shoot`] from another start of the same problem.
pub fn shoot_from<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    start: &Start,
    mu: &[f64],
    opts: ShotOptions,
) -> Result<Shot, PeriodicError> {
    shoot_by(problem, start, mu, opts, problem.method())
}

/// [`shoot_from`] with another method than the problem's.
pub(crate) fn shoot_by<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    start: &Start,
    mu: &[f64],
    opts: ShotOptions,
    method: cyclik_ode::Method,
) -> Result<Shot, PeriodicError> {
    problem.check_mu(mu)?;
    let n = problem.chain().dof();
    let qd0 = start.initial_velocity(mu);
    let mut y = vec![0.0; 2 * n + 1];
    y[..n].copy_from_slice(start.q0());
    y[n..2 * n].copy_from_slice(&qd0[..n]);
    let pair = problem.chain().winding_joints().filter(|_| opts.winding);
    let (stats, winding) = if let Some((a, b)) = pair {
        let mut w = WindingCounter::new(a, b);
        let s = integrate_state_by(problem, method, &mut y, 0, &mut w)?;
        (s, Some(w.turns()))
    } else {
        (
            integrate_state_by(problem, method, &mut y, 0, &mut NoObserver)?,
            None,
        )
    };
    Ok(measure(start, mu, &qd0[..n], &y, stats, winding))
}

/// A shot with the sensitivities of the end state to μ.
#[derive(Clone, Debug, PartialEq)]
pub struct SensitiveShot {
    /// the shot
    pub shot: Shot,
    /// ∂q(t1)/∂μ_c for each c
    pub dq1: Vec<Vector>,
    /// ∂q̇(t1)/∂μ_c for each c
    pub dqd1: Vec<Vector>,
}

/// A shot for μ with ∂q(t1)/∂μ and ∂q̇(t1)/∂μ (initial tangents δq = 0,
/// δq̇ = −N_c for each column c of N).
pub fn shoot_sensitive<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    start: &Start,
    mu: &[f64],
) -> Result<SensitiveShot, PeriodicError> {
    problem.check_mu(mu)?;
    let n = problem.chain().dof();
    let qd0 = start.initial_velocity(mu);
    let dirs: Vec<(Vector, Vector)> = (0..problem.redundancy())
        .map(|c| {
            let mut d = [0.0; MAX_DOF];
            for i in 0..n {
                d[i] = -start.null().cols[c][i];
            }
            ([0.0; MAX_DOF], d)
        })
        .collect();
    let (y, tangents, stats) = integrate_sensitive(problem, start.q0(), &qd0, &dirs)?;
    Ok(SensitiveShot {
        shot: measure(start, mu, &qd0[..n], &y, stats, None),
        dq1: tangents.iter().map(|t| t.0).collect(),
        dqd1: tangents.iter().map(|t| t.1).collect(),
    })
}

/// The shot's measures from the end state y = (q(t1), q̇(t1), r).
pub(crate) fn measure(
    start: &Start,
    mu: &[f64],
    qd0: &[f64],
    y: &[f64],
    stats: Stats,
    winding: Option<i64>,
) -> Shot {
    let q0 = start.q0();
    let n = q0.len();
    let e: Vec<f64> = (0..n).map(|i| y[i] - q0[i]).collect();
    let nte = start.null().mul_t(&e)[..start.null().dim].to_vec();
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
