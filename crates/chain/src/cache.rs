//! The study's content-addressed cache of stage outputs: `cache/<stage>-<key>/` holds the files
//! of a stage run whose inputs hash to `key`, and `cache/<stage>-<key>.ron` records how that
//! run ended; it is written after the stage finished, so a run cut off half way leaves no
//! record and is redone. A lock file per entry makes concurrent cases (threads, or Slurm
//! tasks on one file system) compute an entry once while the others wait for it.

use crate::layout::Upstream;
use crate::stages::{Stage, StageCall};
use roadgrip_state::atomic::create_dir;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::scenario::Scenario;
use roadgrip_state::{read_document, write_document, Document, RunOutcome, StateError, StateKind};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The cache directory of a study.
pub const CACHE_DIR: &str = "cache";

/// `roadgrip.cache-entry`: how the stage run of one cache entry ended.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CacheEntry {
    pub stage: String,
    /// SHA-256 of the stage's inputs (see `study::plan`).
    pub key: String,
    pub outcome: RunOutcome,
    pub wall_time_s: f64,
    pub host: String,
}

impl StateKind for CacheEntry {
    const SCHEMA: &'static str = "roadgrip.cache-entry";
    const VERSION: u32 = 1;
    /// A record of keys, paths and outcomes: nothing physical to range-check.
    fn check(&self, _context: &str) -> Result<(), roadgrip_state::StateError> {
        Ok(())
    }
}

/// How a case came by a cached stage output.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Use {
    /// Computed now, in this many seconds.
    Computed(f64),
    /// Found completed.
    Reused,
}

/// The directory of the entry `key` of `stage` (16 hex digits name it), relative to the
/// study directory.
pub fn entry_dir(stage: &str, key: &str) -> PathBuf {
    Path::new(CACHE_DIR).join(format!("{stage}-{}", &key[..16]))
}

fn record_path(study_dir: &Path, stage: &str, key: &str) -> PathBuf {
    study_dir.join(entry_dir(stage, key)).with_extension("ron")
}

/// Is the entry there and completed?
pub fn completed(study_dir: &Path, stage: &str, key: &str) -> bool {
    read_document::<CacheEntry>(&record_path(study_dir, stage, key))
        .is_ok_and(|d| d.payload.outcome == RunOutcome::Completed && d.payload.key == key)
}

/// The entry's directory, computing the stage into it unless a completed run is there. A
/// failed entry stays failed for the rest of this sweep (every case that needs it fails with
/// its message); the next sweep command retries it ([`forget_failures`]).
pub fn ensure(
    study_dir: &Path,
    stage: &Stage,
    key: &str,
    scenario: &Scenario,
    upstream: &Upstream,
) -> Result<(PathBuf, Use), String> {
    let dir = study_dir.join(entry_dir(stage.name, key));
    let record = record_path(study_dir, stage.name, key);
    if completed(study_dir, stage.name, key) {
        return Ok((dir, Use::Reused));
    }
    let lock_path = dir.with_extension("lock");
    create_dir(&study_dir.join(CACHE_DIR)).map_err(|e| e.to_string())?;
    let lock = std::fs::File::create(&lock_path)
        .map_err(|e| format!("{}: cannot create: {e}", lock_path.display()))?;
    lock.lock()
        .map_err(|e| format!("{}: cannot lock: {e}", lock_path.display()))?;
    // Another case may have finished the entry while this one waited for the lock.
    if let Ok(d) = read_document::<CacheEntry>(&record) {
        return match d.payload.outcome {
            RunOutcome::Completed => Ok((dir, Use::Reused)),
            RunOutcome::Failed { message } => Err(format!(
                "{message} (shared output {}, failed earlier in this sweep)",
                entry_dir(stage.name, key).display()
            )),
            RunOutcome::Interrupted { at } => Err(format!("interrupted at {at}")),
        };
    }
    if dir.exists() {
        std::fs::remove_dir_all(&dir)
            .map_err(|e| format!("{}: cannot clear a cut-off run: {e}", dir.display()))?;
    }
    let prov = ProvenanceBuilder::new("roadgrip sweep: cache", env!("CARGO_PKG_VERSION"));
    let started = Instant::now();
    let result = (stage.run)(&StageCall {
        scenario,
        dir: dir.clone(),
        upstream,
        plots: false,
    });
    let wall = started.elapsed().as_secs_f64();
    if roadgrip_state::interrupt::interrupted() {
        return Err(format!("interrupted during {}", stage.name));
    }
    let outcome = match &result {
        Ok(_) => RunOutcome::Completed,
        Err(message) => RunOutcome::Failed {
            message: message.clone(),
        },
    };
    let entry = CacheEntry {
        stage: stage.name.into(),
        key: key.into(),
        outcome: outcome.clone(),
        wall_time_s: wall,
        host: crate::study::record::host(),
    };
    write_document(&record, &Document::new(entry, prov.finish(outcome)))
        .map_err(|e| e.to_string())?;
    result.map(|_| (dir, Use::Computed(wall)))
}

/// Drop the records of failed entries, so this sweep retries them.
pub fn forget_failures(study_dir: &Path) -> Result<usize, StateError> {
    let dir = study_dir.join(CACHE_DIR);
    let Ok(entries) = std::fs::read_dir(&dir) else {
        return Ok(0);
    };
    let mut n = 0;
    for e in entries.flatten() {
        let p = e.path();
        if p.extension().is_some_and(|x| x == "ron") {
            if let Ok(d) = read_document::<CacheEntry>(&p) {
                if d.payload.outcome != RunOutcome::Completed {
                    std::fs::remove_file(&p).map_err(|source| StateError::Io {
                        path: p.clone(),
                        action: "remove",
                        source,
                    })?;
                    n += 1;
                }
            }
        }
    }
    Ok(n)
}
