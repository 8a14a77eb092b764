//! The command line of `dissipate` (and `roadgrip dissipate`): it only parses into a
//! [`crate::stage::Config`] and calls [`crate::stage::run`].

use crate::friction;
use crate::stage::Config;
use clap::Parser;
use std::path::PathBuf;

/// Heat sources of the rolling tire (thesis 4.2.2, eq. 4.36-4.40): the dashpot energy lost per
/// revolution in each ring of elements of a steady-rolling state, over the revolution time, on
/// the thermal mesh's cross-section, and the contact patch's frictional heat on the tread.
#[derive(Parser, Debug, Clone)]
#[command(name = "dissipate", version)]
pub struct Args {
    /// The steady-rolling state (rolling.ron of tire-roll steady; the tire mesh it names is read
    /// too).
    #[arg(long)]
    pub rolling: PathBuf,
    /// The tire mesh whose cross-section receives the sources (tire_mesh.ron of tire-mesh, the
    /// one tire-heat solves on).
    #[arg(long)]
    pub mesh: PathBuf,
    /// Thermal effusivity sqrt(k rho c) of the tread rubber, W s^0.5/(m^2 K) (default: k 0.28,
    /// rho 1150, c 1900, about 782).
    #[arg(long)]
    pub tire_effusivity: Option<f64>,
    /// Thermal effusivity of the road, W s^0.5/(m^2 K) (default: dense asphalt, k 1.2, rho
    /// 2350, c 920, about 1611).
    #[arg(long)]
    pub road_effusivity: Option<f64>,
    /// Skip the pictures.
    #[arg(long)]
    pub no_plots: bool,
    /// Output directory.
    #[arg(long)]
    pub out: PathBuf,
}

impl Args {
    pub fn config(&self) -> Config {
        let mut cfg = Config::new(self.rolling.clone(), self.mesh.clone());
        cfg.tire_effusivity = self
            .tire_effusivity
            .unwrap_or_else(friction::tread_rubber_effusivity);
        cfg.road_effusivity = self
            .road_effusivity
            .unwrap_or_else(friction::asphalt_effusivity);
        cfg.plots = !self.no_plots;
        cfg
    }
}
