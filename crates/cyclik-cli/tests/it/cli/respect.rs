//! `--limits respect|report|ignore` against the direct-collocation
//! reference (CasADi + IPOPT, scripts/casadi_limits.py writes
//! tests/fixtures/casadi_limits.json): the paper's Task 1 with joint 2 at
//! most −0.45 rad.

use super::{json, num, ok};
use crate::common::{cyclik, refused};
use serde_json::Value;

fn fixture() -> Value {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/casadi_limits.json"
    ))
    .unwrap();
    serde_json::from_str(&text).unwrap()
}

const BOUNDED: [&str; 3] = ["--lower=-3,-3,-3", "--upper=3,-0.45,3", "--json"];

/// The constrained optimum's cost agrees with the collocation's (its
/// Richardson value; the collocation's own error is about 1e-8 relative,
/// the integrator's 1e-10) to 1e-6 relative, and so does the free cost;
/// the active set is joint 2 on its upper limit, entered and left where
/// the collocation's nodes touch it (within two of its intervals, 1/400);
/// the motion stays inside to 1e-6 rad.
#[test]
fn respect_agrees_with_the_collocation_reference() {
    let f = fixture();
    let out = cyclik(&[&["solve"][..], &BOUNDED[..]].concat());
    ok(&out);
    let v = json(&out);
    let want = f["cases"]["bounded"]["richardson_cost"].as_f64().unwrap();
    let cost = num(&v, "cost");
    assert!((cost - want).abs() < 1e-6 * want, "{cost} vs {want}");
    let free = f["cases"]["unconstrained"]["richardson_cost"]
        .as_f64()
        .unwrap();
    let unconstrained = num(&v, "unconstrained_cost");
    assert!(
        (unconstrained - free).abs() < 1e-6 * free,
        "{unconstrained} vs {free}"
    );
    assert_eq!(v["limits"], "respect");
    let active = v["active_limits"].as_array().unwrap();
    assert_eq!(active.len(), 1, "{v}");
    assert_eq!(active[0]["joint"], "q2");
    assert_eq!(active[0]["side"], "upper");
    let runs = f["cases"]["bounded"]["runs"].as_array().unwrap();
    let touch = &runs[runs.len() - 1]["active"];
    let h = 2.0 / 400.0;
    let (enter, leave) = (num(&active[0], "enter"), num(&active[0], "leave"));
    assert!(
        (enter - touch["first"].as_f64().unwrap()).abs() < h,
        "{enter}"
    );
    assert!(
        (leave - touch["last"].as_f64().unwrap()).abs() < h,
        "{leave}"
    );
    assert!(num(&active[0], "t") <= enter);
    assert!(num(&v, "max_limit_violation") < 1e-6);
    assert!(num(&v, "h") < 1e-16, "{v}");
}

/// Limits the free extremal stays inside change nothing, to the bit; the
/// text of a respected motion names its arc and the free cost.
#[test]
fn inside_unchanged_and_the_text_names_the_arc() {
    let free = json_of(&["solve", "--json"]);
    let wide = json_of(&["solve", "--json", "--lower=-3,-3,-3", "--upper=3,3,3"]);
    assert_eq!(free["mu"], wide["mu"]);
    assert_eq!(free["cost"], wide["cost"]);
    assert_eq!(wide["unconstrained_cost"], Value::Null);
    assert_eq!(wide["limits"], "respect");
    assert_eq!(free["limits"], Value::Null);
    let out = cyclik(&["solve", "--lower=-3,-3,-3", "--upper=3,-0.45,3"]);
    ok(&out);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("on its upper limit over"), "{text}");
    assert!(text.contains("free cost"), "{text}");
}

/// Where no closed motion inside comes from the extremal solve found (the
/// winding one from μ0 = 4.9, whose joint 2 turns past the bound), solve
/// tries the other extremals of the default range and returns the least
/// inside: here the one continued from the winding-0 extremal, the same
/// motion as solve from μ0 = 0 (cost and μ to the continuation's accuracy),
/// and says which; with no extremal inside it exits 1 saying how many it
/// tried.
#[test]
fn solve_tries_the_other_extremals_when_its_own_has_none_inside() {
    let near = json_of(&[&["solve"][..], &BOUNDED[..]].concat());
    let v = json_of(&[&["solve", "--mu0", "4.9"][..], &BOUNDED[..]].concat());
    let o = &v["respect_other_extremal"];
    let first = |v: &Value, k: &str| v[k][0].as_f64().unwrap();
    assert!(first(o, "first_mu") > 4.0, "{o}");
    assert!(first(o, "extremal_mu").abs() < 1.0, "{o}");
    assert_eq!(o["tried"], 4, "{o}");
    let (c, c0) = (num(&v, "cost"), num(&near, "cost"));
    assert!((c - c0).abs() <= 1e-9 * c0, "{c} against {c0}");
    assert!((first(&v, "mu") - first(&near, "mu")).abs() < 1e-6);
    // the price of the limits against the extremal the motion came from
    let taken = o["free_cost"].as_f64().unwrap();
    assert_eq!(num(&v, "unconstrained_cost"), taken);
    assert!(taken < c && c < 1.1 * taken, "{taken} against {c}");
    // every constrained search's shots: more than the near solve's
    assert!(num(&v, "shots") > num(&near, "shots"), "{v}");
    assert!(num(&v, "max_limit_violation") < 1e-6);
    assert_eq!(near["respect_other_extremal"], Value::Null);
    let out = cyclik(&[
        "solve",
        "--mu0",
        "4.9",
        "--lower=-3,-3,-3",
        "--upper=3,-0.45,3",
    ]);
    ok(&out);
    assert!(String::from_utf8_lossy(&out.stdout).contains("other extremal"));
    // joint 3 held within 0.05 rad of its start: no extremal fits inside
    let out = cyclik(&["solve", "--lower=-3,-3,-1.36", "--upper=3,3,-1.26"]);
    assert_eq!(out.status.code(), Some(1), "{out:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("nor from any of the other"), "{err}");
}

fn json_of(args: &[&str]) -> Value {
    let out = cyclik(args);
    ok(&out);
    json(&out)
}

/// report returns the free motion with one warning line; ignore says
/// nothing; periodic under respect moves the start along the self-motion
/// loop to the least-cost periodic motion inside, and says so.
#[test]
fn report_warns_ignore_is_silent_and_periodic_moves_inside() {
    let free = json_of(&["solve", "--json"]);
    let out = cyclik(&[&["solve", "--limits", "report"][..], &BOUNDED[..]].concat());
    ok(&out);
    let v = json(&out);
    assert_eq!(v["cost"], free["cost"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        err.lines().filter(|l| l.contains("warning")).count(),
        1,
        "{err}"
    );
    assert!(
        err.contains("leaves the joints' limits by up to 0.12"),
        "{err}"
    );
    let out = cyclik(&[&["solve", "--limits", "ignore"][..], &BOUNDED[..]].concat());
    ok(&out);
    assert!(out.stderr.is_empty());
    assert_eq!(json(&out)["active_limits"].as_array().unwrap().len(), 0);
    let periodic = json_of(&["periodic", "--json"]);
    let v = json_of(&[
        "periodic",
        "--lower=-3,-3,-3",
        "--upper=3,-0.45,3",
        "--json",
    ]);
    assert_eq!(v["limits"], "respect");
    assert_eq!(v["unconstrained_cost"], periodic["cost"]);
    assert!(num(&v, "cost") > num(&periodic, "cost"));
    assert!(
        num(&v, "max_limit_violation") <= 1e-9,
        "{}",
        v["max_limit_violation"]
    );
    assert!(
        num(&v, "qd_mismatch_norm") < 1e-6,
        "{}",
        v["qd_mismatch_norm"]
    );
    assert_eq!(v["respect_search"]["at_edge"], false);
    assert_eq!(v["active_limits"][0]["joint"], "q2");
    assert_eq!(v["kind"], "minimum");
    // q2 ≤ −0.45 cuts Task 1's loop into separate routes: the one taken
    // is the least, and the result lies below its least start
    let routes = v["respect_search"]["routes"].as_array().unwrap();
    assert!(routes.len() >= 2, "{routes:?}");
    let taken = &routes[v["respect_search"]["route"].as_u64().unwrap() as usize];
    for r in routes {
        assert!(num(taken, "least_cost") <= num(r, "least_cost"));
    }
    assert!(num(&v, "cost") <= num(taken, "least_cost") * (1.0 + 1e-9));
    let out = cyclik(&["periodic", "--lower=-3,-3,-3", "--upper=3,-0.45,3"]);
    ok(&out);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("on the limits      joint 2 (q2) on its upper limit"),
        "{text}"
    );
    assert!(text.contains("minimum inside the limits"), "{text}");
}

/// The Panda's kinetic fully periodic optimum on data/panda-circle.toml
/// leaves joint 2's lower limit by 0.24 rad; respect moves the start along
/// the self-motion loop to a motion inside (20 000 samples, to 1e-6 rad)
/// that rests joint 2 on its limit, its velocity continuous at the cycle
/// boundary (to 1e-8 rad/s), costlier than the free one, and what solve finds from its
/// start (the fixed-start optimum inside) to 1e-8 relative.
#[test]
fn periodic_respect_on_the_panda() {
    let problem = super::data("panda-circle.toml");
    let v = json_of(&[
        "periodic",
        "--problem",
        &problem,
        "--cost",
        "kinetic",
        "--json",
        "--trajectory",
        "-",
        "--rate",
        "20000",
    ]);
    let active = v["active_limits"].as_array().unwrap();
    assert_eq!(active.len(), 1, "{}", v["active_limits"]);
    assert_eq!(active[0]["joint"], "panda_joint2");
    assert_eq!(active[0]["side"], "lower");
    let cost = num(&v, "cost");
    assert!(cost > num(&v, "unconstrained_cost"));
    assert!(
        num(&v, "qd_mismatch_norm") < 1e-6,
        "{}",
        v["qd_mismatch_norm"]
    );
    assert!(num(&v, "max_limit_violation") < 1e-9);
    let lower = -1.7628;
    let worst = v["trajectory"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| lower - r[2].as_f64().unwrap())
        .fold(f64::MIN, f64::max);
    assert!(worst < 1e-6, "{worst}");
    let q0: Vec<String> = v["q0"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| format!("{:e}", x.as_f64().unwrap()))
        .collect();
    let s = json_of(&[
        "solve",
        "--problem",
        &problem,
        "--cost",
        "kinetic",
        "--q0",
        &q0.join(","),
        "--json",
    ]);
    let fixed = num(&s, "cost");
    assert!((fixed - cost).abs() < 1e-8 * cost, "{fixed} vs {cost}");
    // the routes: ordered and apart along the loop, their starts those
    // inside; the one taken the least, its least start no cheaper than the
    // refined result (to the integrator's tolerance)
    let search = &v["respect_search"];
    let routes = search["routes"].as_array().unwrap();
    assert!(!routes.is_empty());
    let starts: u64 = routes.iter().map(|r| r["starts"].as_u64().unwrap()).sum();
    assert_eq!(starts, search["inside"].as_u64().unwrap());
    for w in routes.windows(2) {
        assert!(num(&w[0], "to") < num(&w[1], "from"), "{w:?}");
    }
    let taken = &routes[search["route"].as_u64().unwrap() as usize];
    let least = routes
        .iter()
        .map(|r| num(r, "least_cost"))
        .fold(f64::INFINITY, f64::min);
    assert_eq!(num(taken, "least_cost"), least);
    assert!(cost <= least * (1.0 + 1e-9), "{cost} vs {least}");
}

/// Limits no closed motion fits: exit 1, one line saying how far the
/// search came.
#[test]
fn no_motion_inside_says_what_was_reached() {
    let out = cyclik(&[
        "solve",
        "--lower=-3,-0.9,-3",
        "--upper=3,-0.8,3",
        "--limit-margin",
        "0.04",
    ]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(
        err.contains("no closed motion inside the joint limits"),
        "{err}"
    );
    assert!(
        err.contains("joint 2 (q2)") && err.contains("limits report"),
        "{err}"
    );
}

/// Bad limits are one line each, naming the input and the way out.
#[test]
fn bad_limits_are_one_line() {
    refused(&["solve", "--lower=-3,-3,-3"], &["lower/upper", "both"]);
    refused(&["solve", "--lower=-3,-3", "--upper=3,3"], &["3 of each"]);
    refused(
        &["solve", "--lower=0,0,0", "--upper=3,-1,3"],
        &["joint 2", "lower < upper"],
    );
    refused(
        &[
            "solve",
            "--lower=-3,-3,-3",
            "--upper=3,3,3",
            "--limit-margin=-1",
        ],
        &["limit_margin", "at least 0"],
    );
    refused(
        &[
            "solve",
            "--lower=-3,-0.9,-3",
            "--upper=3,-0.84,3",
            "--limit-margin",
            "0.01",
        ],
        &["q0", "joint 2", "limit_margin"],
    );
    refused(
        &[
            "solve",
            "--lower=-3,-0.9,-3",
            "--upper=3,-0.84,3",
            "--limit-margin",
            "0.05",
        ],
        &["limit_margin", "no room"],
    );
    refused(
        &[
            "solve",
            "--robot",
            &super::data("robots/panda.urdf"),
            "--tip",
            "panda_hand_tcp",
            "--lower=0",
        ],
        &["lower/upper", "planar arms"],
    );
}

/// A 7-joint arm of the corpus (Romeo's left arm, pose circle, kinetic
/// cost): the free optimum leaves LWristYaw's upper limit by 0.14 rad;
/// respect rests the joint on it over one arc, closes the motion to the
/// integrator's tolerance, stays inside at every one of 20 000 samples
/// (to 1e-9 rad) and costs more than the free motion.
#[test]
fn respect_on_a_seven_joint_arm() {
    let args: Vec<String> = [
        "solve",
        "--robot",
        &super::data("robots/corpus/romeo.urdf"),
        "--base",
        "torso",
        "--tip",
        "l_gripper",
        "--task-space",
        "pose",
        "--circle3",
        "-0.027844214461641995,0.042281623106804174,-0.3538252931256463,0.05",
        "--q0",
        "1.414,-0.043,0.191,-1.216,-2.126,0.09,-0.195",
        "--cost",
        "kinetic",
        "--json",
        "--trajectory",
        "-",
        "--rate",
        "20000",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let argv: Vec<&str> = args.iter().map(String::as_str).collect();
    let out = cyclik(&argv);
    ok(&out);
    let v = json(&out);
    let active = v["active_limits"].as_array().unwrap();
    assert_eq!(active.len(), 1, "{}", v["active_limits"]);
    assert_eq!(active[0]["joint"], "LWristYaw");
    assert_eq!(active[0]["side"], "upper");
    assert!(num(&v, "cost") > num(&v, "unconstrained_cost"));
    assert!(num(&v, "h") < 1e-18, "{}", v["h"]);
    assert!(num(&v, "max_limit_violation") < 1e-9);
    // the URDF's upper limit of LWristYaw; its column follows t
    let upper = 0.436332;
    let names = v["joint_names"].as_array().unwrap();
    let j = 1 + names.iter().position(|n| n == "LWristYaw").unwrap();
    let worst = v["trajectory"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r[j].as_f64().unwrap() - upper)
        .fold(f64::MIN, f64::max);
    assert!(worst < 1e-6, "{worst}");
}

/// extremals under respect: the extremal of winding 0 becomes the
/// constrained optimum solve finds (the collocation's cost to 1e-6) and is
/// the global one; the winding ones turn joint 2 through a whole turn, so no
/// motion inside exists from them: returned free with their violation, a
/// warning each.
#[test]
fn extremals_under_respect() {
    let out = cyclik(&[&["extremals"][..], &BOUNDED[..]].concat());
    ok(&out);
    let v = json(&out);
    let want = fixture()["cases"]["bounded"]["richardson_cost"]
        .as_f64()
        .unwrap();
    let list = v["extremals"].as_array().unwrap();
    let inside: Vec<&Value> = list.iter().filter(|e| e["respect"] == "inside").collect();
    assert_eq!(inside.len(), 1, "{v}");
    let e = inside[0];
    assert!((num(e, "cost") - want).abs() < 1e-6 * want, "{}", e["cost"]);
    assert_eq!(e["global"], true);
    assert_eq!(e["limits"], "respect");
    assert!(num(e, "unconstrained_cost") < num(e, "cost"));
    assert_eq!(e["active_limits"][0]["joint"], "q2");
    assert!(num(e, "max_limit_violation") <= 1e-9);
    let free: Vec<&Value> = list
        .iter()
        .filter(|e| e["respect"] == "not_found")
        .collect();
    assert_eq!(free.len(), list.len() - 1, "{v}");
    for e in &free {
        assert!(num(e, "max_limit_violation") > 0.1, "{e}");
        assert_eq!(e["global"], false);
    }
    assert_eq!(v["warnings"].as_array().unwrap().len(), free.len());
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), free.len(), "{err}");
}

/// Above redundancy 1 (a 4-link planar arm, r = 2) the start moves on the
/// self-motion set near the free optimum's to where g = 0: the motion stays
/// inside q2 ≤ −0.05 (the free one reaches −0.0068), rests q2 on it, closes
/// its velocity (to 1e-8 rad/s) and is a minimum: solve from starts beside
/// it (joints 1 and 4 moved by 1.5 and 3 mrad, projected onto the path's
/// start) costs no less, and from the start itself the same to 1e-8
/// relative.
#[test]
fn periodic_respect_above_redundancy_one() {
    let arm = [
        "--links",
        "2,2,2,2",
        "--lower=-3,-3,-3,-3",
        "--upper=3,-0.05,3,3",
    ];
    let v = json_of(&[&["periodic", "--json"][..], &arm[..]].concat());
    assert_eq!(v["limits"], "respect");
    assert_eq!(v["kind"], "minimum");
    assert_eq!(v["respect_search"]["route"], Value::Null);
    let cost = num(&v, "cost");
    assert!(cost > num(&v, "unconstrained_cost"));
    assert!(
        num(&v, "qd_mismatch_norm") < 1e-8,
        "{}",
        v["qd_mismatch_norm"]
    );
    assert!(num(&v, "max_limit_violation") <= 1e-9);
    assert_eq!(v["active_limits"][0]["joint"], "q2");
    assert_eq!(v["active_limits"][0]["side"], "upper");
    let q0: Vec<f64> = v["q0"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let solve_from = |q: &[f64]| {
        let q: Vec<String> = q.iter().map(|x| format!("{x:e}")).collect();
        let s = json_of(&[&["solve", "--json", "--q0", &q.join(",")][..], &arm[..]].concat());
        num(&s, "cost")
    };
    let fixed = solve_from(&q0);
    assert!((fixed - cost).abs() < 1e-8 * cost, "{fixed} vs {cost}");
    // a tip moved at most 8 mm off the path start is projected back onto it
    for (j, d) in [(0, 0.0015), (0, -0.0015), (3, 0.003), (3, -0.003)] {
        let mut q = q0.clone();
        q[j] += d;
        let beside = solve_from(&q);
        assert!(beside >= cost - 1e-9, "joint {j} {d}: {beside} < {cost}");
    }
}
