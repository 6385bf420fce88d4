//! The `cyclik` binary run as a user runs it: one test binary (rust-analyzer's habit: one link of the crate
//! for all of them, shared helpers in `common`), a module per concern.

mod animate_spatial;
mod bad_input;
mod batch;
mod cli;
mod common;
mod corpus;
mod figures_fresh;
mod figures_layout;
mod fuzz;
mod json_doc;
mod mimic;
mod robot_figures;
mod robustness;
mod simd;
mod snake;
mod spatial;
mod spatial_tasks;
mod usable;
