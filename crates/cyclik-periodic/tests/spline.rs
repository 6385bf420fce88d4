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
