//! Invariants of point-mass dynamics for every planar arm.

use cyclik_dynamics::{Cholesky, DynamicsError, PointMasses};
use cyclik_kinematics::{Chain, PlanarChain};
use proptest::prelude::*;

fn arm_state() -> impl Strategy<Value = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>)> {
    (2usize..=8).prop_flat_map(|n| {
        (
            prop::collection::vec(0.1f64..5.0, n),
            prop::collection::vec(0.1f64..3.0, n),
            prop::collection::vec(-3.0f64..3.0, n),
            prop::collection::vec(-2.0f64..2.0, n),
        )
    })
}

fn shift(q: &[f64], d: &[f64], s: f64) -> Vec<f64> {
    q.iter().zip(d).map(|(a, b)| a + s * b).collect()
}

proptest! {
    #[test]
    fn inertia_is_symmetric_positive_definite((l, m, q, _qd) in arm_state()) {
        let arm = PlanarChain::new(&l).unwrap();
        let pm = PointMasses::new(&arm, &m).unwrap();
        let n = arm.dof();
        let mm = pm.inertia(&arm, &q);
        for r in 0..n {
            for c in 0..n {
                prop_assert_eq!(mm[r][c], mm[c][r]);
            }
        }
        prop_assert!(Cholesky::factor(&mm, n).is_ok());
        // And M⁻¹ really inverts M.
        let chol = Cholesky::factor(&mm, n).unwrap();
        let mut b = [0.0; 8];
        for (i, v) in b.iter_mut().enumerate().take(n) { *v = (i as f64 + 1.0).sin(); }
        let orig = b;
        chol.solve_in_place(&mut b);
        for r in 0..n {
            let back: f64 = (0..n).map(|c| mm[r][c] * b[c]).sum();
            prop_assert!((back - orig[r]).abs() < 1e-8 * (1.0 + orig[r].abs()));
        }
    }

    #[test]
    fn mdot_minus_two_c_is_skew((l, m, q, qd) in arm_state()) {
        let arm = PlanarChain::new(&l).unwrap();
        let pm = PointMasses::new(&arm, &m).unwrap();
        let n = arm.dof();
        let h = 1e-6;
        let mp = pm.inertia(&arm, &shift(&q, &qd, h));
        let mn = pm.inertia(&arm, &shift(&q, &qd, -h));
        let c = pm.coriolis_matrix(&arm, &q, &qd);
        let scale = m.iter().sum::<f64>() * arm.reach().powi(2) * (1.0 + qd.iter().map(|v| v.abs()).sum::<f64>());
        for r in 0..n {
            for s in 0..n {
                let a = (mp[r][s] - mn[r][s]) / (2.0 * h) - 2.0 * c[r][s];
                let b = (mp[s][r] - mn[s][r]) / (2.0 * h) - 2.0 * c[s][r];
                prop_assert!((a + b).abs() < 1e-6 * scale, "({r},{s}): {a} vs {b}");
            }
        }
        // V = C q̇.
        let v = pm.coriolis(&arm, &q, &qd);
        for r in 0..n {
            let cq: f64 = (0..n).map(|s| c[r][s] * qd[s]).sum();
            prop_assert!((cq - v[r]).abs() < 1e-10 * scale);
        }
    }

    #[test]
    fn coriolis_vector_is_mdot_qdot_minus_dt_dq((l, m, q, qd) in arm_state()) {
        let arm = PlanarChain::new(&l).unwrap();
        let pm = PointMasses::new(&arm, &m).unwrap();
        let n = arm.dof();
        let h = 1e-6;
        let mp = pm.inertia(&arm, &shift(&q, &qd, h));
        let mn = pm.inertia(&arm, &shift(&q, &qd, -h));
        let v = pm.coriolis(&arm, &q, &qd);
        let scale = m.iter().sum::<f64>() * arm.reach().powi(2) * (1.0 + qd.iter().map(|v| v * v).sum::<f64>());
        for r in 0..n {
            let mdot_qd: f64 = (0..n).map(|s| (mp[r][s] - mn[r][s]) / (2.0 * h) * qd[s]).sum();
            let mut qp = q.clone();
            let mut qm = q.clone();
            qp[r] += h;
            qm[r] -= h;
            let dt = (pm.kinetic_energy(&arm, &qp, &qd) - pm.kinetic_energy(&arm, &qm, &qd)) / (2.0 * h);
            prop_assert!((mdot_qd - dt - v[r]).abs() < 1e-6 * scale, "row {r}");
        }
    }

    #[test]
    fn kinetic_energy_is_the_sum_over_masses((l, m, q, qd) in arm_state()) {
        let arm = PlanarChain::new(&l).unwrap();
        let pm = PointMasses::new(&arm, &m).unwrap();
        let n = arm.dof();
        let mm = pm.inertia(&arm, &q);
        let quad: f64 = (0..n).map(|r| (0..n).map(|c| qd[r] * mm[r][c] * qd[c]).sum::<f64>()).sum::<f64>() * 0.5;
        // ṗᵢ by finite differences of the link-end positions.
        let h = 1e-6;
        let mut t = 0.0;
        for i in 0..n {
            let pp = arm.link_end(i, &shift(&q, &qd, h));
            let pn = arm.link_end(i, &shift(&q, &qd, -h));
            let v2 = (0..2).map(|k| ((pp[k] - pn[k]) / (2.0 * h)).powi(2)).sum::<f64>();
            t += 0.5 * m[i] * v2;
        }
        let scale = 1.0 + quad;
        prop_assert!((quad - t).abs() < 1e-7 * scale, "{quad} vs {t}");
        prop_assert!((quad - pm.kinetic_energy(&arm, &q, &qd)).abs() < 1e-12 * scale);
    }

    #[test]
    fn gravity_is_the_gradient_of_the_potential((l, m, q, _qd) in arm_state()) {
        let arm = PlanarChain::new(&l).unwrap();
        let pm = PointMasses::new(&arm, &m).unwrap();
        let n = arm.dof();
        let g = [0.0, -9.81];
        let pot = |q: &[f64]| -> f64 {
            (0..n).map(|i| m[i] * 9.81 * arm.link_end(i, q)[1]).sum()
        };
        let gv = pm.gravity(&arm, &q, &g);
        let h = 1e-6;
        for r in 0..n {
            let mut qp = q.clone();
            let mut qm = q.clone();
            qp[r] += h;
            qm[r] -= h;
            let fd = (pot(&qp) - pot(&qm)) / (2.0 * h);
            prop_assert!((fd - gv[r]).abs() < 1e-6 * (1.0 + fd.abs()));
        }
    }
}

#[test]
fn masses_are_validated() {
    let arm = PlanarChain::new(&[3.0, 2.5, 2.0]).unwrap();
    assert_eq!(
        PointMasses::new(&arm, &[1.0, 1.0]),
        Err(DynamicsError::WrongCount {
            expected: 3,
            got: 2
        })
    );
    assert!(matches!(
        PointMasses::new(&arm, &[1.0, 0.0, 1.0]),
        Err(DynamicsError::BadMass { link: 2, value }) if value == 0.0
    ));
    assert!(matches!(
        PointMasses::new(&arm, &[1.0, 1.0, f64::NAN]),
        Err(DynamicsError::BadMass { link: 3, value }) if value.is_nan()
    ));
    assert_eq!(PointMasses::unit(&arm).masses(), &[1.0, 1.0, 1.0]);
}

#[test]
fn a_matrix_that_is_not_positive_definite_is_refused() {
    let mut m = [[0.0; 8]; 8];
    m[0][0] = 1.0;
    m[1][1] = -1.0;
    assert!(matches!(
        Cholesky::factor(&m, 2),
        Err(DynamicsError::NotPositiveDefinite { pivot: 2, value }) if value == -1.0
    ));
}

#[test]
fn the_failing_pivot_is_named_one_based() {
    // [[1, 2], [2, 1]]: the first pivot is 1 > 0, the second 1 − 2² = −3 fails.
    let mut m = [[0.0; 8]; 8];
    m[0][..2].copy_from_slice(&[1.0, 2.0]);
    m[1][..2].copy_from_slice(&[2.0, 1.0]);
    assert_eq!(
        Cholesky::factor(&m, 2).err(),
        Some(DynamicsError::NotPositiveDefinite {
            pivot: 2,
            value: -3.0
        })
    );
    // a failing first pivot is pivot 1
    let mut n = [[0.0; 8]; 8];
    n[0][0] = -0.5;
    n[1][1] = 1.0;
    assert_eq!(
        Cholesky::factor(&n, 2).err(),
        Some(DynamicsError::NotPositiveDefinite {
            pivot: 1,
            value: -0.5
        })
    );
}

proptest! {
    #[test]
    fn the_inertia_trait_gives_what_the_methods_give((l, m, q, qd) in arm_state()) {
        use cyclik_dynamics::Inertia;
        let arm = PlanarChain::new(&l).unwrap();
        let pm = PointMasses::new(&arm, &m).unwrap();
        let n = arm.dof();
        prop_assert!(pm.check(&arm).is_ok());
        let (mm, v) = pm.inertia_and_coriolis(&arm, &q, &qd);
        // the planar chain's fused sums (on the link-end positions) against
        // the sums over the stored link Jacobians: the same terms rounded in
        // another order, each entry a sum of at most n² products bounded by
        // mᵢ·reach² (M) and mᵢ·reach²·|q̇|² (V)
        let (mt, vt) = pm.sums_in(&arm.link_frames_in(&q, &qd));
        let reach2 = arm.reach() * arm.reach();
        let speed2: f64 = qd.iter().map(|x| x * x).sum();
        let tol = 64.0 * f64::EPSILON * (n * n) as f64 * m.iter().sum::<f64>() * reach2;
        for r in 0..n {
            prop_assert!((v[r] - vt[r]).abs() <= tol * (1.0 + speed2), "V[{r}]: {} vs {}", v[r], vt[r]);
            for c in 0..n {
                prop_assert!((mm[r][c] - mt[r][c]).abs() <= tol, "M[{r}][{c}]: {} vs {}", mm[r][c], mt[r][c]);
            }
        }
        prop_assert_eq!(mm, pm.inertia(&arm, &q));
        prop_assert_eq!(v, pm.coriolis(&arm, &q, &qd));
        // V is quadratic in q̇: no velocity, no Coriolis force
        let zero = vec![0.0; n];
        prop_assert!(pm.coriolis(&arm, &q, &zero).iter().all(|x| *x == 0.0));
    }
}

#[test]
fn a_mass_model_for_another_arm_is_refused() {
    use cyclik_dynamics::Inertia;
    let three = PlanarChain::new(&[3.0, 2.5, 2.0]).unwrap();
    let four = PlanarChain::new(&[3.0, 2.5, 2.0, 1.0]).unwrap();
    let pm = PointMasses::unit(&three);
    assert_eq!(
        pm.check(&four),
        Err(DynamicsError::WrongCount {
            expected: 4,
            got: 3
        })
    );
    assert_eq!(pm.check(&three), Ok(()));
}
