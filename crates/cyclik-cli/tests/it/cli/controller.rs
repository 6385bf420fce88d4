//! `--trajectory FILE.yaml`: the ROS 2 message a controller takes.

use super::{json, ok};
use crate::common::{cyclik, nums};
use std::path::PathBuf;

/// `--trajectory FILE.yaml --trajectory-cycles K` (README, "To a controller"): the ROS 2
/// message of the same samples the CSV holds, K cycles end to end with one
/// point at each seam, and a warning for the velocity step of a solve.
#[test]
fn a_ros2_trajectory_repeats_the_csv_cycle() {
    let (yaml, csv) = (
        crate::common::tmp("ros", "a.yaml"),
        crate::common::tmp("ros", "a.csv"),
    );
    let (k, cycles) = (50, 3);
    let run = |file: &PathBuf, extra: &[&str]| {
        let mut args = vec![
            "solve",
            "--rate",
            "50",
            "--json",
            "--trajectory",
            file.to_str().unwrap(),
        ];
        args.extend(extra);
        let out = cyclik(&args);
        ok(&out);
        (json(&out), String::from_utf8_lossy(&out.stderr).to_string())
    };
    let (v, err) = run(&yaml, &["--trajectory-cycles", "3"]);
    let (_, quiet) = run(&csv, &[]);
    assert!(quiet.is_empty(), "{quiet}");
    // the step of solution A at its seam, said once, on stderr and in the JSON
    let step = nums(&v["seam"]["qd"])
        .iter()
        .fold(0.0, |a: f64, b| a.max(b.abs()));
    assert!(
        step > 0.05,
        "solution A's velocity steps at the seam: {step}"
    );
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("steps at each seam by up to") && err.contains(&cyclik::periodic::human(step)),
        "{err}"
    );
    assert_eq!(v["warnings"].as_array().unwrap().len(), 1);
    let msg: cyclik::sampling::JointTrajectory =
        serde_yaml_ng::from_str(&std::fs::read_to_string(&yaml).unwrap()).unwrap();
    assert_eq!(msg.joint_names, ["q1", "q2", "q3"]);
    assert_eq!(msg.header.frame_id, "base");
    assert_eq!(msg.points.len(), cycles * k + 1);
    let rows: Vec<Vec<f64>> = std::fs::read_to_string(&csv)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), k + 1);
    for (i, p) in msg.points.iter().enumerate() {
        // point i is the CSV's row i mod k (row k, t = T, ends the last cycle)
        let r = if i == cycles * k {
            &rows[k]
        } else {
            &rows[i % k]
        };
        let t = p.time_from_start.seconds();
        assert!(
            (t - i as f64 / k as f64).abs() <= 0.5e-9,
            "point {i} at {t}"
        );
        assert_eq!(p.positions, r[1..4], "point {i}");
        assert_eq!(p.velocities, r[4..7], "point {i}");
        assert_eq!(p.accelerations, r[7..10], "point {i}");
        assert!(p.effort.is_empty());
    }
    // cycles of a CSV, and no cycle, are refused
    let refused = |args: &[&str]| {
        let out = cyclik(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        String::from_utf8_lossy(&out.stderr).to_string()
    };
    let e = refused(&[
        "solve",
        "--trajectory",
        csv.to_str().unwrap(),
        "--trajectory-cycles",
        "2",
    ]);
    assert!(
        e.contains("trajectory-cycles") && e.contains(".yaml"),
        "{e}"
    );
    assert!(
        refused(&[
            "solve",
            "--trajectory",
            yaml.to_str().unwrap(),
            "--trajectory-cycles",
            "0"
        ])
        .contains("at least 1")
    );
}
