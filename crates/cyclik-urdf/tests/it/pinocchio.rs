//! Kinematics and dynamics of the committed robots against Pinocchio 4.1
//! (fixtures from scripts/pinocchio_fixtures.py, 20 random states per robot;
//! 5 per chain of 5 to 8 joints of data/robots/snake16.urdf, whose rail and
//! lift are prismatic and whose links carry full inertia tensors).
//!
//! Tolerance: 1e-12 on |ours − Pinocchio's| scaled by max(1, ‖reference‖∞)
//! of each quantity (absolute for the O(1) kinematics, relative for the
//! gravity torques of tens of N·m). Both sides are the same exact formulas
//! evaluated in a different order, so only round-off separates them.

use cyclik_urdf::{ChainOptions, Robot};
use serde::Deserialize;

pub(crate) const TOL: f64 = 1e-12;

#[derive(Deserialize)]
struct Fixtures {
    gravity: [f64; 3],
    robots: Vec<RobotFixture>,
}

#[derive(Deserialize)]
struct RobotFixture {
    urdf: String,
    tip: String,
    joints: Vec<String>,
    locked: Vec<String>,
    states: Vec<State>,
}

/// One state of a fixture, with Pinocchio's values there (the mimic
/// fixtures' too).
#[derive(Deserialize)]
pub(crate) struct State {
    pub(crate) q: Vec<f64>,
    pub(crate) qd: Vec<f64>,
    pub(crate) position: Vec<f64>,
    pub(crate) rotation: Vec<Vec<f64>>,
    pub(crate) jacobian: Vec<Vec<f64>>,
    pub(crate) jdot_qd: Vec<f64>,
    pub(crate) mass_matrix: Vec<Vec<f64>>,
    pub(crate) coriolis: Vec<f64>,
    pub(crate) gravity: Vec<f64>,
}

fn fixtures() -> Fixtures {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/pinocchio.json"
    ))
    .expect("fixtures present");
    serde_json::from_str(&text).expect("fixtures parse")
}

fn load(fx: &RobotFixture) -> Robot {
    let path = format!("{}/../../{}", env!("CARGO_MANIFEST_DIR"), fx.urdf);
    Robot::from_file(path, &ChainOptions::tip(&fx.tip)).expect("robot loads")
}

/// Worst |a − b| / max(1, ‖b‖∞) over the entries.
pub(crate) fn worst(ours: &[f64], theirs: &[f64]) -> f64 {
    assert_eq!(ours.len(), theirs.len());
    let scale = theirs.iter().fold(1.0f64, |a, v| a.max(v.abs()));
    ours.iter()
        .zip(theirs)
        .map(|(a, b)| (a - b).abs() / scale)
        .fold(0.0, f64::max)
}

pub(crate) fn flat(m: &[Vec<f64>]) -> Vec<f64> {
    m.iter().flatten().copied().collect()
}

fn each_state(mut check: impl FnMut(&str, &Robot, &State, [f64; 3])) {
    let fx = fixtures();
    // the Panda, the UR5, and the snake's chains of 5, 6, 7 and 8 joints
    let tips: Vec<&str> = fx.robots.iter().map(|r| r.tip.as_str()).collect();
    assert_eq!(
        tips,
        [
            "panda_hand_tcp",
            "tool0",
            "link_5",
            "link_6",
            "link_7",
            "link_8"
        ]
    );
    for r in &fx.robots {
        let robot = load(r);
        assert_eq!(robot.joint_names(), r.joints.as_slice(), "{}", r.urdf);
        assert_eq!(robot.locked_joints(), r.locked.as_slice(), "{}", r.urdf);
        let snake = r.urdf.ends_with("snake16.urdf");
        assert_eq!(r.states.len(), if snake { 5 } else { 20 }, "{}", r.tip);
        if snake {
            let n: usize = r.tip["link_".len()..].parse().unwrap();
            assert_eq!(robot.joint_names().len(), n, "{}", r.tip);
        }
        for s in &r.states {
            check(&r.urdf, &robot, s, fx.gravity);
        }
    }
}

#[test]
fn tip_pose_jacobian_and_jdot_qdot_match_pinocchio() {
    let mut max = [0.0f64; 4];
    each_state(|name, robot, s, _| {
        let n = robot.dof();
        let t = robot.chain().tip(&s.q, &s.qd);
        let (p, r, j, a) = (t.position, t.rotation, t.jacobian, t.jdot_qd);
        let rot: Vec<f64> = r.iter().flatten().copied().collect();
        let jac: Vec<f64> = (0..6).flat_map(|k| j.a[k][..n].to_vec()).collect();
        let errs = [
            worst(&p, &s.position),
            worst(&rot, &flat(&s.rotation)),
            worst(&jac, &flat(&s.jacobian)),
            worst(&a[..6], &s.jdot_qd),
        ];
        for (k, e) in errs.iter().enumerate() {
            assert!(*e <= TOL, "{name} q = {:?}: quantity {k} off by {e:e}", s.q);
            max[k] = max[k].max(*e);
        }
    });
    eprintln!(
        "worst scaled error: position {:e}, rotation {:e}, J {:e}, J̇q̇ {:e}",
        max[0], max[1], max[2], max[3]
    );
}

#[test]
fn mass_matrix_bias_and_gravity_match_pinocchio() {
    let mut max = [0.0f64; 3];
    each_state(|name, robot, s, g| {
        let n = robot.dof();
        let f = robot.chain().frames(&s.q);
        let (m, c) = robot.bodies().mass_and_bias_in(&f, &s.qd);
        let grav = robot.bodies().gravity(&f, g);
        let mm: Vec<f64> = (0..n).flat_map(|r| m[r][..n].to_vec()).collect();
        let errs = [
            worst(&mm, &flat(&s.mass_matrix)),
            worst(&c[..n], &s.coriolis),
            worst(&grav[..n], &s.gravity),
        ];
        for (k, e) in errs.iter().enumerate() {
            assert!(*e <= TOL, "{name} q = {:?}: quantity {k} off by {e:e}", s.q);
            max[k] = max[k].max(*e);
        }
        // Robot::inspect reports the same numbers
        let ins = robot.inspect(&s.q, &s.qd).unwrap();
        assert_eq!(ins.coriolis, c[..n].to_vec());
        assert_eq!(ins.gravity, grav[..n].to_vec());
        assert_eq!((ins.jacobian.len(), ins.jacobian[0].len()), (6, n));
        let e: f64 = (0..n)
            .map(|r| {
                (0..n)
                    .map(|k| s.qd[r] * s.mass_matrix[r][k] * s.qd[k])
                    .sum::<f64>()
            })
            .sum::<f64>()
            * 0.5;
        assert!((ins.kinetic_energy - e).abs() <= TOL * e.max(1.0));
        // the separate entry points agree with the fused one
        let m2 = robot.bodies().mass_matrix_in(&f);
        let c2 = robot.bodies().bias_in(&f, &s.qd);
        assert_eq!(m2, m);
        assert_eq!(c2, c);
    });
    eprintln!(
        "worst scaled error: M {:e}, Cq̇ {:e}, g {:e}",
        max[0], max[1], max[2]
    );
}
