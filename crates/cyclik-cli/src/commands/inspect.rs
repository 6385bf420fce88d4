//! `cyclik inspect`: the kinematics and dynamics of the arm at one state
//! ([`cyclik::ProblemSpec::inspect`]).

use crate::app::Failure;
use crate::args::InspectArgs;
use crate::json::line;

pub(super) fn run(a: InspectArgs) -> Result<(), Failure> {
    let spec = a.problem.spec()?;
    let robot = spec.robot()?;
    for w in robot.iter().flat_map(|r| r.warnings()) {
        eprintln!("cyclik: warning: {w}");
    }
    let i = spec.inspect_with(robot.as_ref(), &a.q, a.qd.as_deref())?;
    if a.json {
        crate::format::outln(&line(&i))?;
    } else {
        crate::format::outln(&serde_json::to_string_pretty(&i).unwrap_or_else(|e| e.to_string()))?;
    }
    Ok(())
}
