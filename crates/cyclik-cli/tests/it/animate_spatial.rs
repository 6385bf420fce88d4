//! `cyclik animate` of a robot: the Franka Panda of data/panda-circle.toml in
//! three orthographic views, alone and with the local method overlaid.

use crate::common::{cyclik, ok, root};
use cyclik::{Chain, ProblemSpec};
use serde_json::Value;
use std::path::{Path, PathBuf};

fn temp(name: &str) -> PathBuf {
    crate::common::tmp("test-views", name)
}

/// Numbers of an attribute list "a,b c,d;..." split into frames of points.
fn frames(values: &str) -> Vec<Vec<(f64, f64)>> {
    values
        .split(';')
        .map(|f| {
            f.split([' ', ','])
                .map(|v| v.parse::<f64>().unwrap())
                .collect::<Vec<_>>()
                .chunks(2)
                .map(|c| (c[0], c[1]))
                .collect()
        })
        .collect()
}

/// The value of every `attr="…"` that follows `after` in the document.
fn attributes<'a>(svg: &'a str, after: &str, attr: &str) -> Vec<&'a str> {
    svg.split(after)
        .skip(1)
        .map(|rest| {
            let start = rest.find(&format!("{attr}=\"")).unwrap() + attr.len() + 2;
            let len = rest[start..].find('"').unwrap();
            &rest[start..start + len]
        })
        .collect()
}

fn dist_to_polyline(p: (f64, f64), line: &[(f64, f64)]) -> f64 {
    line.windows(2)
        .map(|w| {
            let (a, b) = (w[0], w[1]);
            let (dx, dy) = (b.0 - a.0, b.1 - a.1);
            let t = (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / (dx * dx + dy * dy).max(1e-12))
                .clamp(0.0, 1.0);
            ((p.0 - a.0 - t * dx).powi(2) + (p.1 - a.1 - t * dy).powi(2)).sqrt()
        })
        .fold(f64::INFINITY, f64::min)
}

/// Checks what every three-view document holds and returns, per view, the
/// projected task path and the tips of every arm, frame by frame.
fn three_views(svg: &str, arms: usize) -> Vec<(Vec<(f64, f64)>, Vec<Vec<(f64, f64)>>)> {
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    // self-contained: no script, no links, no images, no external styles
    for banned in [
        "<script",
        "href",
        "<image",
        "url(",
        "@import",
        "<foreignObject",
    ] {
        assert!(!svg.contains(banned), "the document holds {banned}");
    }
    for label in ["front (x–z)", "side (y–z)", "top (x–y)"] {
        assert_eq!(svg.matches(label).count(), 1, "{label}");
    }
    assert_eq!(svg.matches("attributeName=\"points\"").count(), 3 * arms);
    // each view from its caption to the next: the task path is its first
    // 2.5-wide polyline (the tip traces come after it), then the arms' tips
    let starts: Vec<usize> = ["front (x–z)", "side (y–z)", "top (x–y)"]
        .iter()
        .map(|l| svg.find(&format!(">{l}<")).unwrap())
        .collect();
    assert!(starts.windows(2).all(|w| w[0] < w[1]), "views in order");
    (0..3)
        .map(|v| {
            // the joint strips under the views come after the last one
            let strips = svg.find("<g class=\"joint-strips\"").unwrap_or(svg.len());
            let end = starts.get(v + 1).copied().unwrap_or(strips);
            let view = &svg[starts[v]..end];
            let points = attributes(view, "<polyline", "points");
            let widths = attributes(view, "<polyline", "stroke-width");
            let i = widths.iter().position(|w| *w == "2.5").unwrap();
            let path = frames(points[i]).remove(0);
            let tips = attributes(view, "<animateTransform", "values");
            assert_eq!(tips.len(), arms, "one tip per arm in view {v}");
            let tips = tips
                .iter()
                .map(|t| frames(t).into_iter().map(|f| f[0]).collect())
                .collect();
            (path, tips)
        })
        .collect()
}

#[test]
fn the_panda_plays_in_three_views_with_its_tip_on_the_path() {
    let file = root("data/panda-circle.toml");
    let out = temp("panda.svg");
    let o = ok(&[
        "animate",
        "--problem",
        &file,
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("three views, 1 cycle,"));
    let svg = std::fs::read_to_string(&out).unwrap();
    for (v, (path, tips)) in three_views(&svg, 1).into_iter().enumerate() {
        // the tip follows the circle to 1e-8 m (the integrator's tolerance)
        // and is drawn to 0.01 px: on the projected path to 0.05 px
        assert_eq!(tips[0].len(), 97, "one period at 96 frames");
        for p in &tips[0] {
            let d = dist_to_polyline(*p, &path);
            assert!(
                d < 0.05,
                "view {v}: the tip at {p:?} is {d} px off the path"
            );
        }
    }
    std::fs::remove_file(&out).unwrap();
}

/// Under the views, one strip per joint; from a start where the free
/// optimum goes below joint 2's lower limit, the motion drawn (respect's)
/// rests joint 2 on it: its strip alone shows the band beyond the limit,
/// and its curve reaches the band's edge (to 0.05 px) without entering it.
#[test]
fn the_strips_show_joint_2_resting_on_its_limit() {
    let file = root("data/panda-circle.toml");
    let out = temp("panda-limits.svg");
    let q0 = "-2.035062817858178,-1.756772698962299,0.6056492824676742,-2.205475597673802,1.0376799413449287,0.707097607726861,-0.466279135600924";
    let o = ok(&[
        "animate",
        "--problem",
        &file,
        "--cost",
        "velocity",
        "--q0",
        q0,
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("panda_joint2"));
    let svg = std::fs::read_to_string(&out).unwrap();
    three_views(&svg, 1);
    let strips: Vec<&str> = svg.split("<g class=\"strip\">").skip(1).collect();
    assert_eq!(strips.len(), 7);
    let band = "fill=\"#f4c7c7\"";
    for (j, strip) in strips.iter().enumerate() {
        assert!(strip.contains(&format!(">panda_joint{}", j + 1)), "{j}");
        assert_eq!(strip.contains(band), j == 1, "the band of joint {}", j + 1);
    }
    let band_top: f64 = strips[1]
        .split(band)
        .next()
        .unwrap()
        .rsplit("y=\"")
        .next()
        .unwrap()[..]
        .split('"')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    let curve = attributes(strips[1], "<polyline", "points");
    let lowest = frames(curve[0])[0]
        .iter()
        .map(|p| p.1)
        .fold(f64::NEG_INFINITY, f64::max);
    assert!((lowest - band_top).abs() < 0.05, "{lowest} vs {band_top}");
    std::fs::remove_file(&out).unwrap();
}

#[test]
fn the_local_panda_drifts_beside_cyclik_which_closes() {
    let file = root("data/panda-circle.toml");
    let out = temp("compare.svg");
    ok(&[
        "animate",
        "--problem",
        &file,
        "--compare",
        "local",
        "--cycles",
        "3",
        "--out",
        out.to_str().unwrap(),
    ]);
    let svg = std::fs::read_to_string(&out).unwrap();
    let views = three_views(&svg, 2);
    assert!(svg.contains("cycle 3 of 3") && svg.contains("J⁺ẋ"));
    // the drift in the legend is `cyclik drift`'s after 3 cycles (one run
    // against three, both at tol 1e-10: far below the 3 digits shown)
    let d: Value = serde_json::from_slice(
        &ok(&["drift", "--problem", &file, "--cycles", "3", "--json"]).stdout,
    )
    .unwrap();
    let d3 = d["drift"][2].as_f64().unwrap();
    let shown = format!("drifts {d3:.3} rad in 3 cycles");
    assert!(svg.contains(&shown), "no '{shown}' in the legend");
    for (v, (path, tips)) in views.iter().enumerate() {
        // both tips on the path: resolved-rate control follows the task too
        for (arm, t) in tips.iter().enumerate() {
            assert_eq!(t.len(), 3 * 48 + 1);
            let worst = t
                .iter()
                .map(|p| dist_to_polyline(*p, path))
                .fold(0.0, f64::max);
            assert!(worst < 0.05, "view {v}, arm {arm}: tip {worst} px off");
        }
    }
    // the postures: cyclik's last frame is its first (it closes), the local
    // arm's is not; every view's points animation, cyclik then local
    let arms: Vec<_> = svg
        .split("attributeName=\"points\" values=\"")
        .skip(1)
        .map(|r| frames(&r[..r.find('"').unwrap()]))
        .collect();
    let moved = |f: &Vec<Vec<(f64, f64)>>| {
        let (a, b) = (&f[0], &f[f.len() - 1]);
        a.iter()
            .zip(b)
            .map(|(p, q)| ((p.0 - q.0).powi(2) + (p.1 - q.1).powi(2)).sqrt())
            .fold(0.0, f64::max)
    };
    let local_moved: Vec<f64> = (0..3).map(|v| moved(&arms[2 * v + 1])).collect();
    for v in 0..3 {
        assert!(
            moved(&arms[2 * v]) < 0.02,
            "view {v}: cyclik does not close"
        );
    }
    // 0.1 rad of self-motion moves the elbow by centimetres: pixels in
    // some view (which one depends on the posture)
    assert!(
        local_moved.iter().any(|m| *m > 5.0),
        "the local arm does not drift visibly: {local_moved:?}"
    );
    std::fs::remove_file(&out).unwrap();
}

#[test]
fn the_arm_is_drawn_through_the_joint_origins() {
    let spec = ProblemSpec::from_file(Path::new(&root("data/panda-circle.toml"))).unwrap();
    let (p, _) = spec.build_any().unwrap();
    let zero = [0.0; 7];
    let pts = cyclik_cli::views::chain_points(p.chain(), &zero).unwrap();
    // the Panda's joint origins at q = 0, from its URDF: the shoulder at
    // 0.333, elbow 0.316 higher and 0.0825 out, the wrist 0.384 higher, the
    // flange 0.088 out and 0.107 down, the TCP 0.1034 below the flange
    let want = [
        [0.0, 0.0, 0.0],
        [0.0, 0.0, 0.333],
        [0.0, 0.0, 0.333],
        [0.0, 0.0, 0.649],
        [0.0825, 0.0, 0.649],
        [0.0, 0.0, 1.033],
        [0.0, 0.0, 1.033],
        [0.088, 0.0, 1.033],
        [0.088, 0.0, 1.033 - 0.107 - 0.1034],
    ];
    assert_eq!(pts.len(), want.len());
    for (i, (a, b)) in pts.iter().zip(&want).enumerate() {
        for k in 0..3 {
            assert!((a[k] - b[k]).abs() < 1e-12, "point {i}: {a:?} vs {b:?}");
        }
    }
    // the last point is the task's tip point
    let q0 = p.start().q0();
    let tip = p.chain().forward(q0);
    let last = *cyclik_cli::views::chain_points(p.chain(), q0)
        .unwrap()
        .last()
        .unwrap();
    assert_eq!(last, [tip[0], tip[1], tip[2]]);
    // a planar chain's in the plane z = 0: base, joints, tip
    let planar = ProblemSpec::default().build_any().unwrap().0;
    let pts = cyclik_cli::views::chain_points(planar.chain(), &[0.0; 3]).unwrap();
    let want = [0.0, 0.0, 3.0, 5.5, 7.5];
    assert_eq!(pts.len(), want.len());
    for (a, x) in pts.iter().zip(want) {
        assert!(
            (a[0] - x).abs() < 1e-12 && a[1].abs() < 1e-12 && a[2] == 0.0,
            "{a:?}"
        );
    }
}

#[test]
fn bad_animate_input_for_a_robot_is_one_line_and_exit_2() {
    let file = root("data/panda-circle.toml");
    let bad = temp("bad.svg");
    for args in [
        vec!["--cycles", "0"],
        vec!["--cycles", "101"],
        vec!["--mu0", "1,2"],
    ] {
        let mut all = vec![
            "animate",
            "--problem",
            &file,
            "--out",
            bad.to_str().unwrap(),
        ];
        all.extend(args);
        let out = cyclik(&all);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{all:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    }
    assert!(!bad.exists());
}

#[test]
fn a_position_task_shows_every_component_of_mu() {
    // the Panda free to turn its tool: redundancy 4, four values in the legend
    let file = root("data/panda-circle.toml");
    let out = temp("position.svg");
    ok(&[
        "animate",
        "--problem",
        &file,
        "--task-space",
        "position",
        "--out",
        out.to_str().unwrap(),
    ]);
    let svg = std::fs::read_to_string(&out).unwrap();
    let views = three_views(&svg, 1);
    let start = svg.find("μ = (").unwrap() + "μ = (".len();
    let mu = &svg[start..start + svg[start..].find(')').unwrap()];
    assert_eq!(mu.split(", ").count(), 4, "{mu}");
    assert!(!mu.contains("−0.00000"), "{mu}");
    for (path, tips) in views {
        assert!(tips[0].iter().all(|p| dist_to_polyline(*p, &path) < 0.05));
    }
    std::fs::remove_file(&out).unwrap();
}
