//! Provenance of a state file: which program made it, from which inputs (with their SHA-256),
//! with which parameters, how long it took and how the run ended.

use crate::StateError;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::path::Path;
use std::time::{Instant, SystemTime, UNIX_EPOCH};

/// How a run ended. Every state file says so, also the one a failed run leaves behind.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum RunOutcome {
    /// The run finished and its results are valid.
    Completed,
    /// The user interrupted the run (Ctrl-C); the results are those reached so far.
    Interrupted { at: String },
    /// The run stopped on an error; `message` says where and why.
    Failed { message: String },
}

/// One input file of a run and its SHA-256 digest (hex).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InputFile {
    pub path: String,
    pub sha256: String,
}

impl InputFile {
    /// Hash a file on disk.
    pub fn hash(path: &Path) -> Result<Self, StateError> {
        let bytes = std::fs::read(path).map_err(|source| StateError::Io {
            path: path.to_path_buf(),
            action: "read",
            source,
        })?;
        Ok(Self::from_bytes(&path.display().to_string(), &bytes))
    }

    /// Name an input held in memory (an embedded default) by its content.
    pub fn from_bytes(name: &str, bytes: &[u8]) -> Self {
        let digest = Sha256::digest(bytes);
        let sha256 = digest.iter().map(|b| format!("{b:02x}")).collect();
        InputFile {
            path: name.to_string(),
            sha256,
        }
    }
}

/// Who made a state file, from what, and how the run ended.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Provenance {
    pub program: String,
    pub program_version: String,
    pub inputs: Vec<InputFile>,
    /// Parameters (name, value): as given on the command line (the value with its unit), or
    /// from a typed stage call as an SI number, its unit in the name (`pressure_pa`, `dx_m`).
    pub parameters: Vec<(String, String)>,
    /// Start of the run, seconds since 1970-01-01 UTC.
    pub started_unix_s: u64,
    /// Wall-clock time of the run, s.
    pub wall_time_s: f64,
    pub outcome: RunOutcome,
}

/// Collects provenance while a stage runs; [`ProvenanceBuilder::finish`] stamps wall time and
/// outcome.
#[derive(Debug, Clone)]
pub struct ProvenanceBuilder {
    program: String,
    program_version: String,
    inputs: Vec<InputFile>,
    parameters: Vec<(String, String)>,
    started_unix_s: u64,
    started: Instant,
}

impl ProvenanceBuilder {
    pub fn new(program: &str, program_version: &str) -> Self {
        ProvenanceBuilder {
            program: program.to_string(),
            program_version: program_version.to_string(),
            inputs: Vec::new(),
            parameters: Vec::new(),
            started_unix_s: SystemTime::now()
                .duration_since(UNIX_EPOCH)
                .map(|d| d.as_secs())
                .unwrap_or(0),
            started: Instant::now(),
        }
    }

    pub fn input(&mut self, file: InputFile) -> &mut Self {
        self.inputs.push(file);
        self
    }

    pub fn parameter(&mut self, name: &str, value: impl ToString) -> &mut Self {
        self.parameters.push((name.to_string(), value.to_string()));
        self
    }

    /// Seconds since the builder was made.
    pub fn elapsed_s(&self) -> f64 {
        self.started.elapsed().as_secs_f64()
    }

    pub fn finish(&self, outcome: RunOutcome) -> Provenance {
        Provenance {
            program: self.program.clone(),
            program_version: self.program_version.clone(),
            inputs: self.inputs.clone(),
            parameters: self.parameters.clone(),
            started_unix_s: self.started_unix_s,
            wall_time_s: self.elapsed_s(),
            outcome,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sha256_of_known_text() {
        // FIPS 180-2 test vector "abc".
        let f = InputFile::from_bytes("abc", b"abc");
        assert_eq!(
            f.sha256,
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
    }
}
