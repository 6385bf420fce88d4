//! Mimic joints on a chain (docs/SPATIAL.md): which joints are the chain's
//! coordinates, and how the others follow them.

use crate::JointLimits;
use crate::error::UrdfErrorKind as K;
use cyclik_kinematics::{Coupling, Follow};
use std::collections::HashMap;

/// How the chain's moving joints (`moving`, with their `limits`) follow
/// its coordinates: the joints that mimic none, in chain order. A `<mimic>`
/// is followed to the joint that mimics none (q = multiplier·q' + offset at
/// each step); a joint off the chain is locked at 0, so a mimic of it is
/// held. Returns the coupling, the coordinates' joints and their limits,
/// each the intersection of its own and those of the joints that follow it.
pub(crate) fn couple(
    urdf: &urdf_rs::Robot,
    moving: &[usize],
    limits: &[Option<JointLimits>],
) -> Result<(Coupling, Vec<usize>, Vec<Option<JointLimits>>), K> {
    let by_name: HashMap<&str, usize> = urdf
        .joints
        .iter()
        .enumerate()
        .map(|(j, joint)| (joint.name.as_str(), j))
        .collect();
    // (the joint followed, scale, offset) for each joint of the chain
    let mut resolved = Vec::with_capacity(moving.len());
    for &j in moving {
        let (mut at, mut scale, mut offset) = (j, 1.0f64, 0.0f64);
        let mut seen = vec![j];
        while let Some(m) = &urdf.joints[at].mimic {
            let (a, b) = (m.multiplier.unwrap_or(1.0), m.offset.unwrap_or(0.0));
            if !(a.is_finite() && b.is_finite() && a != 0.0) {
                return Err(K::BadMimic {
                    joint: urdf.joints[at].name.clone(),
                    mimicked: m.joint.clone(),
                    multiplier: a,
                    offset: b,
                });
            }
            // checked when the link tree was read
            let next = by_name[m.joint.as_str()];
            (offset, scale) = (offset + scale * b, scale * a);
            if seen.contains(&next) {
                return Err(K::MimicCycle {
                    joints: seen.iter().map(|&k| urdf.joints[k].name.clone()).collect(),
                });
            }
            seen.push(next);
            at = next;
        }
        resolved.push((at, scale, offset));
    }
    let coordinates: Vec<usize> = moving
        .iter()
        .zip(&resolved)
        .filter(|(j, r)| r.0 == **j)
        .map(|(&j, _)| j)
        .collect();
    let mut out_limits: Vec<Option<JointLimits>> = moving
        .iter()
        .zip(limits)
        .filter(|(j, _)| coordinates.contains(j))
        .map(|(_, l)| *l)
        .collect();
    let mut follow = Vec::with_capacity(moving.len());
    for (k, (&j, &(at, a, b))) in moving.iter().zip(&resolved).enumerate() {
        let Some(i) = coordinates.iter().position(|&c| c == at) else {
            // what it mimics is off the chain (locked at 0) or fixed
            follow.push(Follow::held(b));
            continue;
        };
        follow.push(Follow::mimic(i, a, b));
        if at == j {
            continue;
        }
        // its limits on the joint it follows: lo ≤ a·q + b ≤ hi
        let Some(l) = limits[k] else { continue };
        let (lo, hi) = ((l.lower - b) / a, (l.upper - b) / a);
        let (lo, hi) = if a > 0.0 { (lo, hi) } else { (hi, lo) };
        let velocity = l.velocity / a.abs();
        let merged = match out_limits[i] {
            None => JointLimits {
                lower: lo,
                upper: hi,
                velocity,
            },
            Some(o) => JointLimits {
                lower: o.lower.max(lo),
                upper: o.upper.min(hi),
                velocity: match (o.velocity > 0.0, velocity > 0.0) {
                    (true, true) => o.velocity.min(velocity),
                    (true, false) => o.velocity,
                    _ => velocity,
                },
            },
        };
        if !(merged.lower <= merged.upper) {
            return Err(K::MimicOnChain {
                joint: urdf.joints[j].name.clone(),
                mimicked: urdf.joints[at].name.clone(),
                lower: merged.lower,
                upper: merged.upper,
            });
        }
        out_limits[i] = Some(merged);
    }
    let coupling = Coupling::new(coordinates.len(), &follow).map_err(K::Coupling)?;
    Ok((coupling, coordinates, out_limits))
}
