//! The arguments of `tire-static` and `tire-static calibrate`, as text; [`CaseArgs::case`]
//! and [`RunArgs::config`] parse them into the stage's typed [`Case`] and [`Config`].

use super::Error;
use crate::stage::{Case, Config, TireSource};
use roadgrip_state::units::{parse_list, parse_quantity, Dimension};
use std::path::PathBuf;

/// Where the tire comes from and how it is loaded (shared by the run and `calibrate`).
#[derive(Debug, Clone, clap::Args)]
pub struct CaseArgs {
    /// Tire specification (RON, `roadgrip.tire`); meshed by the mesher.
    #[arg(long, conflicts_with_all = ["preset", "mesh"])]
    pub tire: Option<PathBuf>,
    /// Built-in tire (piarc-165r15, ...); meshed by the mesher.
    #[arg(long, conflicts_with = "mesh")]
    pub preset: Option<String>,
    /// A prebuilt `tire-mesh` state (tire_mesh.ron with a 3D mesh).
    #[arg(long)]
    pub mesh: Option<PathBuf>,
    /// Inflation pressure (e.g. 200kPa).
    #[arg(long, default_value = "200kPa", allow_hyphen_values = true)]
    pub pressure: String,
    /// Rubber `material` state (prony-fit output): the print's rubber is its relaxed
    /// modulus g_inf, as the spec's rubber is its compound's (a static print is an
    /// equilibrium; docs/validation.md, "The rubber of a static footprint").
    #[arg(long)]
    pub material: Option<PathBuf>,
    /// Tire temperature, e.g. 20C: recorded in the footprint as the temperature the rolling
    /// stage's rubber starts from (the relaxed rubber of the print does not depend on it).
    #[arg(long, default_value = "20C", allow_hyphen_values = true)]
    pub temperature: String,
    /// Young's modulus of the carcass ply cords (overrides the tire's), e.g. 13000MPa.
    #[arg(long, allow_hyphen_values = true)]
    pub e_ply: Option<String>,
    /// Young's modulus of the belt cords (overrides the tire's), e.g. 193400MPa.
    #[arg(long, allow_hyphen_values = true)]
    pub e_belt: Option<String>,
    /// Circumferential segments of the mesh built from --tire/--preset (the spec's by default).
    #[arg(long)]
    pub segments: Option<u32>,
    /// Element size of the section mesh built from --tire/--preset, e.g. 6mm.
    #[arg(long, allow_hyphen_values = true)]
    pub element_size: Option<String>,
    /// Arc around the contact meshed finely, degrees (the spec's by default).
    #[arg(long, allow_hyphen_values = true)]
    pub contact_arc_deg: Option<f64>,
    /// Segments in that arc (the spec's by default).
    #[arg(long)]
    pub contact_segments: Option<u32>,
    /// Output directory (required).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// No progress lines on stderr (by default each load step and Newton iteration is
    /// reported).
    #[arg(long)]
    pub quiet: bool,
    /// Factorise the consistent (unsymmetric) tangent with LU instead of Cholesky.
    #[arg(long)]
    pub lu: bool,
    /// Solve on all the unknowns even where the tire's half-turn symmetry about the vertical
    /// axis would halve them (a cross-check of the half model; slower).
    #[arg(long)]
    pub full_model: bool,
}

impl CaseArgs {
    /// The defaults of the command line for a prebuilt mesh written into `out`.
    pub fn for_mesh(mesh: PathBuf, out: PathBuf) -> Self {
        CaseArgs {
            mesh: Some(mesh),
            ..Self::for_tire(None, None, out)
        }
    }

    /// The defaults of the command line for a tire specification file or a preset (one of
    /// them), meshed by the stage's mesher, written into `out`.
    pub fn for_tire(tire: Option<PathBuf>, preset: Option<String>, out: PathBuf) -> Self {
        CaseArgs {
            tire,
            preset,
            mesh: None,
            pressure: "200kPa".into(),
            material: None,
            temperature: "20C".into(),
            e_ply: None,
            e_belt: None,
            segments: None,
            element_size: None,
            contact_arc_deg: None,
            contact_segments: None,
            out: Some(out),
            quiet: false,
            lu: false,
            full_model: false,
        }
    }
}

#[derive(Debug, Clone, clap::Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct Args {
    #[command(subcommand)]
    pub command: Option<Command>,
    #[command(flatten)]
    pub run: RunArgs,
}

/// The plain run.
#[derive(Debug, Clone, clap::Args)]
pub struct RunArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Wheel loads, ascending (e.g. 1200,2000,3000,4000N).
    #[arg(
        long,
        default_value = "1200,2000,3000,4000N",
        allow_hyphen_values = true
    )]
    pub loads: String,
}

#[derive(Debug, Clone, clap::Subcommand)]
pub enum Command {
    /// Fit the carcass-ply and belt moduli to a measured footprint (thesis Table 3.2).
    Calibrate(CalibrateArgs),
}

#[derive(Debug, Clone, clap::Args)]
pub struct CalibrateArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Wheel load of the measurement.
    #[arg(long, default_value = "4000N", allow_hyphen_values = true)]
    pub load: String,
    /// Measured footprint length.
    #[arg(long, default_value = "160mm")]
    pub length: String,
    /// Measured footprint width.
    #[arg(long, default_value = "106mm")]
    pub width: String,
    /// Carcass-ply moduli to try (default: the values of thesis Table 3.2).
    #[arg(long, default_value = "2000,9800,13000MPa")]
    pub ply_grid: String,
    /// Belt moduli to try (default: a spread over the range of thesis Table 3.2).
    #[arg(long, default_value = "8620,86200,193400MPa")]
    pub belt_grid: String,
    /// Widths of the tread's running surface (`geometry.tread_width_m`) to try, e.g.
    /// 100,110,120mm; each is meshed anew (default: the spec's only).
    #[arg(long, allow_hyphen_values = true)]
    pub tread_width_grid: Option<String>,
    /// Crown radii of the running surface (`geometry.tread_crown_radius_m`) to try, e.g.
    /// 300,350,400mm (default: the spec's only).
    #[arg(long, allow_hyphen_values = true)]
    pub crown_radius_grid: Option<String>,
}

impl CaseArgs {
    /// The stage's [`Case`] of these arguments (quantities parsed to SI; their ranges are
    /// checked by [`Case::check`]) and the output directory.
    pub fn case(&self) -> Result<(Case, PathBuf), Error> {
        let Some(out) = self.out.clone() else {
            return Err(Error::Usage("--out DIR is required".into()));
        };
        let tire = match (&self.mesh, &self.preset, &self.tire) {
            (Some(p), None, None) => TireSource::Mesh(p.clone()),
            (None, Some(name), None) => TireSource::Preset(name.clone()),
            (None, None, Some(p)) => TireSource::Spec(p.clone()),
            _ => {
                return Err(Error::Usage(
                    "give exactly one of --mesh, --tire, --preset".into(),
                ))
            }
        };
        let optional = |t: &Option<String>, dim: Dimension| {
            t.as_deref().map(|t| parse_quantity(t, dim)).transpose()
        };
        let case = Case {
            tire,
            pressure_pa: parse_quantity(&self.pressure, Dimension::Pressure)?,
            material: self.material.clone(),
            temperature_c: parse_quantity(&self.temperature, Dimension::TemperatureC)?,
            e_ply_pa: optional(&self.e_ply, Dimension::Pressure)?,
            e_belt_pa: optional(&self.e_belt, Dimension::Pressure)?,
            segments: self.segments,
            element_size_m: optional(&self.element_size, Dimension::Length)?,
            contact_arc_deg: self.contact_arc_deg,
            contact_segments: self.contact_segments,
            quiet: self.quiet,
            lu: self.lu,
            full_model: self.full_model,
        };
        Ok((case, out))
    }
}

impl RunArgs {
    /// The stage's [`Config`] of these arguments and the output directory.
    pub fn config(&self) -> Result<(Config, PathBuf), Error> {
        let (case, out) = self.case.case()?;
        let loads_n = parse_list(&self.loads, Dimension::Force)?;
        Ok((Config { case, loads_n }, out))
    }
}
