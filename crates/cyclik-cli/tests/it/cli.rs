//! The `cyclik` binary run as a user runs it: JSON parsed, exit codes checked.

// the controller output, the weighted cost and the tasks of real cells: tests/it/cli/*.rs
pub mod cell_inputs;
pub mod cell_tasks;
pub mod controller;
pub mod limits;
pub mod respect;
pub mod respect_panda;
pub mod timing;
pub mod weights;

use crate::common::{cyclik, nums};
use serde_json::Value;
use std::path::PathBuf;
use std::process::Output;

fn data(name: &str) -> String {
    let p: PathBuf = [env!("CARGO_MANIFEST_DIR"), "..", "..", "data", name]
        .iter()
        .collect();
    p.to_string_lossy().into_owned()
}

fn json(out: &Output) -> Value {
    serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|e| panic!("not JSON ({e}): {}", String::from_utf8_lossy(&out.stdout)))
}

/// Exit 0, or the test fails showing stderr.
fn ok(out: &Output) {
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

fn num(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} missing in {v}"))
}

#[test]
fn solve_default_problem_is_solution_a() {
    let out = cyclik(&["solve", "--json"]);
    ok(&out);
    let v = json(&out);
    assert_eq!(v["converged"], Value::Bool(true));
    assert!((v["mu"][0].as_f64().unwrap() - -0.03451039).abs() < 1e-6);
    assert!((num(&v, "cost") - 2.6339636).abs() < 1e-6);
    // the paper's 8 iterations, then Newton closes the motion to 10·tol
    assert!(num(&v, "h") <= 50.0 * 1e-20, "{v}");
    assert_eq!(v["gradient_iterations"].as_u64(), Some(8));
    assert_eq!(v["closed_by"], "newton");
    assert!(v["iterations"].as_u64().unwrap() >= 9);
    assert!(v["shots"].as_u64().unwrap() >= 10);
    assert_eq!(v["winding"].as_i64(), Some(0));
    let q0: Vec<f64> = v["q0"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let want = [0.78539528, -0.84882415, -1.31432019];
    for i in 0..3 {
        assert!((q0[i] - want[i]).abs() < 1e-7);
    }
    assert_eq!(v["qd0"].as_array().unwrap().len(), 3);
    let mism: f64 = v["qd_mismatch"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap().powi(2))
        .sum::<f64>()
        .sqrt();
    assert!((mism - 0.109503).abs() < 1e-5);
}

#[test]
fn solve_problem_files() {
    let out = cyclik(&[
        "solve",
        "--problem",
        &data("paper-task1-posture-c.toml"),
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(0));
    assert!((json(&out)["mu"][0].as_f64().unwrap() - -0.0043524).abs() < 1e-6);
    let out = cyclik(&[
        "solve",
        "--problem",
        &data("paper-task1-kinetic.toml"),
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(0));
    let v = json(&out);
    assert!((v["mu"][0].as_f64().unwrap() - 0.0096894).abs() < 1e-6);
    assert!((num(&v, "cost") - 35.30476).abs() < 1e-5);
    // flags override the file
    let out = cyclik(&[
        "solve",
        "--problem",
        &data("paper-task1.toml"),
        "--mu0",
        "5",
        "--json",
    ]);
    assert!((json(&out)["mu"][0].as_f64().unwrap() - 4.8827088).abs() < 1e-5);
}

#[test]
fn solve_without_json_prints_a_table() {
    let out = cyclik(&["solve"]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("-0.034510"), "{text}");
    assert!(text.contains("converged         true"));
}

#[test]
fn off_path_start_posture_is_exit_2_with_one_line() {
    let out = cyclik(&["solve", "--q0", "0.9,-0.8488,-1.3143"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains("from the path start (5, 0)"), "{err}");
    assert!(err.contains("the tip at (4.9672817, 0.57185722)"), "{err}");
}

#[test]
fn mismatched_lengths_are_exit_2() {
    for args in [
        &["solve", "--q0", "0.1,0.2"][..],
        &["solve", "--mu0", "0,1"][..],
        &["solve", "--cost", "kinetic", "--masses", "1,1"][..],
        &["solve", "--circle", "6,0"][..],
    ] {
        let out = cyclik(args);
        assert_eq!(
            out.status.code(),
            Some(2),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert_eq!(
            String::from_utf8_lossy(&out.stderr).trim().lines().count(),
            1,
            "{args:?}"
        );
    }
}

#[test]
fn sweep_writes_csv() {
    let dir = std::env::temp_dir().join(format!("cyclik-test-sweep-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("s.csv");
    let out = cyclik(&["sweep", "--samples", "21", "--out", file.to_str().unwrap()]);
    ok(&out);
    let text = std::fs::read_to_string(&file).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("mu,h,cost"));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 21);
    // the default range is [−w, w], w = 15.2385 at posture A
    assert!((rows[0][0] + 15.2385).abs() < 1e-3 && (rows[20][0] - 15.2385).abs() < 1e-3);
    assert!(rows.iter().all(|r| r[1] >= 0.0 && r[2] > 0.0));
    // to stdout without --out
    let out = cyclik(&["sweep", "--samples", "3", "--mu-min", "-1", "--mu-max", "1"]);
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(text.lines().count(), 4);
    assert!(text.lines().nth(2).unwrap().starts_with("0,"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn solve_with_newton() {
    let out = cyclik(&["solve", "--method", "newton", "--json"]);
    assert_eq!(out.status.code(), Some(0));
    let v = json(&out);
    assert_eq!(v["method"], "newton");
    assert!((v["mu"][0].as_f64().unwrap() - -0.03451039).abs() < 1e-6);
    assert!(v["shots"].as_u64().unwrap() <= 6);
}

#[test]
fn extremals_json_lists_five_sorted_with_one_global() {
    let out = cyclik(&["extremals", "--json"]);
    ok(&out);
    let v = json(&out);
    let list = v["extremals"].as_array().unwrap();
    assert_eq!(list.len(), 5);
    let mus: Vec<f64> = list.iter().map(|e| e["mu"][0].as_f64().unwrap()).collect();
    assert!(mus.windows(2).all(|w| w[0] < w[1]));
    for e in list {
        for key in ["mu", "cost", "winding", "h", "global"] {
            assert!(!e[key].is_null(), "{key} missing: {e}");
        }
    }
    let globals: Vec<&Value> = list
        .iter()
        .filter(|e| e["global"] == Value::Bool(true))
        .collect();
    assert_eq!(globals.len(), 1);
    assert!(globals[0]["mu"][0].as_f64().unwrap().abs() < 0.1);
}

#[test]
fn periodic_json_has_no_velocity_jump() {
    let out = cyclik(&["periodic", "--json"]);
    assert_eq!(out.status.code(), Some(0));
    let v = json(&out);
    assert_eq!(v["converged"], Value::Bool(true));
    for key in ["q0", "mu", "qd0", "cost", "qd_mismatch"] {
        assert!(!v[key].is_null(), "{key} missing");
    }
    let mism: f64 = v["qd_mismatch"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap().powi(2))
        .sum::<f64>()
        .sqrt();
    assert!(mism < 1e-8);
    assert!(num(&v, "cost") < 2.6339636);
}

#[test]
fn periodic_says_what_kind_of_stationary_point_it_reached() {
    // Task 1 from A: a minimum of r* along the self-motion set
    let out = cyclik(&["periodic"]);
    ok(&out);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("  stationary kind    minimum (curvature 0.758739"),
        "{text}"
    );
    assert!(
        !text.contains("descents") && out.stderr.is_empty(),
        "{text}"
    );
    // from beside a maximum of r* Newton reaches the maximum; the search
    // walks down from it and ends at the mirror image of A's optimum
    let out = cyclik(&[
        "periodic",
        "--q0",
        "0.455,-1.769,1.896",
        "--mu0",
        "0.2288",
        "--json",
    ]);
    ok(&out);
    let v = json(&out);
    assert_eq!(v["kind"], "minimum");
    assert_eq!(v["constant_directions"].as_u64(), Some(0));
    assert_eq!(v["descents"].as_u64(), Some(1));
    let c = v["curvature"].as_array().unwrap();
    assert!(
        c.len() == 1 && (c[0].as_f64().unwrap() - 0.75874).abs() < 1e-4,
        "{c:?}"
    );
    assert!((num(&v, "cost") - 2.6261745).abs() < 1e-6);
    assert!(num(&v, "qd_mismatch_norm") < 1e-8);
    assert_eq!(v["warnings"].as_array().map(Vec::len), Some(0));
    // the Panda's circle: a minimum with the velocity norm; with the kinetic
    // energy Newton stops at a maximum (curvature -0.029, cost 0.37999) and
    // the descent goes on to the minimum of cost 0.21613
    let panda = data("panda-circle.toml");
    let v = json(&cyclik(&["periodic", "--problem", &panda, "--json"]));
    assert_eq!(
        (&v["kind"], v["descents"].as_u64()),
        (&Value::from("minimum"), Some(0))
    );
    let c = v["curvature"][0].as_f64().unwrap();
    assert!((c - 0.29614).abs() < 1e-4, "{c}");
    // (its minimum leaves the joint limits: report returns it)
    let out = cyclik(&[
        "periodic",
        "--problem",
        &panda,
        "--cost",
        "kinetic",
        "--limits",
        "report",
    ]);
    ok(&out);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("  stationary kind    minimum (curvature 0.2026"),
        "{text}"
    );
    assert!(
        text.contains("  descents           1  (downhill from"),
        "{text}"
    );
    assert!(text.contains("  cost r             0.2161327"), "{text}");
}

#[test]
fn drift_json_grows_per_cycle() {
    let out = cyclik(&["drift", "--cycles", "4", "--json"]);
    assert_eq!(out.status.code(), Some(0));
    let d: Vec<f64> = json(&out)["drift"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(d.len(), 4);
    assert!(d[0] > 1e-3 && d.windows(2).all(|w| w[1] > w[0]), "{d:?}");
}

#[test]
fn other_tasks_and_arms_from_the_command_line() {
    let out = cyclik(&[
        "solve",
        "--ellipse",
        "6,0,1,0.6",
        "--method",
        "newton",
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(json(&out)["converged"], Value::Bool(true));
    let dir = std::env::temp_dir().join(format!("cyclik-test-wp-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let wp = dir.join("wp.csv");
    std::fs::write(&wp, "x,y\n5,0\n6,-1\n7,0\n6.5,1\n6,0.8\n").unwrap();
    let out = cyclik(&[
        "solve",
        "--waypoints",
        wp.to_str().unwrap(),
        "--method",
        "newton",
        "--json",
    ]);
    ok(&out);
    // the same from a problem file, the waypoints relative to it
    let toml = dir.join("p.toml");
    std::fs::write(&toml, "waypoints = \"wp.csv\"\n").unwrap();
    let out = cyclik(&["solve", "--problem", toml.to_str().unwrap(), "--json"]);
    ok(&out);
    std::fs::remove_dir_all(&dir).unwrap();
    // a 4-link arm: μ has two entries, winding is null
    let out = cyclik(&[
        "solve",
        "--links",
        "3,2.5,2,1",
        "--q0",
        "0.8267,-0.7205,-1.1012,-1.2279",
        "--method",
        "newton",
        "--json",
    ]);
    ok(&out);
    let v = json(&out);
    assert_eq!(v["mu"].as_array().unwrap().len(), 2);
    assert!(v["winding"].is_null());
    // a sweep refuses redundancy 2 with exit 2; extremals takes it (Newton
    // from seeds over a cube of μ) and finds the extremal solve found
    let out = cyclik(&[
        "sweep",
        "--links",
        "3,2.5,2,1",
        "--q0",
        "0.8267,-0.7205,-1.1012,-1.2279",
        "--out",
        std::env::temp_dir()
            .join(format!("cyclik-test-sweep4-{}.csv", std::process::id()))
            .to_str()
            .unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    let four = [
        "extremals",
        "--links",
        "3,2.5,2,1",
        "--q0",
        "0.8267,-0.7205,-1.1012,-1.2279",
    ];
    let with =
        |more: &[&'static str]| -> Vec<&'static str> { four.iter().chain(more).copied().collect() };
    let e = json(&cyclik(&with(&[
        "--samples",
        "51",
        "--seeds",
        "4",
        "--json",
    ])));
    assert_eq!(
        (&e["search"], e["seeds"].as_u64()),
        (&Value::from("newton_from_seeds"), Some(4))
    );
    let mu = nums(&v["mu"]);
    let found = e["extremals"].as_array().unwrap();
    assert!(
        found.iter().any(|x| nums(&x["mu"])
            .iter()
            .zip(&mu)
            .all(|(a, b)| (a - b).abs() < 1e-6)),
        "solve's {mu:?} not among {found:?}"
    );
    let text =
        String::from_utf8(cyclik(&with(&["--samples", "51", "--seeds", "4"])).stdout).unwrap();
    assert!(
        text.contains("]^2 rad/s")
            && text.contains(
                "found by Newton from 4 starts (mu = 0 and 3 of the lowest of 51 samples of H"
            ),
        "{text}"
    );
    // the starts named are this run's: one from μ = 0 alone; μ = 0 outside
    // [1, 3]² is not among them
    let text =
        String::from_utf8(cyclik(&with(&["--samples", "51", "--seeds", "1"])).stdout).unwrap();
    assert!(
        text.contains("found by Newton from 1 start (mu = 0):"),
        "{text}"
    );
    let out = cyclik(&with(&[
        "--samples",
        "51",
        "--mu-min",
        "1",
        "--mu-max",
        "3",
    ]));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("(the centre of the range and ") && !err.contains("mu = 0"),
        "{err}"
    );
    // and at least one start
    let out = cyclik(&[
        "extremals",
        "--links",
        "3,2.5,2,1",
        "--q0",
        "0.8267,-0.7205,-1.1012,-1.2279",
        "--seeds",
        "0",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("seeds: 0 is too few, at least 1"));
}

#[test]
fn animate_writes_self_contained_animated_svg() {
    let dir = std::env::temp_dir().join(format!("cyclik-test-animate-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let one = dir.join("one.svg");
    let out = cyclik(&["animate", "--out", one.to_str().unwrap()]);
    ok(&out);
    let svg = std::fs::read_to_string(&one).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    assert_eq!(svg.matches("<animate attributeName=\"points\"").count(), 1);
    assert!(svg.contains("<animateTransform"));
    assert!(
        !svg.contains("<script") && !svg.contains("href="),
        "self-contained"
    );
    let two = dir.join("two.svg");
    let out = cyclik(&[
        "animate",
        "--compare",
        "local",
        "--cycles",
        "2",
        "--out",
        two.to_str().unwrap(),
    ]);
    ok(&out);
    let svg = std::fs::read_to_string(&two).unwrap();
    assert_eq!(svg.matches("<animate attributeName=\"points\"").count(), 2);
    assert!(svg.contains("cycle 2 of 2") && svg.contains("J⁺ẋ"));
    // bad input: exit 2 with one line, nothing written
    let bad = dir.join("bad.svg");
    for args in [
        vec!["animate", "--cycles", "0", "--out", bad.to_str().unwrap()],
        vec!["animate", "--mu0", "1,2", "--out", bad.to_str().unwrap()],
        vec!["animate", "--compare", "nope"],
        vec!["animate", "--out", "/nonexistent-dir/x.svg"],
    ] {
        let out = cyclik(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert_eq!(
            String::from_utf8_lossy(&out.stderr).lines().count(),
            1,
            "{args:?}"
        );
    }
    assert!(!bad.exists());
    std::fs::remove_dir_all(&dir).unwrap();
}
