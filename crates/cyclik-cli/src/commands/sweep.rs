//! `cyclik sweep`: H(μ) and r(μ) over a range, as CSV streamed in chunks to a
//! temporary file renamed at the end, or as JSON.

use super::{Ran, build, mu_range};
use crate::app::Failure;
use crate::args::SweepArgs;
use crate::format::{fmt_num, one_line};
use crate::json::{SweepJson, SweepSampleJson};
use cyclik::{Error, SpecProblem, SweepSample, sweep};
use std::io::{BufRead, BufWriter, Write};
use std::path::{Path, PathBuf};

/// μ values computed in parallel before their rows are written.
const CHUNK: usize = 256;

/// The problem, the μ range, and the run's warnings.
fn checked(a: &SweepArgs) -> Result<(SpecProblem, f64, f64, Vec<String>), Failure> {
    let (p, info) = build(&a.problem)?;
    p.require_scalar("a sweep")?;
    let (lo, hi) = mu_range(&p, a.mu_min, a.mu_max)?;
    if a.samples < 2 {
        return Err(Error::BadInput {
            what: "samples",
            message: format!("{} is too few, at least 2", a.samples),
        }
        .into());
    }
    Ok((p, lo, hi, super::warnings(&info)))
}

/// The k-th of `count` equally spaced values from lo to hi ([`cyclik::linspace`]).
fn mu_at(lo: f64, hi: f64, count: usize, k: usize) -> f64 {
    lo + (hi - lo) * k as f64 / (count - 1) as f64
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
        let mus: Vec<f64> = (start..end).map(|k| mu_at(lo, hi, count, k)).collect();
        each(&sweep(p, &mus)?)?;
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

/// The sweep as one JSON object (`--json`, and in a batch).
pub(crate) fn compute(a: &SweepArgs) -> Result<Ran<SweepJson>, Failure> {
    let (p, lo, hi, warnings) = checked(a)?;
    let mut samples = Vec::with_capacity(a.samples);
    chunks(&p, lo, hi, a.samples, |c| {
        samples.extend(c.iter().map(|s| SweepSampleJson {
            mu: s.mu,
            h: s.result.as_ref().ok().map(|r| r.0),
            cost: s.result.as_ref().ok().map(|r| r.1),
            status: status(s),
        }));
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

/// The sweep as CSV: rows streamed in chunks with a status column into a
/// temporary file; at the end the status column is dropped when every shot
/// succeeded, and the file renamed over the output (or copied to stdout).
pub(crate) fn run(a: SweepArgs) -> Result<(), Failure> {
    if a.json {
        return compute(&a)?.print(true);
    }
    let (p, lo, hi, _) = checked(&a)?;
    // `--out -` is standard output, as with no --out
    let target = a.out.clone().filter(|p| p.as_os_str() != "-");
    let dir = match target.as_deref().and_then(Path::parent) {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        Some(_) => PathBuf::from("."),
        None => std::env::temp_dir(),
    };
    let name = target
        .as_deref()
        .and_then(Path::file_name)
        .map_or("sweep.csv".into(), |n| n.to_string_lossy().into_owned());
    let pid = std::process::id();
    let raw = dir.join(format!(".{name}.tmp-{pid}"));
    let done = dir.join(format!(".{name}.tmp2-{pid}"));
    let shown = target.clone().unwrap_or_else(|| raw.clone());
    let io = |e: std::io::Error| {
        Failure::Input(Error::Io {
            path: shown.clone(),
            source: e,
        })
    };
    let bar = progress(a.samples as u64);
    let result = (|| -> Result<usize, Failure> {
        let mut w = BufWriter::new(std::fs::File::create(&raw).map_err(io)?);
        writeln!(w, "mu,h,cost,status").map_err(io)?;
        let mut failed = 0;
        chunks(&p, lo, hi, a.samples, |c| {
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
                    .map_err(io)?;
            }
            bar.inc(c.len() as u64);
            Ok(())
        })?;
        w.flush().map_err(io)?;
        drop(w);
        let last = if failed == 0 {
            // every shot succeeded: the documented header, no status column
            let r = std::io::BufReader::new(std::fs::File::open(&raw).map_err(io)?);
            let mut w = BufWriter::new(std::fs::File::create(&done).map_err(io)?);
            for l in r.lines() {
                let l = l.map_err(io)?;
                let cut = l.rfind(',').unwrap_or(l.len());
                writeln!(w, "{}", &l[..cut]).map_err(io)?;
            }
            w.flush().map_err(io)?;
            let _ = std::fs::remove_file(&raw);
            &done
        } else {
            &raw
        };
        match &target {
            Some(t) => {
                std::fs::File::open(last)
                    .and_then(|f| f.sync_all())
                    .map_err(io)?;
                std::fs::rename(last, t).map_err(io)?;
            }
            None => {
                let mut f = std::fs::File::open(last).map_err(io)?;
                // a reader that went away (`| head`) is not an error
                match std::io::copy(&mut f, &mut std::io::stdout().lock()) {
                    Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(io(e))?,
                    _ => {}
                }
                let _ = std::fs::remove_file(last);
            }
        }
        Ok(failed)
    })();
    bar.finish_and_clear();
    if result.is_err() {
        let _ = std::fs::remove_file(&raw);
        let _ = std::fs::remove_file(&done);
    }
    let failed = result?;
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
