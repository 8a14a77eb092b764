//! `roadgrip.run`: the record `roadgrip run` keeps of a chained run: the scenario, each stage
//! with its outcome and wall time, and how the whole run ended. Rewritten after every stage, so
//! an interrupted or failed run still says how far it got.

use crate::operating::Operating;
use crate::{RunOutcome, StateError, StateKind};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StageRecord {
    /// Stage name (`prony-fit`, `tire-mesh`, ...).
    pub stage: String,
    /// Sub-directory of the run directory holding the stage's files.
    pub directory: String,
    pub outcome: RunOutcome,
    pub wall_time_s: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunRecord {
    pub scenario: String,
    pub operating: Operating,
    pub stages: Vec<StageRecord>,
    /// Stages the chain does not have yet; `roadgrip run` names them instead of pretending.
    pub not_built: Vec<String>,
}

impl StateKind for RunRecord {
    const SCHEMA: &'static str = "roadgrip.run";
    const VERSION: u32 = 1;
    fn check(&self, context: &str) -> Result<(), StateError> {
        self.operating.validate(&format!("{context}: operating"))
    }
}
