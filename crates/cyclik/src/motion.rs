//! A motion sampled: (t, q, q̇, q̈, x) at given times, the one sampler of
//! trajectory files, the controller message and Python's
//! `Solution.trajectory`.

use crate::{Algorithms, Error, SpecProblem};
use cyclik_kinematics::{Chain, manipulability};
use cyclik_periodic::{LimitArc, PeriodicError};

/// One state of a motion and what follows from it.
#[derive(Clone, Debug, PartialEq)]
pub struct MotionSample {
    /// the time in the cycle
    pub t: f64,
    /// q
    pub q: Vec<f64>,
    /// q̇
    pub qd: Vec<f64>,
    /// q̈ of the Euler–Lagrange equation
    pub qdd: Vec<f64>,
    /// the task point x = f(q) (m values; a pose task's orientation as a
    /// rotation vector)
    pub x: Vec<f64>,
}

impl MotionSample {
    /// The joint state of the sample, for a [`crate::JointTrajectory`].
    pub fn joint(&self) -> crate::JointSample<'_> {
        crate::JointSample {
            t: self.t,
            q: &self.q,
            qd: &self.qd,
            qdd: &self.qdd,
        }
    }
}

/// The motion of `p` from its start with μ at the ascending `times` in
/// [0, T].
pub fn sample_motion(
    p: &SpecProblem,
    mu: &[f64],
    times: &[f64],
) -> Result<Vec<MotionSample>, PeriodicError> {
    sample_motion_with(p, mu, &[], times)
}

/// [`sample_motion`] of a motion with arcs on the joint limits (a result of
/// [`Algorithms::solve_within`]; none: the free motion).
pub fn sample_motion_with(
    p: &SpecProblem,
    mu: &[f64],
    arcs: &[LimitArc],
    times: &[f64],
) -> Result<Vec<MotionSample>, PeriodicError> {
    let n = p.chain().dof();
    let states = if arcs.is_empty() {
        p.trajectory(mu, times)?
    } else {
        p.trajectory_within(mu, arcs, times)?
    };
    samples_at_with(
        p,
        arcs,
        times
            .iter()
            .zip(&states)
            .map(|(&t, y)| (t, &y[..n], &y[n..2 * n])),
    )
}

/// The samples of given states (t, q, q̇) of `p`'s motion: q̈ from the
/// Euler–Lagrange equation, x from the chain; a singular posture is
/// [`PeriodicError::SingularOnPath`].
pub fn samples_at<'s>(
    p: &SpecProblem,
    states: impl Iterator<Item = (f64, &'s [f64], &'s [f64])>,
) -> Result<Vec<MotionSample>, PeriodicError> {
    samples_at_with(p, &[], states)
}

/// [`samples_at`] of a motion with arcs on the joint limits: q̈ with the
/// joints resting on a limit held.
pub fn samples_at_with<'s>(
    p: &SpecProblem,
    arcs: &[LimitArc],
    states: impl Iterator<Item = (f64, &'s [f64], &'s [f64])>,
) -> Result<Vec<MotionSample>, PeriodicError> {
    let (n, m) = (p.chain().dof(), p.chain().task_dim());
    let mut out = Vec::with_capacity(states.size_hint().0);
    for (t, q, qd) in states {
        let qdd = if arcs.is_empty() {
            p.acceleration(t, q, qd).map(|a| a.0)
        } else {
            p.accel_within(arcs, t, q, qd)
        };
        let Some(qdd) = qdd else {
            return Err(PeriodicError::SingularOnPath {
                t,
                q: q.to_vec(),
                w: manipulability(&p.chain().jacobian(q)),
            });
        };
        let x = p.chain().forward(q);
        out.push(MotionSample {
            t,
            q: q.to_vec(),
            qd: qd.to_vec(),
            qdd: qdd[..n].to_vec(),
            x: x[..m].to_vec(),
        });
    }
    Ok(out)
}

/// Most samples of one period (1e7, [`sample_intervals`]).
pub(crate) const MAX_SAMPLES: f64 = 1e7;

/// The equal intervals of one period for `rate` samples per unit time
/// (`None`: 100 a period; at least 1): bad input when the rate is not
/// positive and finite or gives more than 1e7 samples.
pub fn sample_intervals(period: f64, rate: Option<f64>) -> Result<usize, Error> {
    let Some(r) = rate else {
        return Ok(100);
    };
    let k = (r * period).round();
    if !(r > 0.0 && r.is_finite() && k <= MAX_SAMPLES) {
        return Err(Error::BadInput {
            what: "rate",
            message: format!(
                "{} Hz is not a positive rate giving at most {MAX_SAMPLES:e} samples over the period {}: give a smaller positive rate",
                cyclik_periodic::human(r),
                cyclik_periodic::human(period)
            ),
        });
    }
    Ok(k.max(1.0) as usize)
}

/// Time i of `k` equal intervals of the period (t = T exactly at i = k).
pub fn sample_time(period: f64, k: usize, i: usize) -> f64 {
    if i == k {
        period
    } else {
        period * i as f64 / k as f64
    }
}

/// The sample times of one period, t = 0 and t = T included
/// ([`sample_intervals`]).
pub fn sample_times(period: f64, rate: Option<f64>) -> Result<Vec<f64>, Error> {
    let k = sample_intervals(period, rate)?;
    Ok((0..=k).map(|i| sample_time(period, k, i)).collect())
}
