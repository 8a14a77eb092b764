//! The solve: the optional CalculiX deck, the steady state (when a boundary takes heat out)
//! and the transient with its probe history, rise times and energy balance, gathered into the
//! temperature state.

use super::{checked_temperature, report, setup, Config};
use crate::model::Model;
use crate::probes::{self, Probe};
use crate::steady::{self, LinearSystem, SteadyOptions};
use crate::transient::{self, TransientOptions};
use crate::{ccx, Error};
use roadgrip_state::atomic::create_dir;
use roadgrip_state::progress::{Progress, ProgressMode, TimeStatus};
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::summary::Summary;
use roadgrip_state::temperature::{
    AppliedBoundary, BoundaryFlow, EnergyBalance, HeatBalance, History, Peak, RegionAverage,
    RiseTime, Temperature,
};
use roadgrip_state::RunOutcome;
use std::path::Path;
use std::time::Instant;

/// Run the stage: solve, write every file into `out`, return the summary.
pub fn run(cfg: &Config, out: &Path) -> Result<Summary, Error> {
    let mut prov = ProvenanceBuilder::new("tire-heat", env!("CARGO_PKG_VERSION"));
    let _lock = roadgrip_state::lock::OutputLock::acquire(out, "tire-heat")?;
    let su = setup(cfg, &mut prov)?;
    for w in &su.warnings {
        eprintln!("tire-heat: warning: {w}");
    }
    let transient_opts = match &cfg.transient {
        Some(t) => {
            let until = t.until_s.unwrap_or(2500.0);
            let mut o = TransientOptions::new(until, t.stop_at_s);
            if let Some(tol) = t.tolerance_k {
                o.tolerance_k = tol;
            }
            o.dt_fixed_s = t.dt_s;
            o.validate()?;
            prov.parameter("until_s", until);
            prov.parameter(
                "stop_at_s",
                t.stop_at_s.map_or("none".into(), |s| s.to_string()),
            );
            Some(o)
        }
        None => None,
    };
    let initial = match cfg.transient.as_ref().and_then(|t| t.initial_c) {
        Some(t) => checked_temperature(t, "initial temperature")?,
        None => su.env.ambient_c,
    };
    create_dir(out)?;
    if cfg.write_ccx {
        let deck = ccx::deck(
            &su.mesh,
            &su.props,
            &su.source,
            &su.conditions,
            initial,
            match &transient_opts {
                None => ccx::CcxAnalysis::Steady,
                Some(o) => ccx::CcxAnalysis::Transient {
                    dt_s: o.dt_fixed_s.unwrap_or(o.until_s / 1000.0),
                    until_s: o.until_s,
                    stop_at_s: o.stop_at_s,
                },
            },
        );
        roadgrip_state::atomic::write_atomic(&out.join("ccx_heat.inp"), deck.as_bytes())?;
    }
    let solve_started = Instant::now();
    let model = Model::build(&su.mesh, &su.props, &su.source, &su.conditions)?;
    let mut sys = LinearSystem::new(&model)?;
    let (probes, notes) = probes::probes(&su.mesh, &model.cell_volume);
    let mut warnings = su.warnings.clone();
    warnings.extend(notes);
    let t_init = vec![initial; model.n];

    let steady = if model.has_sink() {
        Some(steady::solve(
            &model,
            &mut sys,
            &t_init,
            1.0,
            SteadyOptions::default(),
        )?)
    } else if transient_opts.is_some() {
        warnings.push("no boundary takes heat out: no steady state, no rise times".into());
        None
    } else {
        return Err(Error::Input(
            "no boundary takes heat out (the mesh has none of RIM, CAVITY, TREAD_SURFACE, SIDEWALL_SURFACE with a nonzero coefficient): a steady state does not exist".into(),
        ));
    };
    let steady_avgs: Option<Vec<f64>> = steady.as_ref().map(|s| {
        let te = probes::element_temperatures(&su.mesh, &s.t);
        probes
            .iter()
            .map(|p| probes::average(p, &te, &model.cell_volume))
            .collect()
    });

    let mut history = None;
    let mut rise_times = Vec::new();
    let mut energy = None;
    let mut run_peak: Option<(f64, f64)> = None;
    let (field, rate, sources_on, analysis, outcome, interrupted_at) = match &transient_opts {
        None => {
            let s = steady.clone().expect("a steady state exists here");
            (
                s.t,
                None,
                true,
                roadgrip_state::temperature::Analysis::Steady {
                    newton_iterations: s.iterations,
                },
                RunOutcome::Completed,
                None,
            )
        }
        Some(o) => {
            let mut h = History {
                time_s: Vec::new(),
                columns: probes
                    .iter()
                    .map(|p| (p.name.clone(), Vec::new()))
                    .collect(),
            };
            let mut te = vec![0.0; su.mesh.mesh2d.cells.len()];
            let mut hottest = (f64::NEG_INFINITY, 0.0);
            let progress = Progress::new("tire-heat", ProgressMode::detect(cfg.quiet));
            let mut last = TimeStatus {
                step: 0,
                time_s: 0.0,
                end_s: o.until_s,
                dt_s: 0.0,
            };
            let tr = transient::solve(
                &model,
                &mut sys,
                &t_init,
                o,
                |time, t| {
                    if time > last.time_s {
                        last = TimeStatus {
                            step: last.step + 1,
                            time_s: time,
                            end_s: o.until_s,
                            dt_s: time - last.time_s,
                        };
                        progress.time(&last);
                    }
                    let top = t.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
                    if top > hottest.0 {
                        hottest = (top, time);
                    }
                    h.time_s.push(time);
                    te = probes::element_temperatures(&su.mesh, t);
                    for (p, col) in probes.iter().zip(h.columns.iter_mut()) {
                        col.1.push(probes::average(p, &te, &model.cell_volume));
                    }
                },
                roadgrip_state::interrupt::interrupted,
            )?;
            progress.finish(&format!(
                "transient, {} steps ({} rejected, {} factorisations) to t = {} s",
                tr.steps, tr.rejected, tr.factorisations, tr.end_time_s
            ));
            if let Some(ss) = &steady_avgs {
                rise_times = rise_time(&probes, ss, &h, initial, o.stop_at_s);
            }
            let dt_field: Vec<f64> = tr.t.iter().zip(&t_init).map(|(a, b)| a - b).collect();
            let (e_gen, e_out, e_store) =
                (tr.energy_generated_j, tr.energy_out_j, tr.energy_stored_j);
            let big = e_gen.abs().max(e_out.abs()).max(e_store.abs());
            energy = Some(EnergyBalance {
                generated_j: e_gen,
                boundary_out_j: e_out,
                stored_j: e_store,
                stored_from_field_j: model.storage_rate(&dt_field),
                relative_imbalance: if big > 0.0 {
                    (e_gen - e_out - e_store).abs() / big
                } else {
                    0.0
                },
            });
            history = Some(h);
            run_peak = Some(hottest);
            let outcome = if tr.interrupted {
                RunOutcome::Interrupted {
                    at: format!("t = {} s", tr.end_time_s),
                }
            } else {
                RunOutcome::Completed
            };
            (
                tr.t,
                Some(tr.rate),
                tr.sources_on,
                roadgrip_state::temperature::Analysis::Transient {
                    initial_c: initial,
                    until_s: o.until_s,
                    stop_at_s: o.stop_at_s,
                    steps: tr.steps,
                    rejected_steps: tr.rejected,
                },
                outcome,
                tr.interrupted.then_some(tr.end_time_s),
            )
        }
    };
    let solve_s = solve_started.elapsed().as_secs_f64();
    if let Some(i) = field.iter().position(|t| !t.is_finite()) {
        return Err(Error::NotConverged(format!(
            "the solve gave a non-finite temperature ({} at node {i}); no result is written (are the sources, {} W in all, physical?)",
            field[i], model.source_w
        )));
    }

    // Heat balance at the end.
    let flows = model.boundary_outflow(&field);
    let sources_w = if sources_on { model.source_w } else { 0.0 };
    let boundary_out: f64 = flows.iter().sum();
    let stored = rate.as_ref().map_or(0.0, |r| model.storage_rate(r));
    let big = sources_w.abs().max(boundary_out.abs()).max(stored.abs());
    let imbalance = if big > 0.0 {
        (sources_w - boundary_out - stored).abs() / big
    } else {
        0.0
    };
    let te = probes::element_temperatures(&su.mesh, &field);
    let averages: Vec<RegionAverage> = probes
        .iter()
        .map(|p| RegionAverage {
            name: p.name.clone(),
            definition: p.definition.clone(),
            volume_m3: p.volume_m3,
            temperature_c: probes::average(p, &te, &model.cell_volume),
        })
        .collect();
    let (peak_node, peak_t) = field.iter().enumerate().fold(
        (0, f64::NEG_INFINITY),
        |a, (i, &v)| if v > a.1 { (i, v) } else { a },
    );
    let peak_region = {
        let m = &su.mesh.mesh2d;
        m.cells
            .iter()
            .position(|c| match c {
                roadgrip_state::tire_mesh::Cell2d::Quad(q) => q.contains(&(peak_node as u32)),
                roadgrip_state::tire_mesh::Cell2d::Tri(t) => t.contains(&(peak_node as u32)),
            })
            .map_or(String::new(), |c| {
                su.mesh.regions[m.cell_region[c] as usize].clone()
            })
    };
    let p = su.mesh.mesh2d.nodes[peak_node];
    let doc = Temperature {
        mesh_name: su.mesh.name.clone(),
        mesh_file: std::fs::canonicalize(&cfg.mesh)
            .unwrap_or_else(|_| cfg.mesh.clone())
            .display()
            .to_string(),
        analysis,
        source: su.source.origin.label().to_string(),
        nodal_temperature_c: field,
        element_temperature_c: te,
        averages,
        peak: Peak {
            temperature_c: peak_t,
            node: peak_node as u32,
            r_m: p[0],
            z_m: p[1],
            region: peak_region,
        },
        history,
        rise_times,
        heat_balance: HeatBalance {
            sources_w,
            boundary: model
                .set_names
                .iter()
                .zip(&flows)
                .map(|(s, f)| BoundaryFlow {
                    set: s.clone(),
                    outflow_w: *f,
                })
                .collect(),
            boundary_out_w: boundary_out,
            stored_w: stored,
            relative_imbalance: imbalance,
            energy,
        },
        boundary: su
            .conditions
            .iter()
            .map(|c| AppliedBoundary {
                set: c.set.clone(),
                h_w_m2k: c.h,
                sink_c: c.sink_c,
                emissivity: c.emissivity,
                faces: c.faces.len(),
                note: c.note.clone(),
            })
            .collect(),
        properties: su
            .props
            .iter()
            .map(|p| (p.region.clone(), p.k, p.rho_c, p.source.clone()))
            .collect(),
        warnings,
    };
    report::write_files(
        out,
        &su,
        &doc,
        &model.cell_volume,
        &prov,
        outcome,
        cfg.plots,
    )?;
    let figures = report::Figures {
        probes: &probes,
        steady_averages: steady_avgs.as_deref(),
        run_peak,
        factorisations: sys.factorisations,
        solve_s,
    };
    let s = report::summary(&doc, &su, &model, &figures);
    s.write(&out.join("summary.csv"))?;
    if let Some(t) = interrupted_at {
        return Err(Error::Interrupted(t));
    }
    Ok(s)
}

/// Time for each probe to reach 95 % of its steady rise during the warm-up.
pub(super) fn rise_time(
    probes: &[Probe],
    steady: &[f64],
    h: &History,
    initial: f64,
    stop_at: Option<f64>,
) -> Vec<RiseTime> {
    probes
        .iter()
        .zip(steady)
        .zip(&h.columns)
        .map(|((p, &ss), (_, col))| {
            let rise = ss - initial;
            let target = initial + 0.95 * rise;
            let mut found = None;
            if rise.abs() > 1e-9 {
                for k in 1..col.len() {
                    if stop_at.is_some_and(|s| h.time_s[k] > s * (1.0 + 1e-12)) {
                        break;
                    }
                    let (a, b) = (
                        (col[k - 1] - target) * rise.signum(),
                        (col[k] - target) * rise.signum(),
                    );
                    if a < 0.0 && b >= 0.0 {
                        let f = a / (a - b);
                        found = Some(h.time_s[k - 1] + f * (h.time_s[k] - h.time_s[k - 1]));
                        break;
                    }
                }
            }
            RiseTime {
                name: p.name.clone(),
                steady_c: ss,
                time_to_95_percent_s: found,
            }
        })
        .collect()
}
