//! A chained run stopped by signals leaves a record that says so and no temporary files.

use roadgrip_state::run::RunRecord;
use roadgrip_state::{read_record, RunOutcome};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn files_under(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            files_under(&p, out);
        } else {
            out.push(p);
        }
    }
}

#[test]
fn test_run_stopped_by_two_sigterms_is_recorded_interrupted_with_no_temporary_files() {
    let dir = std::env::temp_dir().join(format!("roadgrip-sigterm-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let child = Command::new(env!("CARGO_BIN_EXE_roadgrip"))
        .args([
            "run",
            "--quiet",
            "--skip",
            "tire-static",
            "--skip",
            "tire-roll",
            "--skip",
            "tire-roll-transient",
            "--skip",
            "dissipate",
            "--skip",
            "hydroplane-tire",
            "--out",
        ])
        .arg(&dir)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let record = dir.join("run.ron");
    let t0 = Instant::now();
    while !record.exists() {
        assert!(
            t0.elapsed() < Duration::from_secs(60),
            "run.ron never appeared"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
    for k in 0..2 {
        let status = Command::new("kill")
            .args(["-TERM", &child.id().to_string()])
            .status()
            .unwrap();
        // The second may find the run already ended by the first (at the end of a short stage).
        assert!(
            k == 1 || status.success(),
            "the run ended before any signal"
        );
        std::thread::sleep(Duration::from_millis(30));
    }
    let out = child.wait_with_output().unwrap();
    assert!(!out.status.success(), "an interrupted run must not exit 0");
    let doc = read_record::<RunRecord>(&record).unwrap();
    assert!(
        matches!(doc.provenance.outcome, RunOutcome::Interrupted { .. }),
        "run.ron says {:?}",
        doc.provenance.outcome
    );
    let mut files = Vec::new();
    files_under(&dir, &mut files);
    let left: Vec<_> = files
        .iter()
        .filter(|p| {
            let n = p.file_name().unwrap().to_string_lossy();
            n.contains(".tmp-") || n == roadgrip_state::lock::LOCK_FILE
        })
        .collect();
    assert!(left.is_empty(), "left behind: {left:?}");
    std::fs::remove_dir_all(&dir).unwrap();
}
