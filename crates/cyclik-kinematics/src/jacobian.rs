//! Fixed-size matrices of the hot path: the Jacobian J (m×n) and an
//! orthonormal null-space basis N (n×(n−m)).

use crate::{MAX_DOF, MAX_TASK, Real, Vector};

/// A Jacobian (or any m×n matrix with m ≤ [`MAX_TASK`], n ≤ [`MAX_DOF`]),
/// stored by rows in fixed arrays.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jacobian<T = f64> {
    /// rows used (m)
    pub rows: usize,
    /// columns used (n)
    pub cols: usize,
    /// entries, `a[i][j]` is row i, column j
    pub a: [[T; MAX_DOF]; MAX_TASK],
}

impl<T: Real> Jacobian<T> {
    /// A zero m×n matrix.
    #[inline]
    pub fn zeros(rows: usize, cols: usize) -> Self {
        debug_assert!(rows <= MAX_TASK && cols <= MAX_DOF);
        Self {
            rows,
            cols,
            a: [[T::zero(); MAX_DOF]; MAX_TASK],
        }
    }

    /// J v (length m).
    #[inline]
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
    #[inline]
    pub fn mul_t(&self, u: &[T]) -> [T; MAX_DOF] {
        let mut out = [T::zero(); MAX_DOF];
        for i in 0..self.rows {
            for j in 0..self.cols {
                out[j] += self.a[i][j] * u[i];
            }
        }
        out
    }

    /// The Gram matrix JJᵀ (m×m).
    #[inline]
    pub fn gram(&self) -> [[T; MAX_TASK]; MAX_TASK] {
        let mut g = [[T::zero(); MAX_TASK]; MAX_TASK];
        for i in 0..self.rows {
            for k in 0..=i {
                let mut s = T::zero();
                for j in 0..self.cols {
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
