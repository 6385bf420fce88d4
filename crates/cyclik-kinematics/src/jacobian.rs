//! Fixed-size matrices of the hot path: the Jacobian J (m×n) and an
//! orthonormal null-space basis N (n×(n−m)).

use crate::{MAX_DOF, MAX_TASK, Real, Vector};

/// A Jacobian (or any m×n matrix with m ≤ `R`, n ≤ [`MAX_DOF`]), stored by
/// rows in fixed arrays. `R` is the row capacity: [`MAX_TASK`] for task
/// Jacobians, [`POINT_ROWS`] for the link points of [`crate::LinkFrames`]
/// (smaller arrays to copy on the hot path).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jacobian<T = f64, const R: usize = MAX_TASK> {
    /// rows used (m)
    pub rows: usize,
    /// columns used (n)
    pub cols: usize,
    /// entries, `a[i][j]` is row i, column j
    pub a: [[T; MAX_DOF]; R],
}

/// Row capacity of a link point's Jacobian (a point in 3-D space).
pub const POINT_ROWS: usize = 3;

impl<T: Real, const R: usize> Jacobian<T, R> {
    /// A zero m×n matrix.
    #[inline(always)]
    pub fn zeros(rows: usize, cols: usize) -> Self {
        debug_assert!(rows <= R && cols <= MAX_DOF);
        Self {
            rows,
            cols,
            a: [[T::zero(); MAX_DOF]; R],
        }
    }

    /// The same matrix with row capacity `R2` (which must hold its rows).
    #[inline(always)]
    pub fn resized<const R2: usize>(&self) -> Jacobian<T, R2> {
        debug_assert!(self.rows <= R2);
        let mut out = Jacobian::<T, R2>::zeros(self.rows, self.cols);
        for r in 0..self.rows.min(R2) {
            out.a[r] = self.a[r];
        }
        out
    }

    /// J v (length m).
    #[inline(always)]
    pub fn mul(&self, v: &[T]) -> [T; MAX_TASK] {
        let mut out = [T::zero(); MAX_TASK];
        for i in 0..self.rows {
            let mut s = T::zero();
            for j in 0..self.cols {
                s += self.a[i][j] * v[j];
            }
            out[i] = s;
        }
        out
    }

    /// Jᵀ u (length n).
    #[inline(always)]
    pub fn mul_t(&self, u: &[T]) -> [T; MAX_DOF] {
        self.mul_t_sized(u, self.rows, self.cols)
    }

    /// [`Jacobian::mul_t`] with m = `rows` and n = `cols` from the caller (a
    /// chain's `task_dim()` and `dof()`, constants for a fixed-size twin, so
    /// the loops unroll).
    #[inline(always)]
    pub fn mul_t_sized(&self, u: &[T], rows: usize, cols: usize) -> [T; MAX_DOF] {
        debug_assert_eq!((self.rows, self.cols), (rows, cols));
        let mut out = [T::zero(); MAX_DOF];
        for i in 0..rows {
            for j in 0..cols {
                out[j] += self.a[i][j] * u[i];
            }
        }
        out
    }

    /// The Gram matrix JJᵀ (m×m).
    #[inline(always)]
    pub fn gram(&self) -> [[T; MAX_TASK]; MAX_TASK] {
        self.gram_sized(self.rows, self.cols)
    }

    /// [`Jacobian::gram`] with m = `rows` and n = `cols` from the caller.
    #[inline(always)]
    pub fn gram_sized(&self, rows: usize, cols: usize) -> [[T; MAX_TASK]; MAX_TASK] {
        debug_assert_eq!((self.rows, self.cols), (rows, cols));
        let mut g = [[T::zero(); MAX_TASK]; MAX_TASK];
        for i in 0..rows {
            for k in 0..=i {
                let mut s = T::zero();
                for j in 0..cols {
                    s += self.a[i][j] * self.a[k][j];
                }
                g[i][k] = s;
                g[k][i] = s;
            }
        }
        g
    }
}

/// An orthonormal basis of the null space of J: n×k with k = n − m, stored by
/// columns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NullBasis {
    /// n
    pub dof: usize,
    /// k = n − m
    pub dim: usize,
    /// `cols[c]` is column c
    pub cols: [Vector; MAX_DOF],
}

impl NullBasis {
    /// Column c.
    pub fn col(&self, c: usize) -> &[f64] {
        &self.cols[c][..self.dof]
    }

    /// N μ (length n).
    pub fn mul(&self, mu: &[f64]) -> Vector {
        let mut out = [0.0; MAX_DOF];
        for c in 0..self.dim {
            for i in 0..self.dof {
                out[i] += self.cols[c][i] * mu[c];
            }
        }
        out
    }

    /// Nᵀ v (length k).
    pub fn mul_t(&self, v: &[f64]) -> Vector {
        let mut out = [0.0; MAX_DOF];
        for c in 0..self.dim {
            let mut s = 0.0;
            for i in 0..self.dof {
                s += self.cols[c][i] * v[i];
            }
            out[c] = s;
        }
        out
    }
}
