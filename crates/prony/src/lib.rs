//! roadgrip-prony, stage 1: rheometer isotherms -> time-temperature superposition with WLF ->
//! master curve -> Prony series of the tread rubber (thesis chapter 2, appendices 2.1-2.3),
//! written as a `roadgrip.material` state file, Abaqus and ANSYS cards, CSV tables and plots.
//!
//! Read top-down: [`csv_input`] (files -> isotherms), [`shifting`] (pairwise shifts),
//! [`wlf_fit`], [`g_inf`] (appendix 2.1), [`grid_fit`] (NNLS, [`nnls`]) or [`staged`]
//! (appendix 2.3, with [`joint`] and [`lm`]), [`terms`], [`reshift`], [`fit`] (the whole pipeline),
//! [`outputs`], [`cards`], [`plots`], [`stage`] and [`cli`].

pub mod cards;
pub mod cli;
pub mod csv_input;
pub mod delimited;
pub mod error;
pub mod fit;
pub mod g_inf;
pub mod grid_fit;
pub mod grouping;
pub mod isotherm;
pub mod joint;
pub mod lm;
pub mod model;
pub mod nnls;
pub mod outputs;
pub mod plots;
pub mod points;
pub mod report;
pub mod reshift;
pub mod search;
pub mod shifting;
pub mod stage;
pub mod staged;
pub mod synth;
pub mod synth_dma;
pub mod terms;
pub mod wlf_fit;

pub use error::Error;
