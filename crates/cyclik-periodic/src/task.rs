//! Cyclic tasks: the path x(t) the tip must follow, with ẋ and ẍ.

use crate::PeriodicError;
use cyclik_kinematics::{MAX_TASK, TaskVector};
use std::f64::consts::TAU;

/// A periodic task path x(t) ∈ Rᵐ with x(t + T) = x(t).
pub trait Task: Send + Sync {
    /// Task dimension m.
    fn dim(&self) -> usize;
    /// Period T.
    fn period(&self) -> f64;
    /// x(t), ẋ(t), ẍ(t).
    fn eval(&self, t: f64) -> (TaskVector, TaskVector, TaskVector);
    /// The number of equal pieces of the period at whose ends x may be
    /// less smooth than C³ (a spline's knots, where its third derivative
    /// jumps): the adaptive integrators stop at each, so that no step
    /// straddles a kink its error estimate would miss. Default: 1, one
    /// smooth period.
    fn pieces(&self) -> usize {
        1
    }
}

/// The intervals one period of `task` is integrated over: its
/// [`Task::pieces`] for an adaptive method, the whole period for a fixed
/// number of steps (which its caller chose for the whole period).
pub(crate) fn intervals(
    task: &(impl Task + ?Sized),
    method: cyclik_ode::Method,
) -> impl Iterator<Item = (f64, f64)> {
    let period = task.period();
    let k = match method {
        cyclik_ode::Method::Rk4 { .. } => 1,
        _ => task.pieces().max(1),
    };
    (0..k).map(move |i| {
        let end = if i + 1 == k {
            period
        } else {
            period * (i + 1) as f64 / k as f64
        };
        (period * i as f64 / k as f64, end)
    })
}

/// Integrates over `[from, to]` (any span of time, over one period or
/// many) piece by piece ([`intervals`] of each period it crosses):
/// `one(t0, t1, opts)` integrates one piece, with the step budget that the
/// earlier pieces left of `opts.max_steps` (the budget is the whole span's;
/// running out is [`cyclik_ode::OdeError::StepBudget`] naming it).
pub(crate) fn over_pieces<E>(
    task: &(impl Task + ?Sized),
    method: cyclik_ode::Method,
    (from, to): (f64, f64),
    opts: &cyclik_ode::Options,
    mut one: impl FnMut(
        f64,
        f64,
        &cyclik_ode::Options,
    ) -> Result<cyclik_ode::Stats, cyclik_ode::OdeError<E>>,
) -> Result<cyclik_ode::Stats, cyclik_ode::OdeError<E>> {
    use cyclik_ode::OdeError;
    let period = task.period();
    let mut stats = cyclik_ode::Stats::default();
    // a piece shorter than this is round-off of the cycle arithmetic
    let least = 1e-12 * period;
    let mut k = (from / period).floor().max(0.0);
    loop {
        let base = k * period;
        for (a, b) in intervals(task, method) {
            let (t0, t1) = ((base + a).max(from), (base + b).min(to));
            if !(t1 - t0 > least) {
                continue;
            }
            let mut o = opts.clone();
            o.max_steps = opts
                .max_steps
                .saturating_sub(stats.accepted + stats.rejected);
            match one(t0, t1, &o) {
                Ok(s) => stats += s,
                Err(OdeError::StepBudget { t, .. }) => {
                    return Err(OdeError::StepBudget {
                        t,
                        max_steps: opts.max_steps,
                    });
                }
                Err(e) => return Err(e),
            }
        }
        k += 1.0;
        if !(k * period < to - least) {
            break;
        }
    }
    Ok(stats)
}

/// The paper's circle (Task 1, eq. 26, about any centre): x(t) = (CX − R cos(2πt/T), CY − R sin(2πt/T)),
/// counter-clockwise from (CX − R, CY).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Circle {
    center: [f64; 2],
    radius: f64,
    period: f64,
}

impl Circle {
    /// A circle; the radius and the period must be finite and positive, the
    /// centre finite.
    pub fn new(center: [f64; 2], radius: f64, period: f64) -> Result<Self, PeriodicError> {
        positive("circle radius", radius)?;
        positive("period", period)?;
        finite("circle centre", center[0])?;
        finite("circle centre", center[1])?;
        Ok(Self {
            center,
            radius,
            period,
        })
    }

    /// Task 1 of the paper (eq. 26): centre (6, 0), radius 1, period 1.
    pub fn paper() -> Self {
        Self {
            center: [6.0, 0.0],
            radius: 1.0,
            period: 1.0,
        }
    }

    /// The centre.
    pub fn center(&self) -> [f64; 2] {
        self.center
    }

    /// The radius.
    pub fn radius(&self) -> f64 {
        self.radius
    }
}

impl Task for Circle {
    fn dim(&self) -> usize {
        2
    }
    fn period(&self) -> f64 {
        self.period
    }
    /// The ellipse with equal semi-axes.
    #[inline(always)]
    fn eval(&self, t: f64) -> (TaskVector, TaskVector, TaskVector) {
        Ellipse {
            center: self.center,
            a: self.radius,
            b: self.radius,
            period: self.period,
        }
        .eval(t)
    }
}

/// An ellipse with semi-axes a (along x) and b (along y):
/// x(t) = (CX − a cos(2πt/T), CY − b sin(2πt/T)), from (CX − a, CY).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ellipse {
    center: [f64; 2],
    a: f64,
    b: f64,
    period: f64,
}

impl Ellipse {
    /// An ellipse; semi-axes and period finite and positive, the centre finite.
    pub fn new(center: [f64; 2], a: f64, b: f64, period: f64) -> Result<Self, PeriodicError> {
        positive("ellipse semi-axis a", a)?;
        positive("ellipse semi-axis b", b)?;
        positive("period", period)?;
        finite("ellipse centre", center[0])?;
        finite("ellipse centre", center[1])?;
        Ok(Self {
            center,
            a,
            b,
            period,
        })
    }

    /// The centre.
    pub fn center(&self) -> [f64; 2] {
        self.center
    }

    /// The semi-axes (a, b).
    pub fn semi_axes(&self) -> (f64, f64) {
        (self.a, self.b)
    }
}

impl Task for Ellipse {
    fn dim(&self) -> usize {
        2
    }
    fn period(&self) -> f64 {
        self.period
    }
    #[inline(always)]
    fn eval(&self, t: f64) -> (TaskVector, TaskVector, TaskVector) {
        let w = TAU / self.period;
        let (s, c) = cyclik_kinematics::sin_cos(w * t);
        let mut x = [0.0; MAX_TASK];
        let mut v = [0.0; MAX_TASK];
        let mut acc = [0.0; MAX_TASK];
        x[0] = self.center[0] - self.a * c;
        x[1] = self.center[1] - self.b * s;
        v[0] = self.a * w * s;
        v[1] = -self.b * w * c;
        acc[0] = self.a * w * w * c;
        acc[1] = self.b * w * w * s;
        (x, v, acc)
    }
}

/// Fails unless `value` is finite and positive.
pub fn positive(what: &'static str, value: f64) -> Result<(), PeriodicError> {
    if !(value.is_finite() && value > 0.0) {
        return Err(PeriodicError::BadValue {
            what,
            value,
            want: "finite and positive",
        });
    }
    Ok(())
}

/// Fails unless `value` is finite.
pub fn finite(what: &'static str, value: f64) -> Result<(), PeriodicError> {
    if !value.is_finite() {
        return Err(PeriodicError::BadValue {
            what,
            value,
            want: "finite",
        });
    }
    Ok(())
}
