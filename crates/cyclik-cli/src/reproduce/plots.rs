//! The paper's Figures 2 to 8 as `cyclik-figures` charts: which data, which
//! axes, which names; the drawing itself is that crate's.

use super::{DRIFT_CYCLES, Report, STROBE, arm, motion};
use crate::CliError;
use cyclik::periodic::{Circle, linspace};
use cyclik_figures::{Axis, Figure, PALETTE, Panel, Rendered, Series, render, strobe};

/// A drift figure (Figs. 8 and 10): ‖q(kT) − q(0)‖ per cycle k on a log
/// axis, the local method against cyclik's `global` (labelled `label`).
pub(super) fn drift_figure(title: &str, local: &[f64], label: &str, global: &[f64]) -> Figure {
    let cycles = |v: &[f64]| {
        v.iter()
            .enumerate()
            .map(|(k, d)| ((k + 1) as f64, *d))
            .collect()
    };
    Figure::new(
        title,
        vec![Panel::new(
            Axis::new("cycle k").integer(),
            Axis::new("‖q(kT) − q(0)‖ / rad").log(),
            vec![
                Series::new("local: q̇ = J⁺ẋ", cycles(local), 1).markers(),
                Series::new(label, cycles(global), 0).markers(),
            ],
        )],
    )
}

const LENGTH_X: &str = "x (length unit)";
const LENGTH_Y: &str = "y (length unit)";

impl Report {
    fn angles(&self, labels: &[&str]) -> Vec<Series> {
        let mut v = vec![];
        for (c, l) in labels.iter().enumerate() {
            let (_, times, ys) = self.traj(l);
            for j in 0..3 {
                let pts = times.iter().zip(ys).map(|(t, y)| (*t, y[j])).collect();
                let s = Series::new(&format!("{l}: θ{}", j + 1), pts, j);
                v.push(if c == 0 { s } else { s.dashed() });
            }
        }
        v
    }

    fn plane(&self, curves: Vec<(String, Vec<(f64, f64)>)>, title: &str) -> Figure {
        let series = curves
            .into_iter()
            .map(|(name, pts)| match name.strip_prefix("path ") {
                Some(l) => {
                    let (c, mu0) = match l {
                        "B" => (3, 5),
                        _ => (0, 0),
                    };
                    Series::new(&format!("path {l} (μ0 = {mu0})"), pts, c)
                        .width(2.2)
                        .travel()
                }
                None => {
                    let (c, set) = if name.contains("1/2") {
                        (2, "self-motion set of x(T/2)")
                    } else {
                        (4, "self-motion set of x(0)")
                    };
                    let s = Series::new(set, pts, c).dashed().width(1.6);
                    // one legend entry per set, not per piece
                    if name.ends_with(" #1") {
                        s
                    } else {
                        s.unnamed()
                    }
                }
            })
            .collect();
        let panel = Panel::new(Axis::new("θ2 / rad"), Axis::new("θ3 / rad"), series).equal_aspect();
        Figure::new(title, vec![panel])
    }

    fn stick_panel(&self, label: &str, title: &str) -> Panel {
        let chain = arm();
        let (_, times, ys) = self.traj(label);
        let step = ((times.len() - 1) / (STROBE - 1)).max(1);
        let frames: Vec<Vec<(f64, f64)>> = (0..times.len())
            .step_by(step)
            .map(|k| motion::arm_points(&chain, &ys[k][..3]))
            .collect();
        let circle = Circle::paper();
        let path: Vec<(f64, f64)> = linspace(0.0, 1.0, 241)
            .into_iter()
            .map(|t| {
                let (x, _, _) = cyclik::Task::eval(&circle, t);
                (x[0], x[1])
            })
            .collect();
        let mut series = strobe(
            &frames,
            "start posture (t = 0)",
            &format!("arm every T/{}", STROBE - 1),
            PALETTE[0],
        );
        series.push(
            Series::new("task circle, tip path", path, 1)
                .width(2.4)
                .travel(),
        );
        Panel::new(Axis::new(LENGTH_X), Axis::new(LENGTH_Y), series)
            .equal_aspect()
            .titled(title)
    }

    /// Every figure drawn, with where its legend went.
    pub fn figures(&self) -> Result<Vec<(&'static str, Rendered)>, CliError> {
        let ok = |s: &super::SweepSample| s.result.as_ref().ok().map(|r| (s.mu, *r));
        let sweep_h = self
            .sweep
            .iter()
            .filter_map(ok)
            .map(|(m, (h, _))| (m, h))
            .collect();
        let sweep_r = self
            .sweep
            .iter()
            .filter_map(ok)
            .map(|(m, (_, r))| (m, 0.02 * r))
            .collect();
        let fig2 = Figure::new(
            "Fig. 2: H(μ) and r(μ) from posture A (Task 1)",
            vec![Panel::new(
                Axis::new("μ / (rad/s)"),
                Axis::new("H / rad²,  0.02 r / (rad²/s)"),
                vec![
                    Series::new("H = ½‖q(T) − q(0)‖²", sweep_h, 0),
                    Series::new("0.02 r (velocity cost)", sweep_r, 1).dashed(),
                ],
            )],
        );
        let time = || Axis::new("t / T").pad(0.0);
        let fig3 = Figure::new(
            "Fig. 3: joint angles of solutions A (solid) and B (dashed)",
            vec![Panel::new(
                time(),
                Axis::new("θ / rad"),
                self.angles(&["A", "B"]),
            )],
        );
        let fig5 = Figure::new(
            "Fig. 5: joint angles of solution C",
            vec![Panel::new(
                time(),
                Axis::new("θ / rad"),
                self.angles(&["C"]),
            )],
        );
        let fig4 = self.plane(
            self.plane_curves(&self.problem_a, &["A", "B"]),
            "Fig. 4: (θ2, θ3) plane, paths A and B",
        );
        let fig6 = self.plane(
            self.plane_curves(&self.problem_c, &["C"]),
            "Fig. 6: (θ2, θ3) plane, path C",
        );
        // both panels over the same ranges, so that the arms compare
        let mut sticks = vec![
            self.stick_panel("A", "(a) velocity norm, solution A"),
            self.stick_panel("kinetic", "(b) kinetic-energy optimum"),
        ];
        let all = || {
            sticks
                .iter()
                .flat_map(|p| p.series.iter().flat_map(|s| s.points.iter()))
        };
        let span = |f: fn(&(f64, f64)) -> f64| {
            let (lo, hi) = all()
                .map(f)
                .fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(v), b.max(v)));
            let pad = 0.04 * (hi - lo);
            (lo - pad, hi + pad)
        };
        let ((x0, x1), (y0, y1)) = (span(|p| p.0), span(|p| p.1));
        for p in &mut sticks {
            p.x.range = Some((x0, x1));
            p.y.range = Some((y0, y1));
        }
        let fig7 = Figure::new(
            "Fig. 7: stroboscopic motion, (a) solution A, (b) kinetic-energy optimum",
            sticks,
        )
        .width(1280.0);
        let fig8 = drift_figure(
            &format!("Fig. 8: drift over {DRIFT_CYCLES} cycles from posture A"),
            &self.drift_local,
            "global: cyclik, re-solved",
            &self.drift_global,
        );
        let mut out = vec![];
        for (name, f) in [
            ("fig2.svg", fig2),
            ("fig3.svg", fig3),
            ("fig4.svg", fig4),
            ("fig5.svg", fig5),
            ("fig6.svg", fig6),
            ("fig7.svg", fig7),
            ("fig8.svg", fig8),
        ] {
            out.push((name, render(&f)?));
        }
        out.extend(self.panda.figures()?);
        out.extend(self.ur5.figures()?);
        out.extend(self.limits.figures()?);
        Ok(out)
    }

    /// (file name, contents) of every SVG: the figures, the motion of
    /// solution A and the drift comparison (both animated).
    pub fn svg_files(&self) -> Result<Vec<(&'static str, String)>, CliError> {
        let mut out: Vec<(&'static str, String)> = self
            .figures()?
            .into_iter()
            .map(|(n, r)| (n, r.svg))
            .collect();
        let mu = &self.a.shot.mu;
        out.push((
            "motion-a.svg",
            motion::motion_svg(&self.problem_a, mu, 1, "solution A (velocity norm)")?.svg,
        ));
        out.push((
            "drift-compare.svg",
            motion::compare_svg(&self.problem_a, mu, motion::COMPARE_CYCLES)?.svg,
        ));
        Ok(out)
    }
}
