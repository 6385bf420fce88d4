//! Newton on μ (beyond the paper): Nᵀe(μ) = 0 solved with the Jacobian from
//! the variational equations, and the damped Newton iteration it shares with
//! the fully periodic search.

use crate::search::{SearchMethod, SearchOptions, Solution, Stop};
use crate::shot::{ShotOptions, shoot, shoot_sensitive};
use crate::{Metric, PeriodicError, Problem, Task};
use cyclik_kinematics::Chain;
use cyclik_kinematics::linalg::{solve_dense, solve_min_norm};

/// One evaluation of a residual G(z) for [`damped_newton`].
pub(crate) struct NewtonPoint<E> {
    /// G(z)
    pub g: Vec<f64>,
    /// the merit the line search lowers
    pub merit: f64,
    /// ∂G/∂z, by rows
    pub jac: Vec<Vec<f64>>,
    /// what the caller keeps of the evaluation
    pub data: E,
}

/// Where [`damped_newton`] ended.
pub(crate) struct NewtonRun<E> {
    pub z: Vec<f64>,
    pub point: NewtonPoint<E>,
    pub iterations: usize,
    pub shots: usize,
    pub stop: Stop,
    pub history: Vec<f64>,
    pub last_failure: Option<PeriodicError>,
}

/// Damped Newton from z0: the step solves ∂G/∂z · s = −G (faer's LU; when
/// that matrix is singular, the least-squares step of least norm,
/// [`solve_min_norm`]), and is
/// cut by a factor in [0.25, 0.5] ([`backtrack`]) until the merit falls, giving
/// up below 2^−`opts.max_halvings` of the Newton step, or sooner when the
/// merit rises linearly along the step ([`climbs`]); stops
/// when the merit is at most `tol`, or at the limits of `opts`.
pub(crate) fn damped_newton<E>(
    z0: Vec<f64>,
    tol: f64,
    opts: &SearchOptions,
    mut eval: impl FnMut(&[f64]) -> Result<NewtonPoint<E>, PeriodicError>,
) -> Result<NewtonRun<E>, PeriodicError> {
    let mut run = NewtonRun {
        point: eval(&z0)?,
        z: z0,
        iterations: 0,
        shots: 1,
        stop: Stop::Converged,
        history: vec![],
        last_failure: None,
    };
    run.history.push(run.point.merit);
    // a line search gives up below the step of max_halvings halvings
    let floor = 0.5f64.powi(opts.max_halvings.min(1000) as i32);
    while run.point.merit > tol {
        if run.iterations >= opts.max_iterations {
            run.stop = Stop::IterationLimit {
                iterations: run.iterations,
            };
            break;
        }
        if run.shots >= opts.max_shots {
            run.stop = Stop::ShotLimit { shots: run.shots };
            break;
        }
        let minus_g: Vec<f64> = run.point.g.iter().map(|v| -v).collect();
        // a singular matrix (a direction that changes nothing: a joint that
        // moves neither the task nor the cost) takes the least-squares step
        // of least norm, which leaves that direction where it is
        let step = match solve_dense(&run.point.jac, &minus_g) {
            Some(step) => step,
            None => match solve_min_norm(&run.point.jac, &minus_g) {
                Some((step, _rank)) => step,
                None => {
                    run.stop = Stop::SingularNewtonMatrix;
                    break;
                }
            },
        };
        let mut lambda = 1.0;
        let mut accepted = None;
        // the rise of the merit per unit λ at the last rejected trial
        let mut last_rise: Option<f64> = None;
        while lambda >= floor {
            let cand: Vec<f64> = run
                .z
                .iter()
                .zip(&step)
                .map(|(a, s)| a + lambda * s)
                .collect();
            run.shots += 1;
            let cut = match eval(&cand) {
                Ok(p) if p.merit < run.point.merit => {
                    accepted = Some((cand, p));
                    break;
                }
                Ok(p) => {
                    // the merit rises linearly along the step: the direction
                    // climbs it, and shorter steps will not descend
                    let rise = (p.merit - run.point.merit) / lambda;
                    if last_rise.is_some_and(|r| climbs(r, rise)) {
                        break;
                    }
                    last_rise = Some(rise);
                    backtrack(run.point.merit, lambda, p.merit)
                }
                Err(e) => {
                    run.last_failure = Some(e);
                    0.5
                }
            };
            lambda *= cut;
            if run.shots >= opts.max_shots {
                break;
            }
        }
        match accepted {
            Some((z, p)) => {
                run.z = z;
                run.point = p;
                run.iterations += 1;
                run.history.push(run.point.merit);
            }
            None => {
                run.stop = if run.shots >= opts.max_shots {
                    Stop::ShotLimit { shots: run.shots }
                } else {
                    Stop::LineSearchFailed {
                        residual: run.point.merit,
                    }
                };
                break;
            }
        }
    }
    Ok(run)
}

/// Whether two rejected trials, the merit rising by `before` and then `now`
/// per unit λ (the later trial the shorter), show the step's direction
/// climbing the merit: both rises positive and within 10 % of each other, so
/// the merit is linear in λ there with a positive slope, and no shorter step
/// descends (the rise per unit λ tends to that slope as λ → 0).
fn climbs(before: f64, now: f64) -> bool {
    now > 0.0 && before > 0.0 && (now - before).abs() <= 0.1 * now
}

/// The factor in [0.25, 0.5] to cut a rejected step λ by: the minimum of the
/// parabola through the merit m0 at 0 with the Newton slope −2·m0 (exact for a
/// merit ½‖G‖²) and the merit m at λ (Dennis and Schnabel, "Numerical Methods
/// for Unconstrained Optimization", A6.3.1), so that a step far too long is
/// cut by four at once, not halved again and again (measured: the cut of
/// ten that reference allows lost two of the 18 seeds of the global periodic
/// search that four keeps).
fn backtrack(m0: f64, lambda: f64, m: f64) -> f64 {
    let slope = -2.0 * m0;
    let curvature = (m - m0 - slope * lambda) / (lambda * lambda);
    let best = -slope / (2.0 * curvature) / lambda;
    if best.is_finite() {
        best.clamp(0.25, 0.5)
    } else {
        0.5
    }
}

/// Damped Newton on Nᵀe(μ) = 0 from μ0: the Jacobian Nᵀ∂q(t1)/∂μ from the
/// variational equations, the step cut by 2 to 4 (the minimum of the parabola
/// through the merit) until H falls, the line search given up when its trials
/// show H rising linearly along the step; stops when H ≤ h_tol (`opts.sigma`
/// is not used).
pub fn solve_newton<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    mu0: &[f64],
    opts: SearchOptions,
) -> Result<Solution, PeriodicError> {
    let h_tol = opts.checked_h_tol(problem.tol())?;
    let k = problem.redundancy();
    let start = problem.start();
    let null = start.null();
    let run = damped_newton(mu0.to_vec(), h_tol, &opts, |mu| {
        let s = shoot_sensitive(problem, start, mu)?;
        // dF/dμ = Nᵀ ∂q(t1)/∂μ (q0 is fixed)
        let jac = (0..k)
            .map(|r| (0..k).map(|c| null.mul_t(&s.dq1[c])[r]).collect())
            .collect();
        Ok(NewtonPoint {
            g: s.shot.nte.clone(),
            merit: s.shot.h,
            jac,
            data: (),
        })
    })?;
    let shot = shoot(problem, &run.z, ShotOptions { winding: true })?;
    Ok(Solution {
        converged: run.point.merit <= h_tol,
        shot,
        iterations: run.iterations,
        shots: run.shots,
        method: SearchMethod::Newton,
        stop: run.stop,
        history: run.history,
        last_failure: run.last_failure,
    })
}

#[cfg(test)]
mod tests {
    use super::{NewtonPoint, backtrack, damped_newton};
    use crate::search::{SearchOptions, Stop};

    #[test]
    fn the_cut_is_the_parabolas_minimum_within_its_bounds() {
        // m(λ) = m0 (1 − 2λ) + c λ², least at λ = m0 / c
        let m0 = 0.7;
        for (best, want) in [
            (0.3, 0.3),
            (0.45, 0.45),
            (0.01, 0.25),
            (0.003, 0.25),
            (0.9, 0.5),
        ] {
            let c = m0 / best;
            let m = |l: f64| m0 * (1.0 - 2.0 * l) + c * l * l;
            let cut = backtrack(m0, 1.0, m(1.0));
            assert!((cut - want).abs() < 1e-12, "{cut} for {best}");
            // from a shorter trial the factor is relative to it: 0.3 for the
            // parabola least at 0.003, a halving for those least beyond 0.01
            let cut = backtrack(m0, 0.01, m(0.01));
            let rel = (best / 0.01_f64).clamp(0.25, 0.5);
            assert!((cut - rel).abs() < 1e-9, "{cut} from 0.01 for {best}");
        }
    }

    #[test]
    fn a_direction_that_climbs_the_merit_gives_up_at_once() {
        // G(z) = 1 + |z|: the merit ½(1 + λ)² rises along the step by 1 + λ/2
        // per unit λ: 1.5 at λ = 1, 1.125 at 1/4, 1.03 at 1/16, within 10 %
        // of the one before: the search stops there, not at 2^-30
        let eval = |z: &[f64]| {
            Ok(NewtonPoint {
                g: vec![1.0 + z[0].abs()],
                merit: 0.5 * (1.0 + z[0].abs()).powi(2),
                jac: vec![vec![1.0]],
                data: (),
            })
        };
        let run = damped_newton(vec![0.0], 1e-12, &SearchOptions::default(), eval).unwrap();
        assert!(matches!(run.stop, Stop::LineSearchFailed { .. }));
        assert_eq!(run.shots, 1 + 3, "the first point and 3 trials");
    }

    #[test]
    fn a_merit_that_never_falls_gives_up_at_the_floor() {
        // every trial a little worse by the same amount (no linear rise): the
        // first cut just under a half (the parabola), then halvings: λ = 1,
        // then just under 1/2, …, 2^-29; the next, just under 2^-30, is below
        // the floor and the search gives up
        let eval = |z: &[f64]| {
            Ok(NewtonPoint {
                g: vec![1.0],
                merit: if z[0] == 0.0 { 0.5 } else { 0.5 + 1e-9 },
                jac: vec![vec![1.0]],
                data: (),
            })
        };
        let run = damped_newton(vec![0.0], 1e-12, &SearchOptions::default(), eval).unwrap();
        assert!(matches!(run.stop, Stop::LineSearchFailed { .. }));
        assert_eq!(run.shots, 1 + 30, "the first point and 30 trials");
    }
}
