//! `roadgrip run`: the scenario through every stage that exists, each into its own
//! sub-directory of the run directory, with a progress display and a `run.ron` record that is
//! rewritten after every stage (so a failed or interrupted run says how far it got).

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

/// An error of the chained run: which stage failed and why.
#[derive(Debug, thiserror::Error)]
pub enum ChainError {
    #[error(transparent)]
    State(#[from] StateError),
    #[error("stage {stage} failed: {message}")]
    Stage { stage: String, message: String },
    #[error("interrupted during stage {0}; {1} says how far the run got")]
    Interrupted(String, String),
}

/// What a stage step hands back: its headline results.
type StepResult = Result<Summary, String>;

/// The context a stage step runs in.
pub struct Step<'a> {
    pub scenario: &'a Scenario,
    pub dir: PathBuf,
}

/// One stage of the chain: its name, the function that runs it and the rows of its summary
/// shown on screen (all rows go to `summary.csv`).
struct Stage {
    name: &'static str,
    run: fn(&Step) -> StepResult,
    headline: &'static [&'static str],
}

/// The stages of the chain, in order. A stage joins here when its crate exists.
const STAGES: &[Stage] = &[
    Stage {
        name: "prony-fit",
        run: prony_step,
        headline: &[
            "n_terms",
            "g_inf",
            "wlf_c1",
            "wlf_c2",
            "rms_log10_storage_wlf",
            "rms_log10_loss_wlf",
        ],
    },
    Stage {
        name: "tire-mesh",
        run: tire_mesh_step,
        headline: &[
            "tire",
            "elements_2d",
            "elements_3d",
            "volume_rubber",
            "mass_rubber",
        ],
    },
    Stage {
        name: "pave-surface",
        run: pave_surface,
        headline: &["mpd", "etd", "rms_height", "porosity", "connected_porosity"],
    },
    Stage {
        name: "tire-heat",
        run: tire_heat,
        headline: &[
            "source",
            "peak_temperature",
            "avg_TREAD",
            "avg_SHOULDER",
            "avg_BELT_EDGE",
            "avg_SIDEWALL",
            "heat_generated",
        ],
    },
    Stage {
        name: "tire-static",
        run: tire_static_step,
        headline: &[
            "footprint_length",
            "footprint_width",
            "contact_area",
            "deflection",
            "wall_time",
        ],
    },
    Stage {
        name: "hydroplane",
        run: hydroplane_step,
        headline: &["nasa_rolling_speed", "nasa_locked_speed"],
    },
];

/// Stage 1: the scenario's rheometer data (or the embedded synthetic DSR set) -> material.ron.
fn prony_step(step: &Step) -> StepResult {
    let s = step.scenario;
    roadgrip_prony::stage::run_scenario(s.rheology.as_deref(), &s.modulus, s.t_ref_c, &step.dir)
        .map_err(|e| e.to_string())
}

/// Stage 5 on the tire-mesh (and prony-fit) outputs of this run, prescribed sources until the
/// dissipation stage exists.
fn tire_heat(step: &Step) -> StepResult {
    roadgrip_thermal::cli::chain_step(&step.dir, &step.scenario.operating)
        .map_err(|e| e.to_string())
}

/// Stage 6 in the chain: the empirical hydroplaning speeds at the scenario's inflation pressure
/// (the water-film solver needs the structure stage's footprint, not in the chain yet).
fn hydroplane_step(step: &Step) -> StepResult {
    let mut prov = ProvenanceBuilder::new("roadgrip run: hydroplane", env!("CARGO_PKG_VERSION"));
    prov.parameter("inflation_pa", step.scenario.operating.inflation_pa);
    let inputs = roadgrip_hydro::empirical::Inputs {
        pressure_pa: step.scenario.operating.inflation_pa,
        water_depth_m: None,
        mtd_m: None,
        tread_depth_m: None,
        footprint_aspect: None,
        spin_down_pct: 10.0,
        wambold_k: None,
    };
    roadgrip_hydro::cli::empirical_to_dir(&inputs, &step.dir, &prov).map_err(|e| e.to_string())
}

/// Stages of the design that are not built yet; the run names them instead of pretending.
const NOT_BUILT: &[&str] = &["tire-roll", "dissipate"];

/// Stages that read another stage's output and cannot run without it: (stage, what it needs).
const NEEDS: &[(&str, &str, &str)] = &[("tire-heat", "tire-mesh", "tire-mesh/tire_mesh.ron")];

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
                STAGES.iter().map(|s| s.name).collect::<Vec<_>>().join(", ")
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
    let (scenario, input) = match scenario_path {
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
            (
                scenario,
                InputFile::from_bytes(&p.display().to_string(), text.as_bytes()),
            )
        }
        None => (
            Scenario::parse(
                Path::new("data/scenarios/default.ron (embedded)"),
                DEFAULT_SCENARIO,
            )?,
            InputFile::from_bytes(
                "data/scenarios/default.ron (embedded)",
                DEFAULT_SCENARIO.as_bytes(),
            ),
        ),
    };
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
    let record_path = dir.join("run.ron");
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
    let mut overall = Summary::new();
    let mut screen = String::new();
    for stage in stages {
        bar.set_message(stage.name);
        let step = Step {
            scenario: &scenario,
            dir: dir.join(stage.name),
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
        let result = (stage.run)(&step);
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
                screen.push_str(&headline(stage, &s, &step.dir));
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
    overall.write(&dir.join("summary.csv"))?;
    println!(
        "roadgrip run: scenario \"{}\" in {}",
        scenario.name,
        dir.display()
    );
    print!("{screen}");
    println!("all results: {}", dir.join("summary.csv").display());
    if !NOT_BUILT.is_empty() {
        println!("not built yet (skipped): {}", NOT_BUILT.join(", "));
    }
    for l in &left_out {
        println!("{l}");
    }
    Ok(())
}

/// A number with six significant digits, as a person reads it (integers stay whole).
fn significant(v: f64) -> String {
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

/// The scenario's tire as (specification file, preset name): a `.ron` path or a preset.
fn tire_source(tire: &str) -> (Option<PathBuf>, Option<String>) {
    if tire.ends_with(".ron") {
        (Some(PathBuf::from(tire)), None)
    } else {
        (None, Some(tire.to_string()))
    }
}

/// tire-mesh on the scenario's tire: a preset name or a specification file.
fn tire_mesh_step(step: &Step) -> StepResult {
    let (spec, preset) = tire_source(&step.scenario.tire);
    let args = roadgrip_tiremesh::cli::Args {
        command: None,
        spec,
        preset,
        groove_depth: None,
        segments: None,
        contact_arc: None,
        material: None,
        inflation: None,
        out: Some(step.dir.clone()),
    };
    roadgrip_tiremesh::cli::run(&args).map_err(|e| e.to_string())
}

/// tire-static on the scenario's tire, meshed at the spec's static-footprint density (its
/// `static_mesh`; the tire-mesh stage's finer section is for the thermal and rolling stages),
/// with prony-fit's material when that stage ran, inflated to the scenario's pressure and
/// loaded to half and then the full wheel load.
fn tire_static_step(step: &Step) -> StepResult {
    let run_dir = step.dir.parent().unwrap_or(Path::new("."));
    let material = run_dir.join("prony-fit").join("material.ron");
    let op = &step.scenario.operating;
    let (spec, preset) = tire_source(&step.scenario.tire);
    let mut case = roadgrip_structure::cli::CaseArgs::for_tire(spec, preset, step.dir.clone());
    case.pressure = format!("{}Pa", op.inflation_pa);
    case.material = material.exists().then_some(material);
    let args = roadgrip_structure::cli::Args {
        command: None,
        run: roadgrip_structure::cli::RunArgs {
            case,
            loads: format!("{},{}N", 0.5 * op.load_n, op.load_n),
        },
    };
    roadgrip_structure::cli::run_with(&args, Some(&tire_static::TireMesher))
        .map_err(|e| e.to_string())
}

/// Stage 2b: the scenario's mix on a 100 x 80 mm patch at 0.25 mm (about 0.3 s).
fn pave_surface(step: &Step) -> StepResult {
    use clap::Parser;
    let seed = step.scenario.seed.to_string();
    let out = step.dir.display().to_string();
    let args = roadgrip_pavement::cli::Args::try_parse_from([
        "pave-surface",
        "--mix",
        &step.scenario.mix,
        "--seed",
        &seed,
        "--size",
        "100x80mm",
        "--dx",
        "0.25mm",
        "--out",
        &out,
    ])
    .map_err(|e| e.to_string())?;
    roadgrip_pavement::cli::run(&args).map_err(|e| e.to_string())
}

fn write_operating(dir: &Path, op: &Operating, prov: &ProvenanceBuilder) -> Result<(), StateError> {
    write_document(
        &dir.join("operating.ron"),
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
        assert!(check_skips(&["tire-mesh".into(), "tire-heat".into()]).is_ok());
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
