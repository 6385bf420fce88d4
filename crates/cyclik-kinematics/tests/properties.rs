//! Invariants that hold for every planar arm (proptest over random chains and
//! non-singular postures).

use cyclik_kinematics::{
    Chain, Jacobian, MAX_DOF, PlanarChain, Square, check_regular, null_basis, null_basis_svd, pinv,
    weighted_pinv,
};
use proptest::prelude::*;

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
