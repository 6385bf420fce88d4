//! A rigid placement (URDF's `<origin xyz rpy>`): a rotation and a
//! translation from a child frame to its parent.

use crate::vec3::{self, M3, V3};

/// Tolerance on |‖axis‖ − 1| and on |RᵀR − I| of a placement.
pub const UNIT_TOL: f64 = 1e-9;

/// A rigid placement: x_parent = rotation · x_child + translation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placement {
    /// child → parent rotation, by rows
    pub rotation: M3<f64>,
    /// the child origin in the parent frame
    pub translation: V3<f64>,
}

impl Default for Placement {
    fn default() -> Self {
        Self::identity()
    }
}

impl Placement {
    /// The identity placement.
    pub fn identity() -> Self {
        Self {
            rotation: vec3::identity(),
            translation: [0.0; 3],
        }
    }

    /// URDF's `<origin xyz rpy>`: R = Rz(yaw) Ry(pitch) Rx(roll).
    pub fn from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Self {
        let (sr, cr) = rpy[0].sin_cos();
        let (sp, cp) = rpy[1].sin_cos();
        let (sy, cy) = rpy[2].sin_cos();
        let rotation = [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ];
        Self {
            rotation,
            translation: xyz,
        }
    }

    /// self ∘ other: first `other`, then `self` (parent ← mid ← child).
    pub fn then(&self, other: &Placement) -> Placement {
        let t = vec3::mul_mv(&self.rotation, &other.translation);
        Placement {
            rotation: vec3::mul_mm(&self.rotation, &other.rotation),
            translation: vec3::add(&self.translation, &t),
        }
    }

    /// A point of the child frame in the parent frame.
    pub fn apply(&self, p: &V3<f64>) -> V3<f64> {
        vec3::add(&self.translation, &vec3::mul_mv(&self.rotation, p))
    }

    pub(crate) fn finite(&self) -> bool {
        self.rotation.iter().flatten().all(|v| v.is_finite())
            && self.translation.iter().all(|v| v.is_finite())
    }

    /// Largest entry of |RᵀR − I|.
    pub(crate) fn orthonormality_defect(&self) -> f64 {
        let r = &self.rotation;
        let mut worst: f64 = 0.0;
        for i in 0..3 {
            for j in 0..3 {
                let d: f64 = (0..3).map(|k| r[k][i] * r[k][j]).sum();
                worst = worst.max((d - if i == j { 1.0 } else { 0.0 }).abs());
            }
        }
        worst
    }
}
