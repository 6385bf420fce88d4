//! `cyclik extremals`: every periodic extremal in a μ range.

use super::mu_range;
use crate::app::Failure;
use crate::args::ExtremalsArgs;
use crate::format::human;
use crate::json::{ExtremalJson, ExtremalsJson, line};
use cyclik::{Error, ExtremalOptions, extremals};

pub(super) fn run(a: ExtremalsArgs) -> Result<(), Failure> {
    let spec = a.problem.spec()?;
    let p = spec.build()?;
    p.require_scalar("extremals")?;
    let (lo, hi) = mu_range(&p, a.mu_min, a.mu_max)?;
    if a.samples < 3 {
        return Err(Error::BadInput {
            what: "samples",
            message: format!("{} is too few, at least 3", a.samples),
        }
        .into());
    }
    let mut opts = ExtremalOptions::default().range(lo, hi).samples(a.samples);
    opts.h_tol = a.h_tol;
    let found = extremals(&p, opts)?;
    if a.json {
        let list = found
            .iter()
            .map(|e| ExtremalJson {
                mu: e.shot.mu.clone(),
                cost: e.shot.cost,
                winding: e.shot.winding,
                h: e.shot.h,
                global: e.global,
                qd0: e.shot.qd0.clone(),
                qd_mismatch: e.shot.qd_mismatch.clone(),
            })
            .collect();
        println!(
            "{}",
            line(&ExtremalsJson {
                extremals: list,
                mu_range: [lo, hi],
                samples: a.samples,
            })
        );
    } else {
        println!(
            "cyclik extremals: {} periodic extremals for mu in [{}, {}]",
            found.len(),
            human(lo),
            human(hi)
        );
        println!(
            "  {:>12}  {:>14}  {:>8}  {:>10}  global",
            "mu", "cost", "winding", "H"
        );
        for e in &found {
            let w = e.shot.winding.map_or("-".to_string(), |w| w.to_string());
            println!(
                "  {:>12}  {:>14}  {:>8}  {:>10}  {}",
                human(e.shot.mu[0]),
                human(e.shot.cost),
                w,
                human(e.shot.h),
                if e.global { "yes" } else { "" }
            );
        }
    }
    // none found is a search that failed: exit 1, the output still printed
    if found.is_empty() {
        return Err(Failure::Search(format!(
            "no periodic extremal found in [{}, {}] with {} samples: Nᵀe changes sign nowhere, or every refinement failed",
            human(lo),
            human(hi),
            a.samples
        )));
    }
    Ok(())
}
