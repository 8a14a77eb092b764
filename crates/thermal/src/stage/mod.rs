//! The thermal stage as a typed call: a [`Config`] (SI numbers and paths) and
//! [`run`]`(config, out_dir)`. The command line ([`crate::cli`]) only parses into a `Config`;
//! the chain and the thermo-mechanical loop build one directly.
//!
//! `setup` reads and checks every input, `run` solves, `report` writes the files and the
//! summary.

mod report;
mod run;
mod setup;

pub use run::run;
pub(crate) use setup::checked_temperature;
pub use setup::{setup, Setup};

use crate::properties::Override;
use std::path::PathBuf;

/// The heat sources of a run.
#[derive(Debug, Clone, PartialEq)]
pub enum Sources {
    /// A `heat-source` state file (from the dissipation stage).
    File(PathBuf),
    /// Prescribed rates per region, W/m^3 (the files then say `prescribed`).
    Regions(Vec<(String, f64)>),
}

/// A transient run: a warm-up from `initial_c` (default: the ambient temperature) to
/// `until_s`, the sources off after `stop_at_s` (a cool-down).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Transient {
    /// End time, s (default 2500 s).
    pub until_s: Option<f64>,
    /// Time after which the sources are off, s.
    pub stop_at_s: Option<f64>,
    /// Uniform initial temperature, C.
    pub initial_c: Option<f64>,
    /// Fixed time step, s (no adaptivity).
    pub dt_s: Option<f64>,
    /// Local error tolerance per time step, K (default 0.01).
    pub tolerance_k: Option<f64>,
}

/// One run of the thermal stage. A temperature or speed left `None` comes from the
/// `operating` file when one is given, else from the defaults (ambient 20 C, pavement 25 C,
/// contained air ambient + 15 K, rim the contained air, 70 km/h).
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    /// The tire mesh (a `tire-mesh` state with its 2D cross-section).
    pub mesh: PathBuf,
    pub sources: Sources,
    /// An operating-condition file (operating.ron).
    pub operating: Option<PathBuf>,
    /// Ambient air, pavement, contained air and rim temperatures, C.
    pub ambient_c: Option<f64>,
    pub pavement_c: Option<f64>,
    pub air_c: Option<f64>,
    pub rim_c: Option<f64>,
    /// Speed, m/s.
    pub speed_m_s: Option<f64>,
    /// Tread rubber material state (its k, rho and c).
    pub material: Option<PathBuf>,
    /// Compound table replacing the embedded data/thermal/materials.ron.
    pub materials: Option<PathBuf>,
    /// `None`: the steady state.
    pub transient: Option<Transient>,
    /// No progress on stderr.
    pub quiet: bool,
    /// Film coefficient overrides per boundary set, W/(m^2 K).
    pub h: Vec<Override>,
    /// Emissivity of the tread and sidewall (default 0.95).
    pub emissivity: Option<f64>,
    /// Share of the revolution the tread spends on the pavement (default: contact length /
    /// circumference).
    pub contact_fraction: Option<f64>,
    /// Footprint length for the default contact share, m (default 160 mm).
    pub contact_length_m: Option<f64>,
    /// Conductivity (W/(m K)) and volumetric heat capacity (J/(m^3 K)) overrides per region.
    pub k: Vec<Override>,
    pub rho_c: Vec<Override>,
    /// Also write the problem as a CalculiX deck (ccx_heat.inp).
    pub write_ccx: bool,
    /// Draw the pictures.
    pub plots: bool,
}

impl Config {
    /// A steady run of `mesh` with `sources` at the defaults, with pictures.
    pub fn new(mesh: PathBuf, sources: Sources) -> Self {
        Config {
            mesh,
            sources,
            operating: None,
            ambient_c: None,
            pavement_c: None,
            air_c: None,
            rim_c: None,
            speed_m_s: None,
            material: None,
            materials: None,
            transient: None,
            quiet: false,
            h: Vec::new(),
            emissivity: None,
            contact_fraction: None,
            contact_length_m: None,
            k: Vec::new(),
            rho_c: Vec::new(),
            write_ccx: false,
            plots: true,
        }
    }
}
