//! SIGINT, SIGTERM and SIGHUP: the temporary files of outputs not yet
//! renamed are removed and the process exits with 128 + the signal's number
//! (130 for Ctrl-C), leaving every target file as it was before the run.

/// Starts the thread that waits for the signals (once per process; the
/// command line calls it before it runs a command). Where the signals cannot
/// be caught the default handling stays (the next run removes what a killed
/// run left: `cyclik::output`).
pub(crate) fn install() {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP]) else {
            return;
        };
        let _ = std::thread::Builder::new()
            .name("cyclik-signals".into())
            .spawn(move || {
                if let Some(sig) = signals.forever().next() {
                    cyclik::output::remove_temporaries();
                    std::process::exit(128 + sig);
                }
            });
    });
}
