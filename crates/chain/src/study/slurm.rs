//! The Slurm backend: one job array, one task per pending case. The submitter writes the plan
//! (`plan.ron`) and a batch script (`slurm/array.sbatch`), submits it with `sbatch`, follows
//! it with `squeue` while counting the case records that appear, and returns when the array
//! has left the queue. Each task runs `roadgrip sweep-case DIR INDEX`, which runs case INDEX
//! of the plan exactly as the local backend would (shared upstream work through the cache's
//! locks, so the first task that needs an entry computes it and the others wait for it).

use super::case::read_record;
use super::file::SlurmResources;
use super::plan::Plan;
use crate::ChainError;
use indicatif::{ProgressBar, ProgressStyle};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

/// The batch script of the array; `indices` are the plan's case indices to run.
pub fn batch_script(
    plan: &Plan,
    dir: &Path,
    exe: &Path,
    indices: &[usize],
    res: &SlurmResources,
) -> String {
    let mut s = String::from("#!/bin/bash\n");
    s.push_str(&format!("#SBATCH --job-name=roadgrip-{}\n", plan.name));
    s.push_str(&format!("#SBATCH --array={}\n", ranges(indices)));
    s.push_str(&format!(
        "#SBATCH --output={}/slurm/task-%a.out\n",
        dir.display()
    ));
    if let Some(p) = &res.partition {
        s.push_str(&format!("#SBATCH --partition={p}\n"));
    }
    if let Some(t) = &res.time {
        s.push_str(&format!("#SBATCH --time={t}\n"));
    }
    if let Some(c) = res.cpus_per_task {
        s.push_str(&format!("#SBATCH --cpus-per-task={c}\n"));
    }
    if let Some(m) = &res.mem {
        s.push_str(&format!("#SBATCH --mem={m}\n"));
    }
    s.push_str(&format!(
        "# One task per case of {}; the case is line INDEX of plan.ron's cases.\n",
        plan.study_file.display()
    ));
    s.push_str(&format!(
        "exec {} sweep-case {} \"$SLURM_ARRAY_TASK_ID\"\n",
        shell_word(&exe.display().to_string()),
        shell_word(&dir.display().to_string())
    ));
    s
}

/// `0-3,5,7-9`: the indices as Slurm array ranges.
fn ranges(indices: &[usize]) -> String {
    let mut parts = Vec::new();
    let mut i = 0;
    while i < indices.len() {
        let mut j = i;
        while j + 1 < indices.len() && indices[j + 1] == indices[j] + 1 {
            j += 1;
        }
        parts.push(if i == j {
            indices[i].to_string()
        } else {
            format!("{}-{}", indices[i], indices[j])
        });
        i = j + 1;
    }
    parts.join(",")
}

fn shell_word(s: &str) -> String {
    format!("'{}'", s.replace('\'', "'\\''"))
}

/// Submit the pending cases as one array and follow it until it has left the queue.
pub fn run(plan: &Plan, dir: &Path, res: &SlurmResources, quiet: bool) -> Result<(), ChainError> {
    let indices: Vec<usize> = plan
        .cases
        .iter()
        .enumerate()
        .filter(|(_, c)| !read_record(dir, c).is_some_and(|r| r.completed()))
        .map(|(i, _)| i)
        .collect();
    if indices.is_empty() {
        return Ok(());
    }
    let exe = std::env::current_exe()
        .map_err(|e| ChainError::Backend(format!("cannot find the roadgrip executable: {e}")))?;
    let dir = std::path::absolute(dir)
        .map_err(|e| ChainError::Backend(format!("{}: {e}", dir.display())))?;
    let script_path: PathBuf = dir.join("slurm").join("array.sbatch");
    let script = batch_script(plan, &dir, &exe, &indices, res);
    roadgrip_state::atomic::write_atomic(&script_path, script.as_bytes())?;
    // Records of earlier attempts would count as finished before the new tasks ran.
    for &i in &indices {
        let _ = std::fs::remove_file(super::case::record_path(&dir, &plan.cases[i]));
    }
    let out = Command::new("sbatch")
        .arg("--parsable")
        .arg(&script_path)
        .output()
        .map_err(|e| {
            ChainError::Backend(format!("cannot run sbatch: {e} (is Slurm installed?)"))
        })?;
    if !out.status.success() {
        return Err(ChainError::Backend(format!(
            "sbatch {} failed: {}",
            script_path.display(),
            String::from_utf8_lossy(&out.stderr).trim()
        )));
    }
    let job = String::from_utf8_lossy(&out.stdout)
        .trim()
        .split(';')
        .next()
        .unwrap_or_default()
        .to_string();
    if !quiet {
        eprintln!(
            "roadgrip sweep: submitted job array {job} ({} tasks, {})",
            indices.len(),
            script_path.display()
        );
    }
    let bar = if quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(indices.len() as u64)
    };
    bar.set_style(
        ProgressStyle::with_template(
            "{prefix} [{bar:30}] {pos}/{len} cases, {elapsed} elapsed, ETA {eta} {msg}",
        )
        .expect("valid progress template")
        .progress_chars("=> "),
    );
    bar.set_prefix(format!("slurm job {job}"));
    loop {
        let done = indices
            .iter()
            .filter(|&&i| read_record(&dir, &plan.cases[i]).is_some())
            .count();
        bar.set_position(done as u64);
        let queue = Command::new("squeue")
            .args(["-h", "-j", &job, "-o", "%T"])
            .output()
            .map_err(|e| ChainError::Backend(format!("cannot run squeue: {e}")))?;
        let states = String::from_utf8_lossy(&queue.stdout).to_string();
        // squeue forgets a finished job after MinJobAge; an unknown job id is a finished one.
        if states.trim().is_empty() {
            break;
        }
        bar.set_message(summarise_states(&states));
        if roadgrip_state::interrupt::interrupted() {
            let _ = Command::new("scancel").arg(&job).status();
            return Err(ChainError::Backend(format!(
                "interrupted: job {job} cancelled; rerun the same command to resume"
            )));
        }
        std::thread::sleep(Duration::from_millis(500));
    }
    bar.finish_and_clear();
    Ok(())
}

/// `3 RUNNING, 2 PENDING` from squeue's state column.
fn summarise_states(states: &str) -> String {
    let mut counts: Vec<(String, usize)> = Vec::new();
    for s in states.lines().map(str::trim).filter(|s| !s.is_empty()) {
        match counts.iter_mut().find(|(k, _)| k == s) {
            Some((_, n)) => *n += 1,
            None => counts.push((s.to_string(), 1)),
        }
    }
    counts
        .iter()
        .map(|(k, n)| format!("{n} {k}"))
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    #[test]
    fn array_indices_become_slurm_ranges() {
        assert_eq!(super::ranges(&[0, 1, 2, 3, 5, 7, 8, 9]), "0-3,5,7-9");
        assert_eq!(super::ranges(&[4]), "4");
    }
}
