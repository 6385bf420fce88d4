//! The options of real cells as a user meets them: what `--start-at-tool`
//! places (an ellipse, waypoints), a tool axis other than z, orientations
//! that repeat or turn too far, and the combinations that are refused, each
//! in one line.

use super::{data, json, num, ok};
use crate::common::{cyclik, nums, refused, tmp};

const UR5_Q0: &str = "0.2,-1.3,1.7,-1.9,-1.4,0.3";
const PANDA_Q0: &str = "0,-0.785398,0,-2.356194,0.5,1.570796,0.785398";

fn solve(args: &[&str]) -> serde_json::Value {
    let mut all = vec!["solve", "--method", "newton", "--tol", "1e-12", "--json"];
    all.extend_from_slice(args);
    let out = cyclik(&all);
    ok(&out);
    json(&out)
}

fn same(a: &serde_json::Value, b: &serde_json::Value, tol: f64) {
    let (qa, qb) = (nums(&a["qd0"]), nums(&b["qd0"]));
    for (x, y) in qa.iter().zip(&qb) {
        assert!((x - y).abs() <= tol, "qd0 {qa:?} vs {qb:?}");
    }
    let (ca, cb) = (num(a, "cost"), num(b, "cost"));
    assert!((ca - cb).abs() <= tol * cb, "cost {ca} vs {cb}");
}

/// `--start-at-tool` puts an ellipse's start c − A u and the first waypoint
/// at the tool point of q0: the same motion as the ellipse with that centre
/// and the waypoints moved there by hand, to the bit.
#[test]
fn start_at_tool_places_an_ellipse_and_waypoints() {
    let urdf = data("robots/panda.urdf");
    let base = [
        "--robot",
        &urdf,
        "--tip",
        "panda_hand_tcp",
        "--q0",
        PANDA_Q0,
    ];
    let inspect = cyclik(&[
        "inspect",
        "--robot",
        &urdf,
        "--tip",
        "panda_hand_tcp",
        "--q",
        PANDA_Q0,
        "--json",
    ]);
    ok(&inspect);
    let p = nums(&json(&inspect)["position"]);
    // the ellipse: u = x̂ for the default normal, so c = p + A x̂
    let placed = solve(&[&base[..], &["--ellipse3", "0.06,0.03", "--start-at-tool"]].concat());
    let centre = format!("{},{},{},0.06,0.03", p[0] + 0.06, p[1], p[2]);
    let given = solve(&[&base[..], &["--ellipse3", &centre]].concat());
    same(&placed, &given, 1e-12);
    // waypoints: shifted so that the first is the tool point
    let loop_at = |o: [f64; 3]| {
        let pts = [
            [0.0, 0.0, 0.0],
            [0.04, 0.02, 0.01],
            [0.06, 0.0, 0.0],
            [0.03, -0.03, -0.01],
        ];
        let mut text = String::from("x,y,z\n");
        for q in pts {
            text.push_str(&format!(
                "{},{},{}\n",
                o[0] + q[0],
                o[1] + q[1],
                o[2] + q[2]
            ));
        }
        text
    };
    let far = tmp("cells", "far.csv");
    std::fs::write(&far, loop_at([1.0, -2.0, 3.0])).unwrap();
    let here = tmp("cells", "here.csv");
    std::fs::write(&here, loop_at([p[0], p[1], p[2]])).unwrap();
    let placed = solve(
        &[
            &base[..],
            &["--waypoints", far.to_str().unwrap(), "--start-at-tool"],
        ]
        .concat(),
    );
    let given = solve(&[&base[..], &["--waypoints", here.to_str().unwrap()]].concat());
    same(&placed, &given, 1e-9);
}

/// `--tool-axis 1,0,0` is the default z axis of a tool frame turned by a
/// quarter turn about its y axis (which takes z to x): the same physical
/// axis, the same closed motion.
#[test]
fn a_tool_axis_other_than_z_is_the_z_axis_of_a_turned_tool_frame() {
    use cyclik_kinematics::{exp_so3, log_so3, vec3};
    let urdf = data("robots/ur5.urdf");
    let tcp = [0.0, 0.0, 0.15, 0.0, 0.5, 0.0];
    let turned = log_so3(&vec3::mul_mm(
        &exp_so3(&[tcp[3], tcp[4], tcp[5]]),
        &exp_so3(&[0.0, std::f64::consts::FRAC_PI_2, 0.0]),
    ));
    let list = |r: [f64; 3]| format!("0,0,0.15,{},{},{}", r[0], r[1], r[2]);
    let run = |tcp: &str, axis: &[&str]| {
        let mut args = vec![
            "--robot",
            &urdf,
            "--tip",
            "tool0",
            "--tcp",
            tcp,
            "--task-space",
            "axis",
            "--circle3",
            "0.05",
            "--start-at-tool",
            "--q0",
            UR5_Q0,
        ];
        args.extend_from_slice(axis);
        solve(&args)
    };
    let x = run(&list([tcp[3], tcp[4], tcp[5]]), &["--tool-axis", "1,0,0"]);
    let z = run(&list(turned), &[]);
    assert_eq!(x["converged"], serde_json::Value::Bool(true));
    same(&x, &z, 1e-9);
}

/// Consecutive waypoints may share an orientation (the position moves, the
/// tool stays): the loop is solved.
#[test]
fn waypoints_may_hold_an_orientation_while_they_move() {
    let urdf = data("robots/panda.urdf");
    let file = tmp("cells", "hold.csv");
    // the first waypoint's orientation is that of the Panda's start posture
    let inspect = cyclik(&[
        "inspect",
        "--robot",
        &urdf,
        "--tip",
        "panda_hand_tcp",
        "--q",
        PANDA_Q0,
        "--json",
    ]);
    let v = json(&inspect);
    let p = nums(&v["position"]);
    let rot: Vec<Vec<f64>> = v["rotation"].as_array().unwrap().iter().map(nums).collect();
    let m = [
        [rot[0][0], rot[0][1], rot[0][2]],
        [rot[1][0], rot[1][1], rot[1][2]],
        [rot[2][0], rot[2][1], rot[2][2]],
    ];
    let w = cyclik_kinematics::log_so3(&m);
    let row = |d: [f64; 3], o: [f64; 3]| {
        format!(
            "{},{},{},{},{},{}\n",
            p[0] + d[0],
            p[1] + d[1],
            p[2] + d[2],
            o[0],
            o[1],
            o[2]
        )
    };
    let tilted = [w[0] + 0.1, w[1], w[2]];
    let text = [
        row([0.0, 0.0, 0.0], w),
        row([0.03, 0.02, 0.0], w),
        row([0.05, 0.0, 0.0], tilted),
        row([0.03, -0.02, 0.0], tilted),
    ]
    .concat();
    std::fs::write(&file, format!("x,y,z,rx,ry,rz\n{text}")).unwrap();
    let v = solve(&[
        "--robot",
        &urdf,
        "--tip",
        "panda_hand_tcp",
        "--q0",
        PANDA_Q0,
        "--waypoints",
        file.to_str().unwrap(),
    ]);
    assert_eq!(v["converged"], serde_json::Value::Bool(true));
}

#[test]
fn the_options_of_cells_refuse_what_they_cannot_do_in_one_line() {
    let ur5 = data("robots/ur5.urdf");
    let panda = data("robots/panda.urdf");
    let six = tmp("cells", "six.csv");
    std::fs::write(
        &six,
        "x,y,z,rx,ry,rz\n0.3,0.1,0.5,3,0,0\n0.35,0.12,0.5,3,0.1,0\n0.3,0.15,0.5,3,0,0.1\n",
    )
    .unwrap();
    let six = six.to_str().unwrap();
    let turn = tmp("cells", "turn.csv");
    std::fs::write(
        &turn,
        "x,y,z,rx,ry,rz\n0.3,0.1,0.5,0,0,0\n0.35,0.12,0.5,0,0,3.141592653589793\n0.3,0.15,0.5,0,0,0.1\n",
    )
    .unwrap();
    let base = |robot: &str| -> Vec<String> {
        let tip = if robot.contains("ur5") {
            "tool0"
        } else {
            "panda_hand_tcp"
        };
        ["solve", "--robot", robot, "--tip", tip]
            .iter()
            .map(|s| s.to_string())
            .collect()
    };
    let with = |b: Vec<String>, more: &[&str]| {
        let mut v = b;
        v.extend(more.iter().map(|s| s.to_string()));
        v
    };
    let check = |args: Vec<String>, needles: &[&str]| {
        let a: Vec<&str> = args.iter().map(String::as_str).collect();
        refused(&a, needles);
    };
    // six columns follow an orientation: a pose task's
    check(
        with(
            base(&panda),
            &["--task-space", "position", "--waypoints", six],
        ),
        &["six columns", "position", "task_space pose"],
    );
    check(
        with(base(&ur5), &["--task-space", "axis", "--waypoints", six]),
        &["six columns", "tool-axis"],
    );
    // a turn of π from the first waypoint's orientation
    check(
        with(base(&panda), &["--waypoints", turn.to_str().unwrap()]),
        &["waypoint 2", "turns", "rad"],
    );
    // start_at_tool shifts positions, not orientations
    check(
        with(base(&panda), &["--waypoints", six, "--start-at-tool"]),
        &["start_at_tool", "orientations"],
    );
    // a circle3 of one number needs start_at_tool; a centre with it is refused
    check(
        with(base(&panda), &["--circle3", "0.05"]),
        &["circle3", "CX,CY,CZ,R", "start_at_tool"],
    );
    check(
        with(
            base(&panda),
            &["--circle3", "0.4,0,0.45,0.05", "--start-at-tool"],
        ),
        &["circle3", "(1 number)", "no centre"],
    );
    // a tool axis of zeros, and one without the axis task
    check(
        with(
            base(&ur5),
            &[
                "--task-space",
                "axis",
                "--tool-axis",
                "0,0,0",
                "--circle3",
                "0.05",
                "--start-at-tool",
            ],
        ),
        &["tool_axis", "(0, 0, 0)", "not all 0"],
    );
    check(
        with(
            base(&ur5),
            &[
                "--tool-axis",
                "1,0,0",
                "--circle3",
                "0.05",
                "--start-at-tool",
            ],
        ),
        &["tool_axis", "task_space axis"],
    );
    // a planar arm has no tool point to start at
    refused(&["solve", "--start-at-tool"], &["robot"]);
}
