//! Spatial arms from the command line: the Franka Panda of data/robots
//! drawing a circle with its orientation held (data/panda-circle.toml).

use crate::common::{json, nums, refused, root, rotation_offset};
use serde_json::Value;

#[test]
fn the_panda_draws_its_circle_and_comes_back() {
    let file = root("data/panda-circle.toml");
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
        "50",
    ]);
    assert_eq!(v["converged"], Value::Bool(true));
    assert!(v["h"].as_f64().unwrap() < 1e-20, "{}", v["h"]);
    assert_eq!(v["winding"], Value::Null);
    assert_eq!(v["max_limit_violation"].as_f64(), Some(0.0));
    assert_eq!(
        nums(&v["mu"]).len(),
        1,
        "7 joints, a 6-D pose: redundancy 1"
    );
    // the tip on the circle, the orientation held, at every sample
    let cols: Vec<String> = v["trajectory_columns"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_str().unwrap().to_string())
        .collect();
    let x = cols.iter().position(|c| c == "x1").unwrap();
    let rows = v["trajectory"].as_array().unwrap();
    let first = nums(&rows[0]);
    for r in rows {
        let r = nums(r);
        let t = r[0];
        let (s, c) = (std::f64::consts::TAU * t).sin_cos();
        let want = [0.40 - 0.05 * c, -0.05 * s, 0.45];
        for k in 0..3 {
            assert!(
                (r[x + k] - want[k]).abs() < 1e-8,
                "t {t}: x{} {} vs {}",
                k + 1,
                r[x + k],
                want[k]
            );
        }
        let off = rotation_offset(&r, &first, x);
        assert!(off < 1e-8, "t {t}: the orientation moved by {off:e}");
    }
    // the gradient search finds the same extremal
    let g = json(&["solve", "--problem", &file, "--json"]);
    assert!((nums(&g["mu"])[0] - nums(&v["mu"])[0]).abs() < 1e-6);
}

#[test]
fn position_and_kinetic_variants_converge() {
    let file = root("data/panda-circle.toml");
    let p = json(&[
        "solve",
        "--problem",
        &file,
        "--task-space",
        "position",
        "--method",
        "newton",
        "--json",
    ]);
    assert_eq!(p["converged"], Value::Bool(true));
    assert_eq!(
        nums(&p["mu"]).len(),
        4,
        "a 3-D position task leaves 4 redundant joints"
    );
    let k = json(&[
        "solve",
        "--problem",
        &file,
        "--cost",
        "kinetic",
        "--method",
        "newton",
        "--json",
    ]);
    assert_eq!(k["converged"], Value::Bool(true));
    assert_eq!(k["cost_kind"], "kinetic");
    assert!(
        k["h"].as_f64().unwrap() <= 1e-14,
        "the default H tolerance 1e6·tol²"
    );
}

#[test]
fn resolved_rate_drifts_where_the_periodic_motion_closes() {
    let file = root("data/panda-circle.toml");
    let d = nums(&json(&["drift", "--problem", &file, "--cycles", "10", "--json"])["drift"]);
    assert!(
        d[0] > 1e-3,
        "one cycle of resolved-rate control drifts: {}",
        d[0]
    );
    assert!(d[9] > 5.0 * d[0], "and it keeps drifting: {d:?}");
    let p = json(&["periodic", "--problem", &file, "--json"]);
    assert_eq!(p["converged"], Value::Bool(true));
    assert!(p["qd_mismatch_norm"].as_f64().unwrap() < 1e-8);
}

#[test]
fn inspect_gives_pinocchios_numbers() {
    let text =
        std::fs::read_to_string(root("crates/cyclik-urdf/tests/fixtures/pinocchio.json")).unwrap();
    let fx: Value = serde_json::from_str(&text).unwrap();
    let panda = fx["robots"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["urdf"].as_str().unwrap().contains("panda"))
        .unwrap();
    let s = &panda["states"][0];
    let join = |v: &Value| {
        nums(v)
            .iter()
            .map(|x| x.to_string())
            .collect::<Vec<_>>()
            .join(",")
    };
    let q = join(&s["q"]);
    let qd = join(&s["qd"]);
    let urdf = root("data/robots/panda.urdf");
    let tip = panda["tip"].as_str().unwrap();
    let v = json(&[
        "inspect", "--robot", &urdf, "--tip", tip, "--q", &q, "--qd", &qd, "--json",
    ]);
    for key in ["jacobian", "mass_matrix"] {
        let (a, b) = (v[key].as_array().unwrap(), s[key].as_array().unwrap());
        assert_eq!(a.len(), b.len(), "{key}");
        for (ra, rb) in a.iter().zip(b) {
            for (x, y) in nums(ra).iter().zip(nums(rb)) {
                assert!(
                    (x - y).abs() < 1e-12 * y.abs().max(1.0),
                    "{key}: {x} vs {y}"
                );
            }
        }
    }
    for key in ["position", "jdot_qd", "coriolis", "gravity"] {
        for (x, y) in nums(&v[key]).iter().zip(nums(&s[key])) {
            assert!(
                (x - y).abs() < 1e-12 * y.abs().max(1.0),
                "{key}: {x} vs {y}"
            );
        }
    }
    // planar arms: position [2], rotation null, m = 2
    let p = json(&["inspect", "--q", "0.3,-0.5,0.2", "--json"]);
    assert_eq!(p["rotation"], Value::Null);
    assert_eq!(nums(&p["position"]).len(), 2);
    assert_eq!(p["jacobian"].as_array().unwrap().len(), 2);
    assert_eq!((&p["base"], &p["tip"]), (&Value::Null, &Value::Null));
    assert_eq!(p["limits"], serde_json::json!([null, null, null]));
    // the chain and its limits (the URDF's, panda_joint4's [-3.0718, -0.0698])
    assert_eq!(v["base"], "panda_link0");
    assert_eq!(v["tip"], tip);
    let j4 = nums(&v["limits"][3]);
    assert!(
        (j4[0] + 3.0718).abs() < 1e-9 && (j4[1] + 0.0698).abs() < 1e-9,
        "{j4:?}"
    );
}

/// inspect's human output is a table of the chain, not indented JSON; it
/// asks for a missing posture by the joints' names and refuses a flag of a
/// problem's task or start, naming it.
#[test]
fn inspect_reads_as_a_table_and_takes_only_the_arm() {
    let urdf = root("data/robots/panda.urdf");
    let out = crate::common::ok(&[
        "inspect",
        "--robot",
        &urdf,
        "--tip",
        "panda_hand_tcp",
        "--q",
        "0,0,0,-1.5,0,1.5,0",
    ]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.starts_with("cyclik inspect: panda_link0 -> panda_hand_tcp, 7 joints"),
        "{text}"
    );
    assert!(text.contains("(-3.0718, -0.0698)"), "{text}");
    assert!(text.contains("M(q) (7x7)"), "{text}");
    assert!(!text.contains('{'), "not JSON: {text}");
    assert!(text.lines().count() < 40, "{text}");
    refused(
        &["inspect", "--robot", &urdf, "--tip", "panda_hand_tcp"],
        &["--q Q1,...,Q7", "panda_joint7"],
    );
    refused(
        &["inspect", "--q0", "1,2,3", "--q", "0,0,0"],
        &["--q0", "drop it"],
    );
    let limits = ["--lower=-1,-1,-1,-1,-1,-1,-1", "--upper=1,1,1,1,1,1,1"];
    refused(
        &[
            &[
                "inspect",
                "--robot",
                &urdf,
                "--tip",
                "panda_hand_tcp",
                "--q",
                "0,0,0,-1,0,1,0",
            ][..],
            &limits[..],
        ]
        .concat(),
        &["--lower", "URDF"],
    );
    // a problem file's task is that problem's: its arm is inspected
    let file = root("data/panda-circle.toml");
    json(&[
        "inspect",
        "--problem",
        &file,
        "--q",
        "0,0,0,-1.5,0,1.5,0",
        "--json",
    ]);
}

#[test]
fn bad_spatial_input_is_one_line_and_exit_2() {
    let urdf = root("data/robots/panda.urdf");
    refused(
        &["solve", "--robot", &urdf, "--circle3", "0.4,0,0.45,0.05"],
        &["panda_hand_tcp"],
    );
    refused(
        &[
            "solve",
            "--robot",
            &urdf,
            "--tip",
            "nowhere",
            "--circle3",
            "0.4,0,0.45,0.05",
        ],
        &["nowhere"],
    );
    refused(
        &[
            "solve",
            "--robot",
            "/nonexistent/arm.urdf",
            "--circle3",
            "0.4,0,0.45,0.05",
        ],
        &["arm.urdf"],
    );
    refused(
        &[
            "solve",
            "--robot",
            &urdf,
            "--tip",
            "panda_hand_tcp",
            "--circle",
            "6,0,1",
        ],
        &["circle3"],
    );
    refused(
        &["solve", "--circle3", "0.4,0,0.45,0.05"],
        &["need a robot"],
    );
    refused(
        &[
            "solve",
            "--robot",
            &urdf,
            "--tip",
            "panda_hand_tcp",
            "--circle3",
            "0.4,0,0.45",
        ],
        &["CX,CY,CZ,R"],
    );
    refused(
        &[
            "solve",
            "--robot",
            &urdf,
            "--tip",
            "panda_hand_tcp",
            "--circle3",
            "3,0,0.45,0.05",
        ],
        &[
            "cyclik: error: circle3: its farthest point (3.05, 0, 0.45) is 3.052 m from joint 'panda_joint1' at (0, 0, 0.333)",
            "beyond the 1.09 m the arm can ever reach from there (to tip 'panda_hand_tcp')",
            "move the path within 1.09 m of (0, 0, 0.333)",
        ],
    );
    // within that bound but out of reach holding the tool down: the seek says how close it got
    refused(
        &[
            "solve",
            "--robot",
            &urdf,
            "--tip",
            "panda_hand_tcp",
            "--circle3",
            "0.9,0,0.4,0.05",
            "--seed",
            "0,-0.785398,0,-2.356194,0,1.570796,0.785398",
        ],
        &[
            "cyclik: error: seed: from the seed (0, -0.785398, 0, -2.356194, 0, 1.570796, 0.785398) no posture puts the tip on the path's start (0.85, 0, 0.4)",
            "the closest reached is 0.",
            " m from it and 0.",
            " rad from the held orientation",
            "give another seed (--seed), or move the path within reach",
        ],
    );
}

#[test]
fn extremals_on_a_robot_search_the_velocity_limited_range() {
    // the manipulability at the Panda's start (w = 0.08) is no scale for μ:
    // its kinetic extremal lies at 0.31, which [−w, w] missed (exit 1)
    let problem = root("data/panda-circle.toml");
    let v = json(&[
        "extremals",
        "--problem",
        &problem,
        "--cost",
        "kinetic",
        "--samples",
        "101",
        "--json",
    ]);
    assert_eq!(v["mu_range_source"], "velocity_limits");
    let range = nums(&v["mu_range"]);
    assert!(range[0] < -1.0 && range[1] > 1.0, "{range:?}");
    let s = json(&[
        "solve",
        "--problem",
        &problem,
        "--cost",
        "kinetic",
        "--method",
        "newton",
        "--json",
    ]);
    let mu = s["mu"][0].as_f64().unwrap();
    let found: Vec<f64> = v["extremals"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["mu"][0].as_f64().unwrap())
        .collect();
    // Nᵀe is flat there (slope ~1e-4): the two integrators' zeros differ by 4e-8
    assert!(
        found.iter().any(|m| (m - mu).abs() < 1e-6),
        "Newton's {mu} not among {found:?}"
    );
    let narrow = crate::common::cyclik(&[
        "extremals",
        "--problem",
        &problem,
        "--cost",
        "kinetic",
        "--mu-min",
        "-0.0796",
        "--mu-max",
        "0.0796",
        "--samples",
        "41",
    ]);
    assert_eq!(narrow.status.code(), Some(1));
    // a planar arm keeps the paper's [−w, w]
    let v = json(&["extremals", "--samples", "21", "--json"]);
    assert_eq!(v["mu_range_source"], "manipulability");
}
