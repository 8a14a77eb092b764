//! `hydroplane empirical`: its arguments, parsed into the stage's typed inputs
//! ([`crate::stage`] runs them).

use super::{opt_quantity, quantity};
use crate::empirical::Inputs;
use crate::Error;
use roadgrip_state::summary::Summary;
use roadgrip_state::units::Dimension;
use std::path::PathBuf;

#[derive(clap::Args, Debug, Clone)]
pub struct EmpiricalArgs {
    /// Inflation pressure (gauge), e.g. 200kPa.
    #[arg(long, allow_hyphen_values = true)]
    pub pressure: String,
    /// Water film thickness above the texture, e.g. 5mm.
    #[arg(long)]
    pub water_depth: Option<String>,
    /// Mean texture depth of the pavement, e.g. 1mm.
    #[arg(long)]
    pub mtd: Option<String>,
    /// Tire tread depth, e.g. 8mm.
    #[arg(long)]
    pub tread_depth: Option<String>,
    /// Footprint aspect ratio width / length.
    #[arg(long)]
    pub footprint_aspect: Option<f64>,
    /// Wheel spin-down defining hydroplaning in Gallaway's model, %.
    #[arg(long, default_value_t = 10.0)]
    pub spin_down: f64,
    /// Wambold's five coefficients k1,k2,k3,k4,k5 (the thesis lists only four).
    #[arg(long)]
    pub wambold_k: Option<String>,
    #[arg(long)]
    pub out: PathBuf,
}

/// The empirical inputs of the `empirical` subcommand.
pub fn empirical_inputs(a: &EmpiricalArgs) -> Result<Inputs, Error> {
    let wambold_k = match &a.wambold_k {
        Some(s) => {
            let v: Result<Vec<f64>, _> = s.split(',').map(|x| x.trim().parse::<f64>()).collect();
            match v {
                // their finiteness is checked with the other inputs (`Inputs::validate`)
                Ok(v) if v.len() == 5 => Some([v[0], v[1], v[2], v[3], v[4]]),
                _ => {
                    return Err(Error::input(
                        "--wambold-k",
                        "expected five finite numbers k1,k2,k3,k4,k5",
                    ))
                }
            }
        }
        None => None,
    };
    Ok(Inputs {
        pressure_pa: quantity(&a.pressure, Dimension::Pressure, "--pressure")?,
        water_depth_m: opt_quantity(&a.water_depth, Dimension::Length, "--water-depth")?,
        mtd_m: opt_quantity(&a.mtd, Dimension::Length, "--mtd")?,
        tread_depth_m: opt_quantity(&a.tread_depth, Dimension::Length, "--tread-depth")?,
        footprint_aspect: a.footprint_aspect,
        spin_down_pct: a.spin_down,
        wambold_k,
    })
}

pub(super) fn run_empirical(a: &EmpiricalArgs) -> Result<Summary, Error> {
    crate::stage::run(&empirical_inputs(a)?, &a.out)
}
