//! roadgrip-state: the typed state files through which the roadgrip stages talk.
//!
//! Every hand-off is one RON document ([`Document`]) with a `schema` name (`roadgrip.<kind>`),
//! a `version`, a [`Provenance`] record and a typed payload. Readers check schema and version
//! before they parse the payload and report file, line, column and field when a file does not
//! fit ([`StateError`]). Writers write a temporary file and rename it ([`atomic`]), so an
//! interrupted run never leaves a half-written file. All quantities are SI; field names carry
//! the unit where it is not the obvious SI one (`_c` for degrees Celsius, `_deg` for degrees).

pub mod atomic;
pub mod document;
pub mod error;
pub mod footprint;
pub mod heat_source;
pub mod hydro;
pub mod interrupt;
pub mod lock;
pub mod material;
pub mod memory;
pub mod operating;
pub mod progress;
pub mod provenance;
pub mod reference_program;
pub mod rng;
pub mod rolling;
pub mod run;
pub mod scenario;
pub mod summary;
pub mod surface;
pub mod table;
pub mod temperature;
pub mod tire;
pub mod tire_mesh;
pub mod trisurface;
pub mod units;

pub use document::{parse_ron, read_document, read_record, write_document, Document, StateKind};
pub use error::StateError;
pub use provenance::{InputFile, Provenance, RunOutcome};
