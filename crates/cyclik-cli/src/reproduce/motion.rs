//! The arm in motion: a solution sampled frame by frame, the local method
//! q̇ = J⁺ẋ sampled over K cycles, and both as animated SVG (`cyclik animate`,
//! and `motion-a.svg`, `drift-compare.svg` of `cyclik reproduce`).

use crate::CliError;
use cyclik::Algorithms;
use cyclik::Error;
use cyclik::PlanarProblem as Problem;
use cyclik::kinematics::PlanarChain;
use cyclik::periodic::linspace;
use cyclik::{Chain, Task};
use cyclik_figures::{AnimatedSvg, Animation, ArmTrack, PALETTE, animate};

/// Frames per period of a one-arm animation.
pub const FRAMES_PER_PERIOD: usize = 96;
/// Frames per period of a comparison (many cycles: a smaller file).
pub const COMPARE_FRAMES_PER_PERIOD: usize = 48;
/// Cycles of `drift-compare.svg`.
pub const COMPARE_CYCLES: usize = 10;

/// The base and the end of every link of `chain` at posture `q`.
pub fn arm_points(chain: &PlanarChain, q: &[f64]) -> Vec<(f64, f64)> {
    let mut pts = vec![(0.0, 0.0)];
    for i in 0..chain.dof() {
        let p = chain.link_end(i, q);
        pts.push((p[0], p[1]));
    }
    pts
}

/// `cycles` periods of the solution with null-space start `mu`, sampled
/// `per_period` times a period: one period integrated and replayed
/// (it closes: q(T) = q(0) to the search's tolerance). Times in periods.
pub fn periodic_frames(
    problem: &Problem,
    mu: &[f64],
    cycles: usize,
    per_period: usize,
) -> Result<(Vec<f64>, Vec<Vec<(f64, f64)>>), Error> {
    let period = problem.task().period();
    let per_period = per_period.max(2);
    let times = linspace(0.0, period, per_period + 1);
    let qs = problem.trajectory(mu, &times)?;
    let mut t = vec![];
    let mut frames = vec![];
    for k in 0..cycles {
        for (i, q) in qs.iter().enumerate() {
            if i == 0 && k > 0 {
                continue;
            }
            t.push(k as f64 + i as f64 / per_period as f64);
            frames.push(arm_points(problem.chain(), q));
        }
    }
    Ok((t, frames))
}

fn task_path(problem: &Problem) -> Vec<(f64, f64)> {
    let period = problem.task().period();
    linspace(0.0, period, 241)
        .into_iter()
        .map(|t| {
            let (x, _, _) = problem.task().eval(t);
            (x[0], x[1])
        })
        .collect()
}

/// One arm over `cycles` periods of the solution from `mu`.
pub fn motion_svg(
    problem: &Problem,
    mu: &[f64],
    cycles: usize,
    label: &str,
) -> Result<AnimatedSvg, CliError> {
    let (times, frames) = periodic_frames(problem, mu, cycles.max(1), FRAMES_PER_PERIOD)?;
    let mut a = Animation::new(
        &format!("cyclik: {label}, one period"),
        times,
        task_path(problem),
        vec![ArmTrack {
            label: format!(
                "{} cost, μ = {:.5}",
                problem.cost().name(),
                mu.first().copied().unwrap_or(0.0)
            )
            .replace('-', "−"),
            frames,
            color: PALETTE[0],
        }],
    );
    if cycles > 1 {
        a.title = format!("cyclik: {label}, {cycles} cycles");
    }
    a.panel_width = 640.0;
    Ok(animate(&a)?)
}

/// Side by side over `cycles` periods: resolved-rate control, whose posture
/// wanders, and the periodic solution from `mu`, which closes.
pub fn compare_svg(problem: &Problem, mu: &[f64], cycles: usize) -> Result<AnimatedSvg, CliError> {
    let cycles = cycles.max(1);
    let (times, global) = periodic_frames(problem, mu, cycles, COMPARE_FRAMES_PER_PERIOD)?;
    let period = problem.task().period();
    let abs: Vec<f64> = times.iter().map(|t| t * period).collect();
    let local = problem
        .local_motion(&abs)?
        .iter()
        .map(|q| arm_points(problem.chain(), q))
        .collect();
    let a = Animation::new(
        &format!("{cycles} cycles of the same task: local pseudo-inverse vs cyclik"),
        times,
        task_path(problem),
        vec![
            ArmTrack {
                label: "local: q̇ = J⁺ẋ (drifts)".into(),
                frames: local,
                color: PALETTE[5],
            },
            ArmTrack {
                label: "cyclik: periodic optimum (closes)".into(),
                frames: global,
                color: PALETTE[0],
            },
        ],
    );
    Ok(animate(&a)?)
}
