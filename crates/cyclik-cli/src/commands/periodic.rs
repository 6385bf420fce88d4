//! `cyclik periodic`: the fully periodic optimum.

use super::mu0_of;
use crate::app::Failure;
use crate::args::PeriodicArgs;
use crate::format::{human, human_vec, one_line};
use crate::json::{FailureJson, PeriodicJson, SearchFailedJson, line, norm};
use cyclik::{PeriodicError, PeriodicOptions, solve_periodic, solve_periodic_global};

pub(super) fn run(a: PeriodicArgs) -> Result<(), Failure> {
    let spec = a.problem.spec()?;
    let p = spec.build()?;
    let mu0 = mu0_of(&p, &a.mu0)?;
    if a.global {
        // a one-dimensional manifold only: bad input otherwise
        p.require_scalar("the global periodic search (--global)")?;
    }
    let mut opts = PeriodicOptions::default().max_shots(a.max_shots);
    opts.g_tol = a.g_tol;
    let result = if a.global {
        solve_periodic_global(&p, opts)
    } else {
        solve_periodic(&p, &mu0, opts)
    };
    let s = match result {
        Ok(s) => s,
        Err(e) if e.is_search_failure() => {
            if a.json {
                println!(
                    "{}",
                    line(&SearchFailedJson {
                        converged: false,
                        mu: mu0.clone(),
                        iterations: 0,
                        shots: 0,
                        error: one_line(&e.to_string()),
                        failure: FailureJson::of(&e),
                    })
                );
            } else {
                println!("periodic search failed: {}", one_line(&e.to_string()));
            }
            return Err(Failure::Search(failed_why(&e)));
        }
        Err(e) => return Err(e.into()),
    };
    let mism = norm(&s.shot.qd_mismatch);
    if a.json {
        println!(
            "{}",
            line(&PeriodicJson {
                converged: s.converged,
                q0: s.shot.q0.clone(),
                alpha: s.alpha.clone(),
                mu: s.shot.mu.clone(),
                qd0: s.shot.qd0.clone(),
                cost: s.shot.cost,
                h: s.shot.h,
                residual: s.residual,
                qd_mismatch: s.shot.qd_mismatch.clone(),
                qd_mismatch_norm: mism,
                winding: s.shot.winding,
                iterations: s.iterations,
                shots: s.shots,
                global_search: a.global,
                stop: (!s.converged).then(|| s.stop.to_string()),
            })
        );
    } else {
        println!(
            "cyclik periodic: fully periodic optimum ({} cost{})",
            p.cost().name(),
            if a.global { ", whole manifold" } else { "" }
        );
        println!("  converged          {}", s.converged);
        if !s.converged {
            println!("  stopped because    {}", s.stop);
        }
        println!("  start posture q0   {} rad", human_vec(&s.shot.q0));
        println!("  mu                 {} rad/s", human_vec(&s.shot.mu));
        println!("  qd(t0)             {} rad/s", human_vec(&s.shot.qd0));
        println!("  cost r             {}", human(s.shot.cost));
        println!(
            "  |q(t1) - q(t0)|    {} rad",
            human((2.0 * s.shot.h).sqrt())
        );
        let remark = if mism <= 1e3 * p.tol() {
            "  (no velocity jump at the cycle boundary)"
        } else {
            ""
        };
        println!("  |qd(t1) - qd(t0)|  {} rad/s{remark}", human(mism));
        println!("  iterations         {}  ({} shots)", s.iterations, s.shots);
    }
    if s.converged {
        Ok(())
    } else {
        Err(Failure::Search(format!(
            "the periodic search did not converge: {} (residual {})",
            s.stop,
            human(s.residual)
        )))
    }
}

fn failed_why(e: &PeriodicError) -> String {
    format!("the periodic search failed: {}", one_line(&e.to_string()))
}
