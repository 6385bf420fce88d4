//! `--limits respect` on a 7-joint arm against its direct-transcription
//! reference (CasADi + IPOPT, scripts/casadi_panda_limits.py writes
//! tests/fixtures/casadi_panda_limits.json): the Panda's pose circle of
//! data/panda-circle.toml, velocity cost, from a start where the free
//! optimum goes below joint 2's lower limit.

use super::{json, num, ok};
use crate::common::cyclik;
use serde_json::Value;

fn fixture() -> Value {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/casadi_panda_limits.json"
    ))
    .unwrap();
    serde_json::from_str(&text).unwrap()
}

fn solve(f: &Value, limits: &str) -> Value {
    let q0: Vec<String> = f["q0"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| format!("{:.17}", v.as_f64().unwrap()))
        .collect();
    let problem = super::data("panda-circle.toml");
    let out = cyclik(&[
        "solve",
        "--problem",
        &problem,
        "--cost",
        "velocity",
        "--q0",
        &q0.join(","),
        "--limits",
        limits,
        "--json",
    ]);
    ok(&out);
    json(&out)
}

/// The reference's own error (the difference of its last two Richardson
/// values) is below 1e-8 relative (7e-9 inside the limits, 4e-11 free) and
/// the integrator's tolerance is 1e-10, so the costs agree to 2e-8
/// relative (the issue asks 1e-6), the free one and the one inside; joint 2 rests on its lower limit over one arc whose ends lie
/// within two of the finest grid's intervals (1/1600) of the nodes where
/// the reference's bound carries a multiplier; the free motion leaves the
/// limits and the one inside stays inside to 1e-6 rad.
#[test]
fn respect_on_the_panda_agrees_with_the_collocation_reference() {
    let f = fixture();
    let bounded = &f["cases"]["bounded"];
    let free = &f["cases"]["unconstrained"];
    for case in [bounded, free] {
        let (c, u) = (num(case, "cost"), num(case, "uncertainty"));
        assert!(u < 1e-8 * c, "the reference's own error {u}");
    }
    let inside = solve(&f, "respect");
    let want = num(bounded, "cost");
    let cost = num(&inside, "cost");
    assert!((cost - want).abs() < 2e-8 * want, "{cost} vs {want}");
    let unconstrained = num(&inside, "unconstrained_cost");
    let want_free = num(free, "cost");
    assert!(
        (unconstrained - want_free).abs() < 2e-8 * want_free,
        "{unconstrained} vs {want_free}"
    );
    assert!(num(&inside, "max_limit_violation") < 1e-6, "{inside}");
    assert!(num(&inside, "h") < 1e-16, "{inside}");
    let active = inside["active_limits"].as_array().unwrap();
    let runs = bounded["runs"].as_array().unwrap();
    let last = &runs[runs.len() - 1];
    let touch = last["active"].as_array().unwrap();
    assert_eq!(active.len(), 1, "{inside}");
    assert_eq!(touch.len(), 1, "{last}");
    assert_eq!(active[0]["joint"], touch[0]["name"]);
    assert_eq!(active[0]["side"], touch[0]["side"]);
    let h = 2.0 / last["intervals"].as_f64().unwrap();
    let (enter, leave) = (num(&active[0], "enter"), num(&active[0], "leave"));
    assert!((enter - num(&touch[0], "first")).abs() < h, "{enter}");
    assert!((leave - num(&touch[0], "last")).abs() < h, "{leave}");
    let left = solve(&f, "ignore");
    let cost_free = num(&left, "cost");
    assert!(
        (cost_free - want_free).abs() < 2e-8 * want_free,
        "{cost_free} vs {want_free}"
    );
    assert!(num(&left, "max_limit_violation") > 1e-3, "{left}");
}
