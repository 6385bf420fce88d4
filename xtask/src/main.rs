//! Project automation.
//!
//! `cargo xtask figures` recomputes the paper's section IV and writes the
//! figure data into `data/figures/` (CSV) and the figures and the table into
//! `docs/figures/` (SVG, table.md). Both folders are committed; the test
//! `reproduce_writes_every_file_each_the_committed_one` in crates/cyclik-cli
//! fails when they are stale.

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

fn figures() -> Result<(), cyclik_cli::CliError> {
    use cyclik_cli::reproduce;
    let report = reproduce::compute(reproduce::SWEEP_SAMPLES, &mut |stage| {
        eprintln!("  {stage}")
    })?;
    let root = root();
    reproduce::write_files(&root.join("data/figures"), &report.csv_files())?;
    let mut docs = report.svg_files()?;
    let table = report.table_md();
    docs.push(("table.md", table.clone()));
    reproduce::write_files(&root.join("docs/figures"), &docs)?;
    // the README shows the table between its markers
    let readme = root.join("README.md");
    let text = std::fs::read_to_string(&readme).map_err(|source| cyclik::Error::Io {
        path: readme.clone(),
        source,
    })?;
    let updated = cyclik_cli::reproduce::splice_table(&text, &table).ok_or_else(|| {
        cyclik::Error::BadInput {
            what: "README.md",
            message: "has no <!-- table:start --> / <!-- table:end --> markers".into(),
        }
    })?;
    cyclik::output::write_atomic(&readme, updated.as_bytes())?;
    eprintln!("wrote data/figures/*.csv, docs/figures/*.svg, table.md and the README's table");
    Ok(())
}
