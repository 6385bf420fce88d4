//! Parsing, dispatch and exit codes.

use crate::args::{Cli, Cmd};
use crate::failure::Failure;
use crate::format::one_line;
use clap::Parser;
use cyclik::Error;
use cyclik::periodic::PeriodicError;
use std::process::ExitCode;

/// Parses the arguments (the first is the program name) and checks the
/// problem they describe, without running anything: what the fuzz tests call.
pub fn check_args<I, T>(args: I) -> Result<(), String>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cli = Cli::try_parse_from(args).map_err(|e| e.to_string())?;
    match cli.cmd.problem() {
        Some(problem) => problem
            .spec()
            .and_then(|s| s.build_any())
            .map(|_| ())
            .map_err(|e| e.to_string()),
        None => Ok(()),
    }
}

/// Runs the command line; returns the exit status.
pub fn run<I, T>(args: I) -> ExitCode
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            match e.kind() {
                ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
                    let _ = e.print();
                    return ExitCode::SUCCESS;
                }
                ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
                    // no command given: the help on stderr, and bad input
                    eprint!("{}", e.render());
                    return ExitCode::from(2);
                }
                _ => {}
            }
            eprintln!("cyclik: error: {}", clap_line(&e));
            return ExitCode::from(2);
        }
    };
    if let Some(v) = std::env::var_os("CYCLIK_SIMD")
        && v != "baseline"
    {
        eprintln!(
            "cyclik: error: CYCLIK_SIMD is '{}': its one value is baseline (the arithmetic as compiled); unset it for run-time detection",
            v.to_string_lossy()
        );
        return ExitCode::from(2);
    }
    crate::signals::install();
    let Err(failure) = crate::commands::dispatch(cli.cmd) else {
        return ExitCode::SUCCESS;
    };
    match &failure {
        Failure::Closed => {}
        Failure::Search(why) => eprintln!("cyclik: {}", one_line(why)),
        Failure::Input(e) => eprintln!("cyclik: error: {}", input_line(e)),
        Failure::Internal(why) => eprintln!("cyclik: {}", one_line(why)),
    }
    ExitCode::from(failure.exit_code())
}

/// clap's first line, and its "did you mean" / possible values tip.
pub(crate) fn clap_line(e: &clap::Error) -> String {
    let text = e.to_string();
    let mut line = text
        .lines()
        .next()
        .unwrap_or("bad arguments")
        .trim_start_matches("error: ")
        .to_string();
    if let Some(tip) = text
        .lines()
        .map(str::trim)
        .find(|l| l.starts_with("tip:") || l.starts_with("[possible values:"))
    {
        line = format!("{line} ({})", tip.trim_start_matches("tip: "));
    }
    line
}

/// The one line of a bad input, with the way out where there is one.
pub(crate) fn input_line(e: &Error) -> String {
    let mut line = one_line(&e.to_string());
    if let Error::Periodic(PeriodicError::OffPath { .. }) = e {
        line.push_str("; omit --q0 to let cyclik find one, or give --seed");
    }
    line
}

impl Cmd {
    /// The problem options of the command, if it takes them.
    pub(crate) fn problem(&self) -> Option<&crate::args::ProblemArgs> {
        match self {
            Cmd::Solve(a) => Some(&a.problem),
            Cmd::Sweep(a) => Some(&a.problem),
            Cmd::Extremals(a) => Some(&a.problem),
            Cmd::Periodic(a) => Some(&a.problem),
            Cmd::Drift(a) => Some(&a.problem),
            Cmd::Animate(a) => Some(&a.problem),
            Cmd::Inspect(_) => None,
            Cmd::Reproduce(_) | Cmd::Batch(_) => None,
        }
    }
}
