//! The arm of a problem at one state (q, q̇): its kinematics and dynamics,
//! the one inspection the command line's `inspect` and Python's
//! `Problem.inspect` show.

use crate::{Error, ProblemSpec};
use cyclik_dynamics::PointMasses;
use cyclik_kinematics::{Chain, PlanarChain, check_len, manipulability};
use cyclik_urdf::Robot;
use serde::Serialize;

/// Gravity of a planar arm: along −y, m/s².
pub(crate) const PLANAR_GRAVITY: [f64; 2] = [0.0, -9.81];

/// The kinematics and dynamics of an arm at (q, q̇), in plain vectors; every
/// value finite.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[non_exhaustive]
pub struct Inspection {
    /// the chain's base link (`None` for a planar arm)
    pub base: Option<String>,
    /// the chain's tip link (`None` for a planar arm)
    pub tip: Option<String>,
    /// the moving joints' names (`q1`, … for a planar arm)
    pub joints: Vec<String>,
    /// each joint's position limits [lower, upper] (a robot's URDF, a planar
    /// arm's `lower` and `upper`); `None` for a joint without limits
    pub limits: Vec<Option<[f64; 2]>>,
    /// the tip position (x, y, z in the base frame for a robot; x, y for a
    /// planar arm)
    pub position: Vec<f64>,
    /// the tip rotation (tip → base) by rows; `None` for a planar arm
    pub rotation: Option<[[f64; 3]; 3]>,
    /// J, m rows of n (a robot's linear, then angular velocity rows, base
    /// frame)
    pub jacobian: Vec<Vec<f64>>,
    /// J̇q̇ (m)
    pub jdot_qd: Vec<f64>,
    /// Yoshikawa's manipulability √det(JJᵀ)
    pub manipulability: f64,
    /// M(q), n rows of n: a robot's URDF inertials, or a planar arm's
    /// point masses (as given, else unit)
    pub mass_matrix: Vec<Vec<f64>>,
    /// C(q, q̇)q̇ (n)
    pub coriolis: Vec<f64>,
    /// the gravity torque g(q) (n): gravity along −z for a robot, −y for a
    /// planar arm, 9.81 m/s²
    pub gravity: Vec<f64>,
    /// ½q̇ᵀM(q)q̇
    pub kinetic_energy: f64,
}

impl ProblemSpec {
    /// The arm of this problem at (q, q̇) (q̇ zero when `None`): the URDF's
    /// chain from `robot`, else the planar arm of `links` and `masses`.
    pub fn inspect(&self, q: &[f64], qd: Option<&[f64]>) -> Result<Inspection, Error> {
        self.inspect_with(self.robot()?.as_ref(), q, qd)
    }

    /// [`ProblemSpec::inspect`] with the spec's robot already read.
    pub fn inspect_with(
        &self,
        robot: Option<&Robot>,
        q: &[f64],
        qd: Option<&[f64]>,
    ) -> Result<Inspection, Error> {
        let n = match robot {
            Some(r) => r.dof(),
            None => self.lengths().len(),
        };
        let zeros = vec![0.0; n];
        let qd = qd.unwrap_or(&zeros);
        check_len("q", q, n)?;
        check_len("qd", qd, n)?;
        for (what, v) in [("q", q), ("qd", qd)] {
            if let Some(bad) = v.iter().find(|x| !x.is_finite()) {
                return Err(Error::BadInput {
                    what,
                    message: format!("{bad} is not a finite number: give finite numbers"),
                });
            }
        }
        let i = match robot {
            Some(r) => of_robot(r, q, qd)?,
            None => self.of_planar(q, qd)?,
        };
        let values = i
            .position
            .iter()
            .chain(i.rotation.iter().flatten().flatten())
            .chain(i.jacobian.iter().flatten())
            .chain(&i.jdot_qd)
            .chain(i.mass_matrix.iter().flatten())
            .chain(&i.coriolis)
            .chain(&i.gravity)
            .chain([&i.kinetic_energy, &i.manipulability]);
        if values.into_iter().any(|v| !v.is_finite()) {
            return Err(Error::BadInput {
                what: "state",
                message: format!(
                    "at q = {}, qd = {} the kinematics or dynamics overflow (a value is not finite): give smaller q and qd",
                    cyclik_periodic::human_vec(q),
                    cyclik_periodic::human_vec(qd)
                ),
            });
        }
        Ok(i)
    }

    fn of_planar(&self, q: &[f64], qd: &[f64]) -> Result<Inspection, Error> {
        let chain = PlanarChain::new(self.lengths())?;
        let n = chain.dof();
        let masses = match &self.masses {
            Some(m) => PointMasses::new(&chain, m)?,
            None => PointMasses::unit(&chain),
        };
        let k = chain.kinematics_in(q, qd);
        let (m, c) = masses.inertia_and_coriolis(&chain, q, qd);
        let g = masses.gravity(&chain, q, &PLANAR_GRAVITY);
        let limits = self.planar_limits_of(n)?;
        Ok(Inspection {
            base: None,
            tip: None,
            limits: if limits.is_empty() {
                vec![None; n]
            } else {
                limits.iter().map(|l| l.map(|(a, b)| [a, b])).collect()
            },
            joints: crate::planar::planar_names(n),
            position: k.x[..2].to_vec(),
            rotation: None,
            jacobian: (0..2).map(|r| k.jac.a[r][..n].to_vec()).collect(),
            jdot_qd: k.jdot_qdot[..2].to_vec(),
            manipulability: manipulability(&k.jac),
            mass_matrix: (0..n).map(|r| m[r][..n].to_vec()).collect(),
            coriolis: c[..n].to_vec(),
            gravity: g[..n].to_vec(),
            kinetic_energy: masses.kinetic_energy(&chain, q, qd),
        })
    }
}

fn of_robot(robot: &Robot, q: &[f64], qd: &[f64]) -> Result<Inspection, Error> {
    let i = robot.inspect(q, qd)?;
    Ok(Inspection {
        base: Some(robot.base().to_string()),
        tip: Some(robot.tip().to_string()),
        limits: robot
            .limits()
            .iter()
            .map(|l| l.as_ref().map(|l| [l.lower, l.upper]))
            .collect(),
        manipulability: manipulability(&robot.chain().holding_axis_at(q).jacobian(q)),
        joints: i.joints,
        position: i.position.to_vec(),
        rotation: Some(i.rotation),
        jacobian: i.jacobian,
        jdot_qd: i.jdot_qd,
        mass_matrix: i.mass_matrix,
        coriolis: i.coriolis,
        gravity: i.gravity,
        kinetic_energy: i.kinetic_energy,
    })
}
