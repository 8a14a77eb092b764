//! The static stage as a typed call: a [`Config`] (SI numbers and paths) and
//! [`run`]`(config, out_dir, mesher)`. The command line ([`crate::cli`]) only parses into a
//! `Config`; the chain builds one directly.

mod case;
mod report;
mod static_run;

pub use case::DEFAULT_RUBBER;
pub(crate) use case::{materials, options, resolve, static_spec};
pub(crate) use report::calibration_summary;
pub use static_run::MESH_FILE;

use crate::cli::{Error, Mesher};
use roadgrip_state::StateError;
use std::path::PathBuf;

/// Where the tire comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum TireSource {
    /// A prebuilt `tire-mesh` state (tire_mesh.ron with a 3D mesh).
    Mesh(PathBuf),
    /// A built-in tire (piarc-165r15, ...), meshed by the mesher.
    Preset(String),
    /// A tire specification file (RON, `roadgrip.tire`), meshed by the mesher.
    Spec(PathBuf),
}

/// The tire and how it is loaded (shared by the run and the calibration).
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    pub tire: TireSource,
    /// Inflation pressure, Pa.
    pub pressure_pa: f64,
    /// Rubber `material` state: the print's rubber is its relaxed modulus g_inf (the rule
    /// of the static footprint: docs/validation.md, "The rubber of a static footprint").
    pub material: Option<PathBuf>,
    /// Tire temperature, C: recorded in the footprint as the rubber temperature the rolling
    /// stage starts from; the relaxed rubber of the print does not depend on it.
    pub temperature_c: f64,
    /// Young's moduli of the carcass-ply and belt cords (overriding the tire's), Pa.
    pub e_ply_pa: Option<f64>,
    pub e_belt_pa: Option<f64>,
    /// Mesh densities of a tire meshed from a spec or preset (its static mesh's otherwise):
    /// circumferential segments, section element size (m), the finely meshed arc around the
    /// contact (deg) and its segments.
    pub segments: Option<u32>,
    pub element_size_m: Option<f64>,
    pub contact_arc_deg: Option<f64>,
    pub contact_segments: Option<u32>,
    /// No progress lines on stderr.
    pub quiet: bool,
    /// Factorise the consistent (unsymmetric) tangent with LU instead of Cholesky.
    pub lu: bool,
    /// Solve on all the unknowns even where the half-turn symmetry would halve them
    /// (`roadgrip_mechanics::symmetry`; a cross-check of the half model).
    pub full_model: bool,
}

impl Case {
    /// The defaults of the command line (200 kPa, 20 C) for `tire`.
    pub fn new(tire: TireSource) -> Self {
        Case {
            tire,
            pressure_pa: 200e3,
            material: None,
            temperature_c: 20.0,
            e_ply_pa: None,
            e_belt_pa: None,
            segments: None,
            element_size_m: None,
            contact_arc_deg: None,
            contact_segments: None,
            quiet: false,
            lu: false,
            full_model: false,
        }
    }

    /// Refuse a physically impossible case; errors name the command line's flag. (The mesh
    /// densities are checked where a spec is meshed with them, `static_spec`: a
    /// prebuilt mesh ignores them.)
    pub fn check(&self) -> Result<(), Error> {
        let bad = |flag: &str, value: String, problem: &str| -> Error {
            StateError::invalid(flag, value, problem).into()
        };
        if !(self.pressure_pa > 0.0 && self.pressure_pa < 2.0e6) {
            return Err(bad(
                "--pressure",
                format!("{} Pa", self.pressure_pa),
                "the inflation pressure must lie in (0, 2 MPa)",
            ));
        }
        if !(self.temperature_c > -273.15 && self.temperature_c < 500.0) {
            return Err(bad(
                "--temperature",
                format!("{}C", self.temperature_c),
                "a tire temperature must lie above absolute zero and below 500 C",
            ));
        }
        for (e, flag) in [(self.e_ply_pa, "--e-ply"), (self.e_belt_pa, "--e-belt")] {
            if let Some(e) = e.filter(|e| !(*e > 0.0 && e.is_finite())) {
                return Err(bad(flag, format!("{e} Pa"), "a cord modulus must be > 0"));
            }
        }
        Ok(())
    }
}

/// One static run: inflate once, then load through `loads_n` (ascending, N).
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    pub case: Case,
    pub loads_n: Vec<f64>,
}

impl Config {
    /// Refuse an impossible case or load list; errors name the command line's flag.
    pub fn check(&self) -> Result<(), Error> {
        let l = &self.loads_n;
        if l.is_empty()
            || l.iter().any(|&w| !(w > 0.0 && w.is_finite()))
            || l.windows(2).any(|w| w[1] <= w[0])
        {
            let list: Vec<String> = l.iter().map(|w| format!("{w} N")).collect();
            return Err(StateError::invalid(
                "--loads",
                list.join(","),
                "expected ascending wheel loads > 0 N",
            )
            .into());
        }
        self.case.check()
    }
}

/// Run the static stage into `out` (with `mesher` for a preset or a spec); returns the
/// summary written to `out/summary.csv`.
pub fn run(
    cfg: &Config,
    out: &std::path::Path,
    mesher: Option<&dyn Mesher>,
) -> Result<roadgrip_state::summary::Summary, Error> {
    roadgrip_fem::sparse::DirectSolver::set_threads(rayon::current_num_threads());
    static_run::static_run(cfg, out, mesher)
}
