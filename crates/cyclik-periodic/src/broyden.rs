//! Newton's method for a small system g(z) = 0 whose every evaluation is a
//! shot, with the Jacobian kept between steps: taken once by forward
//! differences, then corrected by Broyden's rank-one update after each
//! accepted step, and taken afresh only where a stale one stops descending.
//! A continuation carries it from one step to the next, so a step the
//! predictor placed well costs a shot or two instead of 1 + k per
//! iteration.

use crate::PeriodicError;
use cyclik_kinematics::linalg::solve_dense;

/// The Jacobian carried between calls of [`broyden`] (`None`: take it by
/// differences at the next start).
pub(crate) type Carried = Option<Vec<Vec<f64>>>;

/// What [`broyden`] found: the root when ‖g‖∞ ≤ `accept` (with its ‖g‖∞),
/// and the evaluations it took.
pub(crate) struct Broyden {
    pub(crate) root: Option<(Vec<f64>, f64)>,
    pub(crate) evaluations: usize,
}

fn norm2(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum()
}

/// Solves g(z) = 0 from `z0` to ‖g‖∞ ≤ `accept` in at most `max_evals`
/// evaluations, and goes on towards ‖g‖∞ ≤ `polish` (≤ `accept`) while
/// steps descend; `h[c]` is the difference step of coordinate c; `jac` is
/// the Jacobian carried in and out. A step must lower ‖g‖₂; with a fresh
/// Jacobian it is halved down to 1/16, with a stale one the Jacobian is
/// taken afresh first. An evaluation that fails (the shot stops) counts as
/// no descent.
pub(crate) fn broyden(
    z0: &[f64],
    (accept, polish): (f64, f64),
    h: &[f64],
    max_evals: usize,
    jac: &mut Carried,
    mut g: impl FnMut(&[f64]) -> Result<Vec<f64>, PeriodicError>,
) -> Broyden {
    let k = z0.len();
    let mut evals = 0usize;
    let mut call = |z: &[f64], evals: &mut usize| {
        *evals += 1;
        g(z).ok().filter(|v| v.iter().all(|x| x.is_finite()))
    };
    // what has reached `accept` is returned however the polish ends
    let mut good: Option<(Vec<f64>, f64)> = None;
    let fail = |evals, good: Option<(Vec<f64>, f64)>| Broyden {
        root: good,
        evaluations: evals,
    };
    let mut z = z0.to_vec();
    let Some(mut gz) = call(&z, &mut evals) else {
        *jac = None;
        return fail(evals, None);
    };
    let mut fresh = false;
    loop {
        let worst = gz.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        if worst <= accept {
            good = Some((z.clone(), worst));
        }
        if worst <= polish {
            return fail(evals, good);
        }
        if evals >= max_evals {
            return fail(evals, good);
        }
        if jac
            .as_ref()
            .is_none_or(|j| j.len() != gz.len() || j[0].len() != k)
        {
            // differences and at least one trial step must fit the budget
            if evals + k >= max_evals {
                return fail(evals, good);
            }
            let mut cols = vec![vec![0.0; k]; gz.len()];
            for c in 0..k {
                let mut zp = z.clone();
                zp[c] += h[c];
                let Some(gp) = call(&zp, &mut evals) else {
                    *jac = None;
                    return fail(evals, good);
                };
                for (row, (a, b)) in cols.iter_mut().zip(gp.iter().zip(&gz)) {
                    row[c] = (a - b) / h[c];
                }
            }
            *jac = Some(cols);
            fresh = true;
        }
        let j = jac.as_mut().expect("taken above");
        let minus_g: Vec<f64> = gz.iter().map(|v| -v).collect();
        let Some(step) = solve_dense(j, &minus_g) else {
            *jac = None;
            if fresh {
                return fail(evals, good);
            }
            continue;
        };
        let mut lambda = 1.0;
        let mut accepted = false;
        while lambda >= 1.0 / 16.0 && evals < max_evals {
            let cand: Vec<f64> = z.iter().zip(&step).map(|(a, s)| a + lambda * s).collect();
            match call(&cand, &mut evals) {
                Some(gc) if norm2(&gc) < norm2(&gz) => {
                    // Broyden's update: J += (Δg − J Δz) Δzᵀ / Δzᵀ Δz
                    let dz: Vec<f64> = cand.iter().zip(&z).map(|(a, b)| a - b).collect();
                    let dd = norm2(&dz);
                    if dd > 0.0 {
                        for (i, row) in j.iter_mut().enumerate() {
                            let jdz: f64 = row.iter().zip(&dz).map(|(a, b)| a * b).sum();
                            let u = (gc[i] - gz[i] - jdz) / dd;
                            for (r, d) in row.iter_mut().zip(&dz) {
                                *r += u * d;
                            }
                        }
                    }
                    (z, gz) = (cand, gc);
                    accepted = true;
                    fresh = false;
                    break;
                }
                _ if !fresh => break,
                _ => lambda *= 0.5,
            }
        }
        if !accepted {
            if fresh || evals >= max_evals {
                // a polish that stopped descending keeps what it had
                if good.is_none() {
                    *jac = None;
                }
                return fail(evals, good);
            }
            // a stale Jacobian: take it afresh here
            *jac = None;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A root of a smooth 2 × 2 system, then of a shifted one from the
    /// carried Jacobian in fewer evaluations than differences would take.
    #[test]
    fn finds_a_root_and_reuses_the_jacobian() {
        let f = |shift: f64| {
            move |z: &[f64]| -> Result<Vec<f64>, PeriodicError> {
                Ok(vec![
                    z[0] * z[0] + z[1] - 2.0 - shift,
                    z[0] - z[1] * z[1] * z[1],
                ])
            }
        };
        let mut jac = None;
        let h = [1e-7, 1e-7];
        let a = broyden(&[1.2, 0.9], (1e-12, 1e-12), &h, 100, &mut jac, f(0.0));
        let (z, _) = a.root.unwrap();
        assert!(
            (z[0] - 1.0).abs() < 1e-10 && (z[1] - 1.0).abs() < 1e-10,
            "{z:?}"
        );
        let b = broyden(&z, (1e-12, 1e-12), &h, 100, &mut jac, f(0.01));
        let (w, _) = b.root.unwrap();
        assert!((w[0] * w[0] + w[1] - 2.01).abs() < 1e-12 && (w[0] - w[1].powi(3)).abs() < 1e-12);
        assert!(
            b.evaluations < a.evaluations,
            "{} vs {}",
            b.evaluations,
            a.evaluations
        );
    }

    /// No root: it says so within its evaluations.
    #[test]
    fn gives_up_without_a_root() {
        let mut jac = None;
        let r = broyden(&[0.5], (1e-12, 1e-12), &[1e-7], 40, &mut jac, |z| {
            Ok(vec![z[0] * z[0] + 1.0])
        });
        assert!(r.root.is_none() && r.evaluations <= 40);
    }
}
