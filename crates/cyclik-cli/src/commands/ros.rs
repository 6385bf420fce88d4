//! `--trajectory FILE.yaml` (or `.json`): the motion as a ROS 2
//! `trajectory_msgs/msg/JointTrajectory` ([`cyclik::sampling::JointTrajectory`]),
//! written atomically, and the warning for a velocity step at its seams.

use super::table::Trajectory;
use crate::failure::Failure;
use crate::json::SeamJson;
use cyclik::output::Output;
use cyclik::sampling::{JointSample, JointTrajectory};
use cyclik::{Chain, Error, SpecProblem, StartInfo, Task};
use std::io::Write;
use std::path::Path;

/// How a ROS 2 JointTrajectory file is written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum RosFormat {
    Yaml,
    Json,
}

/// The message of the sampled cycle `tr` (rows t, q, q̇, q̈, x) repeated
/// `cycles` times.
pub(crate) fn message(
    p: &SpecProblem,
    info: &StartInfo,
    tr: &Trajectory,
    cycles: usize,
) -> Result<JointTrajectory, Error> {
    let n = p.chain().dof();
    let samples: Vec<JointSample<'_>> = tr
        .rows
        .iter()
        .map(|r| JointSample {
            t: r[0],
            q: &r[1..1 + n],
            qd: &r[1 + n..1 + 2 * n],
            qdd: &r[1 + 2 * n..1 + 3 * n],
        })
        .collect();
    JointTrajectory::cycles(
        &info.base_frame,
        info.joint_names.clone(),
        p.task().period(),
        cycles,
        &samples,
    )
}

/// Writes the message as YAML (serde_yaml_ng) or JSON, atomically.
pub(crate) fn write(
    p: &SpecProblem,
    info: &StartInfo,
    tr: &Trajectory,
    cycles: usize,
    path: &Path,
    format: RosFormat,
) -> Result<(), Failure> {
    let msg = message(p, info, tr, cycles)?;
    let text = match format {
        RosFormat::Yaml => serde_yaml_ng::to_string(&msg).map_err(|e| e.to_string()),
        RosFormat::Json => serde_json::to_string(&msg)
            .map(|t| t + "\n")
            .map_err(|e| e.to_string()),
    };
    // the message holds names and finite numbers: neither writer refuses it
    let text = text.map_err(|e| Error::BadInput {
        what: "trajectory",
        message: format!("{}: the message could not be written: {e}", path.display()),
    })?;
    let mut out = Output::create(path)?;
    out.write_all(text.as_bytes())
        .map_err(|e| crate::format::write_error(&out, e))?;
    crate::format::commit(out)?;
    Ok(())
}

/// When more than one cycle is written and q̇ steps at the seam by more
/// than the integrator resolves (1e3·tol, as the summary judges a jump):
/// one line naming the step and the joint.
pub(crate) fn seam_warning(
    p: &SpecProblem,
    info: &StartInfo,
    seam: &SeamJson,
    cycles: usize,
) -> Option<String> {
    if cycles < 2 {
        return None;
    }
    let (j, step) = seam
        .qd
        .iter()
        .map(|v| v.abs())
        .enumerate()
        .fold(
            (0, 0.0),
            |best, (i, v)| if v > best.1 { (i, v) } else { best },
        );
    (step > 1e3 * p.tol()).then(|| {
        format!(
            "the trajectory repeats {cycles} cycles of a motion whose velocity steps at each seam by up to {} rad/s, or m/s for a prismatic joint (joint {}): a controller sees that step; `cyclik periodic` gives a motion that closes in velocity too",
            cyclik::periodic::human(step),
            info.joint_names.get(j).map_or("?", String::as_str)
        )
    })
}
