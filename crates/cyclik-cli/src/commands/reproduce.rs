//! `cyclik reproduce`: the paper's figures and table into one folder.

use crate::args::ReproduceArgs;
use crate::failure::Failure;

pub(super) fn run(a: ReproduceArgs) -> Result<(), Failure> {
    use std::io::IsTerminal;
    let started = std::time::Instant::now();
    crate::reproduce::check_writable(&a.out)?;
    // indicatif on a terminal, quiet otherwise (CI logs, pipes)
    let bar = if std::io::stderr().is_terminal() {
        let b = indicatif::ProgressBar::new_spinner();
        b.enable_steady_tick(std::time::Duration::from_millis(100));
        b
    } else {
        indicatif::ProgressBar::hidden()
    };
    let report = crate::reproduce::compute(crate::reproduce::SWEEP_SAMPLES, &mut |stage| {
        bar.set_message(stage.to_string())
    })?;
    bar.set_message("writing files");
    let mut files = report.csv_files();
    files.extend(report.svg_files()?);
    files.push(("table.md", report.table_md()));
    crate::reproduce::write_files(&a.out, &files)?;
    bar.finish_and_clear();
    crate::format::outln(&report.table_md())?;
    crate::format::outln(&format!(
        "wrote {} files into {} in {:.2} s",
        files.len(),
        a.out.display(),
        started.elapsed().as_secs_f64()
    ))?;
    Ok(())
}
