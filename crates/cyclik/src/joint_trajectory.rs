//! The motion as a controller takes it: a ROS 2
//! `trajectory_msgs/msg/JointTrajectory` (README, "To a controller"), its
//! field names those of the message, one cycle repeated end to end.

use crate::Error;
use serde::{Deserialize, Serialize};

/// `builtin_interfaces/msg/Time` and `Duration`: whole seconds and
/// nanoseconds (0 ≤ nanosec < 10⁹).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub struct RosTime {
    /// whole seconds
    pub sec: i32,
    /// nanoseconds past them
    pub nanosec: u32,
}

impl RosTime {
    /// Seconds t ≥ 0 to the nearest nanosecond; `None` when t is negative,
    /// not finite, or beyond i32 seconds.
    pub fn from_seconds(t: f64) -> Option<RosTime> {
        if !(t >= 0.0 && t < i32::MAX as f64) {
            return None;
        }
        let mut sec = t.floor();
        let mut nanosec = ((t - sec) * 1e9).round();
        if nanosec >= 1e9 {
            sec += 1.0;
            nanosec = 0.0;
        }
        Some(RosTime {
            sec: sec as i32,
            nanosec: nanosec as u32,
        })
    }

    /// The time in seconds.
    pub fn seconds(self) -> f64 {
        self.sec as f64 + self.nanosec as f64 * 1e-9
    }
}

/// `std_msgs/msg/Header`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RosHeader {
    /// zero: the trajectory starts when the controller receives it
    pub stamp: RosTime,
    /// the chain's base link
    pub frame_id: String,
}

/// `trajectory_msgs/msg/JointTrajectoryPoint`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct JointTrajectoryPoint {
    /// q, rad (m for prismatic joints)
    pub positions: Vec<f64>,
    /// q̇
    pub velocities: Vec<f64>,
    /// q̈
    pub accelerations: Vec<f64>,
    /// empty: the motion prescribes no efforts
    pub effort: Vec<f64>,
    /// the time of the point from the start of the trajectory
    pub time_from_start: RosTime,
}

/// The most points of one trajectory (each is held in memory until the
/// message is written): [`JointTrajectory::MAX_POINTS`].
const MAX_POINTS: usize = 1_000_000;

/// One joint state of a cycle: (t, q, q̇, q̈).
#[derive(Clone, Copy, Debug)]
pub struct JointSample<'a> {
    /// the time in the cycle, 0 ≤ t ≤ T
    pub t: f64,
    /// q
    pub q: &'a [f64],
    /// q̇
    pub qd: &'a [f64],
    /// q̈
    pub qdd: &'a [f64],
}

/// `trajectory_msgs/msg/JointTrajectory`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct JointTrajectory {
    /// the stamp (zero) and the base link
    pub header: RosHeader,
    /// the chain's joint names, in chain order
    pub joint_names: Vec<String>,
    /// the points, their times strictly increasing
    pub points: Vec<JointTrajectoryPoint>,
}

impl JointTrajectory {
    /// The most points of one trajectory (each is held in memory until the
    /// message is written).
    pub const MAX_POINTS: usize = MAX_POINTS;

    /// The samples of one cycle of period `period` (the first at t = 0, the
    /// last at t = T) repeated `cycles` times end to end: cycle c's points
    /// at t + c·T, the point at a seam written once, as the next cycle's
    /// start (q̇ there is q̇(0), which a `solve` result's q̇(T) is not); the
    /// last cycle's end closes the trajectory. Bad input when the names do not fit the
    /// samples, the points would be more than [`JointTrajectory::MAX_POINTS`], a time does not fit ROS's `int32` seconds, or two points fall
    /// on the same nanosecond.
    pub fn cycles(
        frame_id: &str,
        joint_names: Vec<String>,
        period: f64,
        cycles: usize,
        cycle: &[JointSample<'_>],
    ) -> Result<JointTrajectory, Error> {
        let bad = |message: String| Error::BadInput {
            what: "trajectory",
            message,
        };
        if cycle.len() < 2 || cycles == 0 {
            return Err(bad(format!(
                "{} samples of a cycle repeated {cycles} times: give at least 2 samples and 1 cycle",
                cycle.len()
            )));
        }
        let n = joint_names.len();
        if let Some(s) = cycle
            .iter()
            .find(|s| s.q.len() != n || s.qd.len() != n || s.qdd.len() != n)
        {
            return Err(bad(format!(
                "{n} joint names for a sample at t = {} of {} joints",
                s.t,
                s.q.len()
            )));
        }
        let count = cycles
            .checked_mul(cycle.len() - 1)
            .and_then(|c| c.checked_add(1))
            .filter(|&c| c <= MAX_POINTS);
        let Some(count) = count else {
            return Err(bad(format!(
                "{cycles} cycles of {} intervals are more than the {MAX_POINTS} points one trajectory may hold: give fewer cycles or a lower rate",
                cycle.len() - 1
            )));
        };
        let mut points = Vec::with_capacity(count);
        let mut last: Option<RosTime> = None;
        let end = cycle.len() - 1;
        // each cycle's samples but its last; the last cycle's last ends it
        let placed = (0..cycles)
            .flat_map(|c| cycle[..end].iter().map(move |s| (c, s)))
            .chain(std::iter::once((cycles - 1, &cycle[end])));
        for (c, s) in placed {
            let t = s.t + c as f64 * period;
            let time = RosTime::from_seconds(t).ok_or_else(|| {
                bad(format!(
                    "the time {t} s does not fit a ROS time (0 to 2^31 s): give fewer cycles or a shorter period"
                ))
            })?;
            if last.is_some_and(|l| time <= l) {
                return Err(bad(format!(
                    "two points fall on the same nanosecond at {t} s: give a lower rate"
                )));
            }
            last = Some(time);
            points.push(JointTrajectoryPoint {
                positions: s.q.to_vec(),
                velocities: s.qd.to_vec(),
                accelerations: s.qdd.to_vec(),
                effort: vec![],
                time_from_start: time,
            });
        }
        Ok(JointTrajectory {
            header: RosHeader {
                stamp: RosTime::default(),
                frame_id: frame_id.to_string(),
            },
            joint_names,
            points,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn times_round_to_the_nanosecond_and_carry() {
        let t = |s| RosTime::from_seconds(s).unwrap();
        assert_eq!(t(0.0), RosTime { sec: 0, nanosec: 0 });
        assert_eq!(
            t(1.25),
            RosTime {
                sec: 1,
                nanosec: 250_000_000
            }
        );
        assert_eq!(t(2.9999999999), RosTime { sec: 3, nanosec: 0 });
        assert_eq!(RosTime::from_seconds(-1e-9), None);
        assert_eq!(RosTime::from_seconds(f64::NAN), None);
        assert_eq!(RosTime::from_seconds(3e9), None);
        assert!((t(0.1).seconds() - 0.1).abs() < 1e-12);
    }

    #[test]
    fn a_cycle_repeats_with_one_point_at_each_seam() {
        let q = [[0.0], [1.0], [0.0]];
        let cycle: Vec<JointSample<'_>> = q
            .iter()
            .enumerate()
            .map(|(i, q)| JointSample {
                t: i as f64 * 0.5,
                q,
                qd: q,
                qdd: q,
            })
            .collect();
        let j = JointTrajectory::cycles("base", vec!["j".into()], 1.0, 3, &cycle).unwrap();
        let times: Vec<f64> = j
            .points
            .iter()
            .map(|p| p.time_from_start.seconds())
            .collect();
        assert_eq!(times, [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0]);
        let qs: Vec<f64> = j.points.iter().map(|p| p.positions[0]).collect();
        assert_eq!(qs, [0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0]);
        // a seam is the next cycle's start, the end the last cycle's end
        let ends = [[0.0], [1.0], [2.0]];
        let open: Vec<JointSample<'_>> = cycle
            .iter()
            .zip(&ends)
            .map(|(s, v)| JointSample { qd: v, ..*s })
            .collect();
        let j = JointTrajectory::cycles("base", vec!["j".into()], 1.0, 2, &open).unwrap();
        let qds: Vec<f64> = j.points.iter().map(|p| p.velocities[0]).collect();
        assert_eq!(qds, [0.0, 1.0, 0.0, 1.0, 2.0]);
        assert!(j.points.iter().all(|p| p.effort.is_empty()));
        // names that do not fit, and points on one nanosecond, are refused
        assert!(JointTrajectory::cycles("base", vec![], 1.0, 1, &cycle).is_err());
        let fast: Vec<JointSample<'_>> = cycle
            .iter()
            .map(|s| JointSample {
                t: s.t * 1e-9,
                ..*s
            })
            .collect();
        let e = JointTrajectory::cycles("base", vec!["j".into()], 1e-9, 1, &fast).unwrap_err();
        assert!(e.to_string().contains("same nanosecond"), "{e}");
        // too many points are refused before any is made
        let e =
            JointTrajectory::cycles("base", vec!["j".into()], 1.0, usize::MAX, &cycle).unwrap_err();
        assert!(
            e.to_string().contains("more than the 1000000 points"),
            "{e}"
        );
    }
}
