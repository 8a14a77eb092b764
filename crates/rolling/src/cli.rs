//! The command line of `tire-roll` (and `roadgrip tire-roll`): it only parses into a
//! [`crate::stage::Config`] (units by the state crate's quantity parser) and calls
//! [`crate::stage::run`].

use crate::stage::{Config, Error, RubberTemperature, DEFAULT_STICK_STIFFNESS_PA_M};
use clap::{Parser, Subcommand};
use roadgrip_state::units::{parse_list, parse_quantity, Dimension};
use std::path::PathBuf;

/// Rolling of the tire (thesis 4.2.1): `steady` solves steady-state rolling (free rolling,
/// braking, traction, cornering) on a smooth road from a static footprint.
#[derive(Parser, Debug, Clone)]
#[command(name = "tire-roll", version)]
pub struct Args {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug, Clone)]
pub enum Command {
    /// Steady-state rolling at one speed: free rolling, then the slip ratios, then the slip
    /// angles (each continued from the last).
    Steady(SteadyArgs),
}

use crate::preconditioner::Kind;

#[derive(clap::Args, Debug, Clone)]
pub struct SteadyArgs {
    /// The static footprint (footprint.ron of tire-static; its tire_mesh.ron beside it).
    #[arg(long)]
    pub footprint: PathBuf,
    /// The tread rubber (material.ron of prony-fit): Prony terms, WLF, density.
    #[arg(long)]
    pub material: PathBuf,
    /// Speed of the axle over the road (70km/h; a bare number is m/s).
    #[arg(long, allow_hyphen_values = true)]
    pub speed: String,
    /// Interface (Coulomb) friction coefficient of the tread on the road.
    #[arg(long, allow_hyphen_values = true)]
    pub mu: f64,
    /// Free rolling only (the default when no slip is given).
    #[arg(long)]
    pub free_rolling: bool,
    /// Slip ratios kappa = (V - omega R_e)/V, > 0 braking: a list (0,0.05,0.1 or 0,5,10%), or a
    /// range written first,second,...,last (0,0.01,...,0.2).
    #[arg(long, allow_hyphen_values = true)]
    pub slip_ratios: Option<String>,
    /// Slip angles: a list or a range with a unit (0,0.5,...,10deg); a bare number is radians.
    #[arg(long, allow_hyphen_values = true)]
    pub slip_angles: Option<String>,
    /// Rubber temperature (20C); default the footprint's.
    #[arg(long, allow_hyphen_values = true, conflicts_with = "temperatures")]
    pub temperature: Option<String>,
    /// Rubber temperature per cross-section cell: a temperature state (tire-heat).
    #[arg(long)]
    pub temperatures: Option<PathBuf>,
    /// Start from the free rolling of this rolling state (rolling.ron of the same footprint's
    /// tire, ending at free rolling) instead of rolling up from the footprint.
    #[arg(long)]
    pub start: Option<PathBuf>,
    /// Tangential stick penalty (Pa/m) of the elastic stick before sliding.
    #[arg(long, allow_hyphen_values = true)]
    pub stick_stiffness: Option<f64>,
    /// Roll the rubber elastic at its long-term modulus (no dashpots): a mechanics check.
    #[arg(long)]
    pub elastic: bool,
    /// Convergence tolerance on |R| relative to the force scale.
    #[arg(long)]
    pub tolerance: Option<f64>,
    /// The factorisation that preconditions the Newton-Krylov solves: auto (LU below 30 000
    /// unknowns, LBL^T of the symmetric part above), lu or symmetric.
    #[arg(long, value_enum, default_value_t = PreconditionerArg::Auto)]
    pub preconditioner: PreconditionerArg,
    /// No progress lines on stderr.
    #[arg(long)]
    pub quiet: bool,
    /// Skip the plots (the state, tables and VTU are still written).
    #[arg(long)]
    pub no_plots: bool,
    /// Output directory.
    #[arg(long)]
    pub out: PathBuf,
}

/// The `--preconditioner` choices.
#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum PreconditionerArg {
    Auto,
    Lu,
    Symmetric,
}

/// Expand `first,second,...,last` into the arithmetic range; other lists are returned as
/// they are. The unit of the last item applies to all (the state crate's list rule).
pub fn expand_range(text: &str, dim: Dimension, flag: &str) -> Result<Vec<f64>, Error> {
    let bad = |m: String| Error::Input(format!("{flag} {text}: {m}"));
    let items: Vec<&str> = text.split(',').map(str::trim).collect();
    let Some(dots) = items.iter().position(|s| *s == "..." || *s == "…") else {
        return parse_list(text, dim).map_err(|e| bad(e.to_string()));
    };
    if dots != 2 || items.len() != 4 {
        return Err(bad("a range is written first,second,...,last".into()));
    }
    let ends = parse_list(&format!("{},{},{}", items[0], items[1], items[3]), dim)
        .map_err(|e| bad(e.to_string()))?;
    let (a, b, c) = (ends[0], ends[1], ends[2]);
    let step = b - a;
    if step == 0.0 || (c - a) / step < 0.0 {
        return Err(bad("the range does not reach its last value".into()));
    }
    let n = ((c - a) / step + 1e-9).floor() as usize;
    if n > 10_000 {
        return Err(bad(format!("{n} points: more than 10000")));
    }
    let mut v: Vec<f64> = (0..=n).map(|i| a + step * i as f64).collect();
    if (v[n] - c).abs() > 1e-9 * step.abs() {
        v.push(c);
    }
    Ok(v)
}

impl SteadyArgs {
    /// The stage's configuration.
    pub fn config(&self) -> Result<Config, Error> {
        let q = |t: &str, d, flag: &str| {
            parse_quantity(t, d).map_err(|e| Error::Input(format!("{flag}: {e}")))
        };
        let mut cfg = Config::new(
            self.footprint.clone(),
            self.material.clone(),
            q(&self.speed, Dimension::Speed, "--speed")?,
            self.mu,
        );
        if let Some(s) = &self.slip_ratios {
            cfg.slip_ratios = expand_range(s, Dimension::Ratio, "--slip-ratios")?;
        }
        if let Some(s) = &self.slip_angles {
            cfg.slip_angles_deg = expand_range(s, Dimension::Angle, "--slip-angles")?
                .into_iter()
                .map(f64::to_degrees)
                .collect();
        }
        if self.free_rolling && (self.slip_ratios.is_some() || self.slip_angles.is_some()) {
            return Err(Error::Input(
                "--free-rolling: free rolling only, but slip ratios or angles were given".into(),
            ));
        }
        cfg.start = self.start.clone();
        cfg.temperature = match (&self.temperature, &self.temperatures) {
            (Some(t), _) => {
                RubberTemperature::Uniform(q(t, Dimension::TemperatureC, "--temperature")?)
            }
            (None, Some(p)) => RubberTemperature::Field(p.clone()),
            (None, None) => RubberTemperature::Footprint,
        };
        cfg.stick_stiffness_pa_m = self.stick_stiffness.unwrap_or(DEFAULT_STICK_STIFFNESS_PA_M);
        cfg.elastic = self.elastic;
        if let Some(t) = self.tolerance {
            cfg.options.tolerance = t;
        }
        cfg.options.preconditioner = match self.preconditioner {
            PreconditionerArg::Auto => Kind::Auto,
            PreconditionerArg::Lu => Kind::Lu,
            PreconditionerArg::Symmetric => Kind::SymmetricPart,
        };
        cfg.quiet = self.quiet;
        cfg.plots = !self.no_plots;
        Ok(cfg)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn test_ranges_expand_with_their_unit() {
        let v = expand_range("0,0.5,...,2deg", Dimension::Angle, "--slip-angles").unwrap();
        let d: Vec<f64> = v.iter().map(|x| x.to_degrees()).collect();
        assert_eq!(d.len(), 5);
        assert!((d[4] - 2.0).abs() < 1e-12 && (d[1] - 0.5).abs() < 1e-12);
        let k = expand_range("0,0.01,...,0.2", Dimension::Ratio, "--slip-ratios").unwrap();
        assert_eq!(k.len(), 21);
        let p = expand_range("0,5,10%", Dimension::Ratio, "--slip-ratios").unwrap();
        assert_eq!(p, vec![0.0, 0.05, 0.1]);
        assert!(expand_range("0,...,1", Dimension::Ratio, "--slip-ratios").is_err());
    }
}
