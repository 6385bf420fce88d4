//! An orthonormal basis N of the null space of J.

use crate::{Jacobian, KinematicsError, MAX_DOF, NullBasis, check_regular};

/// An orthonormal basis of the null space of J.
///
/// For a 2×3 Jacobian with rows a, b this is the closed form N = (b × a)/‖b × a‖,
/// the sign convention of the paper (docs/method.md). For other sizes it is
/// [`null_basis_svd`]. Singular J is an error.
pub fn null_basis(j: &Jacobian) -> Result<NullBasis, KinematicsError> {
    if j.cols <= j.rows {
        return Err(KinematicsError::NotRedundant {
            dof: j.cols,
            task: j.rows,
        });
    }
    check_regular(j)?;
    if j.rows == 2 && j.cols == 3 {
        let (a, b) = (&j.a[0], &j.a[1]);
        let c = [
            b[1] * a[2] - b[2] * a[1],
            b[2] * a[0] - b[0] * a[2],
            b[0] * a[1] - b[1] * a[0],
        ];
        let norm = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
        let mut cols = [[0.0; MAX_DOF]; MAX_DOF];
        for i in 0..3 {
            cols[0][i] = c[i] / norm;
        }
        return Ok(NullBasis {
            dof: 3,
            dim: 1,
            cols,
        });
    }
    null_basis_svd(j)
}

/// The null-space basis from faer's SVD: the right singular vectors of the
/// n − m smallest singular values (J has full row rank, checked by the caller
/// or here).
///
/// Sign rule, so that the basis is deterministic: each column is flipped so that
/// its entry of largest magnitude (the first such, on ties within 1e-12) is
/// positive. For n − m > 1 the basis is otherwise whatever the SVD returns: the
/// methods built on it report the basis-free q̇(t0) beside μ.
pub fn null_basis_svd(j: &Jacobian) -> Result<NullBasis, KinematicsError> {
    let (m, n) = (j.rows, j.cols);
    if n <= m {
        return Err(KinematicsError::NotRedundant { dof: n, task: m });
    }
    check_regular(j)?;
    let mat = faer::Mat::<f64>::from_fn(m, n, |r, c| j.a[r][c]);
    let svd = mat.svd().map_err(|_| KinematicsError::Svd)?;
    let v = svd.V();
    let mut cols = [[0.0; MAX_DOF]; MAX_DOF];
    for c in 0..(n - m) {
        let mut big = 0usize;
        for i in 0..n {
            if v[(i, m + c)].abs() > v[(big, m + c)].abs() + 1e-12 {
                big = i;
            }
        }
        let s = if v[(big, m + c)] < 0.0 { -1.0 } else { 1.0 };
        for i in 0..n {
            cols[c][i] = s * v[(i, m + c)];
        }
    }
    Ok(NullBasis {
        dof: n,
        dim: n - m,
        cols,
    })
}
