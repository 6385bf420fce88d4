//! What building a problem found out about its start and its arm: where
//! the start came from, the joints' names and limits, and what was wrong
//! but harmless.

use crate::{LimitsMode, OutsideLimits, StartSource};

/// Where a built problem's start posture came from
/// ([`crate::ProblemSpec::build_with_start`]).
#[derive(Clone, Debug, PartialEq)]
pub struct StartInfo {
    /// given, from the seed, or the best
    pub source: StartSource,
    /// the seed the search began from, when there was one
    pub seed: Option<Vec<f64>>,
    /// position limits (lower, upper) of each joint, `None` where it has
    /// none (continuous joints, planar arms)
    pub limits: Vec<Option<(f64, f64)>>,
    /// velocity limits of each joint (rad/s or m/s; the URDF's `velocity`),
    /// `None` where it has none or the URDF gives none (0); empty for planar
    /// arms
    pub velocity_limits: Vec<Option<f64>>,
    /// acceleration limits of the joints (`accel_limits`), when given
    pub accel_limits: Option<Vec<f64>>,
    /// what the limits do to the result (`limits`; default respect)
    pub limits_mode: LimitsMode,
    /// how far inside its limits each joint must stay under respect
    /// (`limit_margin`, rad; default 0)
    pub limit_margin: f64,
    /// the start posture's joint furthest outside its limits, when the spec
    /// allows that (`allow_outside_limits`; without it that is an error)
    pub outside_limits: Option<OutsideLimits>,
    /// the chain's joint names in chain order: a URDF's, or `q1`…`qn` for
    /// a planar arm
    pub joint_names: Vec<String>,
    /// the frame the task is given in: a URDF chain's base link, `base`
    /// for a planar arm
    pub base_frame: String,
    /// what was wrong with the input but harmless, one line each (e.g. the
    /// URDF's [`cyclik_urdf::Robot::warnings`]: a bad inertial on a link
    /// that enters no chain body); empty for planar arms
    pub warnings: Vec<String>,
}

impl StartInfo {
    /// The most any joint leaves [lower, upper] at the postures `qs` (0
    /// inside; 0 when no joint has limits).
    pub fn limit_violation<'a>(&self, qs: impl IntoIterator<Item = &'a [f64]>) -> f64 {
        let mut worst: f64 = 0.0;
        for q in qs {
            for (v, l) in q.iter().zip(&self.limits) {
                if let Some((lo, hi)) = l {
                    worst = worst.max(lo - v).max(v - hi);
                }
            }
        }
        worst
    }
}
