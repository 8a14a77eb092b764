//! The stage as a typed call: a [`Config`] (SI numbers and paths) and [`run`]`(config,
//! out_dir)`: read -> fit -> write files and plots. The command line ([`crate::cli`]) only
//! parses into a `Config`; the chain builds one directly.

use crate::csv_input::{read_isotherms, read_shift_factors, ModulusKind, ReadOptions};
use crate::error::Error;
use crate::fit::{fit, Fit, FitOptions, GInf, Method};
use crate::outputs::{material, summary, write_all, POISSON_TABLE_3_1};
use crate::plots::write_plots;
use crate::wlf_fit::C2_RANGE_K;
use roadgrip_state::material::Material;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::summary::Summary;
use roadgrip_state::{InputFile, RunOutcome, StateError};
use std::path::{Path, PathBuf};

/// The embedded default input: the synthetic DSR set of the PIARC tread rubber.
pub const DEFAULT_RHEOLOGY: &str =
    include_str!("../../../data/rheology/piarc_sbr_dsr_synthetic.csv");
/// How the embedded default is named in provenance and errors.
pub const DEFAULT_RHEOLOGY_NAME: &str = "data/rheology/piarc_sbr_dsr_synthetic.csv (embedded)";

/// An input file held in memory.
struct Input<'a> {
    name: &'a str,
    text: &'a str,
}

/// Where the isotherms come from.
#[derive(Debug, Clone, PartialEq)]
pub enum Data {
    /// The embedded synthetic DSR set of the PIARC tread rubber ([`DEFAULT_RHEOLOGY`]).
    Embedded,
    /// A rheometer export (CSV).
    File(PathBuf),
}

/// One run of the stage: the data, how to read them and how to fit them (SI numbers, degC
/// for temperatures).
#[derive(Debug, Clone)]
pub struct Config {
    pub data: Data,
    /// A file of given shift factors (columns T, log_aT): no shifting.
    pub shift_factors: Option<PathBuf>,
    /// Measured modulus; `None`: from the column names (E_... is tensile), else shear.
    pub modulus: Option<ModulusKind>,
    /// Poisson's ratio (E -> G and the cards); `None`: 0.45 of thesis Table 3.1.
    pub poisson: Option<f64>,
    /// Points within this temperature difference are one isotherm when there is no Set
    /// column, K.
    pub temperature_tolerance_k: f64,
    /// The fit (its `shift_factors` must be empty: [`run`] reads them from
    /// [`Config::shift_factors`]).
    pub fit: FitOptions,
    /// Material name in the state file and the cards.
    pub material_name: String,
    pub plots: bool,
}

impl Config {
    /// The defaults of the command line for `data`: modulus from the columns, nu = 0.45, NNLS
    /// with g_inf from the appendix 2.1 regression, T_ref 30 C when measured around it,
    /// isotherms 1 K apart joined, material "tread", plots.
    pub fn new(data: Data) -> Self {
        Config {
            data,
            shift_factors: None,
            modulus: None,
            poisson: None,
            temperature_tolerance_k: 1.0,
            fit: FitOptions {
                t_ref_c: None,
                method: Method::Nnls,
                terms: 4,
                g_inf: GInf::Regression,
                shift_factors: None,
                max_temp_c: None,
                max_terms: None,
                wlf_c2_k: None,
            },
            material_name: "tread".into(),
            plots: true,
        }
    }

    /// Refuse impossible options; errors name the command line's flag.
    pub fn check(&self) -> Result<(), Error> {
        if let Some(nu) = self.poisson.filter(|nu| !(-1.0 < *nu && *nu < 0.5)) {
            return Err(Error::option(
                "--poisson",
                format!("must lie in (-1, 0.5), found {nu}"),
            ));
        }
        let f = &self.fit;
        if f.terms == 0 || f.terms > 40 {
            return Err(Error::option(
                "--terms",
                format!("must be 1 .. 40, found {}", f.terms),
            ));
        }
        if let Some(n) = f.max_terms {
            if n == 0 || n > 40 {
                return Err(Error::option(
                    "--max-terms",
                    format!("must be 1 .. 40, found {n}"),
                ));
            }
            if f.method == Method::Staged && f.terms > n {
                return Err(Error::option(
                    "--max-terms",
                    format!("{n} is below --terms {} of the staged method", f.terms),
                ));
            }
        }
        if let Some(c2) = f.wlf_c2_k {
            let (lo, hi) = C2_RANGE_K;
            if !(lo..=hi).contains(&c2) {
                return Err(Error::option(
                    "--wlf-c2",
                    format!("must lie in the physical range {lo} .. {hi} K, found {c2}"),
                ));
            }
        }
        if let GInf::Fixed(v) = f.g_inf {
            if !(v >= 0.0 && v.is_finite()) {
                return Err(Error::option(
                    "--g-inf",
                    format!("must be a finite modulus >= 0 Pa, found {v}"),
                ));
            }
        }
        if f.shift_factors.is_some() {
            // one way in, so the provenance records the file the shifts came from
            return Err(Error::option(
                "--shift-factors",
                "give the shift factors as a file (Config::shift_factors), not as a table in the fit options",
            ));
        }
        let t = self.temperature_tolerance_k;
        if t.is_nan() || t < 0.0 {
            return Err(Error::option("--temp-tol", "must be >= 0 K"));
        }
        for (t, flag) in [(f.t_ref_c, "--tref"), (f.max_temp_c, "--max-temp")] {
            if let Some(t) = t.filter(|t| !(*t > -273.15 && t.is_finite())) {
                return Err(Error::option(
                    flag,
                    format!("must lie above absolute zero, found {t} C"),
                ));
            }
        }
        Ok(())
    }

    /// The options as provenance parameters: SI numbers, the unit in the name.
    fn parameters(&self) -> Vec<(&'static str, String)> {
        let f = &self.fit;
        let mut p = vec![
            ("method", f.method.name().to_string()),
            (
                "poisson",
                self.poisson.unwrap_or(POISSON_TABLE_3_1).to_string(),
            ),
            (
                "g_inf",
                match f.g_inf {
                    GInf::Regression => "regression".into(),
                    GInf::Fixed(v) => format!("{v} Pa"),
                },
            ),
        ];
        if let Some(m) = self.modulus {
            p.push(("modulus", format!("{m:?}").to_lowercase()));
        }
        if f.method == Method::Staged {
            p.push(("terms", f.terms.to_string()));
        }
        let optional = [
            ("t_ref_c", f.t_ref_c),
            ("max_temp_c", f.max_temp_c),
            ("wlf_c2_k", f.wlf_c2_k),
            ("max_terms", f.max_terms.map(|n| n as f64)),
        ];
        for (name, v) in optional {
            if let Some(v) = v {
                p.push((name, v.to_string()));
            }
        }
        p
    }
}

/// What the stage produced.
#[derive(Debug)]
pub struct Outcome {
    pub fit: Fit,
    pub material: Material,
    pub summary: Summary,
}

impl Outcome {
    /// The one-screen summary for the terminal.
    pub fn screen(&self, dir: &Path) -> String {
        let mut s = format!(
            "prony-fit: {} terms ({}), g_inf = {:.4e} Pa, WLF c1 = {:.4}, c2 = {:.3} K at T_ref = {} C; files in {}\n",
            self.material.terms.len(),
            self.material.fit.method,
            self.material.g_inf_pa,
            self.material.wlf.c1,
            self.material.wlf.c2_k,
            self.material.wlf.t_ref_c,
            dir.display()
        );
        let (lo, hi) = self.material.fit.tau_window_s;
        s.push_str("  term        g_k (Pa)       tau_k (s)  in data window\n");
        for (k, t) in self.material.terms.iter().enumerate() {
            let inside = if t.tau_s < lo || t.tau_s > hi {
                "no"
            } else {
                "yes"
            };
            s.push_str(&format!(
                "  {:>4}  {:>14.6e}  {:>14.6e}  {inside}\n",
                k + 1,
                t.g_pa,
                t.tau_s
            ));
        }
        let e = &self.fit.err_measured;
        let w = &self.fit.err_wlf;
        s.push_str(&format!(
            "  RMS log10 error (decades), model as written (terms + WLF of material.inp): \
             storage {:.4}  loss {:.4}  |complex| {:.4}\n",
            w.rms_storage, w.rms_loss, w.rms_complex
        ));
        s.push_str(&format!(
            "    the same terms at each isotherm's measured shift:                   \
             storage {:.4}  loss {:.4}  |complex| {:.4}\n",
            e.rms_storage, e.rms_loss, e.rms_complex
        ));
        // Per-term notes are the last column of the table above.
        for n in self
            .material
            .fit
            .notes
            .iter()
            .filter(|n| !n.starts_with("term "))
        {
            s.push_str(&format!("  note: {n}\n"));
        }
        s
    }
}

/// Run the stage: read the data (and the shift factors), fit, write into `dir`.
pub fn run(cfg: &Config, dir: &Path) -> Result<Outcome, Error> {
    cfg.check()?;
    let _lock = roadgrip_state::lock::OutputLock::acquire(dir, "prony-fit")?;
    let shift = cfg
        .shift_factors
        .as_ref()
        .map(|p| {
            read(p)
                .map(|t| (p.display().to_string(), t))
                .map_err(|e| Error::option("--shift-factors", e.to_string()))
        })
        .transpose()?;
    let shift = shift.as_ref().map(|(n, t)| Input { name: n, text: t });
    match &cfg.data {
        Data::Embedded => fit_to_dir(
            Input {
                name: DEFAULT_RHEOLOGY_NAME,
                text: DEFAULT_RHEOLOGY,
            },
            shift,
            cfg,
            dir,
        ),
        Data::File(path) => {
            let text = read(path)?;
            let name = path.display().to_string();
            fit_to_dir(
                Input {
                    name: &name,
                    text: &text,
                },
                shift,
                cfg,
                dir,
            )
        }
    }
}

/// The text of a file, an error naming it.
fn read(path: &Path) -> Result<String, Error> {
    std::fs::read_to_string(path).map_err(|source| {
        Error::State(StateError::Io {
            path: path.to_path_buf(),
            action: "read",
            source,
        })
    })
}

/// The stage on `input` (and an optional shift-factor file) held in memory, into `dir`.
fn fit_to_dir(
    input: Input,
    shift_file: Option<Input>,
    cfg: &Config,
    dir: &Path,
) -> Result<Outcome, Error> {
    let poisson = cfg.poisson.unwrap_or(POISSON_TABLE_3_1);
    let mut prov = ProvenanceBuilder::new("prony-fit", env!("CARGO_PKG_VERSION"));
    prov.input(InputFile::from_bytes(input.name, input.text.as_bytes()));
    for (k, v) in cfg.parameters() {
        prov.parameter(k, v);
    }
    let reading = read_isotherms(
        input.name,
        input.text,
        &ReadOptions {
            modulus: cfg.modulus,
            poisson,
            temperature_tolerance_c: cfg.temperature_tolerance_k,
        },
    )?;
    let mut fit_opts = cfg.fit.clone();
    if let Some(sf) = &shift_file {
        prov.input(InputFile::from_bytes(sf.name, sf.text.as_bytes()));
        fit_opts.shift_factors = Some((sf.name.to_string(), read_shift_factors(sf.name, sf.text)?));
    }
    let merges = reading.merges.clone();
    let fitted = fit(input.name, reading.isotherms, &fit_opts).map_err(|e| e.noting(&merges))?;
    let mut mat = material(&fitted, &cfg.material_name, poisson, cfg.poisson.is_some());
    mat.fit.notes.extend(merges);
    if reading.modulus == ModulusKind::Tensile {
        mat.fit.notes.push(format!(
            "tensile moduli converted to shear by G = E / (2 (1 + nu)) with nu = {poisson}"
        ));
    }
    mat.validate("the fitted material")?;
    let summary = summary(&fitted, &mat);
    write_all(
        dir,
        &fitted,
        &mat,
        prov.finish(RunOutcome::Completed),
        &summary,
    )?;
    if cfg.plots {
        write_plots(dir, &fitted)?;
    }
    Ok(Outcome {
        fit: fitted,
        material: mat,
        summary,
    })
}
