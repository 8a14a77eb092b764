//! The command line of `tire-mesh` (also `roadgrip tire-mesh`):
//! `tire-mesh --preset NAME [--groove-depth MM] [--segments N] [--contact-arc DEG] --out DIR`,
//! `tire-mesh SPEC.ron --out DIR`, `tire-mesh import MODEL.inp --out DIR [--revolve]`.
//! The arguments parse into the stage's [`crate::stage::Config`]; [`crate::stage::run`] writes
//! DIR/tire_mesh.ron, tire2d.vtu, tire3d.vtu, tire2d.inp, tire3d.inp, summary.csv.

use crate::mesh::RevolveOptions;
use crate::stage::{self, Config, Source};
use crate::Error;
use roadgrip_state::summary::Summary;
use roadgrip_state::units::{parse_quantity, Dimension};
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Tire specification file (RON, a `roadgrip.tire` spec).
    pub spec: Option<PathBuf>,
    /// Built-in tire: piarc-165r15, astm-e524, astm-e501, passenger-185-60r15.
    #[arg(long)]
    pub preset: Option<String>,
    /// Groove depth of a worn grooved tire (e.g. 7mm; bare numbers are m).
    #[arg(long)]
    pub groove_depth: Option<String>,
    /// Total circumferential segments of the 3D mesh.
    #[arg(long)]
    pub segments: Option<u32>,
    /// Arc around the contact point meshed finely, degrees.
    #[arg(long)]
    pub contact_arc: Option<f64>,
    /// Rubber `material` state (prony-fit output) for the .inp files (neo-Hookean from G_0).
    #[arg(long)]
    pub material: Option<PathBuf>,
    /// Add an inflation-only step at this pressure to the .inp files (e.g. 200kPa).
    #[arg(long)]
    pub inflation: Option<String>,
    /// Output directory.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

#[derive(Debug, Clone, clap::Subcommand)]
pub enum Command {
    /// Read an Abaqus axisymmetric section (CAX4/CAX3) into a tire-mesh state.
    Import {
        /// Abaqus input file.
        model: PathBuf,
        /// Also revolve it into a 3D mesh.
        #[arg(long)]
        revolve: bool,
        #[arg(long, default_value_t = 72)]
        segments: u32,
        #[arg(long, default_value_t = 40.0)]
        contact_arc: f64,
        #[arg(long)]
        material: Option<PathBuf>,
        #[arg(long)]
        out: PathBuf,
    },
}

impl Args {
    /// The stage's [`Config`] of these arguments and its output directory.
    pub fn config(&self) -> Result<(Config, &Path), Error> {
        if let Some(Command::Import {
            model,
            revolve,
            segments,
            contact_arc,
            material,
            out,
        }) = &self.command
        {
            let mut cfg = Config::new(Source::Import {
                model: model.clone(),
                revolve: revolve.then_some(RevolveOptions {
                    segments: *segments,
                    contact_arc_deg: *contact_arc,
                    contact_segments: None,
                }),
            });
            cfg.material = material.clone();
            return Ok((cfg, out));
        }
        let Some(out) = &self.out else {
            return Err(Error::Usage("--out DIR is required".into()));
        };
        let source = match (&self.preset, &self.spec) {
            (Some(name), None) => Source::Preset(name.clone()),
            (None, Some(p)) => Source::Spec(p.clone()),
            _ => {
                return Err(Error::Usage(
                    "give either --preset NAME or a SPEC.ron file (or `import MODEL.inp`)".into(),
                ))
            }
        };
        let mut cfg = Config::new(source);
        cfg.groove_depth_m = self
            .groove_depth
            .as_deref()
            .map(|g| parse_quantity(g, Dimension::Length))
            .transpose()?;
        cfg.segments = self.segments;
        cfg.contact_arc_deg = self.contact_arc;
        cfg.material = self.material.clone();
        cfg.inflation_pa = self
            .inflation
            .as_deref()
            .map(|p| parse_quantity(p, Dimension::Pressure))
            .transpose()?;
        Ok((cfg, out))
    }
}

/// Run the stage as the arguments say; returns the headline results (also written to
/// DIR/summary.csv).
pub fn run(args: &Args) -> Result<Summary, Error> {
    let (cfg, out) = args.config()?;
    stage::run(&cfg, out)
}
