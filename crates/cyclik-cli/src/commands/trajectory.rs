//! Samples of one period of a motion (`--trajectory`, `--rate`) and the seam
//! of the cycle: what jumps from its end back to its start.

use super::ros::RosFormat;
pub(crate) use super::table::Trajectory;
use crate::failure::Failure;
use crate::format::fmt_num;
use crate::json::SeamJson;
use cyclik::output::Output;
use cyclik::{Chain, Error, Shot, SpecProblem, StartInfo, Task};
use std::io::Write;
use std::path::Path;

/// Most rows of a trajectory carried inside one JSON object
/// (`--trajectory -`); a file streams its rows, up to 1e7
/// ([`cyclik::sampling::sample_intervals`]).
pub(crate) const MAX_JSON_ROWS: usize = 100_000;

/// Rows computed and written before the next are computed (a file's rows
/// take memory for this many at a time, not for all).
const CHUNK: usize = 16_384;

/// The intervals of one period for a rate in Hz (`None`: 100 a period).
pub(crate) fn intervals(period: f64, rate: Option<f64>) -> Result<usize, Failure> {
    Ok(cyclik::sampling::sample_intervals(period, rate)?)
}

/// The sample times for a rate in Hz (`None`: 100 samples a period).
pub(crate) fn times(period: f64, rate: Option<f64>) -> Result<Vec<f64>, Failure> {
    Ok(cyclik::sampling::sample_times(period, rate)?)
}

/// (q, q̇, q̈, x) at the times, of the motion from the problem's start with μ.
pub(crate) fn sample(
    p: &SpecProblem,
    (mu, arcs): Motion<'_>,
    ts: &[f64],
) -> Result<Trajectory, Failure> {
    Ok(table(
        p,
        &cyclik::sampling::sample_motion_with(p, mu, arcs, ts).map_err(search)?,
    ))
}

/// A motion: the start's μ and its arcs on the joint limits (none for a
/// free motion).
pub(crate) type Motion<'a> = (&'a [f64], &'a [cyclik::periodic::LimitArc]);

/// The two rows at t = 0 and t = T from a shot's ends, without integrating
/// again: the same states `sample` reaches (the same start, μ and integrator).
pub(crate) fn ends(
    p: &SpecProblem,
    shot: &Shot,
    arcs: &[cyclik::periodic::LimitArc],
) -> Result<Trajectory, Failure> {
    let period = p.task().period();
    let states = [
        (0.0, &shot.q0[..], &shot.qd0[..]),
        (period, &shot.q1[..], &shot.qd1[..]),
    ];
    let samples = cyclik::sampling::samples_at_with(p, arcs, states.into_iter()).map_err(search)?;
    Ok(table(p, &samples))
}

/// The samples as rows t, q, q̇, q̈, x under their column names.
fn table(p: &SpecProblem, samples: &[cyclik::sampling::MotionSample]) -> Trajectory {
    let (n, m) = (p.chain().dof(), p.chain().task_dim());
    let rows = samples
        .iter()
        .map(|s| {
            let mut row = Vec::with_capacity(1 + 3 * n + m);
            row.push(s.t);
            row.extend_from_slice(&s.q);
            row.extend_from_slice(&s.qd);
            row.extend_from_slice(&s.qdd);
            row.extend_from_slice(&s.x);
            row
        })
        .collect();
    let mut columns = vec!["t".to_string()];
    for prefix in ["q", "qd", "qdd"] {
        columns.extend((1..=n).map(|i| format!("{prefix}{i}")));
    }
    columns.extend((1..=m).map(|i| format!("x{i}")));
    Trajectory { columns, rows }
}

/// The seam: q, q̇ and q̈ at the end of the cycle minus at its start.
pub(crate) fn seam(p: &SpecProblem, tr: &Trajectory) -> SeamJson {
    seam_of(p.chain().dof(), &tr.rows[0], &tr.rows[tr.rows.len() - 1])
}

/// The seam from the first and last rows (t, q, q̇, q̈, x) of n joints.
fn seam_of(n: usize, first: &[f64], last: &[f64]) -> SeamJson {
    let jump = |from: usize| (from..from + n).map(|i| last[i] - first[i]).collect();
    SeamJson {
        q: jump(1),
        qd: jump(1 + n),
        qdd: jump(1 + 2 * n),
    }
}

/// Writes one period as CSV, atomically, its rows computed and streamed
/// [`CHUNK`] at a time; returns the seam (from the first and last rows).
fn write_csv(
    p: &SpecProblem,
    motion: Motion<'_>,
    path: &Path,
    rate: Option<f64>,
) -> Result<SeamJson, Failure> {
    let period = p.task().period();
    let k = intervals(period, rate)?;
    let mut out = Output::create(path)?;
    let (mut first, mut last) = (None, None);
    let mut start = 0;
    while start <= k {
        let end = (start + CHUNK).min(k + 1);
        let ts: Vec<f64> = (start..end)
            .map(|i| cyclik::sampling::sample_time(period, k, i))
            .collect();
        let tr = sample(p, motion, &ts)?;
        let mut w = csv::Writer::from_writer(vec![]);
        // writing into a Vec cannot fail
        if start == 0 {
            let _ = w.write_record(&tr.columns);
        }
        for row in &tr.rows {
            let _ = w.write_record(row.iter().map(|v| fmt_num(*v)));
        }
        let bytes = w.into_inner().unwrap_or_default();
        out.write_all(&bytes)
            .map_err(|e| crate::format::write_error(&out, e))?;
        if first.is_none() {
            first = tr.rows.first().cloned();
        }
        last = tr.rows.last().cloned();
        start = end;
    }
    crate::format::commit(out)?;
    let (Some(first), Some(last)) = (first, last) else {
        return Err(Failure::Search("the trajectory has no rows".into()));
    };
    Ok(seam_of(p.chain().dof(), &first, &last))
}

fn search(e: cyclik::periodic::PeriodicError) -> Failure {
    if e.is_search_failure() {
        Failure::Search(format!(
            "the trajectory could not be sampled: {}",
            crate::format::one_line(&e.to_string())
        ))
    } else {
        e.into()
    }
}

/// What `--trajectory` asks for.
pub(crate) enum Wanted<'a> {
    /// the seam only
    Seam,
    /// a CSV file
    File(&'a Path),
    /// rows in the JSON (`--trajectory -`)
    Json,
    /// a ROS 2 JointTrajectory (`.yaml`, `.yml` or `.json`)
    Ros(&'a Path, RosFormat),
}

impl<'a> Wanted<'a> {
    pub(crate) fn of(arg: &'a Option<std::path::PathBuf>) -> Self {
        let ext = |p: &Path| {
            p.extension()
                .and_then(|e| e.to_str())
                .map(str::to_ascii_lowercase)
        };
        match arg {
            None => Wanted::Seam,
            Some(p) if p.as_os_str() == "-" => Wanted::Json,
            Some(p) => match ext(p).as_deref() {
                Some("yaml" | "yml") => Wanted::Ros(p, RosFormat::Yaml),
                Some("json") => Wanted::Ros(p, RosFormat::Json),
                _ => Wanted::File(p),
            },
        }
    }
}

/// What `--trajectory` asks for, with `--rate` and `--trajectory-cycles`.
pub(crate) struct Request<'a> {
    pub(crate) wanted: Wanted<'a>,
    pub(crate) rate: Option<f64>,
    /// cycles of a ROS 2 trajectory (1 when not given)
    pub(crate) cycles: Option<usize>,
}

/// What was sampled: the seam, the rows of `--trajectory -`, and a warning
/// (already printed on stderr) for the JSON's `warnings`.
pub(crate) struct Sampled {
    pub(crate) seam: SeamJson,
    pub(crate) rows: Option<Trajectory>,
    pub(crate) warning: Option<String>,
}

/// Samples the motion, writes or returns what was asked, and the seam.
///
/// `shot`, when given, is a shot of `p` at `mu` from `p`'s own start: for the
/// seam alone its two ends are used, with no second integration.
pub(crate) fn run(
    p: &SpecProblem,
    info: &StartInfo,
    motion: Motion<'_>,
    shot: Option<&Shot>,
    req: Request<'_>,
) -> Result<Sampled, Failure> {
    let period = p.task().period();
    let rate = req.rate;
    if rate.is_some() && matches!(req.wanted, Wanted::Seam) {
        return Err(Error::BadInput {
            what: "rate",
            message: "--rate is given without --trajectory, which it is the rate of: give --trajectory FILE.csv (or -), or drop --rate".into(),
        }
        .into());
    }
    if req.cycles.is_some() && !matches!(req.wanted, Wanted::Ros(..)) {
        return Err(Error::BadInput {
            what: "trajectory-cycles",
            message: "repeats the cycle in a ROS 2 trajectory, and no --trajectory FILE.yaml (or .json) is given; a CSV holds one cycle: give --trajectory FILE.yaml, or drop --trajectory-cycles".into(),
        }
        .into());
    }
    let only = |seam| Sampled {
        seam,
        rows: None,
        warning: None,
    };
    match req.wanted {
        Wanted::Seam => {
            let tr = match shot {
                Some(shot) => ends(p, shot, motion.1)?,
                None => sample(p, motion, &[0.0, period])?,
            };
            Ok(only(seam(p, &tr)))
        }
        Wanted::File(path) => Ok(only(write_csv(p, motion, path, rate)?)),
        Wanted::Json => {
            let k = intervals(period, rate)?;
            if k + 1 > MAX_JSON_ROWS {
                return Err(Error::BadInput {
                    what: "rate",
                    message: format!(
                        "{} rows are more than the {MAX_JSON_ROWS} one JSON object may carry: give a lower --rate, or a file (--trajectory FILE.csv streams its rows)",
                        k + 1
                    ),
                }
                .into());
            }
            let tr = sample(p, motion, &times(period, rate)?)?;
            Ok(Sampled {
                seam: seam(p, &tr),
                rows: Some(tr),
                warning: None,
            })
        }
        Wanted::Ros(path, format) => {
            let cycles = req.cycles.unwrap_or(1);
            let k = intervals(period, rate)?;
            let most = cyclik::sampling::JointTrajectory::MAX_POINTS;
            if k.saturating_mul(cycles).saturating_add(1) > most {
                return Err(Error::BadInput {
                    what: "trajectory",
                    message: format!(
                        "{cycles} cycles of {k} intervals are more than the {most} points one ROS 2 trajectory may hold: give a lower --rate or fewer --trajectory-cycles"
                    ),
                }
                .into());
            }
            let tr = sample(p, motion, &times(period, rate)?)?;
            let seam = seam(p, &tr);
            super::ros::write(p, info, &tr, cycles, path, format)?;
            let warning = super::ros::seam_warning(p, info, &seam, cycles);
            if let Some(w) = &warning {
                eprintln!("cyclik: warning: {w}");
            }
            Ok(Sampled {
                seam,
                rows: None,
                warning,
            })
        }
    }
}
