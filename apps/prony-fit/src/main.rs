//! `prony-fit`: rheometer isotherms to a Prony series with WLF shift (roadgrip stage 1).
//! A thin front over `roadgrip_prony::cli` (the stage holds the output directory's lock).

use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    roadgrip_state::interrupt::install_handler();
    let args = roadgrip_prony::cli::Args::parse();
    match roadgrip_prony::cli::run_and_print(&args) {
        Ok(_) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("prony-fit: error: {e}");
            ExitCode::FAILURE
        }
    }
}
