//! The Franka Panda demonstration (data/panda-circle.toml) in the report:
//! H(μ) and r(μ) over the range `cyclik sweep` chooses (Fig. 9), resolved-rate
//! drift against cyclik's closed motion over 100 cycles (Fig. 10), and the
//! table of its periodic extremals.
//!
//! The problem file and the URDF are compiled in, so that `cyclik reproduce`
//! runs from any folder; the numbers are those of `cyclik sweep|extremals|
//! drift --problem data/panda-circle.toml` (the tests compare them).

use super::{
    csv_of,
    plots::{drift_figure, plot_err},
};
use crate::fmt_num;
use cyclik::Algorithms;
use cyclik::{
    Error, Extremal, ExtremalOptions, ProblemSpec, Robot, SpecProblem, StartInfo, SweepSample,
    Task, linspace,
};
use cyclik_figures::{Axis, Figure, Panel, Rendered, Series, render};
use std::fmt::Write as _;

/// data/panda-circle.toml, compiled in.
pub const PANDA_PROBLEM: &str = include_str!("../../../../data/panda-circle.toml");
/// data/robots/panda.urdf, compiled in.
pub const PANDA_URDF: &str = include_str!("../../../../data/robots/panda.urdf");
/// Samples of the Fig. 9 sweep over [−w, w] (and of the extremal search).
pub const PANDA_SWEEP_SAMPLES: usize = 401;
/// Cycles of the drift comparison (Fig. 10).
pub const PANDA_DRIFT_CYCLES: usize = 100;
/// Time samples of the period along which joint limits are checked (as
/// `cyclik extremals` does).
const LIMIT_SAMPLES: usize = 201;
/// H to which cyclik's motion is re-closed each cycle in Fig. 10 (as in Fig. 8).
const CLOSE_H: f64 = 1e-20;

/// One periodic extremal of the Panda problem with its label.
#[derive(Clone, Debug)]
pub struct PandaExtremal {
    /// E1..Ek in the order of μ (winding is null for spatial arms)
    pub label: String,
    /// the extremal found by [`cyclik::extremals`]
    pub extremal: Extremal,
    /// the most any joint leaves its limits along the motion (rad)
    pub max_limit_violation: f64,
}

/// The Panda part of the report.
pub struct PandaReport {
    /// the problem of data/panda-circle.toml
    pub problem: SpecProblem,
    /// the μ range of the sweep and the extremal search, [−w, w]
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

/// The problem of data/panda-circle.toml from the compiled-in copies.
pub fn panda_problem() -> Result<(SpecProblem, StartInfo), Error> {
    let spec = ProblemSpec::from_toml(PANDA_PROBLEM).map_err(|message| Error::ProblemFile {
        path: "data/panda-circle.toml".into(),
        message,
    })?;
    let robot =
        Robot::from_str_named(PANDA_URDF, "data/robots/panda.urdf", &spec.chain_options()?)?;
    spec.build_robot(robot)
}

/// Runs the Panda computations: the sweep with `samples` samples, the
/// extremals, the drift of both methods.
pub fn compute_panda(samples: usize) -> Result<PandaReport, Error> {
    let (problem, info) = panda_problem()?;
    let w = problem.start().manipulability();
    let range = (-w, w);
    let sweep = problem.sweep(&linspace(-w, w, samples))?;
    let found = problem.extremals(
        ExtremalOptions::default()
            .range(-w, w)
            .samples(PANDA_SWEEP_SAMPLES),
    )?;
    let times = linspace(0.0, problem.task().period(), LIMIT_SAMPLES);
    let n = cyclik::Chain::dof(problem.chain());
    let mut labelled = vec![];
    for (k, e) in found.into_iter().enumerate() {
        let states = problem.trajectory(&e.shot.mu, &times)?;
        labelled.push(PandaExtremal {
            label: format!("E{}", k + 1),
            max_limit_violation: info.limit_violation(states.iter().map(|y| &y[..n])),
            extremal: e,
        });
    }
    let global = labelled
        .iter()
        .find(|e| e.extremal.global)
        .ok_or_else(|| Error::BadInput {
            what: "reproduce",
            message: format!(
                "no periodic extremal of the Panda problem in [{}, {}]",
                -w, w
            ),
        })?;
    let drift_local = problem.drift(PANDA_DRIFT_CYCLES)?;
    let drift_closed =
        problem.repeat_solution(&global.extremal.shot.mu, PANDA_DRIFT_CYCLES, CLOSE_H)?;
    Ok(PandaReport {
        problem,
        range,
        sweep,
        extremals: labelled,
        drift_local,
        drift_closed,
    })
}

impl PandaReport {
    /// The global extremal (the least cost).
    pub fn global(&self) -> Option<&PandaExtremal> {
        self.extremals.iter().find(|e| e.extremal.global)
    }

    /// (file name, contents) of the Panda CSV files.
    pub fn csv_files(&self) -> Vec<(&'static str, String)> {
        let rows = self
            .drift_local
            .iter()
            .zip(&self.drift_closed)
            .enumerate()
            .map(|(k, (l, c))| vec![(k + 1).to_string(), fmt_num(*l), fmt_num(*c)]);
        vec![
            ("fig9-panda-sweep.csv", crate::sweep_csv(&self.sweep)),
            ("fig10-panda-drift.csv", csv_of("cycle,local,closed", rows)),
        ]
    }

    /// Fig. 9 (two panels: H and r) and Fig. 10.
    pub fn figures(&self) -> Result<Vec<(&'static str, Rendered)>, Error> {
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
        let fig9 = Figure::new(
            "Fig. 9: the Panda holding its tool orientation on a 10 cm circle, (a) H(μ), (b) r(μ)",
            vec![
                Panel::new(mu_axis(), Axis::new("H / rad²"), h).titled("(a) closure H"),
                Panel::new(mu_axis(), Axis::new("r / (rad²/s)"), r).titled("(b) velocity cost r"),
            ],
        )
        .width(1280.0);
        let fig10 = drift_figure(
            &format!("Fig. 10: Panda drift over {PANDA_DRIFT_CYCLES} cycles"),
            &self.drift_local,
            "cyclik: global extremal, re-closed",
            &self.drift_closed,
        );
        Ok(vec![
            ("fig9.svg", render(&fig9).map_err(plot_err)?),
            ("fig10.svg", render(&fig10).map_err(plot_err)?),
        ])
    }

    /// The second table of table.md: one row per extremal.
    pub fn table_md(&self) -> String {
        let mut t = String::new();
        let (lo, hi) = self.range;
        let _ = writeln!(t, "\n## The Franka Panda (data/panda-circle.toml)\n");
        let _ = writeln!(
            t,
            "7 joints, a 6-D pose task (the tool orientation held on a 10 cm circle in 1 s), μ scalar; \
             DOP853 at tol {:.0e}; every periodic extremal for μ in [−w, w] = [{lo:.6}, {hi:.6}] rad/s \
             ({PANDA_SWEEP_SAMPLES} samples), labelled by μ (winding is undefined for spatial arms).\n",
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
            "\nDrift after {PANDA_DRIFT_CYCLES} cycles: resolved-rate control {:.4e} rad, cyclik's motion \
             (re-closed each cycle) {:.1e} rad.",
            self.drift_local.last().copied().unwrap_or(f64::NAN),
            self.drift_closed.last().copied().unwrap_or(f64::NAN)
        );
        t
    }
}
