//! Everything `cyclik inspect` prints for a spatial arm at one state (docs/SPATIAL.md).

use crate::Robot;
use cyclik_kinematics::{MAX_DOF, check_len};

/// Gravity of docs/SPATIAL.md: (0, 0, −9.81) m/s² in the base frame.
pub const GRAVITY: [f64; 3] = [0.0, 0.0, -9.81];

/// Kinematics and dynamics of a [`Robot`] at (q, q̇), in plain vectors.
#[derive(Clone, Debug, PartialEq)]
pub struct Inspection {
    /// the moving joints
    pub joints: Vec<String>,
    /// tip position, base frame
    pub position: [f64; 3],
    /// tip rotation (tip → base), by rows
    pub rotation: [[f64; 3]; 3],
    /// m rows of n: linear then angular velocity of the tip, base frame
    pub jacobian: Vec<Vec<f64>>,
    /// J̇q̇ (m): classical acceleration of the tip point, then angular acceleration
    pub jdot_qd: Vec<f64>,
    /// M(q), n rows of n
    pub mass_matrix: Vec<Vec<f64>>,
    /// C(q, q̇)q̇
    pub coriolis: Vec<f64>,
    /// g(q) for [`GRAVITY`]
    pub gravity: Vec<f64>,
    /// ½q̇ᵀM(q)q̇
    pub kinetic_energy: f64,
}

impl Robot {
    /// The [`Inspection`] at (q, q̇); q and q̇ must have n finite entries.
    pub fn inspect(
        &self,
        q: &[f64],
        qd: &[f64],
    ) -> Result<Inspection, cyclik_kinematics::KinematicsError> {
        let n = self.dof();
        check_len("q", q, n)?;
        check_len("q̇", qd, n)?;
        // a tool axis is held where it points at q: the axis rows at q
        let chain = self.chain().holding_axis_at(q);
        let f = chain.frames(q);
        let t = chain.tip_of(&f, qd);
        let (p, r, j, a) = (t.position, t.rotation, t.jacobian, t.jdot_qd);
        let (m, c) = self.bodies().mass_and_bias_in(&f, qd);
        let g = self.bodies().gravity(&f, GRAVITY);
        let rows = |mat: &[[f64; MAX_DOF]], k: usize| -> Vec<Vec<f64>> {
            mat[..k].iter().map(|row| row[..n].to_vec()).collect()
        };
        Ok(Inspection {
            joints: self.joint_names().to_vec(),
            position: p,
            rotation: r,
            jacobian: rows(&j.a, j.rows),
            jdot_qd: a[..j.rows].to_vec(),
            mass_matrix: rows(&m, n),
            coriolis: c[..n].to_vec(),
            gravity: g[..n].to_vec(),
            kinetic_energy: self.bodies().kinetic_energy(&f, qd),
        })
    }
}
