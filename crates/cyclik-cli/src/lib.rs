//! The `cyclik` command line, as a library so that tests and `cargo xtask`
//! can drive it.
//!
//! Every command reads a planar problem (flags, or a TOML problem file with
//! the same keys; see `cyclik::ProblemSpec`), runs one of the facade's
//! searches and prints a human summary or one JSON object (`--json`; every
//! field is documented in docs/json.md and comes from the typed structs of
//! [`json`]). Exit status: 0 on success, 1 when a search did not converge or
//! a shot failed on the way (the output still says what was reached, and
//! stderr says why in one line), 2 on bad input (one line on stderr), 3 on
//! an internal error ([`CliError::Figure`]: a figure that could not be drawn,
//! a bug in cyclik and not in the input).
//!
//! ```
//! // parse and check a command line without running it
//! assert!(cyclik_cli::check_args(["cyclik", "solve", "--links", "3,2.5,2"]).is_ok());
//! assert!(cyclik_cli::check_args(["cyclik", "solve", "--links", "3,-2.5,2"]).is_err());
//! ```
//!
//! Architecture invariant: the command line only parses, calls the facade and
//! formats; no numerics live here (the figures' data in [`reproduce`] are
//! assembled from the facade's searches).
#![deny(missing_docs)]

mod app;
mod args;
mod commands;
mod error;
mod failure;
mod format;
pub mod json;
pub mod reproduce;
mod signals;
pub mod views;

pub use app::{check_args, run};
pub use commands::batch::check_line as check_batch_line;
pub use error::CliError;
pub use format::{fmt_num, sweep_csv};
