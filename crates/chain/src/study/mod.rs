//! Parameter studies, `roadgrip sweep STUDY.ron`: a base scenario, parameters varied over
//! lists and ranges (cartesian products and zipped lists), the stages to run per case, the
//! quantities to collect and the regressions to fit (DESIGN.md, "Studies").
//!
//! Layout of a study directory:
//! ```text
//! DIR/plan.ron            the expanded, checked study (what Slurm tasks run)
//! DIR/cache/<stage>-<key>/ stage outputs shared by several cases, computed once
//! DIR/case-<id>/          one case: scenario.ron, its own stages, case.ron (how it ended)
//! DIR/results.csv, regressions.csv, summary.csv, report.md, plots/, study.ron
//! ```
//! Rerunning the same command skips the cases whose `case.ron` says completed.

pub mod case;
pub mod collect;
pub mod file;
pub mod local;
pub mod params;
pub mod plan;
pub mod record;
pub mod regression;
pub mod report;
pub mod slurm;

use crate::ChainError;
use file::SlurmResources;
use plan::Plan;
use record::{StudyCase, StudyRecord};
use roadgrip_state::atomic::create_dir;
use roadgrip_state::summary::Summary;
use roadgrip_state::{read_document, write_document, Document, RunOutcome, StateError};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The plan file in a study directory.
pub const PLAN: &str = "plan.ron";

/// Where the cases run.
#[derive(Debug, Clone, PartialEq)]
pub enum Backend {
    /// On this machine, `jobs` cases at a time.
    Local { jobs: usize },
    /// As one Slurm job array.
    Slurm(SlurmResources),
}

/// What `roadgrip sweep` was asked to do.
#[derive(Debug, Clone)]
pub struct SweepOptions {
    pub study: PathBuf,
    pub out: PathBuf,
    pub backend: Backend,
    pub dry_run: bool,
    pub quiet: bool,
}

/// How a sweep ended.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepOutcome {
    pub cases: usize,
    pub completed: usize,
    pub failed: usize,
}

/// Check and plan the study, run its pending cases on the backend, collect the tables.
pub fn sweep(opts: &SweepOptions) -> Result<SweepOutcome, ChainError> {
    let started = Instant::now();
    let plan = Plan::load(&opts.study)?;
    if opts.dry_run {
        print!("{}", dry_run(&plan, &opts.out));
        return Ok(SweepOutcome {
            cases: plan.cases.len(),
            completed: 0,
            failed: 0,
        });
    }
    let dir = &opts.out;
    create_dir(dir)?;
    let lock_path = dir.join(".sweep.lock");
    let lock = std::fs::File::create(&lock_path).map_err(|source| StateError::Io {
        path: lock_path.clone(),
        action: "create",
        source,
    })?;
    if lock.try_lock().is_err() {
        return Err(ChainError::Backend(format!(
            "{}: another roadgrip sweep is running in this directory",
            dir.display()
        )));
    }
    let prov = roadgrip_state::provenance::ProvenanceBuilder::new(
        "roadgrip sweep",
        env!("CARGO_PKG_VERSION"),
    );
    write_document(
        &dir.join(PLAN),
        &Document::new(plan.clone(), prov.finish(RunOutcome::Completed)),
    )?;
    crate::cache::forget_failures(dir)?;
    let setup_s = started.elapsed().as_secs_f64();
    let before: Vec<bool> = plan
        .cases
        .iter()
        .map(|c| case::read_record(dir, c).is_some_and(|r| r.completed()))
        .collect();
    let (backend, precomputed) = match &opts.backend {
        Backend::Local { jobs } => ("local", local::run(&plan, dir, *jobs, opts.quiet)?),
        Backend::Slurm(res) => {
            slurm::run(&plan, dir, &plan.slurm.overridden_by(res), opts.quiet)?;
            ("slurm", 0)
        }
    };
    let collect_started = Instant::now();
    let records: Vec<_> = plan
        .cases
        .iter()
        .map(|c| case::read_record(dir, c))
        .collect();
    let fits = collect::fits_and_tables(&plan, &records, dir)?;
    let plots =
        report::plots(dir, &plan, &records).map_err(|e| ChainError::Backend(e.to_string()))?;
    let completed = records.iter().flatten().filter(|r| r.completed()).count();
    let failed = plan.cases.len() - completed;
    let ran: Vec<&record::CaseRecord> = records
        .iter()
        .zip(&before)
        .filter(|(_, done)| !**done)
        .filter_map(|(r, _)| r.as_ref())
        .collect();
    let in_cases: usize = ran
        .iter()
        .flat_map(|r| &r.stages)
        .filter(|s| s.directory.starts_with(crate::cache::CACHE_DIR) && !s.reused)
        .count();
    let uses: usize = ran
        .iter()
        .flat_map(|r| &r.stages)
        .filter(|s| s.directory.starts_with(crate::cache::CACHE_DIR))
        .count();
    let case_overhead: f64 = ran.iter().map(|r| r.wall_time_s - r.stage_time_s).sum();
    let collect_s = collect_started.elapsed().as_secs_f64();
    let wall = started.elapsed().as_secs_f64();
    let mut summary = Summary::new();
    summary
        .num("cases", plan.cases.len() as f64, "-")
        .num("completed", completed as f64, "-")
        .num("failed", failed as f64, "-")
        .num("wall_time", wall, "s")
        .num("cases_run", ran.len() as f64, "-")
        .num(
            "cases_resumed",
            before.iter().filter(|b| **b).count() as f64,
            "-",
        )
        .num("upstream_entries", plan.shared_work().len() as f64, "-")
        .num("upstream_computed", (precomputed + in_cases) as f64, "-")
        .num("upstream_reused", (uses - in_cases) as f64, "-");
    if !ran.is_empty() {
        let n = ran.len() as f64;
        summary
            .num(
                "overhead_per_case",
                1e3 * (case_overhead + setup_s + collect_s) / n,
                "ms",
            )
            .num("overhead_in_cases", 1e3 * case_overhead / n, "ms")
            .num("study_setup_time", setup_s, "s")
            .num("study_collect_time", collect_s, "s");
    }
    summary.write(&dir.join("summary.csv"))?;
    let text = report::report(&plan, &records, &fits, &plots, &summary.to_csv());
    collect::write(&dir.join("report.md"), &text)?;
    let study_record = StudyRecord {
        name: plan.name.clone(),
        backend: backend.into(),
        cases: plan
            .cases
            .iter()
            .zip(&records)
            .map(|(c, r)| StudyCase {
                id: c.id.clone(),
                directory: c.dir_name(),
                outcome: r.as_ref().map(|r| r.outcome.clone()),
            })
            .collect(),
        completed,
        failed,
    };
    let outcome = if failed == 0 {
        RunOutcome::Completed
    } else {
        RunOutcome::Failed {
            message: format!("{failed} of {} cases did not complete", plan.cases.len()),
        }
    };
    write_document(
        &dir.join("study.ron"),
        &Document::new(study_record, prov.finish(outcome)),
    )?;
    if !opts.quiet {
        println!(
            "roadgrip sweep: study \"{}\" in {} ({backend})",
            plan.name,
            dir.display()
        );
        print!("{}", summary.to_screen());
        println!("report: {}", dir.join("report.md").display());
    }
    Ok(SweepOutcome {
        cases: plan.cases.len(),
        completed,
        failed,
    })
}

/// `roadgrip sweep-case DIR INDEX`: one case of the plan in DIR (a Slurm array task).
pub fn run_task(dir: &Path, index: usize) -> Result<record::CaseRecord, ChainError> {
    let plan = read_document::<Plan>(&dir.join(PLAN))?.payload;
    let case = plan.cases.get(index).ok_or_else(|| {
        ChainError::Backend(format!(
            "{}: the plan has {} cases, no index {index}",
            dir.join(PLAN).display(),
            plan.cases.len()
        ))
    })?;
    Ok(case::run_case(dir, &plan, case))
}

/// The cases and the upstream work of a study, without running anything.
pub fn dry_run(plan: &Plan, dir: &Path) -> String {
    let mut s = format!(
        "study \"{}\": {} cases into {}\n",
        plan.name,
        plan.cases.len(),
        dir.display()
    );
    s.push_str(&format!("{:<16} {}\n", "case", plan.parameters.join("  ")));
    for c in &plan.cases {
        let done = case::read_record(dir, c).is_some_and(|r| r.completed());
        let values: Vec<String> = c.parameters.iter().map(|(_, l)| l.to_string()).collect();
        s.push_str(&format!(
            "{:<16} {}{}\n",
            c.dir_name(),
            values.join("  "),
            if done { "  (completed, skipped)" } else { "" }
        ));
    }
    s.push_str("upstream work (computed once, shared):\n");
    for (stage, key, n) in plan.shared_work() {
        let cached = crate::cache::completed(dir, &stage, &key);
        s.push_str(&format!(
            "  {stage:<14} {}  used by {n} cases{}\n",
            crate::cache::entry_dir(&stage, &key).display(),
            if cached { " (cached)" } else { "" }
        ));
    }
    let own: Vec<String> = plan
        .cases
        .first()
        .map(|c| {
            c.stages
                .iter()
                .filter(|s| !s.shared)
                .map(|s| s.stage.clone())
                .collect()
        })
        .unwrap_or_default();
    s.push_str(&format!("per case: {}\n", own.join(", ")));
    s
}
