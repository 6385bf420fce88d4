//! The tasks a problem file can name, as one type.

use cyclik_kinematics::TaskVector;
use cyclik_periodic::{Circle, Circle3, Ellipse, HoldOrientation, Spline, Task};

/// The task paths a problem file or the command line can name: the circle,
/// an ellipse, a closed spline through waypoints. A library user passes any
/// [`Task`] of their own to `Problem::builder` instead.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Path {
    /// a circle
    Circle(Circle),
    /// an ellipse
    Ellipse(Ellipse),
    /// a closed periodic cubic spline through waypoints
    Spline(Spline),
    /// a circle in space (a position task)
    Circle3(Circle3),
    /// a circle in space with the orientation held (a pose task)
    Pose(HoldOrientation<Circle3>),
}

impl Task for Path {
    fn dim(&self) -> usize {
        match self {
            Path::Circle(c) => c.dim(),
            Path::Ellipse(e) => e.dim(),
            Path::Spline(s) => s.dim(),
            Path::Circle3(c) => c.dim(),
            Path::Pose(p) => p.dim(),
        }
    }
    fn period(&self) -> f64 {
        match self {
            Path::Circle(c) => c.period(),
            Path::Ellipse(e) => e.period(),
            Path::Spline(s) => s.period(),
            Path::Circle3(c) => c.period(),
            Path::Pose(p) => p.period(),
        }
    }
    #[inline(always)]
    fn eval(&self, t: f64) -> (TaskVector, TaskVector, TaskVector) {
        match self {
            Path::Circle(c) => c.eval(t),
            Path::Ellipse(e) => e.eval(t),
            Path::Spline(s) => s.eval(t),
            Path::Circle3(c) => c.eval(t),
            Path::Pose(p) => p.eval(t),
        }
    }
}
