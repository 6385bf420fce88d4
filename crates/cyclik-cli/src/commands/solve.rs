//! `cyclik solve`: the periodic extremal from μ0.

use super::mu0_of;
use crate::app::Failure;
use crate::args::{MethodArg, SolveArgs};
use crate::format::{human, human_vec, one_line};
use crate::json::{FailureJson, SearchFailedJson, SolveJson, line, norm};
use cyclik::{PlanarProblem, SearchOptions, Solution, Stop, solve_gradient, solve_newton};

pub(super) fn run(a: SolveArgs) -> Result<(), Failure> {
    let spec = a.problem.spec()?;
    let p = spec.build()?;
    let mu0 = mu0_of(&p, &a.mu0)?;
    let mut opts = SearchOptions::default()
        .sigma(a.sigma)
        .max_iterations(a.max_iterations)
        .max_shots(a.max_shots);
    opts.h_tol = a.h_tol;
    let result = match a.method {
        MethodArg::Gradient => solve_gradient(&p, &mu0, opts),
        MethodArg::Newton => solve_newton(&p, &mu0, opts),
    };
    let sol = match result {
        Ok(s) => s,
        Err(e) if e.is_search_failure() => {
            let why = format!(
                "the first shot from mu0 = {mu0:?} failed: {}",
                one_line(&e.to_string())
            );
            if a.json {
                println!(
                    "{}",
                    line(&SearchFailedJson {
                        converged: false,
                        mu: mu0.clone(),
                        iterations: 0,
                        shots: 1,
                        error: one_line(&e.to_string()),
                        failure: FailureJson::of(&e),
                    })
                );
            } else {
                println!("search failed: {why}");
            }
            return Err(Failure::Search(why));
        }
        Err(e) => return Err(e.into()),
    };
    if a.json {
        println!("{}", line(&SolveJson::of(&p, &sol)));
    } else {
        print_solution(&p, &sol);
    }
    if sol.converged {
        Ok(())
    } else {
        Err(Failure::Search(format!(
            "the {} search did not converge: {} (H = {}, mu = {})",
            sol.method.name(),
            sol.stop,
            human(sol.shot.h),
            human_vec(&sol.shot.mu)
        )))
    }
}

fn print_solution(p: &PlanarProblem, s: &Solution) {
    let shot = &s.shot;
    println!(
        "cyclik solve: {} cost, {} search",
        p.cost().name(),
        s.method.name()
    );
    println!("  converged         {}", s.converged);
    if s.stop != Stop::Converged {
        println!("  stopped because   {}", s.stop);
    }
    let start = p.start();
    if start.first_residual() > 0.0 {
        println!(
            "  start posture q0  {} rad  [projected, was {} off the path]",
            human_vec(&shot.q0),
            human(start.first_residual())
        );
    } else {
        println!("  start posture q0  {} rad", human_vec(&shot.q0));
    }
    println!("  manipulability w  {}", human(start.manipulability()));
    println!("  mu                {} rad/s", human_vec(&shot.mu));
    println!("  qd(t0)            {} rad/s", human_vec(&shot.qd0));
    println!("  H = |e|^2/2       {} rad^2", human(shot.h));
    println!("  cost r            {}", human(shot.cost));
    println!("  iterations        {}  ({} shots)", s.iterations, s.shots);
    let mism = norm(&shot.qd_mismatch);
    // a jump is there when it is well above what the integrator can resolve
    let remark = if mism > 1e3 * p.tol() {
        "the velocity jumps at the cycle boundary"
    } else {
        "no velocity jump at the cycle boundary"
    };
    println!("  |qd(t1) - qd(t0)| {} rad/s  ({remark})", human(mism));
    match shot.winding {
        Some(w) => println!("  winding (θ2, θ3)  {w}"),
        None => println!("  winding (θ2, θ3)  n/a (not a 3-link arm)"),
    }
}
