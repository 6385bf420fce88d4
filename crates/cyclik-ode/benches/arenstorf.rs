//! Benchmarks come with their issue.
fn main() {}
