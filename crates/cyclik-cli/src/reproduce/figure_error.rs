//! A figure that could not be drawn, as the error `reproduce` returns.

use cyclik::Error;

pub(super) fn plot_err<E: std::fmt::Display>(e: E) -> Error {
    Error::BadInput {
        what: "figure",
        message: e.to_string(),
    }
}
