//! The task in space of a robot's problem: `circle3`, `ellipse3` or `waypoints`
//! (x, y, z), as a position task or, for a pose task, with the orientation
//! held.

use crate::files::read_waypoints3;
use crate::{Error, Path, ProblemSpec};
use cyclik_periodic::{Circle3, Ellipse3, HoldOrientation, Spline3};

/// A 3-D position path before the task space decides how it is followed.
enum Position {
    Circle(Circle3),
    Ellipse(Ellipse3),
    Spline(Spline3),
}

impl ProblemSpec {
    /// Whether the spec names a task of a planar arm (`circle`, `ellipse`).
    pub(crate) fn has_planar_task(&self) -> bool {
        self.circle.is_some() || self.ellipse.is_some()
    }

    /// Whether the spec names anything only a robot follows.
    pub(crate) fn has_space_task(&self) -> bool {
        self.circle3.is_some()
            || self.ellipse3.is_some()
            || self.normal.is_some()
            || self.task_space.is_some()
            || self.tcp.is_some()
    }

    /// The robot's path: `circle3`, `ellipse3` (in the plane of `normal`) or
    /// the x,y,z `waypoints`, exactly one; for a pose task (`hold` the
    /// rotation vector of the held orientation) with the orientation held.
    pub(crate) fn space_path(&self, hold: Option<[f64; 3]>) -> Result<Path, Error> {
        let count = |what: &'static str, v: &[f64], want: usize, form: &str| {
            if v.len() != want {
                return Err(Error::BadInput {
                    what,
                    message: format!("needs {form} ({want} numbers), got {}", v.len()),
                });
            }
            Ok(())
        };
        let normal = || -> Result<[f64; 3], Error> {
            let n = self.normal.clone().unwrap_or_else(|| vec![0.0, 0.0, 1.0]);
            count("normal", &n, 3, "NX,NY,NZ")?;
            Ok([n[0], n[1], n[2]])
        };
        let position = match (&self.circle3, &self.ellipse3, &self.waypoints) {
            (Some(c), None, None) => {
                count("circle3", c, 4, "CX,CY,CZ,R")?;
                Position::Circle(Circle3::new(
                    [c[0], c[1], c[2]],
                    c[3],
                    normal()?,
                    self.period_s(),
                )?)
            }
            (None, Some(e), None) => {
                count("ellipse3", e, 5, "CX,CY,CZ,A,B")?;
                Position::Ellipse(Ellipse3::new(
                    [e[0], e[1], e[2]],
                    e[3],
                    e[4],
                    normal()?,
                    self.period_s(),
                )?)
            }
            (None, None, Some(file)) => {
                if self.normal.is_some() {
                    return Err(Error::BadInput {
                        what: "normal",
                        message: "is the plane of circle3 or ellipse3; waypoints carry their own z: omit normal".into(),
                    });
                }
                Position::Spline(Spline3::new(&read_waypoints3(file)?, self.period_s())?)
            }
            (None, None, None) => {
                return Err(Error::BadInput {
                    what: "task",
                    message: "a robot needs a task in space: give circle3 CX,CY,CZ,R, ellipse3 CX,CY,CZ,A,B or waypoints (a CSV of x,y,z)".into(),
                });
            }
            _ => {
                return Err(Error::BadInput {
                    what: "task",
                    message: "give one of circle3, ellipse3 and waypoints".into(),
                });
            }
        };
        Ok(match (position, hold) {
            (Position::Circle(c), None) => Path::Circle3(c),
            (Position::Circle(c), Some(r)) => Path::Pose(HoldOrientation::new(c, r)?),
            (Position::Ellipse(e), None) => Path::Ellipse3(e),
            (Position::Ellipse(e), Some(r)) => Path::PoseEllipse3(HoldOrientation::new(e, r)?),
            (Position::Spline(s), None) => Path::Spline3(s),
            (Position::Spline(s), Some(r)) => Path::PoseSpline3(HoldOrientation::new(s, r)?),
        })
    }
}
