//! The robot demonstrations in the report, each from a problem file of
//! data/: H(μ) and r(μ) with every periodic extremal marked (the global one
//! too), resolved-rate drift against cyclik's closed motion over 100 cycles,
//! and a table row per extremal. [`PANDA`] (data/panda-circle.toml, Figs. 9
//! and 10) holds a tool orientation on a circle; [`UR5_TORCH`]
//! (data/ur5-torch-circle.toml, Figs. 11 and 12) holds a torch's axis with
//! its roll free.
//!
//! The problem files and the URDFs are compiled in, so that `cyclik
//! reproduce` runs from any folder; the numbers are those of `cyclik
//! sweep|extremals|drift --problem data/…` (the tests compare them).

use super::{csv_of, plots::drift_figure};
use crate::CliError;
use crate::fmt_num;
use cyclik::Algorithms;
use cyclik::periodic::{ExtremalOptions, linspace};
use cyclik::{Error, Extremal, ProblemSpec, Robot, SpecProblem, StartInfo, SweepSample};
use cyclik_figures::{Axis, Figure, Panel, Rendered, Series, render};
use std::fmt::Write as _;

/// Samples of the H(μ), r(μ) sweeps (and of the extremal searches).
pub const DEMO_SWEEP_SAMPLES: usize = 401;
/// Cycles of the drift comparison.
pub const DEMO_DRIFT_CYCLES: usize = 100;
/// H to which cyclik's motion is re-closed each cycle in Fig. 10 (as in Fig. 8).
const CLOSE_H: f64 = 1e-20;

/// Which μ range a demonstration sweeps and searches.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DemoRange {
    /// [−w, w], w the manipulability at q0 (`cyclik sweep`'s default)
    Manipulability,
    /// where every joint's q̇(t0) stays within its URDF velocity limit,
    /// widened by 5 % (`cyclik extremals`' default for a robot)
    VelocityLimits,
}

/// One robot demonstration: its problem file and URDF (compiled in), its
/// figures' names and words.
#[derive(Clone, Copy, Debug)]
pub struct RobotDemo {
    /// the problem file, relative to the repository
    pub problem_path: &'static str,
    /// its text
    pub problem_text: &'static str,
    /// the URDF, relative to the repository
    pub urdf_path: &'static str,
    /// its text
    pub urdf_text: &'static str,
    /// the μ range of the sweep and the extremal search
    pub range: DemoRange,
    /// the figure numbers: (H and r, drift)
    pub figures: (u32, u32),
    /// the CSV of the sweep and of the drift
    pub csv: (&'static str, &'static str),
    /// the SVG of the sweep and of the drift
    pub svg: (&'static str, &'static str),
    /// what the arm does, for the figure titles ("the Panda holding …")
    pub doing: &'static str,
    /// the arm, for the table's heading
    pub name: &'static str,
    /// the arm in a word, for the drift figure's title
    pub short: &'static str,
    /// the task, in the table's first line
    pub task: &'static str,
}

/// The Franka Panda on data/panda-circle.toml (Figs. 9 and 10).
pub const PANDA: RobotDemo = RobotDemo {
    problem_path: "data/panda-circle.toml",
    problem_text: include_str!("../../../../data/panda-circle.toml"),
    urdf_path: "data/robots/panda.urdf",
    urdf_text: include_str!("../../../../data/robots/panda.urdf"),
    range: DemoRange::Manipulability,
    figures: (9, 10),
    csv: ("fig9-panda-sweep.csv", "fig10-panda-drift.csv"),
    svg: ("fig9.svg", "fig10.svg"),
    doing: "the Panda holding its tool orientation on a 10 cm circle",
    name: "The Franka Panda",
    short: "Panda",
    task: "7 joints, a 6-D pose task (the tool orientation held on a 10 cm circle in 1 s)",
};

/// The UR5 with a torch on data/ur5-torch-circle.toml (Figs. 11 and 12).
pub const UR5_TORCH: RobotDemo = RobotDemo {
    problem_path: "data/ur5-torch-circle.toml",
    problem_text: include_str!("../../../../data/ur5-torch-circle.toml"),
    urdf_path: "data/robots/ur5.urdf",
    urdf_text: include_str!("../../../../data/robots/ur5.urdf"),
    range: DemoRange::VelocityLimits,
    figures: (11, 12),
    csv: ("fig11-ur5-sweep.csv", "fig12-ur5-drift.csv"),
    svg: ("fig11.svg", "fig12.svg"),
    doing: "the UR5 holding a torch's axis on a 10 cm seam, its roll free",
    name: "The UR5 with a torch",
    short: "UR5 torch",
    task: "6 joints, a 5-D tool-axis task (a torch 15 cm past the flange, tilted 0.5 rad: its axis held, its roll free, on a circle of 10 cm diameter in 1 s)",
};

/// One periodic extremal of a demonstration with its label.
#[derive(Clone, Debug)]
pub struct PandaExtremal {
    /// E1..Ek in the order of μ (winding is null for spatial arms)
    pub label: String,
    /// the extremal found by [`cyclik::periodic::extremals`]
    pub extremal: Extremal,
    /// the most any joint leaves its limits along the motion (rad)
    pub max_limit_violation: f64,
}

/// One demonstration's part of the report.
pub struct DemoReport {
    /// which
    pub demo: RobotDemo,
    /// the problem of its problem file
    pub problem: SpecProblem,
    /// the μ range of the sweep and the extremal search
    pub range: (f64, f64),
    /// the Fig. 9 sweep
    pub sweep: Vec<SweepSample>,
    /// every periodic extremal in the range, sorted by μ
    pub extremals: Vec<PandaExtremal>,
    /// ‖q(kT) − q0‖ of resolved-rate control after each cycle
    pub drift_local: Vec<f64>,
    /// the same for cyclik's motion from the global extremal, re-closed
    /// (Newton to H ≤ 1e-20) from where each cycle ends
    pub drift_closed: Vec<f64>,
}

/// The problem of a demonstration from the compiled-in copies.
pub fn demo_problem(demo: &RobotDemo) -> Result<(SpecProblem, StartInfo), Error> {
    demo_problem_of(demo, demo.problem_text)
}

/// The problem of a demonstration's URDF with another problem text (its
/// own with a key added, say).
pub fn demo_problem_of(demo: &RobotDemo, text: &str) -> Result<(SpecProblem, StartInfo), Error> {
    let spec = ProblemSpec::from_toml(text).map_err(|message| Error::ProblemFile {
        path: demo.problem_path.into(),
        message,
    })?;
    let robot = Robot::from_str_named(demo.urdf_text, demo.urdf_path, &spec.chain_options()?)?;
    spec.build_robot(robot)
}

/// Runs a demonstration's computations: the sweep with `samples` samples,
/// the extremals, the drift of both methods.
pub fn compute_demo(demo: &RobotDemo, samples: usize) -> Result<DemoReport, Error> {
    let (problem, info) = demo_problem(demo)?;
    let range = match demo.range {
        DemoRange::Manipulability => cyclik::bounds::manipulability_range(&problem, None, None)?,
        DemoRange::VelocityLimits => cyclik::bounds::mu_range(&problem, &info, None, None)?,
    };
    let (lo, hi) = (range.lo, range.hi);
    let sweep = problem.sweep(&linspace(lo, hi, samples))?;
    let found = problem.extremals(
        ExtremalOptions::default()
            .range(lo, hi)
            .samples(DEMO_SWEEP_SAMPLES),
    )?;
    let mut labelled = vec![];
    for (k, e) in found.into_iter().enumerate() {
        let violation = cyclik::bounds::max_limit_violation(&problem, &e.shot.mu, &info.limits)?;
        labelled.push(PandaExtremal {
            label: format!("E{}", k + 1),
            max_limit_violation: violation.unwrap_or(0.0),
            extremal: e,
        });
    }
    let global = labelled
        .iter()
        .find(|e| e.extremal.global)
        .ok_or_else(|| Error::BadInput {
            what: "reproduce",
            message: format!(
                "no periodic extremal of {} in [{lo}, {hi}]",
                demo.problem_path
            ),
        })?;
    let drift_local = problem.drift(DEMO_DRIFT_CYCLES)?;
    let drift_closed =
        problem.repeat_solution(&global.extremal.shot.mu, DEMO_DRIFT_CYCLES, CLOSE_H)?;
    Ok(DemoReport {
        demo: *demo,
        problem,
        range: (lo, hi),
        sweep,
        extremals: labelled,
        drift_local,
        drift_closed,
    })
}

impl DemoReport {
    /// The global extremal (the least cost).
    pub fn global(&self) -> Option<&PandaExtremal> {
        self.extremals.iter().find(|e| e.extremal.global)
    }

    /// (file name, contents) of the CSV files.
    pub fn csv_files(&self) -> Vec<(&'static str, String)> {
        let rows = self
            .drift_local
            .iter()
            .zip(&self.drift_closed)
            .enumerate()
            .map(|(k, (l, c))| vec![(k + 1).to_string(), fmt_num(*l), fmt_num(*c)]);
        vec![
            (self.demo.csv.0, crate::sweep_csv(&self.sweep)),
            (self.demo.csv.1, csv_of("cycle,local,closed", rows)),
        ]
    }

    /// The sweep's figure (two panels: H and r) and the drift's.
    pub fn figures(&self) -> Result<Vec<(&'static str, Rendered)>, CliError> {
        let ok: Vec<(f64, f64, f64)> = self
            .sweep
            .iter()
            .filter_map(|s| s.result.as_ref().ok().map(|(h, r)| (s.mu, *h, *r)))
            .collect();
        let (lo, hi) = self.range;
        let mu_axis = || Axis::new("μ / (rad/s)").range(lo, hi);
        let marks = |f: fn(&Extremal) -> f64| {
            self.extremals
                .iter()
                .map(|e| {
                    let name = format!(
                        "{}{}",
                        e.label,
                        if e.extremal.global { " (global)" } else { "" }
                    );
                    Series::new(
                        &format!("extremal {name}"),
                        vec![(e.extremal.shot.mu[0], f(&e.extremal))],
                        1,
                    )
                    .markers()
                })
                .collect::<Vec<_>>()
        };
        let mut h = vec![Series::new(
            "H = ½‖q(T) − q(0)‖²",
            ok.iter().map(|s| (s.0, s.1)).collect(),
            0,
        )];
        h.extend(marks(|e| e.shot.h));
        let mut r = vec![
            Series::new(
                "r (velocity cost)",
                ok.iter().map(|s| (s.0, s.2)).collect(),
                2,
            )
            .dashed(),
        ];
        r.extend(marks(|e| e.shot.cost));
        let (f_sweep, f_drift) = self.demo.figures;
        let fig9 = Figure::new(
            &format!("Fig. {f_sweep}: {}, (a) H(μ), (b) r(μ)", self.demo.doing),
            vec![
                Panel::new(mu_axis(), Axis::new("H / rad²"), h).titled("(a) closure H"),
                Panel::new(mu_axis(), Axis::new("r / (rad²/s)"), r).titled("(b) velocity cost r"),
            ],
        )
        .width(1280.0);
        let fig10 = drift_figure(
            &format!(
                "Fig. {f_drift}: {} drift over {DEMO_DRIFT_CYCLES} cycles",
                self.demo.short
            ),
            &self.drift_local,
            "cyclik: global extremal, re-closed",
            &self.drift_closed,
        );
        Ok(vec![
            (self.demo.svg.0, render(&fig9)?),
            (self.demo.svg.1, render(&fig10)?),
        ])
    }

    /// The demonstration's table in table.md: one row per extremal.
    pub fn table_md(&self) -> String {
        let mut t = String::new();
        let (lo, hi) = self.range;
        let d = &self.demo;
        let _ = writeln!(t, "\n## {} ({})\n", d.name, d.problem_path);
        let range = match d.range {
            DemoRange::Manipulability => "[−w, w]",
            DemoRange::VelocityLimits => "the range of the URDF's velocity limits",
        };
        let _ = writeln!(
            t,
            "{}, μ scalar; DOP853 at tol {:.0e}; every periodic extremal for μ in {range} = [{lo:.6}, {hi:.6}] rad/s \
             ({DEMO_SWEEP_SAMPLES} samples), labelled by μ (winding is undefined for spatial arms).\n",
            d.task,
            self.problem.tol()
        );
        let _ = writeln!(
            t,
            "| extremal | μ (rad/s) | velocity cost r | H (rad²) | max_limit_violation (rad) |"
        );
        let _ = writeln!(t, "|---|---|---|---|---|");
        for e in &self.extremals {
            let s = &e.extremal.shot;
            let global = if e.extremal.global { " (global)" } else { "" };
            let _ = writeln!(
                t,
                "| {}{global} | {:.8} | {:.8} | {:.2e} | {} |",
                e.label,
                s.mu[0],
                s.cost,
                s.h,
                fmt_num(e.max_limit_violation)
            );
        }
        let _ = writeln!(
            t,
            "\nDrift after {DEMO_DRIFT_CYCLES} cycles: resolved-rate control {:.4e} rad, cyclik's motion \
             (re-closed each cycle) {:.1e} rad.",
            self.drift_local.last().copied().unwrap_or(f64::NAN),
            self.drift_closed.last().copied().unwrap_or(f64::NAN)
        );
        t
    }
}
