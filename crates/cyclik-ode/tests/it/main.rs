//! The integration tests of cyclik-ode: one test binary (rust-analyzer's habit: one link of the crate
//! for all of them, shared helpers in `common`), a module per concern.

mod lane_masking;
mod methods;
mod sizes;
mod verner;
mod verner_control;
