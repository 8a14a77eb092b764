//! roadgrip-tiremesh: stage 2a of roadgrip (thesis chapter 3.3). A tire specification
//! (`roadgrip.tire`) becomes a 2D axisymmetric cross-section mesh with region tags, rebar
//! lines and named boundary sets, which is revolved into a 3D hex8/wedge6 mesh with rebar
//! membranes, checked (positive Jacobians, exact chord-faceted volume, rebar on host
//! elements) and written as a `roadgrip.tire-mesh` state, VTU files and Abaqus/CalculiX input.
//! Users' own Abaqus cross-sections are read by [`import`].
//!
//! Reading order: [`presets`] -> [`contour`] -> [`section`] -> [`revolve`] -> [`checks`] -> [`mesh`] ->
//! [`export_vtu`] / [`export_inp`] -> [`stage`] (the run as a typed call) -> [`cli`] (the
//! command line that parses into it).

pub mod checks;
pub mod cli;
pub mod contour;
pub mod export_inp;
pub mod export_vtu;
pub mod import;
pub mod mesh;
pub mod presets;
pub mod revolve;
pub mod section;
pub mod stage;

use roadgrip_state::StateError;

/// What can go wrong in the tire mesh stage.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error(transparent)]
    State(#[from] StateError),
    /// A specification whose numbers cannot form a cross-section.
    #[error("{context}: {message}")]
    Geometry { context: String, message: String },
    /// Elements with a non-positive Jacobian (0-based indices, Abaqus ids are index + 1).
    #[error("{what}: {} element(s) have a non-positive Jacobian at a Gauss point or corner, first ids (1-based) {first:?}", count)]
    Inverted {
        what: String,
        count: usize,
        first: Vec<u32>,
    },
    /// A check of the finished mesh failed.
    #[error("{what}: {message}")]
    Check { what: String, message: String },
    /// An Abaqus input file that cannot be read (`line` 0: the file as a whole).
    #[error("{file}{}: {message}", at_line(.line))]
    Import {
        file: String,
        line: usize,
        message: String,
    },
    #[error("{0}")]
    Usage(String),
}

fn at_line(line: &usize) -> String {
    if *line > 0 {
        format!(":{line}")
    } else {
        String::new()
    }
}
