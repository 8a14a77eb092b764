//! Errors of the Prony stage; every variant names the file (or option) and says what was expected.

use roadgrip_plot::PlotError;
use roadgrip_state::StateError;

#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A cell or header of an input file that does not fit.
    #[error("{file}:{line}: column `{column}`: {problem}")]
    Cell {
        file: String,
        line: usize,
        column: String,
        problem: String,
    },
    /// The data as a whole cannot be fitted (too few isotherms or points, ...).
    #[error("{file}: {problem}")]
    Data { file: String, problem: String },
    /// A command-line option out of its physical range.
    #[error("option {option}: {problem}")]
    Option { option: String, problem: String },
    #[error(transparent)]
    State(#[from] StateError),
    #[error(transparent)]
    Plot(#[from] PlotError),
}

impl Error {
    pub(crate) fn cell(file: &str, line: usize, column: &str, problem: impl Into<String>) -> Self {
        Error::Cell {
            file: file.to_string(),
            line,
            column: column.to_string(),
            problem: problem.into(),
        }
    }

    pub(crate) fn data(file: &str, problem: impl Into<String>) -> Self {
        Error::Data {
            file: file.to_string(),
            problem: problem.into(),
        }
    }

    /// The same error with `notes` appended to a data problem (what the reading joined, which
    /// may explain why the data cannot be fitted).
    pub(crate) fn noting(self, notes: &[String]) -> Self {
        match self {
            Error::Data { file, problem } if !notes.is_empty() => Error::Data {
                file,
                problem: format!("{problem}; note: {}", notes.join("; ")),
            },
            other => other,
        }
    }

    pub(crate) fn option(option: &str, problem: impl Into<String>) -> Self {
        Error::Option {
            option: option.to_string(),
            problem: problem.into(),
        }
    }
}
