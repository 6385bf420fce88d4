//! Every bad input: exit 2 and one line naming the input; every failure during
//! a search: exit 1 with what was reached. Run through the binary.

use crate::common::cyclik;
use serde_json::Value;

fn tmp(name: &str) -> std::path::PathBuf {
    crate::common::tmp("bad", name)
}

/// Exit 2, exactly one line on stderr, containing `needle`; nothing on stdout.
fn refused(args: &[&str], needle: &str) {
    let out = cyclik(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    assert!(
        err.contains(needle),
        "{args:?}: '{err}' does not name '{needle}'"
    );
    assert!(out.stdout.is_empty(), "{args:?} printed a result");
}

#[test]
fn non_finite_or_non_positive_values() {
    refused(&["solve", "--links", "3,0,2"], "link length 2 is 0");
    refused(&["solve", "--links", "3,nan,2"], "link length 2 is NaN");
    refused(&["solve", "--links", "3,-2.5,2"], "link length 2 is -2.5");
    refused(
        &["solve", "--cost", "kinetic", "--masses", "1,-1,1"],
        "mass 2 is -1",
    );
    refused(
        &["solve", "--cost", "kinetic", "--masses", "1,inf,1"],
        "mass 2 is inf",
    );
    refused(&["solve", "--circle", "6,0,-1"], "circle radius is -1");
    refused(&["solve", "--circle", "6,nan,1"], "circle centre is NaN");
    refused(&["solve", "--period", "0"], "period is 0");
    refused(&["solve", "--period", "inf"], "period is inf");
    refused(&["solve", "--tol", "nan"], "tolerance is NaN");
    refused(&["solve", "--tol", "0"], "tolerance is 0");
    refused(&["solve", "--sigma", "1.5"], "sigma is 1.5");
    refused(&["solve", "--sigma", "-0.5"], "sigma is -0.5");
    refused(&["solve", "--mu0", "nan"], "mu is NaN");
    refused(
        &["solve", "--q0", "0.7854,inf,-1.3143"],
        "start posture q0 entry 2 is inf, it must be finite",
    );
    refused(&["solve", "--max-steps", "0"], "max_steps");
    refused(
        &["solve", "--ellipse", "6,0,1,0"],
        "ellipse semi-axis b is 0",
    );
}

#[test]
fn wrong_lengths_and_unknown_names() {
    refused(
        &["solve", "--q0", "0.1,0.2"],
        "start posture q0 has 2 entries, expected 3",
    );
    refused(&["solve", "--mu0", "0,1"], "mu0");
    refused(
        &["solve", "--cost", "kinetic", "--masses", "1,1"],
        "2 masses given for 3 links",
    );
    refused(&["solve", "--circle", "6,0"], "circle");
    refused(&["solve", "--ellipse", "6,0,1"], "ellipse");
    refused(
        &["solve", "--links", "3,2.5,2,1", "--seed", "0,0"],
        "seed has 2 entries, expected 4",
    );
    refused(&["solve", "--cost", "speed"], "speed");
    refused(&["solve", "--method", "bisection"], "bisection");
    refused(&["solve", "--links", "3,x,2"], "x");
    refused(
        &["solve", "--circle", "6,0,1", "--ellipse", "6,0,1,0.5"],
        "one of circle, ellipse and waypoints",
    );
    refused(
        &[
            "solve",
            "--links",
            "1,1",
            "--circle",
            "1.2,0,0.2",
            "--q0",
            "0.3,0.3",
        ],
        "not redundant",
    );
}

#[test]
fn paths_out_of_reach_and_bad_start_postures() {
    refused(&["solve", "--circle", "6,0,3"], "the arm cannot reach it");
    refused(
        &["solve", "--links", "5,1,1", "--q0", "0,0.5,0.5"],
        "the arm cannot reach it",
    );
    refused(
        &["solve", "--q0", "0.9,-0.8488,-1.3143"],
        "from the path start",
    );
    // on the path and singular: all links collinear (3 + 2.5 − 2 = 3.5)
    refused(
        &["solve", "--circle", "4.5,0,1", "--q0", "0,0,3.14159265"],
        "singular",
    );
}

#[test]
fn problem_files() {
    let bad = tmp("bad.toml");
    std::fs::write(&bad, "links = [3, 2.5, 2]\ncircle = [6, 0,\n").unwrap();
    refused(&["solve", "--problem", bad.to_str().unwrap()], "line 2");
    let unknown = tmp("unknown.toml");
    std::fs::write(&unknown, "links = [3, 2.5, 2]\nlinkz = [1]\n").unwrap();
    refused(
        &["solve", "--problem", unknown.to_str().unwrap()],
        "unknown field `linkz`",
    );
    let typed = tmp("typed.toml");
    std::fs::write(&typed, "tol = \"small\"\n").unwrap();
    refused(&["solve", "--problem", typed.to_str().unwrap()], "line 1");
    refused(
        &["solve", "--problem", "/nonexistent/p.toml"],
        "/nonexistent/p.toml",
    );
    let wp = tmp("wp.csv");
    std::fs::write(&wp, "x,y\n5,0\n6,oops\n7,0\n").unwrap();
    refused(&["solve", "--waypoints", wp.to_str().unwrap()], "line 3");
}

#[test]
fn ranges_and_outputs() {
    refused(&["sweep", "--mu-min", "5", "--mu-max", "1"], "mu range");
    refused(&["sweep", "--mu-min", "1", "--mu-max", "1"], "mu range");
    refused(&["sweep", "--samples", "1"], "samples");
    refused(&["extremals", "--samples", "2"], "samples");
    refused(
        &["sweep", "--samples", "3", "--out", "/nonexistent/dir/s.csv"],
        "/nonexistent/dir/s.csv",
    );
    refused(
        &["reproduce", "--out", "/proc/cyclik-cannot-write"],
        "cyclik-cannot-write",
    );
    refused(&["drift", "--cycles", "0"], "cycles");
    // a file where the folder should be: refused before the report is
    // computed, saying what it is
    let file = std::env::temp_dir().join(format!("cyclik-out-file-{}", std::process::id()));
    std::fs::write(&file, "not a folder").unwrap();
    refused(
        &["reproduce", "--out", file.to_str().unwrap()],
        "is a file, not a folder",
    );
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "not a folder");
    std::fs::remove_file(&file).unwrap();
}

#[test]
fn a_failing_search_is_exit_1_with_what_it_reached() {
    // a step budget too small for one shot: the very first shot fails
    let out = cyclik(&["solve", "--max-steps", "20", "--json"]);
    assert_eq!(out.status.code(), Some(1));
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["converged"], Value::Bool(false));
    assert_eq!(v["failure"]["kind"], "step_budget");
    let t = v["failure"]["t"].as_f64().unwrap();
    assert!(t > 0.0 && t < 1.0);
    // too few iterations, and no Newton to finish: not converged, the JSON
    // says how far it got
    let out = cyclik(&[
        "solve",
        "--mu0",
        "5",
        "--max-iterations",
        "2",
        "--no-fallback",
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(1));
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["converged"], Value::Bool(false));
    assert_eq!(v["iterations"].as_u64(), Some(2));
    assert!(v["h"].as_f64().unwrap() > 0.0 && v["mu"][0].as_f64().is_some());
    assert!(v["stop"].as_str().unwrap().contains("iterations"));
    // without --json: a readable table, still exit 1
    let out = cyclik(&[
        "solve",
        "--mu0",
        "5",
        "--max-iterations",
        "2",
        "--no-fallback",
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stdout).contains("converged         false"));
}

#[test]
fn a_sweep_keeps_going_past_failed_shots() {
    let out = cyclik(&[
        "sweep",
        "--samples",
        "5",
        "--mu-min",
        "0",
        "--mu-max",
        "60",
        "--max-steps",
        "120",
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("mu,h,cost,status"), "{text}");
    let rows: Vec<Vec<&str>> = lines.map(|l| l.splitn(4, ',').collect()).collect();
    assert_eq!(rows.len(), 5);
    assert_eq!(rows[0][3], "ok");
    let failed: Vec<&Vec<&str>> = rows.iter().filter(|r| r[3] != "ok").collect();
    assert!(!failed.is_empty(), "{text}");
    for r in failed {
        assert!(
            r[1].is_empty() && r[2].is_empty() && r[3].contains("step budget"),
            "{r:?}"
        );
    }
    assert!(!text.contains("NaN") && !text.contains("inf"));
}
