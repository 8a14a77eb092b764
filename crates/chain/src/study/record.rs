//! The records a study keeps: `case-<id>/case.ron` says how a case ended (its error when it
//! failed), which stage outputs it used and what it collected; `study.ron` lists the cases.
//! A case is rerun unless its record says `Completed`.

use super::file::Level;
use roadgrip_state::{RunOutcome, StateKind};
use serde::{Deserialize, Serialize};

/// One stage as a case used it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseStage {
    pub stage: String,
    /// The stage's directory, relative to the study directory.
    pub directory: String,
    /// Found completed in the study's cache (computed by another case or an earlier run).
    pub reused: bool,
    /// Time this case spent running the stage (0 when reused), s.
    pub wall_time_s: f64,
}

/// One collected quantity.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Collected {
    pub quantity: String,
    pub value: String,
    pub unit: String,
}

/// `roadgrip.study-case`: how one case of a study ended.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseRecord {
    pub id: String,
    pub parameters: Vec<(String, Level)>,
    pub outcome: RunOutcome,
    pub stages: Vec<CaseStage>,
    pub collected: Vec<Collected>,
    /// Wall time of the whole case, s.
    pub wall_time_s: f64,
    /// Of which inside the stages' own work, s; the rest is the study's overhead.
    pub stage_time_s: f64,
    pub host: String,
}

impl StateKind for CaseRecord {
    const SCHEMA: &'static str = "roadgrip.study-case";
    const VERSION: u32 = 1;
}

impl CaseRecord {
    pub fn completed(&self) -> bool {
        self.outcome == RunOutcome::Completed
    }

    pub fn value(&self, quantity: &str) -> Option<&Collected> {
        self.collected.iter().find(|c| c.quantity == quantity)
    }
}

/// One case in the study record.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StudyCase {
    pub id: String,
    pub directory: String,
    /// `None`: the case has not run (or was cut off before writing its record).
    pub outcome: Option<RunOutcome>,
}

/// `roadgrip.study`: the cases of a study and how each ended.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StudyRecord {
    pub name: String,
    pub backend: String,
    pub cases: Vec<StudyCase>,
    pub completed: usize,
    pub failed: usize,
}

impl StateKind for StudyRecord {
    const SCHEMA: &'static str = "roadgrip.study";
    const VERSION: u32 = 1;
}

/// The name of this machine, for the records.
pub fn host() -> String {
    std::fs::read_to_string("/proc/sys/kernel/hostname")
        .map(|s| s.trim().to_string())
        .or_else(|_| std::env::var("HOSTNAME"))
        .unwrap_or_else(|_| "unknown".into())
}
