//! The spatial chain: its checks, its agreement with the planar arm embedded
//! in 3-D, and the orientation error.

use cyclik_kinematics::vec3;
use cyclik_kinematics::{
    Chain, JointKind, JointSpec, MAX_DOF, Placement, PlanarChain, SpatialChain, SpatialError,
    TaskSpace, exp_so3,
};

fn revolute_z(x: f64) -> JointSpec {
    JointSpec {
        kind: JointKind::Revolute,
        placement: Placement::from_xyz_rpy([x, 0.0, 0.0], [0.0; 3]),
        axis: [0.0, 0.0, 1.0],
    }
}

/// The planar arm with links l as a spatial chain: joint j sits at the end of link j − 1.
fn planar_as_spatial(l: &[f64], task: TaskSpace) -> SpatialChain {
    let mut joints = vec![revolute_z(0.0)];
    for &li in &l[..l.len() - 1] {
        joints.push(revolute_z(li));
    }
    let tip = Placement::from_xyz_rpy([l[l.len() - 1], 0.0, 0.0], [0.0; 3]);
    SpatialChain::new(&joints, tip, task).unwrap()
}

#[test]
fn the_planar_arm_is_a_spatial_chain() {
    let l = [3.0, 2.5, 2.0, 1.0];
    let (q, qd) = ([0.3, -0.8, 1.2, 0.4], [0.7, -1.1, 0.4, 2.0]);
    let planar = PlanarChain::new(&l).unwrap();
    let spatial = planar_as_spatial(&l, TaskSpace::Pose);
    assert_eq!(spatial.reach(), 8.5);
    let k = planar.kinematics_in(&q, &qd);
    let (x, jp, ap) = (k.x, k.jac, k.jdot_qdot);
    let t = spatial.tip(&q, &qd);
    let (p, r, js, a) = (t.position, t.rotation, t.jacobian, t.jdot_qd);
    let phi: f64 = q.iter().sum();
    assert!((r[0][0] - phi.cos()).abs() < 1e-15 && (r[1][0] - phi.sin()).abs() < 1e-15);
    for k in 0..2 {
        assert!((p[k] - x[k]).abs() < 1e-14);
        assert!((a[k] - ap[k]).abs() < 1e-13);
        for c in 0..4 {
            assert!((js.a[k][c] - jp.a[k][c]).abs() < 1e-14);
        }
    }
    for c in 0..4 {
        // rotation about z only: J rows z, ωx, ωy vanish, ωz = 1
        assert_eq!(
            (js.a[2][c], js.a[3][c], js.a[4][c], js.a[5][c]),
            (0.0, 0.0, 0.0, 1.0)
        );
    }
    assert!((a[5]).abs() < 1e-15);
    // the frames agree with Planar::frames_in
    let (fp, fs) = (planar.frames_in(&q), spatial.frames(&q));
    for i in 0..4 {
        for k in 0..3 {
            assert!((fp.origin[i][k] - fs.origin[i][k]).abs() < 1e-14);
            assert!((fp.axis[i][k] - fs.axis[i][k]).abs() < 1e-15);
            for c in 0..3 {
                assert!((fp.rot[i][k][c] - fs.rot[i][k][c]).abs() < 1e-15);
            }
        }
    }
}

#[test]
fn a_position_task_has_three_rows() {
    let s = planar_as_spatial(&[1.0, 1.0], TaskSpace::Position);
    assert_eq!((s.task_dim(), s.dof()), (3, 2));
    assert_eq!(s.jacobian(&[0.1, 0.2]).rows, 3);
}

#[test]
fn the_constructor_refuses_bad_chains() {
    let tip = Placement::identity();
    assert_eq!(
        SpatialChain::new(&[], tip, TaskSpace::Pose).unwrap_err(),
        SpatialError::NoJoints
    );
    let many = vec![revolute_z(0.1); MAX_DOF + 1];
    assert_eq!(
        SpatialChain::new(&many, tip, TaskSpace::Pose).unwrap_err(),
        SpatialError::TooManyJoints { joints: 9, max: 8 }
    );
    let mut bad = revolute_z(0.1);
    bad.axis = [0.0, 0.0, 2.0];
    let e = SpatialChain::new(&[revolute_z(0.0), bad], tip, TaskSpace::Pose).unwrap_err();
    assert_eq!(
        e,
        SpatialError::BadAxis {
            joint: 2,
            axis: [0.0, 0.0, 2.0]
        }
    );
    assert!(e.to_string().contains("joint 2"));
    let mut zero = revolute_z(0.1);
    zero.axis = [0.0; 3];
    assert!(SpatialChain::new(&[zero], tip, TaskSpace::Pose).is_err());
    let mut nan = revolute_z(0.1);
    nan.placement.translation[1] = f64::NAN;
    assert!(matches!(
        SpatialChain::new(&[nan], tip, TaskSpace::Pose).unwrap_err(),
        SpatialError::NonFinite { .. }
    ));
    let mut skew = tip;
    skew.rotation[0][1] = 0.1;
    assert!(matches!(
        SpatialChain::new(&[revolute_z(0.0)], skew, TaskSpace::Pose).unwrap_err(),
        SpatialError::NotRotation { .. }
    ));
}

#[test]
fn the_orientation_error_is_the_rotation_vector_to_the_target() {
    let joints = [
        JointSpec {
            kind: JointKind::Revolute,
            placement: Placement::from_xyz_rpy([0.0, 0.0, 0.3], [0.2, -0.1, 0.5]),
            axis: [0.0, 0.6, 0.8],
        },
        JointSpec {
            kind: JointKind::Prismatic,
            placement: Placement::from_xyz_rpy([0.1, 0.2, 0.0], [0.0, 1.0, 0.0]),
            axis: [1.0, 0.0, 0.0],
        },
    ];
    let tip = Placement::from_xyz_rpy([0.0, 0.0, 0.1], [0.3, 0.0, 0.0]);
    let chain = SpatialChain::new(&joints, tip, TaskSpace::Pose).unwrap();
    let q = [0.4, 0.05];
    let r = chain.rotation(&q);
    let w = [0.1, -0.2, 0.05];
    let target = vec3::mul_mm(&exp_so3(&w), &r);
    let e = chain.orientation_error(&target, &q);
    for k in 0..3 {
        assert!((e[k] - w[k]).abs() < 1e-15);
    }
    let p = chain.position(&q);
    let err = chain.task_error(&[p[0] + 0.01, p[1], p[2]], &r, &q);
    assert!((err[0] - 0.01).abs() < 1e-15 && err[3..6].iter().all(|v| v.abs() < 1e-15));
}

#[test]
fn a_pose_is_metres_then_radians_and_regular_in_any_unit_of_length() {
    use cyclik_kinematics::{RowUnits, check_regular};
    // seven joints about z, y, z, y, z, y, z with offsets, in metres or millimetres
    let arm = |unit: f64, task: TaskSpace| {
        let axes = [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0]];
        let joints: Vec<JointSpec> = (0..7)
            .map(|i| JointSpec {
                kind: JointKind::Revolute,
                placement: Placement::from_xyz_rpy(
                    [0.0, 0.0, if i == 0 { 0.0 } else { 0.3 * unit }],
                    [0.0; 3],
                ),
                axis: axes[i % 2],
            })
            .collect();
        let tip = Placement::from_xyz_rpy([0.1 * unit, 0.0, 0.1 * unit], [0.0; 3]);
        SpatialChain::new(&joints, tip, task).unwrap()
    };
    let q = [0.3, 0.7, -0.4, 1.1, 0.5, -0.6, 0.2];
    let pose = arm(1.0, TaskSpace::Pose);
    let j = pose.jacobian(&q);
    // a pose: metres, then radians; a position: one unit
    assert_eq!(RowUnits::of_task(pose.task_dim()), RowUnits::split_at(3));
    let position = arm(1.0, TaskSpace::Position);
    assert_eq!(RowUnits::of_task(position.task_dim()), RowUnits::SHARED);
    // millimetres scale the position rows alone: the same ratio
    let ratio = |j: &cyclik_kinematics::Jacobian| {
        let units = RowUnits::of_task(j.rows);
        cyclik_kinematics::linalg::regular_gram(&j.gram(), j.rows, units).1
    };
    let jm = arm(1000.0, TaskSpace::Pose).jacobian(&q);
    assert!(check_regular(&j).is_ok() && check_regular(&jm).is_ok());
    assert!(
        (ratio(&jm) - ratio(&j)).abs() < 1e-12 * ratio(&j),
        "{} vs {}",
        ratio(&jm),
        ratio(&j)
    );
}
