//! Errors of reading, checking and writing state files.

use std::path::PathBuf;

/// What went wrong with a state file or an input quantity; every variant names the file (or the
/// command-line value) and says what was expected.
#[derive(Debug, thiserror::Error)]
pub enum StateError {
    #[error("{path}: cannot {action}: {source}")]
    Io {
        path: PathBuf,
        action: &'static str,
        #[source]
        source: std::io::Error,
    },
    #[error("{path}:{line}:{column}: {message}")]
    Parse {
        path: PathBuf,
        line: usize,
        column: usize,
        message: String,
    },
    #[error("{path}: schema is \"{found}\", expected \"{expected}\" (this file holds a different kind of state)")]
    WrongSchema {
        path: PathBuf,
        found: String,
        expected: &'static str,
    },
    #[error(
        "{path}: {schema} version {found} is not supported (this program reads version {expected})"
    )]
    WrongVersion {
        path: PathBuf,
        schema: &'static str,
        found: u32,
        expected: u32,
    },
    #[error("{path}: cannot serialise {schema}: {message}")]
    Serialise {
        path: PathBuf,
        schema: &'static str,
        message: String,
    },
    #[error("{path}: written by {program}, whose run {outcome}; a stage takes only the files of completed runs as inputs (run {program} again)")]
    NotCompleted {
        path: PathBuf,
        program: String,
        outcome: String,
    },
    #[error("{dir}: another run is writing there (lock {lock} held by process {holder}); wait for it or choose another --out")]
    Locked {
        dir: PathBuf,
        lock: PathBuf,
        holder: String,
    },
    #[error("{context}: field `{field}` {problem}")]
    Invalid {
        context: String,
        field: String,
        problem: String,
    },
    #[error("cannot read quantity \"{text}\": {problem}")]
    Quantity { text: String, problem: String },
}

impl StateError {
    /// A physically impossible or malformed value: `context` is the file or document, `field`
    /// the field path, `problem` what was expected.
    pub fn invalid(
        context: impl Into<String>,
        field: impl Into<String>,
        problem: impl Into<String>,
    ) -> Self {
        StateError::Invalid {
            context: context.into(),
            field: field.into(),
            problem: problem.into(),
        }
    }
}
