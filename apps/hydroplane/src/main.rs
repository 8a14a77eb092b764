//! `hydroplane`: stage 6 of roadgrip (thin front over `roadgrip_coupling::cli`: stage I's
//! subcommands and `tire`).

use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    roadgrip_state::interrupt::install_handler();
    let args = roadgrip_coupling::cli::Args::parse();
    match roadgrip_coupling::cli::run(&args) {
        Ok(summary) => {
            print!("{}", summary.to_screen());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("hydroplane: error: {e}");
            ExitCode::FAILURE
        }
    }
}
