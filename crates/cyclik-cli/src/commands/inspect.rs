//! `cyclik inspect`: the kinematics and dynamics of the arm at one state.

use crate::app::Failure;
use crate::args::InspectArgs;
use crate::json::{InspectJson, line};
use cyclik::{Chain, Error, PlanarChain, PointMasses, check_len_of};

/// Gravity of a planar arm: along −y, m/s².
const PLANAR_GRAVITY: [f64; 2] = [0.0, -9.81];

pub(super) fn run(a: InspectArgs) -> Result<(), Failure> {
    let spec = a.problem.spec()?;
    let json = match spec.robot()? {
        Some(robot) => {
            for w in robot.warnings() {
                eprintln!("cyclik: warning: {w}");
            }
            let n = robot.dof();
            let qd = a.qd.clone().unwrap_or_else(|| vec![0.0; n]);
            let i = robot.inspect(&a.q, &qd).map_err(Error::from)?;
            InspectJson {
                joints: i.joints,
                position: i.position.to_vec(),
                rotation: Some(i.rotation.iter().map(|r| r.to_vec()).collect()),
                jacobian: i.jacobian,
                jdot_qd: i.jdot_qd,
                mass_matrix: i.mass_matrix,
                coriolis: i.coriolis,
                gravity: i.gravity,
                kinetic_energy: i.kinetic_energy,
            }
        }
        None => {
            let chain = PlanarChain::new(&spec.links).map_err(Error::from)?;
            let n = chain.dof();
            let qd = a.qd.clone().unwrap_or_else(|| vec![0.0; n]);
            check_len_of("q", &a.q, n).map_err(Error::from)?;
            check_len_of("qd", &qd, n).map_err(Error::from)?;
            let masses = match &spec.masses {
                Some(m) => PointMasses::new(&chain, m).map_err(Error::from)?,
                None => PointMasses::unit(&chain),
            };
            let k = chain.kinematics_in(&a.q, &qd);
            let (m, c) = masses.inertia_and_coriolis(&chain, &a.q, &qd);
            let g = masses.gravity(&chain, &a.q, &PLANAR_GRAVITY);
            InspectJson {
                joints: (1..=n).map(|i| format!("joint{i}")).collect(),
                position: k.x[..2].to_vec(),
                rotation: None,
                jacobian: (0..2).map(|r| k.jac.a[r][..n].to_vec()).collect(),
                jdot_qd: k.jdot_qdot[..2].to_vec(),
                mass_matrix: (0..n).map(|r| m[r][..n].to_vec()).collect(),
                coriolis: c[..n].to_vec(),
                gravity: g[..n].to_vec(),
                kinetic_energy: masses.kinetic_energy(&chain, &a.q, &qd),
            }
        }
    };
    let values = json
        .position
        .iter()
        .chain(json.rotation.iter().flatten().flatten())
        .chain(json.jacobian.iter().flatten())
        .chain(&json.jdot_qd)
        .chain(json.mass_matrix.iter().flatten())
        .chain(&json.coriolis)
        .chain(&json.gravity)
        .chain([&json.kinetic_energy]);
    if values.into_iter().any(|v| !v.is_finite()) {
        return Err(Error::BadInput {
            what: "state",
            message: format!(
                "at q = {}, qd = {} the kinematics or dynamics overflow (a value is not finite): give smaller q and qd",
                cyclik::human_vec(&a.q),
                a.qd.as_deref().map_or("0".into(), cyclik::human_vec)
            ),
        }
        .into());
    }
    if a.json {
        crate::format::outln(&line(&json))?;
    } else {
        crate::format::outln(
            &serde_json::to_string_pretty(&json).unwrap_or_else(|e| e.to_string()),
        )?;
    }
    Ok(())
}
