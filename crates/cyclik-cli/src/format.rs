//! Numbers and lines as a person reads them.

use crate::failure::Failure;
use cyclik::SweepSample;
pub use cyclik::periodic::{human, human_vec};

/// A number for CSV: shortest round-trip form; never NaN or inf (empty instead).
pub fn fmt_num(v: f64) -> String {
    if v.is_finite() {
        format!("{v}")
    } else {
        String::new()
    }
}

/// Whitespace folded: one line.
pub fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// The CSV of a sweep: `mu,h,cost`, one row a sample. When a shot failed, the
/// header gains a `status` column naming the failure, and that row's h and
/// cost are empty (the documented header otherwise).
pub fn sweep_csv(samples: &[SweepSample]) -> String {
    let failed = samples.iter().any(|s| s.result.is_err());
    // writing into a Vec cannot fail: the results of write_record are moot
    let mut w = csv::Writer::from_writer(vec![]);
    let header: &[&str] = if failed {
        &["mu", "h", "cost", "status"]
    } else {
        &["mu", "h", "cost"]
    };
    let _ = w.write_record(header);
    for s in samples {
        let mut row = vec![fmt_num(s.mu)];
        match &s.result {
            Ok((h, c)) => {
                row.push(fmt_num(*h));
                row.push(fmt_num(*c));
                if failed {
                    row.push("ok".into());
                }
            }
            Err(e) => {
                row.push(String::new());
                row.push(String::new());
                row.push(one_line(&e.to_string()));
            }
        }
        let _ = w.write_record(&row);
    }
    String::from_utf8(w.into_inner().unwrap_or_default()).unwrap_or_default()
}

/// Writes `text` to standard output and flushes it. A reader that has gone
/// away (`cyclik … | head`) is [`Failure::Closed`]: the command stops quietly
/// (exit 0); any other write error (a full disk) is bad output, exit 2,
/// naming standard output.
pub(crate) fn out(text: &str) -> Result<(), Failure> {
    use std::io::Write;
    let mut so = std::io::stdout().lock();
    so.write_all(text.as_bytes())
        .and_then(|()| so.flush())
        .map_err(stdout_error)
}

/// [`out`] with a newline.
pub(crate) fn outln(text: &str) -> Result<(), Failure> {
    out(&format!("{text}\n"))
}

/// What a failed write to standard output means.
pub(crate) fn stdout_error(e: std::io::Error) -> Failure {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        Failure::Closed
    } else {
        Failure::Input(cyclik::Error::Io {
            path: cyclik::output::STDOUT_NAME.into(),
            source: e,
        })
    }
}

/// What a failed write to an output means: [`stdout_error`] for standard
/// output, else an error naming the file.
pub(crate) fn write_error(out: &cyclik::output::Output, e: std::io::Error) -> Failure {
    if out.is_stdout() {
        stdout_error(e)
    } else {
        Failure::Input(out.error(e))
    }
}

/// [`cyclik::output::Output::commit`], a closed standard output stopping quietly.
pub(crate) fn commit(out: cyclik::output::Output) -> Result<(), Failure> {
    let stdout = out.is_stdout();
    out.commit().map_err(|e| match e {
        cyclik::Error::Io { source, .. } if stdout => stdout_error(source),
        e => Failure::Input(e),
    })
}

#[cfg(test)]
mod tests {
    use cyclik::periodic::human;

    #[test]
    fn numbers_keep_their_digits() {
        assert_eq!(human(2.455), "2.455");
        assert_eq!(human(1e-30), "1e-30");
        assert_eq!(human(-0.03451039), "-0.03451039");
        assert_eq!(human(2.63396361234), "2.6339636");
        assert_eq!(human(0.0), "0");
        assert_eq!(human(15.238436), "15.238436");
        assert_eq!(human(2.6e-9), "2.6e-9");
        assert_eq!(human(3e7), "3e7");
        assert_eq!(human(f64::NAN), "not finite");
    }
}
