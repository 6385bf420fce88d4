//! Empty: a crate's build-dependencies take part in feature resolution
//! only when it has a build script.
fn main() {}
