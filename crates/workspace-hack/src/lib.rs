//! No code: this crate exists for its dependencies' features (see its
//! Cargo.toml). The command line and the Python package depend on it, so
//! that both resolve the same features of every dependency they share and
//! the wheel compiles only PyO3, numpy and its own bindings.
//!
//! ```
//! // nothing to call: a crate depends on it for its dependencies' features
//! use workspace_hack as _;
//! ```
