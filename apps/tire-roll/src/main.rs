//! `tire-roll`: the rolling stage of roadgrip as its own program (see `roadgrip_rolling::cli`).

use clap::Parser;
use roadgrip_rolling::cli::{Args, Command};
use std::process::ExitCode;

fn main() -> ExitCode {
    roadgrip_state::interrupt::install_handler();
    let args = Args::parse();
    let Command::Steady(steady) = &args.command;
    let result = steady
        .config()
        .and_then(|cfg| roadgrip_rolling::stage::run(&cfg, &steady.out));
    match result {
        Ok(summary) => {
            println!("tire-roll steady: results in {}", steady.out.display());
            print!("{}", summary.to_screen());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("tire-roll: error: {e}");
            ExitCode::FAILURE
        }
    }
}
