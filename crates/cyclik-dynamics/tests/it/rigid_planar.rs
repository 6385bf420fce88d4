//! The rigid-body algorithms on the planar arm embedded in 3-D must agree with
//! the point-mass dynamics of the paper's arm (masses at the link ends).

use cyclik_dynamics::{BodySpec, PointMasses, RigidBodies, RigidBodyError};
use cyclik_kinematics::PlanarChain;

fn planar_bodies(l: &[f64], m: &[f64]) -> RigidBodies {
    let at: Vec<[f64; 3]> = l.iter().map(|&li| [li, 0.0, 0.0]).collect();
    RigidBodies::point_masses_at(m, &at).unwrap()
}

#[test]
fn planar_point_masses_match_the_link_end_formulas() {
    let l = [3.0, 2.5, 2.0, 1.2];
    let m = [1.0, 0.7, 1.3, 0.4];
    let arm = PlanarChain::new(&l).unwrap();
    let pm = PointMasses::new(&arm, &m).unwrap();
    let rb = planar_bodies(&l, &m);
    let q = [0.3, -0.8, 1.2, 0.5];
    let qd = [0.7, -1.1, 0.4, 2.0];
    let (m_ref, v_ref) = pm.inertia_and_coriolis(&arm, &q, &qd);
    let f = arm.frames_in(&q);
    let (mm, bias) = rb.mass_and_bias_in(&f, &qd);
    for r in 0..4 {
        assert!(
            (bias[r] - v_ref[r]).abs() < 1e-12,
            "bias {r}: {} vs {}",
            bias[r],
            v_ref[r]
        );
        for c in 0..4 {
            assert!((mm[r][c] - m_ref[r][c]).abs() < 1e-12, "M {r}{c}");
        }
    }
    let g = rb.gravity(&f, [0.0, -9.81, 0.0]);
    let g_ref = pm.gravity(&arm, &q, &[0.0, -9.81]);
    for r in 0..4 {
        assert!((g[r] - g_ref[r]).abs() < 1e-12, "gravity {r}");
    }
    let e = rb.kinetic_energy(&f, &qd);
    assert!((e - pm.kinetic_energy(&arm, &q, &qd)).abs() < 1e-12);
}

#[test]
fn bad_bodies_are_named_one_based() {
    let ok = BodySpec::point(1.0, [0.0; 3]);
    let neg = BodySpec::point(-2.0, [0.0; 3]);
    assert_eq!(
        RigidBodies::new(&[ok, neg]).unwrap_err(),
        RigidBodyError::BadMass {
            body: 2,
            value: -2.0
        }
    );
    let mut skew = ok;
    skew.inertia = [[1.0, 0.5, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    assert!(matches!(
        RigidBodies::new(&[skew]).unwrap_err(),
        RigidBodyError::NotSymmetric { body: 1, .. }
    ));
    let mut indefinite = ok;
    indefinite.inertia = [[1.0, 2.0, 0.0], [2.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let e = RigidBodies::new(&[ok, ok, indefinite]).unwrap_err();
    assert!(matches!(
        e,
        RigidBodyError::NotPositiveSemidefinite { body: 3, .. }
    ));
    assert!(e.to_string().contains("body 3"));
    assert!(RigidBodies::new(&[]).is_err());
    let mut nan = ok;
    nan.com[1] = f64::NAN;
    assert!(matches!(
        RigidBodies::new(&[nan]).unwrap_err(),
        RigidBodyError::NonFinite { body: 1, .. }
    ));
}
