//! A Cholesky factor M = LLᵀ on the fixed-size path.

use crate::DynamicsError;
use cyclik_kinematics::linalg::{cholesky_in_place, cholesky_solve_in_place};
use cyclik_kinematics::{MAX_DOF, Real};

/// A Cholesky factor M = LLᵀ on the fixed-size path, in any [`Real`] scalar.
#[derive(Clone, Copy, Debug)]
pub struct Cholesky<T = f64> {
    n: usize,
    l: [[T; MAX_DOF]; MAX_DOF],
}

impl<T: Real> Cholesky<T> {
    /// Factors the leading n×n block of a symmetric positive definite matrix;
    /// the error names the first pivot (1-based) that is not positive.
    #[inline]
    pub fn factor(m: &[[T; MAX_DOF]; MAX_DOF], n: usize) -> Result<Self, DynamicsError> {
        let mut l = *m;
        cholesky_in_place(&mut l, n).map_err(|(pivot, value)| {
            DynamicsError::NotPositiveDefinite {
                pivot: pivot + 1,
                value,
            }
        })?;
        Ok(Self { n, l })
    }

    /// Overwrites b with M⁻¹b.
    #[inline]
    pub fn solve_in_place(&self, b: &mut [T]) {
        cholesky_solve_in_place(&self.l, self.n, b);
    }
}
