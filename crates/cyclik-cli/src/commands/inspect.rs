//! `cyclik inspect`: the kinematics and dynamics of the arm at one state
//! ([`cyclik::ProblemSpec::inspect`]).

use crate::args::InspectArgs;
use crate::failure::Failure;
use crate::format::{human, human_vec};
use crate::json::line;
use cyclik::{Error, Inspection, ProblemSpec};
use std::fmt::Write;

pub(super) fn run(a: InspectArgs) -> Result<(), Failure> {
    // the flags alone: a problem file's task and start are the problem's,
    // whose arm inspect shows
    refuse_problem_options(&a.problem.flags)?;
    let spec = a.problem.spec()?;
    let robot = spec.robot()?;
    for w in robot.iter().flat_map(|r| r.warnings()) {
        eprintln!("cyclik: warning: {w}");
    }
    if a.q.is_empty() {
        let names = match &robot {
            Some(r) => r.joint_names().to_vec(),
            // a planar arm: `links`, else the paper's three
            None => (1..=spec.links.as_ref().map_or(3, Vec::len))
                .map(|k| format!("q{k}"))
                .collect(),
        };
        return Err(Error::BadInput {
            what: "q",
            message: format!(
                "is missing: inspect shows the arm at one posture; give it as --q Q1,...,Q{} ({})",
                names.len(),
                names.join(", ")
            ),
        }
        .into());
    }
    let i = spec.inspect_with(robot.as_ref(), &a.q, a.qd.as_deref())?;
    let qd = a.qd.clone().unwrap_or_else(|| vec![0.0; a.q.len()]);
    if a.json {
        crate::format::outln(&line(&i))?;
    } else {
        crate::format::outln(text(&i, &a.q, &qd).trim_end())?;
    }
    Ok(())
}

/// The keys of the one problem description that describe the arm: all
/// inspect takes besides the state.
const ARM_KEYS: [&str; 10] = [
    "robot",
    "base",
    "tip",
    "tcp",
    "task_space",
    "tool_axis",
    "links",
    "masses",
    "lower",
    "upper",
];

/// Of [`ARM_KEYS`], a planar arm's: a robot's come from its URDF.
const PLANAR_KEYS: [&str; 4] = ["links", "masses", "lower", "upper"];

/// inspect describes the arm at one state: every other key of the problem
/// description given as a flag (its task, start, cost, limits handling, and
/// any key added later) is refused rather than taken and ignored, as are a
/// planar arm's keys beside a robot (a problem file may hold them: inspect
/// shows that problem's arm).
fn refuse_problem_options(flags: &ProblemSpec) -> Result<(), Error> {
    // the flags given: the description's keys that are set (not null, not
    // a false switch)
    let value = serde_json::to_value(flags).unwrap_or_default();
    let given: Vec<&str> = value
        .as_object()
        .into_iter()
        .flatten()
        .filter(|(_, v)| !(v.is_null() || *v == false))
        .map(|(k, _)| k.as_str())
        .collect();
    let flag = |key: &str| format!("--{}", key.replace('_', "-"));
    if flags.robot.is_some()
        && let Some(key) = given.iter().find(|k| PLANAR_KEYS.contains(k))
    {
        let f = flag(key);
        return Err(Error::BadInput {
            what: "inspect",
            message: format!(
                "{f} is a planar arm's: a robot's links, masses and limits come from its URDF; drop {f}, or drop --robot to inspect a planar arm"
            ),
        });
    }
    match given.iter().find(|k| !ARM_KEYS.contains(k)) {
        Some(key) => Err(Error::BadInput {
            what: "inspect",
            message: format!(
                "takes the arm and one state, not a problem: {} is an option of the task, start, cost or limits, which inspect does not use; drop it (inspect takes --problem, --robot, --base, --tip, --tcp, --task-space, --tool-axis, --links, --masses, --lower/--upper, --q and --qd)",
                flag(key)
            ),
        }),
        None => Ok(()),
    }
}

/// The human output: the chain, one row per joint (its state, limits,
/// gravity and Coriolis torques), the tip, then J, J̇q̇ and M by rows.
fn text(i: &Inspection, q: &[f64], qd: &[f64]) -> String {
    let mut o = String::new();
    let n = i.joints.len();
    let chain = match (&i.base, &i.tip) {
        (Some(b), Some(t)) => format!("{b} -> {t}, {n} joints"),
        _ => format!("planar arm, {n} joints"),
    };
    let _ = writeln!(o, "cyclik inspect: {chain}");
    let w = i.joints.iter().map(String::len).max().unwrap_or(5).max(5);
    let _ = writeln!(
        o,
        "  {:<w$}  {:>12}  {:>12}  {:>27}  {:>13}  {:>13}",
        "joint", "q", "qd", "limits", "gravity g(q)", "C(q, qd) qd"
    );
    for j in 0..n {
        let limits = match i.limits[j] {
            Some([a, b]) => human_vec(&[a, b]),
            None => "none".to_string(),
        };
        let _ = writeln!(
            o,
            "  {:<w$}  {:>12}  {:>12}  {:>27}  {:>13}  {:>13}",
            i.joints[j],
            human(q[j]),
            human(qd[j]),
            limits,
            human(i.gravity[j]),
            human(i.coriolis[j])
        );
    }
    let _ = writeln!(o, "  {:<16}{}", "tip position", human_vec(&i.position));
    if let Some(r) = &i.rotation {
        let rows: Vec<String> = r.iter().map(|row| human_vec(row)).collect();
        let _ = writeln!(
            o,
            "  {:<16}{}  (tip to base, by rows)",
            "tip rotation",
            rows.join(" ")
        );
    }
    let _ = writeln!(o, "  {:<16}{}", "manipulability", human(i.manipulability));
    let _ = writeln!(o, "  {:<16}{}", "kinetic energy", human(i.kinetic_energy));
    let rows = |name: &str, m: &[Vec<f64>], o: &mut String| {
        for (k, row) in m.iter().enumerate() {
            let label = if k == 0 { name } else { "" };
            let _ = writeln!(o, "  {label:<16}{}", human_vec(row));
        }
    };
    let m = i.jacobian.len();
    rows(&format!("J ({m}x{n})"), &i.jacobian, &mut o);
    let _ = writeln!(o, "  {:<16}{}", "Jdot qd", human_vec(&i.jdot_qd));
    rows(&format!("M(q) ({n}x{n})"), &i.mass_matrix, &mut o);
    o
}
