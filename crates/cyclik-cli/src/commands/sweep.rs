//! `cyclik sweep`: H(μ) and r(μ) over a range, as CSV or JSON, computed in
//! chunks and streamed: memory does not grow with `--samples`.

use super::{Ran, build};
use crate::args::SweepArgs;
use crate::failure::Failure;
use crate::format::{fmt_num, one_line};
use crate::json::{SweepJson, SweepSampleJson, line};
use cyclik::Algorithms;
use cyclik::output::Output;
use cyclik::{Error, SpecProblem, SweepSample};
use std::io::{BufRead, BufWriter, Seek, Write};

/// μ values computed in parallel before their rows are written.
const CHUNK: usize = 256;

/// The problem, the μ range, and the run's warnings.
fn checked(a: &SweepArgs) -> Result<(SpecProblem, f64, f64, Vec<String>), Failure> {
    let (p, info) = build(&a.problem)?;
    p.require_scalar("a sweep")?;
    let range = cyclik::bounds::manipulability_range(&p, a.mu_min, a.mu_max)?;
    let (lo, hi) = (range.lo, range.hi);
    if a.samples < 2 {
        return Err(Error::BadInput {
            what: "samples",
            message: format!("{} is too few, at least 2", a.samples),
        }
        .into());
    }
    Ok((p, lo, hi, super::warnings(&info)))
}

/// The samples, chunk by chunk, each handed to `each` before the next is computed.
fn chunks(
    p: &SpecProblem,
    lo: f64,
    hi: f64,
    count: usize,
    mut each: impl FnMut(&[SweepSample]) -> Result<(), Failure>,
) -> Result<(), Failure> {
    let mut start = 0;
    while start < count {
        let end = (start + CHUNK).min(count);
        let mus: Vec<f64> = (start..end)
            .map(|k| cyclik::periodic::linspace_at(lo, hi, count, k))
            .collect();
        each(&p.sweep(&mus)?)?;
        start = end;
    }
    Ok(())
}

fn status(s: &SweepSample) -> String {
    match &s.result {
        Ok(_) => "ok".into(),
        Err(e) => one_line(&e.to_string()),
    }
}

/// Most samples one JSON object may carry in a batch line (the command
/// line's `--json` streams them and has no such cap).
pub(crate) const MAX_JSON_SAMPLES: usize = 100_000;

fn sample_json(s: &SweepSample) -> SweepSampleJson {
    SweepSampleJson {
        mu: s.mu,
        h: s.result.as_ref().ok().map(|r| r.0),
        cost: s.result.as_ref().ok().map(|r| r.1),
        status: status(s),
    }
}

/// The sweep as one JSON object held in memory (a batch line): at most
/// [`MAX_JSON_SAMPLES`] samples.
pub(crate) fn compute(a: &SweepArgs) -> Result<Ran<SweepJson>, Failure> {
    if a.samples > MAX_JSON_SAMPLES {
        return Err(Error::BadInput {
            what: "samples",
            message: format!(
                "{} samples are more than the {MAX_JSON_SAMPLES} one batch result may hold: split the range over several lines, or run `cyclik sweep` (it streams)",
                a.samples
            ),
        }
        .into());
    }
    let (p, lo, hi, warnings) = checked(a)?;
    let mut samples = Vec::with_capacity(a.samples);
    chunks(&p, lo, hi, a.samples, |c| {
        samples.extend(c.iter().map(sample_json));
        Ok(())
    })?;
    let failed = samples.iter().filter(|s| s.status != "ok").count();
    let why = (failed == samples.len()).then(|| every_failed(failed));
    Ok(Ran {
        json: SweepJson {
            samples,
            failed,
            warnings,
        },
        human: String::new(),
        failed: why,
    })
}

fn every_failed(n: usize) -> String {
    format!("every one of the {n} shots of the sweep failed (see the status column)")
}

/// `--json` on the command line: the same object as [`compute`]'s, streamed
/// sample by sample to standard output.
fn stream_json(a: &SweepArgs) -> Result<(), Failure> {
    let (p, lo, hi, warnings) = checked(a)?;
    let mut out = Output::stdout();
    let fail = crate::format::stdout_error;
    // `{"samples":[` ... `],"failed":…}`, as serde writes SweepJson
    let open = "{\"samples\":[";
    out.write_all(open.as_bytes()).map_err(fail)?;
    let (mut count, mut failed) = (0, 0);
    chunks(&p, lo, hi, a.samples, |c| {
        for s in c {
            if count > 0 {
                out.write_all(b",").map_err(fail)?;
            }
            failed += usize::from(s.result.is_err());
            out.write_all(line(&sample_json(s)).as_bytes())
                .map_err(fail)?;
            count += 1;
        }
        Ok(())
    })?;
    let tail = line(&SweepJson {
        samples: vec![],
        failed,
        warnings,
    });
    out.write_all(&tail.as_bytes()[open.len()..])
        .and_then(|()| out.write_all(b"\n"))
        .map_err(fail)?;
    crate::format::commit(out)?;
    if failed == a.samples {
        return Err(Failure::Search(every_failed(failed)));
    }
    Ok(())
}

/// The sweep as CSV. The rows go, with a status column, into an unnamed
/// temporary file (no name in any folder: the system removes it however the
/// run ends); at the end they are copied to the output, the status column
/// dropped when every shot succeeded (the documented header `mu,h,cost`). A
/// file output is written atomically ([`Output`]), standard output directly.
pub(crate) fn run(a: SweepArgs) -> Result<(), Failure> {
    if a.json {
        return stream_json(&a);
    }
    // opened first: a path that cannot be written fails before the work
    let mut out = match &a.out {
        Some(path) => Output::create(path)?,
        None => Output::stdout(),
    };
    let (p, lo, hi, _) = checked(&a)?;
    let scratch_dir = if out.is_stdout() {
        std::env::temp_dir()
    } else {
        match out.path().parent() {
            Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
            _ => ".".into(),
        }
    };
    let scratch_err = |e: std::io::Error| {
        Failure::Input(Error::Io {
            path: scratch_dir.join("(unnamed temporary file)"),
            source: e,
        })
    };
    let raw = tempfile::tempfile_in(&scratch_dir)
        .or_else(|_| tempfile::tempfile())
        .map_err(scratch_err)?;
    let bar = progress(a.samples as u64);
    let mut w = BufWriter::new(raw);
    let mut failed = 0;
    writeln!(w, "mu,h,cost,status").map_err(scratch_err)?;
    let computed = chunks(&p, lo, hi, a.samples, |c| {
        for s in c {
            let mut row = csv::Writer::from_writer(vec![]);
            let (h, cost) = match &s.result {
                Ok((h, c)) => (fmt_num(*h), fmt_num(*c)),
                Err(_) => {
                    failed += 1;
                    (String::new(), String::new())
                }
            };
            // writing into a Vec cannot fail
            let _ = row.write_record([fmt_num(s.mu), h, cost, status(s)]);
            w.write_all(&row.into_inner().unwrap_or_default())
                .map_err(scratch_err)?;
        }
        bar.inc(c.len() as u64);
        Ok(())
    });
    bar.finish_and_clear();
    computed?;
    let mut raw = w.into_inner().map_err(|e| scratch_err(e.into_error()))?;
    raw.rewind().map_err(scratch_err)?;
    let mut lines = std::io::BufReader::new(raw);
    let mut l = String::new();
    loop {
        l.clear();
        if lines.read_line(&mut l).map_err(scratch_err)? == 0 {
            break;
        }
        let row = l.trim_end_matches('\n');
        // every shot succeeded: the documented header, no status column
        let row = match (failed, row.rfind(',')) {
            (0, Some(cut)) => &row[..cut],
            _ => row,
        };
        if let Err(e) = out
            .write_all(row.as_bytes())
            .and_then(|()| out.write_all(b"\n"))
        {
            return Err(crate::format::write_error(&out, e));
        }
    }
    crate::format::commit(out)?;
    if failed == a.samples {
        return Err(Failure::Search(every_failed(failed)));
    }
    Ok(())
}

fn progress(len: u64) -> indicatif::ProgressBar {
    use std::io::IsTerminal;
    if std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new(len)
    } else {
        indicatif::ProgressBar::hidden()
    }
}
