//! `roadgrip run`: the scenario through every stage that exists, each into its own
//! sub-directory of the run directory, with a progress display and a `run.ron` record that is
//! rewritten after every stage (so a failed or interrupted run says how far it got).

use crate::layout::{self, Upstream};
use crate::stages::{Stage, StageCall, NOT_BUILT, STAGES};
use crate::ChainError;
use indicatif::{ProgressBar, ProgressStyle};
use roadgrip_state::operating::Operating;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::run::{RunRecord, StageRecord};
use roadgrip_state::scenario::Scenario;
use roadgrip_state::summary::Summary;
use roadgrip_state::{write_document, Document, InputFile, RunOutcome, StateError};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The embedded default scenario (`data/scenarios/default.ron`).
pub const DEFAULT_SCENARIO: &str = include_str!("../../../data/scenarios/default.ron");
const DEFAULT_NAME: &str = "data/scenarios/default.ron (embedded)";

/// Read a scenario file, or the embedded default when none is given.
pub fn load_scenario(path: Option<&Path>) -> Result<(Scenario, InputFile), StateError> {
    match path {
        Some(p) => {
            let text = std::fs::read_to_string(p).map_err(|source| StateError::Io {
                path: p.to_path_buf(),
                action: "read",
                source,
            })?;
            let scenario = Scenario::parse(p, &text)?;
            scenario.check_references(
                &p.display().to_string(),
                roadgrip_tiremesh::presets::known,
                roadgrip_pavement::mix::MixSpec::known,
            )?;
            Ok((
                scenario,
                InputFile::from_bytes(&p.display().to_string(), text.as_bytes()),
            ))
        }
        None => Ok((
            Scenario::parse(Path::new(DEFAULT_NAME), DEFAULT_SCENARIO)?,
            InputFile::from_bytes(DEFAULT_NAME, DEFAULT_SCENARIO.as_bytes()),
        )),
    }
}

/// Stages that read another stage's output and cannot run without it: (stage, what it needs).
const NEEDS: &[(&str, &str, &str)] = &[
    ("tire-heat", "tire-mesh", "tire-mesh/tire_mesh.ron"),
    ("tire-roll", "tire-static", "tire-static/footprint.ron"),
    ("tire-roll", "prony-fit", "prony-fit/material.ron"),
    ("tire-roll-transient", "tire-roll", "tire-roll/rolling.ron"),
    (
        "tire-roll-transient",
        "pave-surface",
        "pave-surface/surface.ron",
    ),
    ("dissipate", "tire-roll", "tire-roll/rolling.ron"),
    (
        "hydroplane-tire",
        "tire-static",
        "tire-static/footprint.ron",
    ),
    ("hydroplane-tire", "prony-fit", "prony-fit/material.ron"),
    ("dissipate", "tire-mesh", "tire-mesh/tire_mesh.ron"),
];

/// Refuse a `--skip` that leaves a later stage without its input, before any work starts.
fn check_skips(skip: &[String]) -> Result<(), ChainError> {
    for &(stage, needs, file) in NEEDS {
        if skip.iter().any(|s| s == needs) && !skip.iter().any(|s| s == stage) {
            return Err(ChainError::Stage {
                stage: needs.into(),
                message: format!(
                    "--skip {needs} leaves stage {stage} without its input {file}; skip {stage} too (--skip {stage})"
                ),
            });
        }
    }
    Ok(())
}

pub fn run(
    scenario_path: Option<&Path>,
    out: Option<PathBuf>,
    quiet: bool,
    skip: &[String],
) -> Result<(), ChainError> {
    if let Some(unknown) = skip
        .iter()
        .find(|n| !STAGES.iter().any(|s| s.name == n.as_str()))
    {
        return Err(ChainError::Stage {
            stage: unknown.clone(),
            message: format!(
                "--skip names no stage of the chain (stages: {})",
                crate::stages::stage_names()
            ),
        });
    }
    check_skips(skip)?;
    let stages: Vec<&Stage> = STAGES
        .iter()
        .filter(|s| !skip.iter().any(|n| n == s.name))
        .collect();
    let left_out: Vec<String> = skip
        .iter()
        .map(|s| format!("{s} (skipped: --skip {s})"))
        .collect();
    let (scenario, input) = load_scenario(scenario_path)?;
    let dir = out.unwrap_or_else(|| default_run_dir(&scenario.name));
    let _lock = roadgrip_state::lock::OutputLock::acquire(&dir, "roadgrip run")?;
    let mut prov = ProvenanceBuilder::new("roadgrip run", env!("CARGO_PKG_VERSION"));
    prov.input(input).parameter("run_directory", dir.display());
    write_operating(&dir, &scenario.operating, &prov)?;

    let mut record = RunRecord {
        scenario: scenario.name.clone(),
        operating: scenario.operating.clone(),
        stages: Vec::new(),
        not_built: NOT_BUILT
            .iter()
            .map(|s| s.to_string())
            .chain(left_out.iter().cloned())
            .collect(),
    };
    let record_path = dir.join(layout::RUN_RECORD);
    let bar = if quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(stages.len() as u64)
    };
    bar.set_style(
        ProgressStyle::with_template("{prefix} [{bar:30}] {pos}/{len} {msg}")
            .expect("valid progress template")
            .progress_chars("=> "),
    );
    bar.set_prefix("roadgrip run");
    let ran: Vec<&'static str> = stages.iter().map(|s| s.name).collect();
    let upstream = Upstream::in_run_dir(&dir, &ran);
    let mut overall = Summary::new();
    let mut screen = String::new();
    for stage in stages {
        bar.set_message(stage.name);
        let call = StageCall {
            scenario: &scenario,
            dir: layout::stage_dir(&dir, stage.name),
            upstream: &upstream,
            plots: true,
        };
        // Until the stage ends, the record says the run stopped in it: true if the process is
        // ended now (a second interrupt, a kill), and rewritten below when the stage returns.
        write_document(
            &record_path,
            &Document::new(
                record.clone(),
                prov.finish(RunOutcome::Interrupted {
                    at: format!("{}: started, not finished", stage.name),
                }),
            ),
        )?;
        let started = Instant::now();
        let result = (stage.run)(&call);
        let outcome = match &result {
            _ if roadgrip_state::interrupt::interrupted() => RunOutcome::Interrupted {
                at: stage.name.into(),
            },
            Ok(_) => RunOutcome::Completed,
            Err(message) => RunOutcome::Failed {
                message: message.clone(),
            },
        };
        record.stages.push(StageRecord {
            stage: stage.name.into(),
            directory: stage.name.into(),
            outcome: outcome.clone(),
            wall_time_s: started.elapsed().as_secs_f64(),
        });
        write_document(
            &record_path,
            &Document::new(record.clone(), prov.finish(outcome.clone())),
        )?;
        match (result, outcome) {
            (_, RunOutcome::Interrupted { .. }) => {
                return Err(ChainError::Interrupted(
                    stage.name.into(),
                    record_path.display().to_string(),
                ))
            }
            (Err(message), _) => {
                return Err(ChainError::Stage {
                    stage: stage.name.into(),
                    message,
                })
            }
            (Ok(s), _) => {
                screen.push_str(&headline(stage, &s, &call.dir));
                for r in s.rows {
                    overall.text(&format!("{}.{}", stage.name, r.quantity), &r.value, &r.unit);
                }
            }
        }
        bar.inc(1);
    }
    bar.finish_and_clear();
    write_document(
        &record_path,
        &Document::new(record, prov.finish(RunOutcome::Completed)),
    )?;
    overall.write(&dir.join(layout::SUMMARY))?;
    println!(
        "roadgrip run: scenario \"{}\" in {}",
        scenario.name,
        dir.display()
    );
    print!("{screen}");
    println!("all results: {}", dir.join(layout::SUMMARY).display());
    if !NOT_BUILT.is_empty() {
        println!("not built yet (skipped): {}", NOT_BUILT.join(", "));
    }
    for l in &left_out {
        println!("{l}");
    }
    Ok(())
}

/// A number with six significant digits, as a person reads it (integers stay whole).
pub fn significant(v: f64) -> String {
    if v == v.trunc() && v.abs() < 1e15 {
        format!("{v:.0}")
    } else if (1e-3..1e6).contains(&v.abs()) {
        let decimals = (5 - v.abs().log10().floor() as i32).max(0) as usize;
        format!("{v:.decimals$}")
    } else {
        format!("{v:.5e}")
    }
}

/// The stage's headline rows, for the one-screen summary.
fn headline(stage: &Stage, s: &Summary, dir: &Path) -> String {
    let mut out = format!("{} ({})\n", stage.name, dir.display());
    for q in stage.headline {
        if let Some(r) = s.rows.iter().find(|r| r.quantity == *q) {
            let value = r.value.parse::<f64>().map_or(r.value.clone(), significant);
            out.push_str(&format!("  {:<28} {} {}\n", r.quantity, value, r.unit));
        }
    }
    out
}

fn write_operating(dir: &Path, op: &Operating, prov: &ProvenanceBuilder) -> Result<(), StateError> {
    write_document(
        &dir.join(layout::OPERATING),
        &Document::new(op.clone(), prov.finish(RunOutcome::Completed)),
    )
}

fn default_run_dir(name: &str) -> PathBuf {
    let t = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0);
    PathBuf::from("runs").join(format!("{name}-{t}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_on_screen_keep_six_significant_digits() {
        assert_eq!(significant(50400.0), "50400");
        assert_eq!(significant(8.860311340966659), "8.86031");
        assert_eq!(significant(0.004353086), "0.00435309");
        assert_eq!(significant(1169496.4), "1.16950e6");
    }

    #[test]
    fn an_unknown_skipped_stage_is_refused_before_any_work() {
        let dir = std::env::temp_dir().join(format!("roadgrip-skip-{}", std::process::id()));
        let err = run(None, Some(dir.clone()), true, &["tire-rol".into()]).unwrap_err();
        assert!(err.to_string().contains("tire-rol") && err.to_string().contains("tire-static"));
        assert!(!dir.exists(), "nothing is written for a refused run");
    }

    #[test]
    fn test_skip_tire_mesh_is_refused_upfront_naming_tire_heat() {
        let dir = std::env::temp_dir().join(format!("roadgrip-skipmesh-{}", std::process::id()));
        let err = run(None, Some(dir.clone()), true, &["tire-mesh".into()])
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("tire-mesh") && err.contains("tire-heat"),
            "{err}"
        );
        assert!(!dir.exists(), "nothing is written for a refused run");
        // the dissipation stage reads the mesh too
        let err = check_skips(&["tire-mesh".into(), "tire-heat".into()])
            .unwrap_err()
            .to_string();
        assert!(err.contains("dissipate"), "{err}");
        assert!(check_skips(&["tire-mesh".into(), "tire-heat".into(), "dissipate".into()]).is_ok());
    }

    #[test]
    fn test_scenario_with_unknown_tire_is_refused_before_any_stage_naming_the_field() {
        let base = std::env::temp_dir().join(format!("roadgrip-badtire-{}", std::process::id()));
        std::fs::create_dir_all(&base).unwrap();
        let file = base.join("s.ron");
        std::fs::write(
            &file,
            DEFAULT_SCENARIO.replace("\"piarc-165r15\"", "\"piarc\""),
        )
        .unwrap();
        let out = base.join("out");
        let err = run(Some(&file), Some(out.clone()), true, &[])
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("s.ron") && err.contains("`tire`") && !err.contains("--preset"),
            "{err}"
        );
        assert!(!out.exists(), "no stage ran");
        std::fs::write(&file, DEFAULT_SCENARIO.replace("\"SMA\"", "\"SMAX\"")).unwrap();
        let err = run(Some(&file), Some(out.clone()), true, &[])
            .unwrap_err()
            .to_string();
        assert!(err.contains("`mix`") && !err.contains("--mix"), "{err}");
        assert!(!out.exists(), "no stage ran");
        std::fs::remove_dir_all(base).unwrap();
    }
}
