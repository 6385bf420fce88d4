//! The integration tests of cyclik-urdf: one test binary (rust-analyzer's habit: one link of the crate
//! for all of them, shared helpers in `common`), a module per concern.

mod chain;
mod common;
mod hostile;
mod mimic;
mod pinocchio;
mod properties;
mod urdf;
