//! `prony-fit`: rheometer isotherms to a Prony series with WLF shift (roadgrip stage 1).
//! A thin front over `roadgrip_prony::cli`; it holds the output directory's lock for the run.

use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    roadgrip_state::interrupt::install_handler();
    let args = roadgrip_prony::cli::Args::parse();
    let lock = match (&args.input, &args.out) {
        (Some(_), Some(out)) => {
            roadgrip_state::lock::OutputLock::acquire(out, "prony-fit").map(Some)
        }
        _ => Ok(None),
    };
    let result = lock
        .map_err(|e| e.to_string())
        .and_then(|_lock| roadgrip_prony::cli::run_and_print(&args).map_err(|e| e.to_string()));
    match result {
        Ok(_) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("prony-fit: error: {e}");
            ExitCode::FAILURE
        }
    }
}
