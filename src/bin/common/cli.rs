//! What the commands (`scenario`, `sweep`, `flightlog`) share: the Ctrl-C flag and its
//! handler, and the exit status. It is the commands' own, not the library's: installing a
//! signal handler changes the process, which the library never does.

use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};

/// Set by Ctrl-C once [`catch_interrupts`] has installed the handler; runs poll it (their
/// `cancel`) and stop cleanly.
pub static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// Installs the Ctrl-C handler that sets [`INTERRUPTED`].
pub fn catch_interrupts() -> anyhow::Result<()> {
    ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::Relaxed))
        .map_err(|e| anyhow::anyhow!("cannot install the Ctrl-C handler: {e}"))
}

/// Whether Ctrl-C was pressed.
pub fn interrupted() -> bool {
    INTERRUPTED.load(Ordering::Relaxed)
}

/// The exit status of a command's `run()`, its message on standard error: 0 on success, 130
/// after Ctrl-C (`interrupted: ...`), 1 on an error (`error: ...`, with its causes).
pub fn exit_code(result: anyhow::Result<()>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if interrupted() => {
            eprintln!("interrupted: {e:#}");
            ExitCode::from(130)
        }
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
