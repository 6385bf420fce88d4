//! The spline's cyclic tridiagonal solver against a dense LU.

use cyclik_kinematics::linalg::solve_dense;
use cyclik_periodic::solve_cyclic_tridiagonal;
use proptest::prelude::*;

/// The dense matrix of the cyclic tridiagonal system: sub `a`, diagonal `b`,
/// super `c`, corners `a` at (0, n−1) and `c` at (n−1, 0).
fn dense(a: f64, b: f64, c: f64, n: usize) -> Vec<Vec<f64>> {
    let mut m = vec![vec![0.0; n]; n];
    for i in 0..n {
        m[i][i] = b;
        m[i][(i + n - 1) % n] = a;
        m[i][(i + 1) % n] = c;
    }
    m
}

fn system() -> impl Strategy<Value = (f64, f64, f64, Vec<f64>)> {
    (
        -2.0f64..2.0,
        -2.0f64..2.0,
        0.05f64..3.0,
        any::<bool>(),
        prop::collection::vec(-10.0f64..10.0, 3..100),
    )
        .prop_map(|(a, c, margin, negative, d)| {
            // strictly diagonally dominant: |b| > |a| + |c|
            let b = (a.abs() + c.abs() + margin) * if negative { -1.0 } else { 1.0 };
            (a, b, c, d)
        })
}

proptest! {
    #[test]
    fn cyclic_tridiagonal_matches_a_dense_solve((a, b, c, d) in system()) {
        let n = d.len();
        let x = solve_cyclic_tridiagonal(a, b, c, &d);
        let want = solve_dense(&dense(a, b, c, n), &d).unwrap();
        prop_assert_eq!(x.len(), n);
        let scale = 1.0 + want.iter().fold(0.0f64, |s, v| s.max(v.abs()));
        for i in 0..n {
            prop_assert!((x[i] - want[i]).abs() < 1e-12 * scale, "x[{i}] = {} vs {}", x[i], want[i]);
        }
        // and it solves the system
        let m = dense(a, b, c, n);
        for i in 0..n {
            let r: f64 = (0..n).map(|k| m[i][k] * x[k]).sum::<f64>() - d[i];
            prop_assert!(r.abs() < 1e-12 * (1.0 + d[i].abs()) * scale, "residual {r} in row {i}");
        }
    }
}

#[test]
fn the_spline_system_of_a_square() {
    // M_{i−1} + 4 M_i + M_{i+1} = r on 4 knots with r = (6, −6, 6, −6):
    // M alternates ±3 (−3 + 12 − 3 = 6 is row 0 with M0 = 3).
    let x = solve_cyclic_tridiagonal(1.0, 4.0, 1.0, &[6.0, -6.0, 6.0, -6.0]);
    for (i, v) in x.iter().enumerate() {
        let want = if i % 2 == 0 { 3.0 } else { -3.0 };
        assert!((v - want).abs() < 1e-14, "{x:?}");
    }
}

fn orientations() -> impl Strategy<Value = (Vec<[f64; 3]>, f64, f64)> {
    (
        prop::array::uniform3(-2.0f64..2.0),
        prop::collection::vec(prop::array::uniform3(-0.5f64..0.5), 2..8),
        1.0f64..2.0,
        0.0f64..1.0,
    )
        .prop_map(|(first, turns, period, u)| {
            // every waypoint within 0.87 rad of the first (R₀·exp of a turn)
            let r0 = cyclik_kinematics::exp_so3(&first);
            let mut rotations = vec![first];
            for w in turns {
                let r = cyclik_kinematics::vec3::mul_mm(&r0, &cyclik_kinematics::exp_so3(&w));
                rotations.push(cyclik_kinematics::log_so3(&r));
            }
            (rotations, period, u)
        })
}

proptest! {
    /// ω(t) and α(t) of the orientation spline against fourth-order central
    /// differences of R(t) (ω: log(R(t+h)R(t−h)ᵀ)-type quotients through
    /// the rotation vector of R(t+kh)R(t)ᵀ) and of ω(t), h = 1e-4: the
    /// difference errs by h⁴/30·max|f⁽⁵⁾| (under 1e-12 for these rates) plus
    /// round-off ε/h ≈ 1e-12 per unit, so 1e-7 relative is loose and a
    /// missing term of the right Jacobian (of order ‖s‖ ≈ 0.5 relative)
    /// fails. The spline passes every waypoint's orientation and closes.
    #[test]
    fn the_orientation_spline_has_exact_rates((rotations, period, u) in orientations()) {
        use cyclik_kinematics::{exp_so3, log_so3, vec3};
        let s = cyclik_periodic::OrientationSpline::new(&rotations, period).unwrap();
        let n = rotations.len();
        for (k, w) in rotations.iter().enumerate() {
            let r = s.eval(k as f64 * period / n as f64).0;
            let d = log_so3(&vec3::mul_mm(&r, &vec3::transpose(&exp_so3(w))));
            prop_assert!(vec3::dot(&d, &d).sqrt() < 1e-12, "waypoint {k}: {d:?}");
        }
        let (r0, rt) = (s.eval(0.0).0, s.eval(period).0);
        let d = log_so3(&vec3::mul_mm(&rt, &vec3::transpose(&r0)));
        prop_assert!(vec3::dot(&d, &d).sqrt() < 1e-12);
        // a time away from the knots (the spline's third derivative jumps there)
        let knot = period / n as f64;
        let t = ((u * n as f64).floor() + 0.1 + 0.8 * (u * n as f64).fract()) * knot;
        let h = 1e-4;
        let (r, w, alpha) = s.eval(t);
        // the rotation from R(t) to R(t + kh), in the base frame
        let turn = |k: f64| log_so3(&vec3::mul_mm(&s.eval(t + k * h).0, &vec3::transpose(&r)));
        let (p1, m1, p2, m2) = (turn(1.0), turn(-1.0), turn(2.0), turn(-2.0));
        let omega = |t: f64| s.eval(t).1;
        let (o1, n1, o2, n2) = (omega(t + h), omega(t - h), omega(t + 2.0 * h), omega(t - 2.0 * h));
        let scale = 1.0 + vec3::dot(&w, &w).sqrt() + vec3::dot(&alpha, &alpha).sqrt();
        for k in 0..3 {
            let fd_w = (8.0 * (p1[k] - m1[k]) - (p2[k] - m2[k])) / (12.0 * h);
            let fd_a = (8.0 * (o1[k] - n1[k]) - (o2[k] - n2[k])) / (12.0 * h);
            prop_assert!((w[k] - fd_w).abs() <= 1e-7 * scale, "ω[{k}] {} vs {fd_w}", w[k]);
            prop_assert!((alpha[k] - fd_a).abs() <= 1e-7 * scale, "α[{k}] {} vs {fd_a}", alpha[k]);
        }
    }
}
