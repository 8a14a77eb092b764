//! The command line of `tire-roll` (and `roadgrip tire-roll`): it only parses into a
//! [`crate::stage::Config`] (units by the state crate's quantity parser) and calls
//! [`crate::stage::run`].

use crate::stage::{Config, Error, RubberTemperature, DEFAULT_STICK_STIFFNESS_PA_M};
use clap::{Parser, Subcommand};
use roadgrip_state::summary::Summary;
use roadgrip_state::units::{parse_list, parse_quantity, Dimension};
use std::path::PathBuf;

/// Rolling of the tire (thesis 4.2.1): `steady` solves steady-state rolling (free rolling,
/// braking, traction, cornering) on a smooth road from a static footprint; `transient` rolls
/// the tire from a steady state over a pavement texture in time (explicit dynamics).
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
    /// Transient rolling over a pavement texture from a steady state: friction (hysteretic and
    /// interface), dissipation, the energy balance.
    Transient(TransientArgs),
}

#[derive(clap::Args, Debug, Clone)]
pub struct TransientArgs {
    /// The steady-rolling state to start from (rolling.ron of tire-roll steady).
    #[arg(long)]
    pub from: PathBuf,
    /// The pavement texture (surface.ron of pave-surface).
    #[arg(long, required_unless_present = "smooth")]
    pub surface: Option<PathBuf>,
    /// Roll on the smooth road instead (the cross-check against tire-roll steady).
    #[arg(long, conflicts_with = "surface")]
    pub smooth: bool,
    /// Slip ratio kappa = (V - omega R_e)/V in [0, 1] (0.2 or 20%; 1 a locked wheel).
    #[arg(long, allow_hyphen_values = true)]
    pub slip_ratio: String,
    /// Slip angle (5deg; a bare number is radians).
    #[arg(long, allow_hyphen_values = true)]
    pub slip_angle: Option<String>,
    /// Interface (Coulomb) friction coefficient; default the steady state's.
    #[arg(long, allow_hyphen_values = true)]
    pub mu: Option<f64>,
    /// Length of the textured stretch of road (200mm).
    #[arg(long, allow_hyphen_values = true, default_value = "200mm")]
    pub length: String,
    /// Smooth road rolled before the texture, where the explicit tire settles (50mm).
    #[arg(long, allow_hyphen_values = true, default_value = "50mm")]
    pub settle: String,
    /// Tangential stick penalty (Pa/m) of the elastic stick before sliding.
    #[arg(long, allow_hyphen_values = true)]
    pub stick_stiffness: Option<f64>,
    /// Hourglass coefficient of the one-point elements (0.05).
    #[arg(long, allow_hyphen_values = true, default_value_t = 0.05)]
    pub hourglass: f64,
    /// Time step as a fraction of the stable bound (0.9).
    #[arg(long, allow_hyphen_values = true, default_value_t = 0.9)]
    pub safety: f64,
    /// Time constant of the servo that holds the wheel load by the road's height (2ms).
    #[arg(long, allow_hyphen_values = true, default_value = "2ms")]
    pub servo_time: String,
    /// Stop the run as unstable when the relative energy error exceeds this (0.05).
    #[arg(long, allow_hyphen_values = true, default_value_t = 0.05)]
    pub max_energy_error: f64,
    /// VTU frames of the tire over the texture (6).
    #[arg(long, default_value_t = 6)]
    pub frames: usize,
    /// Roll the steady state's own mesh instead of one revolved again fine over the arc the
    /// run turns through (the +-20 deg fine arc then starts to leave the +-15 deg patch after
    /// about 5 deg of roll and has left it after about 35 deg).
    #[arg(long)]
    pub steady_mesh: bool,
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

impl TransientArgs {
    /// The stage's configuration.
    pub fn config(&self) -> Result<crate::transient::Config, Error> {
        let q = |t: &str, d, flag: &str| {
            parse_quantity(t, d).map_err(|e| Error::Input(format!("{flag}: {e}")))
        };
        let mut cfg = crate::transient::Config::new(
            self.from.clone(),
            self.surface.clone(),
            q(&self.slip_ratio, Dimension::Ratio, "--slip-ratio")?,
            q(&self.length, Dimension::Length, "--length")?,
        );
        if let Some(a) = &self.slip_angle {
            cfg.slip_angle_deg = q(a, Dimension::Angle, "--slip-angle")?.to_degrees();
        }
        cfg.mu = self.mu;
        cfg.settle_m = q(&self.settle, Dimension::Length, "--settle")?;
        cfg.stick_stiffness_pa_m = self.stick_stiffness.unwrap_or(DEFAULT_STICK_STIFFNESS_PA_M);
        cfg.hourglass = self.hourglass;
        cfg.safety = self.safety;
        cfg.servo_time_s = q(&self.servo_time, Dimension::Time, "--servo-time")?;
        cfg.max_energy_error = self.max_energy_error;
        cfg.frames = self.frames;
        cfg.steady_mesh = self.steady_mesh;
        cfg.quiet = self.quiet;
        cfg.plots = !self.no_plots;
        Ok(cfg)
    }
}

/// Run the subcommand `args` names: its summary, its output directory and its name.
pub fn run(args: &Args) -> Result<(Summary, PathBuf, &'static str), Error> {
    match &args.command {
        Command::Steady(a) => {
            let cfg = a.config()?;
            Ok((crate::stage::run(&cfg, &a.out)?, a.out.clone(), "steady"))
        }
        Command::Transient(a) => {
            let cfg = a.config()?;
            Ok((
                crate::transient::run::run(&cfg, &a.out)?,
                a.out.clone(),
                "transient",
            ))
        }
    }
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
