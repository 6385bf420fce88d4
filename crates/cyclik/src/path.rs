//! The tasks a problem file can name, as one type.

use crate::Error;
use cyclik_kinematics::{MAX_TASK, TaskVector, log_so3};
use cyclik_periodic::{
    Circle, Circle3, Ellipse, Ellipse3, OrientationSpline, Spline, Spline3, Task,
};

/// The task paths a problem file or the command line can name: the circle,
/// an ellipse, a closed spline through waypoints in the plane, or a path in
/// space with what the tool's orientation does along it. A library user
/// passes any [`Task`] of their own to `Problem::builder` instead.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Path {
    /// a circle
    Circle(Circle),
    /// an ellipse
    Ellipse(Ellipse),
    /// a closed periodic cubic spline through waypoints
    Spline(Spline),
    /// a path in space
    Space(SpacePath),
}

/// A path in space: where the task point goes and what the orientation
/// does meanwhile.
#[derive(Clone, Debug, PartialEq)]
pub struct SpacePath {
    position: Position3,
    orientation: Orientation,
}

/// Where the task point of a [`SpacePath`] goes.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Position3 {
    /// a circle in space
    Circle(Circle3),
    /// an ellipse in space
    Ellipse(Ellipse3),
    /// a closed periodic cubic spline through waypoints in space
    Spline(Spline3),
}

/// What the orientation of a [`SpacePath`] does, and so which rows follow
/// the position's.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Orientation {
    /// free: a position task (m = 3)
    Free,
    /// held at the rotation with this rotation vector (base frame): a pose
    /// task (m = 6) with ω = α = 0
    Held([f64; 3]),
    /// a tool axis held, its roll free (m = 5), to be read with the rows of
    /// a tool-axis chain: the axis rows' value, rate and acceleration 0
    Axis,
    /// following a spline of orientations: a pose task (m = 6)
    Follow(OrientationSpline),
}

impl SpacePath {
    /// The path whose task point follows `position` while the orientation
    /// does what `orientation` says. A followed orientation must have the
    /// position's period and, when the position is a spline, its knots
    /// (one orientation per waypoint), else [`Error::BadInput`].
    pub fn new(position: Position3, orientation: Orientation) -> Result<Self, Error> {
        if let Orientation::Follow(s) = &orientation {
            let (tp, ts) = (position.period(), s.period());
            let (kp, ks) = (position.pieces(), s.knots());
            if tp != ts || (kp != 1 && kp != ks) {
                return Err(Error::BadInput {
                    what: "waypoints",
                    message: format!(
                        "the orientations ({ks} over {ts} s) do not match the positions ({kp} over {tp} s): give one orientation per waypoint, over the same period"
                    ),
                });
            }
        }
        Ok(Self {
            position,
            orientation,
        })
    }

    /// Where the task point goes.
    pub fn position(&self) -> &Position3 {
        &self.position
    }

    /// What the orientation does.
    pub fn orientation(&self) -> &Orientation {
        &self.orientation
    }
}

impl Task for Position3 {
    fn dim(&self) -> usize {
        3
    }
    fn period(&self) -> f64 {
        match self {
            Position3::Circle(p) => p.period(),
            Position3::Ellipse(p) => p.period(),
            Position3::Spline(p) => p.period(),
        }
    }
    fn pieces(&self) -> usize {
        match self {
            Position3::Spline(p) => p.pieces(),
            _ => 1,
        }
    }
    #[inline(always)]
    fn eval(&self, t: f64) -> (TaskVector, TaskVector, TaskVector) {
        match self {
            Position3::Circle(p) => p.eval(t),
            Position3::Ellipse(p) => p.eval(t),
            Position3::Spline(p) => p.eval(t),
        }
    }
}

impl Task for SpacePath {
    fn dim(&self) -> usize {
        match self.orientation {
            Orientation::Free => 3,
            Orientation::Axis => 5,
            Orientation::Held(_) | Orientation::Follow(_) => 6,
        }
    }
    fn period(&self) -> f64 {
        self.position.period()
    }
    /// The position spline's knots, which a followed orientation shares.
    fn pieces(&self) -> usize {
        self.position.pieces()
    }
    #[inline(always)]
    fn eval(&self, t: f64) -> (TaskVector, TaskVector, TaskVector) {
        let (mut x, mut v, mut a) = self.position.eval(t);
        match &self.orientation {
            Orientation::Free | Orientation::Axis => {}
            Orientation::Held(r) => x[3..6].copy_from_slice(r),
            Orientation::Follow(s) => {
                let (r, w, alpha) = s.eval(t);
                x[3..6].copy_from_slice(&log_so3(&r));
                v[3..6].copy_from_slice(&w);
                a[3..6].copy_from_slice(&alpha);
            }
        }
        debug_assert!(self.dim() <= MAX_TASK);
        (x, v, a)
    }
}

impl Task for Path {
    fn dim(&self) -> usize {
        match self {
            Path::Circle(p) => p.dim(),
            Path::Ellipse(p) => p.dim(),
            Path::Spline(p) => p.dim(),
            Path::Space(p) => p.dim(),
        }
    }
    fn period(&self) -> f64 {
        match self {
            Path::Circle(p) => p.period(),
            Path::Ellipse(p) => p.period(),
            Path::Spline(p) => p.period(),
            Path::Space(p) => p.period(),
        }
    }
    fn pieces(&self) -> usize {
        match self {
            Path::Spline(p) => p.pieces(),
            Path::Space(p) => p.pieces(),
            _ => 1,
        }
    }
    #[inline(always)]
    fn eval(&self, t: f64) -> (TaskVector, TaskVector, TaskVector) {
        match self {
            Path::Circle(p) => p.eval(t),
            Path::Ellipse(p) => p.eval(t),
            Path::Spline(p) => p.eval(t),
            Path::Space(p) => p.eval(t),
        }
    }
}
