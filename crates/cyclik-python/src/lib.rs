//! The Python bindings of cyclik: the `cyclik` package (PyO3 and numpy,
//! built by maturin into one abi3 wheel for every CPython ≥ 3.9).
//!
//! The Python names follow the command line and problem files: a
//! `Problem` takes the keys of a problem file, its methods
//! are the commands (`solve`, `sweep`, `extremals`, `periodic`, `drift`) plus
//! `trajectory` and `inspect`, and results are small classes whose vector
//! attributes are numpy arrays. Bad input raises `ValueError` with the one line
//! the command line prints; a search that fails raises `cyclik.SearchFailed`
//! (a `RuntimeError`) carrying what it reached. Long computations release the
//! GIL.
//!
//! ```python
//! import cyclik
//! sol = cyclik.Problem().solve()          # the paper's Task 1 from posture A
//! assert abs(sol.mu[0] + 0.03451039) < 1e-6 and sol.iterations == 9
//! ```
//!
//! Architecture invariant: this crate converts and checks arguments and
//! results; every number comes from the `cyclik` facade.

mod args;
mod errors;
mod motion;
mod problem;
mod respect;
mod results;

use pyo3::prelude::*;

pub use errors::SearchFailed;

/// The default H tolerance of the searches for an integrator tolerance `tol`:
/// 1e6·tol² (1e-14 at tol 1e-10).
#[pyfunction]
fn default_h_tol(tol: f64) -> f64 {
    ::cyclik::periodic::default_h_tol(tol)
}

/// The extension module `cyclik._cyclik`, re-exported by `cyclik`.
#[pymodule]
fn _cyclik(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<problem::Problem>()?;
    m.add_class::<results::Solution>()?;
    m.add_class::<results::PeriodicSolution>()?;
    m.add_class::<results::Extremal>()?;
    m.add("SearchFailed", m.py().get_type::<SearchFailed>())?;
    m.add_function(wrap_pyfunction!(default_h_tol, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
