//! The local backend: the shared upstream work first (the entries of one stage in parallel,
//! stage after stage), then the pending cases, `jobs` at a time, with a progress bar and an
//! estimate of the time left.

use super::case::{read_record, run_case};
use super::plan::{Case, Plan};
use super::record::CaseRecord;
use crate::cache;
use crate::layout::Upstream;
use crate::stages;
use crate::ChainError;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use std::path::Path;

/// Run the cases of `plan` whose record does not say completed; returns how many upstream
/// entries were computed.
pub fn run(plan: &Plan, dir: &Path, jobs: usize, quiet: bool) -> Result<usize, ChainError> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| ChainError::Backend(format!("cannot start {jobs} workers: {e}")))?;
    let pending: Vec<_> = plan
        .cases
        .iter()
        .filter(|c| !read_record(dir, c).is_some_and(|r| r.completed()))
        .collect();
    let computed = pool.install(|| upstream(dir, &pending));
    let bar = if quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(pending.len() as u64)
    };
    bar.set_style(
        ProgressStyle::with_template(
            "{prefix} [{bar:30}] {pos}/{len} cases, {elapsed} elapsed, ETA {eta} {msg}",
        )
        .expect("valid progress template")
        .progress_chars("=> "),
    );
    bar.set_prefix(format!("roadgrip sweep {}", plan.name));
    let failed = std::sync::atomic::AtomicUsize::new(0);
    pool.install(|| {
        pending.par_iter().for_each(|case| {
            if roadgrip_state::interrupt::interrupted() {
                return;
            }
            let rec: CaseRecord = run_case(dir, plan, case);
            if !rec.completed() {
                let n = failed.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                bar.set_message(format!("({n} failed)"));
            }
            bar.inc(1);
        })
    });
    bar.finish_and_clear();
    Ok(computed)
}

/// Compute the shared entries the pending cases need, stage by stage (a shared stage reads
/// only shared stages: its key holds theirs); a failed entry is recorded and fails the cases
/// that need it.
fn upstream(dir: &Path, pending: &[&Case]) -> usize {
    let n_stages = pending.first().map_or(0, |c| c.stages.len());
    let mut computed = 0;
    for i in 0..n_stages {
        let mut todo: Vec<&Case> = Vec::new();
        for case in pending {
            let s = &case.stages[i];
            if s.shared
                && !cache::completed(dir, &s.stage, &s.key)
                && !todo.iter().any(|c| c.stages[i].key == s.key)
            {
                todo.push(case);
            }
        }
        computed += todo
            .par_iter()
            .filter(|case| {
                let mut up = Upstream::default();
                for s in case.stages[..i].iter().filter(|s| s.shared) {
                    let stage = stages::stage(&s.stage).expect("a planned stage exists");
                    up.insert(stage.name, dir.join(cache::entry_dir(&s.stage, &s.key)));
                }
                let s = &case.stages[i];
                let stage = stages::stage(&s.stage).expect("a planned stage exists");
                matches!(
                    cache::ensure(dir, stage, &s.key, &case.scenario, &up),
                    Ok((_, cache::Use::Computed(_)))
                )
            })
            .count();
    }
    computed
}
