//! What went wrong in a command, and with which exit status.

use cyclik::{Error, PeriodicError};

/// What went wrong, and with which exit status.
pub(crate) enum Failure {
    /// bad input: exit 2, one line on stderr
    Input(Error),
    /// a search or shot that failed: exit 1, the output already printed,
    /// this one-line reason goes to stderr
    Search(String),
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
