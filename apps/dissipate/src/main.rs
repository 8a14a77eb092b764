//! `dissipate`: the dissipation stage of roadgrip as its own program (see
//! `roadgrip_dissipation::cli`).

use clap::Parser;
use roadgrip_dissipation::cli::Args;
use std::process::ExitCode;

fn main() -> ExitCode {
    roadgrip_state::interrupt::install_handler();
    let args = Args::parse();
    match roadgrip_dissipation::run(&args.config(), &args.out) {
        Ok(summary) => {
            println!("dissipate: results in {}", args.out.display());
            print!("{}", summary.to_screen());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("dissipate: error: {e}");
            ExitCode::FAILURE
        }
    }
}
