//! The paper's section IV values that belong to kinematics (its table).

use cyclik_kinematics::{
    Chain, KinematicsError, PROJECTION_TOL, PlanarChain, manipulability, null_basis,
    null_basis_svd, project_onto,
};

fn arm() -> PlanarChain {
    PlanarChain::new(&[3.0, 2.5, 2.0]).unwrap()
}

const START: [f64; 2] = [5.0, 0.0];

#[test]
fn posture_a_projects_to_the_reference() {
    let p = project_onto(&arm(), &START, &[0.7854, -0.8488, -1.3143], PROJECTION_TOL).unwrap();
    let reference = [0.78539528, -0.84882415, -1.31432019];
    for i in 0..3 {
        assert!((p.q[i] - reference[i]).abs() < 1e-7, "q[{i}] = {}", p.q[i]);
    }
    assert!(p.residual <= PROJECTION_TOL);
    // The printed posture is off the path by about 1e-4 (docs/method.md).
    assert!(p.first_residual > 1e-6 && p.first_residual < 1e-3);
}

#[test]
fn null_vector_and_manipulability_at_a() {
    let p = project_onto(&arm(), &START, &[0.7854, -0.8488, -1.3143], PROJECTION_TOL).unwrap();
    let j = arm().jacobian(&p.q[..3]);
    let n = null_basis(&j).unwrap();
    let reference = [0.317381, -0.644049, 0.696038];
    for i in 0..3 {
        assert!((n.col(0)[i] - reference[i]).abs() < 1e-3);
    }
    assert!((manipulability(&j) - 15.2385).abs() < 1e-3);
}

#[test]
fn null_vector_and_manipulability_at_c() {
    let p = project_onto(&arm(), &START, &[-0.47124, 1.7875, -1.8734], PROJECTION_TOL).unwrap();
    let j = arm().jacobian(&p.q[..3]);
    let n = null_basis(&j).unwrap();
    let reference = [0.484327, -0.536558, -0.691038];
    for i in 0..3 {
        assert!((n.col(0)[i] - reference[i]).abs() < 1e-3);
    }
    assert!((manipulability(&j) - 9.85).abs() < 1e-2);
}

#[test]
fn bad_chains_are_typed_errors() {
    assert_eq!(PlanarChain::new(&[]), Err(KinematicsError::EmptyChain));
    assert!(matches!(
        PlanarChain::new(&[1.0; 9]),
        Err(KinematicsError::TooManyLinks { links: 9, max: 8 })
    ));
    assert!(matches!(
        PlanarChain::new(&[1.0, -2.0]),
        Err(KinematicsError::BadLength { link: 2, value }) if value == -2.0
    ));
    assert!(matches!(
        PlanarChain::new(&[1.0, f64::NAN]),
        Err(KinematicsError::BadLength { link: 2, value }) if value.is_nan()
    ));
    assert!(matches!(
        PlanarChain::new(&[0.0]),
        Err(KinematicsError::BadLength { link: 1, value }) if value == 0.0
    ));
}

#[test]
fn singular_posture_is_an_error_not_a_division_by_zero() {
    // Stretched arm: all columns of J parallel.
    let j = arm().jacobian(&[0.0, 0.0, 0.0]);
    assert!(matches!(
        null_basis(&j),
        Err(KinematicsError::Singular { .. })
    ));
    assert!(matches!(
        null_basis_svd(&j),
        Err(KinematicsError::Singular { .. })
    ));
    assert!(matches!(
        cyclik_kinematics::pinv_apply(&j, &[1.0, 0.0]),
        Err(KinematicsError::Singular { .. })
    ));
    assert!(manipulability(&j) < 1e-12);
}

#[test]
fn projection_errors() {
    // Wrong length.
    assert!(matches!(
        project_onto(&arm(), &START, &[0.1, 0.2], PROJECTION_TOL),
        Err(KinematicsError::WrongLength {
            expected: 3,
            got: 2,
            ..
        })
    ));
    // Non-finite.
    assert!(matches!(
        project_onto(&arm(), &START, &[0.1, f64::INFINITY, 0.0], PROJECTION_TOL),
        Err(KinematicsError::NonFinite {
            what: "start posture",
            entry: 2,
            value,
        }) if value == f64::INFINITY
    ));
    // A target out of reach never converges: it stalls or meets a singularity.
    let r = project_onto(&arm(), &[20.0, 0.0], &[0.3, 0.4, 0.5], PROJECTION_TOL);
    assert!(
        matches!(
            r,
            Err(KinematicsError::ProjectionFailed { .. } | KinematicsError::Singular { .. })
        ),
        "{r:?}"
    );
}

#[test]
fn a_non_redundant_chain_has_no_null_space() {
    let two = PlanarChain::new(&[1.0, 1.0]).unwrap();
    let j = two.jacobian(&[0.3, 0.5]);
    assert!(matches!(
        null_basis(&j),
        Err(KinematicsError::NotRedundant { dof: 2, task: 2 })
    ));
}
