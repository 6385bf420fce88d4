//! Errors: bad input as `ValueError` with the command line's one line, a
//! failed search as `cyclik.SearchFailed` with what it reached.

use ::cyclik::Error;
use ::cyclik::ode::OdeError;
use ::cyclik::periodic::PeriodicError;
use numpy::PyArray1;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

pyo3::create_exception!(
    cyclik,
    SearchFailed,
    PyRuntimeError,
    "A search (or a shot) that failed. Attributes: `mu` (numpy array, the μ \
     reached), `h` (float, H there; NaN when no shot succeeded), `stop` (str, why \
     it stopped), `solution` (the partial Solution or PeriodicSolution, or None), \
     `failure` (dict describing the failed shot, or None)."
);

/// Whitespace folded: one line (what the command line prints).
pub(crate) fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Bad input: a `ValueError` with the one-line Display of `cyclik::Error`,
/// in Python's idiom ([`pythonic`]).
pub(crate) fn value_error(e: impl Into<Error>) -> PyErr {
    PyValueError::new_err(pythonic(&one_line(&e.into().to_string())))
}

/// A message of the library in Python's idiom: the command line's hints in
/// parentheses (`(--seed)`, `(--robot FILE.urdf)`) and `, flag --links`
/// dropped, a remaining flag `--some-name` named as the keyword
/// `some_name=...`, and TOML's `= true` as `=True`.
pub(crate) fn pythonic(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    let mut rest = s;
    while let Some(at) = rest.find(" (--").or_else(|| rest.find(", flag --")) {
        out.push_str(&rest[..at]);
        let tail = &rest[at..];
        rest = if tail.starts_with(" (--") {
            match tail.find(')') {
                Some(end) => &tail[end + 1..],
                // no closing parenthesis: keep the rest as it is
                None => {
                    out.push_str(tail);
                    ""
                }
            }
        } else {
            let after = &tail[", flag --".len()..];
            let end = after
                .find(|c: char| !(c.is_ascii_alphanumeric() || c == '-'))
                .unwrap_or(after.len());
            &after[end..]
        };
    }
    out.push_str(rest);
    let mut named = String::with_capacity(out.len());
    let mut tail = out.as_str();
    while let Some(at) = tail.find("--") {
        let after = &tail[at + 2..];
        let end = after
            .find(|c: char| !(c.is_ascii_alphanumeric() || c == '-'))
            .unwrap_or(after.len());
        let boundary = at == 0 || tail[..at].ends_with([' ', '(']);
        let mut next = &after[end..];
        if boundary && after.starts_with(|c: char| c.is_ascii_lowercase()) {
            named.push_str(&tail[..at]);
            named.push_str(&after[..end].replace('-', "_"));
            // a value given after the flag (a path, or a placeholder such
            // as FILE.urdf) becomes the keyword's value
            let value = next.strip_prefix(' ').map(|v| {
                let n = v.find([' ', ')', ',', ';']).unwrap_or(v.len());
                &v[..n]
            });
            match value {
                Some(v)
                    if v.starts_with(['/', '.']) || v.chars().any(|c| c.is_ascii_uppercase()) =>
                {
                    named.push_str(&format!("='{v}'"));
                    next = &next[1 + v.len()..];
                }
                _ => named.push_str("=..."),
            }
        } else {
            named.push_str(&tail[..at + 2 + end]);
        }
        tail = next;
    }
    named.push_str(tail);
    named.replace(" = true", "=True")
}

/// A `cyclik::Error::BadInput` as a `ValueError`.
pub(crate) fn bad_input(what: &'static str, message: String) -> PyErr {
    value_error(Error::BadInput { what, message })
}

/// What a failed shot reached, as a dict (the CLI's `failure` object: kind,
/// t, q, manipulability, max_steps, message).
fn failure_dict<'py>(py: Python<'py>, e: &PeriodicError) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let none = py.None();
    d.set_item("kind", "other")?;
    d.set_item("t", &none)?;
    d.set_item("q", &none)?;
    d.set_item("manipulability", &none)?;
    d.set_item("max_steps", &none)?;
    d.set_item("message", one_line(&e.to_string()))?;
    match e {
        PeriodicError::SingularOnPath { t, q, w } => {
            d.set_item("kind", "singular")?;
            d.set_item("t", *t)?;
            d.set_item("q", PyArray1::from_slice(py, q))?;
            d.set_item("manipulability", *w)?;
        }
        PeriodicError::Integration {
            source: OdeError::StepBudget { t, max_steps },
        } => {
            d.set_item("kind", "step_budget")?;
            d.set_item("t", *t)?;
            d.set_item("max_steps", *max_steps)?;
        }
        PeriodicError::Integration { source } => {
            d.set_item("kind", "integration")?;
            if let OdeError::StepSizeUnderflow { t, .. } | OdeError::NonFinite { t } = source {
                d.set_item("t", *t)?;
            }
        }
        _ => {}
    }
    Ok(d)
}

/// What a failed search reached.
pub(crate) struct Reached<'a> {
    /// the one-line message
    pub message: String,
    /// the μ reached (or started from)
    pub mu: &'a [f64],
    /// H there (NaN: no shot succeeded)
    pub h: f64,
    /// why it stopped
    pub stop: String,
    /// the partial result object
    pub solution: Option<Py<PyAny>>,
    /// the failed shot
    pub failure: Option<&'a PeriodicError>,
}

/// A `SearchFailed` carrying what the search reached as attributes.
pub(crate) fn search_failed(py: Python<'_>, r: Reached<'_>) -> PyErr {
    let err = SearchFailed::new_err(r.message);
    let set = || -> PyResult<()> {
        let v = err.value(py);
        v.setattr("mu", PyArray1::from_slice(py, r.mu))?;
        v.setattr("h", r.h)?;
        v.setattr("stop", r.stop)?;
        v.setattr("solution", r.solution)?;
        match r.failure {
            Some(f) => v.setattr("failure", failure_dict(py, f)?)?,
            None => v.setattr("failure", py.None())?,
        }
        Ok(())
    };
    match set() {
        Ok(()) => err,
        Err(e) => e,
    }
}

/// A failed shot or search from an error: `SearchFailed` when the motion or
/// the search failed, `ValueError` for bad input.
pub(crate) fn shot_error(
    py: Python<'_>,
    e: PeriodicError,
    what: String,
    mu: &[f64],
    stop: &str,
) -> PyErr {
    if e.is_search_failure() {
        search_failed(
            py,
            Reached {
                message: format!("{what}: {}", one_line(&e.to_string())),
                mu,
                h: f64::NAN,
                stop: stop.to_string(),
                solution: None,
                failure: Some(&e),
            },
        )
    } else {
        value_error(e)
    }
}
