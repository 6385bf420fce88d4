//! The integration tests of cyclik-periodic: one test binary (rust-analyzer's habit: one link of the crate
//! for all of them, shared helpers in `common`), a module per concern.

mod beyond;
mod extremals_multi;
mod lanes;
mod paper;
mod rhs_properties;
mod space_tasks;
mod spline;
mod tasks_and_postures;
mod within;
