//! What a command that draws can fail with: the library's error, or a figure
//! that could not be drawn (typed, each with its own exit status).

use cyclik::Error;
use cyclik_figures::FigureError;

/// The error of the command line's functions that compute and draw
/// ([`crate::reproduce`], [`crate::views`]): bad input or a failed search
/// from the library, kept as it is, or a figure the drawing code could not
/// make (a bug in cyclik, not the user's input: `cyclik` exits 3 on it).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CliError {
    /// From the library: exit 2 (bad input).
    #[error(transparent)]
    Cyclik(#[from] Error),
    /// A figure could not be drawn: exit 3.
    #[error(transparent)]
    Figure(#[from] FigureError),
}

impl From<cyclik::periodic::PeriodicError> for CliError {
    fn from(e: cyclik::periodic::PeriodicError) -> Self {
        CliError::Cyclik(e.into())
    }
}
