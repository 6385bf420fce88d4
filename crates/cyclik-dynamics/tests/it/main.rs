//! The integration tests of cyclik-dynamics: one test binary (rust-analyzer's habit: one link of the crate
//! for all of them, shared helpers in `common`), a module per concern.

mod properties;
mod rigid_planar;
