//! Project automation.
//!
//! `cargo xtask figures` recomputes the paper's section IV and writes the
//! figure data into `data/figures/` (CSV) and the figures and the table into
//! `docs/figures/` (SVG, table.md). Both folders are committed; the test
//! `figures_are_fresh` in crates/cyclik fails when they are stale.

use std::path::PathBuf;
use std::process::ExitCode;

fn main() -> ExitCode {
    let task = std::env::args().nth(1);
    match task.as_deref() {
        Some("figures") => match figures() {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("xtask figures: {e}");
                ExitCode::FAILURE
            }
        },
        _ => {
            eprintln!("usage: cargo xtask figures");
            ExitCode::from(2)
        }
    }
}

fn root() -> PathBuf {
    // xtask/ sits in the workspace root
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask has a parent folder")
        .to_path_buf()
}

fn figures() -> Result<(), cyclik::Error> {
    use cyclik::reproduce;
    let report = reproduce::compute(reproduce::SWEEP_SAMPLES, &mut |stage| {
        eprintln!("  {stage}")
    })?;
    let root = root();
    reproduce::write_files(&root.join("data/figures"), &report.csv_files())?;
    let mut docs = report.svg_files()?;
    docs.push(("table.md", report.table_md()));
    reproduce::write_files(&root.join("docs/figures"), &docs)?;
    eprintln!("wrote data/figures/*.csv and docs/figures/*.svg, table.md");
    Ok(())
}
