//! The `cyclik` binary: see `cyclik::cli`.

fn main() -> std::process::ExitCode {
    cyclik::cli::run(std::env::args_os())
}
