//! The `hydroplane` command line (the `hydroplane` binary and `roadgrip hydroplane`): stage I's
//! subcommands ([`roadgrip_hydro::cli`]) and `tire`, the deforming FE tire in the water film.

use crate::error::Error;
use crate::relaxation::Relaxation;
use crate::scheme::Options;
use crate::stage::{run_to_dir, Config, Rubber};
use clap::{Parser, Subcommand, ValueEnum};
use roadgrip_state::summary::Summary;
use roadgrip_state::units::{parse_list, parse_quantity, Dimension};
use std::path::PathBuf;

#[derive(Parser, Debug, Clone)]
#[command(
    name = "hydroplane",
    version,
    about = "Hydroplaning: empirical speeds, the VOF water-film solver and the deforming tire in it"
)]
pub struct Args {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug, Clone)]
pub enum Command {
    #[command(flatten)]
    Film(roadgrip_hydro::cli::Command),
    /// The deforming FE tire of a footprint in the water film: lift, contact force and drag
    /// against speed, the hydroplaning speed next to NASA's.
    Tire(TireArgs),
}

/// The rubber of the tire in the water.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum RubberArg {
    /// The material's relaxation modulus at the contact time (footprint length / speed).
    ContactTime,
    /// The footprint's own modulus (the tire as tire-static left it).
    Footprint,
}

#[derive(clap::Args, Debug, Clone)]
pub struct TireArgs {
    /// Footprint state of tire-static (footprint.ron; its tire mesh beside it).
    #[arg(long)]
    pub footprint: PathBuf,
    /// Material state of prony-fit (material.ron): the rubber's relaxation modulus at the
    /// contact time (with `--rubber footprint` it is read, checked and recorded, not used).
    #[arg(long)]
    pub material: PathBuf,
    #[arg(long, default_value = "7mm")]
    pub water_depth: String,
    /// Water (and pavement) speeds relative to the axle.
    #[arg(long, default_value = "60,70,80,90,100km/h")]
    pub speeds: String,
    /// Slip ratio: 0 free rolling, 1 a locked wheel.
    #[arg(long, default_value = "0")]
    pub slip_ratio: f64,
    /// Slip angle (only 0 is built).
    #[arg(long, default_value = "0deg")]
    pub slip_angle: String,
    /// A textured road (`surface` state; not built yet).
    #[arg(long)]
    pub surface: Option<PathBuf>,
    /// Cell size of the water solver.
    #[arg(long, default_value = "4mm")]
    pub cell: String,
    #[arg(long, value_enum, default_value = "contact-time")]
    pub rubber: RubberArg,
    /// Length of each coupling pass (a fresh flow on the pass's shape), in box lengths /
    /// speed; the forces are averaged over its last third.
    #[arg(long, default_value_t = 1.0)]
    pub flow_throughs: f64,
    /// Most coupling passes per speed.
    #[arg(long, default_value_t = 8)]
    pub max_iterations: usize,
    /// Converged when the lift changes by less than this fraction of the wheel load.
    #[arg(long, default_value_t = 0.02)]
    pub tolerance: f64,
    /// Plain iteration (relaxation 1) instead of Aitken's: for the stability comparison.
    #[arg(long)]
    pub no_relaxation: bool,
    #[arg(long)]
    pub out: PathBuf,
    #[arg(long)]
    pub quiet: bool,
    /// Skip the pictures.
    #[arg(long)]
    pub no_plots: bool,
}

fn quantity(text: &str, dim: Dimension, field: &str) -> Result<f64, Error> {
    parse_quantity(text, dim).map_err(|e| Error::input(field, e.to_string()))
}

impl TireArgs {
    /// The stage's configuration.
    pub fn config(&self) -> Result<Config, Error> {
        Ok(Config {
            footprint: self.footprint.clone(),
            material: self.material.clone(),
            water_depth: quantity(&self.water_depth, Dimension::Length, "--water-depth")?,
            speeds: parse_list(&self.speeds, Dimension::Speed)
                .map_err(|e| Error::input("--speeds", e.to_string()))?,
            slip_ratio: self.slip_ratio,
            slip_angle_deg: quantity(&self.slip_angle, Dimension::Angle, "--slip-angle")?
                .to_degrees(),
            surface: self.surface.clone(),
            cell: quantity(&self.cell, Dimension::Length, "--cell")?,
            rubber: match self.rubber {
                RubberArg::ContactTime => Rubber::ContactTime,
                RubberArg::Footprint => Rubber::Footprint,
            },
            coupling: Options {
                flow_throughs: self.flow_throughs,
                max_iterations: self.max_iterations,
                tolerance: self.tolerance,
                relaxation: if self.no_relaxation {
                    Relaxation::Fixed(1.0)
                } else {
                    Options::default().relaxation
                },
                progress: !self.quiet,
                ..Options::default()
            },
            quiet: self.quiet,
            plots: !self.no_plots,
        })
    }
}

/// Run the subcommand; returns its headline results (also written to `DIR/summary.csv`).
pub fn run(args: &Args) -> Result<Summary, Error> {
    match &args.command {
        Command::Film(c) => Ok(roadgrip_hydro::cli::run_command(c)?),
        Command::Tire(a) => {
            let cfg = a.config()?;
            let _lock = roadgrip_state::lock::OutputLock::acquire(&a.out, "hydroplane tire")?;
            run_to_dir(&cfg, &a.out)
        }
    }
}
