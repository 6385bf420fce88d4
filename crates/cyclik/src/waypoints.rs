//! Waypoints as a problem gives them: a CSV file, or the rows themselves (a
//! problem file's array of arrays, Python's array).

use crate::Error;
use crate::files::{Waypoints3, read_waypoints, read_waypoints_space};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// The waypoints of a spline task: a CSV file (relative to a problem file's
/// folder when a problem file names it) or the rows, `x,y` for a planar arm,
/// `x,y,z` or `x,y,z,rx,ry,rz` for a robot.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Waypoints {
    /// a CSV file
    File(PathBuf),
    /// the rows
    Rows(Vec<Vec<f64>>),
}

impl From<&str> for Waypoints {
    fn from(file: &str) -> Self {
        Waypoints::File(file.into())
    }
}

impl From<PathBuf> for Waypoints {
    fn from(file: PathBuf) -> Self {
        Waypoints::File(file)
    }
}

impl std::str::FromStr for Waypoints {
    type Err = std::convert::Infallible;
    /// A file name (the command line's `--waypoints FILE.csv`).
    fn from_str(file: &str) -> Result<Self, Self::Err> {
        Ok(Waypoints::File(file.into()))
    }
}

impl Waypoints {
    /// A planar arm's x,y points.
    pub fn planar(&self) -> Result<Vec<[f64; 2]>, Error> {
        match self {
            Waypoints::File(f) => read_waypoints(f),
            Waypoints::Rows(rows) => {
                let widths = check(rows, &[2], "a planar arm needs x,y (a robot takes x,y,z)")?;
                debug_assert_eq!(widths, 2);
                Ok(rows.iter().map(|r| [r[0], r[1]]).collect())
            }
        }
    }

    /// A robot's x,y,z points, and their orientations when the rows (or the
    /// file's columns) are x,y,z,rx,ry,rz.
    pub fn space(&self) -> Result<Waypoints3, Error> {
        match self {
            Waypoints::File(f) => read_waypoints_space(f),
            Waypoints::Rows(rows) => {
                let w = check(rows, &[3, 6], "a robot needs x,y,z or x,y,z,rx,ry,rz")?;
                let points = rows.iter().map(|r| [r[0], r[1], r[2]]).collect();
                let rotations = (w == 6).then(|| rows.iter().map(|r| [r[3], r[4], r[5]]).collect());
                Ok((points, rotations))
            }
        }
    }

    /// Where the waypoints come from, for messages: the file, or "the rows".
    pub fn source(&self) -> String {
        match self {
            Waypoints::File(f) => f.display().to_string(),
            Waypoints::Rows(_) => "the waypoint rows".into(),
        }
    }
}

/// Every row of one of the `widths` and finite; the width.
fn check(rows: &[Vec<f64>], widths: &[usize], need: &str) -> Result<usize, Error> {
    let Some(first) = rows.first() else {
        return Err(Error::BadInput {
            what: "waypoints",
            message: "are no rows: give at least 3 waypoints".into(),
        });
    };
    let w = first.len();
    for (k, r) in rows.iter().enumerate() {
        if !widths.contains(&r.len()) || r.len() != w {
            return Err(Error::BadInput {
                what: "waypoints",
                message: format!(
                    "row {} has {} numbers{}: {need}",
                    k + 1,
                    r.len(),
                    if r.len() != w && widths.contains(&r.len()) {
                        format!(", row 1 {w}")
                    } else {
                        String::new()
                    }
                ),
            });
        }
        if let Some(v) = r.iter().find(|v| !v.is_finite()) {
            return Err(Error::BadInput {
                what: "waypoints",
                message: format!("row {} has {v}: give finite numbers", k + 1),
            });
        }
    }
    Ok(w)
}
