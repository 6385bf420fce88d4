//! The one home of cyclik's small dense linear algebra.
//!
//! faer is the right tool for general matrices ([`solve_dense`]), not for 2×2
//! to 8×8 ones factored millions of times per sweep: the fixed-array loops
//! here are unrolled by the compiler and allocate nothing. Everything else in
//! the workspace calls these: one Cholesky, one determinant, one regularity
//! test ([`regular_gram`] with [`SINGULAR_RATIO`]), one angle wrap.

use crate::{MAX_DOF, MAX_TASK, Real};

/// J is called singular when `det(JJᵀ) ≤ SINGULAR_RATIO · (tr(JJᵀ)/m)^m`, i.e.
/// when the product of the squared singular values is that small against their
/// mean to the m-th power. Scale-free: the same arm in millimetres or metres is
/// singular at the same postures. 1e-10 corresponds to a condition number of
/// J of about 2e5 for m = 2: near a singular posture the joint accelerations of
/// the Euler–Lagrange motion grow like the condition number, and beyond that
/// the integrator only crawls (a motion into the stretched posture of the
/// paper's arm is stopped and named at t = 0.49998 of 0.5, instead of spending
/// its step budget). The paper's postures have ratios near 0.3.
pub const SINGULAR_RATIO: f64 = 1e-10;

/// An n×n matrix (n ≤ [`MAX_DOF`]) in a fixed array, by rows.
pub type Square<T = f64> = [[T; MAX_DOF]; MAX_DOF];

/// Cholesky factorisation A = LLᵀ of the leading n×n block, in place (the
/// lower triangle receives L). On failure, the 0-based pivot that was not
/// positive and its value.
#[inline(always)]
pub fn cholesky_in_place<T: Real, const N: usize>(
    a: &mut [[T; N]; N],
    n: usize,
) -> Result<(), (usize, f64)> {
    for j in 0..n {
        let mut d = a[j][j];
        for k in 0..j {
            d -= a[j][k] * a[j][k];
        }
        if !(d.re() > 0.0) {
            return Err((j, d.re()));
        }
        let d = d.sqrt();
        a[j][j] = d;
        // one division per column: the rows below multiply by 1/d
        let r = T::from_f64(1.0) / d;
        for i in (j + 1)..n {
            let mut s = a[i][j];
            for k in 0..j {
                s -= a[i][k] * a[j][k];
            }
            a[i][j] = s * r;
        }
    }
    Ok(())
}

/// Solves LLᵀ x = b in place, with L from [`cholesky_in_place`].
///
/// The reciprocals of L's diagonal are taken first, all independent of
/// each other and of b: the two sweeps then multiply, and no division sits
/// on their chain of dependent steps.
#[inline(always)]
pub fn cholesky_solve_in_place<T: Real, const N: usize>(l: &[[T; N]; N], n: usize, b: &mut [T]) {
    let one = T::from_f64(1.0);
    let mut inv = [one; N];
    for i in 0..n {
        inv[i] = one / l[i][i];
    }
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i][k] * b[k];
        }
        b[i] = s * inv[i];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in (i + 1)..n {
            s -= l[k][i] * b[k];
        }
        b[i] = s * inv[i];
    }
}

/// LDLᵀ factorisation of the leading n×n block of a symmetric A, in place:
/// the strict lower triangle receives the unit lower triangular L, and the
/// reciprocals of D's diagonal are returned with D's product, det A. On
/// failure, the 0-based pivot that was not positive and its value. For SIMD
/// scalars ([`Real::LANES`] > 1) every lane's pivot must be positive, and
/// det A is lane by lane.
///
/// Beside [`cholesky_in_place`] it takes no square root: each column's chain
/// of dependent steps is one division, not a square root and a division (on
/// the 6×6 Gram matrix of a pose task that is most of the solve's latency).
#[inline(always)]
pub fn ldlt_in_place<T: Real, const N: usize>(
    a: &mut [[T; N]; N],
    n: usize,
) -> Result<([T; N], T), (usize, f64)> {
    let one = T::from_f64(1.0);
    let mut d = [one; N];
    let mut inv = [one; N];
    let mut det = one;
    for j in 0..n {
        // t_k = l_jk d_k
        let mut t = [T::zero(); N];
        let mut dj = a[j][j];
        for k in 0..j {
            t[k] = a[j][k] * d[k];
            dj -= a[j][k] * t[k];
        }
        if let Some(l) = (0..T::LANES).find(|&l| !(dj.lane(l) > 0.0)) {
            return Err((j, dj.lane(l)));
        }
        d[j] = dj;
        inv[j] = one / dj;
        det *= dj;
        for i in (j + 1)..n {
            let mut s = a[i][j];
            for k in 0..j {
                s -= a[i][k] * t[k];
            }
            a[i][j] = s * inv[j];
        }
    }
    Ok((inv, det))
}

/// Solves LDLᵀ x = b in place, with L and 1/D from [`ldlt_in_place`].
#[inline(always)]
pub fn ldlt_solve_in_place<T: Real, const N: usize>(
    l: &[[T; N]; N],
    inv: &[T; N],
    n: usize,
    b: &mut [T],
) {
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i][k] * b[k];
        }
        b[i] = s;
    }
    for i in (0..n).rev() {
        let mut s = b[i] * inv[i];
        for k in (i + 1)..n {
            s -= l[k][i] * b[k];
        }
        b[i] = s;
    }
}

/// Determinant of the leading m×m block, m ≤ 3 by cofactors, larger m by an
/// unpivoted elimination (the callers pass symmetric positive semidefinite
/// Gram matrices, for which that is stable enough to tell regular from not).
#[inline(always)]
pub fn det_small<T: Real>(g: &[[T; MAX_TASK]; MAX_TASK], m: usize) -> T {
    match m {
        0 => T::from_f64(1.0),
        1 => g[0][0],
        2 => g[0][0] * g[1][1] - g[0][1] * g[1][0],
        3 => {
            g[0][0] * (g[1][1] * g[2][2] - g[1][2] * g[2][1])
                - g[0][1] * (g[1][0] * g[2][2] - g[1][2] * g[2][0])
                + g[0][2] * (g[1][0] * g[2][1] - g[1][1] * g[2][0])
        }
        _ => {
            let mut a = *g;
            let mut det = T::from_f64(1.0);
            for c in 0..m {
                let p = a[c][c];
                if p.re() == 0.0 {
                    return T::zero();
                }
                det *= p;
                for r in (c + 1)..m {
                    let f = a[r][c] / p;
                    for k in c..m {
                        let v = a[c][k];
                        a[r][k] -= f * v;
                    }
                }
            }
            det
        }
    }
}

/// The regularity ratio det(G)/(tr(G)/m)^m of an m×m Gram matrix (0 when its
/// trace is not positive), and whether it exceeds [`SINGULAR_RATIO`]: the one
/// test of "singular" in cyclik.
///
/// For SIMD scalars ([`Real::LANES`] > 1) every lane must pass, and the ratio
/// returned is the smallest.
#[inline(always)]
pub fn regular_gram<T: Real>(g: &[[T; MAX_TASK]; MAX_TASK], m: usize) -> (bool, f64) {
    let det = det_small(g, m);
    if T::LANES == 1 {
        let mut tr = 0.0;
        for i in 0..m {
            tr += g[i][i].re();
        }
        return regular_det(det.re(), tr, m);
    }
    let mut out = (true, f64::INFINITY);
    for l in 0..T::LANES {
        let mut tr = 0.0;
        for i in 0..m {
            tr += g[i][i].lane(l);
        }
        let (ok, ratio) = regular_det(det.lane(l), tr, m);
        out = (out.0 && ok, out.1.min(ratio));
    }
    out
}

/// [`regular_gram`] from the determinant and the trace of the m×m Gram
/// matrix (for callers that have them already).
#[inline(always)]
pub fn regular_det(det: f64, trace: f64, m: usize) -> (bool, f64) {
    let scale = (trace / m as f64).powi(m as i32);
    let ratio = if scale > 0.0 { det / scale } else { 0.0 };
    (ratio > SINGULAR_RATIO, ratio)
}

/// The angle a wrapped into [−π, π).
#[inline]
pub fn wrap_angle(a: f64) -> f64 {
    (a + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI
}

/// Solves the k×k system A x = b (A by rows) with faer's partially pivoted LU;
/// `None` when A is singular to working precision (a pivot below 1e-13 of
/// the largest entry) or the solution is not finite. For the Newton steps
/// (k ≤ 2·[`MAX_DOF`]), off the hot path.
pub fn solve_dense(a: &[Vec<f64>], b: &[f64]) -> Option<Vec<f64>> {
    let k = b.len();
    if a.len() != k || a.iter().any(|r| r.len() != k) {
        return None;
    }
    let scale = a.iter().flatten().fold(0.0f64, |s, v| s.max(v.abs()));
    if !(scale > 0.0 && scale.is_finite()) {
        return None;
    }
    let m = faer::Mat::<f64>::from_fn(k, k, |r, c| a[r][c]);
    let lu = m.partial_piv_lu();
    // the pivots are the diagonal of U
    let u = lu.U();
    if (0..k).any(|i| !(u[(i, i)].abs() > 1e-13 * scale)) {
        return None;
    }
    let rhs = faer::Mat::<f64>::from_fn(k, 1, |r, _| b[r]);
    let x = faer::linalg::solvers::Solve::solve(&lu, &rhs);
    let out: Vec<f64> = (0..k).map(|r| x[(r, 0)]).collect();
    out.iter().all(|v| v.is_finite()).then_some(out)
}
