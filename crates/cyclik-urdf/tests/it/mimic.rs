//! Mimic joints against Pinocchio 4.1's (fixtures from
//! scripts/pinocchio_fixtures.py, `mimic_main`): the PR2's right arm from
//! r_shoulder_pan_link to its left finger tip, whose finger-tip joint
//! follows the finger joint (as in the file, and with multiplier −0.7 and
//! offset 0.1), and the Panda to its right finger, whose finger joint mimics
//! the other finger's, off the chain: held. 20 random states each; the same
//! tolerance as the other Pinocchio fixtures (only round-off separates the
//! two sides).

use crate::pinocchio::{State, TOL, flat, worst};
use cyclik_kinematics::Follow;
use cyclik_urdf::{ChainOptions, Robot, UrdfErrorKind};
use serde::Deserialize;

#[derive(Deserialize)]
struct Fixtures {
    gravity: [f64; 3],
    robots: Vec<RobotFixture>,
}

#[derive(Deserialize)]
struct RobotFixture {
    urdf: String,
    base: Option<String>,
    tip: String,
    replace: Option<[String; 3]>,
    joints: Vec<String>,
    states: Vec<State>,
}

fn repo(path: &str) -> String {
    format!("{}/../../{path}", env!("CARGO_MANIFEST_DIR"))
}

/// The URDF text with `old` replaced by `new` inside joint `name`'s element
/// (the script's `replaced`).
fn replaced(text: &str, replace: &Option<[String; 3]>) -> String {
    let Some([name, old, new]) = replace else {
        return text.to_string();
    };
    let start = text.find(&format!("<joint name=\"{name}\"")).unwrap();
    let end = start + text[start..].find("</joint>").unwrap();
    let block = &text[start..end];
    assert_eq!(block.matches(old.as_str()).count(), 1, "{block}");
    format!(
        "{}{}{}",
        &text[..start],
        block.replace(old, new),
        &text[end..]
    )
}

fn load(fx: &RobotFixture) -> Robot {
    let text = replaced(
        &std::fs::read_to_string(repo(&fx.urdf)).unwrap(),
        &fx.replace,
    );
    let mut opts = ChainOptions::tip(&fx.tip);
    opts.base = fx.base.clone();
    Robot::from_str_named(&text, &fx.urdf, &opts).expect("robot loads")
}

fn fixtures() -> Fixtures {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/pinocchio_mimic.json"
    ))
    .unwrap();
    serde_json::from_str(&text).unwrap()
}

#[test]
fn mimic_chains_match_pinocchio() {
    let fx = fixtures();
    assert_eq!(fx.robots.len(), 3);
    let mut max = [0.0f64; 7];
    for r in &fx.robots {
        let robot = load(r);
        // 8 joints, 7 coordinates: the mimic joint is no coordinate
        assert_eq!(robot.joint_names(), r.joints.as_slice(), "{}", r.tip);
        assert_eq!((robot.dof(), robot.chain().joints()), (7, 8), "{}", r.tip);
        assert_eq!(r.states.len(), 20);
        for s in &r.states {
            let n = robot.dof();
            let t = robot.chain().tip(&s.q, &s.qd);
            let rot: Vec<f64> = t.rotation.iter().flatten().copied().collect();
            let jac: Vec<f64> = (0..6).flat_map(|k| t.jacobian.a[k][..n].to_vec()).collect();
            let f = robot.chain().frames(&s.q);
            let (m, c) = robot.bodies().mass_and_bias_in(&f, &s.qd);
            let g = robot.bodies().gravity(&f, fx.gravity);
            let mm: Vec<f64> = (0..n).flat_map(|i| m[i][..n].to_vec()).collect();
            let errs = [
                worst(&t.position, &s.position),
                worst(&rot, &flat(&s.rotation)),
                worst(&jac, &flat(&s.jacobian)),
                worst(&t.jdot_qd[..6], &s.jdot_qd),
                worst(&mm, &flat(&s.mass_matrix)),
                worst(&c[..n], &s.coriolis),
                worst(&g[..n], &s.gravity),
            ];
            for (k, e) in errs.iter().enumerate() {
                assert!(
                    *e <= TOL,
                    "{} q = {:?}: quantity {k} off by {e:e}",
                    r.tip,
                    s.q
                );
                max[k] = max[k].max(*e);
            }
            // the separate entry points and inspect agree with the fused one
            assert_eq!(robot.bodies().mass_matrix_in(&f), m);
            assert_eq!(robot.bodies().bias_in(&f, &s.qd), c);
            let ins = robot.inspect(&s.q, &s.qd).unwrap();
            assert_eq!(ins.coriolis, c[..n].to_vec());
            let e: f64 = 0.5
                * (0..n)
                    .map(|i| (0..n).map(|k| s.qd[i] * m[i][k] * s.qd[k]).sum::<f64>())
                    .sum::<f64>();
            assert!((ins.kinetic_energy - e).abs() <= TOL * e.max(1.0));
        }
    }
    eprintln!("worst scaled error (p, R, J, J̇q̇, M, Cq̇, g): {max:?}");
}

#[test]
fn a_mimic_joint_follows_its_coordinate_and_its_limits_bound_it() {
    let fx = fixtures();
    let plain = load(&fx.robots[0]);
    let scaled = load(&fx.robots[1]);
    // the finger-tip joint (the 8th) follows the finger (coordinate 7)
    let c = scaled.chain().coupling();
    assert_eq!(c.follow(7), Follow::mimic(6, -0.7, 0.1));
    assert_eq!(
        plain.chain().coupling().follow(7),
        Follow::mimic(6, 1.0, 0.0)
    );
    assert_eq!(c.follow(0), Follow::coordinate(0));
    // the finger's limits [0, 0.548] met with the tip's: 0 ≤ −0.7 q + 0.1 ≤ 0.548
    let finger = scaled.limits()[6].unwrap();
    assert_eq!((finger.lower, finger.upper), (0.0, 0.1 / 0.7));
    assert_eq!(finger.velocity, 0.5);
    assert_eq!(plain.limits()[6].unwrap().upper, 0.548);
    // the Panda's right finger is held where the locked left finger puts it
    let panda = load(&fx.robots[2]);
    assert_eq!(panda.chain().coupling().follow(7), Follow::held(0.0));
    assert_eq!(
        panda.locked_joints(),
        ["panda_finger_joint1"],
        "the left finger is locked, the right one is on the chain"
    );
}

#[test]
fn mimic_cycles_and_bad_multipliers_are_refused() {
    let fx = fixtures();
    let r = &fx.robots[0];
    let text = std::fs::read_to_string(repo(&r.urdf)).unwrap();
    let mut opts = ChainOptions::tip(&r.tip);
    opts.base = r.base.clone();
    let edit = |name: &str, old: &str, new: &str| {
        let t = replaced(&text, &Some([name.into(), old.into(), new.into()]));
        Robot::from_str_named(&t, "pr2.urdf", &opts).unwrap_err()
    };
    let e = edit(
        "r_gripper_l_finger_tip_joint",
        r#"multiplier="1""#,
        r#"multiplier="0""#,
    );
    assert!(
        matches!(&e.kind, UrdfErrorKind::BadMimic { joint, multiplier, .. }
            if joint == "r_gripper_l_finger_tip_joint" && *multiplier == 0.0),
        "{e}"
    );
    // the finger mimics its own tip: each follows the other
    let t = replaced(
        &text,
        &Some([
            "r_gripper_l_finger_joint".into(),
            "<axis".into(),
            r#"<mimic joint="r_gripper_l_finger_tip_joint" /><axis"#.into(),
        ]),
    );
    let e = Robot::from_str_named(&t, "pr2.urdf", &opts).unwrap_err();
    assert_eq!(
        e.kind,
        UrdfErrorKind::MimicCycle {
            joints: vec![
                "r_gripper_l_finger_joint".into(),
                "r_gripper_l_finger_tip_joint".into()
            ]
        },
        "{e}"
    );
    assert!(e.to_string().contains("form a cycle"), "{e}");
    // limits that leave the pair no common range
    let e = edit(
        "r_gripper_l_finger_tip_joint",
        r#"offset="0""#,
        r#"offset="2""#,
    );
    assert!(
        matches!(&e.kind, UrdfErrorKind::MimicOnChain { joint, mimicked, lower, upper }
            if joint == "r_gripper_l_finger_tip_joint" && mimicked == "r_gripper_l_finger_joint"
                && lower > upper),
        "{e}"
    );
    assert!(e.to_string().contains("cannot move together"), "{e}");
}
