//! `hydroplane rigid-tire`: a rigid tire surface (an FE footprint or a geometric tire) over a
//! moving water film; the arguments resolved into the case that `crate::rigid_tire` runs.

use super::quantity;
use crate::{rigid_tire, Error};
use roadgrip_state::provenance::{InputFile, ProvenanceBuilder};
use roadgrip_state::summary::Summary;
use roadgrip_state::units::{parse_list, Dimension};
use std::path::PathBuf;

#[derive(clap::Args, Debug, Clone)]
pub struct RigidTireArgs {
    /// Footprint state of the structure stage (footprint.ron): the loaded FE tire's deformed
    /// outer surface, with its wheel load, footprint area and inflation pressure.
    #[arg(long, conflicts_with_all = ["geometry", "load", "pressure"])]
    pub footprint: Option<PathBuf>,
    /// Geometric tire, used when no footprint is given: `piarc-165r15` (undeformed torus
    /// cut by the pavement plane at the deflection; not an FE footprint).
    #[arg(long)]
    pub geometry: Option<String>,
    /// Wheel load of the geometric tire (default 4kN; a footprint brings its own).
    #[arg(long)]
    pub load: Option<String>,
    /// Inflation pressure of the geometric tire, for the NASA comparison (default 200kPa).
    #[arg(long)]
    pub pressure: Option<String>,
    #[arg(long, default_value = "7mm")]
    pub water_depth: String,
    /// Water (and pavement) speeds relative to the axle.
    #[arg(long, default_value = "40,60,80,100,120km/h")]
    pub speeds: String,
    /// Cell size.
    #[arg(long, default_value = "4mm")]
    pub cell: String,
    /// Simulated time per speed in flow-throughs of the box (box length / speed).
    #[arg(long, default_value_t = 1.5)]
    pub flow_throughs: f64,
    #[arg(long)]
    pub out: PathBuf,
    #[arg(long)]
    pub quiet: bool,
}

pub(super) fn run_rigid_tire(a: &RigidTireArgs) -> Result<Summary, Error> {
    let mut prov = ProvenanceBuilder::new("hydroplane rigid-tire", env!("CARGO_PKG_VERSION"));
    let tire = match &a.footprint {
        Some(path) => {
            prov.input(InputFile::hash(path)?)
                .parameter("footprint", path.display());
            rigid_tire::TireSource::Footprint(path.clone())
        }
        None => {
            let name = a.geometry.as_deref().unwrap_or("piarc-165r15");
            let load = a.load.as_deref().unwrap_or("4kN");
            let pressure = a.pressure.as_deref().unwrap_or("200kPa");
            prov.parameter("geometry", name)
                .parameter("load", load)
                .parameter("pressure", pressure);
            rigid_tire::TireSource::Geometry {
                name: name.to_string(),
                load_n: quantity(load, Dimension::Force, "--load")?,
                pressure_pa: quantity(pressure, Dimension::Pressure, "--pressure").and_then(
                    |p| {
                        roadgrip_state::operating::check_inflation_pa("--pressure", p)
                            .map_err(|problem| Error::input("--pressure", problem))?;
                        Ok(p)
                    },
                )?,
            }
        }
    };
    let cfg = rigid_tire::Config {
        tire,
        water_depth: quantity(&a.water_depth, Dimension::Length, "--water-depth")?,
        speeds: parse_list(&a.speeds, Dimension::Speed)
            .map_err(|e| Error::input("--speeds", e.to_string()))?,
        cell: quantity(&a.cell, Dimension::Length, "--cell")?,
        flow_throughs: a.flow_throughs,
        progress: !a.quiet,
    };
    prov.parameter("water_depth", &a.water_depth)
        .parameter("speeds", &a.speeds)
        .parameter("cell", &a.cell)
        .parameter("flow_throughs", a.flow_throughs);
    rigid_tire::run_to_dir(&cfg, &a.out, &prov)
}
