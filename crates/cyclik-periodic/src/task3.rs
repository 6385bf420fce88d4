//! Tasks in 3-D: the circle and the ellipse of any plane, and a pose task that holds an
//! orientation while its position follows another task.

use crate::task::{finite, positive};
use crate::{PeriodicError, Task};
use cyclik_kinematics::{MAX_TASK, TaskVector};
use std::f64::consts::TAU;

/// The axes u, v of the plane with normal N (docs/SPATIAL.md): n̂ = N/‖N‖,
/// u = (ẑ × n̂)/‖ẑ × n̂‖ (x̂ when ‖ẑ × n̂‖ < 1e-6), v = n̂ × u. `what` names the
/// normal in errors (finite, non-zero).
pub(crate) fn plane_axes(
    normal: [f64; 3],
    what: &'static str,
    what_len: &'static str,
) -> Result<([f64; 3], [f64; 3]), PeriodicError> {
    for c in normal {
        finite(what, c)?;
    }
    let len = (normal[0].powi(2) + normal[1].powi(2) + normal[2].powi(2)).sqrt();
    positive(what_len, len)?;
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
    Ok((u, v))
}

/// The circle through space: n̂ = N/‖N‖, u = (ẑ × n̂)/‖ẑ × n̂‖ (x̂ when
/// ‖ẑ × n̂‖ < 1e-6), v = n̂ × u, and
/// p(t) = c − R cos(2πt/T) u − R sin(2πt/T) v, from c − R u. For n̂ = ẑ it is
/// the planar circle lifted to height c_z. It is the [`Ellipse3`] with equal
/// semi-axes, evaluated by the same code.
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
        let (u, v) = plane_axes(normal, "circle3 normal", "length of the circle3 normal")?;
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

    /// The axes (u, v) of its plane.
    pub fn axes(&self) -> ([f64; 3], [f64; 3]) {
        (self.u, self.v)
    }
}

impl Task for Circle3 {
    fn dim(&self) -> usize {
        3
    }
    fn period(&self) -> f64 {
        self.period
    }
    /// The ellipse with equal semi-axes.
    #[inline(always)]
    fn eval(&self, t: f64) -> (TaskVector, TaskVector, TaskVector) {
        Ellipse3 {
            center: self.center,
            a: self.radius,
            b: self.radius,
            u: self.u,
            v: self.v,
            period: self.period,
        }
        .eval(t)
    }
}

/// The ellipse through space, in the plane of the normal N with the axes
/// u, v of [`Circle3`]: p(t) = c − A cos(2πt/T) u − B sin(2πt/T) v, from
/// c − A u; semi-axis A along u, B along v.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ellipse3 {
    center: [f64; 3],
    a: f64,
    b: f64,
    u: [f64; 3],
    v: [f64; 3],
    period: f64,
}

impl Ellipse3 {
    /// An ellipse about `center` with semi-axes `a` (along u) and `b` (along
    /// v) in the plane with normal `normal`; semi-axes and period finite and
    /// positive, the centre finite, the normal non-zero.
    pub fn new(
        center: [f64; 3],
        a: f64,
        b: f64,
        normal: [f64; 3],
        period: f64,
    ) -> Result<Self, PeriodicError> {
        positive("ellipse3 semi-axis a", a)?;
        positive("ellipse3 semi-axis b", b)?;
        positive("period", period)?;
        for c in center {
            finite("ellipse3 centre", c)?;
        }
        let (u, v) = plane_axes(normal, "ellipse3 normal", "length of the ellipse3 normal")?;
        Ok(Self {
            center,
            a,
            b,
            u,
            v,
            period,
        })
    }

    /// The point at t = 0, c − A u.
    pub fn start(&self) -> [f64; 3] {
        let mut p = self.center;
        for k in 0..3 {
            p[k] -= self.a * self.u[k];
        }
        p
    }

    /// The semi-axes (A, B).
    pub fn semi_axes(&self) -> (f64, f64) {
        (self.a, self.b)
    }

    /// The axes (u, v) of its plane.
    pub fn axes(&self) -> ([f64; 3], [f64; 3]) {
        (self.u, self.v)
    }
}

impl Task for Ellipse3 {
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
        let (ea, eb) = (self.a, self.b);
        let (mut x, mut v, mut acc) = ([0.0; MAX_TASK], [0.0; MAX_TASK], [0.0; MAX_TASK]);
        for k in 0..3 {
            let (cu, sv) = (c * ea * self.u[k], s * eb * self.v[k]);
            x[k] = self.center[k] - (cu + sv);
            v[k] = w * (s * ea * self.u[k] - c * eb * self.v[k]);
            acc[k] = w * w * (cu + sv);
        }
        (x, v, acc)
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
    fn pieces(&self) -> usize {
        self.position.pieces()
    }
    #[inline(always)]
    fn eval(&self, t: f64) -> (TaskVector, TaskVector, TaskVector) {
        let (mut x, v, a) = self.position.eval(t);
        x[3..6].copy_from_slice(&self.rotation);
        (x, v, a)
    }
}
