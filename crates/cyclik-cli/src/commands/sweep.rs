//! `cyclik sweep`: H(μ) and r(μ) over a range, as CSV.

use super::mu_range;
use crate::app::Failure;
use crate::args::SweepArgs;
use crate::format::sweep_csv;
use cyclik::{Error, linspace, sweep, write_atomic};

pub(super) fn run(a: SweepArgs) -> Result<(), Failure> {
    let spec = a.problem.spec()?;
    let p = spec.build()?;
    p.require_scalar("a sweep")?;
    let (lo, hi) = mu_range(&p, a.mu_min, a.mu_max)?;
    if a.samples < 2 {
        return Err(Error::BadInput {
            what: "samples",
            message: format!("{} is too few, at least 2", a.samples),
        }
        .into());
    }
    let samples = sweep(&p, &linspace(lo, hi, a.samples))?;
    let text = sweep_csv(&samples);
    match &a.out {
        Some(path) => write_atomic(path, text.as_bytes())?,
        None => print!("{text}"),
    }
    let failed = samples.iter().filter(|s| s.result.is_err()).count();
    if failed == samples.len() {
        return Err(Failure::Search(format!(
            "every one of the {failed} shots of the sweep failed (see the status column)"
        )));
    }
    Ok(())
}
