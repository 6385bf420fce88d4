//! The small dense linear algebra of `cyclik_kinematics::linalg`.

use cyclik_kinematics::linalg::{
    cholesky_in_place, cholesky_solve_in_place, det_small, ldlt_in_place, ldlt_solve_in_place,
    regular_gram, solve_dense, solve_min_norm, wrap_angle,
};
use cyclik_kinematics::{MAX_TASK, RowUnits};
use proptest::prelude::*;

#[test]
fn cholesky_names_the_failing_pivot_zero_based() {
    // [[1, 2], [2, 1]]: the first pivot is 1, the second 1 − 2² = −3.
    let mut a = [[0.0; 8]; 8];
    a[0] = [1.0, 2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    a[1] = [2.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    assert_eq!(cholesky_in_place(&mut a, 2), Err((1, -3.0)));
    // a non-positive first pivot is pivot 0
    let mut b = [[0.0; 8]; 8];
    b[0][0] = -1.0;
    b[1][1] = 1.0;
    assert_eq!(cholesky_in_place(&mut b, 2), Err((0, -1.0)));
    // a NaN pivot is refused too
    let mut c = [[0.0; 8]; 8];
    c[0][0] = f64::NAN;
    assert!(matches!(cholesky_in_place(&mut c, 1), Err((0, v)) if v.is_nan()));
}

#[test]
fn cholesky_solves_a_known_system() {
    // [[4, 2], [2, 3]] x = [2, 1]  →  x = [0.5, 0]
    let mut a = [[0.0; 8]; 8];
    a[0][..2].copy_from_slice(&[4.0, 2.0]);
    a[1][..2].copy_from_slice(&[2.0, 3.0]);
    cholesky_in_place(&mut a, 2).unwrap();
    assert_eq!((a[0][0], a[1][0]), (2.0, 1.0));
    assert!((a[1][1] - 2f64.sqrt()).abs() < 1e-15);
    let mut b = [2.0, 1.0];
    cholesky_solve_in_place(&a, 2, &mut b);
    assert!((b[0] - 0.5).abs() < 1e-15 && b[1].abs() < 1e-15, "{b:?}");
}

#[test]
fn wrap_angle_lands_in_minus_pi_to_pi() {
    use std::f64::consts::PI;
    assert_eq!(wrap_angle(0.0), 0.0);
    assert!((wrap_angle(3.0 * PI) - -PI).abs() < 1e-15);
    assert!((wrap_angle(-PI) - -PI).abs() < 1e-15);
    assert!((wrap_angle(7.0) - (7.0 - 2.0 * PI)).abs() < 1e-15);
    assert!((wrap_angle(-7.0) - (-7.0 + 2.0 * PI)).abs() < 1e-15);
}

#[test]
fn solve_dense_refuses_singular_and_ragged_systems() {
    assert_eq!(
        solve_dense(&[vec![1.0, 2.0], vec![2.0, 4.0]], &[1.0, 1.0]),
        None
    );
    assert_eq!(solve_dense(&[vec![1.0, 2.0]], &[1.0, 1.0]), None);
    assert_eq!(
        solve_dense(&[vec![0.0, 0.0], vec![0.0, 0.0]], &[1.0, 1.0]),
        None
    );
    let x = solve_dense(&[vec![0.0, 1.0], vec![2.0, 0.0]], &[3.0, 4.0]).unwrap();
    assert!(
        (x[0] - 2.0).abs() < 1e-15 && (x[1] - 3.0).abs() < 1e-15,
        "{x:?}"
    );
}

#[test]
fn solve_min_norm_takes_a_singular_system_and_leaves_what_changes_nothing() {
    // a zero column and a zero row (a direction that moves nothing, a
    // residual that nothing moves): the step is zero along the column, the
    // rest solved exactly
    let a = vec![
        vec![2.0, 0.0, 1.0],
        vec![0.0, 0.0, 0.0],
        vec![1.0, 0.0, 3.0],
    ];
    let (x, rank) = solve_min_norm(&a, &[3.0, 0.0, 4.0]).unwrap();
    assert_eq!(rank, 2);
    assert!(x[1].abs() < 1e-15, "{x:?}");
    assert!(
        (x[0] - 1.0).abs() < 1e-14 && (x[2] - 1.0).abs() < 1e-14,
        "{x:?}"
    );
    // rank one: of all x with x0 + 2 x1 = 1 the least is (1, 2)/5
    let (x, rank) = solve_min_norm(&[vec![1.0, 2.0], vec![2.0, 4.0]], &[1.0, 2.0]).unwrap();
    assert_eq!(rank, 1);
    assert!(
        (x[0] - 0.2).abs() < 1e-15 && (x[1] - 0.4).abs() < 1e-15,
        "{x:?}"
    );
    // an inconsistent right-hand side: the least-squares solution
    let (x, _) = solve_min_norm(&[vec![1.0, 0.0], vec![0.0, 0.0]], &[1.0, 5.0]).unwrap();
    assert!((x[0] - 1.0).abs() < 1e-15 && x[1] == 0.0, "{x:?}");
    // full rank: the same solution as the LU
    let a = vec![vec![0.0, 1.0], vec![2.0, 0.0]];
    let (x, rank) = solve_min_norm(&a, &[3.0, 4.0]).unwrap();
    let lu = solve_dense(&a, &[3.0, 4.0]).unwrap();
    assert_eq!(rank, 2);
    assert!(
        x.iter().zip(&lu).all(|(p, q)| (p - q).abs() < 1e-14),
        "{x:?} {lu:?}"
    );
    // a singular value at 1e-9 of the largest is zero to it, one at 1e-7 not
    let (_, rank) = solve_min_norm(&[vec![1.0, 0.0], vec![0.0, 1e-9]], &[1.0, 1.0]).unwrap();
    assert_eq!(rank, 1);
    let (_, rank) = solve_min_norm(&[vec![1.0, 0.0], vec![0.0, 1e-7]], &[1.0, 1.0]).unwrap();
    assert_eq!(rank, 2);
    // nothing to solve with
    assert_eq!(
        solve_min_norm(&[vec![0.0, 0.0], vec![0.0, 0.0]], &[1.0, 1.0]),
        None
    );
    assert_eq!(solve_min_norm(&[vec![1.0, 2.0]], &[1.0, 1.0]), None);
    assert_eq!(solve_min_norm(&[vec![f64::NAN]], &[1.0]), None);
}

proptest! {
    #[test]
    fn det_small_and_regular_gram_agree_with_an_explicit_gram(
        m in 1usize..=6,
        seed in prop::collection::vec(-2.0f64..2.0, 6 * 8),
    ) {
        // G = BBᵀ + I with B m×8: symmetric positive definite, det G = Π of
        // the Cholesky pivots squared.
        let mut g = [[0.0; MAX_TASK]; MAX_TASK];
        for r in 0..m {
            for c in 0..m {
                g[r][c] = (0..8).map(|k| seed[r * 8 + k] * seed[c * 8 + k]).sum::<f64>()
                    + if r == c { 1.0 } else { 0.0 };
            }
        }
        let mut l = [[0.0; MAX_TASK]; MAX_TASK];
        l[..m].copy_from_slice(&g[..m]);
        cholesky_in_place(&mut l, m).unwrap();
        let det: f64 = (0..m).map(|i| l[i][i] * l[i][i]).product();
        let d = det_small(&g, m);
        prop_assert!((d - det).abs() < 1e-10 * det, "{d} vs {det}");
        let tr: f64 = (0..m).map(|i| g[i][i]).sum();
        // one unit: det G/(tr G/m)^m; a unit per row: det G/Π G_kk
        let (ok, ratio) = regular_gram(&g, m, RowUnits::SHARED);
        prop_assert!((ratio - det / (tr / m as f64).powi(m as i32)).abs() < 1e-10 * ratio);
        prop_assert_eq!(ok, ratio > cyclik_kinematics::SINGULAR_RATIO);
        let diag: f64 = (0..m).map(|i| g[i][i]).product();
        let (ok, ratio) = regular_gram(&g, m, RowUnits::EACH);
        prop_assert!((ratio - det / diag).abs() < 1e-10 * ratio);
        prop_assert_eq!(ok, ratio > cyclik_kinematics::SINGULAR_RATIO);
    }
}

#[test]
fn ldlt_names_the_failing_pivot_zero_based() {
    // [[1, 2], [2, 1]]: d = 1, then 1 − 2·1·2 = −3
    let mut a = [[0.0; 8]; 8];
    a[0][..2].copy_from_slice(&[1.0, 2.0]);
    a[1][..2].copy_from_slice(&[2.0, 1.0]);
    assert_eq!(ldlt_in_place(&mut a, 2).err(), Some((1, -3.0)));
    let mut c = [[0.0; 8]; 8];
    c[0][0] = f64::NAN;
    assert!(matches!(ldlt_in_place(&mut c, 1), Err((0, v)) if v.is_nan()));
}

proptest! {
    /// LDLᵀ (no square roots) solves what the Cholesky factor solves, and its
    /// D gives det A: an SPD A = BBᵀ + I of a random B, n up to 8.
    #[test]
    fn ldlt_solves_what_cholesky_solves(
        n in 1usize..=8,
        bm in prop::collection::vec(-2.0f64..2.0, 64),
        rhs in prop::collection::vec(-5.0f64..5.0, 8),
    ) {
        let mut a = [[0.0; 8]; 8];
        for i in 0..n {
            for j in 0..n {
                a[i][j] = (0..n).map(|k| bm[8 * i + k] * bm[8 * j + k]).sum::<f64>();
            }
            a[i][i] += 1.0;
        }
        let (mut l, mut c) = (a, a);
        let (inv, det) = ldlt_in_place(&mut l, n).unwrap();
        cholesky_in_place(&mut c, n).unwrap();
        let det_c: f64 = (0..n).map(|i| c[i][i] * c[i][i]).product();
        prop_assert!((det - det_c).abs() <= 1e-12 * det_c, "det {det} vs {det_c}");
        let (mut x, mut y) = (rhs.clone(), rhs.clone());
        ldlt_solve_in_place(&l, &inv, n, &mut x);
        cholesky_solve_in_place(&c, n, &mut y);
        let scale = y[..n].iter().fold(1.0f64, |m, v| m.max(v.abs()));
        for i in 0..n {
            prop_assert!((x[i] - y[i]).abs() <= 1e-11 * scale, "x[{i}] {} vs {}", x[i], y[i]);
            // and A x = b
            let r: f64 = (0..n).map(|k| a[i][k] * x[k]).sum::<f64>() - rhs[i];
            prop_assert!(r.abs() <= 1e-10 * (1.0 + rhs[i].abs()) * scale, "residual {r}");
        }
    }
}

#[test]
fn the_gram_solve_tests_every_lane() {
    // a 3×3 Gram matrix regular in lane 0 and singular in lane 1 (rank 2:
    // rows 0 and 1 equal), and one indefinite in lane 2: the solve refuses
    // the batch, as J's regularity test must hold lane by lane
    use cyclik_kinematics::{Lanes, regular_solve_gram_in_place};
    let spd = [[4.0, 1.0, 0.5], [1.0, 3.0, 0.2], [0.5, 0.2, 2.0]];
    let rank2 = [[1.0, 1.0, 0.0], [1.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let indefinite = [[1.0, 2.0, 0.0], [2.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let solve = |lanes: [[[f64; 3]; 3]; 4]| {
        let mut g = [[Lanes::<4>::splat(0.0); MAX_TASK]; MAX_TASK];
        for i in 0..3 {
            for j in 0..3 {
                g[i][j] = Lanes(std::array::from_fn(|l| lanes[l][i][j]));
            }
        }
        let mut b = [Lanes::<4>::splat(1.0); MAX_TASK];
        regular_solve_gram_in_place(&mut g, 3, RowUnits::SHARED, &mut b).map(|()| b)
    };
    let b = solve([spd; 4]).expect("regular in every lane");
    // every lane the same system, so the same solution, and G b = 1
    for i in 0..3 {
        let r: f64 = (0..3).map(|k| spd[i][k] * b[k].0[0]).sum();
        assert!((r - 1.0).abs() < 1e-14, "row {i}: {r}");
        assert!(b[i].0.iter().all(|&v| v == b[i].0[0]));
    }
    assert!(solve([spd, rank2, spd, spd]).is_none(), "a singular lane 1");
    assert!(
        solve([spd, spd, indefinite, spd]).is_none(),
        "an indefinite lane 2"
    );
}
