//! roadgrip-pavement: pavement surfaces for roadgrip (thesis chapter 3.4).
//!
//! A surface comes from a synthetic mix (aggregates from the gradation dropped onto a bed,
//! mastic filled to the binder volume: [`deposit`], [`specimen`], [`generate`]), a height map or
//! laser profile ([`readers`]) or a CT image stack ([`ct`]); its texture is measured by
//! [`texture`] (MPD per ISO 13473-1, ETD, RMS) and [`psd`]; [`output`] writes the `surface`
//! state, pictures, VTU and `summary.csv`; [`stage`] is the stage as a typed call (`Config`,
//! `run`) and [`cli`] the `pave-surface` command line that parses into it.

pub mod cli;
pub mod ct;
pub mod deposit;
pub mod generate;
pub mod mix;
pub mod output;
pub mod particle;
pub mod psd;
pub mod readers;
pub mod rng;
pub mod specimen;
pub mod stage;
pub mod texture;
pub mod voxelmesh;

/// Errors of the pavement stage.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error(transparent)]
    State(#[from] roadgrip_state::StateError),
    #[error(transparent)]
    Plot(#[from] roadgrip_plot::PlotError),
    #[error("{0}")]
    Usage(String),
}
