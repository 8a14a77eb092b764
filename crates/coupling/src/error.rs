//! Errors of the coupled stage: bad input (the option and what was expected), state files, the
//! water solver's and the structure's failures, and a coupling that diverges (with the speed
//! point, the iteration and the residuals so far).

use roadgrip_state::StateError;

#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error(transparent)]
    State(#[from] StateError),
    #[error(transparent)]
    Hydro(#[from] roadgrip_hydro::Error),
    #[error("plot: {0}")]
    Plot(#[from] roadgrip_plot::PlotError),
    /// A physically impossible or malformed parameter, refused before work starts.
    #[error("{field}: {problem}")]
    Input { field: String, problem: String },
    /// The structure's Newton solve failed.
    #[error("{case}, iteration {iteration}: the tire's solve failed: {message}")]
    Structure {
        case: String,
        iteration: usize,
        message: String,
    },
    /// The coupling's residuals grew or became non-finite.
    #[error("{case}: the coupling diverged at iteration {iteration}; lift residuals (of the wheel load): {}", fmt(.residuals))]
    Diverged {
        case: String,
        iteration: usize,
        residuals: Vec<f64>,
    },
    /// The water solver stopped (CFL exceeded, NaN, mass drift) during an iteration.
    #[error("{case}, iteration {iteration}: {message}; lift residuals of the passes before (of the wheel load): {}", fmt(.residuals))]
    Unstable {
        case: String,
        iteration: usize,
        message: String,
        residuals: Vec<f64>,
    },
    /// The user interrupted the run (Ctrl-C).
    #[error("{0}; the state file records how far the run got")]
    Interrupted(String),
}

fn fmt(r: &[f64]) -> String {
    r.iter()
        .map(|v| format!("{v:.3e}"))
        .collect::<Vec<_>>()
        .join(", ")
}

impl Error {
    pub fn input(field: &str, problem: impl Into<String>) -> Self {
        Error::Input {
            field: field.to_string(),
            problem: problem.into(),
        }
    }
}
