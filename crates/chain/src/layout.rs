//! The run layout: which stage writes which file where. A run directory holds one
//! sub-directory per stage, named after the stage; a study keeps the stages its cases share in
//! `cache/<stage>-<key>/` and each case's own stages in `case-<id>/<stage>/`. Stages never
//! guess where another stage wrote: the chain hands each stage the directories of its inputs.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The material state of prony-fit, in its stage directory.
pub const MATERIAL: &str = "material.ron";
/// The tire mesh state of tire-mesh, in its stage directory.
pub const TIRE_MESH: &str = "tire_mesh.ron";
/// The static footprint state of tire-static, in its stage directory.
pub const FOOTPRINT: &str = "footprint.ron";
/// The steady-rolling state of tire-roll, in its stage directory.
/// The pavement stage's surface.
pub const SURFACE: &str = "surface.ron";
pub const ROLLING: &str = "rolling.ron";
/// The heat sources of dissipate, in its stage directory.
pub const HEAT_SOURCE: &str = "heat_source.ron";
/// The headline results every stage writes, rows `quantity,value,unit`.
pub const SUMMARY: &str = "summary.csv";
/// The record of a chained run (`roadgrip run`).
pub const RUN_RECORD: &str = "run.ron";
/// The operating condition of a run, written before the first stage.
pub const OPERATING: &str = "operating.ron";

/// The directory of `stage` inside a run directory.
pub fn stage_dir(run_dir: &Path, stage: &str) -> PathBuf {
    run_dir.join(stage)
}

/// Where the stages a stage reads from have written their files.
#[derive(Debug, Clone, Default)]
pub struct Upstream {
    dirs: BTreeMap<&'static str, PathBuf>,
}

impl Upstream {
    /// Upstream directories of a plain run: every stage in its own sub-directory.
    pub fn in_run_dir(run_dir: &Path, stages: &[&'static str]) -> Self {
        Self {
            dirs: stages.iter().map(|s| (*s, stage_dir(run_dir, s))).collect(),
        }
    }

    pub fn insert(&mut self, stage: &'static str, dir: PathBuf) {
        self.dirs.insert(stage, dir);
    }

    /// The directory of an upstream stage, if that stage ran for this one.
    pub fn dir(&self, stage: &str) -> Option<&Path> {
        self.dirs.get(stage).map(PathBuf::as_path)
    }

    /// A file of an upstream stage when that stage ran and wrote it.
    pub fn file(&self, stage: &str, name: &str) -> Option<PathBuf> {
        self.dir(stage).map(|d| d.join(name)).filter(|p| p.exists())
    }
}
