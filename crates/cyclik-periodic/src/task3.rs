//! Tasks in 3-D: the circle of any plane, and a pose task that holds an
//! orientation while its position follows another task.

use crate::task::{finite, positive};
use crate::{PeriodicError, Task};
use cyclik_kinematics::{MAX_TASK, TaskVector};
use std::f64::consts::TAU;

/// The circle through space: n̂ = N/‖N‖, u = (ẑ × n̂)/‖ẑ × n̂‖ (x̂ when
/// ‖ẑ × n̂‖ < 1e-6), v = n̂ × u, and
/// p(t) = c − R cos(2πt/T) u − R sin(2πt/T) v, from c − R u. For n̂ = ẑ it is
/// the planar circle lifted to height c_z.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Circle3 {
    center: [f64; 3],
    radius: f64,
    u: [f64; 3],
    v: [f64; 3],
    period: f64,
}

impl Circle3 {
    /// A circle about `center` of `radius` in the plane with normal
    /// `normal`; radius and period finite and positive, the normal non-zero.
    pub fn new(
        center: [f64; 3],
        radius: f64,
        normal: [f64; 3],
        period: f64,
    ) -> Result<Self, PeriodicError> {
        positive("circle3 radius", radius)?;
        positive("period", period)?;
        for c in center {
            finite("circle3 centre", c)?;
        }
        for c in normal {
            finite("circle3 normal", c)?;
        }
        let len = (normal[0].powi(2) + normal[1].powi(2) + normal[2].powi(2)).sqrt();
        positive("length of the circle3 normal", len)?;
        let n = [normal[0] / len, normal[1] / len, normal[2] / len];
        // ẑ × n̂ = (−n_y, n_x, 0)
        let zxn = [-n[1], n[0], 0.0];
        let l = zxn[0].hypot(zxn[1]);
        let u = if l < 1e-6 {
            [1.0, 0.0, 0.0]
        } else {
            [zxn[0] / l, zxn[1] / l, 0.0]
        };
        let v = [
            n[1] * u[2] - n[2] * u[1],
            n[2] * u[0] - n[0] * u[2],
            n[0] * u[1] - n[1] * u[0],
        ];
        Ok(Self {
            center,
            radius,
            u,
            v,
            period,
        })
    }

    /// The point at t = 0, c − R u.
    pub fn start(&self) -> [f64; 3] {
        let mut p = self.center;
        for k in 0..3 {
            p[k] -= self.radius * self.u[k];
        }
        p
    }
}

impl Task for Circle3 {
    fn dim(&self) -> usize {
        3
    }
    fn period(&self) -> f64 {
        self.period
    }
    #[inline(always)]
    fn eval(&self, t: f64) -> (TaskVector, TaskVector, TaskVector) {
        let w = TAU / self.period;
        let (s, c) = cyclik_kinematics::sin_cos(w * t);
        let r = self.radius;
        let (mut x, mut v, mut a) = ([0.0; MAX_TASK], [0.0; MAX_TASK], [0.0; MAX_TASK]);
        for k in 0..3 {
            x[k] = self.center[k] - r * (c * self.u[k] + s * self.v[k]);
            v[k] = r * w * (s * self.u[k] - c * self.v[k]);
            a[k] = r * w * w * (c * self.u[k] + s * self.v[k]);
        }
        (x, v, a)
    }
}

/// A pose task: the position follows a 3-D task, the orientation is held at
/// a fixed rotation (its rotation vector, base frame): x = (p(t), r),
/// ẋ = (ṗ, 0), ẍ = (p̈, 0), to be read with the angular rows of a pose
/// Jacobian (ω = 0, α = 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HoldOrientation<P: Task> {
    position: P,
    rotation: [f64; 3],
}

impl<P: Task> HoldOrientation<P> {
    /// Holds the orientation with rotation vector `rotation` while the
    /// position follows `position` (a 3-D task).
    pub fn new(position: P, rotation: [f64; 3]) -> Result<Self, PeriodicError> {
        if position.dim() != 3 {
            return Err(PeriodicError::Mismatch {
                what: "position task of a pose task",
                expected: 3,
                got: position.dim(),
            });
        }
        for r in rotation {
            finite("held orientation", r)?;
        }
        Ok(Self { position, rotation })
    }
}

impl<P: Task> Task for HoldOrientation<P> {
    fn dim(&self) -> usize {
        6
    }
    fn period(&self) -> f64 {
        self.position.period()
    }
    #[inline(always)]
    fn eval(&self, t: f64) -> (TaskVector, TaskVector, TaskVector) {
        let (mut x, v, a) = self.position.eval(t);
        x[3..6].copy_from_slice(&self.rotation);
        (x, v, a)
    }
}
