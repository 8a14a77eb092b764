//! The arguments of `tire-heat` and the parsing of their temperatures and quantities.

use crate::properties::parse_override;
use crate::stage::{checked_temperature, Config, Sources, Transient};
use crate::{sources, Error};
use clap::Parser;
use roadgrip_state::units::{parse_quantity, Dimension};
use std::path::PathBuf;

/// Axisymmetric heat transfer of the tire cross-section (thesis 4.2.3, Table 4.1): steady,
/// or a transient warm-up with the sources switched off after --stop-at (cool-down).
#[derive(Parser, Debug, Clone, Default)]
#[command(name = "tire-heat", version)]
pub struct Args {
    /// The tire mesh (tire_mesh.ron of tire-mesh, also of `tire-mesh import MODEL.inp`).
    #[arg(long)]
    pub mesh: PathBuf,
    /// Heat sources: a heat-source state file (from the dissipation stage).
    #[arg(long, conflicts_with = "region_source")]
    pub source: Option<PathBuf>,
    /// Prescribed sources per region, W/m^3: REGION=W_PER_M3,... (the files say `prescribed`).
    #[arg(long)]
    pub region_source: Option<String>,
    /// Operating condition file (operating.ron): ambient, pavement and contained-air
    /// temperatures and speed, unless given by the options below.
    #[arg(long)]
    pub operating: Option<PathBuf>,
    /// Ambient air temperature (default 20C).
    #[arg(long)]
    pub ambient: Option<String>,
    /// Pavement temperature (default 25C, the thesis' standard case).
    #[arg(long)]
    pub pavement: Option<String>,
    /// Contained-air temperature (default ambient + 15 C).
    #[arg(long)]
    pub air: Option<String>,
    /// Rim temperature (default: the contained air).
    #[arg(long)]
    pub rim: Option<String>,
    /// Speed (70km/h, 19.4m/s; a bare number is m/s); default 70km/h.
    #[arg(long)]
    pub speed: Option<String>,
    /// Tread rubber material state (material.ron of prony-fit): its k, rho and c.
    #[arg(long)]
    pub material: Option<PathBuf>,
    /// Compound table replacing the embedded data/thermal/materials.ron.
    #[arg(long)]
    pub materials: Option<PathBuf>,
    /// Transient run (warm-up from --initial, cool-down after --stop-at).
    #[arg(long)]
    pub transient: bool,
    /// End time of the transient (default 2500s).
    #[arg(long, requires = "transient")]
    pub until: Option<String>,
    /// Time after which the sources are off.
    #[arg(long, requires = "transient")]
    pub stop_at: Option<String>,
    /// Uniform initial temperature of the transient (default: ambient).
    #[arg(long, requires = "transient")]
    pub initial: Option<String>,
    /// Fixed time step (no adaptivity).
    #[arg(long, requires = "transient")]
    pub dt: Option<String>,
    /// Local error tolerance per time step, K (default 0.01).
    #[arg(long, requires = "transient")]
    pub tolerance: Option<f64>,
    /// No progress of the transient on stderr (otherwise a live line in a terminal, one line
    /// in a log).
    #[arg(long)]
    pub quiet: bool,
    /// Override a film coefficient, W/(m^2 K): TREAD_SURFACE (tread to air),
    /// SIDEWALL_SURFACE, RIM, CAVITY, CONTACT (tread to pavement). Repeatable.
    #[arg(long = "h")]
    pub h: Vec<String>,
    /// Emissivity of the tread and sidewall (default 0.95, black rubber).
    #[arg(long)]
    pub emissivity: Option<f64>,
    /// Share of the revolution the tread spends on the pavement (default: contact length /
    /// circumference; 0 means the tread sees only air).
    #[arg(long)]
    pub contact_fraction: Option<f64>,
    /// Footprint length for the default contact share (default 160mm).
    #[arg(long)]
    pub contact_length: Option<String>,
    /// Override a region's conductivity, W/(m K): REGION=VALUE. Repeatable.
    #[arg(long = "k")]
    pub k: Vec<String>,
    /// Override a region's volumetric heat capacity, J/(m^3 K): REGION=VALUE. Repeatable.
    #[arg(long = "rho-c")]
    pub rho_c: Vec<String>,
    /// Also write the same problem as a CalculiX deck (ccx_heat.inp) for cross-checking (a
    /// transient with --dt steps, or 1000 steps, in ccx's backward Euler).
    #[arg(long)]
    pub write_ccx: bool,
    /// Skip the pictures.
    #[arg(long)]
    pub no_plots: bool,
    /// Output directory.
    #[arg(long)]
    pub out: PathBuf,
}

impl Args {
    /// The stage's [`Config`] of these arguments: quantities parsed to SI (errors name the
    /// flag), temperatures checked against absolute zero.
    pub fn config(&self) -> Result<Config, Error> {
        let sources = match (&self.source, &self.region_source) {
            (Some(p), _) => Sources::File(p.clone()),
            (None, Some(list)) => Sources::Regions(sources::parse_region_rates(list)?),
            (None, None) => {
                return Err(Error::Input(
                    "no heat sources: give --source SOURCE.ron (a heat-source state) or --region-source REGION=W_PER_M3,...".into(),
                ))
            }
        };
        let overrides = |list: &[String], what: &str| {
            list.iter()
                .map(|s| parse_override(s, what))
                .collect::<Result<Vec<_>, _>>()
        };
        let transient = if self.transient {
            Some(Transient {
                until_s: quantity(&self.until, "--until", Dimension::Time)?,
                stop_at_s: quantity(&self.stop_at, "--stop-at", Dimension::Time)?,
                initial_c: temperature(&self.initial, "--initial")?,
                dt_s: quantity(&self.dt, "--dt", Dimension::Time)?,
                tolerance_k: self.tolerance,
            })
        } else {
            None
        };
        Ok(Config {
            mesh: self.mesh.clone(),
            sources,
            operating: self.operating.clone(),
            ambient_c: temperature(&self.ambient, "--ambient")?,
            pavement_c: temperature(&self.pavement, "--pavement")?,
            air_c: temperature(&self.air, "--air")?,
            rim_c: temperature(&self.rim, "--rim")?,
            speed_m_s: quantity(&self.speed, "--speed", Dimension::Speed)?,
            material: self.material.clone(),
            materials: self.materials.clone(),
            transient,
            quiet: self.quiet,
            h: overrides(&self.h, "--h")?,
            emissivity: self.emissivity,
            contact_fraction: self.contact_fraction,
            contact_length_m: quantity(
                &self.contact_length,
                "--contact-length",
                Dimension::Length,
            )?,
            k: overrides(&self.k, "--k")?,
            rho_c: overrides(&self.rho_c, "--rho-c")?,
            write_ccx: self.write_ccx,
            plots: !self.no_plots,
        })
    }
}

/// A temperature option, checked above absolute zero; errors name `what`.
fn temperature(opt: &Option<String>, what: &str) -> Result<Option<f64>, Error> {
    opt.as_ref()
        .map(|s| {
            let t = parse_quantity(s, Dimension::TemperatureC)
                .map_err(|e| Error::Input(format!("{what}: {e}")))?;
            checked_temperature(t, what)
        })
        .transpose()
}

/// An optional quantity of dimension `dim`; errors name `what`.
fn quantity(opt: &Option<String>, what: &str, dim: Dimension) -> Result<Option<f64>, Error> {
    opt.as_ref()
        .map(|s| parse_quantity(s, dim).map_err(|e| Error::Input(format!("{what}: {e}"))))
        .transpose()
}
