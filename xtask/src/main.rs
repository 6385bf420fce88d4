//! Project automation. `cargo xtask figures` comes with the reproduce issue.
fn main() {}
