//! The task in space of a robot's problem: `circle3`, `ellipse3` or `waypoints`
//! (x, y, z, with or without an orientation rx, ry, rz), as a position, pose
//! or tool-axis task, placed where the spec says or at the start posture's
//! tool point (`start_at_tool`).

use crate::path::{Orientation, Position3, SpacePath};
use crate::spec::TaskSpaceKind;
use crate::{Error, Path, ProblemSpec};
use cyclik_periodic::{Circle3, Ellipse3, OrientationSpline, Spline3};

/// Where a robot's path is placed and how it is followed: the task space,
/// and the tool point and rotation vector of the posture the spec starts
/// from (q0, or else the seed).
pub(crate) struct Reference {
    pub(crate) task: TaskSpaceKind,
    pub(crate) point: [f64; 3],
    pub(crate) rotation: [f64; 3],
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
            || self.tool_axis.is_some()
            || self.start_at_tool
    }

    /// The robot's path: `circle3`, `ellipse3` (in the plane of `normal`) or
    /// the `waypoints`, exactly one, followed as `at.task` says: a pose task
    /// holds the orientation at `at.rotation` unless six-column waypoints
    /// give one to follow. With `start_at_tool` the path starts at
    /// `at.point`.
    pub(crate) fn space_path(&self, at: &Reference) -> Result<Path, Error> {
        let count = |what: &'static str, v: &[f64], want: usize, form: &str| {
            if v.len() != want {
                let placed = matches!(what, "circle3" | "ellipse3");
                let hint = match (placed, self.start_at_tool) {
                    (true, true) => {
                        " (with start_at_tool the path starts at the tool point: give no centre)"
                    }
                    (true, false) => {
                        "; or give only the size with start_at_tool, to start at the tool point"
                    }
                    _ => "",
                };
                return Err(Error::BadInput {
                    what,
                    message: format!(
                        "needs {form} ({want} number{}), got {}{hint}",
                        if want == 1 { "" } else { "s" },
                        v.len()
                    ),
                });
            }
            Ok(())
        };
        let normal = || -> Result<[f64; 3], Error> {
            let n = self.normal.clone().unwrap_or_else(|| vec![0.0, 0.0, 1.0]);
            count("normal", &n, 3, "NX,NY,NZ")?;
            Ok([n[0], n[1], n[2]])
        };
        // the centre that puts the start c − R u (c − A u) at the tool point
        let placed = |start_at_origin: [f64; 3]| {
            let p = at.point;
            [
                p[0] - start_at_origin[0],
                p[1] - start_at_origin[1],
                p[2] - start_at_origin[2],
            ]
        };
        let period = self.period_s();
        let mut rotations = None;
        let position = match (&self.circle3, &self.ellipse3, &self.waypoints) {
            (Some(c), None, None) if self.start_at_tool => {
                count("circle3", c, 1, "R")?;
                let at_origin = Circle3::new([0.0; 3], c[0], normal()?, period)?;
                Position3::Circle(Circle3::new(
                    placed(at_origin.start()),
                    c[0],
                    normal()?,
                    period,
                )?)
            }
            (Some(c), None, None) => {
                count("circle3", c, 4, "CX,CY,CZ,R")?;
                Position3::Circle(Circle3::new([c[0], c[1], c[2]], c[3], normal()?, period)?)
            }
            (None, Some(e), None) if self.start_at_tool => {
                count("ellipse3", e, 2, "A,B")?;
                let at_origin = Ellipse3::new([0.0; 3], e[0], e[1], normal()?, period)?;
                Position3::Ellipse(Ellipse3::new(
                    placed(at_origin.start()),
                    e[0],
                    e[1],
                    normal()?,
                    period,
                )?)
            }
            (None, Some(e), None) => {
                count("ellipse3", e, 5, "CX,CY,CZ,A,B")?;
                Position3::Ellipse(Ellipse3::new(
                    [e[0], e[1], e[2]],
                    e[3],
                    e[4],
                    normal()?,
                    period,
                )?)
            }
            (None, None, Some(given)) => {
                if self.normal.is_some() {
                    return Err(Error::BadInput {
                        what: "normal",
                        message: "is the plane of circle3 or ellipse3; waypoints carry their own z: omit normal".into(),
                    });
                }
                let (mut points, orientations) = given.space()?;
                if self.start_at_tool && orientations.is_some() {
                    return Err(Error::BadInput {
                        what: "start_at_tool",
                        message: format!(
                            "shifts the waypoints' positions onto the tool point, but {} gives orientations too, in the base frame, which a shift would not move: give three columns x,y,z, or place the waypoints yourself and omit start_at_tool",
                            given.source()
                        ),
                    });
                }
                if self.start_at_tool
                    && let Some(&first) = points.first()
                {
                    let shift = placed(first);
                    for p in &mut points {
                        for k in 0..3 {
                            p[k] += shift[k];
                        }
                    }
                }
                let spline = Spline3::new(&points, period)?;
                if let Some(r) = orientations {
                    if at.task != TaskSpaceKind::Pose {
                        return Err(Error::BadInput {
                            what: "waypoints",
                            message: format!(
                                "{} has six columns, an orientation to follow, which a{} task does not: give task_space pose, or three columns x,y,z",
                                given.source(),
                                match at.task {
                                    TaskSpaceKind::Axis => " tool-axis",
                                    _ => " position",
                                }
                            ),
                        });
                    }
                    rotations = Some(OrientationSpline::new(&r, period)?);
                }
                Position3::Spline(spline)
            }
            (None, None, None) => {
                return Err(Error::BadInput {
                    what: "task",
                    message: "a robot needs a task in space: give circle3 CX,CY,CZ,R, ellipse3 CX,CY,CZ,A,B or waypoints (a CSV of x,y,z or x,y,z,rx,ry,rz)".into(),
                });
            }
            _ => {
                return Err(Error::BadInput {
                    what: "task",
                    message: "give one of circle3, ellipse3 and waypoints".into(),
                });
            }
        };
        let orientation = match (at.task, rotations) {
            (TaskSpaceKind::Position, _) => Orientation::Free,
            (TaskSpaceKind::Axis, _) => Orientation::Axis,
            (TaskSpaceKind::Pose, Some(s)) => Orientation::Follow(s),
            (TaskSpaceKind::Pose, None) => Orientation::Held(at.rotation),
        };
        Ok(Path::Space(SpacePath::new(position, orientation)?))
    }
}
