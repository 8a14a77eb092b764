//! The command line of `prony-fit` (and of `roadgrip prony-fit`):
//! `prony-fit INPUT.csv --out DIR [--modulus shear|tensile] [--poisson NU] [--tref C]
//! [--shift-factors FILE] [--method nnls|staged] [--terms N] [--max-terms N] [--wlf-c2 K]
//! [--max-temp C] [--no-plots]`, and `prony-fit synth --out FILE` / `prony-fit synth-dma --out
//! FILE` that regenerate the synthetic data sets.

use crate::csv_input::ModulusKind;
use crate::error::Error;
use crate::fit::{FitOptions, GInf, Method};
use crate::stage::{self, Config, Data, Outcome};
use crate::synth::{synthetic_csv, SynthArgs};
use crate::synth_dma::{dma_csv, SynthDmaArgs};
use roadgrip_state::summary::Summary;
use roadgrip_state::table::uncommented_lines;
use roadgrip_state::units::{parse_quantity, Dimension};
use std::path::{Path, PathBuf};

/// Fit a Prony series with WLF shift to rheometer isotherms.
#[derive(Debug, Clone, clap::Parser)]
#[command(
    name = "prony-fit",
    version,
    args_conflicts_with_subcommands = true,
    subcommand_negates_reqs = true
)]
pub struct Args {
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Isotherms (CSV).
    #[arg(required = true)]
    pub input: Option<PathBuf>,
    /// Output directory (created if missing).
    #[arg(long, required = true)]
    pub out: Option<PathBuf>,
    /// Measured modulus; default: from the column names (E_... is tensile), else shear.
    #[arg(long, value_enum)]
    pub modulus: Option<ModulusKind>,
    /// Poisson's ratio (E -> G and the cards); default 0.45 (thesis Table 3.1).
    #[arg(long)]
    pub poisson: Option<f64>,
    /// Reference temperature (30, 30C, 303.15K); default 30 C when measured around it.
    #[arg(long, allow_hyphen_values = true)]
    pub tref: Option<String>,
    /// Shift factors file (columns T, log_aT): no shifting.
    #[arg(long)]
    pub shift_factors: Option<PathBuf>,
    /// Prony fit method.
    #[arg(long, value_enum, default_value_t = Method::Nnls)]
    pub method: Method,
    /// Number of terms of the staged method.
    #[arg(long, default_value_t = 4)]
    pub terms: usize,
    /// Most Prony terms (nnls method); default: one per decade of the reduced-time window.
    #[arg(long)]
    pub max_terms: Option<usize>,
    /// Fix the WLF c2 (K) instead of fitting it, e.g. where two isotherms cannot determine it.
    #[arg(long)]
    pub wlf_c2: Option<String>,
    /// Drop isotherms above this temperature (140, 140C).
    #[arg(long, allow_hyphen_values = true)]
    pub max_temp: Option<String>,
    /// Long-term modulus: "regression" (appendix 2.1) or a value (0, 1.2MPa).
    #[arg(long, default_value = "regression")]
    pub g_inf: String,
    /// Points within this temperature difference are one isotherm when there is no Set column.
    #[arg(long, default_value = "1C")]
    pub temp_tol: String,
    /// Material name in the state file and the cards.
    #[arg(long, default_value = "tread")]
    pub name: String,
    /// Do not draw the plots.
    #[arg(long)]
    pub no_plots: bool,
}

#[derive(Debug, Clone, clap::Subcommand)]
pub enum Command {
    /// Write the synthetic DSR data set (thesis Table 2.1 terms, stated WLF, seeded noise).
    Synth(SynthArgs),
    /// Write the DMA-like tensile set through the glass transition (seeded; see synth_dma).
    SynthDma(SynthDmaArgs),
}

/// A temperature option: a bare number is degC, else a quantity with unit.
fn temperature(option: &str, text: &str) -> Result<f64, Error> {
    if let Ok(v) = text.trim().parse::<f64>() {
        return Ok(v);
    }
    parse_quantity(text, Dimension::TemperatureC).map_err(|e| Error::option(option, e.to_string()))
}

/// `--wlf-c2`: a temperature difference in K (`60`, `60K`); its range is checked by the
/// stage.
fn wlf_c2(text: &str) -> Result<f64, Error> {
    let t = text.trim();
    t.strip_suffix('K')
        .unwrap_or(t)
        .trim()
        .parse()
        .map_err(|_| Error::option("--wlf-c2", format!("not a number of kelvin: \"{text}\"")))
}

impl Args {
    /// The stage's typed [`Config`] from the command line (the stage checks the values).
    pub fn config(&self) -> Result<Config, Error> {
        let Some(input) = &self.input else {
            return Err(Error::option("INPUT", "required"));
        };
        let g_inf = if self.g_inf.trim() == "regression" {
            GInf::Regression
        } else {
            let v = parse_quantity(&self.g_inf, Dimension::Pressure)
                .map_err(|e| Error::option("--g-inf", format!("{e}; or \"regression\"")))?;
            GInf::Fixed(v)
        };
        let optional_temperature =
            |flag: &str, t: &Option<String>| t.as_deref().map(|t| temperature(flag, t)).transpose();
        let mut cfg = Config::new(Data::File(input.clone()));
        cfg.shift_factors = self.shift_factors.clone();
        cfg.modulus = self.modulus;
        cfg.poisson = self.poisson;
        cfg.temperature_tolerance_k = temperature("--temp-tol", &self.temp_tol)?;
        cfg.fit = FitOptions {
            t_ref_c: optional_temperature("--tref", &self.tref)?,
            method: self.method,
            terms: self.terms,
            g_inf,
            shift_factors: None,
            max_temp_c: optional_temperature("--max-temp", &self.max_temp)?,
            max_terms: self.max_terms,
            wlf_c2_k: self.wlf_c2.as_deref().map(wlf_c2).transpose()?,
        };
        cfg.material_name = self.name.clone();
        cfg.plots = !self.no_plots;
        Ok(cfg)
    }
}

/// Run the stage as the command line asks; returns the outcome and the output directory.
pub fn run_outcome(args: &Args) -> Result<(Outcome, PathBuf), Error> {
    let Some(out) = &args.out else {
        return Err(Error::option("--out", "required"));
    };
    let outcome = stage::run(&args.config()?, out)?;
    Ok((outcome, out.clone()))
}

/// Run the command line: the fit (or the synthetic-data generator); returns the headline
/// results. Prints nothing.
pub fn run(args: &Args) -> Result<Summary, Error> {
    match &args.command {
        Some(Command::Synth(s)) => return synth(s),
        Some(Command::SynthDma(s)) => return synth_dma(s),
        None => {}
    }
    Ok(run_outcome(args)?.0.summary)
}

/// Run and print the one-screen summary (what the binaries do).
pub fn run_and_print(args: &Args) -> Result<Summary, Error> {
    let written = match &args.command {
        Some(Command::Synth(s)) => Some(("synth", &s.out, synth(s)?)),
        Some(Command::SynthDma(s)) => Some(("synth-dma", &s.out, synth_dma(s)?)),
        None => None,
    };
    if let Some((name, out, summary)) = written {
        print!(
            "prony-fit {name}: wrote {}\n{}",
            out.display(),
            summary.to_screen()
        );
        return Ok(summary);
    }
    let (outcome, dir) = run_outcome(args)?;
    print!("{}", outcome.screen(&dir));
    Ok(outcome.summary)
}

fn synth(s: &SynthArgs) -> Result<Summary, Error> {
    if !(s.t_step > 0.0 && s.t_max >= s.t_min && s.points >= 2 && s.noise >= 0.0) {
        return Err(Error::option(
            "synth",
            "needs --t-step > 0, --t-max >= --t-min, --points >= 2, --noise >= 0",
        ));
    }
    write_synthetic(&s.out, &synthetic_csv(s), 1)
}

fn synth_dma(s: &SynthDmaArgs) -> Result<Summary, Error> {
    write_synthetic(&s.out, &dma_csv(s.seed), 2)
}

/// Write a generated data set; `header_rows` is the number of header rows after the comments.
fn write_synthetic(out: &Path, text: &str, header_rows: usize) -> Result<Summary, Error> {
    roadgrip_state::atomic::write_atomic(out, text.as_bytes())?;
    let mut summary = Summary::new();
    let rows = uncommented_lines(text).count() - header_rows;
    summary.num("n_points", rows as f64, "-");
    Ok(summary)
}
