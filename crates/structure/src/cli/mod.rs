//! The command line of `tire-static` (also `roadgrip tire-static`):
//!
//! `tire-static --tire SPEC.ron | --preset piarc-165r15 | --mesh tire_mesh.ron
//!  --pressure 200kPa --loads 1200,2000,3000,4000N --out DIR` inflates once and loads
//! through the list, writing DIR/footprint.ron (last load), DIR/footprints.csv, the pressure
//! prints, the load-deflection chart, DIR/tire_static.vtu and DIR/summary.csv.
//!
//! `tire-static calibrate ...` searches the carcass-ply and belt moduli over the ranges of
//! thesis Table 3.2, and optionally the running surface's width and crown radius (the
//! section drawing, thesis Fig. 3.2, is not in the reference), for the best match to a
//! measured footprint (default: the thesis' calibration point, 200 kPa and 4000 N -> 160 mm x
//! 106 mm) and writes the calibrated spec.
//!
//! Building a mesh from a spec or preset needs the mesher, another stage; the binaries hand
//! it in through [`Mesher`], and without one those inputs fail with a clear message.

//!
//! Here the dispatch, the errors and the mesher the binaries hand in; `args` parses into the
//! stage's [`crate::stage::Config`] (the plain run, [`crate::stage::run`]) or a calibration,
//! which `calibrate` runs.

mod args;
mod calibrate;

pub use crate::stage::{DEFAULT_RUBBER, MESH_FILE};
pub use args::{Args, CalibrateArgs, CaseArgs, Command, RunArgs};
pub use calibrate::calibration_score;

use roadgrip_fem::sparse::DirectSolver;
use roadgrip_state::summary::Summary;
use roadgrip_state::tire::TireSpec;
use roadgrip_state::tire_mesh::TireMesh;
use roadgrip_state::StateError;
use std::path::Path;

#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error(transparent)]
    State(#[from] StateError),
    #[error("{0}")]
    Usage(String),
    #[error("{0}")]
    Mesher(String),
    #[error("{message}; {state} records how the run ended")]
    Solve { message: String, state: String },
    #[error(transparent)]
    Plot(#[from] roadgrip_plot::PlotError),
}

/// The mesher, handed in by the binaries (a stage crate does not depend on another stage).
pub trait Mesher {
    /// The spec of a built-in tire and its RON text.
    fn preset(&self, name: &str) -> Result<(TireSpec, String), String>;
    /// Parse a spec file.
    fn parse_spec(&self, path: &Path, text: &str) -> Result<TireSpec, String>;
    /// Mesh a spec (2D section and 3D revolve).
    fn mesh(&self, spec: &TireSpec) -> Result<TireMesh, String>;
}

/// Run without a mesher (`--mesh` only).
pub fn run(args: &Args) -> Result<Summary, Error> {
    run_with(args, None)
}

/// Run with a mesher for `--tire` and `--preset`.
pub fn run_with(args: &Args, mesher: Option<&dyn Mesher>) -> Result<Summary, Error> {
    match &args.command {
        Some(Command::Calibrate(c)) => {
            DirectSolver::set_threads(rayon::current_num_threads());
            calibrate::calibrate(c, mesher)
        }
        None => {
            let (cfg, out) = args.run.config()?;
            crate::stage::run(&cfg, &out, mesher)
        }
    }
}
