//! Helpers of the sweep tests: run the roadgrip binary, read the tables it writes.

#![allow(dead_code)]

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

pub fn roadgrip() -> Command {
    Command::new(env!("CARGO_BIN_EXE_roadgrip"))
}

pub fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

pub fn quick_study() -> PathBuf {
    repo().join("data/studies/quick.ron")
}

/// A fresh directory for one test.
pub fn scratch(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("roadgrip-sweep-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

pub fn check(out: &Output, what: &str) {
    assert!(
        out.status.success(),
        "{what}: exit {:?}\nstdout:\n{}\nstderr:\n{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// The rows of a CSV file (header first), split on commas (the tables here quote nothing).
pub fn csv(path: &Path) -> Vec<Vec<String>> {
    std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .lines()
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect()
}

/// results.csv without the columns that legitimately differ between runs (times, hosts),
/// keyed by case id.
pub fn results_without_times(dir: &Path) -> BTreeMap<String, Vec<(String, String)>> {
    let rows = csv(&dir.join("results.csv"));
    let header = rows[0].clone();
    rows[1..]
        .iter()
        .map(|r| {
            let cells = header
                .iter()
                .zip(r)
                .filter(|(h, _)| *h != "wall_time_s" && *h != "host")
                .map(|(h, v)| (h.clone(), v.clone()))
                .collect();
            (r[0].clone(), cells)
        })
        .collect()
}

/// summary.csv as quantity -> value.
pub fn summary(dir: &Path) -> BTreeMap<String, String> {
    csv(&dir.join("summary.csv"))[1..]
        .iter()
        .map(|r| (r[0].clone(), r[1].clone()))
        .collect()
}
