//! The command line of `tire-heat` (and `roadgrip tire-heat`), and the run it drives:
//! read the mesh, sources and properties, set up the model, solve, write the files.

use crate::boundary::{self, Coefficients, Environment, DEFAULT_CONTACT_LENGTH_M};
use crate::model::{cell_volumes, Model};
use crate::probes::{self, Probe};
use crate::properties::{self, parse_override, MaterialTable};
use crate::steady::{self, LinearSystem, SteadyOptions};
use crate::transient::{self, TransientOptions};
use crate::{ccx, output, sources, Error, ABSOLUTE_ZERO_C};
use clap::Parser;
use roadgrip_state::atomic::create_dir;
use roadgrip_state::heat_source::HeatSource;
use roadgrip_state::material::Material;
use roadgrip_state::operating::{Operating, CONTAINED_AIR_RISE_K};
use roadgrip_state::progress::{Progress, ProgressMode, TimeStatus};
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::summary::Summary;
use roadgrip_state::temperature::{
    AppliedBoundary, BoundaryFlow, EnergyBalance, HeatBalance, History, Peak, RegionAverage,
    RiseTime, Temperature,
};
use roadgrip_state::tire_mesh::TireMesh;
use roadgrip_state::units::{parse_quantity, Dimension};
use roadgrip_state::{
    read_document, write_document, Document, InputFile, RunOutcome, StateError, StateKind,
};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Axisymmetric heat transfer of the tire cross-section (thesis 4.2.3, Table 4.1): steady,
/// or a transient warm-up with the sources switched off after --stop-at (cool-down).
#[derive(Parser, Debug, Clone, Default)]
#[command(name = "tire-heat", version)]
pub struct Args {
    /// The tire mesh (tire_mesh.ron of tire-mesh, also of `tire-mesh import MODEL.inp`).
    #[arg(long)]
    pub mesh: PathBuf,
    /// Heat sources: a heat-source state file (from the dissipation stage).
    #[arg(long, conflicts_with = "region_source")]
    pub source: Option<PathBuf>,
    /// Prescribed sources per region, W/m^3: REGION=W_PER_M3,... (the files say `prescribed`).
    #[arg(long)]
    pub region_source: Option<String>,
    /// Operating condition file (operating.ron): ambient, pavement and contained-air
    /// temperatures and speed, unless given by the options below.
    #[arg(long)]
    pub operating: Option<PathBuf>,
    /// Ambient air temperature (default 20C).
    #[arg(long)]
    pub ambient: Option<String>,
    /// Pavement temperature (default 25C, the thesis' standard case).
    #[arg(long)]
    pub pavement: Option<String>,
    /// Contained-air temperature (default ambient + 15 C).
    #[arg(long)]
    pub air: Option<String>,
    /// Rim temperature (default: the contained air).
    #[arg(long)]
    pub rim: Option<String>,
    /// Speed (70km/h, 19.4m/s; a bare number is m/s); default 70km/h.
    #[arg(long)]
    pub speed: Option<String>,
    /// Tread rubber material state (material.ron of prony-fit): its k, rho and c.
    #[arg(long)]
    pub material: Option<PathBuf>,
    /// Compound table replacing the embedded data/thermal/materials.ron.
    #[arg(long)]
    pub materials: Option<PathBuf>,
    /// Transient run (warm-up from --initial, cool-down after --stop-at).
    #[arg(long)]
    pub transient: bool,
    /// End time of the transient (default 2500s).
    #[arg(long, requires = "transient")]
    pub until: Option<String>,
    /// Time after which the sources are off.
    #[arg(long, requires = "transient")]
    pub stop_at: Option<String>,
    /// Uniform initial temperature of the transient (default: ambient).
    #[arg(long, requires = "transient")]
    pub initial: Option<String>,
    /// Fixed time step (no adaptivity).
    #[arg(long, requires = "transient")]
    pub dt: Option<String>,
    /// Local error tolerance per time step, K (default 0.01).
    #[arg(long, requires = "transient")]
    pub tolerance: Option<f64>,
    /// No progress of the transient on stderr (otherwise a live line in a terminal, one line
    /// in a log).
    #[arg(long)]
    pub quiet: bool,
    /// Override a film coefficient, W/(m^2 K): TREAD_SURFACE (tread to air),
    /// SIDEWALL_SURFACE, RIM, CAVITY, CONTACT (tread to pavement). Repeatable.
    #[arg(long = "h")]
    pub h: Vec<String>,
    /// Emissivity of the tread and sidewall (default 0.95, black rubber).
    #[arg(long)]
    pub emissivity: Option<f64>,
    /// Share of the revolution the tread spends on the pavement (default: contact length /
    /// circumference; 0 means the tread sees only air).
    #[arg(long)]
    pub contact_fraction: Option<f64>,
    /// Footprint length for the default contact share (default 160mm).
    #[arg(long)]
    pub contact_length: Option<String>,
    /// Override a region's conductivity, W/(m K): REGION=VALUE. Repeatable.
    #[arg(long = "k")]
    pub k: Vec<String>,
    /// Override a region's volumetric heat capacity, J/(m^3 K): REGION=VALUE. Repeatable.
    #[arg(long = "rho-c")]
    pub rho_c: Vec<String>,
    /// Also write the same problem as a CalculiX deck (ccx_heat.inp) for cross-checking (a
    /// transient with --dt steps, or 1000 steps, in ccx's backward Euler).
    #[arg(long)]
    pub write_ccx: bool,
    /// Skip the pictures.
    #[arg(long)]
    pub no_plots: bool,
    /// Output directory.
    #[arg(long)]
    pub out: PathBuf,
}

/// Everything set up and checked, before any solve.
pub struct Setup {
    pub mesh: TireMesh,
    pub props: Vec<properties::RegionProperties>,
    pub source: HeatSource,
    pub conditions: Vec<boundary::Condition>,
    pub env: Environment,
    pub coefficients: Coefficients,
    pub warnings: Vec<String>,
}

fn temperature(opt: &Option<String>, what: &str, default: f64) -> Result<f64, Error> {
    let t = match opt {
        Some(s) => parse_quantity(s, Dimension::TemperatureC)
            .map_err(|e| Error::Input(format!("{what}: {e}")))?,
        None => default,
    };
    if !(t > ABSOLUTE_ZERO_C && t.is_finite()) {
        return Err(Error::Input(format!(
            "{what} {t} C is below absolute zero (-273.15 C)"
        )));
    }
    Ok(t)
}

fn quantity(opt: &Option<String>, what: &str, dim: Dimension) -> Result<Option<f64>, Error> {
    opt.as_ref()
        .map(|s| parse_quantity(s, dim).map_err(|e| Error::Input(format!("{what}: {e}"))))
        .transpose()
}

/// Read and check every input (physically impossible values are refused here).
pub fn setup(args: &Args, prov: &mut ProvenanceBuilder) -> Result<Setup, Error> {
    let mesh = read_document::<TireMesh>(&args.mesh)?.payload;
    prov.input(InputFile::hash(&args.mesh)?);
    mesh.validate(&args.mesh.display().to_string())?;
    if mesh.mesh2d.cells.is_empty() {
        return Err(StateError::invalid(
            args.mesh.display().to_string(),
            "mesh2d.cells",
            "is empty; the thermal stage needs the 2D cross-section",
        )
        .into());
    }
    let op: Option<Operating> = match &args.operating {
        Some(p) => {
            prov.input(InputFile::hash(p)?);
            Some(read_document::<Operating>(p)?.payload)
        }
        None => None,
    };
    let ambient = temperature(
        &args.ambient,
        "--ambient",
        op.as_ref().map_or(20.0, |o| o.ambient_c),
    )?;
    let pavement = temperature(
        &args.pavement,
        "--pavement",
        op.as_ref().map_or(25.0, |o| o.pavement_c),
    )?;
    let air = temperature(
        &args.air,
        "--air",
        op.as_ref()
            .map_or(ambient + CONTAINED_AIR_RISE_K, |o| o.contained_air()),
    )?;
    let rim = temperature(&args.rim, "--rim", air)?;
    let speed = quantity(&args.speed, "--speed", Dimension::Speed)?
        .unwrap_or(op.as_ref().map_or(70.0 / 3.6, |o| o.speed_m_s));
    let env = Environment {
        ambient_c: ambient,
        pavement_c: pavement,
        air_c: air,
        rim_c: rim,
        speed_m_s: speed,
    };

    let table = match &args.materials {
        Some(p) => {
            prov.input(InputFile::hash(p)?);
            properties::read_table(p)?
        }
        None => MaterialTable::embedded(),
    };
    let material: Option<Material> = match &args.material {
        Some(p) => {
            prov.input(InputFile::hash(p)?);
            Some(read_document::<Material>(p)?.payload)
        }
        None => None,
    };
    let material_path = args.material.as_ref().map(|p| p.display().to_string());
    let k_over = args
        .k
        .iter()
        .map(|s| parse_override(s, "--k"))
        .collect::<Result<Vec<_>, _>>()?;
    let rc_over = args
        .rho_c
        .iter()
        .map(|s| parse_override(s, "--rho-c"))
        .collect::<Result<Vec<_>, _>>()?;
    let (props, mut warnings) = properties::resolve(
        &mesh,
        &table,
        material.as_ref().zip(material_path.as_deref()),
        &k_over,
        &rc_over,
    )?;

    let volumes = cell_volumes(&mesh)?;
    let source = match (&args.source, &args.region_source) {
        (Some(p), _) => {
            prov.input(InputFile::hash(p)?);
            sources::read(p, &mesh)?
        }
        (None, Some(list)) => {
            let rates = sources::parse_region_rates(list, &mesh)?;
            let s = sources::prescribed(&mesh, &rates, &volumes);
            s.check("--region-source")?;
            s
        }
        (None, None) => {
            return Err(Error::Input(
                "no heat sources: give --source SOURCE.ron (a heat-source state) or --region-source REGION=W_PER_M3,...".into(),
            ))
        }
    };

    let (fraction, note) = match args.contact_fraction {
        Some(f) => (f, "given by --contact-fraction".to_string()),
        None => {
            let len = quantity(&args.contact_length, "--contact-length", Dimension::Length)?
                .unwrap_or(DEFAULT_CONTACT_LENGTH_M);
            if len.is_nan() || len < 0.0 {
                return Err(Error::Input(format!(
                    "--contact-length {len} m must be >= 0"
                )));
            }
            match boundary::contact_fraction_from_length(&mesh, len) {
                Some(f) => (
                    f,
                    format!("contact length {} mm / tread circumference", len * 1e3),
                ),
                None => (0.0, "no tread surface".to_string()),
            }
        }
    };
    let h_over = args
        .h
        .iter()
        .map(|s| parse_override(s, "--h"))
        .collect::<Result<Vec<_>, _>>()?;
    let coefficients = Coefficients::new(
        speed,
        args.emissivity.unwrap_or(boundary::EMISSIVITY_RUBBER),
        fraction,
        note,
        &h_over,
    )?;
    let (conditions, w) = coefficients.conditions(&mesh, &env);
    warnings.extend(w);
    for (name, value) in [
        ("ambient_c", ambient),
        ("pavement_c", pavement),
        ("contained_air_c", air),
        ("rim_c", rim),
        ("speed_m_s", speed),
        ("contact_fraction", fraction),
        ("emissivity", coefficients.emissivity),
    ] {
        prov.parameter(name, value);
    }
    Ok(Setup {
        mesh,
        props,
        source,
        conditions,
        env,
        coefficients,
        warnings,
    })
}

/// Run the stage: solve, write every file into `args.out`, return the summary.
pub fn run(args: &Args) -> Result<Summary, Error> {
    let mut prov = ProvenanceBuilder::new("tire-heat", env!("CARGO_PKG_VERSION"));
    let _lock = roadgrip_state::lock::OutputLock::acquire(&args.out, "tire-heat")?;
    let su = setup(args, &mut prov)?;
    for w in &su.warnings {
        eprintln!("tire-heat: warning: {w}");
    }
    let transient_opts = if args.transient {
        let until = quantity(&args.until, "--until", Dimension::Time)?.unwrap_or(2500.0);
        let stop = quantity(&args.stop_at, "--stop-at", Dimension::Time)?;
        let mut o = TransientOptions::new(until, stop);
        if let Some(tol) = args.tolerance {
            o.tolerance_k = tol;
        }
        o.dt_fixed_s = quantity(&args.dt, "--dt", Dimension::Time)?;
        o.validate()?;
        prov.parameter("until_s", until);
        prov.parameter("stop_at_s", stop.map_or("none".into(), |s| s.to_string()));
        Some(o)
    } else {
        None
    };
    let initial = temperature(&args.initial, "--initial", su.env.ambient_c)?;
    let out = &args.out;
    create_dir(out)?;
    if args.write_ccx {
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
            let progress = Progress::new("tire-heat", ProgressMode::detect(args.quiet));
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
        analysis: analysis.clone(),
        source: su.source.origin.label().to_string(),
        nodal_temperature_c: field.clone(),
        element_temperature_c: te.clone(),
        averages: averages.clone(),
        peak: Peak {
            temperature_c: peak_t,
            node: peak_node as u32,
            r_m: p[0],
            z_m: p[1],
            region: peak_region.clone(),
        },
        history: history.clone(),
        rise_times: rise_times.clone(),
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
            energy: energy.clone(),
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
        warnings: warnings.clone(),
    };
    // The prescribed sources are written with the result they produced (same outcome), never
    // before the solve: a failed run leaves no heat_source.ron claiming to be complete.
    if matches!(
        su.source.origin,
        roadgrip_state::heat_source::SourceOrigin::Prescribed { .. }
    ) {
        write_document(
            &out.join("heat_source.ron"),
            &Document::new(su.source.clone(), prov.finish(outcome.clone())),
        )?;
    }
    write_document(
        &out.join("temperature.ron"),
        &Document::new(doc.clone(), prov.finish(outcome)),
    )?;
    output::nodal_csv(&out.join("nodal_temperature.csv"), &su.mesh, &field)?;
    output::element_csv(
        &out.join("element_temperature.csv"),
        &su.mesh,
        &te,
        &model.cell_volume,
    )?;
    output::vtu(&out.join("temperature.vtu"), &su.mesh, &doc)?;
    if let Some(h) = &history {
        output::history_csv(&out.join("history.csv"), h)?;
    }
    if !args.no_plots {
        let title = match &analysis {
            roadgrip_state::temperature::Analysis::Steady { .. } => {
                "Steady temperature (C)".to_string()
            }
            roadgrip_state::temperature::Analysis::Transient { until_s, .. } => {
                format!("Temperature at t = {until_s} s (C)")
            }
        };
        output::field_plot(&out.join("temperature_field"), &su.mesh, &field, &title)?;
        if let Some(h) = &history {
            output::history_plot(&out.join("history"), h, "Average temperatures")?;
        }
    }

    let mut s = Summary::new();
    s.text("source", su.source.origin.label(), "-");
    s.text(
        "analysis",
        if transient_opts.is_some() {
            "transient"
        } else {
            "steady"
        },
        "-",
    );
    s.num("nodes", model.n as f64, "-");
    s.num("elements", su.mesh.mesh2d.cells.len() as f64, "-");
    s.num("heat_generated", model.source_w, "W");
    s.num("sources_at_end", sources_w, "W");
    s.num("boundary_out", boundary_out, "W");
    for (name, f) in model.set_names.iter().zip(&flows) {
        s.num(&format!("boundary_out_{name}"), *f, "W");
    }
    s.num("stored", stored, "W");
    s.num("relative_imbalance", imbalance, "-");
    if let Some(e) = &energy {
        s.num("energy_generated", e.generated_j, "J");
        s.num("energy_boundary_out", e.boundary_out_j, "J");
        s.num("energy_stored", e.stored_j, "J");
        s.num("energy_stored_from_field", e.stored_from_field_j, "J");
        s.num("energy_relative_imbalance", e.relative_imbalance, "-");
    }
    s.num("peak_temperature", peak_t, "C");
    s.num("peak_r", p[0] * 1e3, "mm");
    s.num("peak_z", p[1] * 1e3, "mm");
    s.text("peak_region", &peak_region, "-");
    for a in &averages {
        s.num(&format!("avg_{}", a.name), a.temperature_c, "C");
    }
    if let Some(ss) = &steady_avgs {
        if transient_opts.is_some() {
            for (pr, v) in probes.iter().zip(ss) {
                s.num(&format!("steady_avg_{}", pr.name), *v, "C");
            }
        }
    }
    for r in &rise_times {
        match r.time_to_95_percent_s {
            Some(t) => s.num(&format!("time_to_95_{}", r.name), t, "s"),
            None => s.text(&format!("time_to_95_{}", r.name), "not reached", "s"),
        };
    }
    if let Some((t, at)) = run_peak {
        s.num("peak_temperature_over_run", t, "C");
        s.num("peak_temperature_over_run_time", at, "s");
    }
    if let roadgrip_state::temperature::Analysis::Transient {
        steps,
        rejected_steps,
        ..
    } = &analysis
    {
        s.num("steps", *steps as f64, "-");
        s.num("rejected_steps", *rejected_steps as f64, "-");
    }
    s.num("factorisations", sys.factorisations as f64, "-");
    s.num("contact_fraction", su.coefficients.contact_fraction, "-");
    s.num("h_tread_air", su.coefficients.tread_air, "W/(m^2 K)");
    s.num("solve_time", solve_s, "s");
    s.write(&out.join("summary.csv"))?;
    if let Some(t) = interrupted_at {
        return Err(Error::Interrupted(t));
    }
    Ok(s)
}

/// Time for each probe to reach 95 % of its steady rise during the warm-up.
fn rise_time(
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

/// The chain step of `roadgrip run`: the tire-mesh (and, when present, the prony-fit material)
/// outputs from the sibling directories of `out` in the run directory, the scenario's operating
/// condition, and prescribed sources (until the dissipation stage exists): the rolling-loss
/// power C_rr F_z v split over the regions ([`sources::rolling_loss_rates`]).
pub fn chain_step(out: &Path, op: &Operating) -> Result<Summary, Error> {
    let run_dir = out.parent().unwrap_or(Path::new("."));
    let mesh_path = run_dir.join("tire-mesh").join("tire_mesh.ron");
    if !mesh_path.exists() {
        return Err(Error::Input(format!(
            "tire-heat needs the cross-section mesh {} written by the tire-mesh stage, which has not run in this chain",
            mesh_path.display()
        )));
    }
    let material = Some(run_dir.join("prony-fit").join("material.ron")).filter(|p| p.exists());
    let mesh = read_document::<TireMesh>(&mesh_path)?.payload;
    let volumes = cell_volumes(&mesh)?;
    let power = sources::ROLLING_RESISTANCE_COEFFICIENT * op.load_n * op.speed_m_s;
    let rates = sources::rolling_loss_rates(&mesh, &volumes, power);
    let list = rates
        .iter()
        .map(|(r, q)| format!("{r}={q}"))
        .collect::<Vec<_>>()
        .join(",");
    let c = |t: f64| format!("{t}C");
    let args = Args {
        mesh: mesh_path,
        region_source: Some(list),
        material,
        ambient: Some(c(op.ambient_c)),
        pavement: Some(c(op.pavement_c)),
        air: Some(c(op.contained_air())),
        speed: Some(format!("{}m/s", op.speed_m_s)),
        no_plots: false,
        out: out.to_path_buf(),
        ..Default::default()
    };
    let mut s = run(&args)?;
    s.num("prescribed_rolling_loss", power, "W");
    Ok(s)
}
