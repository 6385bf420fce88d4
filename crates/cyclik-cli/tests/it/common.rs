//! What the command-line tests share: running the binary, reading its JSON,
//! the one-line refusal, temporary files and the rotation-vector comparison.
//! Each test file takes what it needs (`mod common;`), so some of these are
//! unused in any one of them.
#![allow(dead_code)]

use serde_json::Value;
use std::path::PathBuf;
use std::process::{Command, Output};

/// A path in the repository, from its root.
pub fn root(rel: &str) -> String {
    format!("{}/../../{rel}", env!("CARGO_MANIFEST_DIR"))
}

/// Runs `cyclik` with these arguments.
pub fn cyclik(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cyclik"))
        .args(args)
        .output()
        .expect("run cyclik")
}

/// Runs a command that must succeed (exit 0).
pub fn ok(args: &[&str]) -> Output {
    let out = cyclik(args);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// The JSON of a run that must succeed, and its stderr.
pub fn json_and_stderr(args: &[&str]) -> (Value, String) {
    let out = ok(args);
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    (serde_json::from_slice(&out.stdout).unwrap(), err)
}

/// The JSON of a run that must succeed.
pub fn json(args: &[&str]) -> Value {
    json_and_stderr(args).0
}

/// A JSON array of numbers.
pub fn nums(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// Exit 2 and one line on stderr holding every needle.
pub fn refused(args: &[&str], needles: &[&str]) {
    let out = cyclik(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    for needle in needles {
        assert!(err.contains(needle), "{args:?}: '{err}' lacks '{needle}'");
    }
}

/// A file in this test process's own temporary folder `cyclik-{tag}-{pid}`.
pub fn tmp(tag: &str, name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("cyclik-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// How far apart two orientations are, as rotation vectors (columns
/// `x + 3 .. x + 6` of two trajectory rows): at an angle of π (the tool
/// pointing down) a rotation vector and its negative are the same rotation,
/// so there the nearer of the two counts.
pub fn rotation_offset(row: &[f64], first: &[f64], x: usize) -> f64 {
    let d = |sign: f64| -> f64 {
        (3..6)
            .map(|k| (row[x + k] - sign * first[x + k]).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    let angle = (3..6).map(|k| first[x + k].powi(2)).sum::<f64>().sqrt();
    if (angle - std::f64::consts::PI).abs() < 1e-6 {
        d(1.0).min(d(-1.0))
    } else {
        d(1.0)
    }
}
