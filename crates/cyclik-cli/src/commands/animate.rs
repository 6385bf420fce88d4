//! `cyclik animate`: the solution as an animated SVG, alone or beside the
//! local method.

use super::mu0_of;
use crate::app::Failure;
use crate::args::{AnimateArgs, CompareWith};
use crate::format::one_line;
use cyclik::{Error, SearchOptions, solve_gradient, write_atomic};

pub(super) fn run(a: AnimateArgs) -> Result<(), Failure> {
    use crate::reproduce::motion;
    let spec = a.problem.spec()?;
    if spec.robot.is_some() {
        return Err(Error::BadInput {
            what: "animate",
            message:
                "draws planar arms: give --links (a robot's motion is in `solve --trajectory`)"
                    .into(),
        }
        .into());
    }
    let p = spec.build()?;
    let mu0 = mu0_of(&p, &a.mu0)?;
    let cycles = a.cycles.unwrap_or(if a.compare.is_some() { 10 } else { 1 });
    if !(1..=100).contains(&cycles) {
        return Err(Error::BadInput {
            what: "cycles",
            message: format!("{cycles} must be between 1 and 100"),
        }
        .into());
    }
    let sol = match solve_gradient(&p, &mu0, SearchOptions::default()) {
        Ok(s) if s.converged => s,
        Ok(s) => {
            let why = format!("the search did not converge ({}): nothing written", s.stop);
            println!("{why}");
            return Err(Failure::Search(why));
        }
        Err(e) if e.is_search_failure() => {
            let why = format!("the search failed: {}", one_line(&e.to_string()));
            println!("{why}");
            return Err(Failure::Search(why));
        }
        Err(e) => return Err(e.into()),
    };
    let doc = match a.compare {
        Some(CompareWith::Local) => motion::compare_svg(&p, &sol.shot.mu, cycles)?,
        None => motion::motion_svg(&p, &sol.shot.mu, cycles, "periodic optimum")?,
    };
    write_atomic(&a.out, doc.svg.as_bytes())?;
    println!(
        "wrote {} ({} cycles, mu = {} rad/s)",
        a.out.display(),
        cycles,
        crate::format::human_vec(&sol.shot.mu)
    );
    Ok(())
}
