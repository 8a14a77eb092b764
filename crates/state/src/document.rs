//! The state document: `schema`, `version`, `provenance` and a typed `payload`, as RON.

use crate::atomic::write_atomic;
use crate::{Provenance, RunOutcome, StateError};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// A payload type that is stored as a state file of its own kind.
pub trait StateKind: Serialize + DeserializeOwned {
    /// Schema name, `roadgrip.<kind>`.
    const SCHEMA: &'static str;
    /// Version of the payload layout; bumped whenever a field changes meaning or shape.
    const VERSION: u32;
    /// The one check of this kind's physical ranges and sizes; [`read_document`] runs it on
    /// every file it reads, so no reader can forget it. `context` names the file.
    fn check(&self, context: &str) -> Result<(), StateError>;
}

/// One state file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Document<T> {
    pub schema: String,
    pub version: u32,
    pub provenance: Provenance,
    pub payload: T,
}

impl<T: StateKind> Document<T> {
    pub fn new(payload: T, provenance: Provenance) -> Self {
        Document {
            schema: T::SCHEMA.to_string(),
            version: T::VERSION,
            provenance,
            payload,
        }
    }
}

/// The head of any document, read first so that a file of the wrong kind or version is refused
/// with that message instead of a confusing field error.
#[derive(Deserialize)]
struct Head {
    schema: String,
    version: u32,
}

/// Read a state file of kind `T` as the input of a stage: schema, version and fields are
/// checked, the payload's physical ranges ([`StateKind::check`]), and the file must come from a
/// run that completed (a file left by a failed or interrupted run is refused).
pub fn read_document<T: StateKind>(path: &Path) -> Result<Document<T>, StateError> {
    let doc = read_record::<T>(path)?;
    if doc.provenance.outcome != RunOutcome::Completed {
        return Err(StateError::NotCompleted {
            path: path.to_path_buf(),
            program: doc.provenance.program.clone(),
            outcome: match &doc.provenance.outcome {
                RunOutcome::Interrupted { at } => format!("was interrupted ({at})"),
                RunOutcome::Failed { message } => format!("failed: {message}"),
                RunOutcome::Completed => unreachable!("checked above"),
            },
        });
    }
    doc.payload.check(&path.display().to_string())?;
    Ok(doc)
}

/// Read a state file of kind `T` whatever its run's outcome, without the range check: for
/// looking at the record a run left (`run.ron` of a failed run), never as a stage's input.
pub fn read_record<T: StateKind>(path: &Path) -> Result<Document<T>, StateError> {
    let text = std::fs::read_to_string(path).map_err(|source| StateError::Io {
        path: path.to_path_buf(),
        action: "read",
        source,
    })?;
    parse_document(path, &text)
}

/// Parse RON text into `T`, for every RON file roadgrip reads (state files, scenarios, mixes,
/// tire specifications, material tables): a UTF-8 byte-order mark (as Windows editors write)
/// is skipped, and errors name the file, line and column (and the field, for a misspelt or
/// unknown one, since every input type refuses unknown fields).
pub fn parse_ron<T: DeserializeOwned>(path: &Path, text: &str) -> Result<T, StateError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    ron::from_str(text).map_err(|e| parse_error(path, e))
}

/// Parse and check the text of a state file of kind `T`; `path` names it in errors.
pub fn parse_document<T: StateKind>(path: &Path, text: &str) -> Result<Document<T>, StateError> {
    let head: Head = parse_ron(path, text)?;
    if head.schema != T::SCHEMA {
        return Err(StateError::WrongSchema {
            path: path.to_path_buf(),
            found: head.schema,
            expected: T::SCHEMA,
        });
    }
    if head.version != T::VERSION {
        return Err(StateError::WrongVersion {
            path: path.to_path_buf(),
            schema: T::SCHEMA,
            found: head.version,
            expected: T::VERSION,
        });
    }
    parse_ron(path, text)
}

/// Serialise a document to RON text (numbers in full precision, arrays on one line).
pub fn to_ron<T: StateKind>(doc: &Document<T>) -> Result<String, ron::Error> {
    let config = ron::ser::PrettyConfig::new()
        .compact_arrays(true)
        .depth_limit(6);
    ron::ser::to_string_pretty(doc, config)
}

/// Write a state file atomically.
pub fn write_document<T: StateKind>(path: &Path, doc: &Document<T>) -> Result<(), StateError> {
    let text = to_ron(doc).map_err(|e| StateError::Serialise {
        path: path.to_path_buf(),
        schema: T::SCHEMA,
        message: e.to_string(),
    })?;
    write_atomic(path, text.as_bytes())
}

fn parse_error(path: &Path, e: ron::error::SpannedError) -> StateError {
    StateError::Parse {
        path: path.to_path_buf(),
        line: e.span.start.line,
        column: e.span.start.col,
        message: e.code.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::provenance::ProvenanceBuilder;

    #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Probe {
        length_m: f64,
        names: Vec<String>,
    }
    impl StateKind for Probe {
        const SCHEMA: &'static str = "roadgrip.probe";
        const VERSION: u32 = 3;
        fn check(&self, context: &str) -> Result<(), StateError> {
            if self.length_m > 0.0 {
                Ok(())
            } else {
                Err(StateError::invalid(context, "length_m", "must be > 0 m"))
            }
        }
    }

    fn doc() -> Document<Probe> {
        let prov = ProvenanceBuilder::new("test", "0").finish(RunOutcome::Completed);
        Document::new(
            Probe {
                length_m: 0.1 + 0.2,
                names: vec!["a".into()],
            },
            prov,
        )
    }

    #[test]
    fn round_trip_keeps_every_bit() {
        let d = doc();
        let text = to_ron(&d).unwrap();
        let back: Document<Probe> = parse_document(Path::new("p.ron"), &text).unwrap();
        assert_eq!(back, d);
        assert_eq!(back.payload.length_m.to_bits(), (0.1f64 + 0.2).to_bits());
    }

    #[test]
    fn wrong_schema_is_named() {
        let text = to_ron(&doc())
            .unwrap()
            .replace("roadgrip.probe", "roadgrip.surface");
        let err = parse_document::<Probe>(Path::new("x.ron"), &text).unwrap_err();
        let msg = err.to_string();
        assert!(
            msg.contains("x.ron")
                && msg.contains("roadgrip.surface")
                && msg.contains("roadgrip.probe"),
            "{msg}"
        );
    }

    #[test]
    fn wrong_version_is_named() {
        let text = to_ron(&doc()).unwrap().replace("version: 3", "version: 9");
        let err = parse_document::<Probe>(Path::new("x.ron"), &text).unwrap_err();
        assert!(
            matches!(
                err,
                StateError::WrongVersion {
                    found: 9,
                    expected: 3,
                    ..
                }
            ),
            "{err}"
        );
    }

    #[test]
    fn malformed_field_gives_line_column_and_field() {
        let text = to_ron(&doc())
            .unwrap()
            .replace("length_m: ", "length_m: \"long\" , bogus: ");
        let err = parse_document::<Probe>(Path::new("x.ron"), &text).unwrap_err();
        match &err {
            StateError::Parse { line, column, .. } => assert!(*line > 1 && *column > 1, "{err}"),
            other => panic!("expected a parse error, got {other}"),
        }
        let missing = to_ron(&doc()).unwrap().replace("length_m:", "lenght_m:");
        let err = parse_document::<Probe>(Path::new("x.ron"), &missing).unwrap_err();
        assert!(
            err.to_string().contains("length_m") || err.to_string().contains("lenght_m"),
            "{err}"
        );
    }

    fn temp_file(name: &str, text: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("roadgrip-doc-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p
    }

    #[test]
    fn test_document_with_a_byte_order_mark_is_read() {
        let d = doc();
        let text = format!("\u{feff}{}", to_ron(&d).unwrap());
        let back: Document<Probe> = parse_document(Path::new("bom.ron"), &text).unwrap();
        assert_eq!(back, d);
    }

    #[test]
    fn test_document_with_an_unknown_field_is_refused_naming_it() {
        let text = to_ron(&doc())
            .unwrap()
            .replace("length_m:", "lenght_mm: 1.0, length_m:");
        let err = parse_document::<Probe>(Path::new("x.ron"), &text)
            .unwrap_err()
            .to_string();
        assert!(err.contains("x.ron") && err.contains("lenght_mm"), "{err}");
        let text = to_ron(&doc())
            .unwrap()
            .replace("version: 3,", "version: 3, extra: 1,");
        let err = parse_document::<Probe>(Path::new("x.ron"), &text)
            .unwrap_err()
            .to_string();
        assert!(err.contains("extra"), "{err}");
    }

    #[test]
    fn test_state_file_of_a_failed_or_interrupted_run_is_refused_as_input() {
        for (outcome, said) in [
            (
                RunOutcome::Failed {
                    message: "solver diverged".into(),
                },
                "solver diverged",
            ),
            (
                RunOutcome::Interrupted {
                    at: "increment 3".into(),
                },
                "interrupted",
            ),
        ] {
            let mut d = doc();
            d.provenance.outcome = outcome;
            let p = temp_file("failed.ron", &to_ron(&d).unwrap());
            let err = read_document::<Probe>(&p).unwrap_err().to_string();
            assert!(err.contains("failed.ron") && err.contains(said), "{err}");
            assert!(
                read_record::<Probe>(&p).is_ok(),
                "the record stays readable"
            );
        }
    }

    #[test]
    fn test_state_file_out_of_physical_range_is_refused_by_the_reader() {
        let mut d = doc();
        d.payload.length_m = -1.0;
        let p = temp_file("negative.ron", &to_ron(&d).unwrap());
        let err = read_document::<Probe>(&p).unwrap_err().to_string();
        assert!(
            err.contains("negative.ron") && err.contains("length_m"),
            "{err}"
        );
    }
}
