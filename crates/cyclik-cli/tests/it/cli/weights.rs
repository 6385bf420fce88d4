//! `--weights`: the velocity cost ½q̇ᵀWq̇.

use super::{json, num, ok};
use crate::common::{cyclik, nums};
use serde_json::Value;

/// ∫ ½q̇ᵀWq̇ dt over the rows (t, q, q̇, …) of `--trajectory -` of n
/// joints: Simpson's rule on equal intervals (an even number).
fn weighted_cost(v: &Value, n: usize, w: &[f64]) -> f64 {
    let rows: Vec<Vec<f64>> = v["trajectory"]
        .as_array()
        .unwrap()
        .iter()
        .map(nums)
        .collect();
    let k = rows.len() - 1;
    assert!(k.is_multiple_of(2));
    let h = rows[1][0] - rows[0][0];
    let f = |r: &Vec<f64>| {
        (0..n)
            .map(|i| 0.5 * w[i] * r[1 + n + i] * r[1 + n + i])
            .sum::<f64>()
    };
    let inner: f64 = (1..k)
        .map(|i| if i % 2 == 1 { 4.0 } else { 2.0 } * f(&rows[i]))
        .sum();
    h / 3.0 * (f(&rows[0]) + inner + f(&rows[k]))
}

/// `--weights` (the velocity cost ½q̇ᵀWq̇): a common factor scales the cost
/// and leaves the motion; unequal weights give another closed motion, the
/// least under W of the two optima, and the reported cost is the integral
/// of ½q̇ᵀWq̇ along the returned motion.
#[test]
fn weights_change_the_cost_the_motion_minimises() {
    let run = |args: &[&str]| {
        let out = cyclik(args);
        ok(&out);
        json(&out)
    };
    let plain = run(&["solve", "--method", "newton", "--json"]);
    let four = run(&[
        "solve",
        "--method",
        "newton",
        "--weights",
        "4,4,4",
        "--json",
    ]);
    let (m1, m4) = (nums(&plain["mu"])[0], nums(&four["mu"])[0]);
    assert!(
        (m1 - m4).abs() < 1e-7,
        "mu {m1} unweighted, {m4} with W = 4I"
    );
    let (c1, c4) = (num(&plain, "cost"), num(&four, "cost"));
    assert!((c4 - 4.0 * c1).abs() < 1e-7 * c4, "cost {c4} = 4 × {c1}");
    // unequal weights: each global extremal, and its path under both costs
    let w = [1.0, 4.0, 0.25];
    let global = |extra: &[&str]| -> f64 {
        let mut args = vec!["extremals", "--json"];
        args.extend(extra);
        let v = run(&args);
        let e = v["extremals"]
            .as_array()
            .unwrap()
            .iter()
            .find(|e| e["global"] == true)
            .cloned();
        nums(&e.unwrap()["mu"])[0]
    };
    let (mu_i, mu_w) = (global(&[]), global(&["--weights", "1,4,0.25"]));
    assert!(
        (mu_i - mu_w).abs() > 1e-3,
        "the weights move the optimum: {mu_i}, {mu_w}"
    );
    let path = |mu: f64, extra: &[&str]| {
        let mu = mu.to_string();
        let mut args = vec![
            "solve",
            "--method",
            "newton",
            "--mu0",
            &mu,
            "--trajectory",
            "-",
            "--rate",
            "2000",
            "--json",
        ];
        args.extend(extra);
        run(&args)
    };
    let (pi, pw) = (path(mu_i, &[]), path(mu_w, &["--weights", "1,4,0.25"]));
    let one = [1.0; 3];
    let (ri_i, ri_w) = (weighted_cost(&pi, 3, &one), weighted_cost(&pw, 3, &one));
    let (rw_i, rw_w) = (weighted_cost(&pi, 3, &w), weighted_cost(&pw, 3, &w));
    // the reported costs are the integrals along the returned motions
    assert!(
        (rw_w - num(&pw, "cost")).abs() < 1e-8 * rw_w,
        "{rw_w} vs {}",
        num(&pw, "cost")
    );
    assert!((ri_i - num(&pi, "cost")).abs() < 1e-8 * ri_i);
    // each optimum is the least under its own cost
    assert!(
        rw_w < rw_i && ri_i < ri_w,
        "W: {rw_w} < {rw_i}; I: {ri_i} < {ri_w}"
    );
    // weights that are not one per joint, positive and finite are refused
    for bad in ["1,2", "1,0,1", "1,-1,1", "1,inf,1"] {
        let out = cyclik(&["solve", "--weights", bad]);
        assert_eq!(out.status.code(), Some(2), "--weights {bad}");
        assert!(String::from_utf8_lossy(&out.stderr).contains("weights"));
    }
    let out = cyclik(&["solve", "--weights", "1,2,3", "--cost", "kinetic"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("drop weights"));
}
