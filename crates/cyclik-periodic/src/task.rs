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
    /// The ellipse with equal semi-axes.
    #[inline]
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
    /// centre
    pub center: [f64; 2],
    /// semi-axis along x
    pub a: f64,
    /// semi-axis along y
    pub b: f64,
    /// period
    pub period: f64,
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
}

impl Task for Ellipse {
    fn dim(&self) -> usize {
        2
    }
    fn period(&self) -> f64 {
        self.period
    }
    #[inline]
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

/// Most waypoints a [`Spline`] takes (its set-up solves a dense system).
pub const MAX_WAYPOINTS: usize = 2000;

/// The closed C² periodic cubic spline through waypoints P₀ … P_{N−1}, passed
/// at equal time intervals T/N from P₀ (uniform parameter), so that x, ẋ and ẍ
/// are continuous, also across the period.
#[derive(Clone, Debug, PartialEq)]
pub struct Spline {
    points: Vec<[f64; 2]>,
    /// second derivatives with respect to the segment parameter at the knots
    second: Vec<[f64; 2]>,
    period: f64,
}

impl Spline {
    /// The spline through `points` (at least 3, at most [`MAX_WAYPOINTS`],
    /// finite, consecutive points distinct).
    pub fn new(points: &[[f64; 2]], period: f64) -> Result<Self, PeriodicError> {
        positive("period", period)?;
        let n = points.len();
        if !(3..=MAX_WAYPOINTS).contains(&n) {
            return Err(PeriodicError::BadValue {
                what: "number of waypoints",
                value: n as f64,
                want: "between 3 and 2000",
            });
        }
        for p in points {
            finite("waypoint", p[0])?;
            finite("waypoint", p[1])?;
        }
        for i in 0..n {
            let (a, b) = (points[i], points[(i + 1) % n]);
            if (a[0] - b[0]).hypot(a[1] - b[1]) == 0.0 {
                return Err(PeriodicError::BadValue {
                    what: "waypoint repeated at index",
                    value: ((i + 1) % n) as f64,
                    want: "distinct from the one before it",
                });
            }
        }
        // Cyclic system M_{i−1} + 4 M_i + M_{i+1} = 6 (P_{i+1} − 2 P_i + P_{i−1}).
        let mut a = vec![vec![0.0; n]; n];
        for i in 0..n {
            a[i][(i + n - 1) % n] += 1.0;
            a[i][i] += 4.0;
            a[i][(i + 1) % n] += 1.0;
        }
        let mut second = vec![[0.0; 2]; n];
        for d in 0..2 {
            let rhs: Vec<f64> = (0..n)
                .map(|i| {
                    6.0 * (points[(i + 1) % n][d] - 2.0 * points[i][d] + points[(i + n - 1) % n][d])
                })
                .collect();
            let m = crate::newton::solve_dense(&a, &rhs).ok_or(PeriodicError::BadValue {
                what: "number of waypoints",
                value: n as f64,
                want: "a solvable spline system",
            })?;
            for i in 0..n {
                second[i][d] = m[i];
            }
        }
        Ok(Self {
            points: points.to_vec(),
            second,
            period,
        })
    }

    /// The waypoints.
    pub fn points(&self) -> &[[f64; 2]] {
        &self.points
    }
}

impl Task for Spline {
    fn dim(&self) -> usize {
        2
    }
    fn period(&self) -> f64 {
        self.period
    }
    fn eval(&self, t: f64) -> (TaskVector, TaskVector, TaskVector) {
        let n = self.points.len();
        let u = (t / self.period).rem_euclid(1.0) * n as f64;
        let i = (u.floor() as usize).min(n - 1);
        let s = u - i as f64;
        let j = (i + 1) % n;
        let rate = n as f64 / self.period;
        let (p0, p1, m0, m1) = (
            self.points[i],
            self.points[j],
            self.second[i],
            self.second[j],
        );
        let r = 1.0 - s;
        let mut x = [0.0; MAX_TASK];
        let mut v = [0.0; MAX_TASK];
        let mut a = [0.0; MAX_TASK];
        for d in 0..2 {
            x[d] =
                r * p0[d] + s * p1[d] + ((r * r * r - r) * m0[d] + (s * s * s - s) * m1[d]) / 6.0;
            v[d] = (p1[d] - p0[d]
                + ((1.0 - 3.0 * r * r) * m0[d] + (3.0 * s * s - 1.0) * m1[d]) / 6.0)
                * rate;
            a[d] = (r * m0[d] + s * m1[d]) * rate * rate;
        }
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
