//! roadgrip-thermal, stage 5 (thesis chapter 4.2.3, Table 4.1, sections 4.4.1-4.4.4): how hot
//! the tire runs, where, and how fast it warms up and cools down.
//!
//! 2D axisymmetric conduction on the tire cross-section,
//!
//!   rho c dT/dt - div(k grad T) = q                                       (thesis eq. 4.41)
//!
//! with per-region conductivity and heat capacity ([`properties`]), the heat sources of a
//! `heat-source` state or prescribed per-region rates ([`sources`]), and the boundary
//! conditions of Table 4.1 ([`boundary`]): tread and sidewall to the ambient air (film
//! h = 5.9 + 3.7 v and radiation), tread to the pavement (12000 W/(m^2 K) weighted by the share
//! of the revolution spent in the footprint), bead to rim (88000) and liner to the contained air
//! (5.9). The program reads top-down: set up the [`model`] (assemble the linear operators once),
//! solve [`steady`] (Newton, radiation is nonlinear) or [`transient`] (variable-step BDF2 with a
//! local error estimate), then write the files; [`stage`] is the run as a typed call (`Config`),
//! [`cli`] the command line that parses into it. Rebar layers are smeared into the belt package
//! regions (a steel-cord composite in `data/thermal/materials.ron`) and ignored elsewhere.
//! [`ccx`] writes the same problem for CalculiX; [`sample`] makes small meshes for tests and
//! benchmarks.

pub mod boundary;
pub mod ccx;
pub mod cli;
pub mod model;
mod output;
pub mod probes;
pub mod properties;
pub mod sample;
pub mod sources;
pub mod stage;
pub mod steady;
pub mod transient;

pub use cli::{run, Args};
pub use stage::{Config, Sources, Transient};

use roadgrip_fem::sparse::SolverError;
use roadgrip_state::StateError;

/// Everything that can stop a thermal run; each message names the input and what was expected.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error(transparent)]
    State(#[from] StateError),
    #[error(transparent)]
    Plot(#[from] roadgrip_plot::PlotError),
    /// A bad or physically impossible input, refused before any work starts.
    #[error("{0}")]
    Input(String),
    #[error("linear solver: {0}")]
    Solver(#[from] SolverError),
    #[error("{0}")]
    NotConverged(String),
    #[error("interrupted at t = {0} s; the state file records the field reached so far")]
    Interrupted(f64),
}

/// Absolute zero on the Celsius scale.
pub const ABSOLUTE_ZERO_C: f64 = -273.15;
