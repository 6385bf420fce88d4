//! The start posture against the URDF's joint limits: outside them is bad
//! input unless the problem allows it ([`ProblemSpec::allow_outside_limits`]).

use crate::{ProblemSpec, StartSource};
use cyclik_periodic::human;
use cyclik_urdf::Robot;
use thiserror::Error;

/// A start posture with a joint outside its [lower, upper] limits: the
/// joint that leaves them the most, and how many others do.
#[derive(Error, Clone, Debug, PartialEq)]
#[error(
    "{}: give a q0 or seed inside the limits, or allow it with allow_outside_limits = true (--allow-outside-limits)",
    self.summary()
)]
pub struct OutsideLimits {
    /// where the start posture came from
    pub start: StartSource,
    /// the joint, 1-based along the chain
    pub joint: usize,
    /// its name in the URDF
    pub name: String,
    /// its value in the start posture (rad, or m for a prismatic joint)
    pub value: f64,
    /// its lower limit
    pub lower: f64,
    /// its upper limit
    pub upper: f64,
    /// how many other joints are outside their limits too
    pub others: usize,
}

impl OutsideLimits {
    /// The breach in one line, without the way out (the warning when it is
    /// allowed).
    pub fn summary(&self) -> String {
        let posture = match self.start {
            StartSource::Given => "the start posture q0 (projected onto the path)",
            StartSource::Seed => "the start posture found from the seed",
            StartSource::Best => "the best start posture",
        };
        let (side, by) = if self.value < self.lower {
            ("below", self.lower - self.value)
        } else {
            ("above", self.value - self.upper)
        };
        let others = match self.others {
            0 => String::new(),
            1 => " (and 1 other joint is outside its limits)".to_string(),
            k => format!(" (and {k} other joints are outside their limits)"),
        };
        format!(
            "{posture} has joint {} ({}) at {}, {} {side} its limits [{}, {}]{others}",
            self.joint,
            self.name,
            human(self.value),
            human(by),
            human(self.lower),
            human(self.upper),
        )
    }

    /// The joint of `q` furthest outside the limits of `robot` (strictly:
    /// a value on a limit is inside), `None` when every joint is inside;
    /// continuous joints have no limits.
    pub fn of(robot: &Robot, q: &[f64], start: StartSource) -> Option<Self> {
        let mut worst: Option<(usize, f64)> = None;
        let mut count = 0;
        for (i, (l, &v)) in robot.limits().iter().zip(q).enumerate() {
            let Some(l) = l else { continue };
            let excess = (l.lower - v).max(v - l.upper);
            if excess > 0.0 {
                count += 1;
                if worst.is_none_or(|(_, e)| excess > e) {
                    worst = Some((i, excess));
                }
            }
        }
        let (i, _) = worst?;
        let l = robot.limits()[i]?;
        Some(Self {
            start,
            joint: i + 1,
            name: robot.joint_names()[i].clone(),
            value: q[i],
            lower: l.lower,
            upper: l.upper,
            others: count - 1,
        })
    }
}

impl ProblemSpec {
    /// Checks the start posture `q` of a robot's problem against the URDF's
    /// limits: outside them is [`crate::Error::OutsideLimits`] unless
    /// `allow_outside_limits`, when the breach comes back to be reported.
    pub(crate) fn check_limits(
        &self,
        robot: &Robot,
        q: &[f64],
        source: StartSource,
    ) -> Result<Option<OutsideLimits>, crate::Error> {
        match OutsideLimits::of(robot, q, source) {
            Some(o) if !self.allow_outside_limits => Err(o.into()),
            found => Ok(found),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cyclik_urdf::ChainOptions;

    /// base -j1 (revolute, [0.5, 1])- l1 -j2 (prismatic, [−0.2, 0.2])- l2
    /// -j3 (continuous)- l3.
    const ARM: &str = r#"<robot name="arm">
  <link name="base"/><link name="l1"/><link name="l2"/>
  <link name="l3"><inertial><mass value="1"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/><limit lower="0.5" upper="1" velocity="1" effort="1"/></joint>
  <joint name="j2" type="prismatic"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.3 0 0"/><axis xyz="1 0 0"/><limit lower="-0.2" upper="0.2" velocity="1" effort="1"/></joint>
  <joint name="j3" type="continuous"><parent link="l2"/><child link="l3"/>
    <origin xyz="0.2 0 0"/><axis xyz="0 0 1"/></joint>
</robot>"#;

    #[test]
    fn the_worst_joint_outside_its_limits_is_named_and_continuous_joints_have_none() {
        let robot = Robot::from_str(ARM, &ChainOptions::tip("l3")).unwrap();
        let of = |q: &[f64]| OutsideLimits::of(&robot, q, StartSource::Given);
        // on the limits is inside; a continuous joint may be anywhere
        assert_eq!(of(&[0.5, 0.2, 1e9]), None);
        assert_eq!(of(&[1.0, -0.2, -40.0]), None);
        let o = of(&[1.25, 0.3, 100.0]).unwrap();
        assert_eq!(
            (
                o.joint,
                o.name.as_str(),
                o.value,
                o.lower,
                o.upper,
                o.others
            ),
            (1, "j1", 1.25, 0.5, 1.0, 1),
            "j1 is 0.25 out, j2 0.1"
        );
        let o = of(&[0.6, -0.5, 0.0]).unwrap();
        assert_eq!((o.joint, o.name.as_str(), o.others), (2, "j2", 0));
        let line = o.to_string();
        assert!(line.contains("joint 2 (j2) at -0.5, 0.3 below its limits [-0.2, 0.2]"));
        assert!(line.contains("allow_outside_limits = true"), "{line}");
        assert!(!line.contains('\n'));
        // the spec refuses it, or lets it through and reports it
        let spec = ProblemSpec::default();
        assert!(matches!(
            spec.check_limits(&robot, &[0.6, -0.5, 0.0], StartSource::Seed),
            Err(crate::Error::OutsideLimits(OutsideLimits { joint: 2, .. }))
        ));
        let allowed = spec.allow_outside_limits(true);
        let found = allowed.check_limits(&robot, &[0.6, -0.5, 0.0], StartSource::Seed);
        assert_eq!(found.unwrap().map(|o| o.joint), Some(2));
        assert_eq!(
            allowed
                .check_limits(&robot, &[0.6, 0.0, 7.0], StartSource::Seed)
                .unwrap(),
            None
        );
    }
}
