//! Interruption of long runs by Ctrl-C (SIGINT), SIGTERM or SIGHUP: the first signal sets a
//! flag that solvers poll between steps, so a run stops at a clean point and writes state files
//! that say it was interrupted; a second signal ends the process at once, after removing the
//! temporary files of writes in progress ([`crate::atomic`]) and the output locks this process
//! holds ([`crate::lock`]), so neither a `NAME.tmp-PID` nor a stale lock is left behind.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Once;

static INTERRUPTED: AtomicBool = AtomicBool::new(false);
static INSTALL: Once = Once::new();

/// Exit status of a run ended by a second interrupt (128 + SIGINT, as shells report it).
pub const EXIT_INTERRUPTED: i32 = 130;

/// Install the handler (idempotent). Call once at the start of a binary.
pub fn install_handler() {
    INSTALL.call_once(|| {
        let _ = ctrlc::set_handler(|| {
            if INTERRUPTED.swap(true, Ordering::SeqCst) {
                eprintln!("\ninterrupted twice: stopping now");
                stop_now();
            }
            eprintln!("\ninterrupt: finishing the current step and writing the state (interrupt again to stop now)");
        });
    });
}

/// Remove this process's temporary files and locks and exit with [`EXIT_INTERRUPTED`]. Writes
/// still in progress on other threads cannot start a new temporary file once this has begun.
fn stop_now() -> ! {
    crate::atomic::abandon_pending_writes();
    crate::lock::release_all();
    std::process::exit(EXIT_INTERRUPTED);
}

/// Whether the user has asked the run to stop.
pub fn interrupted() -> bool {
    INTERRUPTED.load(Ordering::SeqCst)
}
