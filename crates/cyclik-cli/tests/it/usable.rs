//! "Usable by people who did not write it": start postures found, the
//! trajectory out, the one-line failures, clap's tips, the fallback to Newton,
//! output independent of the thread count.

use crate::common::cyclik;
use serde_json::Value;
use std::path::PathBuf;
use std::process::{Command, Output};

fn json(out: &Output) -> Value {
    serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|e| panic!("not JSON ({e}): {}", String::from_utf8_lossy(&out.stdout)))
}

fn ok(out: &Output) {
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("cyclik-usable-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn vec_of(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// The tip of the planar chain with these links at q.
fn tip(links: &[f64], q: &[f64]) -> (f64, f64) {
    let (mut a, mut x, mut y) = (0.0, 0.0, 0.0);
    for (l, th) in links.iter().zip(q) {
        a += th;
        x += l * f64::cos(a);
        y += l * f64::sin(a);
    }
    (x, y)
}

/// Exit 1 and one line on stderr.
fn fails_in_one_line(args: &[&str]) -> Output {
    let out = cyclik(args);
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    out
}

#[test]
fn a_four_link_arm_needs_no_start_posture() {
    let out = cyclik(&["solve", "--links", "3,2.5,2,1", "--json"]);
    ok(&out);
    let v = json(&out);
    assert_eq!(v["converged"], Value::Bool(true));
    assert_eq!(v["start_source"], "seed");
    let (x, y) = tip(&[3.0, 2.5, 2.0, 1.0], &vec_of(&v["q0"]));
    // the path starts at (6 − 1, 0)
    assert!((x - 5.0).abs() < 1e-12 && y.abs() < 1e-12, "({x}, {y})");
    let out = cyclik(&["solve", "--links", "3,2.5,2,1"]);
    ok(&out);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("[found from the seed (0, 0, 0, 0)]"),
        "{text}"
    );
    // a seed of its own, from a problem file too
    let file = tmp("four.toml");
    std::fs::write(
        &file,
        "links = [3, 2.5, 2, 1]\nseed = [0.5, -0.5, -0.5, -0.5]\n",
    )
    .unwrap();
    let out = cyclik(&["solve", "--problem", file.to_str().unwrap(), "--json"]);
    ok(&out);
    let v = json(&out);
    assert_eq!(v["start_source"], "seed");
    let (x, y) = tip(&[3.0, 2.5, 2.0, 1.0], &vec_of(&v["q0"]));
    assert!((x - 5.0).abs() < 1e-12 && y.abs() < 1e-12, "({x}, {y})");
    // the paper's problem keeps posture A, given
    let v = json(&cyclik(&["solve", "--json"]));
    assert_eq!(v["start_source"], "given");
}

#[test]
fn the_best_start_costs_least() {
    let a = json(&cyclik(&["solve", "--json"]));
    let out = cyclik(&["solve", "--start", "best", "--json"]);
    ok(&out);
    let best = json(&out);
    assert_eq!(best["start_source"], "best");
    assert_eq!(best["converged"], Value::Bool(true));
    // the start of the periodic optimum: no velocity jump to the search's tolerance
    assert!(best["qd_mismatch_norm"].as_f64().unwrap() < 1e-6, "{best}");
    assert!(best["cost"].as_f64().unwrap() < a["cost"].as_f64().unwrap());
    // the same from a problem file
    let file = tmp("best.toml");
    std::fs::write(&file, "start = \"best\"\n").unwrap();
    let v = json(&cyclik(&[
        "solve",
        "--problem",
        file.to_str().unwrap(),
        "--json",
    ]));
    assert_eq!(v["start_source"], "best");
    assert_eq!(v["cost"], best["cost"]);
    let out = cyclik(&["solve", "--links", "3,2.5,2,1", "--start", "best"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("redundancy 2") && err.trim().lines().count() == 1,
        "{err}"
    );
}

#[test]
fn an_off_path_posture_names_the_way_out() {
    let out = cyclik(&["solve", "--q0", "0.9,-0.8488,-1.3143"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("omit --q0 to let cyclik find one, or give --seed"),
        "{err}"
    );
    let help = String::from_utf8_lossy(&cyclik(&["solve", "--help"]).stdout).to_string();
    assert!(help.contains("start posture in rad"), "{help}");
    for d in [
        "[default: 0.5]",
        "[default: 100 samples a period]",
        "[default: 1e-10]",
    ] {
        assert!(help.contains(d), "{d} missing in {help}");
    }
    assert!(!help.contains("(default"), "two styles of default: {help}");
}

#[test]
fn the_trajectory_follows_the_path_and_round_trips() {
    let file = tmp("traj.csv");
    let out = cyclik(&["solve", "--trajectory", file.to_str().unwrap(), "--json"]);
    ok(&out);
    let v = json(&out);
    // a converged solve: the seam's q jump is e, ‖e‖ ≤ √(2·1e6·tol²) = 1.4e-7
    for jump in vec_of(&v["seam"]["q"]) {
        assert!(jump.abs() < 1e-6, "{v}");
    }
    let mut r = csv::Reader::from_path(&file).unwrap();
    let header: Vec<String> = r.headers().unwrap().iter().map(String::from).collect();
    assert_eq!(header[..2], ["t", "q1"]);
    assert_eq!(header.len(), 1 + 9 + 2);
    let mut rows: Vec<Vec<f64>> = vec![];
    for rec in r.records() {
        let rec = rec.unwrap();
        let row: Vec<f64> = rec.iter().map(|x| x.parse().unwrap()).collect();
        // each field is the shortest form of its value: parsed back, the same bits
        for (field, v) in rec.iter().zip(&row) {
            assert_eq!(format!("{v}"), field);
        }
        rows.push(row);
    }
    assert_eq!(rows.len(), 101);
    assert_eq!((rows[0][0], rows[100][0]), (0.0, 1.0));
    for row in &rows {
        let t = row[0];
        let (x, y) = tip(&[3.0, 2.5, 2.0], &row[1..4]);
        // the tip columns are f(q), and on the circle (6 − cos 2πt, −sin 2πt)
        assert!((row[10] - x).abs() < 1e-14 && (row[11] - y).abs() < 1e-14);
        let (px, py) = (
            6.0 - (std::f64::consts::TAU * t).cos(),
            -(std::f64::consts::TAU * t).sin(),
        );
        assert!(
            (x - px).abs() < 1e-8 && (y - py).abs() < 1e-8,
            "t = {t}: ({x}, {y})"
        );
    }
    // the same rows in the JSON (serde_json's default parser may round the
    // last bit: 4 ulp)
    let out = cyclik(&["solve", "--trajectory", "-", "--json"]);
    ok(&out);
    let v = json(&out);
    assert_eq!(
        v["trajectory_columns"].as_array().unwrap().len(),
        header.len()
    );
    let again: Vec<Vec<f64>> = v["trajectory"]
        .as_array()
        .unwrap()
        .iter()
        .map(vec_of)
        .collect();
    assert_eq!(again.len(), rows.len());
    for (a, b) in again.iter().flatten().zip(rows.iter().flatten()) {
        assert!((a - b).abs() <= 4.0 * f64::EPSILON * b.abs(), "{a} {b}");
    }
    // a rate in Hz: 10 samples over the period, both ends included
    let v = json(&cyclik(&[
        "periodic",
        "--trajectory",
        "-",
        "--rate",
        "10",
        "--json",
    ]));
    assert_eq!(v["trajectory"].as_array().unwrap().len(), 11);
    // the periodic optimum has no velocity jump
    for jump in vec_of(&v["seam"]["qd"]) {
        assert!(jump.abs() < 1e-6, "{v}");
    }
    let out = cyclik(&["solve", "--trajectory", "-", "--rate", "-1"]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn failures_say_why_in_one_line() {
    fails_in_one_line(&["solve", "--max-steps", "20", "--json"]);
    fails_in_one_line(&["periodic", "--max-steps", "20", "--json"]);
    let out = fails_in_one_line(&[
        "extremals",
        "--max-steps",
        "20",
        "--samples",
        "21",
        "--json",
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("21 of the 21 samples failed, the first at mu"),
        "{err}"
    );
    fails_in_one_line(&["sweep", "--max-steps", "20", "--samples", "3"]);
    // no Rust debug format anywhere
    for args in [
        &["solve", "--max-steps", "1"][..],
        &["solve", "--max-steps", "1", "--json"],
    ] {
        let out = cyclik(args);
        let all = format!(
            "{}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(!all.contains("{ t:") && !all.contains("Some("), "{all}");
    }
}

#[test]
fn bad_command_lines_are_exit_2_with_a_tip() {
    let out = cyclik(&[]);
    assert_eq!(out.status.code(), Some(2));
    let out = cyclik(&["periodic", "--global", "--links", "3,2.5,2,1"]);
    assert_eq!(out.status.code(), Some(2));
    for (args, needle) in [
        (&["solve", "--circel", "6,0,1"][..], "'--circle'"),
        (&["solv"][..], "'solve'"),
        (
            &["solve", "--cost", "Kinetic"][..],
            "possible values: velocity, kinetic",
        ),
        (&["drift", "--cycles", "-3"][..], "-3 is not positive"),
    ] {
        let out = cyclik(args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
    assert!(cyclik_cli::check_args(["cyclik", "solve", "--mu0", "-3"]).is_ok());
    let two = ["cyclik", "solve", "--mu0=-3,1", "--links", "3,2.5,2,1"];
    assert!(cyclik_cli::check_args(two).is_ok());
}

#[test]
fn small_numbers_keep_their_digits() {
    let out = cyclik(&["solve", "--period", "1e6"]);
    ok(&out);
    let text = String::from_utf8_lossy(&out.stdout);
    let line = |key: &str| {
        text.lines()
            .find(|l| l.trim_start().starts_with(key))
            .unwrap()
            .to_string()
    };
    // μ and r scale as 1/T: −3.45e-8 and 2.63e-6
    assert!(
        line("mu").contains("e-8") && line("cost").contains("e-6"),
        "{text}"
    );
    assert!(!text.contains("0.0000000"), "{text}");
}

#[test]
fn newton_finishes_what_the_gradient_search_left() {
    let out = cyclik(&["solve", "--max-iterations", "3", "--json"]);
    ok(&out);
    let v = json(&out);
    assert_eq!(v["converged"], Value::Bool(true));
    assert_eq!(v["fallback"], "newton");
    assert!((v["mu"][0].as_f64().unwrap() + 0.03451039).abs() < 1e-6);
    let text =
        String::from_utf8_lossy(&cyclik(&["solve", "--max-iterations", "3"]).stdout).to_string();
    assert!(text.contains("Newton from its last mu converged"), "{text}");
    let out = cyclik(&[
        "solve",
        "--max-iterations",
        "3",
        "--method",
        "gradient",
        "--no-fallback",
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(1));
    let v = json(&out);
    assert_eq!(v["converged"], Value::Bool(false));
    assert!(v["fallback"].is_null());
    assert_eq!(v["iterations"].as_u64(), Some(3));
}

#[test]
fn one_thread_or_two_the_same_bytes() {
    let run = |threads: &str, args: &[&str]| {
        let out = Command::new(env!("CARGO_BIN_EXE_cyclik"))
            .args(args)
            .env("RAYON_NUM_THREADS", threads)
            .output()
            .unwrap();
        ok(&out);
        out.stdout
    };
    for args in [
        &["sweep", "--samples", "300"][..],
        &["extremals", "--samples", "41", "--json"],
    ] {
        assert_eq!(run("1", args), run("2", args), "{args:?}");
    }
}

#[test]
fn a_sweep_file_is_old_or_whole() {
    let file = tmp("sweep.csv");
    std::fs::write(&file, "old\n").unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_cyclik"))
        .args([
            "sweep",
            "--samples",
            "4000",
            "--out",
            file.to_str().unwrap(),
        ])
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(300));
    let _ = child.kill();
    let _ = child.wait();
    let text = std::fs::read_to_string(&file).unwrap();
    assert!(
        text == "old\n" || text.lines().count() == 4001,
        "{}",
        text.len()
    );
    // a normal run: complete, and no temporary file beside it
    let dir = file.parent().unwrap();
    for f in std::fs::read_dir(dir).unwrap() {
        let _ = std::fs::remove_file(f.unwrap().path()).map(|_| ());
    }
    let out = cyclik(&["sweep", "--samples", "300", "--out", file.to_str().unwrap()]);
    ok(&out);
    assert_eq!(std::fs::read_to_string(&file).unwrap().lines().count(), 301);
    let left: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|f| f.unwrap().file_name())
        .collect();
    assert_eq!(left, [std::ffi::OsString::from("sweep.csv")]);
}

/// `cyclik … | head` closes the pipe before cyclik has written: no panic,
/// no message about it, the exit status of the computation.
#[test]
fn a_closed_output_pipe_is_not_a_panic() {
    use std::process::Stdio;
    for args in [
        &["sweep", "--samples", "41", "--out", "-"][..],
        &["solve", "--json"][..],
        &["solve"][..],
    ] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_cyclik"))
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("cyclik runs");
        // the reader goes away at once
        drop(child.stdout.take());
        let out = child.wait_with_output().expect("cyclik ends");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!err.contains("panicked"), "{args:?}: stderr: {err}");
        assert_eq!(out.status.code(), Some(0), "{args:?}: stderr: {err}");
        assert!(err.trim().is_empty(), "{args:?}: stderr: {err}");
    }
}

/// `--out -` is standard output (no file named "-").
#[test]
fn sweep_out_dash_is_standard_output() {
    let dir = tmp("dash-out");
    std::fs::create_dir_all(&dir).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_cyclik"))
        .args(["sweep", "--samples", "5", "--out", "-"])
        .current_dir(&dir)
        .output()
        .expect("cyclik runs");
    ok(&out);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.starts_with("mu,h,cost\n"), "stdout: {text}");
    assert_eq!(text.lines().count(), 6, "stdout: {text}");
    assert!(!dir.join("-").exists(), "a file named - was written");
}
