//! The Panda through the `Chain` and `Inertia` traits, as the periodic crate
//! sees it: link points against finite differences, the task kinematics and
//! the rigid-body M, V against the inherent algorithms, the residual.

use cyclik_dynamics::Inertia;
use cyclik_kinematics::{Chain, MAX_DOF, TaskSpace};
use cyclik_urdf::{ChainOptions, Robot};

fn panda() -> Robot {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../data/robots/panda.urdf");
    Robot::from_file(path, &ChainOptions::tip("panda_hand_tcp")).unwrap()
}

const Q: [f64; 7] = [0.1, -0.6, 0.2, -2.1, 0.15, 1.6, 0.8];
const QD: [f64; 7] = [0.3, -0.2, 0.5, 0.4, -0.6, 0.25, 0.7];

fn shifted(h: f64) -> Vec<f64> {
    Q.iter().zip(&QD).map(|(q, v)| q + h * v).collect()
}

#[test]
fn link_points_match_finite_differences() {
    let robot = panda();
    let chain = robot.chain();
    let f = chain.link_frames_in(&Q, &QD);
    let h = 1e-6;
    let (fp, fm) = (
        chain.link_frames_in(&shifted(h), &QD),
        chain.link_frames_in(&shifted(-h), &QD),
    );
    // central differences: truncation ~h²·|p'''| ≤ 1e-12·(reach·|q̇|³ ~ 1), round-off ~1e-16/h
    for i in 0..7 {
        for k in 0..3 {
            let jq: f64 = (0..7).map(|c| f.jac[i].a[k][c] * QD[c]).sum();
            let dp = (fp.pos[i][k] - fm.pos[i][k]) / (2.0 * h);
            assert!(
                (jq - dp).abs() < 1e-8,
                "J of point {} row {k}: {jq} vs {dp}",
                i + 1
            );
            let jp: f64 = (0..7).map(|c| fp.jac[i].a[k][c] * QD[c]).sum();
            let jm: f64 = (0..7).map(|c| fm.jac[i].a[k][c] * QD[c]).sum();
            let djq = (jp - jm) / (2.0 * h);
            let a = f.jdot_qdot[i][k];
            assert!(
                (a - djq).abs() < 1e-8,
                "J̇q̇ of point {} row {k}: {a} vs {djq}",
                i + 1
            );
        }
    }
    // the last point is the tip
    let tip = chain.tip(&Q, &QD).position;
    for k in 0..3 {
        assert_eq!(f.pos[6][k], tip[k]);
    }
}

#[test]
fn the_trait_gives_the_inherent_kinematics_and_dynamics() {
    let robot = panda();
    let chain = robot.chain();
    let k = chain.kinematics_in(&Q, &QD);
    let t = chain.tip(&Q, &QD);
    let (p, jac, a) = (t.position, t.jacobian, t.jdot_qd);
    assert_eq!(k.jac, jac);
    assert_eq!(&k.x[..3], &p[..]);
    assert_eq!(k.jdot_qdot, a);
    // the residual of the tip's own pose is zero; 1 mm off is seen as 1 mm
    let mut target = chain.forward(&Q);
    assert!(chain.residual(&target, &Q).iter().all(|v| v.abs() < 1e-12));
    target[0] += 1e-3;
    assert!((chain.residual(&target, &Q)[0] - 1e-3).abs() < 1e-12);
    let bodies = robot.bodies();
    bodies.check(chain).unwrap();
    let (mut m, mut v) = ([[0.0; MAX_DOF]; MAX_DOF], [0.0; MAX_DOF]);
    bodies.evaluate_in(chain, &Q, &QD, &mut m, &mut v);
    let frames = chain.frames(&Q);
    let (m2, v2) = bodies.mass_and_bias_in(&frames, &QD);
    for r in 0..7 {
        assert_eq!(v[r], v2[r]);
        for c in 0..7 {
            assert_eq!(m[r][c], m2[r][c]);
        }
    }
    let zero = [0.0; MAX_DOF];
    assert!(chain.body_frames_in(&zero[..7]).is_some());
    // a position task is 3-D, its residual the position part
    let pos = (*chain).with_task(TaskSpace::Position);
    assert_eq!(Chain::task_dim(&pos), 3);
}
