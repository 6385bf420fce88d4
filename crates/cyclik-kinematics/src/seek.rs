//! Finding a posture on a task point from a seed far from it: damped least
//! squares (Levenberg–Marquardt on the task residual) with a step-length
//! safeguard, for any [`Chain`].

use crate::linalg::{cholesky_in_place, cholesky_solve_in_place};
use crate::{Chain, KinematicsError, MAX_DOF, MAX_TASK, Projection, Vector, check_len};

/// Most trial steps of [`seek`], accepted and rejected.
pub const SEEK_MAX_TRIALS: usize = 500;
/// The longest step of [`seek`] in joint space (rad for revolute joints).
pub const SEEK_MAX_STEP: f64 = 0.5;

/// Damped least squares from `seed` to a posture with ‖target ⊖ f(q)‖ ≤ `tol`
/// ([`Chain::residual`], [`Chain::jacobian`]).
///
/// Each trial step is dq = Jᵀ(JJᵀ + λ²I)⁻¹ r, shortened to at most
/// [`SEEK_MAX_STEP`]; it is accepted when the residual falls (and λ shrinks),
/// refused otherwise (and λ grows). As λ → 0 near the set this is the
/// minimal-norm Gauss–Newton step, quadratic. A stationary point that is not
/// on the set (the stretched arm of the zero seed, where Jᵀr = 0) is left by
/// a fixed small bend of every joint, at most a few times. A residual that
/// stops falling, or [`SEEK_MAX_TRIALS`] trials, is
/// [`KinematicsError::SeekStalled`] with the residual reached and its posture.
pub fn seek<C: Chain>(
    chain: &C,
    target: &[f64],
    seed: &[f64],
    tol: f64,
) -> Result<Projection, KinematicsError> {
    let n = chain.dof();
    let m = chain.task_dim();
    check_len("seed", seed, n)?;
    check_len("task point", target, m)?;
    let norm_of = |q: &Vector| {
        let r = chain.residual(target, &q[..n]);
        let v = r[..m].iter().map(|x| x * x).sum::<f64>().sqrt();
        (r, v)
    };
    let mut q = [0.0; MAX_DOF];
    q[..n].copy_from_slice(seed);
    let (mut r, mut norm) = norm_of(&q);
    let first = norm;
    let stalled = |residual: f64, iterations: usize, q: Vector| KinematicsError::SeekStalled {
        residual,
        iterations,
        q,
    };
    // λ² = damping · tr(JJᵀ)/m: scale-free
    let mut damping = 1e-3;
    let (mut accepted, mut bends) = (0, 0);
    for _ in 0..SEEK_MAX_TRIALS {
        if norm <= tol {
            return Ok(Projection {
                q,
                first_residual: first,
                residual: norm,
                iterations: accepted,
            });
        }
        let j = chain.jacobian(&q[..n]);
        let g = j.mul_t(&r);
        let gnorm = g[..n].iter().map(|x| x * x).sum::<f64>().sqrt();
        let jnorm = (0..m)
            .map(|i| (0..n).map(|k| j.a[i][k] * j.a[i][k]).sum::<f64>())
            .sum::<f64>()
            .sqrt();
        if gnorm <= 1e-12 * jnorm.max(1.0) * norm || damping > 1e12 {
            // stationary off the set: bend and go on, a few times at most
            if bends == 4 {
                return Err(stalled(norm, accepted, q));
            }
            bends += 1;
            for (k, qk) in q[..n].iter_mut().enumerate() {
                *qk += if k % 2 == 0 { 0.1 } else { -0.1 };
            }
            (r, norm) = norm_of(&q);
            damping = 1e-3;
            continue;
        }
        let mut a = j.gram();
        let trace: f64 = (0..m).map(|i| a[i][i]).sum();
        let lambda2 = damping * (trace / m as f64).max(f64::MIN_POSITIVE);
        for (i, row) in a.iter_mut().enumerate().take(m) {
            row[i] += lambda2;
        }
        let mut y: [f64; MAX_TASK] = r;
        if cholesky_in_place(&mut a, m).is_err() {
            damping *= 10.0;
            continue;
        }
        cholesky_solve_in_place(&a, m, &mut y[..m]);
        let mut dq = j.mul_t(&y);
        let len = dq[..n].iter().map(|x| x * x).sum::<f64>().sqrt();
        if !len.is_finite() {
            return Err(stalled(norm, accepted, q));
        }
        if len > SEEK_MAX_STEP {
            for d in dq[..n].iter_mut() {
                *d *= SEEK_MAX_STEP / len;
            }
        }
        let mut trial = q;
        for k in 0..n {
            trial[k] += dq[k];
        }
        let (rt, nt) = norm_of(&trial);
        if nt < norm {
            (q, r, norm) = (trial, rt, nt);
            accepted += 1;
            damping = (damping / 3.0).max(1e-15);
        } else {
            damping *= 4.0;
        }
    }
    Err(stalled(norm, accepted, q))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{PROJECTION_TOL, PlanarChain};

    #[test]
    fn from_the_zero_seed_onto_a_circle_start() {
        let arm = PlanarChain::new(&[3.0, 2.5, 2.0, 1.0]).unwrap();
        let s = seek(&arm, &[5.0, 0.0], &[0.0; 4], PROJECTION_TOL).unwrap();
        let x = arm.forward(&s.q[..4]);
        assert!((x[0] - 5.0).abs() < 1e-12 && x[1].abs() < 1e-12, "{x:?}");
        assert!((s.first_residual - 3.5).abs() < 1e-12);
    }

    #[test]
    fn an_unreachable_point_stalls_with_the_residual_reached() {
        let arm = PlanarChain::new(&[1.0, 1.0, 1.0]).unwrap();
        match seek(&arm, &[5.0, 0.0], &[0.3, 0.2, 0.1], PROJECTION_TOL) {
            Err(KinematicsError::SeekStalled { residual, .. }) => {
                // the nearest the arm gets is 3 short of the point
                assert!((residual - 2.0).abs() < 1e-6, "{residual}");
            }
            other => panic!("{other:?}"),
        }
    }
}
