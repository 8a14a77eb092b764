//! `roadgrip loop`: the staggered thermo-mechanical loop (thesis 4.2, Fig. 4.1 and 4.8). Each
//! pass rolls the tire steadily at the scenario's operating point with the rubber's relaxation
//! times shifted per element by the WLF of the element's temperature (tire-roll), turns the
//! rolling tire's dashpot and friction losses into heat sources (dissipate), and solves the
//! steady temperature of the cross-section with them (tire-heat); the temperatures go into the
//! next pass. The loop has settled when, between two passes, no cell's temperature changes by
//! 0.5 K or more and mu_x = Fx/Fz by 0.005 or more; it stops at a pass limit otherwise.
//!
//! Layout: the upstream stages (prony-fit, tire-mesh, tire-static) in their directories of
//! `DIR`, each pass in `DIR/pass-N/{tire-roll,dissipate,tire-heat}`, the passes in `loop.csv`,
//! the headline in `summary.csv`, and the record of every stage and how the loop ended in
//! `run.ron`. A pass whose three states are complete is read back, not recomputed, so an
//! interrupted loop resumes where it stopped. After the passes, the warm-up (the last pass's
//! sources switched on at the ambient temperature, to 95 % of the tread's steady rise) and the
//! cool-down (sources off at that time, 95 % of the way down to the sources-off steady state)
//! in `DIR/warm-up`, `DIR/cool-down` and `DIR/sources-off` (thesis 4.4.1-4.4.2).
//!
//! The first pass rolls the rubber at the footprint's temperature; each later pass at its
//! predecessor's rubber temperature moved by the share `relaxation` towards the temperature
//! that pass produced (`pass-N/rubber_temperature.csv`). Friction here is that of the
//! steady-rolling tire on the smooth road at the interface mu; the hysteretic friction on
//! texture comes from the transient stage once it exists.

use crate::layout::{self, Upstream, FOOTPRINT, HEAT_SOURCE, MATERIAL, ROLLING, TIRE_MESH};
use crate::stages::{self, thermal_config, StageCall};
use crate::ChainError;
use roadgrip_plot::{Chart, Series};
use roadgrip_rolling::stage::RubberTemperature;
use roadgrip_state::footprint::Footprint;
use roadgrip_state::heat_source::{HeatSource, SourceOrigin};
use roadgrip_state::operating::Operating;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::rolling::Rolling;
use roadgrip_state::run::{RunRecord, StageRecord};
use roadgrip_state::summary::Summary;
use roadgrip_state::table::Table;
use roadgrip_state::temperature::Temperature;
use roadgrip_state::{read_document, write_document, Document, RunOutcome};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// A cell temperature change below this between two passes has settled, K.
pub const TEMPERATURE_TOLERANCE_K: f64 = 0.5;
/// A change of mu_x below this between two passes has settled.
pub const MU_TOLERANCE: f64 = 0.005;
/// Passes run at most (the first has no predecessor to compare with).
pub const DEFAULT_MAX_PASSES: usize = 8;
/// Default relaxation of the temperature fed back: half the step. The loss of a Prony series
/// with a few terms is far from monotonic in temperature at a fixed frequency (the thesis'
/// Table 2.1 card: G'' at 60 Hz is 0.19, 0.79, 0.07 MPa at 20, 40, 60 C), so the plain
/// iteration overshoots and oscillates; the relaxed one follows the warm-up in pseudo-time.
pub const DEFAULT_RELAXATION: f64 = 0.5;

/// The files a loop's passes read, made once by the upstream stages.
#[derive(Debug, Clone)]
pub struct LoopInputs {
    pub footprint: PathBuf,
    pub material: PathBuf,
    /// The thermal stage's mesh, whose section the sources and temperatures live on.
    pub mesh: PathBuf,
    pub operating: Operating,
}

#[derive(Debug, Clone)]
pub struct LoopOptions {
    pub max_passes: usize,
    /// The share omega of the step from a pass's rubber temperature to the temperature it
    /// produced that the next pass takes, in (0, 1]: 1 is the plain staggered iteration.
    pub relaxation: f64,
    pub quiet: bool,
    pub plots: bool,
}

impl Default for LoopOptions {
    fn default() -> Self {
        LoopOptions {
            max_passes: DEFAULT_MAX_PASSES,
            relaxation: DEFAULT_RELAXATION,
            quiet: false,
            plots: true,
        }
    }
}

/// What one pass found.
#[derive(Debug, Clone, PartialEq)]
pub struct Pass {
    pub pass: usize,
    /// Mean temperature of the tread (the thesis' tire band), C.
    pub tire_band_c: f64,
    pub max_temperature_c: f64,
    /// Fx / Fz at the operating point.
    pub mu_x: f64,
    pub rolling_resistance_n: f64,
    pub heat_total_w: f64,
    /// Largest change of a cell's temperature from the pass before, K.
    pub temperature_change_k: Option<f64>,
    /// Change of mu_x from the pass before.
    pub mu_change: Option<f64>,
    /// Read back from a complete earlier run of this pass.
    pub reused: bool,
}

impl Pass {
    fn settled(&self) -> bool {
        matches!((self.temperature_change_k, self.mu_change),
            (Some(t), Some(m)) if t < TEMPERATURE_TOLERANCE_K && m.abs() < MU_TOLERANCE)
    }
}

/// How the passes ended.
#[derive(Debug, Clone)]
pub struct LoopResult {
    pub passes: Vec<Pass>,
    pub settled: bool,
    /// Every stage of every pass, in order.
    pub stages: Vec<StageRecord>,
}

fn stage_error(stage: &str, e: impl ToString) -> ChainError {
    ChainError::Stage {
        stage: stage.into(),
        message: e.to_string(),
    }
}

/// The temperatures of `rubber_temperature.csv` (`cell,temperature_c`), if it can be read.
fn read_cells(path: &Path) -> Option<Vec<f64>> {
    let text = std::fs::read_to_string(path).ok()?;
    text.lines()
        .skip(1)
        .map(|l| l.split(',').nth(1)?.trim().parse().ok())
        .collect()
}

/// The states of a pass in `dir`, if all three are complete.
fn completed_pass(dir: &Path) -> Option<(Rolling, HeatSource, Temperature)> {
    let rolling = read_document::<Rolling>(&dir.join("tire-roll").join(ROLLING)).ok()?;
    let heat = read_document::<HeatSource>(&dir.join("dissipate").join(HEAT_SOURCE)).ok()?;
    let t = read_document::<Temperature>(&dir.join("tire-heat").join("temperature.ron")).ok()?;
    Some((rolling.payload, heat.payload, t.payload))
}

/// Run one pass into `dir`, the rubber at `temperature`; each stage's record is pushed. A
/// stage whose state is already complete there (an interrupted earlier run) is not rerun.
fn run_pass(
    inputs: &LoopInputs,
    dir: &Path,
    temperature: RubberTemperature,
    start: Option<PathBuf>,
    opts: &LoopOptions,
    stages: &mut Vec<StageRecord>,
) -> Result<(Rolling, HeatSource, Temperature), ChainError> {
    let op = &inputs.operating;
    let name = dir
        .file_name()
        .map_or(String::new(), |n| n.to_string_lossy().into_owned());
    let mut record = |stage: &str, t: Instant| {
        stages.push(StageRecord {
            stage: format!("{name}/{stage}"),
            directory: format!("{name}/{stage}"),
            outcome: RunOutcome::Completed,
            wall_time_s: t.elapsed().as_secs_f64(),
        })
    };
    let t = Instant::now();
    let mut roll = roadgrip_rolling::stage::Config::new(
        inputs.footprint.clone(),
        inputs.material.clone(),
        op.speed_m_s,
        op.interface_mu(),
    );
    if op.slip_ratio != 0.0 {
        roll.slip_ratios = vec![op.slip_ratio];
    }
    if op.slip_angle_deg != 0.0 {
        roll.slip_angles_deg = vec![op.slip_angle_deg];
    }
    roll.temperature = temperature;
    roll.start = start;
    roll.quiet = opts.quiet;
    roll.plots = opts.plots;
    let roll_dir = dir.join("tire-roll");
    if read_document::<Rolling>(&roll_dir.join(ROLLING)).is_err() {
        roadgrip_rolling::stage::run(&roll, &roll_dir).map_err(|e| stage_error("tire-roll", e))?;
        record("tire-roll", t);
    }
    let t = Instant::now();
    let mut diss = roadgrip_dissipation::Config::new(roll_dir.join(ROLLING), inputs.mesh.clone());
    diss.plots = opts.plots;
    let diss_dir = dir.join("dissipate");
    if read_document::<HeatSource>(&diss_dir.join(HEAT_SOURCE)).is_err() {
        roadgrip_dissipation::run(&diss, &diss_dir).map_err(|e| stage_error("dissipate", e))?;
        record("dissipate", t);
    }
    let t = Instant::now();
    let mut heat = thermal_config(
        op,
        inputs.mesh.clone(),
        roadgrip_thermal::Sources::File(diss_dir.join(HEAT_SOURCE)),
        Some(inputs.material.clone()),
        opts.plots,
    );
    heat.quiet = true;
    roadgrip_thermal::stage::run(&heat, &dir.join("tire-heat"))
        .map_err(|e| stage_error("tire-heat", e))?;
    record("tire-heat", t);
    completed_pass(dir).ok_or_else(|| {
        stage_error(
            "tire-heat",
            format!(
                "{}: a stage of the pass left no complete state",
                dir.display()
            ),
        )
    })
}

/// The figures of a pass from its states, compared with the temperatures of the pass before.
fn figures(
    pass: usize,
    (rolling, heat, t): &(Rolling, HeatSource, Temperature),
    before: Option<(&Temperature, f64)>,
    reused: bool,
) -> Pass {
    let w = &rolling.result.wrench;
    let mu_x = w.fx_n / w.fz_n;
    let band = t
        .averages
        .iter()
        .find(|r| r.name == "TREAD")
        .map_or(f64::NAN, |r| r.temperature_c);
    Pass {
        pass,
        tire_band_c: band,
        max_temperature_c: t.peak.temperature_c,
        mu_x,
        rolling_resistance_n: rolling.result.rolling_resistance_n,
        heat_total_w: heat.total_volumetric_w + heat.total_surface_w,
        temperature_change_k: before.map(|(b, _)| {
            b.element_temperature_c
                .iter()
                .zip(&t.element_temperature_c)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max)
        }),
        mu_change: before.map(|(_, m)| mu_x - m),
        reused,
    }
}

/// The passes of the loop on `inputs` into `out`, until they settle or `opts.max_passes`.
pub fn passes(
    inputs: &LoopInputs,
    out: &Path,
    opts: &LoopOptions,
) -> Result<LoopResult, ChainError> {
    let mut result = LoopResult {
        passes: Vec::new(),
        settled: false,
        stages: Vec::new(),
    };
    let mut last: Option<(Rolling, HeatSource, Temperature)> = None;
    // the rubber's temperature per thermal cell that the pass rolls with (None: the
    // footprint's, uniform)
    let mut rubber: Option<Vec<f64>> = None;
    let footprint_c = read_document::<Footprint>(&inputs.footprint)?
        .payload
        .temperature_c;
    for n in 1..=opts.max_passes.max(1) {
        let dir = out.join(format!("pass-{n}"));
        if let Some((_, _, t)) = &last {
            // T_in <- T_in + omega (T_out - T_in): the relaxed staggered iteration
            let before = rubber.unwrap_or_else(|| vec![footprint_c; t.element_temperature_c.len()]);
            rubber = Some(
                before
                    .iter()
                    .zip(&t.element_temperature_c)
                    .map(|(a, b)| a + opts.relaxation * (b - a))
                    .collect(),
            );
        }
        // a pass left by an earlier run is read back only if it rolled the same rubber
        let input = dir.join("rubber_temperature.csv");
        let same_input = match &rubber {
            None => true,
            Some(cells) => read_cells(&input).is_some_and(|old| {
                old.len() == cells.len() && old.iter().zip(cells).all(|(a, b)| (a - b).abs() < 1e-9)
            }),
        };
        let (states, reused) = match completed_pass(&dir).filter(|_| same_input) {
            Some(s) => (s, true),
            None => {
                if !same_input && dir.exists() {
                    // states of another rubber temperature (another relaxation, say)
                    std::fs::remove_dir_all(&dir)
                        .map_err(|e| stage_error("loop", format!("{}: {e}", dir.display())))?;
                }
                let temperature = match &rubber {
                    None => RubberTemperature::Footprint,
                    Some(cells) => {
                        let mut table = Table::new(&["cell", "temperature_c"]);
                        for (c, t) in cells.iter().enumerate() {
                            table.push(&[c as f64, *t]);
                        }
                        table.write(&input)?;
                        RubberTemperature::Cells {
                            mesh: inputs.mesh.clone(),
                            cells_c: cells.clone(),
                        }
                    }
                };
                // each pass after the first starts from the free rolling of the pass before
                // (its rubber differs only by the temperature), not from the footprint
                let op = &inputs.operating;
                let free = if op.slip_ratio == 0.0 && op.slip_angle_deg == 0.0 {
                    ROLLING
                } else {
                    roadgrip_rolling::stage::FREE_ROLLING_STATE
                };
                let start = Some(
                    out.join(format!("pass-{}", n - 1))
                        .join("tire-roll")
                        .join(free),
                )
                .filter(|p| n > 1 && p.exists());
                (
                    run_pass(inputs, &dir, temperature, start, opts, &mut result.stages)?,
                    false,
                )
            }
        };
        let before = last
            .as_ref()
            .map(|(r, _, t)| (t, r.result.wrench.fx_n / r.result.wrench.fz_n));
        let pass = figures(n, &states, before, reused);
        if !opts.quiet {
            eprintln!(
                "roadgrip loop: pass {n}{}: tire band {:.2} C, max {:.2} C, mu_x {:.4}, heat {:.1} W{}",
                if reused { " (read back)" } else { "" },
                pass.tire_band_c,
                pass.max_temperature_c,
                pass.mu_x,
                pass.heat_total_w,
                match (pass.temperature_change_k, pass.mu_change) {
                    (Some(t), Some(m)) => format!("; change {t:.3} K, mu {m:+.5}"),
                    _ => String::new(),
                }
            );
        }
        let settled = pass.settled();
        result.passes.push(pass);
        last = Some(states);
        if settled {
            result.settled = true;
            break;
        }
        if roadgrip_state::interrupt::interrupted() {
            return Err(ChainError::Interrupted(
                format!("pass-{n}"),
                out.display().to_string(),
            ));
        }
    }
    Ok(result)
}

/// The warm-up and cool-down of the settled tire (thesis 4.4.1-4.4.2).
#[derive(Debug, Clone, PartialEq)]
pub struct WarmUp {
    /// Time from the ambient temperature to 95 % of the tread's steady rise, s.
    pub time_s: Option<f64>,
    /// The distance rolled in that time, m.
    pub distance_m: Option<f64>,
    /// After the sources stop at the warm-up time, the time until the tread has come 95 % of
    /// the way down to its temperature with the sources off, s.
    pub cool_down_s: Option<f64>,
}

/// Transient heat runs the warm-up and cool-down take: up to this long after their start or
/// stop, s.
const TRANSIENT_SPAN_S: f64 = 3600.0;

/// The tread's mean temperature with the sources off (the steady state a cool-down tends to:
/// above the ambient when the pavement or the contained air is warmer), from a steady solve
/// with the sources of `heat_source` set to zero, in `out/sources-off`.
fn sources_off(
    inputs: &LoopInputs,
    heat_source: &Path,
    out: &Path,
    plots: bool,
) -> Result<f64, ChainError> {
    let dir = out.join("sources-off");
    let mut doc = read_document::<HeatSource>(heat_source)?;
    let h = &mut doc.payload;
    h.volumetric_w_m3.iter_mut().for_each(|q| *q = 0.0);
    h.surface_flux.clear();
    h.total_volumetric_w = 0.0;
    h.total_surface_w = 0.0;
    h.origin = SourceOrigin::Computed {
        program: "roadgrip loop: the sources switched off".into(),
    };
    let file = dir.join("heat_source_off.ron");
    write_document(&file, &doc)?;
    let mut a = thermal_config(
        &inputs.operating,
        inputs.mesh.clone(),
        roadgrip_thermal::Sources::File(file),
        Some(inputs.material.clone()),
        plots,
    );
    a.quiet = true;
    roadgrip_thermal::stage::run(&a, &dir).map_err(|e| stage_error("sources-off", e))?;
    let t = read_document::<Temperature>(&dir.join("temperature.ron"))?.payload;
    t.averages
        .iter()
        .find(|r| r.name == "TREAD")
        .map(|r| r.temperature_c)
        .ok_or_else(|| stage_error("sources-off", "the section has no TREAD region"))
}

/// The warm-up (sources of the last pass on from the ambient temperature) and the cool-down
/// (sources off at the warm-up time) of the tire, in `out/warm-up` and `out/cool-down`.
pub fn warm_up(
    inputs: &LoopInputs,
    heat_source: &Path,
    out: &Path,
    plots: bool,
) -> Result<WarmUp, ChainError> {
    let op = &inputs.operating;
    let transient =
        |dir: &str, until_s: f64, stop_s: Option<f64>| -> Result<Temperature, ChainError> {
            let mut a = thermal_config(
                op,
                inputs.mesh.clone(),
                roadgrip_thermal::Sources::File(heat_source.to_path_buf()),
                Some(inputs.material.clone()),
                plots,
            );
            a.transient = Some(roadgrip_thermal::Transient {
                until_s: Some(until_s),
                stop_at_s: stop_s,
                ..Default::default()
            });
            a.quiet = true;
            roadgrip_thermal::stage::run(&a, &out.join(dir)).map_err(|e| stage_error(dir, e))?;
            Ok(read_document::<Temperature>(&out.join(dir).join("temperature.ron"))?.payload)
        };
    let warm = transient("warm-up", TRANSIENT_SPAN_S, None)?;
    let time_s = warm
        .rise_times
        .iter()
        .find(|r| r.name == "TREAD")
        .and_then(|r| r.time_to_95_percent_s);
    let cool_down_s = match time_s {
        None => None,
        Some(stop) => {
            let off = sources_off(inputs, heat_source, out, plots)?;
            let cool = transient("cool-down", stop + TRANSIENT_SPAN_S, Some(stop))?;
            cool.history.as_ref().and_then(|h| {
                let col = &h.columns.iter().find(|(n, _)| n == "TREAD")?.1;
                let k0 = h.time_s.iter().position(|&t| t >= stop)?;
                let target = off + 0.05 * (col[k0] - off);
                (k0 + 1..col.len()).find(|&k| col[k] <= target).map(|k| {
                    let f = (col[k - 1] - target) / (col[k - 1] - col[k]);
                    h.time_s[k - 1] + f * (h.time_s[k] - h.time_s[k - 1]) - stop
                })
            })
        }
    };
    Ok(WarmUp {
        time_s,
        distance_m: time_s.map(|t| t * op.speed_m_s),
        cool_down_s,
    })
}

/// `loop.csv`: one row per pass.
fn passes_table(passes: &[Pass]) -> Table {
    let mut t = Table::new(&[
        "pass",
        "tire_band_c",
        "max_temperature_c",
        "mu_x",
        "rolling_resistance_n",
        "heat_total_w",
        "temperature_change_k",
        "mu_change",
    ]);
    for p in passes {
        t.push(&[
            p.pass as f64,
            p.tire_band_c,
            p.max_temperature_c,
            p.mu_x,
            p.rolling_resistance_n,
            p.heat_total_w,
            p.temperature_change_k.unwrap_or(f64::NAN),
            p.mu_change.unwrap_or(f64::NAN),
        ]);
    }
    t
}

fn loop_plot(stem: &Path, passes: &[Pass]) -> Result<(), ChainError> {
    let pts = |f: fn(&Pass) -> f64| passes.iter().map(|p| (p.pass as f64, f(p))).collect();
    Chart::new("thermo-mechanical loop", "pass", "temperature (C)")
        .with(Series::line(
            "tire band (tread mean)",
            pts(|p| p.tire_band_c),
        ))
        .with(Series::line("hottest point", pts(|p| p.max_temperature_c)))
        .write(stem)
        .map_err(|e| stage_error("loop", e))
}

/// `roadgrip loop`: the upstream stages of the scenario (or the embedded default) into `out`,
/// then the passes; writes `loop.csv`, `summary.csv`, `loop.png` and `run.ron`.
pub fn run_loop(
    scenario_path: Option<&Path>,
    out: &Path,
    opts: &LoopOptions,
) -> Result<LoopResult, ChainError> {
    let start = Instant::now();
    if !(opts.relaxation > 0.0 && opts.relaxation <= 1.0) {
        return Err(stage_error(
            "loop",
            format!(
                "--relaxation {}: the share of the temperature step lies in (0, 1]",
                opts.relaxation
            ),
        ));
    }
    if opts.max_passes < 2 {
        return Err(stage_error(
            "loop",
            format!(
                "--max-passes {}: the loop needs 2 passes at least to compare two",
                opts.max_passes
            ),
        ));
    }
    let (scenario, input) = crate::run::load_scenario(scenario_path)?;
    if let Some(t) = scenario.operating.rubber_c {
        return Err(roadgrip_state::StateError::invalid(
            scenario_path
                .expect("the embedded scenario leaves rubber_c unset")
                .display()
                .to_string(),
            "operating.rubber_c",
            format!("is {t} C, but the loop finds the rubber's temperature itself (pass 1 at the footprint's); remove it"),
        )
        .into());
    }
    let _lock = roadgrip_state::lock::OutputLock::acquire(out, "roadgrip loop")?;
    let mut prov = ProvenanceBuilder::new("roadgrip loop", env!("CARGO_PKG_VERSION"));
    prov.input(input)
        .parameter("max_passes", opts.max_passes)
        .parameter("relaxation", opts.relaxation);
    let mut record = RunRecord {
        scenario: scenario.name.clone(),
        operating: scenario.operating.clone(),
        stages: Vec::new(),
        not_built: Vec::new(),
    };
    let record_path = out.join(layout::RUN_RECORD);
    let upstream_names = ["prony-fit", "tire-mesh", "tire-static"];
    let upstream = Upstream::in_run_dir(out, &upstream_names);
    for name in upstream_names {
        let dir = layout::stage_dir(out, name);
        if dir.join(layout::SUMMARY).exists() {
            continue; // made by an earlier run of this loop
        }
        let stage = stages::stage(name).expect("an upstream stage of the chain");
        let t = Instant::now();
        let result = (stage.run)(&StageCall {
            scenario: &scenario,
            dir: dir.clone(),
            upstream: &upstream,
            plots: opts.plots,
        });
        let outcome = match &result {
            Ok(_) => RunOutcome::Completed,
            Err(message) => RunOutcome::Failed {
                message: message.clone(),
            },
        };
        record.stages.push(StageRecord {
            stage: name.into(),
            directory: name.into(),
            outcome: outcome.clone(),
            wall_time_s: t.elapsed().as_secs_f64(),
        });
        write_document(
            &record_path,
            &Document::new(record.clone(), prov.finish(outcome)),
        )?;
        result.map_err(|m| stage_error(name, m))?;
    }
    let file = |stage: &str, name: &str| {
        upstream
            .file(stage, name)
            .ok_or_else(|| stage_error(stage, format!("wrote no {name}")))
    };
    let inputs = LoopInputs {
        footprint: file("tire-static", FOOTPRINT)?,
        material: file("prony-fit", MATERIAL)?,
        mesh: file("tire-mesh", TIRE_MESH)?,
        operating: scenario.operating.clone(),
    };
    // until the passes end, the record says the loop stopped in them (true if the process is
    // ended now); rewritten below
    write_document(
        &record_path,
        &Document::new(
            record.clone(),
            prov.finish(RunOutcome::Interrupted {
                at: "the passes: started, not finished".into(),
            }),
        ),
    )?;
    let result = match passes(&inputs, out, opts) {
        Ok(r) => r,
        Err(e) => {
            let outcome = match &e {
                ChainError::Interrupted(at, _) => RunOutcome::Interrupted { at: at.clone() },
                _ if roadgrip_state::interrupt::interrupted() => {
                    RunOutcome::Interrupted { at: e.to_string() }
                }
                other => RunOutcome::Failed {
                    message: other.to_string(),
                },
            };
            write_document(&record_path, &Document::new(record, prov.finish(outcome)))?;
            return Err(e);
        }
    };
    record.stages.extend(result.stages.iter().cloned());
    passes_table(&result.passes).write(&out.join("loop.csv"))?;
    if opts.plots {
        loop_plot(&out.join("loop"), &result.passes)?;
    }
    let last = result.passes.last().expect("at least one pass");
    let last_dir = out.join(format!("pass-{}", last.pass));
    let warm = warm_up(
        &inputs,
        &last_dir.join("dissipate").join(HEAT_SOURCE),
        out,
        opts.plots,
    )?;
    let mut s = Summary::new();
    s.num("passes", result.passes.len() as f64, "-")
        .text("settled", if result.settled { "yes" } else { "no" }, "-")
        .num("tire_band_temperature", last.tire_band_c, "C")
        .num("max_temperature", last.max_temperature_c, "C")
        .num("mu_x", last.mu_x, "-")
        .num("rolling_resistance", last.rolling_resistance_n, "N")
        .num("heat_total", last.heat_total_w, "W")
        .num(
            "temperature_change",
            last.temperature_change_k.unwrap_or(f64::NAN),
            "K",
        )
        .num("mu_change", last.mu_change.unwrap_or(f64::NAN), "-");
    for (q, v, unit) in [
        ("warmup_time", warm.time_s, "s"),
        ("warmup_distance", warm.distance_m, "m"),
        ("cooldown_time", warm.cool_down_s, "s"),
    ] {
        match v {
            Some(v) => s.num(q, v, unit),
            None => s.text(q, &format!("not reached in {TRANSIENT_SPAN_S} s"), unit),
        };
    }
    s.num("wall_time", start.elapsed().as_secs_f64(), "s");
    s.write(&out.join(layout::SUMMARY))?;
    let outcome = if result.settled {
        RunOutcome::Completed
    } else {
        RunOutcome::Failed {
            message: format!(
                "the loop did not settle in {} passes: the last changed a cell's temperature by {:.3} K and mu_x by {:+.5} (tolerances {TEMPERATURE_TOLERANCE_K} K, {MU_TOLERANCE})",
                result.passes.len(),
                last.temperature_change_k.unwrap_or(f64::NAN),
                last.mu_change.unwrap_or(f64::NAN)
            ),
        }
    };
    write_document(
        &record_path,
        &Document::new(record, prov.finish(outcome.clone())),
    )?;
    if let RunOutcome::Failed { message } = outcome {
        return Err(stage_error("loop", message));
    }
    Ok(result)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn test_a_scenario_that_sets_the_rubber_temperature_is_refused_before_any_work() {
        let dir = std::env::temp_dir().join(format!("roadgrip-loop-rubber-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let default = include_str!("../../../data/scenarios/free-rolling.ron");
        let text = default.replace(
            "contained_air_c: Some(35.0),",
            "contained_air_c: Some(35.0),\n        rubber_c: Some(40.0),",
        );
        assert_ne!(text, default);
        let path = dir.join("warm.ron");
        std::fs::write(&path, text).unwrap();
        let out = dir.join("out");
        let e = run_loop(Some(&path), &out, &LoopOptions::default())
            .unwrap_err()
            .to_string();
        assert!(e.contains("warm.ron") && e.contains("rubber_c"), "{e}");
        assert!(!out.exists(), "nothing written before the refusal");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
