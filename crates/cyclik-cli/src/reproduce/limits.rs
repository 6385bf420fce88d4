//! Fig. 13: joint limits respected. The joint angles over one cycle of the
//! unconstrained and the constrained optimum beside their limits: (a) the
//! paper's Task 1 from posture A with joint 2 held at most at −0.45 rad
//! (`cyclik solve --lower=-3,-3,-3 --upper=3,-0.45,3`, the case the
//! collocation reference checks), (b) the Panda's kinetic fully periodic
//! optimum on data/panda-circle.toml, which leaves joint 2's lower limit
//! (`cyclik periodic --problem data/panda-circle.toml --cost kinetic`).

use super::{csv_of, robots};
use crate::CliError;
use crate::fmt_num;
use cyclik::Algorithms;
use cyclik::bounds::{PeriodicRespected, Respected};
use cyclik::periodic::{LimitArc, linspace};
use cyclik::{Error, PeriodicOptions, ProblemSpec, SearchOptions, SpecProblem, StartInfo};
use cyclik_figures::{Axis, Figure, Panel, Rendered, Series, render};
use std::fmt::Write as _;

/// Time samples of each motion over the period.
const SAMPLES: usize = 401;

/// One case of Fig. 13: the free and the constrained motion.
pub struct LimitCase {
    /// the case, in the CSV's first column
    pub name: &'static str,
    /// the command that gives the constrained motion
    pub command: &'static str,
    /// the joints' names
    pub joint_names: Vec<String>,
    /// the joints' limits (as respect holds them)
    pub limits: Vec<Option<(f64, f64)>>,
    /// the sample times
    pub times: Vec<f64>,
    /// q of the free optimum at the times
    pub free: Vec<Vec<f64>>,
    /// q of the constrained optimum at the times
    pub inside: Vec<Vec<f64>>,
    /// the free optimum's cost
    pub free_cost: f64,
    /// the constrained optimum's cost
    pub cost: f64,
    /// how far the free optimum leaves the limits
    pub free_violation: f64,
    /// how far the constrained one does (round-off)
    pub violation: f64,
    /// the constrained optimum's arcs on the limits
    pub arcs: Vec<LimitArc>,
}

/// Both cases of Fig. 13.
pub struct LimitsReport {
    /// the paper's Task 1, q2 ≤ −0.45, fixed start
    pub planar: LimitCase,
    /// the Panda's kinetic fully periodic optimum
    pub panda: LimitCase,
}

fn failed(what: &str) -> Error {
    Error::BadInput {
        what: "reproduce",
        message: format!("{what}: no motion inside the limits"),
    }
}

fn states_q(states: Vec<Vec<f64>>, n: usize) -> Vec<Vec<f64>> {
    states.into_iter().map(|y| y[..n].to_vec()).collect()
}

fn violation(
    p: &SpecProblem,
    info: &StartInfo,
    mu: &[f64],
    arcs: &[LimitArc],
) -> Result<f64, Error> {
    Ok(cyclik::bounds::max_limit_violation_with(p, mu, arcs, &info.limits)?.unwrap_or(0.0))
}

fn planar() -> Result<LimitCase, Error> {
    let spec = ProblemSpec::from_toml("lower = [-3.0, -3.0, -3.0]\nupper = [3.0, -0.45, 3.0]")
        .map_err(|message| Error::BadInput {
            what: "reproduce",
            message,
        })?;
    let (p, info) = spec.build_any()?;
    let free = p.solve_newton(&[0.0], SearchOptions::default())?;
    let mu = free.shot.mu.clone();
    let Some(Respected::Inside(w)) = cyclik::bounds::respect_limits(&p, &info, &mu)? else {
        return Err(failed("Task 1 with q2 ≤ −0.45"));
    };
    let times = linspace(0.0, 1.0, SAMPLES);
    Ok(LimitCase {
        name: "task1",
        command: "cyclik solve --lower=-3,-3,-3 --upper=3,-0.45,3",
        joint_names: info.joint_names.clone(),
        limits: info.narrowed_limits(),
        free: states_q(p.trajectory(&mu, &times)?, 3),
        inside: states_q(p.trajectory_within(&w.mu, &w.arcs, &times)?, 3),
        times,
        free_cost: free.shot.cost,
        cost: w.cost,
        free_violation: violation(&p, &info, &mu, &[])?,
        violation: violation(&p, &info, &w.mu, &w.arcs)?,
        arcs: w.arcs,
    })
}

fn panda() -> Result<LimitCase, Error> {
    let demo = robots::PANDA;
    let text = format!("{}\ncost = \"kinetic\"\n", demo.problem_text);
    let (p, info) = robots::demo_problem_of(&demo, &text)?;
    let s = p.solve_periodic(&[0.0], PeriodicOptions::default())?;
    let from = p.with_start(&s.shot.q0)?;
    let n = s.shot.q0.len();
    let mu = vec![-from.start().null().mul_t(&s.shot.qd0)[0]];
    let Some(PeriodicRespected::Inside(b)) = cyclik::bounds::respect_periodic(&from, &info, &mu)?
    else {
        return Err(failed("the Panda's kinetic periodic optimum"));
    };
    let (q, m, w) = *b;
    let times = linspace(0.0, 1.0, SAMPLES);
    Ok(LimitCase {
        name: "panda",
        command: "cyclik periodic --problem data/panda-circle.toml --cost kinetic",
        joint_names: info.joint_names.clone(),
        limits: info.narrowed_limits(),
        free: states_q(from.trajectory(&mu, &times)?, n),
        inside: states_q(q.trajectory_within(&m, &w.within.arcs, &times)?, n),
        times,
        free_cost: s.shot.cost,
        cost: w.within.cost,
        free_violation: violation(&from, &info, &mu, &[])?,
        violation: violation(&q, &info, &m, &w.within.arcs)?,
        arcs: w.within.arcs,
    })
}

/// Runs both cases.
pub fn compute_limits() -> Result<LimitsReport, Error> {
    Ok(LimitsReport {
        planar: planar()?,
        panda: panda()?,
    })
}

impl LimitCase {
    /// The joints drawn: those the free motion takes outside or the
    /// constrained one rests on a limit; every joint of a 3-joint arm.
    fn shown(&self) -> Vec<usize> {
        let n = self.joint_names.len();
        if n <= 3 {
            return (0..n).collect();
        }
        (0..n)
            .filter(|&j| {
                self.arcs.iter().any(|a| a.joint == j)
                    || self.limits[j]
                        .is_some_and(|(lo, hi)| self.free.iter().any(|q| q[j] < lo || q[j] > hi))
            })
            .collect()
    }

    fn panel(&self, title: &str) -> Panel {
        let mut series = vec![];
        let (t0, t1) = (self.times[0], self.times[self.times.len() - 1]);
        for (c, j) in self.shown().into_iter().enumerate() {
            let name = &self.joint_names[j];
            let pts =
                |qs: &[Vec<f64>]| self.times.iter().zip(qs).map(|(t, q)| (*t, q[j])).collect();
            series.push(Series::new(&format!("{name}, free optimum"), pts(&self.free), c).dashed());
            series.push(
                Series::new(&format!("{name}, inside the limits"), pts(&self.inside), c).width(2.2),
            );
            if let Some((lo, hi)) = self.limits[j] {
                for (side, b) in [("lower", lo), ("upper", hi)] {
                    let all = self.free.iter().chain(&self.inside).map(|q| q[j]);
                    let (a, z) = all.fold((f64::MAX, f64::MIN), |(a, z), v| (a.min(v), z.max(v)));
                    // a limit within the motion's span (or just beyond it)
                    if b >= a - 0.1 * (z - a) && b <= z + 0.1 * (z - a) {
                        series.push(
                            Series::new(
                                &format!("{name}, {side} limit"),
                                vec![(t0, b), (t1, b)],
                                4,
                            )
                            .width(1.2),
                        );
                    }
                }
            }
        }
        Panel::new(Axis::new("t / s"), Axis::new("q / rad"), series).titled(title)
    }

    fn csv_rows(&self) -> Vec<Vec<String>> {
        let mut rows = vec![];
        for (j, name) in self.joint_names.iter().enumerate() {
            let (lo, hi) = self.limits[j].map_or((String::new(), String::new()), |(a, b)| {
                (fmt_num(a), fmt_num(b))
            });
            for (k, t) in self.times.iter().enumerate() {
                rows.push(vec![
                    self.name.to_string(),
                    name.clone(),
                    fmt_num(*t),
                    fmt_num(self.free[k][j]),
                    fmt_num(self.inside[k][j]),
                    lo.clone(),
                    hi.clone(),
                ]);
            }
        }
        rows
    }

    fn table_row(&self, t: &mut String) {
        let arcs = self
            .arcs
            .iter()
            .map(|a| {
                format!(
                    "{} on its {} limit over [{:.5}, {:.5}]",
                    self.joint_names[a.joint],
                    a.side.name(),
                    a.enter,
                    a.leave
                )
            })
            .collect::<Vec<_>>()
            .join("; ");
        let _ = writeln!(
            t,
            "| `{}` | {:.8} | {:.4} | {:.8} | {:.1e} | {arcs} |",
            self.command, self.free_cost, self.free_violation, self.cost, self.violation
        );
    }
}

impl LimitsReport {
    /// fig13-limits.csv: every joint of both cases.
    pub fn csv_files(&self) -> Vec<(&'static str, String)> {
        let rows = self
            .planar
            .csv_rows()
            .into_iter()
            .chain(self.panda.csv_rows());
        vec![(
            "fig13-limits.csv",
            csv_of("case,joint,t,free,respect,lower,upper", rows),
        )]
    }

    /// Fig. 13.
    pub fn figures(&self) -> Result<Vec<(&'static str, Rendered)>, CliError> {
        let fig = Figure::new(
            "Fig. 13: joint limits respected, the free optimum (dashed) and the least-cost motion inside the limits (solid)",
            vec![
                self.planar.panel("(a) Task 1 from posture A, q2 ≤ −0.45 rad"),
                self.panda.panel("(b) the Panda's kinetic periodic optimum"),
            ],
        )
        .width(1280.0);
        Ok(vec![("fig13.svg", render(&fig)?)])
    }

    /// The section of table.md.
    pub fn table_md(&self) -> String {
        let mut t = String::new();
        let _ = writeln!(t, "\n## Joint limits respected (Fig. 13)\n");
        let _ = writeln!(
            t,
            "The free optimum and the least-cost closed motion inside the limits (`--limits respect`, docs/method.md §5), DOP853 at tol 1e-10; the violations are the true maxima over the period.\n"
        );
        let _ = writeln!(
            t,
            "| command | free cost | free leaves the limits by (rad) | cost inside | violation inside (rad) | arcs on the limits |"
        );
        let _ = writeln!(t, "|---|---|---|---|---|---|");
        self.planar.table_row(&mut t);
        self.panda.table_row(&mut t);
        t
    }
}
