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
}

/// The paper's circle (SPEC §5): x(t) = (CX − R cos(2πt/T), CY − R sin(2πt/T)),
/// counter-clockwise from (CX − R, CY).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Circle {
    /// centre
    pub center: [f64; 2],
    /// radius
    pub radius: f64,
    /// period
    pub period: f64,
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
}

impl Task for Circle {
    fn dim(&self) -> usize {
        2
    }
    fn period(&self) -> f64 {
        self.period
    }
    #[inline]
    fn eval(&self, t: f64) -> (TaskVector, TaskVector, TaskVector) {
        let w = TAU / self.period;
        let (s, c) = (w * t).sin_cos();
        let r = self.radius;
        let mut x = [0.0; MAX_TASK];
        let mut v = [0.0; MAX_TASK];
        let mut a = [0.0; MAX_TASK];
        x[0] = self.center[0] - r * c;
        x[1] = self.center[1] - r * s;
        v[0] = r * w * s;
        v[1] = -r * w * c;
        a[0] = r * w * w * c;
        a[1] = r * w * w * s;
        (x, v, a)
    }
}

pub(crate) fn positive(what: &'static str, value: f64) -> Result<(), PeriodicError> {
    if !(value.is_finite() && value > 0.0) {
        return Err(PeriodicError::BadValue {
            what,
            value,
            want: "finite and positive",
        });
    }
    Ok(())
}

pub(crate) fn finite(what: &'static str, value: f64) -> Result<(), PeriodicError> {
    if !value.is_finite() {
        return Err(PeriodicError::BadValue {
            what,
            value,
            want: "finite",
        });
    }
    Ok(())
}
