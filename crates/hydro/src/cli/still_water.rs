//! `hydroplane still-water`: a tank at rest, its pressure profile against rho g (h - z), the
//! spurious velocities and state.

use super::quantity;
use super::report::{finish_solver_run, solver_summary};
use crate::{still_water, Error};
use roadgrip_plot::{Chart, Series};
use roadgrip_state::atomic::create_dir;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::summary::Summary;
use roadgrip_state::table::Table;
use roadgrip_state::units::Dimension;
use std::path::PathBuf;

#[derive(clap::Args, Debug, Clone)]
pub struct StillWaterArgs {
    /// 2 or 3 dimensions.
    #[arg(long, default_value_t = 2)]
    pub dim: usize,
    /// Water depth (not a multiple of the cell size, so the surface cuts cells).
    #[arg(long, default_value = "0.4137m")]
    pub depth: String,
    /// Tank width (and length in 3D).
    #[arg(long, default_value = "0.2m")]
    pub width: String,
    /// Cell size.
    #[arg(long, default_value = "10mm")]
    pub cell: String,
    /// Simulated time.
    #[arg(long, default_value = "1s")]
    pub until: String,
    #[arg(long)]
    pub out: PathBuf,
    #[arg(long)]
    pub quiet: bool,
}

pub(super) fn run_still_water(a: &StillWaterArgs) -> Result<Summary, Error> {
    let cfg = still_water::Config {
        dim: a.dim,
        depth: quantity(&a.depth, Dimension::Length, "--depth")?,
        width: quantity(&a.width, Dimension::Length, "--width")?,
        cell: quantity(&a.cell, Dimension::Length, "--cell")?,
        until_s: quantity(&a.until, Dimension::Time, "--until")?,
        progress: !a.quiet,
    };
    let mut prov = ProvenanceBuilder::new("hydroplane still-water", env!("CARGO_PKG_VERSION"));
    prov.parameter("dim", a.dim)
        .parameter("depth", &a.depth)
        .parameter("cell", &a.cell);
    let r = still_water::run(&cfg)?;
    create_dir(&a.out)?;
    let mut t = Table::new(&["z_m", "pressure_pa", "rho_g_depth_pa", "relative_error"]);
    for row in &r.profile {
        t.push(&[row.0, row.1, row.2, (row.1 - row.2) / row.2]);
    }
    t.write(&a.out.join("pressure.csv"))?;
    Chart::new("Still water: pressure vs height", "pressure (Pa)", "z (m)")
        .with(Series::points(
            "roadgrip VOF",
            r.profile.iter().map(|p| (p.1, p.0)).collect(),
        ))
        .with(Series::line(
            "rho g (h - z)",
            r.profile.iter().map(|p| (p.2, p.0)).collect(),
        ))
        .write(&a.out.join("pressure"))?;
    let rec = r.record.clone();
    let mut s = solver_summary(&rec);
    s.num("max_pressure_error", r.max_rel_pressure_error, "-")
        .num("max_spurious_velocity", r.max_spurious_velocity, "m/s")
        .text("status", &rec.status, "-");
    finish_solver_run(&a.out, rec, &prov, s)
}
