//! One case of a study: its scenario written into `case-<id>/scenario.ron`, its shared stages
//! taken from (or computed into) the cache, its own stages run in the case directory, the
//! collected quantities read from the stages' `summary.csv`, and `case.ron` written last.
//! Any error ends the case, not the study: it is recorded with its message.

use super::plan::{Case, Plan};
use super::record::{host, CaseRecord, CaseStage, Collected};
use crate::cache::{self, Use};
use crate::layout::{self, Upstream};
use crate::stages;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::{read_document, write_document, Document, RunOutcome};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The record file of a case.
pub const CASE_RECORD: &str = "case.ron";
/// The scenario file of a case.
pub const CASE_SCENARIO: &str = "scenario.ron";

pub fn record_path(study_dir: &Path, case: &Case) -> PathBuf {
    study_dir.join(case.dir_name()).join(CASE_RECORD)
}

/// The case's record, if it has one.
pub fn read_record(study_dir: &Path, case: &Case) -> Option<CaseRecord> {
    read_document::<CaseRecord>(&record_path(study_dir, case))
        .ok()
        .map(|d| d.payload)
        .filter(|r| r.id == case.id)
}

/// Run one case and write its record.
pub fn run_case(study_dir: &Path, plan: &Plan, case: &Case) -> CaseRecord {
    let started = Instant::now();
    let prov = ProvenanceBuilder::new("roadgrip sweep", env!("CARGO_PKG_VERSION"));
    let mut record = CaseRecord {
        id: case.id.clone(),
        parameters: case.parameters.clone(),
        outcome: RunOutcome::Completed,
        stages: Vec::new(),
        collected: Vec::new(),
        wall_time_s: 0.0,
        stage_time_s: 0.0,
        host: host(),
    };
    if let Err(message) = run_stages(study_dir, plan, case, &mut record) {
        record.outcome = if roadgrip_state::interrupt::interrupted() {
            RunOutcome::Interrupted { at: message }
        } else {
            RunOutcome::Failed { message }
        };
    }
    record.wall_time_s = started.elapsed().as_secs_f64();
    let path = record_path(study_dir, case);
    if let Err(e) = write_document(
        &path,
        &Document::new(record.clone(), prov.finish(record.outcome.clone())),
    ) {
        record.outcome = RunOutcome::Failed {
            message: format!("cannot write the case record: {e}"),
        };
    }
    record
}

fn run_stages(
    study_dir: &Path,
    plan: &Plan,
    case: &Case,
    record: &mut CaseRecord,
) -> Result<(), String> {
    let case_dir = study_dir.join(case.dir_name());
    let scenario_text = ron::ser::to_string_pretty(&case.scenario, Default::default())
        .map_err(|e| e.to_string())?;
    roadgrip_state::atomic::write_atomic(&case_dir.join(CASE_SCENARIO), scenario_text.as_bytes())
        .map_err(|e| e.to_string())?;
    let mut upstream = Upstream::default();
    for planned in &case.stages {
        let stage = stages::stage(&planned.stage)
            .ok_or_else(|| format!("the plan names an unknown stage {}", planned.stage))?;
        let (dir, used) = if planned.shared {
            cache::ensure(study_dir, stage, &planned.key, &case.scenario, &upstream)
                .map_err(|e| format!("stage {}: {e}", stage.name))?
        } else {
            let dir = layout::stage_dir(&case_dir, stage.name);
            let t = Instant::now();
            (stage.run)(&stages::StageCall {
                scenario: &case.scenario,
                dir: dir.clone(),
                upstream: &upstream,
                plots: plan.case_plots,
            })
            .map_err(|e| format!("stage {}: {e}", stage.name))?;
            (dir, Use::Computed(t.elapsed().as_secs_f64()))
        };
        if roadgrip_state::interrupt::interrupted() {
            return Err(stage.name.to_string());
        }
        let wall = match used {
            Use::Computed(t) => t,
            Use::Reused => 0.0,
        };
        record.stage_time_s += wall;
        record.stages.push(CaseStage {
            stage: stage.name.into(),
            directory: dir
                .strip_prefix(study_dir)
                .unwrap_or(&dir)
                .display()
                .to_string(),
            reused: used == Use::Reused,
            wall_time_s: wall,
        });
        upstream.insert(stage.name, dir);
    }
    for c in &plan.collect {
        let dir = upstream
            .dir(&c.stage)
            .ok_or_else(|| format!("stage {} did not run", c.stage))?;
        let summary =
            crate::summary_file::read(&dir.join(layout::SUMMARY)).map_err(|e| e.to_string())?;
        let row = summary
            .rows
            .iter()
            .find(|r| r.quantity == c.quantity)
            .ok_or_else(|| {
                format!(
                    "{}: no row {} (the stage wrote: {})",
                    dir.join(layout::SUMMARY).display(),
                    c.quantity,
                    summary
                        .rows
                        .iter()
                        .map(|r| r.quantity.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            })?;
        record.collected.push(Collected {
            quantity: row.quantity.clone(),
            value: row.value.clone(),
            unit: row.unit.clone(),
        });
    }
    Ok(())
}
