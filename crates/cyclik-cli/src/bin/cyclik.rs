//! The `cyclik` binary: see the `cyclik_cli` crate.

fn main() -> std::process::ExitCode {
    cyclik_cli::run(std::env::args_os())
}
