//! What went wrong in a command, and with which exit status.

use crate::CliError;
use cyclik::Error;
use cyclik::periodic::PeriodicError;

/// What went wrong, and with which exit status.
pub(crate) enum Failure {
    /// bad input: exit 2, one line on stderr
    Input(Error),
    /// a search or shot that failed: exit 1, the output already printed,
    /// this one-line reason goes to stderr
    Search(String),
    /// a figure that could not be drawn (a bug in cyclik, not the input):
    /// exit 3, this one-line reason on stderr
    Internal(String),
    /// the reader of standard output went away (`cyclik sweep | head`): stop
    /// quietly, exit 0, as ripgrep and the coreutils' filters do
    Closed,
}

impl From<Error> for Failure {
    fn from(e: Error) -> Self {
        Failure::Input(e)
    }
}

impl From<PeriodicError> for Failure {
    fn from(e: PeriodicError) -> Self {
        Failure::Input(e.into())
    }
}

impl From<CliError> for Failure {
    fn from(e: CliError) -> Self {
        match e {
            CliError::Cyclik(e) => Failure::Input(e),
            CliError::Figure(e) => Failure::Internal(format!(
                "internal error: {e}; this is a bug in cyclik, not in the input: please report it with the command line"
            )),
        }
    }
}

impl Failure {
    /// The exit status: 0 for a closed output, 1 for a search that did not
    /// converge, 2 for bad input, 3 for an internal error.
    pub(crate) fn exit_code(&self) -> u8 {
        match self {
            Failure::Closed => 0,
            Failure::Search(_) => 1,
            Failure::Input(_) => 2,
            Failure::Internal(_) => 3,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cyclik_figures::FigureError;

    #[test]
    fn a_figure_that_cannot_be_drawn_is_an_internal_error_not_bad_input() {
        let f = Failure::from(CliError::Figure(FigureError("no frames".into())));
        assert_eq!(f.exit_code(), 3);
        let Failure::Internal(line) = f else {
            panic!("not internal")
        };
        assert!(line.contains("figure: no frames") && line.contains("a bug in cyclik"));
        let bad = Error::BadInput {
            what: "samples",
            message: "0".into(),
        };
        assert_eq!(Failure::from(CliError::Cyclik(bad)).exit_code(), 2);
    }
}
