//! `cyclik drift`: the local pseudo-inverse method over K cycles.

use super::{Ran, build};
use crate::args::DriftArgs;
use crate::failure::Failure;
use crate::format::{human, one_line};
use crate::json::{DriftFailedJson, DriftJson, FailureJson};
use cyclik::Algorithms;
use serde::Serialize;
use std::fmt::Write;

/// The JSON of `drift`.
#[derive(Serialize)]
#[serde(untagged)]
pub(crate) enum DriftOut {
    /// the cycles ran
    Ran(DriftJson),
    /// the motion failed
    Failed(DriftFailedJson),
}

pub(crate) fn compute(a: &DriftArgs) -> Result<Ran<DriftOut>, Failure> {
    let (p, info) = build(&a.problem)?;
    let d = match p.drift(a.cycles) {
        Ok(d) => d,
        Err(e) if e.is_search_failure() => {
            return Ok(Ran {
                json: DriftOut::Failed(DriftFailedJson {
                    drift: vec![],
                    error: one_line(&e.to_string()),
                    failure: FailureJson::of(&e),
                }),
                human: format!("drift failed: {}\n", one_line(&e.to_string())),
                failed: Some(format!(
                    "resolved-rate control failed: {}",
                    one_line(&e.to_string())
                )),
            });
        }
        Err(e) => return Err(e.into()),
    };
    let mut o = String::new();
    // writing into a String cannot fail
    let _ = writeln!(
        o,
        "cyclik drift: resolved-rate control qd = J+ xd, |q(kT) - q0| after each cycle"
    );
    for (k, v) in d.iter().enumerate() {
        let _ = writeln!(o, "  cycle {:>4}  {} rad", k + 1, human(*v));
    }
    Ok(Ran {
        json: DriftOut::Ran(DriftJson {
            drift: d,
            cycles: a.cycles,
            q0: p.start().q0().to_vec(),
            start_source: info.source.name(),
            joint_names: info.joint_names.clone(),
            warnings: super::warnings(&info),
        }),
        human: o,
        failed: None,
    })
}
