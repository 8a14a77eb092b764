//! The `hydroplane` command line, shared by the `hydroplane` binary and `roadgrip hydroplane`:
//! one module per subcommand (its arguments and its run), the files a run ends with in
//! `report`, and here the dispatch and the quantity parsing they share.

mod dambreak;
mod empirical;
pub(crate) mod report;
mod rigid_tire;
mod still_water;
#[cfg(test)]
mod tests;

pub use dambreak::DamBreakArgs;
pub use empirical::{empirical_inputs, EmpiricalArgs};
pub use rigid_tire::RigidTireArgs;
pub use still_water::StillWaterArgs;

use crate::Error;
use clap::{Parser, Subcommand};
use roadgrip_state::summary::Summary;
use roadgrip_state::units::{parse_quantity, Dimension};
use std::path::Path;

#[derive(Parser, Debug, Clone)]
#[command(
    name = "hydroplane",
    version,
    about = "Hydroplaning: empirical speeds and the VOF water-film solver"
)]
pub struct Args {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug, Clone)]
pub enum Command {
    /// Empirical hydroplaning speeds (thesis 6.4) at one inflation pressure.
    Empirical(EmpiricalArgs),
    /// Collapse of a water column (width a, height 2a) vs Martin & Moyce (1952).
    Dambreak(DamBreakArgs),
    /// A tank of water at rest: hydrostatic pressure and spurious velocities.
    StillWater(StillWaterArgs),
    /// A rigid tire surface over a moving water film: lift, drag, lift-off speed.
    RigidTire(RigidTireArgs),
}

/// Run the subcommand; returns its headline results (also written to `DIR/summary.csv`).
pub fn run(args: &Args) -> Result<Summary, Error> {
    run_command(&args.command)
}

/// Run one subcommand (also the dispatch of a command line that adds subcommands to these).
pub fn run_command(command: &Command) -> Result<Summary, Error> {
    // each run holds its output directory's lock (the empirical stage takes its own)
    let locked = |out: &Path, program: &str, run: &dyn Fn() -> Result<Summary, Error>| {
        let _lock = roadgrip_state::lock::OutputLock::acquire(out, program)?;
        run()
    };
    match command {
        Command::Empirical(a) => empirical::run_empirical(a),
        Command::Dambreak(a) => {
            locked(&a.out, "hydroplane dambreak", &|| dambreak::run_dambreak(a))
        }
        Command::StillWater(a) => locked(&a.out, "hydroplane still-water", &|| {
            still_water::run_still_water(a)
        }),
        Command::RigidTire(a) => locked(&a.out, "hydroplane rigid-tire", &|| {
            rigid_tire::run_rigid_tire(a)
        }),
    }
}

/// A quantity of the command line in SI, an error naming `field` otherwise.
pub(super) fn quantity(text: &str, dim: Dimension, field: &str) -> Result<f64, Error> {
    parse_quantity(text, dim).map_err(|e| Error::input(field, e.to_string()))
}

/// An optional quantity ([`quantity`]).
pub(super) fn opt_quantity(
    text: &Option<String>,
    dim: Dimension,
    field: &str,
) -> Result<Option<f64>, Error> {
    text.as_deref().map(|t| quantity(t, dim, field)).transpose()
}
