//! The quick study as one Slurm job array on the single-node cluster of
//! `scripts/slurm/start-single-node.sh`, compared with the local backend's table.
//! Ignored by default (it needs a running Slurm); `.ci/run` starts Slurm and runs it with
//! ROADGRIP_REQUIRE_SLURM=1, where a missing cluster is a failure, not a skip.

mod common;
use common::*;
use std::process::Command;

/// Why Slurm cannot take a job here, if it cannot.
fn slurm_missing() -> Option<String> {
    let ping = Command::new("scontrol").arg("ping").output();
    match ping {
        Err(e) => Some(format!("scontrol cannot run ({e}): Slurm is not installed")),
        Ok(o) if !String::from_utf8_lossy(&o.stdout).contains("is UP") => Some(format!(
            "the Slurm controller does not answer ({}); start it with scripts/slurm/start-single-node.sh",
            String::from_utf8_lossy(&o.stdout).trim()
        )),
        Ok(_) => None,
    }
}

#[test]
#[ignore = "needs a running Slurm (scripts/slurm/start-single-node.sh); .ci/run starts it and runs this test with ROADGRIP_REQUIRE_SLURM=1"]
fn test_quick_study_as_a_slurm_job_array_gives_the_local_results_table() {
    if let Some(why) = slurm_missing() {
        if std::env::var("ROADGRIP_REQUIRE_SLURM").as_deref() == Ok("1") {
            panic!("ROADGRIP_REQUIRE_SLURM=1 but {why}");
        }
        eprintln!(
            "SKIPPED test_quick_study_as_a_slurm_job_array_gives_the_local_results_table: {why}"
        );
        return;
    }
    let dir = scratch("slurm");
    let on_slurm = dir.join("slurm");
    let r = roadgrip()
        .arg("sweep")
        .arg(quick_study())
        .args(["--slurm", "--time", "00:05:00", "--quiet", "--out"])
        .arg(&on_slurm)
        .output()
        .unwrap();
    check(&r, "roadgrip sweep quick.ron --slurm");
    let script = std::fs::read_to_string(on_slurm.join("slurm/array.sbatch")).unwrap();
    assert!(script.contains("#SBATCH --array=0-7"), "{script}");
    assert!(script.contains("#SBATCH --time=00:05:00") && script.contains("--cpus-per-task=1"));
    let s = summary(&on_slurm);
    assert_eq!((s["completed"].as_str(), s["failed"].as_str()), ("8", "0"));
    assert_eq!(
        s["upstream_computed"], "2",
        "shared work once across the array: {s:?}"
    );

    let local = dir.join("local");
    let r = roadgrip()
        .arg("sweep")
        .arg(quick_study())
        .args(["--local", "--quiet", "--out"])
        .arg(&local)
        .output()
        .unwrap();
    check(&r, "roadgrip sweep quick.ron --local");
    assert_eq!(
        results_without_times(&on_slurm),
        results_without_times(&local)
    );
    std::fs::remove_dir_all(dir).unwrap();
}
