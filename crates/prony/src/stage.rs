//! The whole stage on one input: read -> fit -> write files and plots.

use crate::csv_input::{read_isotherms, read_shift_factors, ModulusKind, ReadOptions};
use crate::error::Error;
use crate::fit::{fit, Fit, FitOptions};
use crate::outputs::{material, summary, write_all};
use crate::plots::write_plots;
use roadgrip_state::material::Material;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::summary::Summary;
use roadgrip_state::{InputFile, RunOutcome};
use std::path::Path;

/// The embedded default input: the synthetic DSR set of the PIARC tread rubber.
pub const DEFAULT_RHEOLOGY: &str =
    include_str!("../../../data/rheology/piarc_sbr_dsr_synthetic.csv");
/// How the embedded default is named in provenance and errors.
pub const DEFAULT_RHEOLOGY_NAME: &str = "data/rheology/piarc_sbr_dsr_synthetic.csv (embedded)";

/// An input file held in memory.
pub struct Input<'a> {
    pub name: &'a str,
    pub text: &'a str,
}

/// Everything the stage needs besides the data.
#[derive(Debug, Clone)]
pub struct StageOptions {
    pub modulus: Option<ModulusKind>,
    pub poisson: f64,
    pub poisson_given: bool,
    pub temperature_tolerance_c: f64,
    pub fit: FitOptions,
    pub material_name: String,
    pub plots: bool,
    /// Parameters as given, for provenance.
    pub parameters: Vec<(String, String)>,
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

/// Run the stage on `input` (and an optional shift-factor file), writing into `dir`.
pub fn run_stage(
    input: Input,
    shift_file: Option<Input>,
    opts: &StageOptions,
    dir: &Path,
) -> Result<Outcome, Error> {
    let mut prov = ProvenanceBuilder::new("prony-fit", env!("CARGO_PKG_VERSION"));
    prov.input(InputFile::from_bytes(input.name, input.text.as_bytes()));
    for (k, v) in &opts.parameters {
        prov.parameter(k, v);
    }
    let reading = read_isotherms(
        input.name,
        input.text,
        &ReadOptions {
            modulus: opts.modulus,
            poisson: opts.poisson,
            temperature_tolerance_c: opts.temperature_tolerance_c,
        },
    )?;
    let mut fit_opts = opts.fit.clone();
    if let Some(sf) = &shift_file {
        prov.input(InputFile::from_bytes(sf.name, sf.text.as_bytes()));
        fit_opts.shift_factors = Some((sf.name.to_string(), read_shift_factors(sf.name, sf.text)?));
    }
    let merges = reading.merges.clone();
    let fitted = fit(input.name, reading.isotherms, &fit_opts).map_err(|e| e.noting(&merges))?;
    let mut mat = material(
        &fitted,
        &opts.material_name,
        opts.poisson,
        opts.poisson_given,
    );
    mat.fit.notes.extend(merges);
    if reading.modulus == ModulusKind::Tensile {
        mat.fit.notes.push(format!(
            "tensile moduli converted to shear by G = E / (2 (1 + nu)) with nu = {}",
            opts.poisson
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
    if opts.plots {
        write_plots(dir, &fitted)?;
    }
    Ok(Outcome {
        fit: fitted,
        material: mat,
        summary,
    })
}

/// The stage as a step of `roadgrip run`: the scenario's rheometer file (or, when `None`, the
/// embedded synthetic DSR set), its modulus kind and T_ref; defaults for everything else;
/// plots included. Writes into `dir` and returns the headline results.
pub fn run_scenario(
    rheology: Option<&Path>,
    modulus: &str,
    t_ref_c: f64,
    dir: &Path,
) -> Result<Summary, Error> {
    let kind = match modulus {
        "shear" => ModulusKind::Shear,
        "tensile" => ModulusKind::Tensile,
        other => {
            return Err(Error::option(
                "modulus",
                format!("must be \"shear\" or \"tensile\", found \"{other}\""),
            ))
        }
    };
    let opts = StageOptions {
        modulus: Some(kind),
        poisson: crate::outputs::POISSON_TABLE_3_1,
        poisson_given: false,
        temperature_tolerance_c: 1.0,
        fit: FitOptions {
            t_ref_c: Some(t_ref_c),
            method: crate::fit::Method::Nnls,
            terms: 4,
            g_inf: crate::fit::GInf::Regression,
            shift_factors: None,
            max_temp_c: None,
            max_terms: None,
            wlf_c2_k: None,
        },
        material_name: "tread".into(),
        plots: true,
        parameters: vec![
            ("modulus".into(), modulus.into()),
            ("tref".into(), format!("{t_ref_c}C")),
        ],
    };
    let outcome = match rheology {
        Some(path) => {
            let text = std::fs::read_to_string(path).map_err(|source| {
                Error::State(roadgrip_state::StateError::Io {
                    path: path.to_path_buf(),
                    action: "read",
                    source,
                })
            })?;
            let name = path.display().to_string();
            run_stage(
                Input {
                    name: &name,
                    text: &text,
                },
                None,
                &opts,
                dir,
            )?
        }
        None => run_stage(
            Input {
                name: DEFAULT_RHEOLOGY_NAME,
                text: DEFAULT_RHEOLOGY,
            },
            None,
            &opts,
            dir,
        )?,
    };
    Ok(outcome.summary)
}
