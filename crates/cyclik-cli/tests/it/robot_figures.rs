//! The robot demonstrations of `cyclik reproduce` (the Panda's Figs. 9 and
//! 10, the UR5 torch's Figs. 11 and 12, and their tables of extremals)
//! against the command line on their problem files: the same numbers, zeros
//! of the sampled H where `extremals` finds them, and a drift that grows for
//! the local method and stays within the integrator tolerance per cycle for
//! cyclik.

use cyclik_cli::reproduce::robots::{
    DEMO_DRIFT_CYCLES, DEMO_SWEEP_SAMPLES, DemoReport, PANDA, RobotDemo, UR5_TORCH, compute_demo,
};
use serde_json::Value;
use std::process::Command;
use std::sync::OnceLock;

fn report(demo: &RobotDemo) -> &'static DemoReport {
    static P: OnceLock<DemoReport> = OnceLock::new();
    static U: OnceLock<DemoReport> = OnceLock::new();
    let cell = if demo.problem_path == PANDA.problem_path {
        &P
    } else {
        &U
    };
    cell.get_or_init(|| compute_demo(demo, DEMO_SWEEP_SAMPLES).unwrap())
}

fn file(demo: &RobotDemo) -> String {
    format!("{}/../../{}", env!("CARGO_MANIFEST_DIR"), demo.problem_path)
}

fn cyclik(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_cyclik"))
        .args(args)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

fn csv(demo: &RobotDemo, name: &str) -> String {
    let files = report(demo).csv_files();
    files
        .into_iter()
        .find(|(n, _)| *n == name)
        .unwrap_or_else(|| panic!("{name} not written"))
        .1
}

fn columns(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect()
}

#[test]
fn fig9_is_the_sweep_cyclik_sweep_writes() {
    let f = file(&PANDA);
    let cli = cyclik(&[
        "sweep",
        "--problem",
        &f,
        "--samples",
        &DEMO_SWEEP_SAMPLES.to_string(),
    ]);
    assert_eq!(csv(&PANDA, "fig9-panda-sweep.csv"), cli);
    let rows = columns(&cli);
    assert_eq!(rows.len(), DEMO_SWEEP_SAMPLES);
    let w = report(&PANDA).problem.start().manipulability();
    assert_eq!((rows[0][0], rows[DEMO_SWEEP_SAMPLES - 1][0]), (-w, w));
}

/// Fig. 11 sweeps the range `cyclik extremals` searches by default for a
/// robot (the URDF's velocity limits), and is `cyclik sweep` over it.
#[test]
fn fig11_is_the_sweep_over_the_range_extremals_searches() {
    let r = report(&UR5_TORCH);
    let f = file(&UR5_TORCH);
    let v: Value =
        serde_json::from_str(&cyclik(&["extremals", "--problem", &f, "--json"])).unwrap();
    let (lo, hi) = (
        v["mu_range"][0].as_f64().unwrap(),
        v["mu_range"][1].as_f64().unwrap(),
    );
    assert_eq!(r.range, (lo, hi));
    let cli = cyclik(&[
        "sweep",
        "--problem",
        &f,
        "--mu-min",
        &format!("{lo:e}"),
        "--mu-max",
        &format!("{hi:e}"),
        "--samples",
        &DEMO_SWEEP_SAMPLES.to_string(),
    ]);
    same_rows(&csv(&UR5_TORCH, "fig11-ur5-sweep.csv"), &cli);
}

/// Equal CSV up to the last digit of μ (the range's ends went through
/// `{:e}`): every number within 1e-12 relative.
fn same_rows(a: &str, b: &str) {
    let (ra, rb) = (columns(a), columns(b));
    assert_eq!(ra.len(), rb.len());
    for (x, y) in ra.iter().zip(&rb) {
        for (u, v) in x.iter().zip(y) {
            assert!(
                (u - v).abs() <= 1e-12 * u.abs().max(v.abs()).max(1e-300),
                "{u} vs {v}"
            );
        }
    }
}

/// Zeros of the sampled H: at each local minimum of the samples, the
/// parabola through it and its two neighbours; a zero of H is a double root,
/// so there the parabola's vertex value is ~0 (within the cubic term, far
/// below 1 % of its curvature times Δ²), while a positive minimum of H keeps
/// a vertex value of about that minimum. Returns the vertices' μ.
fn zeros_of_sampled_h(mu: &[f64], h: &[f64]) -> Vec<f64> {
    let d = mu[1] - mu[0];
    let mut out = vec![];
    for k in 1..h.len() - 1 {
        let (a, b, c) = (h[k - 1], h[k], h[k + 1]);
        if !(b < a && b <= c) {
            continue;
        }
        let curv = (a - 2.0 * b + c) / (2.0 * d * d);
        let slope = (c - a) / (2.0 * d);
        let vertex = b - slope * slope / (4.0 * curv);
        if vertex.abs() <= 0.01 * curv * d * d {
            out.push(mu[k] - slope / (2.0 * curv));
        }
    }
    out
}

#[test]
fn the_sampled_zeros_of_h_are_the_extremals_of_the_tables() {
    zeros_are_the_extremals(&PANDA);
    zeros_are_the_extremals(&UR5_TORCH);
}

fn zeros_are_the_extremals(demo: &RobotDemo) {
    let r = report(demo);
    let rows = columns(&csv(demo, demo.csv.0));
    let mu: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    let h: Vec<f64> = rows.iter().map(|r| r[1]).collect();
    let d = mu[1] - mu[0];
    let zeros = zeros_of_sampled_h(&mu, &h);
    let found: Vec<f64> = r.extremals.iter().map(|e| e.extremal.shot.mu[0]).collect();
    assert!(!found.is_empty());
    assert_eq!(
        zeros.len(),
        found.len(),
        "zeros {zeros:?}, extremals {found:?}"
    );
    for (z, e) in zeros.iter().zip(&found) {
        // the vertex of the local parabola is within a tenth of the spacing
        assert!((z - e).abs() < 0.1 * d, "zero {z} against extremal {e}");
    }
    // and the table is `cyclik extremals` over the same range (the Panda's
    // [−w, w], which a robot's extremals only search when told: their
    // default is the velocity-limited range), same samples
    let f = file(demo);
    let (lo, hi) = (format!("{:e}", r.range.0), format!("{:e}", r.range.1));
    let v: Value = serde_json::from_str(&cyclik(&[
        "extremals",
        "--problem",
        &f,
        "--mu-min",
        &lo,
        "--mu-max",
        &hi,
        "--json",
    ]))
    .unwrap();
    let list = v["extremals"].as_array().unwrap();
    assert_eq!(list.len(), r.extremals.len());
    let table = r.table_md();
    for (k, (j, e)) in list.iter().zip(&r.extremals).enumerate() {
        let s = &e.extremal.shot;
        assert_eq!(e.label, format!("E{}", k + 1));
        assert!((j["mu"][0].as_f64().unwrap() - s.mu[0]).abs() <= 1e-12 * s.mu[0].abs());
        assert!((j["cost"].as_f64().unwrap() - s.cost).abs() <= 1e-12 * s.cost);
        assert_eq!(j["global"].as_bool().unwrap(), e.extremal.global);
        assert_eq!(
            j["max_limit_violation"].as_f64().unwrap(),
            e.max_limit_violation
        );
        // closed to the default H tolerance 1e6·tol²
        assert!(s.h <= 1e6 * r.problem.tol().powi(2), "H {}", s.h);
        let global = if e.extremal.global { " (global)" } else { "" };
        assert!(
            table.contains(&format!("| E{}{global} | {:.8} |", k + 1, s.mu[0])),
            "{table}"
        );
    }
    assert_eq!(r.extremals.iter().filter(|e| e.extremal.global).count(), 1);
}

#[test]
fn fig10_and_fig12_local_drift_grows_and_cyclik_stays_closed() {
    let rows = drift_grows(&PANDA);
    // a tenth of a radian within three cycles, more than a radian by the end
    assert!(rows[2][1] > 0.1 && rows[DEMO_DRIFT_CYCLES - 1][1] > 1.0);
    // the UR5's torch: a hundredth of a radian within five cycles, a tenth by the end
    let rows = drift_grows(&UR5_TORCH);
    assert!(rows[4][1] > 0.01 && rows[DEMO_DRIFT_CYCLES - 1][1] > 0.1);
}

fn drift_grows(demo: &RobotDemo) -> Vec<Vec<f64>> {
    let r = report(demo);
    let rows = columns(&csv(demo, demo.csv.1));
    assert_eq!(rows.len(), DEMO_DRIFT_CYCLES);
    // the local method is `cyclik drift`
    let f = file(demo);
    let v: Value = serde_json::from_str(&cyclik(&[
        "drift",
        "--problem",
        &f,
        "--cycles",
        &DEMO_DRIFT_CYCLES.to_string(),
        "--json",
    ]))
    .unwrap();
    let cli: Vec<f64> = v["drift"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let tol = r.problem.tol();
    for (k, row) in rows.iter().enumerate() {
        assert_eq!(row[0], (k + 1) as f64);
        assert!((row[1] - cli[k]).abs() <= 1e-12 * cli[k]);
        // it grows every cycle, far beyond the integrator's error
        if k > 0 {
            assert!(row[1] > rows[k - 1][1], "cycle {}: {}", k + 1, row[1]);
        }
        assert!(row[1] > 1e6 * tol);
        // cyclik's motion is re-closed to H ≤ 1e-20 (‖e‖ ≤ 1.4e-10, about
        // tol) each cycle: after k cycles it is within k·tol of q0
        assert!(
            row[2] <= (k + 1) as f64 * tol,
            "cycle {}: cyclik {} rad from q0",
            k + 1,
            row[2]
        );
    }
    let figures = r.figures().unwrap();
    let fig = &figures.iter().find(|(n, _)| *n == demo.svg.1).unwrap().1;
    assert!(fig.svg.contains("10⁻¹⁰"), "{}", demo.svg.1);
    rows
}
