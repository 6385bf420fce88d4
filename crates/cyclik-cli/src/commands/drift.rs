//! `cyclik drift`: the local pseudo-inverse method over K cycles.

use crate::app::Failure;
use crate::args::DriftArgs;
use crate::format::{human, one_line};
use crate::json::{DriftFailedJson, DriftJson, FailureJson, line};

pub(super) fn run(a: DriftArgs) -> Result<(), Failure> {
    let spec = a.problem.spec()?;
    let p = spec.build()?;
    let d = match cyclik::drift(&p, a.cycles) {
        Ok(d) => d,
        Err(e) if e.is_search_failure() => {
            if a.json {
                println!(
                    "{}",
                    line(&DriftFailedJson {
                        drift: vec![],
                        error: one_line(&e.to_string()),
                        failure: FailureJson::of(&e),
                    })
                );
            } else {
                println!("drift failed: {}", one_line(&e.to_string()));
            }
            return Err(Failure::Search(format!(
                "resolved-rate control failed: {}",
                one_line(&e.to_string())
            )));
        }
        Err(e) => return Err(e.into()),
    };
    if a.json {
        println!(
            "{}",
            line(&DriftJson {
                drift: d,
                cycles: a.cycles,
                q0: p.start().q0().to_vec(),
            })
        );
    } else {
        println!("cyclik drift: resolved-rate control qd = J+ xd, |q(kT) - q0| after each cycle");
        for (k, v) in d.iter().enumerate() {
            println!("  cycle {:>4}  {} rad", k + 1, human(*v));
        }
    }
    Ok(())
}
