//! Fails when the committed figures are stale against the code.
//!
//! Fast: it recomputes a reduced sample (every 100th point of the Fig. 2 sweep,
//! every 20th time of Fig. 3) and compares it with `data/figures/`.

use cyclik::reproduce::{POSTURE_A, SWEEP_SAMPLES, TIME_SAMPLES};
use cyclik::{Circle, Cost, Path, PlanarChain, Problem, SearchOptions, ShotOptions, default_h_tol};
use std::path::PathBuf;

const FIX: &str =
    "is stale against the code: run `cargo xtask figures` and commit data/figures and docs/figures";

fn root() -> PathBuf {
    [env!("CARGO_MANIFEST_DIR"), "..", ".."].iter().collect()
}

fn read(rel: &str) -> String {
    std::fs::read_to_string(root().join(rel))
        .unwrap_or_else(|e| panic!("{rel} is missing ({e}): {FIX}"))
}

fn rows(text: &str) -> (String, Vec<Vec<String>>) {
    let mut lines = text.lines();
    let header = lines.next().unwrap_or_default().to_string();
    (
        header,
        lines
            .map(|l| l.split(',').map(str::to_string).collect())
            .collect(),
    )
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs()).max(1.0)
}

fn problem() -> Problem {
    let arm = PlanarChain::new(&[3.0, 2.5, 2.0]).unwrap();
    Problem::new(
        arm,
        Path::Circle(Circle::paper()),
        Cost::velocity(),
        &POSTURE_A,
        1e-10,
    )
    .unwrap()
}

#[test]
fn fig2_sweep_is_fresh() {
    let (header, rows) = rows(&read("data/figures/fig2-sweep.csv"));
    assert_eq!(header, "mu,h,cost", "data/figures/fig2-sweep.csv {FIX}");
    assert_eq!(
        rows.len(),
        SWEEP_SAMPLES,
        "data/figures/fig2-sweep.csv {FIX}"
    );
    let p = problem();
    for r in rows.iter().step_by(100) {
        let mu: f64 = r[0].parse().unwrap();
        let s = cyclik::shoot(&p, &[mu], ShotOptions::default()).unwrap();
        let (h, c): (f64, f64) = (r[1].parse().unwrap(), r[2].parse().unwrap());
        // same code, same tolerance: equal up to the platform's last bits
        assert!(
            close(s.h, h, 1e-9) && close(s.cost, c, 1e-9),
            "mu {mu}: data/figures/fig2-sweep.csv {FIX}"
        );
    }
}

#[test]
fn fig3_trajectories_are_fresh() {
    let (header, rows) = rows(&read("data/figures/fig3-trajectories.csv"));
    assert_eq!(header, "solution,t,theta1,theta2,theta3", "fig3 {FIX}");
    assert_eq!(rows.len(), 2 * TIME_SAMPLES, "fig3 {FIX}");
    let p = problem();
    for (label, mu0) in [("A", 0.0), ("B", 5.0)] {
        let sol =
            cyclik::solve_gradient(&p, &[mu0], SearchOptions::new(default_h_tol(1e-10))).unwrap();
        let mine: Vec<&Vec<String>> = rows.iter().filter(|r| r[0] == label).step_by(20).collect();
        let times: Vec<f64> = mine.iter().map(|r| r[1].parse().unwrap()).collect();
        let traj = cyclik::trajectory(&p, &sol.shot.mu, &times).unwrap();
        for (r, y) in mine.iter().zip(&traj) {
            for j in 0..3 {
                let v: f64 = r[2 + j].parse().unwrap();
                assert!(
                    close(v, y[j], 1e-8),
                    "{label} t {}: data/figures/fig3-trajectories.csv {FIX}",
                    r[1]
                );
            }
        }
    }
}

#[test]
fn every_figure_and_the_table_exist() {
    let (_, plane) = rows(&read("data/figures/fig4-plane.csv"));
    for name in [
        "self-motion x(0) #1",
        "self-motion x(1/2) #1",
        "path A",
        "path B",
    ] {
        assert!(
            plane.iter().any(|r| r[0] == name),
            "fig4 has no curve {name}: {FIX}"
        );
    }
    let (h, _) = rows(&read("data/figures/fig7-motions.csv"));
    assert_eq!(h, "solution,t,x1,y1,x2,y2,x3,y3");
    read("data/figures/fig5-trajectory-c.csv");
    read("data/figures/fig6-plane-c.csv");
    let (h, drift) = rows(&read("data/figures/fig8-drift.csv"));
    assert_eq!(h, "cycle,local,global");
    assert_eq!(drift.len(), cyclik::reproduce::DRIFT_CYCLES, "fig8 {FIX}");
    let local: f64 = drift[0][1].parse().unwrap();
    let p = problem();
    let fresh = cyclik::drift(&p, 1).unwrap()[0];
    assert!(
        close(local, fresh, 1e-8),
        "data/figures/fig8-drift.csv {FIX}"
    );
    for n in 2..=8 {
        let svg = read(&format!("docs/figures/fig{n}.svg"));
        assert!(
            svg.starts_with("<svg") && svg.contains(&format!("Fig. {n}")),
            "docs/figures/fig{n}.svg {FIX}"
        );
    }
    for f in ["motion-a.svg", "drift-compare.svg"] {
        let svg = read(&format!("docs/figures/{f}"));
        assert!(
            svg.starts_with("<svg") && svg.contains("<animate") && !svg.contains("<script"),
            "docs/figures/{f} {FIX}"
        );
    }
    let table = read("docs/figures/table.md");
    let readme = read("README.md");
    assert_eq!(
        cyclik::reproduce::splice_table(&readme, &table).as_deref(),
        Some(readme.as_str()),
        "the README's table {FIX}"
    );
    assert!(
        table.contains("| solution A: μ (μ0 = 0) | -0.0345 | -0.03451039 |"),
        "docs/figures/table.md {FIX}"
    );
}

#[test]
fn reproduce_writes_every_file() {
    let dir = std::env::temp_dir().join(format!("cyclik-test-reproduce-{}", std::process::id()));
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_cyclik"))
        .args(["reproduce", "--out", dir.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for f in [
        "fig2-sweep.csv",
        "fig2.svg",
        "fig3-trajectories.csv",
        "fig3.svg",
        "fig4-plane.csv",
        "fig4.svg",
        "fig5-trajectory-c.csv",
        "fig5.svg",
        "fig6-plane-c.csv",
        "fig6.svg",
        "fig7-motions.csv",
        "fig7.svg",
        "fig8.svg",
        "motion-a.svg",
        "drift-compare.svg",
        "table.md",
    ] {
        let meta = std::fs::metadata(dir.join(f)).unwrap_or_else(|_| panic!("{f} not written"));
        assert!(meta.len() > 100, "{f} is empty");
    }
    // no temporary files left behind
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains(".tmp-"))
        .collect();
    assert!(leftovers.is_empty());
    std::fs::remove_dir_all(&dir).unwrap();
}
