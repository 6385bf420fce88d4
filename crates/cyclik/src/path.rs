//! The tasks a problem file can name, as one type.

use cyclik_kinematics::TaskVector;
use cyclik_periodic::{Circle, Circle3, Ellipse, Ellipse3, HoldOrientation, Spline, Spline3, Task};

/// The task paths a problem file or the command line can name: the circle,
/// an ellipse, a closed spline through waypoints, in the plane or in space
/// (as a position task, or with the orientation held as a pose task). A
/// library user passes any [`Task`] of their own to `Problem::builder`
/// instead.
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
    /// an ellipse in space (a position task)
    Ellipse3(Ellipse3),
    /// an ellipse in space with the orientation held (a pose task)
    PoseEllipse3(HoldOrientation<Ellipse3>),
    /// a closed spline through waypoints in space (a position task)
    Spline3(Spline3),
    /// a closed spline through waypoints in space with the orientation held
    /// (a pose task)
    PoseSpline3(HoldOrientation<Spline3>),
}

macro_rules! each {
    ($self:ident, $p:ident => $e:expr) => {
        match $self {
            Path::Circle($p) => $e,
            Path::Ellipse($p) => $e,
            Path::Spline($p) => $e,
            Path::Circle3($p) => $e,
            Path::Pose($p) => $e,
            Path::Ellipse3($p) => $e,
            Path::PoseEllipse3($p) => $e,
            Path::Spline3($p) => $e,
            Path::PoseSpline3($p) => $e,
        }
    };
}

impl Task for Path {
    fn dim(&self) -> usize {
        each!(self, p => p.dim())
    }
    fn period(&self) -> f64 {
        each!(self, p => p.period())
    }
    #[inline(always)]
    fn eval(&self, t: f64) -> (TaskVector, TaskVector, TaskVector) {
        each!(self, p => p.eval(t))
    }
}
