//! `cyclik animate`: the solution as an animated SVG, alone or beside the
//! local method.

use super::{Failure, ProblemArgs, is_search_failure, one_line};
use crate::{Error, SearchOptions, default_h_tol, solve_gradient, write_atomic};
use clap::Args;
use std::path::PathBuf;

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum CompareWith {
    /// resolved-rate control q̇ = J⁺ẋ
    Local,
}

#[derive(Args)]
pub(super) struct AnimateArgs {
    #[command(flatten)]
    pub(super) problem: ProblemArgs,
    /// initial μ of the gradient search (n − m values)
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        value_name = "V,..."
    )]
    mu0: Option<Vec<f64>>,
    /// the SVG file to write (atomically)
    #[arg(long, value_name = "FILE.svg", default_value = "cyclik-motion.svg")]
    out: PathBuf,
    /// cycles to play (default 1, or 10 with --compare)
    #[arg(long)]
    cycles: Option<usize>,
    /// play another method beside the solution
    #[arg(long, value_enum)]
    compare: Option<CompareWith>,
}

pub(super) fn run_animate(a: AnimateArgs) -> Result<(), Failure> {
    use crate::reproduce::motion;
    let spec = a.problem.spec()?;
    let p = spec.build()?;
    let k = p.redundancy();
    let mu0 = a.mu0.clone().unwrap_or_else(|| vec![0.0; k]);
    if mu0.len() != k {
        return Err(Error::BadInput {
            what: "mu0",
            message: format!("has {} values, the arm's redundancy is {k}", mu0.len()),
        }
        .into());
    }
    let cycles = a.cycles.unwrap_or(if a.compare.is_some() { 10 } else { 1 });
    if !(1..=100).contains(&cycles) {
        return Err(Error::BadInput {
            what: "cycles",
            message: format!("{cycles} must be between 1 and 100"),
        }
        .into());
    }
    let sol = match solve_gradient(&p, &mu0, SearchOptions::new(default_h_tol(spec.tol))) {
        Ok(s) if s.converged => s,
        Ok(s) => {
            println!("search did not converge ({:?}): nothing written", s.stop);
            return Err(Failure::Search);
        }
        Err(e) if is_search_failure(&e) => {
            println!("search failed: {}", one_line(&e.to_string()));
            return Err(Failure::Search);
        }
        Err(e) => return Err(e.into()),
    };
    let doc = match a.compare {
        Some(CompareWith::Local) => motion::compare_svg(&p, &sol.shot.mu, cycles)?,
        None => motion::motion_svg(&p, &sol.shot.mu, cycles, "periodic optimum")?,
    };
    write_atomic(&a.out, doc.svg.as_bytes())?;
    println!(
        "wrote {} ({} cycles, mu = {:?})",
        a.out.display(),
        cycles,
        sol.shot.mu
    );
    Ok(())
}
