//! `tire-roll`: the rolling stage of roadgrip as its own program (see `roadgrip_rolling::cli`).

use clap::Parser;
use roadgrip_rolling::cli::Args;
use std::process::ExitCode;

fn main() -> ExitCode {
    roadgrip_state::interrupt::install_handler();
    let args = Args::parse();
    match roadgrip_rolling::cli::run(&args) {
        Ok((summary, out, mode)) => {
            println!("tire-roll {mode}: results in {}", out.display());
            print!("{}", summary.to_screen());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("tire-roll: error: {e}");
            ExitCode::FAILURE
        }
    }
}
