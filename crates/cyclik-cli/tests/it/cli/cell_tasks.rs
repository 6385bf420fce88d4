//! The tasks of real cells against an independent reference on Pinocchio
//! (scripts/pinocchio_tasks.py wrote tests/fixtures/pinocchio_tasks.json):
//! a UR5 on a tool-axis task with a tilted torch as its tool frame, a Panda
//! following a waypoint loop whose orientation tilts, and the Panda's
//! circle under a weighted velocity cost. The reference integrates the
//! Euler–Lagrange equation q̈ = W⁻¹Jᵀ(JW⁻¹Jᵀ)⁻¹(ẍ − J̇q̇) with SciPy's
//! DOP853 at rtol 1e-13 (its roots move by under 1e-13 at 2.5e-14); here
//! cyclik solves at tol 1e-12, whose errors in q̇(0), q(T/2) and the cost
//! stay near 1e-10, so 1e-8 leaves a hundredfold margin and still catches
//! any wrong row, basis or rate (those move the results by 1e-4 and more).

use super::{data, json, num, ok};
use crate::common::{cyclik, nums};
use serde_json::Value;

fn fixture() -> Value {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/pinocchio_tasks.json"
    );
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn list(v: &Value) -> String {
    nums(v)
        .iter()
        .map(|x| format!("{x:e}"))
        .collect::<Vec<_>>()
        .join(",")
}

fn close(what: &str, got: &[f64], want: &[f64], tol: f64) {
    assert_eq!(got.len(), want.len(), "{what}");
    for (k, (g, w)) in got.iter().zip(want).enumerate() {
        assert!(
            (g - w).abs() <= tol,
            "{what}[{k}]: {g} vs the reference {w}"
        );
    }
}

/// The command line's solve of a reference problem agrees with its root.
fn agrees(problem: &Value, task: &[String]) {
    let q0 = list(&problem["q0"]);
    let mut args: Vec<String> = [
        "solve",
        "--robot",
        &data(
            problem["urdf"]
                .as_str()
                .unwrap()
                .trim_start_matches("data/"),
        ),
        "--tip",
        problem["tip"].as_str().unwrap(),
        "--q0",
        &q0,
        "--tol",
        "1e-12",
        "--method",
        "newton",
        "--trajectory",
        "-",
        "--rate",
        "2",
        "--json",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    args.extend_from_slice(task);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let out = cyclik(&args);
    ok(&out);
    let v = json(&out);
    let root = &problem["roots"][0];
    let name = problem["name"].as_str().unwrap();
    assert_eq!(problem["roots"].as_array().unwrap().len(), 1, "{name}");
    let (cost, want) = (num(&v, "cost"), num(root, "cost"));
    assert!(
        (cost - want).abs() <= 1e-8 * want,
        "{name}: cost {cost} vs the reference {want}"
    );
    close(
        &format!("{name} qd0"),
        &nums(&v["qd0"]),
        &nums(&root["qd0"]),
        1e-8,
    );
    // rows t, q…, q̇…, … at t = 0, T/2, T
    let n = nums(&problem["q0"]).len();
    let half = nums(&v["trajectory"][1]);
    assert_eq!(half[0], 0.5);
    close(
        &format!("{name} q(T/2)"),
        &half[1..=n],
        &nums(&root["q_half"]),
        1e-8,
    );
}

#[test]
fn a_ur5_torch_on_a_tool_axis_task_agrees_with_pinocchio() {
    let f = fixture();
    let p = &f["problems"][0];
    assert_eq!(p["name"], "ur5_axis");
    let c = nums(&p["path"]["center"]);
    let r = num(&p["path"], "radius");
    let task = [
        "--tcp".to_string(),
        list(&p["tcp"]),
        "--task-space".into(),
        "axis".into(),
        "--circle3".into(),
        format!("{},{},{},{r}", c[0], c[1], c[2]),
    ];
    agrees(p, &task);
    // the same circle placed by --start-at-tool: the tool point of q0 is its start
    let placed = [
        "--tcp".to_string(),
        list(&p["tcp"]),
        "--task-space".into(),
        "axis".into(),
        "--circle3".into(),
        format!("{r}"),
        "--start-at-tool".into(),
    ];
    agrees(p, &placed);
}

#[test]
fn a_panda_following_a_tilting_waypoint_loop_agrees_with_pinocchio() {
    let f = fixture();
    let p = &f["problems"][1];
    assert_eq!(p["name"], "panda_tilt_waypoints");
    let task = [
        "--waypoints".to_string(),
        data(
            p["path"]["file"]
                .as_str()
                .unwrap()
                .trim_start_matches("data/"),
        ),
    ];
    agrees(p, &task);
}

#[test]
fn a_weighted_velocity_cost_agrees_with_pinocchio() {
    let f = fixture();
    let p = &f["problems"][2];
    assert_eq!(p["name"], "panda_weighted");
    let c = nums(&p["path"]["center"]);
    let task = [
        "--circle3".to_string(),
        format!("{},{},{},{}", c[0], c[1], c[2], num(&p["path"], "radius")),
        "--weights".into(),
        list(&p["weights"]),
    ];
    agrees(p, &task);
}

/// `inspect --task-space axis` at ten states: the tool point, the five rows
/// of J (e1, e2 from the axis where it points at that state) and J̇q̇, to
/// round-off (1e-12: the entries are of order 1, the operations a few
/// hundred).
#[test]
fn the_tool_axis_rows_agree_with_pinocchio() {
    let f = fixture();
    let k = &f["ur5_axis_kinematics"];
    let urdf = data(k["urdf"].as_str().unwrap().trim_start_matches("data/"));
    for s in k["states"].as_array().unwrap() {
        let out = cyclik(&[
            "inspect",
            "--robot",
            &urdf,
            "--tip",
            k["tip"].as_str().unwrap(),
            "--tcp",
            &list(&k["tcp"]),
            "--task-space",
            "axis",
            "--q",
            &list(&s["q"]),
            "--qd",
            &list(&s["qd"]),
            "--json",
        ]);
        ok(&out);
        let v = json(&out);
        close(
            "position",
            &nums(&v["position"]),
            &nums(&s["position"]),
            1e-12,
        );
        let rows = v["jacobian"].as_array().unwrap();
        assert_eq!(rows.len(), 5);
        for (i, row) in rows.iter().enumerate() {
            close(
                &format!("J row {i}"),
                &nums(row),
                &nums(&s["jacobian"][i]),
                1e-12,
            );
        }
        close("J̇q̇", &nums(&v["jdot_qd"]), &nums(&s["jdot_qd"]), 1e-12);
    }
}

/// The axis rows on another basis e1, e2 across the held axis (turned by
/// 0.3, 1.1 and 2.5 rad about it): the same closed motion (q̇(0) and cost
/// to 1e-9 at tol 1e-12), since the rows span the same constraint.
#[test]
fn the_axis_task_optimum_does_not_depend_on_the_basis_across_the_axis() {
    use cyclik::kinematics::TaskSpace;
    use cyclik::{Algorithms, AnyChain, ProblemSpec, SearchOptions, TaskSpaceKind};
    let spec = ProblemSpec {
        robot: Some(data("robots/ur5.urdf").into()),
        tip: Some("tool0".into()),
        tcp: Some(vec![0.0, 0.0, 0.15, 0.0, 0.5, 0.0]),
        task_space: Some(TaskSpaceKind::Axis),
        circle3: Some(vec![0.05]),
        start_at_tool: true,
        q0: Some(vec![0.2, -1.3, 1.7, -1.9, -1.4, 0.3]),
        tol: Some(1e-12),
        ..ProblemSpec::default()
    };
    let (p, _) = spec.build_any().unwrap();
    let solve = |p: &cyclik::SpecProblem| p.solve_newton(&[0.0], SearchOptions::default()).unwrap();
    let base = solve(&p);
    assert!(base.converged);
    for angle in [0.3, 1.1, 2.5] {
        let turned = p
            .clone()
            .map_chain(|c| match c {
                AnyChain::Spatial(s) => match s.task_space() {
                    TaskSpace::Axis(t) => {
                        AnyChain::Spatial(s.with_task(TaskSpace::Axis(t.turn_basis(angle))))
                    }
                    other => panic!("{other:?}"),
                },
                other => other,
            })
            .unwrap();
        let s = solve(&turned);
        assert!(s.converged);
        close(
            &format!("qd0 turned {angle}"),
            &s.shot.qd0,
            &base.shot.qd0,
            1e-9,
        );
        assert!((s.shot.cost - base.shot.cost).abs() < 1e-9 * base.shot.cost);
    }
}

/// data/ur5-torch-circle.toml, the README's demonstration: `periodic
/// --global` closes q and q̇ (no velocity jump at the seam) with the torch's
/// axis held (x4, x5: its deviation, within 10·tol rad) and its tip on the
/// seam (10·tol·reach) at every sample, and the free start posture costs
/// less than the fixed start's closed motion, the reference's 0.41616495
/// (README: 0.3964 against 0.4162).
#[test]
fn the_ur5_torch_demonstration_closes_with_its_axis_held() {
    let file = data("ur5-torch-circle.toml");
    let out = cyclik(&[
        "periodic",
        "--problem",
        &file,
        "--global",
        "--json",
        "--trajectory",
        "-",
        "--rate",
        "100",
    ]);
    ok(&out);
    let v = json(&out);
    assert_eq!(v["converged"], Value::Bool(true));
    let tol = 1e-10;
    let reach = 1.0;
    assert!(
        num(&v, "qd_mismatch_norm") < 10.0 * tol,
        "{}",
        v["qd_mismatch_norm"]
    );
    let f = fixture();
    let reference = num(&f["problems"][0]["roots"][0], "cost");
    let cost = num(&v, "cost");
    assert!(
        cost < reference - 0.01,
        "{cost} against the fixed start's {reference}"
    );
    assert!((cost - 0.3964).abs() < 5e-5 && (reference - 0.4162).abs() < 5e-5);
    let c = nums(&f["problems"][0]["path"]["center"]);
    let r = num(&f["problems"][0]["path"], "radius");
    let cols: Vec<&str> = v["trajectory_columns"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_str().unwrap())
        .collect();
    let x1 = cols.iter().position(|c| *c == "x1").unwrap();
    assert_eq!(cols.len(), x1 + 5, "{cols:?}");
    for row in v["trajectory"].as_array().unwrap() {
        let row = nums(row);
        let t = row[0];
        let w = std::f64::consts::TAU * t;
        let p = [c[0] - r * w.cos(), c[1] - r * w.sin(), c[2]];
        for k in 0..3 {
            assert!(
                (row[x1 + k] - p[k]).abs() < 10.0 * tol * reach,
                "t {t}: x{}",
                k + 1
            );
        }
        assert!(
            row[x1 + 3].hypot(row[x1 + 4]) < 10.0 * tol,
            "t {t}: the axis is off by {}",
            row[x1 + 3].hypot(row[x1 + 4])
        );
    }
}
