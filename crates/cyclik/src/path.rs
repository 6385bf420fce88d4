//! The tasks a problem file can name, as one type.

use cyclik_kinematics::TaskVector;
use cyclik_periodic::{Circle, Ellipse, Spline, Task};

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
}

impl Task for Path {
    fn dim(&self) -> usize {
        match self {
            Path::Circle(c) => c.dim(),
            Path::Ellipse(e) => e.dim(),
            Path::Spline(s) => s.dim(),
        }
    }
    fn period(&self) -> f64 {
        match self {
            Path::Circle(c) => c.period(),
            Path::Ellipse(e) => e.period(),
            Path::Spline(s) => s.period(),
        }
    }
    #[inline(always)]
    fn eval(&self, t: f64) -> (TaskVector, TaskVector, TaskVector) {
        match self {
            Path::Circle(c) => c.eval(t),
            Path::Ellipse(e) => e.eval(t),
            Path::Spline(s) => s.eval(t),
        }
    }
}
