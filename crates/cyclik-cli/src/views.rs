//! A spatial arm in motion (`cyclik animate` of a robot): the points of its
//! chain frame by frame (the base, the origin of every joint's frame, the tip
//! point), a periodic solution replayed over K cycles, the local method
//! q̇ = J⁺ẋ over the same cycles, and both as three orthographic views.

use crate::CliError;
use cyclik::Algorithms;
use cyclik::periodic::{Metric, linspace};
use cyclik::{Chain, Error, Problem, Task};
use cyclik_figures::{
    AnimatedSvg, JointStrip, PALETTE, SpatialTrack, ViewsAnimation, animate_views,
};

/// Frames per period of a one-arm animation.
pub const FRAMES_PER_PERIOD: usize = 96;
/// Frames per period of a comparison (many cycles: a smaller file).
pub const COMPARE_FRAMES_PER_PERIOD: usize = 48;

/// The base-frame origin, the origin of every joint's frame and the tip
/// point of `chain` at posture `q`: the polyline drawn as the arm (a planar
/// chain's lies in z = 0). `None` for a chain without body frames.
pub fn chain_points<C: Chain>(chain: &C, q: &[f64]) -> Option<Vec<[f64; 3]>> {
    let frames = chain.body_frames_in(q)?;
    let x = chain.forward(q);
    let mut tip = [0.0; 3];
    let m = chain.task_dim().min(3);
    tip[..m].copy_from_slice(&x[..m]);
    let mut out = Vec::with_capacity(frames.joints + 2);
    out.push([0.0; 3]);
    out.extend_from_slice(&frames.origin[..frames.joints]);
    out.push(tip);
    Some(out)
}

/// The chain's points of every posture, without the points that coincide
/// with the one before in every frame (the Panda's shoulder and wrist joints
/// share their origins): the same polyline, fewer numbers.
fn points_of<C: Chain>(chain: &C, qs: &[Vec<f64>]) -> Result<Vec<Vec<[f64; 3]>>, Error> {
    let frames = qs
        .iter()
        .map(|q| {
            chain_points(chain, &q[..chain.dof()]).ok_or_else(|| Error::BadInput {
                what: "animate",
                message: "three views need a chain in space (--robot FILE.urdf)".into(),
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let same = |f: &Vec<[f64; 3]>, i: usize| (0..3).all(|k| (f[i][k] - f[i - 1][k]).abs() < 1e-12);
    let points = frames.first().map_or(0, |f| f.len());
    let keep: Vec<usize> = (0..points)
        .filter(|&i| i == 0 || !frames.iter().all(|f| same(f, i)))
        .collect();
    Ok(frames
        .into_iter()
        .map(|f| keep.iter().map(|&i| f[i]).collect())
        .collect())
}

/// The task path's positions over one period (241 points).
pub fn task_path<C: Chain, T: Task, K: Metric>(p: &Problem<C, T, K>) -> Vec<[f64; 3]> {
    linspace(0.0, p.task().period(), 241)
        .into_iter()
        .map(|t| {
            let (x, _, _) = p.task().eval(t);
            [x[0], x[1], x[2]]
        })
        .collect()
}

/// `cycles` periods of the solution with null-space start `mu` (and its
/// arcs on the joint limits, none for a free motion), sampled `per_period`
/// times a period: one period integrated and replayed (it closes: q(T) =
/// q(0) to the search's tolerance). Times in periods.
pub fn periodic_postures<C: Chain, T: Task, K: Metric>(
    p: &Problem<C, T, K>,
    (mu, arcs): (&[f64], &[cyclik::periodic::LimitArc]),
    cycles: usize,
    per_period: usize,
) -> Result<(Vec<f64>, Vec<Vec<f64>>), Error>
where
    Problem<C, T, K>: Algorithms,
{
    let per_period = per_period.max(2);
    let times = linspace(0.0, p.task().period(), per_period + 1);
    let one = if arcs.is_empty() {
        p.trajectory(mu, &times)?
    } else {
        p.trajectory_within(mu, arcs, &times)?
    };
    let (mut times, mut qs) = (vec![], vec![]);
    for k in 0..cycles.max(1) {
        for (i, y) in one.iter().enumerate() {
            if i == 0 && k > 0 {
                continue;
            }
            times.push(k as f64 + i as f64 / per_period as f64);
            qs.push(y[..p.chain().dof()].to_vec());
        }
    }
    Ok((times, qs))
}

/// Three significant digits, no exponent ("0.362", "0.0357").
fn three_digits(v: f64) -> String {
    if !(v > 0.0) || !v.is_finite() {
        return format!("{v}");
    }
    let digits = (2 - v.log10().floor() as i32).clamp(0, 12) as usize;
    format!("{v:.digits$}")
}

fn mu_text(mu: &[f64]) -> String {
    // no "−0.00000": what rounds to zero is shown as zero
    let v: Vec<String> = mu
        .iter()
        .map(|m| if m.abs() < 5e-6 { 0.0 } else { *m })
        .map(|m| format!("{m:.5}"))
        .collect();
    let s = if v.len() == 1 {
        v[0].clone()
    } else {
        format!("({})", v.join(", "))
    };
    s.replace('-', "−")
}

/// The solution from `mu` (with its arcs on the joint limits) over `cycles`
/// periods in three views, and under them each joint's angle beside its
/// limits (less `limit_margin`, what respect keeps), named as `info` names
/// the joints.
pub fn motion_views<C: Chain, T: Task, K: Metric>(
    p: &Problem<C, T, K>,
    (mu, arcs): (&[f64], &[cyclik::periodic::LimitArc]),
    cycles: usize,
    info: &cyclik::StartInfo,
) -> Result<AnimatedSvg, CliError>
where
    Problem<C, T, K>: Algorithms,
{
    let (times, qs) = periodic_postures(p, (mu, arcs), cycles, FRAMES_PER_PERIOD)?;
    let label = "periodic optimum";
    let title = if cycles > 1 {
        format!("cyclik: {label}, {cycles} cycles")
    } else {
        format!("cyclik: {label}, one period")
    };
    let mut a = ViewsAnimation::new(
        &title,
        times,
        task_path(p),
        vec![SpatialTrack::new(
            &format!("{} cost, μ = {}", p.cost().name(), mu_text(mu)),
            points_of(p.chain(), &qs)?,
            PALETTE[0],
        )],
    );
    let m = info.limit_margin;
    a.joints = (0..p.chain().dof())
        .map(|j| {
            let limit = info.limits.get(j).copied().flatten();
            JointStrip::new(
                info.joint_names.get(j).map_or("", String::as_str),
                qs.iter().map(|q| q[j]).collect(),
                limit.map(|(l, _)| l + m),
                limit.map(|(_, u)| u - m),
            )
        })
        .collect();
    Ok(animate_views(&a)?)
}

/// Overlaid in each view over `cycles` periods: the periodic solution from
/// `mu`, which closes, and over it, thinner, resolved-rate control, whose
/// posture wanders (its drift after the last cycle in its legend entry).
pub fn compare_views<C: Chain, T: Task, K: Metric>(
    p: &Problem<C, T, K>,
    mu: &[f64],
    cycles: usize,
) -> Result<AnimatedSvg, CliError>
where
    Problem<C, T, K>: Algorithms,
{
    let cycles = cycles.max(1);
    let (times, global) = periodic_postures(p, (mu, &[]), cycles, COMPARE_FRAMES_PER_PERIOD)?;
    let period = p.task().period();
    let abs: Vec<f64> = times.iter().map(|t| t * period).collect();
    let local = p.local_motion(&abs)?;
    let q0 = p.start().q0();
    let drift = local
        .last()
        .map(|q| {
            q.iter()
                .zip(q0)
                .map(|(a, b)| (a - b).powi(2))
                .sum::<f64>()
                .sqrt()
        })
        .unwrap_or(0.0);
    let cycle_word = if cycles == 1 { "cycle" } else { "cycles" };
    let a = ViewsAnimation::new(
        &format!("{cycles} {cycle_word} of the same task: local pseudo-inverse vs cyclik"),
        times,
        task_path(p),
        vec![
            SpatialTrack::new(
                "cyclik: periodic optimum (closes)",
                points_of(p.chain(), &global)?,
                PALETTE[0],
            ),
            // over cyclik's arm and thinner: where the two coincide, both show
            SpatialTrack {
                width: 2.5,
                ..SpatialTrack::new(
                    &format!(
                        "local: q̇ = J⁺ẋ (drifts {} rad in {cycles} {cycle_word})",
                        three_digits(drift)
                    ),
                    points_of(p.chain(), &local)?,
                    PALETTE[5],
                )
            },
        ],
    );
    Ok(animate_views(&a)?)
}
