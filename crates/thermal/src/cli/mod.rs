//! The command line of `tire-heat` (and `roadgrip tire-heat`), and the run it drives:
//! read the mesh, sources and properties, set up the model, solve, write the files.
//!
//! `args` parses, `setup` reads and checks every input, `run` solves, `report` writes the
//! files and the summary, `chain_step` is the stage as `roadgrip run` calls it.

mod args;
mod chain_step;
mod report;
mod run;
mod setup;

pub use args::Args;
pub use chain_step::chain_step;
pub use run::run;
pub use setup::{setup, Setup};
