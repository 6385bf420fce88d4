//! A chain with a mimic joint on it, from the command line: the PR2's arm
//! from r_shoulder_pan_link to its left finger tip (8 joints; the finger-tip
//! joint mimics the finger: 7 coordinates), a 5 cm circle with the
//! orientation held, both costs solved by Newton, against the shooting
//! reference of Pinocchio's mimic model (scripts/pinocchio_shoot.py
//! --mimic): the cost to 1e-8 relative, q̇(t0) to 1e-7, the closure to 1e-9.

use crate::common::{json, nums, root};
use crate::corpus::{agrees_with_reference, closure, join, reference};
use serde_json::Value;

fn args(r: &Value) -> Vec<String> {
    [
        "--robot",
        &root(r["urdf"].as_str().unwrap()),
        "--base",
        r["base"].as_str().unwrap(),
        "--tip",
        r["tip"].as_str().unwrap(),
        "--circle3",
        &join(&r["circle3"]),
        "--q0",
        &join(&r["q0"]),
        "--limits",
        "report",
        "--method",
        "newton",
        "--json",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

#[test]
fn a_mimic_chain_solves_as_pinocchio_s_mimic_model() {
    let r = reference("pr2_mimic");
    let a = args(&r);
    for cost in ["velocity", "kinetic"] {
        let mut run: Vec<&str> = vec!["solve", "--cost", cost];
        run.extend(a.iter().map(String::as_str));
        let v = json(&run);
        assert_eq!(v["converged"], Value::Bool(true), "{cost}");
        let e = closure(&v);
        assert!(e <= 1e-9, "{cost}: closure {e:e}");
        agrees_with_reference(&v, &r[cost]).unwrap_or_else(|m| panic!("{cost}: {m}"));
        // q̇(t0) and μ are the coordinates': 7 joints, redundancy 1
        assert_eq!((nums(&v["qd0"]).len(), nums(&v["mu"]).len()), (7, 1));
    }
    // inspect names the coordinates, not the mimic joint
    let mut run = vec!["inspect", "--json", "--q", "0.3,0.2,-1.2,0.3,-0.8,0.2,0.2"];
    run.extend(a[..6].iter().map(String::as_str));
    let v = json(&run);
    let joints: Vec<&str> = v["joints"]
        .as_array()
        .unwrap()
        .iter()
        .map(|j| j.as_str().unwrap())
        .collect();
    assert_eq!(
        joints,
        r["joints"]
            .as_array()
            .unwrap()
            .iter()
            .map(|j| j.as_str().unwrap())
            .collect::<Vec<_>>()
    );
    assert!(!joints.contains(&"r_gripper_l_finger_tip_joint"));
}
