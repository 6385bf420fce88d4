//! Manipulability, the regularity test, and the pseudo-inverses J⁺ and J_M⁺.

use crate::linalg::{
    cholesky_in_place, cholesky_solve_in_place, det_small, ldlt_in_place, ldlt_solve_in_place,
    regular_det, regular_gram,
};
use crate::{Jacobian, KinematicsError, MAX_DOF, MAX_TASK, Real, SINGULAR_RATIO, Square, Vector};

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
/// (see [`SINGULAR_RATIO`]).
pub fn check_regular(j: &Jacobian) -> Result<(), KinematicsError> {
    let (ok, ratio) = regular_gram(&j.gram(), j.rows);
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
        ratio: regular_gram(&j.gram(), j.rows).1,
        limit: SINGULAR_RATIO,
        w: manipulability(j),
    })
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
        let det = g00 * g11 - g01 * g01;
        let tr = g00 + g11;
        // lane by lane for SIMD scalars (one lane, the value, otherwise)
        if !(0..T::LANES).all(|l| regular_det(det.lane(l), tr.lane(l), 2).0) {
            return None;
        }
        let y0 = (g11 * u[0] - g01 * u[1]) / det;
        let y1 = (g00 * u[1] - g01 * u[0]) / det;
        let mut out = [T::zero(); MAX_DOF];
        for k in 0..n {
            out[k] = a[k] * y0 + b[k] * y1;
        }
        return Some(out);
    }
    let mut g = j.gram_sized(m, n);
    let mut y = [T::zero(); MAX_TASK];
    y[..m].copy_from_slice(&u[..m]);
    regular_solve_gram_in_place(&mut g, m, &mut y)?;
    Some(j.mul_t_sized(&y, m, n))
}

/// The regularity test of [`regular_gram`] and the solve of
/// [`solve_gram_in_place`] in one: G y = b in place for a symmetric m×m G,
/// `None` when G fails the test (or is not positive definite). For m ≥ 3 the
/// determinant comes from the LDLᵀ factors (det G = Π Dᵢᵢ) that the solve
/// uses, instead of a separate elimination; m ≤ 2 as the two functions do.
#[inline(always)]
pub fn regular_solve_gram_in_place<T: Real>(
    g: &mut [[T; MAX_TASK]; MAX_TASK],
    m: usize,
    b: &mut [T; MAX_TASK],
) -> Option<()> {
    if m <= 2 {
        if !regular_gram(g, m).0 {
            return None;
        }
        return solve_gram_in_place(g, m, b);
    }
    let (inv, det) = ldlt_in_place(g, m).ok()?;
    // lane by lane for SIMD scalars (LDLᵀ leaves G's diagonal in place)
    for l in 0..T::LANES {
        let mut trace = 0.0;
        for i in 0..m {
            trace += g[i][i].lane(l);
        }
        if !regular_det(det.lane(l), trace, m).0 {
            return None;
        }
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
    let (ok, ratio) = regular_gram(&a, j.rows);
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
