//! The paper's section IV in one run: the data of Figures 2 to 8, the figures
//! as SVG, and the table of the paper's section IV, paper against measured;
//! then the same for the Franka Panda and for a UR5 with a torch
//! ([`robots`]: Figures 9 to 12 and the tables of their extremals).
//!
//! [`compute`] does the numerics (a few seconds), [`Report::csv_files`],
//! [`Report::svg_files`] and [`Report::table_md`] turn them into files; the
//! drawing is `cyclik-figures`' ([`Report::figures`] says where each legend
//! went), the animations are [`motion`]'s.
//! `cyclik reproduce` writes them all into one folder; `cargo xtask figures`
//! writes the CSV into `data/figures/` and the SVG into `docs/figures/`.

use crate::fmt_num;
use cyclik::Algorithms;
use cyclik::dynamics::PointMasses;
use cyclik::kinematics::PlanarChain;
use cyclik::periodic::{Circle, Cost, default_h_tol, linspace};
use cyclik::periodic::{Kinetic, VelocityNorm};
use cyclik::{AnyMetric, Error, Path, PlanarProblem as Problem};
use cyclik::{Chain, SearchOptions, Solution, SweepSample, Task};
use std::fmt::Write as _;
use std::path::Path as FsPath;

mod limits;
pub mod motion;
mod plots;
pub mod robots;

/// Samples of the Fig. 2 sweep over [−w, w].
pub const SWEEP_SAMPLES: usize = 2001;
/// Time samples of each trajectory over the period.
pub const TIME_SAMPLES: usize = 201;
/// Stick figures per motion in Fig. 7.
pub const STROBE: usize = 21;
/// Cycles of the drift comparison (Fig. 8).
pub const DRIFT_CYCLES: usize = 20;

/// Posture A, as the paper prints it.
pub const POSTURE_A: [f64; 3] = [0.7854, -0.8488, -1.3143];
/// Posture C, as the paper prints it.
pub const POSTURE_C: [f64; 3] = [-0.47124, 1.7875, -1.8734];

/// Everything the figures and the table are made of.
pub struct Report {
    /// the velocity-norm problem from A
    pub problem_a: Problem,
    /// solution A (μ0 = 0)
    pub a: Solution,
    /// solution B (μ0 = 5)
    pub b: Solution,
    /// the problem from C
    pub problem_c: Problem,
    /// solution C (μ0 = 0)
    pub c: Solution,
    /// the kinetic-energy problem from A
    pub problem_k: Problem,
    /// the kinetic-energy optimum (μ0 = 0)
    pub k: Solution,
    /// kinetic energy (unit masses) along solution A
    pub kinetic_of_a: f64,
    /// the Fig. 2 sweep
    pub sweep: Vec<SweepSample>,
    /// (label, times, states) of the trajectories drawn
    pub trajectories: Vec<(String, Vec<f64>, Vec<Vec<f64>>)>,
    /// ‖q(kT) − q0‖ of resolved-rate control after each cycle
    pub drift_local: Vec<f64>,
    /// the same for the global method, re-solved from where each cycle ends
    pub drift_global: Vec<f64>,
    /// the Franka Panda demonstration (Figs. 9 and 10, the second table)
    pub panda: robots::DemoReport,
    /// the UR5 torch demonstration (data/ur5-torch-circle.toml)
    pub ur5: robots::DemoReport,
    /// joint limits respected (Fig. 13)
    pub limits: limits::LimitsReport,
}

fn arm() -> PlanarChain {
    PlanarChain::new(&[3.0, 2.5, 2.0]).expect("the paper's arm is valid")
}

fn problem(q0: &[f64], metric: AnyMetric) -> Result<Problem, Error> {
    Ok(
        cyclik::Problem::builder(arm(), Path::Circle(Circle::paper()))
            .cost(Cost::new(metric))
            .start(q0)
            .tol(1e-10)
            .build()?,
    )
}

fn solve(p: &Problem, mu0: f64) -> Result<Solution, Error> {
    let s = p.solve_gradient(&[mu0], SearchOptions::new(default_h_tol(p.tol())))?;
    if !s.converged {
        return Err(Error::BadInput {
            what: "reproduce",
            message: format!("the search from mu0 = {mu0} did not converge: {:?}", s.stop),
        });
    }
    Ok(s)
}

/// Runs every computation of the paper's section IV; `progress` is told each
/// stage's name as it starts.
pub fn compute(sweep_samples: usize, progress: &mut dyn FnMut(&str)) -> Result<Report, Error> {
    progress("solutions A and B");
    let problem_a = problem(&POSTURE_A, AnyMetric::Velocity(VelocityNorm))?;
    let a = solve(&problem_a, 0.0)?;
    let b = solve(&problem_a, 5.0)?;
    progress("solution C");
    let problem_c = problem(&POSTURE_C, AnyMetric::Velocity(VelocityNorm))?;
    let c = solve(&problem_c, 0.0)?;
    progress("kinetic-energy optimum");
    let chain = arm();
    let masses = PointMasses::unit(&chain);
    let problem_k = problem(&POSTURE_A, AnyMetric::Kinetic(Kinetic(masses)))?;
    let k = solve(&problem_k, 0.0)?;
    let kinetic_of_a = problem_a.path_integral(&a.shot.mu, &mut |_t, q, qd| {
        masses.kinetic_energy(&chain, q, qd)
    })?;
    progress("Fig. 2 sweep");
    let w = problem_a.start().manipulability();
    let sweep = problem_a.sweep(&linspace(-w, w, sweep_samples))?;
    progress("drift of the local method");
    let drift_local = problem_a.drift(DRIFT_CYCLES)?;
    let drift_global = problem_a.repeat_solution(&a.shot.mu, DRIFT_CYCLES, 1e-20)?;
    progress("the Panda: sweep, extremals, drift");
    let panda = robots::compute_demo(&robots::PANDA, robots::DEMO_SWEEP_SAMPLES)?;
    progress("the UR5 torch: sweep, extremals, drift");
    let ur5 = robots::compute_demo(&robots::UR5_TORCH, robots::DEMO_SWEEP_SAMPLES)?;
    progress("joint limits respected");
    let limits = limits::compute_limits()?;
    progress("trajectories");
    let times = linspace(0.0, 1.0, TIME_SAMPLES);
    let mut trajectories = vec![];
    for (label, p, s) in [
        ("A", &problem_a, &a),
        ("B", &problem_a, &b),
        ("C", &problem_c, &c),
        ("kinetic", &problem_k, &k),
    ] {
        trajectories.push((
            label.to_string(),
            times.clone(),
            p.trajectory(&s.shot.mu, &times)?,
        ));
    }
    Ok(Report {
        problem_a,
        a,
        b,
        problem_c,
        c,
        problem_k,
        k,
        kinetic_of_a,
        sweep,
        trajectories,
        drift_local,
        drift_global,
        panda,
        ur5,
        limits,
    })
}

/// The self-motion set of a task point x for the 3-link arm in the (θ2, θ3)
/// plane: for each orientation φ of the last link, the wrist w = x − l3(cos φ,
/// sin φ) and the two elbow solutions of the first two links. Returned as
/// continuous pieces (broken where an angle wraps).
pub fn self_motion_set(chain: &PlanarChain, x: [f64; 2], samples: usize) -> Vec<Vec<(f64, f64)>> {
    let l = chain.lengths();
    let (l1, l2, l3) = (l[0], l[1], l[2]);
    let wrap = cyclik::kinematics::wrap_angle;
    // cos θ2 of the elbow for the wrist of orientation φ; |c2| ≤ 1 where reachable
    let c2_of = |phi: f64| {
        let (wx, wy) = (x[0] - l3 * phi.cos(), x[1] - l3 * phi.sin());
        (wx * wx + wy * wy - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)
    };
    let point = |phi: f64, branch: f64| {
        let (wx, wy) = (x[0] - l3 * phi.cos(), x[1] - l3 * phi.sin());
        let th2 = branch * c2_of(phi).clamp(-1.0, 1.0).acos();
        let th1 = wy.atan2(wx) - (l2 * th2.sin()).atan2(l1 + l2 * th2.cos());
        (th2, wrap(phi - th1 - th2))
    };
    // the φ between a reachable and an unreachable sample where |c2| = 1
    let boundary = |mut inside: f64, mut outside: f64| {
        for _ in 0..60 {
            let mid = 0.5 * (inside + outside);
            if c2_of(mid).abs() <= 1.0 {
                inside = mid;
            } else {
                outside = mid;
            }
        }
        inside
    };
    let mut pieces: Vec<Vec<(f64, f64)>> = vec![];
    // elbow branch +1 with φ forward, then branch −1 with φ backward: where the
    // branches meet (θ2 = 0 or π, refined by bisection) the two halves join
    // into one closed curve
    let mut current: Vec<(f64, f64)> = vec![];
    let flush = |cur: &mut Vec<(f64, f64)>, pieces: &mut Vec<Vec<(f64, f64)>>| {
        if cur.len() > 1 {
            pieces.push(std::mem::take(cur));
        } else {
            cur.clear();
        }
    };
    let push = |cur: &mut Vec<(f64, f64)>, pieces: &mut Vec<Vec<(f64, f64)>>, p: (f64, f64)| {
        if let Some(&(p2, p3)) = cur.last()
            && ((p.0 - p2).abs() > 3.0 || (p.1 - p3).abs() > 3.0)
        {
            flush(cur, pieces);
        }
        cur.push(p);
    };
    for branch in [1.0, -1.0] {
        let mut prev: Option<(f64, bool)> = None;
        for k in 0..=samples {
            let s = if branch > 0.0 { k } else { samples - k };
            let phi = -std::f64::consts::PI + std::f64::consts::TAU * s as f64 / samples as f64;
            let ok = c2_of(phi).abs() <= 1.0;
            match (prev, ok) {
                (Some((pphi, true)), false) => {
                    push(
                        &mut current,
                        &mut pieces,
                        point(boundary(pphi, phi), branch),
                    );
                    if branch < 0.0 {
                        flush(&mut current, &mut pieces);
                    }
                }
                (Some((pphi, false)), true) => {
                    push(
                        &mut current,
                        &mut pieces,
                        point(boundary(phi, pphi), branch),
                    );
                }
                _ => {}
            }
            if ok {
                push(&mut current, &mut pieces, point(phi, branch));
            }
            prev = Some((phi, ok));
        }
    }
    flush(&mut current, &mut pieces);
    pieces
}

pub(crate) fn csv_of(header: &str, rows: impl IntoIterator<Item = Vec<String>>) -> String {
    let mut out = String::from(header);
    out.push('\n');
    for r in rows {
        out.push_str(&r.join(","));
        out.push('\n');
    }
    out
}

impl Report {
    fn traj(&self, label: &str) -> &(String, Vec<f64>, Vec<Vec<f64>>) {
        self.trajectories
            .iter()
            .find(|t| t.0 == label)
            .expect("every trajectory is computed")
    }

    fn trajectory_csv(&self, labels: &[&str]) -> String {
        let mut rows = vec![];
        for l in labels {
            let (_, times, ys) = self.traj(l);
            for (t, y) in times.iter().zip(ys) {
                rows.push(vec![
                    l.to_string(),
                    fmt_num(*t),
                    fmt_num(y[0]),
                    fmt_num(y[1]),
                    fmt_num(y[2]),
                ]);
            }
        }
        csv_of("solution,t,theta1,theta2,theta3", rows)
    }

    fn plane_curves(&self, start: &Problem, paths: &[&str]) -> Vec<(String, Vec<(f64, f64)>)> {
        let chain = arm();
        let mut curves = vec![];
        for (name, t) in [("self-motion x(0)", 0.0), ("self-motion x(1/2)", 0.5)] {
            let (x, _, _) = start.task().eval(t);
            for (i, piece) in self_motion_set(&chain, [x[0], x[1]], 720)
                .into_iter()
                .enumerate()
            {
                curves.push((format!("{name} #{}", i + 1), piece));
            }
        }
        for l in paths {
            let (_, _, ys) = self.traj(l);
            curves.push((
                format!("path {l}"),
                ys.iter()
                    .map(|y| {
                        (
                            cyclik::kinematics::wrap_angle(y[1]),
                            cyclik::kinematics::wrap_angle(y[2]),
                        )
                    })
                    .collect(),
            ));
        }
        curves
    }

    fn plane_csv(curves: &[(String, Vec<(f64, f64)>)]) -> String {
        let mut rows = vec![];
        for (name, pts) in curves {
            for (a, b) in pts {
                rows.push(vec![name.clone(), fmt_num(*a), fmt_num(*b)]);
            }
        }
        csv_of("curve,theta2,theta3", rows)
    }

    fn drift_csv(&self) -> String {
        let rows = self
            .drift_local
            .iter()
            .zip(&self.drift_global)
            .enumerate()
            .map(|(k, (l, g))| vec![(k + 1).to_string(), fmt_num(*l), fmt_num(*g)]);
        csv_of("cycle,local,global", rows)
    }

    fn motions_csv(&self) -> String {
        let chain = arm();
        let mut rows = vec![];
        for l in ["A", "kinetic"] {
            let (_, times, ys) = self.traj(l);
            for (t, y) in times.iter().zip(ys) {
                let mut row = vec![l.to_string(), fmt_num(*t)];
                for i in 0..3 {
                    let p = chain.link_end(i, &y[..3]);
                    row.push(fmt_num(p[0]));
                    row.push(fmt_num(p[1]));
                }
                rows.push(row);
            }
        }
        csv_of("solution,t,x1,y1,x2,y2,x3,y3", rows)
    }

    /// (file name, contents) of every CSV file.
    pub fn csv_files(&self) -> Vec<(&'static str, String)> {
        let mut files = vec![
            ("fig2-sweep.csv", crate::sweep_csv(&self.sweep)),
            ("fig3-trajectories.csv", self.trajectory_csv(&["A", "B"])),
            (
                "fig4-plane.csv",
                Self::plane_csv(&self.plane_curves(&self.problem_a, &["A", "B"])),
            ),
            ("fig5-trajectory-c.csv", self.trajectory_csv(&["C"])),
            (
                "fig6-plane-c.csv",
                Self::plane_csv(&self.plane_curves(&self.problem_c, &["C"])),
            ),
            ("fig7-motions.csv", self.motions_csv()),
            ("fig8-drift.csv", self.drift_csv()),
        ];
        files.extend(self.panda.csv_files());
        files.extend(self.ur5.csv_files());
        files.extend(self.limits.csv_files());
        files
    }

    /// The table of section IV, paper against measured.
    pub fn table_md(&self) -> String {
        let mut t = String::new();
        let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
        let chain = arm();
        let wc = cyclik::kinematics::manipulability(&chain.jacobian(self.problem_c.start().q0()));
        let _ = writeln!(
            t,
            "# Section IV of Choi, Won and Chung (1991), reproduced\n"
        );
        let _ = writeln!(
            t,
            "Task 1, 3-link arm l = (3, 2.5, 2), DOP853 at tol 1e-10, start postures projected onto the path (docs/method.md), \
             the paper's search (eq. 23) with σ = 0.5 and H ≤ {:.0e}. Kinetic energies with unit point masses.\n",
            default_h_tol(1e-10)
        );
        let _ = writeln!(t, "| quantity | paper | measured | relative difference |");
        let _ = writeln!(t, "|---|---|---|---|");
        let mut row = |name: &str, paper: Option<f64>, measured: f64| {
            let (p, d) = match paper {
                Some(p) => (
                    format!("{p}"),
                    format!("{:.2e}", ((measured - p) / p).abs()),
                ),
                None => ("—".into(), "—".into()),
            };
            let _ = writeln!(t, "| {name} | {p} | {measured:.8} | {d} |");
        };
        let qa = &self.problem_a.start().q0();
        row("posture A, θ1", Some(0.7854), qa[0]);
        row("posture A, θ2", Some(-0.8488), qa[1]);
        row("posture A, θ3", Some(-1.3143), qa[2]);
        let na = &self.problem_a.start().null().cols[0];
        row("N at A, 1", Some(0.317), na[0]);
        row("N at A, 2", Some(-0.644), na[1]);
        row("N at A, 3", Some(0.696), na[2]);
        row(
            "manipulability w at A",
            Some(15.24),
            self.problem_a.start().manipulability(),
        );
        row("solution A: μ (μ0 = 0)", Some(-0.0345), self.a.shot.mu[0]);
        row("solution A: velocity cost r", None, self.a.shot.cost);
        row(
            "solution A: ‖q̇(1) − q̇(0)‖ (paper claims 0)",
            None,
            norm(&self.a.shot.qd_mismatch),
        );
        row("solution B: μ (μ0 = 5)", Some(4.88272), self.b.shot.mu[0]);
        row("solution B: velocity cost r", None, self.b.shot.cost);
        row(
            "solution B: ‖q̇(1) − q̇(0)‖",
            None,
            norm(&self.b.shot.qd_mismatch),
        );
        let nc = &self.problem_c.start().null().cols[0];
        row("N at C, 1", Some(0.4843), nc[0]);
        row("N at C, 2", Some(-0.5366), nc[1]);
        row("N at C, 3", Some(-0.6910), nc[2]);
        row("manipulability w at C", Some(9.85), wc);
        row("solution C: μ (μ0 = 0)", Some(-0.00434), self.c.shot.mu[0]);
        row(
            "kinetic-energy optimum from A: μ",
            Some(0.0097),
            self.k.shot.mu[0],
        );
        row(
            "kinetic energy of solution A",
            Some(36.824),
            self.kinetic_of_a,
        );
        row(
            "kinetic energy of the kinetic optimum",
            Some(35.088),
            self.k.shot.cost,
        );
        let _ = writeln!(t, "\n## Searches\n");
        let _ = writeln!(
            t,
            "| solution | μ0 | iterations | shots | H | winding (θ2, θ3) |"
        );
        let _ = writeln!(t, "|---|---|---|---|---|---|");
        for (name, mu0, s) in [
            ("A", 0.0, &self.a),
            ("B", 5.0, &self.b),
            ("C", 0.0, &self.c),
            ("kinetic", 0.0, &self.k),
        ] {
            let w = s.shot.winding.map_or("—".to_string(), |w| w.to_string());
            let _ = writeln!(
                t,
                "| {name} | {mu0} | {} | {} | {:.2e} | {w} |",
                s.iterations, s.shots, s.shot.h
            );
        }
        let _ = writeln!(
            t,
            "\nDrift after {DRIFT_CYCLES} cycles: resolved-rate control q̇ = J⁺ẋ {:.4e} rad, the global method (re-solved each cycle) {:.1e} rad.",
            self.drift_local.last().copied().unwrap_or(f64::NAN),
            self.drift_global.last().copied().unwrap_or(f64::NAN)
        );
        let _ = writeln!(
            t,
            "\nThe paper claims that q(t1) = q(t0) implies q̇(t1) = q̇(t0). It does not: the velocity of solution A \
             jumps by {:.6} in norm at the cycle boundary (the jump lies in the null space). The paper's kinetic \
             energies are 0.7 % below the unit-mass values: its masses are not stated.",
            norm(&self.a.shot.qd_mismatch)
        );
        t.push_str(&self.panda.table_md());
        t.push_str(&self.ur5.table_md());
        t.push_str(&self.limits.table_md());
        t
    }
}

/// `readme` with the text between `<!-- table:start -->` and
/// `<!-- table:end -->` replaced by `table` (its title line dropped); `None`
/// without the markers.
pub fn splice_table(readme: &str, table: &str) -> Option<String> {
    const START: &str = "<!-- table:start -->";
    const END: &str = "<!-- table:end -->";
    let a = readme.find(START)? + START.len();
    let b = readme[a..].find(END)? + a;
    // the title dropped, sub-headings demoted below the README's own
    let body: String = table
        .lines()
        .skip_while(|l| l.starts_with('#') || l.is_empty())
        .map(|l| match l.strip_prefix("## ") {
            Some(rest) => format!("#### {rest}"),
            None => l.to_string(),
        })
        .collect::<Vec<_>>()
        .join("\n");
    Some(format!(
        "{}\n{}\n{}",
        &readme[..a],
        body.trim_end(),
        &readme[b..]
    ))
}

/// Makes `dir` (and its parents) and checks that a file can be written in
/// it, so that an unwritable folder is refused before the report is
/// computed, not after. No file is left in `dir` (the folder itself stays).
pub fn check_writable(dir: &FsPath) -> Result<(), Error> {
    if dir.exists() && !dir.is_dir() {
        return Err(Error::BadInput {
            what: "out",
            message: format!(
                "{} is a file, not a folder: give a folder (made if missing)",
                dir.display()
            ),
        });
    }
    std::fs::create_dir_all(dir).map_err(|source| Error::Io {
        path: dir.to_path_buf(),
        source,
    })?;
    // an output dropped uncommitted removes its temporary file; a failure
    // names the folder the user gave, not the file tried in it
    cyclik::output::Output::create(&dir.join("table.md"))
        .map(drop)
        .map_err(|e| match e {
            Error::Io { source, .. } => Error::Io {
                path: dir.to_path_buf(),
                source,
            },
            other => other,
        })
}

/// Writes every file of the report into `dir` (created if missing), each
/// atomically.
pub fn write_files(dir: &FsPath, files: &[(&str, String)]) -> Result<(), Error> {
    std::fs::create_dir_all(dir).map_err(|source| Error::Io {
        path: dir.to_path_buf(),
        source,
    })?;
    for (name, text) in files {
        cyclik::output::write_atomic(&dir.join(name), text.as_bytes())?;
    }
    Ok(())
}
