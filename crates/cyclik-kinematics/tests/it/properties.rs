//! Invariants that hold for every planar arm (proptest over random chains and
//! non-singular postures).

use cyclik_kinematics::{
    Chain, Jacobian, MAX_DOF, MAX_TASK, PlanarChain, RowUnits, Square, check_regular, null_basis,
    null_basis_svd, pinv, pinv_apply_in, weighted_pinv,
};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

fn chain_and_posture() -> impl Strategy<Value = (Vec<f64>, Vec<f64>, Vec<f64>)> {
    (2usize..=8).prop_flat_map(|n| {
        (
            prop::collection::vec(0.1f64..5.0, n),
            prop::collection::vec(-3.0f64..3.0, n),
            prop::collection::vec(-2.0f64..2.0, n),
        )
    })
}

/// Non-singular postures only: the Jacobian well conditioned enough that 1e-12
/// is a fair tolerance.
fn well_conditioned(j: &Jacobian) -> bool {
    let g = j.gram();
    let det = g[0][0] * g[1][1] - g[0][1] * g[1][0];
    let tr = g[0][0] + g[1][1];
    check_regular(j).is_ok() && det / (tr * tr / 4.0) > 1e-6
}

fn spd_from(seed: &[f64], n: usize) -> Square {
    // A = BᵀB + I with B filled from the seed: symmetric positive definite.
    let mut b = [[0.0; MAX_DOF]; MAX_DOF];
    for r in 0..n {
        for c in 0..n {
            b[r][c] = seed[(r * 3 + c * 5) % seed.len()] * ((r + 2 * c) as f64).cos();
        }
    }
    let mut a = [[0.0; MAX_DOF]; MAX_DOF];
    for r in 0..n {
        for c in 0..n {
            a[r][c] =
                (0..n).map(|k| b[k][r] * b[k][c]).sum::<f64>() + if r == c { 1.0 } else { 0.0 };
        }
    }
    a
}

proptest! {
    #[test]
    fn null_basis_is_orthonormal_and_in_the_kernel((l, q, _qd) in chain_and_posture()) {
        let arm = PlanarChain::new(&l).unwrap();
        let n = arm.dof();
        let j = arm.jacobian(&q);
        prop_assume!(well_conditioned(&j));
        if n == 2 {
            // square J: no null space, and the basis says so
            prop_assert!(null_basis(&j).is_err());
            return Ok(());
        }
        let nb = null_basis(&j).unwrap();
        prop_assert_eq!(nb.dim, n - 2);
        let scale = arm.reach();
        for c in 0..nb.dim {
            let jn = j.mul(nb.col(c));
            prop_assert!(jn[0].abs() < 1e-12 * scale && jn[1].abs() < 1e-12 * scale);
            for d in 0..nb.dim {
                let dot: f64 = (0..n).map(|i| nb.col(c)[i] * nb.col(d)[i]).sum();
                let want = if c == d { 1.0 } else { 0.0 };
                prop_assert!((dot - want).abs() < 1e-12, "NᵀN[{c}][{d}] = {dot}");
            }
        }
    }

    #[test]
    fn pseudo_inverses_are_right_inverses((l, q, qd) in chain_and_posture()) {
        let arm = PlanarChain::new(&l).unwrap();
        let n = arm.dof();
        let j = arm.jacobian(&q);
        prop_assume!(well_conditioned(&j));
        let jp = pinv(&j).unwrap();
        let m = spd_from(&qd, n);
        let jm = weighted_pinv(&j, &m).unwrap();
        // A backward-stable solve of the 2×2 system G x = e leaves a residual of
        // order ε·cond(G). G_M = J M⁻¹ Jᵀ has the condition number of its inverse
        // J_M⁺ᵀ M J_M⁺, which is computed here from the result; the plain G = JJᵀ
        // likewise from J⁺ᵀJ⁺.
        let tol = |x: &[[f64; MAX_DOF]], w: Option<&Square>| -> f64 {
            let mut h = [[0.0; 2]; 2];
            for a in 0..2 {
                for b in 0..2 {
                    h[a][b] = (0..n)
                        .map(|r| {
                            let wx: f64 = match w {
                                Some(w) => (0..n).map(|c| w[r][c] * x[b][c]).sum(),
                                None => x[b][r],
                            };
                            x[a][r] * wx
                        })
                        .sum();
                }
            }
            let (tr, det) = (h[0][0] + h[1][1], h[0][0] * h[1][1] - h[0][1] * h[1][0]);
            let disc = (tr * tr / 4.0 - det).max(0.0).sqrt();
            let cond = (tr / 2.0 + disc) / (tr / 2.0 - disc);
            64.0 * f64::EPSILON * cond.max(1.0)
        };
        let (tol_p, tol_m) = (tol(&jp, None), tol(&jm, Some(&m)));
        for c in 0..2 {
            let a = j.mul(&jp[c]);
            let b = j.mul(&jm[c]);
            for r in 0..2 {
                let want = if r == c { 1.0 } else { 0.0 };
                prop_assert!((a[r] - want).abs() < tol_p, "JJ⁺: {} vs tolerance {tol_p}", a[r] - want);
                prop_assert!((b[r] - want).abs() < tol_m, "JJ_M⁺: {} vs tolerance {tol_m}", b[r] - want);
            }
        }
        // P = I − J_M⁺J is idempotent.
        let mut p = [[0.0; MAX_DOF]; MAX_DOF];
        for r in 0..n {
            for c in 0..n {
                p[r][c] = if r == c { 1.0 } else { 0.0 } - (0..2).map(|k| jm[k][r] * j.a[k][c]).sum::<f64>();
            }
        }
        for r in 0..n {
            for c in 0..n {
                let pp: f64 = (0..n).map(|k| p[r][k] * p[k][c]).sum();
                prop_assert!((pp - p[r][c]).abs() < 1e3 * tol_m, "P² ≠ P at {r},{c}");
            }
        }
    }

    #[test]
    fn closed_form_null_vector_matches_the_svd(l in prop::collection::vec(0.1f64..5.0, 3), q in prop::collection::vec(-3.0f64..3.0, 3)) {
        let arm = PlanarChain::new(&l).unwrap();
        let j = arm.jacobian(&q);
        prop_assume!(well_conditioned(&j));
        let a = null_basis(&j).unwrap();
        let b = null_basis_svd(&j).unwrap();
        let dot: f64 = (0..3).map(|i| a.col(0)[i] * b.col(0)[i]).sum();
        prop_assert!((dot.abs() - 1.0).abs() < 1e-12, "dot = {dot}");
    }

    #[test]
    fn jdot_qdot_is_the_derivative_of_j_along_qdot((l, q, qd) in chain_and_posture()) {
        let arm = PlanarChain::new(&l).unwrap();
        let n = arm.dof();
        let h = 1e-5;
        let shifted = |s: f64| -> Vec<f64> { (0..n).map(|i| q[i] + s * qd[i]).collect() };
        let jp = arm.jacobian(&shifted(h)).mul(&qd);
        let jm = arm.jacobian(&shifted(-h)).mul(&qd);
        let a = arm.jdot_qdot(&q, &qd);
        let k = arm.kinematics_in(&q, &qd);
        let (x, jac, a2) = (k.x, k.jac, k.jdot_qdot);
        let scale = arm.reach() * (1.0 + qd.iter().map(|v| v * v).sum::<f64>());
        for r in 0..2 {
            let fd = (jp[r] - jm[r]) / (2.0 * h);
            prop_assert!((fd - a[r]).abs() < 1e-7 * scale, "row {r}: fd {fd} vs {}", a[r]);
            prop_assert!((a2[r] - a[r]).abs() < 1e-12 * scale);
        }
        prop_assert_eq!(jac, arm.jacobian(&q));
        let f = arm.forward(&q);
        prop_assert!((x[0] - f[0]).abs() < 1e-12 * scale && (x[1] - f[1]).abs() < 1e-12 * scale);
        // Link frames agree with the per-link quantities computed another way:
        // link end i is the tip of the chain of the first i + 1 links, whose
        // x, J and J̇q̇ come from `kinematics_in` (columns beyond joint i are zero),
        // and its position is `Planar::link_end`.
        let frames = arm.link_frames_in(&q, &qd);
        prop_assert_eq!((frames.links, frames.dim), (n, 2));
        for i in 0..n {
            let sub = PlanarChain::new(&l[..=i]).unwrap();
            let ks = sub.kinematics_in(&q[..=i], &qd[..=i]);
            let pe = arm.link_end(i, &q);
            prop_assert_eq!((frames.jac[i].rows, frames.jac[i].cols), (2, n));
            for r in 0..2 {
                prop_assert!((frames.pos[i][r] - pe[r]).abs() < 1e-12 * scale);
                prop_assert!((frames.pos[i][r] - ks.x[r]).abs() < 1e-12 * scale);
                for c in 0..n {
                    let want = if c <= i { ks.jac.a[r][c] } else { 0.0 };
                    prop_assert!((frames.jac[i].a[r][c] - want).abs() < 1e-12 * scale);
                }
                prop_assert!((frames.jdot_qdot[i][r] - ks.jdot_qdot[r]).abs() < 1e-12 * scale);
            }
        }
        // J̇ᵢ is the ε part of Jᵢ at the dual posture q + εq̇, and J̇ᵢq̇ is J̇ᵢ times q̇.
        {
            use cyclik_kinematics::Dual;
            let qq: Vec<Dual> = (0..n).map(|i| Dual::new(q[i], qd[i])).collect();
            let zero = vec![Dual::default(); n];
            let fd = arm.link_frames_in(&qq, &zero);
            for i in 0..n {
                for r in 0..2 {
                    let jdot_qdot: f64 = (0..n).map(|c| fd.jac[i].a[r][c].eps * qd[c]).sum();
                    prop_assert!((jdot_qdot - frames.jdot_qdot[i][r]).abs() < 1e-12 * scale);
                    for c in 0..n {
                        prop_assert_eq!(fd.jac[i].a[r][c].re, frames.jac[i].a[r][c]);
                    }
                }
            }
        }
        // The shared pass gives the same as the two separate ones.
        let (kk, ff) = arm.kinematics_and_frames_in(&q, &qd);
        for r in 0..2 {
            prop_assert!((kk.x[r] - x[r]).abs() < 1e-12 * scale);
            prop_assert!((kk.jdot_qdot[r] - a2[r]).abs() < 1e-12 * scale);
            for c in 0..n {
                prop_assert!((kk.jac.a[r][c] - jac.a[r][c]).abs() < 1e-12 * scale);
            }
            for i in 0..n {
                prop_assert!((ff.pos[i][r] - frames.pos[i][r]).abs() < 1e-12 * scale);
                prop_assert!((ff.jdot_qdot[i][r] - frames.jdot_qdot[i][r]).abs() < 1e-12 * scale);
            }
        }
    }

    #[test]
    fn jacobian_is_the_derivative_of_forward((l, q, _qd) in chain_and_posture()) {
        let arm = PlanarChain::new(&l).unwrap();
        let n = arm.dof();
        let j = arm.jacobian(&q);
        let h = 1e-6;
        for c in 0..n {
            let mut qp = q.clone();
            let mut qm = q.clone();
            qp[c] += h;
            qm[c] -= h;
            let (fp, fm) = (arm.forward(&qp), arm.forward(&qm));
            for r in 0..2 {
                let fd = (fp[r] - fm[r]) / (2.0 * h);
                prop_assert!((fd - j.a[r][c]).abs() < 1e-7 * arm.reach());
            }
        }
    }
}

proptest! {
    #[test]
    fn dual_numbers_give_the_directional_derivative((l, q, qd) in chain_and_posture(), dir in prop::collection::vec(-1.0f64..1.0, 16)) {
        use cyclik_kinematics::Dual;
        let arm = PlanarChain::new(&l).unwrap();
        let n = arm.dof();
        let (dq, dqd) = (&dir[..n], &dir[8..8 + n]);
        let qq: Vec<Dual> = (0..n).map(|i| Dual::new(q[i], dq[i])).collect();
        let vv: Vec<Dual> = (0..n).map(|i| Dual::new(qd[i], dqd[i])).collect();
        let k = arm.kinematics_in(&qq, &vv);
        let (x, j, a) = (k.x, k.jac, k.jdot_qdot);
        let h = 1e-6;
        let at = |s: f64| {
            let qs: Vec<f64> = (0..n).map(|i| q[i] + s * dq[i]).collect();
            let vs: Vec<f64> = (0..n).map(|i| qd[i] + s * dqd[i]).collect();
            let k = arm.kinematics_in(&qs, &vs);
            (k.x, k.jac, k.jdot_qdot)
        };
        let (p, m) = (at(h), at(-h));
        let scale = arm.reach() * (1.0 + qd.iter().map(|v| v * v).sum::<f64>());
        for r in 0..2 {
            prop_assert!((x[r].eps - (p.0[r] - m.0[r]) / (2.0 * h)).abs() < 1e-7 * scale);
            prop_assert!((a[r].eps - (p.2[r] - m.2[r]) / (2.0 * h)).abs() < 1e-6 * scale);
            for c in 0..n {
                prop_assert!((j.a[r][c].eps - (p.1.a[r][c] - m.1.a[r][c]) / (2.0 * h)).abs() < 1e-7 * scale);
                prop_assert_eq!(j.a[r][c].re, arm.jacobian(&q).a[r][c]);
            }
        }
    }
}

proptest! {
    #[test]
    fn sin_cos_matches_the_standard_library(x in prop_oneof![-10.0f64..10.0, -1e3f64..1e3, -6e5f64..6e5, any::<f64>()]) {
        let (s, c) = cyclik_kinematics::sin_cos(x);
        if x.is_finite() {
            // about 1 ulp of values in [−1, 1]
            prop_assert!((s - x.sin()).abs() <= 4.5e-16, "sin({x}): {s} vs {}", x.sin());
            prop_assert!((c - x.cos()).abs() <= 4.5e-16, "cos({x}): {c} vs {}", x.cos());
        } else {
            prop_assert!(s.is_nan() && c.is_nan());
        }
    }
}

#[test]
fn sin_cos_at_quadrant_boundaries() {
    for k in -40..=40 {
        for d in [-1e-12, 0.0, 1e-12] {
            let x = k as f64 * std::f64::consts::FRAC_PI_4 + d;
            let (s, c) = cyclik_kinematics::sin_cos(x);
            assert!(
                (s - x.sin()).abs() <= 4.5e-16 && (c - x.cos()).abs() <= 4.5e-16,
                "x = {x}"
            );
        }
    }
}

proptest! {
    /// `Real::sin_cos_each` (one lane-wise pass over a chain's angles) is
    /// `Real::sin_cos` entry by entry, to the bit, in every scalar.
    #[test]
    fn sin_cos_each_is_sin_cos_bit_for_bit(
        x in prop::collection::vec(prop_oneof![-10.0f64..10.0, -6e5f64..6e5, any::<f64>()], MAX_DOF),
        e in prop::collection::vec(-2.0f64..2.0, 2 * MAX_DOF),
    ) {
        use cyclik_kinematics::{Dual, Duals, Real};
        let bits = |v: f64| v.to_bits();
        let xs: [f64; MAX_DOF] = std::array::from_fn(|i| x[i]);
        let (s, c) = f64::sin_cos_each(&xs);
        let ds: [Dual; MAX_DOF] = std::array::from_fn(|i| Dual::new(x[i], e[i]));
        let (s1, c1) = Dual::sin_cos_each(&ds);
        let dd: [Duals<2>; MAX_DOF] =
            std::array::from_fn(|i| Duals::new(x[i], [e[i], e[MAX_DOF + i]]));
        let (s2, c2) = Duals::sin_cos_each(&dd);
        for i in 0..MAX_DOF {
            let (si, ci) = Real::sin_cos(xs[i]);
            prop_assert_eq!((bits(s[i]), bits(c[i])), (bits(si), bits(ci)), "f64 at {}", x[i]);
            let (a, b) = ds[i].sin_cos();
            prop_assert_eq!(
                (bits(s1[i].re), bits(s1[i].eps), bits(c1[i].re), bits(c1[i].eps)),
                (bits(a.re), bits(a.eps), bits(b.re), bits(b.eps))
            );
            let (a, b) = dd[i].sin_cos();
            prop_assert_eq!(
                (bits(s2[i].re), s2[i].eps.map(bits), bits(c2[i].re), c2[i].eps.map(bits)),
                (bits(a.re), a.eps.map(bits), bits(b.re), b.eps.map(bits))
            );
        }
    }
}

// The regularity test (`SINGULAR_RATIO`): singular postures stay singular in
// any units, regular ones stay regular in any units of the task's quantities
// and of mass (issue 24).

/// J with row r times 10^k[r].
fn rows_scaled(j: &Jacobian, k: &[i32]) -> Jacobian {
    let mut s = *j;
    for r in 0..j.rows {
        let f = 10f64.powi(k[r]);
        for c in 0..j.cols {
            s.a[r][c] *= f;
        }
    }
    s
}

/// Every form of the test calls J singular: the check and J⁺ (the closed
/// 2×2 form for m = 2) in the units of an m-row task, the Gram solve of the
/// kinetic right-hand side for every grouping of the rows into units, and
/// each of them in SIMD lanes beside regular lanes.
fn every_test_says_singular(j: &Jacobian) -> Result<(), TestCaseError> {
    use cyclik_kinematics::{
        Lanes, linalg::regular_gram, pinv_apply_in, regular_solve_gram_in_place,
    };
    let (m, n) = (j.rows, j.cols);
    // a regular companion for the other lanes: J's rows replaced by unit rows
    let mut reg = Jacobian::zeros(m, n);
    for r in 0..m {
        reg.a[r][r] = 1.0;
    }
    let u = [1.0; MAX_TASK];
    prop_assert!(
        check_regular(j).is_err(),
        "{:?}",
        regular_gram(&j.gram(), m, RowUnits::of_task(m))
    );
    prop_assert!(pinv_apply_in(j, &u).is_none());
    prop_assert!(pinv_apply_in(&reg, &u).is_some());
    // lane 2 singular, the others regular: the batch is refused
    let mut jl = Jacobian::<Lanes<4>>::zeros(m, n);
    for r in 0..m {
        for c in 0..n {
            jl.a[r][c] = Lanes(std::array::from_fn(|l| {
                if l == 2 { j.a[r][c] } else { reg.a[r][c] }
            }));
        }
    }
    let ul = [Lanes::<4>::splat(1.0); MAX_TASK];
    prop_assert!(pinv_apply_in(&jl, &ul).is_none(), "lanes");
    for units in [
        RowUnits::SHARED,
        RowUnits::EACH,
        RowUnits::split_at(1),
        RowUnits::split_at(m / 2),
    ] {
        let (ok, ratio) = regular_gram(&j.gram(), m, units);
        prop_assert!(!ok, "{units:?}: {ratio}");
        let (mut g, mut b) = (j.gram(), u);
        prop_assert!(
            regular_solve_gram_in_place(&mut g, m, units, &mut b).is_none(),
            "{units:?}"
        );
        let (mut g, mut b) = (jl.gram(), ul);
        prop_assert!(
            regular_solve_gram_in_place(&mut g, m, units, &mut b).is_none(),
            "lanes {units:?}"
        );
    }
    Ok(())
}

/// An m×n matrix (2 ≤ m ≤ 6, m < n ≤ 8) of entries ±0.1..2, a choice of a
/// rank defect (0: row `b` equals row `a`, 1: row `a` is zero), and a
/// power of ten per row.
fn defective() -> impl Strategy<Value = (Vec<Vec<f64>>, usize, usize, usize, Vec<i32>)> {
    (2usize..=6).prop_flat_map(|m| {
        ((m + 1)..=MAX_DOF).prop_flat_map(move |n| {
            (
                prop::collection::vec(
                    prop::collection::vec(prop_oneof![0.1f64..2.0, -2.0f64..-0.1], n),
                    m,
                ),
                0usize..2,
                0..m,
                0..m,
                prop::collection::vec(-150i32..=150, m),
            )
        })
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn a_rank_deficient_jacobian_is_singular_whatever_the_row_scaling(
        (rows, kind, a, b, k) in defective(),
    ) {
        let (m, n) = (rows.len(), rows[0].len());
        let mut j = Jacobian::zeros(m, n);
        for r in 0..m {
            j.a[r][..n].copy_from_slice(&rows[r]);
        }
        match kind {
            0 => {
                let b = if b == a { (a + 1) % m } else { b };
                j.a[b] = j.a[a];
            }
            _ => j.a[a] = [0.0; MAX_DOF],
        }
        every_test_says_singular(&rows_scaled(&j, &k))?;
    }

    #[test]
    fn the_stretched_planar_arm_is_singular_whatever_the_row_scaling(
        l in prop::collection::vec(0.1f64..5.0, 3..=8),
        theta1 in prop_oneof![Just(0.0), Just(std::f64::consts::FRAC_PI_2), -3.2f64..3.2],
        k in prop::collection::vec(-150i32..=150, 2),
    ) {
        // θ2 = θ3 = … = 0: every column of J along the arm's normal, or
        // one row zero when the arm lies along a base axis
        let arm = PlanarChain::new(&l).unwrap();
        let mut q = vec![0.0; l.len()];
        q[0] = theta1;
        every_test_says_singular(&rows_scaled(&arm.jacobian(&q), &k))?;
    }

    #[test]
    fn a_regular_posture_is_regular_in_any_units(
        (l, q, _qd) in chain_and_posture(),
        k in -150i32..=150,
        kr in prop::collection::vec(-150i32..=150, 2),
        phi in -3.2f64..3.2,
    ) {
        use cyclik_kinematics::linalg::regular_gram;
        let arm = PlanarChain::new(&l).unwrap();
        let j = arm.jacobian(&q);
        prop_assume!(well_conditioned(&j));
        let ratio = |j: &Jacobian, units: RowUnits| regular_gram(&j.gram(), 2, units).1;
        // the ratio's rounding error is a few ε absolute (det Ĝ of a Ĝ whose
        // entries are O(1))
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b + 1e-14;
        let (shared, each) = (ratio(&j, RowUnits::SHARED), ratio(&j, RowUnits::EACH));
        // millimetres or metres (every row times 10^k): the same ratio, regular
        let ju = rows_scaled(&j, &[k, k]);
        prop_assert!(check_regular(&ju).is_ok());
        prop_assert!(pinv_apply_in(&ju, &[1.0; MAX_TASK]).is_some());
        prop_assert!(close(ratio(&ju, RowUnits::SHARED), shared), "{} vs {shared}", ratio(&ju, RowUnits::SHARED));
        // the base frame rotated by φ: the same ratio in one unit
        let (s, c) = phi.sin_cos();
        let mut jr = j;
        for col in 0..j.cols {
            jr.a[0][col] = c * j.a[0][col] - s * j.a[1][col];
            jr.a[1][col] = s * j.a[0][col] + c * j.a[1][col];
        }
        prop_assert!(close(ratio(&jr, RowUnits::SHARED), shared), "rotated {} vs {shared}", ratio(&jr, RowUnits::SHARED));
        // a unit per row: any positive diagonal scaling of the rows
        let je = rows_scaled(&j, &kr);
        prop_assert!(close(ratio(&je, RowUnits::EACH), each), "{} vs {each}", ratio(&je, RowUnits::EACH));
        // never below the test of one unit
        prop_assert!(each >= shared * (1.0 - 1e-12));
    }

    #[test]
    fn a_pose_is_regular_whatever_the_units_of_position_and_orientation(
        rows in prop::collection::vec(prop::collection::vec(-1.0f64..1.0, 7), 6),
        kp in -150i32..=150,
        ko in -150i32..=150,
    ) {
        use cyclik_kinematics::{linalg::regular_gram, regular_solve_gram_in_place};
        // a pose: position rows, then orientation rows
        let units = RowUnits::of_task(6);
        prop_assert_eq!(units, RowUnits::split_at(3));
        let mut j = Jacobian::zeros(6, 7);
        for r in 0..6 {
            j.a[r][..7].copy_from_slice(&rows[r]);
        }
        let (ok, ratio) = regular_gram(&j.gram(), 6, units);
        prop_assume!(ok && ratio > 1e-6);
        // position in 10^kp metres, orientation in 10^ko radians
        let js = rows_scaled(&j, &[kp, kp, kp, ko, ko, ko]);
        let (ok, r) = regular_gram(&js.gram(), 6, units);
        prop_assert!(ok && (r - ratio).abs() <= 1e-10 * ratio, "{r} vs {ratio}");
        prop_assert!(check_regular(&js).is_ok());
        let (mut g, mut b) = (js.gram(), [1.0; MAX_TASK]);
        prop_assert!(regular_solve_gram_in_place(&mut g, 6, units, &mut b).is_some());
        prop_assert!(pinv_apply_in(&js, &[1.0; MAX_TASK]).is_some());
    }
}

#[test]
fn the_light_wrist_of_an_xarm7_is_regular_in_its_own_units() {
    // J M⁻¹Jᵀ of the xArm7 pose task (docs/corpus.md) at its start posture
    // (2.574, −0.809, 2.777, 1.634, −2.601, 1.761, −2.097): M(q) has
    // eigenvalues 1.4e-4 … 1.9 (light wrist links), this G 0.14 … 7.2e3
    // (κ 5e4), and it is perfectly solvable. In one unit for metres and
    // radians its ratio is 8.3e-13: the test before issue 24 refused it.
    use cyclik_kinematics::{linalg::regular_gram, regular_solve_gram_in_place};
    let rows = [
        [
            1.5314474317531774,
            0.19561716710031865,
            -0.3171622824795326,
            0.9150901371799574,
            7.260348466008196,
            16.807018893508374,
        ],
        [
            0.19561716710031865,
            0.6586825696916518,
            0.41486757871464386,
            -6.609685216738873,
            0.5960195967055311,
            1.7776232417847808,
        ],
        [
            -0.3171622824795326,
            0.41486757871464386,
            1.1081581364026443,
            -9.323102413611988,
            -2.654596784262321,
            -4.46435997727247,
        ],
        [
            0.9150901371799574,
            -6.609685216738873,
            -9.323102413611988,
            145.86393545174127,
            -218.40794088528196,
            392.108423045653,
        ],
        [
            7.260348466008196,
            0.5960195967055311,
            -2.654596784262321,
            -218.40794088528196,
            1836.6876280992144,
            -2980.2627317940874,
        ],
        [
            16.807018893508374,
            1.7776232417847808,
            -4.46435997727247,
            392.108423045653,
            -2980.2627317940874,
            5552.885646731476,
        ],
    ];
    let g: [[f64; MAX_TASK]; MAX_TASK] = rows;
    let (ok, ratio) = regular_gram(&g, 6, RowUnits::split_at(3));
    assert!(
        ok && (ratio - 1.5431e-4).abs() < 1e-3 * 1.5431e-4,
        "{ratio}"
    );
    let (ok, ratio) = regular_gram(&g, 6, RowUnits::SHARED);
    assert!(!ok && (ratio - 8.26e-13).abs() < 1e-2 * 8.26e-13, "{ratio}");
    let mut f = g;
    let mut y = [1.0; MAX_TASK];
    regular_solve_gram_in_place(&mut f, 6, RowUnits::split_at(3), &mut y).unwrap();
    for r in 0..6 {
        let gy: f64 = (0..6).map(|c| g[r][c] * y[c]).sum();
        assert!((gy - 1.0).abs() < 1e-10, "row {r}: {gy}");
    }
}
