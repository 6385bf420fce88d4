//! Manipulability, the regularity test, and the pseudo-inverses J⁺ and J_M⁺.

use crate::linalg::{
    cholesky_in_place, cholesky_solve_in_place, det_small, ldlt_in_place, ldlt_solve_in_place,
    regular_gram, regular_ldlt, regular_solve_2x2,
};
use crate::{
    Jacobian, KinematicsError, MAX_DOF, MAX_TASK, Real, RowUnits, SINGULAR_RATIO, Square, Vector,
};

/// Manipulability w = √det(JJᵀ) (Yoshikawa), in any scalar.
#[inline]
pub fn manipulability_in<T: Real>(j: &Jacobian<T>) -> T {
    let d = det_small(&j.gram(), j.rows);
    if d.re() > 0.0 { d.sqrt() } else { T::zero() }
}

/// Manipulability w = √det(JJᵀ) (Yoshikawa).
pub fn manipulability(j: &Jacobian) -> f64 {
    manipulability_in(j)
}

/// Fails with [`KinematicsError::Singular`] when J is numerically singular
/// (see [`SINGULAR_RATIO`]). The test reads JJᵀ of J equilibrated unit by
/// unit (`equilibrated`), so that no product of tiny or huge entries under-
/// or overflows on the way.
pub fn check_regular(j: &Jacobian) -> Result<(), KinematicsError> {
    let (ok, ratio) = regularity(j);
    if !ok {
        return Err(KinematicsError::Singular {
            ratio,
            limit: SINGULAR_RATIO,
            w: manipulability(j),
        });
    }
    Ok(())
}

/// J⁺ u = Jᵀ(JJᵀ)⁻¹ u, without forming J⁺: one m×m solve.
///
/// Singular J is an error naming its regularity ratio, never a division by
/// zero.
pub fn pinv_apply(j: &Jacobian, u: &[f64]) -> Result<Vector, KinematicsError> {
    check_regular(j)?;
    // regular by the test above, so the solve succeeds
    pinv_apply_in(j, u).ok_or_else(|| KinematicsError::Singular {
        ratio: regularity(j).1,
        limit: SINGULAR_RATIO,
        w: manipulability(j),
    })
}

/// The regularity test of J ([`regular_gram`] of the equilibrated J's JJᵀ).
fn regularity(j: &Jacobian) -> (bool, f64) {
    regular_gram(&equilibrated(j).0.gram(), j.rows, RowUnits::of_task(j.rows))
}

/// J with the rows of each unit group ([`RowUnits::of_task`]) multiplied by the
/// power of two that brings the group's largest entry (over all lanes) into
/// [1, 2), and those factors row by row. Exact, and the regularity ratio is
/// unchanged (a change of units); JJᵀ then neither under- nor overflows
/// unless the rows of one group differ by ~1e150.
fn equilibrated<T: Real>(j: &Jacobian<T>) -> (Jacobian<T>, [f64; MAX_TASK]) {
    let mut out = *j;
    let mut factor = [1.0; MAX_TASK];
    let units = RowUnits::of_task(j.rows);
    let mut start = 0;
    for k in 1..=j.rows {
        if k < j.rows && !units.begins(k) {
            continue;
        }
        let mut big = 0.0f64;
        for row in &j.a[start..k] {
            for v in &row[..j.cols] {
                for l in 0..T::LANES {
                    big = big.max(v.lane(l).abs());
                }
            }
        }
        if big > 0.0 && big.is_finite() {
            // 2^-e with big in [2^e, 2^(e+1)), kept within the normal range
            let e = (big.log2().floor() as i32).clamp(-1000, 1000);
            let f = 2f64.powi(-e);
            let ft = T::from_f64(f);
            for r in start..k {
                factor[r] = f;
                for v in &mut out.a[r][..j.cols] {
                    *v *= ft;
                }
            }
        }
        start = k;
    }
    (out, factor)
}

/// [`pinv_apply`] in any [`Real`] scalar; `None` when J fails the regularity
/// test. The hot path's version: no error value to build.
#[inline(always)]
pub fn pinv_apply_in<T: Real>(j: &Jacobian<T>, u: &[T]) -> Option<[T; MAX_DOF]> {
    pinv_apply_sized(j, u, j.rows, j.cols)
}

/// [`pinv_apply_in`] for a J of `m` rows and `n` columns given by the caller
/// (a chain's `task_dim()` and `dof()`, compile-time constants for a
/// fixed-size twin: the loops unroll and the planar branch is decided at
/// compile time).
#[inline(always)]
pub fn pinv_apply_sized<T: Real>(
    j: &Jacobian<T>,
    u: &[T],
    m: usize,
    n: usize,
) -> Option<[T; MAX_DOF]> {
    debug_assert_eq!((j.rows, j.cols), (m, n));
    if m == 2 {
        // the planar case: (JJᵀ)⁻¹ of the 2×2 Gram matrix in closed form, from
        // three sums over the columns (no Gram array)
        let (a, b) = (&j.a[0], &j.a[1]);
        let (mut g00, mut g01, mut g11) = (T::zero(), T::zero(), T::zero());
        for k in 0..n {
            g00 += a[k] * a[k];
            g01 += a[k] * b[k];
            g11 += b[k] * b[k];
        }
        // lane by lane for SIMD scalars (one lane, the value, otherwise)
        let shared = RowUnits::of_task(m).first_two_shared();
        let Some((y0, y1)) = regular_solve_2x2(g00, g01, g11, (u[0], u[1]), shared) else {
            let mut uu = [T::zero(); MAX_TASK];
            uu[..2].copy_from_slice(&u[..2]);
            return pinv_apply_equilibrated(used_block(j, m, n), uu, m, n);
        };
        let mut out = [T::zero(); MAX_DOF];
        for k in 0..n {
            out[k] = a[k] * y0 + b[k] * y1;
        }
        return Some(out);
    }
    let mut g = j.gram_sized(m, n);
    let mut y = [T::zero(); MAX_TASK];
    y[..m].copy_from_slice(&u[..m]);
    let uu = y;
    if regular_solve_gram_in_place(&mut g, m, RowUnits::of_task(m), &mut y).is_none() {
        return pinv_apply_equilibrated(used_block(j, m, n), uu, m, n);
    }
    Some(j.mul_t_sized(&y, m, n))
}

/// A copy of J's used m×n block (zeros beyond), made only on the cold path
/// that takes J by value: so the hot path never holds the whole J in memory
/// (a 1.5 kB zeroing per evaluation in lanes, 10 % of a sweep), only the
/// entries it reads.
#[inline(always)]
fn used_block<T: Real>(j: &Jacobian<T>, m: usize, n: usize) -> Jacobian<T> {
    let mut out = Jacobian {
        rows: m,
        cols: n,
        a: [[T::zero(); MAX_DOF]; MAX_TASK],
    };
    for r in 0..m {
        out.a[r][..n].copy_from_slice(&j.a[r][..n]);
    }
    out
}

/// [`pinv_apply_sized`] once its test failed: again on J equilibrated unit by
/// unit ([`equilibrated`]), for the J whose JJᵀ under- or overflowed (entries
/// beyond ~1e±150). J⁺u = J'ᵀ(J'J'ᵀ)⁻¹Su for J' = SJ. A singular J fails
/// again: this runs once per stop, off the hot path. (J and u by value: a
/// reference would keep the hot path from holding them in registers.)
#[cold]
#[inline(never)]
fn pinv_apply_equilibrated<T: Real>(
    j: Jacobian<T>,
    u: [T; MAX_TASK],
    m: usize,
    n: usize,
) -> Option<[T; MAX_DOF]> {
    let (js, factor) = equilibrated(&j);
    let mut y = [T::zero(); MAX_TASK];
    for r in 0..m {
        y[r] = u[r] * T::from_f64(factor[r]);
    }
    let mut g = js.gram_sized(m, n);
    regular_solve_gram_in_place(&mut g, m, RowUnits::of_task(m), &mut y)?;
    Some(js.mul_t_sized(&y, m, n))
}

/// The regularity test of [`regular_gram`] and the solve of
/// [`solve_gram_in_place`] in one: G y = b in place for a symmetric m×m G
/// whose rows are grouped by `units`, `None` when G fails the test (or is not
/// positive definite). For m ≥ 3 the test reads the LDLᵀ factors that the
/// solve uses ([`regular_ldlt`]: m multiplications), m = 2 is
/// [`regular_solve_2x2`], m = 1 as the two functions do.
#[inline(always)]
pub fn regular_solve_gram_in_place<T: Real>(
    g: &mut [[T; MAX_TASK]; MAX_TASK],
    m: usize,
    units: RowUnits,
    b: &mut [T; MAX_TASK],
) -> Option<()> {
    if m == 2 {
        let shared = units.first_two_shared();
        let (y0, y1) = regular_solve_2x2(g[0][0], g[0][1], g[1][1], (b[0], b[1]), shared)?;
        b[0] = y0;
        b[1] = y1;
        return Some(());
    }
    if m < 2 {
        if !regular_gram(g, m, units).0 {
            return None;
        }
        return solve_gram_in_place(g, m, b);
    }
    let (inv, _) = ldlt_in_place(g, m).ok()?;
    // lane by lane for SIMD scalars (LDLᵀ leaves G's diagonal in place)
    if !regular_ldlt(g, &inv, m, units) {
        return None;
    }
    ldlt_solve_in_place(g, &inv, m, b);
    Some(())
}

/// Solves G y = b in place for a symmetric positive definite m×m G (closed
/// form for m = 2, the planar case; Cholesky otherwise). `None` when G is not
/// positive definite.
#[inline(always)]
pub fn solve_gram_in_place<T: Real>(
    g: &mut [[T; MAX_TASK]; MAX_TASK],
    m: usize,
    b: &mut [T; MAX_TASK],
) -> Option<()> {
    if m == 2 {
        let det = g[0][0] * g[1][1] - g[0][1] * g[0][1];
        if !(det.re() > 0.0) {
            return None;
        }
        let (r0, r1) = (b[0], b[1]);
        b[0] = (g[1][1] * r0 - g[0][1] * r1) / det;
        b[1] = (g[0][0] * r1 - g[0][1] * r0) / det;
        return Some(());
    }
    cholesky_in_place(g, m).ok()?;
    cholesky_solve_in_place(g, m, b);
    Some(())
}

/// The pseudo-inverse J⁺ = Jᵀ(JJᵀ)⁻¹ as an n×m matrix, stored by columns
/// (`out[c]` is column c, of length n).
pub fn pinv(j: &Jacobian) -> Result<[Vector; MAX_TASK], KinematicsError> {
    let mut out = [[0.0; MAX_DOF]; MAX_TASK];
    for c in 0..j.rows {
        let mut e = [0.0; MAX_TASK];
        e[c] = 1.0;
        out[c] = pinv_apply(j, &e)?;
    }
    Ok(out)
}

/// The M-weighted pseudo-inverse J_M⁺ = M⁻¹Jᵀ(JM⁻¹Jᵀ)⁻¹, n×m, stored by columns.
///
/// `m` must be symmetric positive definite (n×n); it is taken by value and
/// factored here. Minimises q̇ᵀMq̇ among the solutions of Jq̇ = ẋ.
pub fn weighted_pinv(j: &Jacobian, m: &Square) -> Result<[Vector; MAX_TASK], KinematicsError> {
    check_regular(j)?;
    let n = j.cols;
    let mut l = *m;
    cholesky_in_place(&mut l, n).map_err(|(pivot, value)| {
        KinematicsError::NotPositiveDefinite {
            pivot: pivot + 1,
            value,
        }
    })?;
    // W = M⁻¹Jᵀ, column by column.
    let mut w = [[0.0; MAX_DOF]; MAX_TASK];
    for r in 0..j.rows {
        w[r][..n].copy_from_slice(&j.a[r][..n]);
        cholesky_solve_in_place(&l, n, &mut w[r]);
    }
    // A = J W (m×m, SPD).
    let mut a = [[0.0; MAX_TASK]; MAX_TASK];
    for r in 0..j.rows {
        for c in 0..j.rows {
            a[r][c] = (0..n).map(|k| j.a[r][k] * w[c][k]).sum();
        }
    }
    let (ok, ratio) = regular_gram(&a, j.rows, RowUnits::of_task(j.rows));
    if !ok || cholesky_in_place(&mut a, j.rows).is_err() {
        return Err(KinematicsError::Singular {
            ratio,
            limit: SINGULAR_RATIO,
            w: manipulability(j),
        });
    }
    let mut out = [[0.0; MAX_DOF]; MAX_TASK];
    for c in 0..j.rows {
        let mut e = [0.0; MAX_TASK];
        e[c] = 1.0;
        cholesky_solve_in_place(&a, j.rows, &mut e);
        for r in 0..j.rows {
            for k in 0..n {
                out[c][k] += w[r][k] * e[r];
            }
        }
    }
    Ok(out)
}
