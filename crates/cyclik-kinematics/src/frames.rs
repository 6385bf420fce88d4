//! The posture of a serial kinematic tree in the base frame: what rigid-body
//! dynamics needs from the kinematics.

use crate::{MAX_DOF, Real};

/// How a joint moves its body: about its axis, or along it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum JointKind {
    /// rotation about the axis, q in radians
    #[default]
    Revolute,
    /// translation along the axis, q in metres
    Prismatic,
}

/// Joint axes and body frames of a serial chain at one posture, all in the
/// base frame. A plain data carrier: the fields are public.
///
/// Body i is the body moved by joint i (0-based here, 1-based in messages);
/// its frame is the joint-i frame after the joint's motion: rotation
/// `rot[i]` (body → base, v_base = R v_body) and position `origin[i]`, a point
/// on the joint's axis. The axis `axis[i]` is a unit vector. Entries beyond
/// `joints` are unspecified (zero or identity).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frames<T = f64> {
    /// number of joints (= bodies) n
    pub joints: usize,
    /// joint kinds
    pub kind: [JointKind; MAX_DOF],
    /// unit joint axes, base frame
    pub axis: [[T; 3]; MAX_DOF],
    /// joint-frame origins (points on the axes) = body-frame positions, base frame
    pub origin: [[T; 3]; MAX_DOF],
    /// body → base rotations
    pub rot: [[[T; 3]; 3]; MAX_DOF],
}

impl<T: Real> Frames<T> {
    /// n joints, all revolute, axes and origins zero, rotations the identity:
    /// a carrier to fill in.
    pub fn empty(joints: usize) -> Self {
        debug_assert!(joints <= MAX_DOF);
        Self {
            joints,
            kind: [JointKind::Revolute; MAX_DOF],
            axis: [[T::zero(); 3]; MAX_DOF],
            origin: [[T::zero(); 3]; MAX_DOF],
            rot: [crate::vec3::identity(); MAX_DOF],
        }
    }

    /// The position of body i.
    #[inline(always)]
    pub fn pos(&self, i: usize) -> &[T; 3] {
        &self.origin[i]
    }
}
