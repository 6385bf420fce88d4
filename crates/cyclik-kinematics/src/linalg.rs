//! Tiny dense linear algebra on fixed arrays, for the hot path.
//!
//! faer is the right tool for general matrices, not for 2×2 and 3×3 ones solved
//! millions of times per sweep: these loops are unrolled by the compiler and
//! allocate nothing.

use crate::{MAX_DOF, MAX_TASK, Real};

/// An n×n matrix (n ≤ [`MAX_DOF`]) in a fixed array, by rows.
pub type Square = [[f64; MAX_DOF]; MAX_DOF];

/// Cholesky factorisation A = LLᵀ of the leading n×n block, in place (the lower triangle receives L).
/// Returns false when A is not (numerically) positive definite.
#[inline(always)]
pub fn cholesky_in_place<T: Real, const N: usize>(a: &mut [[T; N]; N], n: usize) -> bool {
    for j in 0..n {
        let mut d = a[j][j];
        for k in 0..j {
            d -= a[j][k] * a[j][k];
        }
        if !(d.re() > 0.0) {
            return false;
        }
        let d = d.sqrt();
        a[j][j] = d;
        for i in (j + 1)..n {
            let mut s = a[i][j];
            for k in 0..j {
                s -= a[i][k] * a[j][k];
            }
            a[i][j] = s / d;
        }
    }
    true
}

/// Solves LLᵀ x = b in place, with L from [`cholesky_in_place`].
#[inline(always)]
pub fn cholesky_solve_in_place<T: Real, const N: usize>(l: &[[T; N]; N], n: usize, b: &mut [T]) {
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i][k] * b[k];
        }
        b[i] = s / l[i][i];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in (i + 1)..n {
            s -= l[k][i] * b[k];
        }
        b[i] = s / l[i][i];
    }
}

/// Determinant of an m×m matrix, m ≤ 3.
pub(crate) fn det_small(g: &[[f64; MAX_TASK]; MAX_TASK], m: usize) -> f64 {
    match m {
        1 => g[0][0],
        2 => g[0][0] * g[1][1] - g[0][1] * g[1][0],
        3 => {
            g[0][0] * (g[1][1] * g[2][2] - g[1][2] * g[2][1])
                - g[0][1] * (g[1][0] * g[2][2] - g[1][2] * g[2][0])
                + g[0][2] * (g[1][0] * g[2][1] - g[1][1] * g[2][0])
        }
        _ => f64::NAN,
    }
}
