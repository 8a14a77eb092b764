//! A local study killed half way (SIGKILL: no chance to clean up) and rerun with the same
//! command: the cases completed before the kill are kept as they are, the cut-off and missing
//! ones run, and the final table equals that of a study run without interruption.

mod common;
use common::*;
use std::path::Path;
use std::time::{Duration, Instant};

const CASES: usize = 8;

fn study(dir: &Path) -> std::path::PathBuf {
    let text = format!(
        r#"(
    name: "resume",
    base: "{}",
    parameters: [
        Vary(field: "ambient_c", values: Linspace(from: 0.0, to: 40.0, count: 4)),
        Vary(field: "pavement_c", values: List([15.0, 45.0])),
    ],
    stages: ["tire-heat"],
    collect: ["tire-heat.avg_TREAD", "tire-heat.peak_temperature"],
    regressions: [(formula: "avg_TREAD ~ 1 + ambient_c + pavement_c")],
)"#,
        repo().join("data/scenarios/default.ron").display()
    );
    let p = dir.join("resume.ron");
    std::fs::write(&p, text).unwrap();
    p
}

fn records(out: &Path) -> Vec<std::path::PathBuf> {
    std::fs::read_dir(out)
        .map(|d| {
            d.flatten()
                .map(|e| e.path().join("case.ron"))
                .filter(|p| p.exists())
                .collect()
        })
        .unwrap_or_default()
}

#[test]
fn test_a_killed_local_study_resumes_with_only_the_missing_cases() {
    let dir = scratch("resume");
    let study = study(&dir);
    let out = dir.join("killed");
    let mut child = roadgrip()
        .arg("sweep")
        .arg(&study)
        .args(["--local", "--jobs", "1", "--quiet", "--out"])
        .arg(&out)
        .spawn()
        .unwrap();
    let t = Instant::now();
    while records(&out).len() < CASES / 2 {
        assert!(t.elapsed() < Duration::from_secs(300), "no progress");
        assert!(
            child.try_wait().unwrap().is_none(),
            "the study ended before the kill"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let kept = records(&out);
    assert!(
        kept.len() >= CASES / 2 && kept.len() < CASES,
        "killed half way: {} of {CASES} records",
        kept.len()
    );
    let stamps: Vec<_> = kept
        .iter()
        .map(|p| std::fs::metadata(p).unwrap().modified().unwrap())
        .collect();

    let rerun = roadgrip()
        .arg("sweep")
        .arg(&study)
        .args(["--local", "--quiet", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    check(&rerun, "rerun after the kill");
    let s = summary(&out);
    assert_eq!(s["completed"], CASES.to_string());
    assert_eq!(s["cases_resumed"], kept.len().to_string());
    assert_eq!(s["cases_run"], (CASES - kept.len()).to_string());
    for (p, t) in kept.iter().zip(&stamps) {
        assert_eq!(
            std::fs::metadata(p).unwrap().modified().unwrap(),
            *t,
            "{} was rerun",
            p.display()
        );
    }

    let clean = dir.join("clean");
    let r = roadgrip()
        .arg("sweep")
        .arg(&study)
        .args(["--local", "--quiet", "--out"])
        .arg(&clean)
        .output()
        .unwrap();
    check(&r, "uninterrupted study");
    assert_eq!(results_without_times(&out), results_without_times(&clean));
    std::fs::remove_dir_all(dir).unwrap();
}
