//! roadgrip-chain: the crate that joins the stages (DESIGN.md, "Workspace"). It holds the run
//! layout ([`layout`]), the one table through which every stage is called ([`stages`]),
//! `roadgrip run` ([`run`]), the thermo-mechanical loop `roadgrip loop` ([`thermo_loop`]) and
//! parameter studies, `roadgrip sweep` ([`study`]).
//!
//! Like `coupling`, this crate depends on the stage crates; no stage crate depends on it.

pub mod cache;
pub mod hash;
pub mod layout;
mod mesher;
pub mod run;
pub mod stages;
pub mod study;
pub mod summary_file;
pub mod thermo_loop;

pub use mesher::TireMesher;

use roadgrip_state::StateError;

/// An error of a chained run or a study: which stage or field failed and why.
#[derive(Debug, thiserror::Error)]
pub enum ChainError {
    #[error(transparent)]
    State(#[from] StateError),
    #[error("stage {stage} failed: {message}")]
    Stage { stage: String, message: String },
    #[error("interrupted during stage {0}; {1} says how far the run got")]
    Interrupted(String, String),
    #[error("{path}:{line}:{column}: {message}")]
    Parse {
        path: String,
        line: usize,
        column: usize,
        message: String,
    },
    /// A study file that cannot run: `field` is its path in the file.
    #[error("{context}: field `{field}` {problem}")]
    Study {
        context: String,
        field: String,
        problem: String,
    },
    #[error("{0}")]
    Backend(String),
}
