//! Projection of a posture onto the self-motion set of a task point.

use crate::{Chain, KinematicsError, MAX_DOF, Vector, check_len, pinv_apply};

/// A posture brought onto a task point: the result of [`project_onto`]
/// (Newton from a posture near it) and of [`crate::seek`] (damped least
/// squares from a seed far from it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projection {
    /// the posture found, f(q) = target (‖target ⊖ f(q)‖ ≤ the tolerance)
    pub q: Vector,
    /// ‖target ⊖ f(q)‖ at the posture given or the seed, before any step
    pub first_residual: f64,
    /// ‖target ⊖ f(q)‖ at the end
    pub residual: f64,
    /// steps taken (corrections, or accepted steps of the seek)
    pub iterations: usize,
}

/// Residual at which [`project_onto`] stops (docs/method.md, start postures).
pub const PROJECTION_TOL: f64 = 1e-13;
/// Iteration limit of [`project_onto`]; Newton's method from a start within
/// 1e-3 of the path takes three or four.
pub const PROJECTION_MAX_ITER: usize = 50;

/// Projects q onto the self-motion set of `target` by the minimal-norm
/// correction q ← q + J⁺(target ⊖ f(q)) ([`Chain::residual`]), repeated until ‖target − f(q)‖ ≤ `tol`
/// (a Gauss–Newton iteration: quadratic near the set).
///
/// A residual that does not fall below `tol` within [`PROJECTION_MAX_ITER`]
/// corrections (after reaching round-off, a residual that stops falling) is
/// [`KinematicsError::ProjectionFailed`].
pub fn project_onto<C: Chain>(
    chain: &C,
    target: &[f64],
    q: &[f64],
    tol: f64,
) -> Result<Projection, KinematicsError> {
    let n = chain.dof();
    let m = chain.task_dim();
    check_len("start posture", q, n)?;
    check_len("task point", target, m)?;
    let mut qq = [0.0; MAX_DOF];
    qq[..n].copy_from_slice(q);
    let residual_of = |qq: &Vector| {
        let r = chain.residual(target, &qq[..n]);
        let norm = r[..m].iter().map(|v| v * v).sum::<f64>().sqrt();
        (r, norm)
    };
    let (mut r, mut norm) = residual_of(&qq);
    let first = norm;
    let mut it = 0;
    while norm > tol {
        if it == PROJECTION_MAX_ITER {
            return Err(KinematicsError::ProjectionFailed {
                residual: norm,
                iterations: it,
            });
        }
        let j = chain.jacobian(&qq[..n]);
        let dq = pinv_apply(&j, &r)?;
        for i in 0..n {
            qq[i] += dq[i];
        }
        it += 1;
        (r, norm) = residual_of(&qq);
        if !norm.is_finite() {
            return Err(KinematicsError::ProjectionFailed {
                residual: norm,
                iterations: it,
            });
        }
    }
    Ok(Projection {
        q: qq,
        first_residual: first,
        residual: norm,
        iterations: it,
    })
}
