//! The other tasks in space, on the Franka Panda from the command line: the
//! 3-D ellipse (`--ellipse3`), the spline through x,y,z waypoints
//! (data/panda-waypoints.toml), and start postures outside the joint limits
//! (refused, or run with `--allow-outside-limits` and a warning).

use crate::common::{json_and_stderr, nums, refused, root, rotation_offset};
use serde_json::Value;
use std::f64::consts::TAU;
use std::path::PathBuf;

/// The integrator tolerance of data/panda-circle.toml.
const TOL: f64 = 1e-10;
/// The integrator tolerance of data/panda-waypoints.toml.
const SPLINE_TOL: f64 = 1e-10;
/// DOP853's right-hand-side evaluations per step (12 stages, the first
/// shared with the step before): evaluations / 12 bounds the steps.
const EVALS_PER_STEP: f64 = 12.0;
/// More than the Panda's reach from its base, in metres: ‖J‖ of the
/// position rows is at most this, in m/rad.
const REACH: f64 = 1.2;

fn tmp(name: &str) -> PathBuf {
    crate::common::tmp("tasks3", name)
}

/// The JSON of a run that must succeed and say nothing on stderr.
fn json(args: &[&str]) -> Value {
    let (v, err) = json_and_stderr(args);
    assert!(err.is_empty(), "{args:?}: nothing on stderr, got {err}");
    v
}

/// How far the task tolerance lets the tip stray in a converged solve: the
/// integrator keeps each step's local error below tol (states of order 1),
/// so q is off by at most steps·tol after a shot, and the tip by ‖J‖ times
/// that.
fn tip_tolerance(solve: &Value, tol: f64) -> f64 {
    let steps = solve["evaluations"].as_f64().unwrap() / EVALS_PER_STEP;
    steps * tol * REACH
}

/// Checks a solve's trajectory: the tip at `want(t)` and the orientation
/// (rotation vector x4…x6) that of t = 0 at every sample, to `tol`.
fn follows(v: &Value, want: impl Fn(f64) -> [f64; 3], tol: f64) {
    let cols: Vec<&str> = v["trajectory_columns"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_str().unwrap())
        .collect();
    let x = cols.iter().position(|c| *c == "x1").unwrap();
    assert_eq!(cols.len() - x, 6, "a pose task: x1…x6");
    let rows = v["trajectory"].as_array().unwrap();
    let first = nums(&rows[0]);
    for r in rows {
        let r = nums(r);
        let (t, p) = (r[0], want(r[0]));
        for k in 0..3 {
            assert!(
                (r[x + k] - p[k]).abs() < tol,
                "t {t}: x{} {} vs {} (tolerance {tol:e})",
                k + 1,
                r[x + k],
                p[k]
            );
        }
        let off = rotation_offset(&r, &first, x);
        assert!(off < tol, "t {t}: the orientation moved by {off:e}");
    }
}

#[test]
fn the_panda_holds_its_tool_on_a_tilted_ellipse() {
    let file = root("data/panda-circle.toml");
    let (c, a, b) = ([0.40, 0.0, 0.45], 0.08, 0.03);
    let v = json(&[
        "solve",
        "--problem",
        &file,
        "--ellipse3",
        "0.40,0,0.45,0.08,0.03",
        "--normal",
        "1,0,1",
        "--method",
        "newton",
        "--json",
        "--trajectory",
        "-",
        "--rate",
        "50",
    ]);
    assert_eq!(v["converged"], Value::Bool(true));
    assert!(v["h"].as_f64().unwrap() <= 1e6 * TOL * TOL, "{}", v["h"]);
    assert_eq!(v["max_limit_violation"].as_f64(), Some(0.0));
    // docs/SPATIAL.md for n̂ = (1, 0, 1)/√2: u = ẑ × n̂/‖ẑ × n̂‖ = ŷ,
    // v = n̂ × u = (−1, 0, 1)/√2
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let (u, w) = ([0.0, 1.0, 0.0], [-s, 0.0, s]);
    let on_ellipse = |t: f64| {
        let (sn, cs) = (TAU * t).sin_cos();
        [0, 1, 2].map(|k| c[k] - a * cs * u[k] - b * sn * w[k])
    };
    follows(&v, on_ellipse, tip_tolerance(&v, TOL));
}

#[test]
fn equal_semi_axes_solve_exactly_as_the_circle() {
    let file = root("data/panda-circle.toml");
    let run = |task: &[&str]| {
        let mut args = vec!["solve", "--problem", &file, "--method", "newton", "--json"];
        args.extend_from_slice(task);
        json(&args)
    };
    let circle = run(&["--circle3", "0.40,0,0.45,0.05", "--normal", "0,1,1"]);
    let ellipse = run(&["--ellipse3", "0.40,0,0.45,0.05,0.05", "--normal", "0,1,1"]);
    assert_eq!(circle["converged"], Value::Bool(true));
    for key in ["mu", "q0", "qd0", "h", "cost", "e", "shots", "evaluations"] {
        assert_eq!(circle[key], ellipse[key], "{key}");
    }
}

#[test]
fn the_panda_follows_the_spline_through_its_waypoints() {
    let file = root("data/panda-waypoints.toml");
    let pts =
        cyclik::paths::read_waypoints3(std::path::Path::new(&root("data/panda-waypoints.csv")))
            .unwrap();
    let n = pts.len();
    assert_eq!(n, 8);
    // 80 samples a period: every 10th at a knot t = k/8
    let v = json(&[
        "solve",
        "--problem",
        &file,
        "--method",
        "newton",
        "--json",
        "--trajectory",
        "-",
        "--rate",
        "80",
    ]);
    assert_eq!(v["converged"], Value::Bool(true));
    let h_tol = 1e6 * SPLINE_TOL * SPLINE_TOL;
    assert!(v["h"].as_f64().unwrap() <= h_tol, "{}", v["h"]);
    assert_eq!(v["max_limit_violation"].as_f64(), Some(0.0));
    let tol = tip_tolerance(&v, SPLINE_TOL);
    // at the knots: the waypoints themselves
    let rows = v["trajectory"].as_array().unwrap();
    assert_eq!(rows.len(), 81);
    let x = 1 + 3 * 7;
    for (k, p) in pts.iter().chain(&pts[..1]).enumerate() {
        let r = nums(&rows[10 * k]);
        for d in 0..3 {
            assert!(
                (r[x + d] - p[d]).abs() < tol,
                "waypoint {k}: {} vs {}",
                r[x + d],
                p[d]
            );
        }
    }
    // between them: the library's spline through the same points
    let spline = cyclik::paths::Spline3::new(&pts, 1.0).unwrap();
    follows(
        &v,
        |t| {
            let (p, _, _) = cyclik::Task::eval(&spline, t);
            [p[0], p[1], p[2]]
        },
        tol,
    );
}

/// The integrator stops at every knot, where the spline's third derivative
/// jumps: at the file's tol 1e-10 the cost is that of tol 1e-12 to 2e-10
/// relative (twice the tolerance; stepping across the knots it was 1.5e-9
/// off), and the tip ends the period on the first waypoint to 10·tol·reach.
#[test]
fn a_waypoint_task_reaches_the_tolerance_a_circle_reaches() {
    let file = root("data/panda-waypoints.toml");
    let run = |tol: &str| {
        json(&[
            "solve",
            "--problem",
            &file,
            "--method",
            "newton",
            "--tol",
            tol,
            "--json",
            "--trajectory",
            "-",
            "--rate",
            "8",
        ])
    };
    let (a, b) = (run("1e-10"), run("1e-12"));
    let cost = |v: &Value| v["cost"].as_f64().unwrap();
    let rel = (cost(&a) - cost(&b)).abs() / cost(&b);
    assert!(
        rel <= 2.0 * SPLINE_TOL,
        "cost at 1e-10 off by {rel:e} relative"
    );
    let pts =
        cyclik::paths::read_waypoints3(std::path::Path::new(&root("data/panda-waypoints.csv")))
            .unwrap();
    let last = nums(a["trajectory"].as_array().unwrap().last().unwrap());
    let x = 1 + 3 * 7;
    let off = (0..3)
        .map(|d| (last[x + d] - pts[0][d]).powi(2))
        .sum::<f64>()
        .sqrt();
    assert!(
        off <= 10.0 * SPLINE_TOL * REACH,
        "the tip ends {off:e} m off the path"
    );
}

#[test]
fn waypoints_of_the_wrong_dimension_are_refused() {
    let flat = tmp("flat.csv");
    std::fs::write(&flat, "x,y\n0.35,0\n0.40,0.05\n0.45,0\n").unwrap();
    let space = tmp("space.csv");
    std::fs::write(&space, "# a loop\n5,0,0\n6,1,0.5\n7,0,0\n").unwrap();
    let urdf = root("data/robots/panda.urdf");
    refused(
        &[
            "solve",
            "--robot",
            &urdf,
            "--tip",
            "panda_hand_tcp",
            "--waypoints",
            flat.to_str().unwrap(),
        ],
        &["flat.csv", "line 1", "2 columns", "x,y,z"],
    );
    refused(
        &["solve", "--waypoints", space.to_str().unwrap()],
        &[
            "space.csv",
            "line 2",
            "3 columns",
            "planar arm needs x,y",
            "--robot",
        ],
    );
    // a robot takes one task in space, and the normal is a plane's
    let file = root("data/panda-waypoints.toml");
    refused(
        &["solve", "--problem", &file, "--normal", "0,0,1"],
        &["normal", "omit normal"],
    );
    refused(
        &["solve", "--ellipse3", "0.4,0,0.45,0.05,0.03"],
        &["ellipse3", "need a robot"],
    );
    refused(
        &[
            "solve",
            "--problem",
            &root("data/panda-circle.toml"),
            "--ellipse3",
            "0.4,0,0.45,0.05",
        ],
        &["ellipse3", "CX,CY,CZ,A,B"],
    );
}

/// The start posture the Panda finds on the circle's start from the ready
/// posture, with its last joint (the flange, whose axis runs through the
/// tool centre point) turned to 3 rad, past its upper limit 2.8973: the tip
/// does not move, so the posture stays on the path and projection keeps it.
fn q0_past_joint7() -> String {
    let v = json(&[
        "solve",
        "--problem",
        &root("data/panda-circle.toml"),
        "--method",
        "newton",
        "--json",
    ]);
    let mut q = nums(&v["q0"]);
    q[6] = 3.0;
    q.iter()
        .map(|x| x.to_string())
        .collect::<Vec<_>>()
        .join(",")
}

#[test]
fn a_start_outside_the_joint_limits_is_refused_unless_allowed() {
    let file = root("data/panda-circle.toml");
    let q0 = q0_past_joint7();
    let limits = ["panda_joint7", "at 3,", "[-2.8973, 2.8973]"];
    let mut refusal = limits.to_vec();
    refusal.push("--allow-outside-limits");
    refused(&["solve", "--problem", &file, "--q0", &q0], &refusal);
    // from a seed past the limit the found posture is past it too
    refused(
        &[
            "periodic",
            "--problem",
            &file,
            "--seed",
            "0,-0.785398,0,-2.356194,0,1.570796,3.0",
        ],
        &[
            "found from the seed",
            "panda_joint7",
            "allow_outside_limits",
        ],
    );
    // allowed: one line of warning, and the run goes on from there
    let (v, err) = json_and_stderr(&[
        "solve",
        "--problem",
        &file,
        "--q0",
        &q0,
        "--allow-outside-limits",
        "--method",
        "newton",
        "--json",
    ]);
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.starts_with("cyclik: warning: "), "{err}");
    for needle in limits {
        assert!(err.contains(needle), "'{err}' lacks '{needle}'");
    }
    assert_eq!(v["converged"], Value::Bool(true));
    // the JSON carries the same line (a batch line too, whose stderr has no
    // line number)
    assert_eq!(
        v["warnings"],
        serde_json::json!([err.trim_end().strip_prefix("cyclik: warning: ").unwrap()])
    );
    assert_eq!(nums(&v["q0"])[6], 3.0, "the posture as given");
    assert!(v["max_limit_violation"].as_f64().unwrap() >= 3.0 - 2.8973);
    // the problem-file key does the same
    let allowed = tmp("allowed.toml");
    let text = std::fs::read_to_string(&file)
        .unwrap()
        .replace("robots/panda.urdf", &root("data/robots/panda.urdf"));
    std::fs::write(
        &allowed,
        format!("{text}allow_outside_limits = true\nq0 = [{q0}]\n"),
    )
    .unwrap();
    let (d, err) = json_and_stderr(&[
        "drift",
        "--problem",
        allowed.to_str().unwrap(),
        "--cycles",
        "1",
        "--json",
    ]);
    assert!(
        err.contains("warning") && err.contains("panda_joint7"),
        "{err}"
    );
    assert_eq!(nums(&d["drift"]).len(), 1);
    assert!(d["warnings"][0].as_str().unwrap().contains("panda_joint7"));
    // in a batch: each line's own warnings, none where there are none
    let input = tmp("warn-in.jsonl");
    let output = tmp("warn-out.jsonl");
    let line = |problem: &str| {
        format!("{{\"command\":\"sweep\",\"problem\":\"{problem}\",\"samples\":2}}\n")
    };
    std::fs::write(&input, line(allowed.to_str().unwrap()) + &line(&file)).unwrap();
    crate::common::ok(&[
        "batch",
        "--in",
        input.to_str().unwrap(),
        "--out",
        output.to_str().unwrap(),
    ]);
    let lines: Vec<Value> = std::fs::read_to_string(&output)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert!(
        lines[0]["warnings"][0]
            .as_str()
            .unwrap()
            .contains("panda_joint7"),
        "{}",
        lines[0]
    );
    assert_eq!(lines[1]["warnings"], serde_json::json!([]), "{}", lines[1]);
}

/// The torch of issue 27 on the Panda's hand, tilted: `--tcp` (origin and
/// rotation vector) against the same tool as a URDF link on a fixed joint.
#[test]
fn a_tool_frame_solves_as_the_same_tool_written_into_the_urdf() {
    let (xyz, rpy) = ([0.01, -0.02, 0.15], [0.1, 0.5, -0.2]);
    let r = cyclik_kinematics::Placement::from_xyz_rpy(xyz, rpy).rotation;
    let w = cyclik_kinematics::log_so3(&r);
    let tcp = format!(
        "{},{},{},{},{},{}",
        xyz[0], xyz[1], xyz[2], w[0], w[1], w[2]
    );
    let panda = std::fs::read_to_string(root("data/robots/panda.urdf")).unwrap();
    let mount = format!(
        r#"<link name="torch"/><joint name="torch_mount" type="fixed"><parent link="panda_hand"/><child link="torch"/><origin xyz="{} {} {}" rpy="{} {} {}"/></joint></robot>"#,
        xyz[0], xyz[1], xyz[2], rpy[0], rpy[1], rpy[2]
    );
    let urdf = tmp("panda-torch.urdf");
    std::fs::write(&urdf, panda.replace("</robot>", &mount)).unwrap();
    let common = [
        "--problem",
        &root("data/panda-circle.toml"),
        "--circle3",
        "0.45,0,0.35,0.05",
        "--method",
        "newton",
        "--trajectory",
        "-",
        "--json",
    ];
    let run = |extra: &[&str]| {
        let mut args = vec!["solve"];
        args.extend(common);
        args.extend(extra);
        json(&args)
    };
    let by_tcp = run(&["--tip", "panda_hand", "--tcp", &tcp]);
    let by_link = run(&["--robot", urdf.to_str().unwrap(), "--tip", "torch"]);
    let bare = run(&["--tip", "panda_hand"]);
    for v in [&by_tcp, &by_link, &bare] {
        assert_eq!(v["converged"], true, "{v}");
    }
    // the same motion to a few integrator tolerances; another without the tool
    let (a, b) = (
        by_tcp["cost"].as_f64().unwrap(),
        by_link["cost"].as_f64().unwrap(),
    );
    assert!(
        (a - b).abs() <= 100.0 * TOL * a,
        "cost {a} by --tcp, {b} by the URDF"
    );
    let (ma, mb) = (nums(&by_tcp["mu"])[0], nums(&by_link["mu"])[0]);
    assert!(
        (ma - mb).abs() <= 100.0 * TOL * ma.abs().max(1.0),
        "mu {ma} against {mb}"
    );
    assert!((bare["cost"].as_f64().unwrap() - a).abs() > 1e-3 * a);
    // the trajectory's task columns are the tool point's: on the circle
    let c = [0.45, 0.0, 0.35];
    follows(
        &by_tcp,
        |t| {
            let phase = TAU * t;
            [c[0] - 0.05 * phase.cos(), c[1] - 0.05 * phase.sin(), c[2]]
        },
        tip_tolerance(&by_tcp, TOL),
    );
}

#[test]
fn a_tool_frame_of_other_than_six_finite_numbers_is_refused() {
    let panda = root("data/panda-circle.toml");
    refused(
        &["solve", "--problem", &panda, "--tcp", "0,0,0.1"],
        &["tcp", "six finite numbers"],
    );
    refused(
        &["solve", "--problem", &panda, "--tcp", "0,0,0.1,0,0,inf"],
        &["tcp", "not finite"],
    );
    refused(&["solve", "--tcp", "0,0,0.1,0,0,0"], &["tcp need a robot"]);
}

/// A periodic motion of the Panda as a ROS 2 trajectory in JSON: the URDF's
/// joint names and base link, and no step at the seams (no warning).
#[test]
fn a_periodic_panda_motion_goes_to_a_controller_without_a_step() {
    let file = tmp("panda.json");
    let (v, err) = json_and_stderr(&[
        "periodic",
        "--problem",
        &root("data/panda-circle.toml"),
        "--trajectory",
        file.to_str().unwrap(),
        "--trajectory-cycles",
        "2",
        "--json",
    ]);
    assert!(err.is_empty(), "{err}");
    assert_eq!(v["converged"], true);
    let msg: cyclik::sampling::JointTrajectory =
        serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
    let names: Vec<String> = (1..=7).map(|i| format!("panda_joint{i}")).collect();
    assert_eq!(msg.joint_names, names);
    assert_eq!(msg.header.frame_id, "panda_link0");
    assert_eq!(msg.points.len(), 2 * 100 + 1);
    // the seam in the middle is the next cycle's start, at t = T; the last
    // point, q(T) and q̇(T) of the motion, meets the start it repeats to the
    // closing accuracy: no step for the controller
    assert_eq!(msg.points[100].positions, msg.points[0].positions);
    assert_eq!(msg.points[100].time_from_start.seconds(), 1.0);
    let (end, first) = (&msg.points[200], &msg.points[0]);
    assert_eq!(end.time_from_start.seconds(), 2.0);
    let gap = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    };
    assert!(gap(&end.positions, &first.positions) < 1e3 * TOL);
    assert!(gap(&end.velocities, &first.velocities) < 1e3 * TOL);
    // and it is the end, not the start again
    assert_ne!(end.positions, first.positions);
}
