//! The `tire-roll transient` stage: read the steady state and what it names (footprint, tire
//! mesh, material) and the texture, build the explicit tire, roll it over the course and write
//! the results ([`super::output`]).

use super::course::Course;
use super::output::{self, Frames, Window};
use super::record::{Record, Sample};
use super::remesh;
use super::start::{centre_history, ring_velocities};
use super::Config;
use crate::stage::Error;
use crate::streamline::Streamlines;
use roadgrip_fem::material::{NeoHooke, Viscoelastic};
use roadgrip_mechanics::contact::{Friction, PenaltyLaw};
use roadgrip_mechanics::explicit::mass::lumped_mass;
use roadgrip_mechanics::explicit::prescribed::fixed_components;
use roadgrip_mechanics::explicit::rebar::Rebar;
use roadgrip_mechanics::explicit::{
    stable_step, Explicit, LoadServo, Motion, Parts, Prescribed, RoadContact, Rubber, Solids,
    StepInputs, Unstable,
};
use roadgrip_mechanics::model::{tributary_areas, Face};
use roadgrip_mechanics::tire::{boundary_faces, TireModel};
use roadgrip_state::footprint::Footprint;
use roadgrip_state::material::Material;
use roadgrip_state::progress::{Progress, ProgressMode, TimeStatus};
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::rolling::Rolling as RollingState;
use roadgrip_state::summary::Summary;
use roadgrip_state::surface::Surface;
use roadgrip_state::tire_mesh::{sets, TireMesh};
use roadgrip_state::{read_document, write_document, Document, InputFile, RunOutcome};
use std::collections::HashSet;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The run's own mesh, when it revolves the steady one again ([`remesh`]).
pub const TRANSIENT_MESH: &str = "transient_mesh.ron";

/// Samples written to `history.csv` per millisecond of simulated time.
const SAMPLES_PER_MS: f64 = 50.0;

/// What the run reads, checked.
pub struct Inputs {
    pub state: RollingState,
    pub footprint: Footprint,
    pub mesh: TireMesh,
    pub mesh_path: PathBuf,
    pub material: Material,
    pub material_path: PathBuf,
    /// The texture (`None`: the smooth road).
    pub surface: Option<Surface>,
}

fn read_inputs(cfg: &Config, prov: &mut ProvenanceBuilder) -> Result<Inputs, Error> {
    let from = &cfg.from;
    let state = read_document::<RollingState>(from)?.payload;
    let context = from.display().to_string();
    state.validate(&context)?;
    prov.input(InputFile::hash(from)?);
    let refuse = |why: String| Err(Error::Input(format!("--from {context}: {why}")));
    if state.transient.is_some() {
        return refuse(
            "a transient state: a transient run starts from a steady one (tire-roll steady)".into(),
        );
    }
    if state.footprint_file.is_empty() || state.material_file.is_empty() {
        return refuse("names no footprint or material file; rerun tire-roll steady".into());
    }
    let dir = from.parent().unwrap_or(Path::new("."));
    let resolve = |p: &str| {
        let p = Path::new(p);
        if p.is_absolute() {
            p.to_path_buf()
        } else {
            dir.join(p)
        }
    };
    let fp_path = resolve(&state.footprint_file);
    let footprint = read_document::<Footprint>(&fp_path)?.payload;
    footprint.validate(&fp_path.display().to_string())?;
    prov.input(InputFile::hash(&fp_path)?);
    let mesh_path = resolve(&state.mesh_file);
    let mesh = read_document::<TireMesh>(&mesh_path)?.payload;
    mesh.validate(&mesh_path.display().to_string())?;
    prov.input(InputFile::hash(&mesh_path)?);
    let material_path = resolve(&state.material_file);
    let material = read_document::<Material>(&material_path)?.payload;
    material.validate(&material_path.display().to_string())?;
    prov.input(InputFile::hash(&material_path)?);
    let surface = match &cfg.surface {
        Some(path) => {
            let surface = read_document::<Surface>(path)?.payload;
            surface.validate(&path.display().to_string())?;
            prov.input(InputFile::hash(path)?);
            Some(surface)
        }
        None => None,
    };
    let n_nodes = mesh.mesh3d.as_ref().map_or(0, |m| m.nodes.len());
    if state.deformed_nodes_m.len() != n_nodes {
        return refuse(format!(
            "{} deformed nodes, but its mesh {} has {n_nodes}",
            state.deformed_nodes_m.len(),
            mesh_path.display()
        ));
    }
    if state.cell_temperature_c.len() != mesh.mesh2d.cells.len() {
        return refuse(format!(
            "{} cell temperatures for the {} cells of its mesh's section",
            state.cell_temperature_c.len(),
            mesh.mesh2d.cells.len()
        ));
    }
    if state.effective_rolling_radius_m.is_none() {
        return refuse("has no free-rolling radius (its free rolling was not solved)".into());
    }
    Ok(Inputs {
        state,
        footprint,
        mesh,
        mesh_path,
        material,
        material_path,
        surface,
    })
}

/// The tread's nodes all round and the faces they close, with each node's area.
fn tread_all_round(tm: &TireModel, mesh: &TireMesh) -> Result<(Vec<u32>, Vec<f64>), Error> {
    let m3 = mesh.mesh3d.as_ref().expect("checked");
    let tread: HashSet<u32> = m3
        .node_set(sets::TREAD_SURFACE)
        .map(|s| s.nodes.iter().copied().collect())
        .ok_or_else(|| Error::Input("the tire mesh has no TREAD_SURFACE node set".into()))?;
    let faces: Vec<Face> = boundary_faces(&tm.model.solids)
        .into_iter()
        .filter(|f| f.nodes().iter().all(|k| tread.contains(k)))
        .collect();
    let mut nodes: Vec<u32> = faces.iter().flat_map(|f| f.nodes().to_vec()).collect();
    nodes.sort_unstable();
    nodes.dedup();
    let areas = tributary_areas(&tm.model.nodes, &faces, &nodes);
    Ok((nodes, areas))
}

/// The deformed nodes of the run's mesh and the tractions (x, y) on the tire at its tread
/// nodes, Pa: where the explicit run starts.
struct RunStart {
    x: Vec<[f64; 3]>,
    tractions: Vec<(u32, [f64; 2])>,
}

/// The run's mesh and its start: the steady state carried onto a revolve fine over the arc
/// the run turns through (`turn_rad`; [`remesh`]), written to `out/transient_mesh.ron` and put into
/// `inp` in place of the steady mesh; or the steady mesh as it is (`--steady-mesh`, a mesh
/// whose fine arc already covers the run, or one that cannot be revolved again).
fn transient_mesh(
    cfg: &Config,
    inp: &mut Inputs,
    prov: &ProvenanceBuilder,
    turn_rad: f64,
    out: &Path,
    say: &impl Fn(String),
) -> Result<RunStart, Error> {
    let st = &inp.state;
    let steady = || RunStart {
        x: st.deformed_nodes_m.clone(),
        tractions: st.contact.iter().map(|c| (c.node, c.shear_pa)).collect(),
    };
    if cfg.steady_mesh {
        return Ok(steady());
    }
    match remesh::resegment(&inp.mesh, &st.deformed_nodes_m, &st.contact, turn_rad) {
        Ok(r) => {
            let path = out.join(TRANSIENT_MESH);
            let planes = r
                .mesh
                .mesh3d
                .as_ref()
                .map_or(0, |m| m.section_angles_rad.len());
            say(format!(
                "the run turns by {:.1} deg: the mesh revolved again with {planes} planes, fine \
                 ({:.2} deg) from {:.1} to {:.1} deg ({})",
                turn_rad.to_degrees(),
                r.d_fine.to_degrees(),
                r.fine_from.to_degrees(),
                r.fine_to.to_degrees(),
                path.display()
            ));
            r.mesh.validate(&path.display().to_string())?;
            let doc = Document::new(r.mesh, prov.finish(RunOutcome::Completed));
            write_document(&path, &doc)?;
            inp.mesh = doc.payload;
            inp.mesh_path = std::fs::canonicalize(&path).unwrap_or(path);
            Ok(RunStart {
                x: r.x,
                tractions: r.tractions,
            })
        }
        Err(remesh::Keep::Covered) => {
            say(format!(
                "the steady mesh's fine arc holds all the run turns through ({:.1} deg)",
                turn_rad.to_degrees()
            ));
            Ok(steady())
        }
        Err(remesh::Keep::NotRevolvable(why)) => {
            say(format!(
                "the steady mesh is rolled as it is ({why}): its fine arc leaves the patch \
                 before the run's {:.0} deg of roll are done",
                turn_rad.to_degrees()
            ));
            Ok(steady())
        }
    }
}

/// Run the stage into `out`.
pub fn run(cfg: &Config, out: &Path) -> Result<Summary, Error> {
    let wall = Instant::now();
    cfg.validate()?;
    let mut prov = ProvenanceBuilder::new("tire-roll transient", env!("CARGO_PKG_VERSION"));
    prov.parameter("slip_ratio", cfg.slip_ratio)
        .parameter("slip_angle_deg", cfg.slip_angle_deg)
        .parameter(
            "mu",
            cfg.mu
                .map_or("the steady state's".into(), |m| m.to_string()),
        )
        .parameter("length_m", cfg.length_m)
        .parameter("settle_m", cfg.settle_m)
        .parameter("stick_stiffness_pa_m", cfg.stick_stiffness_pa_m)
        .parameter("hourglass", cfg.hourglass)
        .parameter("safety", cfg.safety)
        .parameter("servo_time_s", cfg.servo_time_s)
        .parameter("steady_mesh", cfg.steady_mesh);
    let mut inp = read_inputs(cfg, &mut prov)?;
    let _lock = roadgrip_state::lock::OutputLock::acquire(out, "tire-roll transient")?;
    let quiet = cfg.quiet;
    let say = |msg: String| {
        if !quiet {
            eprintln!("tire-roll transient: {msg}");
        }
    };
    let op = inp.state.result.operating.clone();
    let mu = cfg.mu.unwrap_or(op.mu);
    let r_e = inp.state.effective_rolling_radius_m.expect("checked");
    let speed = op.speed_m_s;
    let alpha = cfg.slip_angle_deg.to_radians();
    let omega = (1.0 - cfg.slip_ratio) * speed / r_e;
    let patch_half = inp
        .state
        .contact
        .iter()
        .filter(|c| c.pressure_pa > 0.0)
        .map(|c| c.position_m[0].abs())
        .fold(0.0, f64::max);
    let course = Course::new(cfg.settle_m, cfg.length_m, patch_half, speed * alpha.cos());
    let RunStart { x: x0, tractions } = transient_mesh(
        cfg,
        &mut inp,
        &prov,
        op.omega_rad_s.max(omega) * course.end_s(),
        out,
        &say,
    )?;
    let st = &inp.state;
    let fp = &inp.footprint;
    // the model of the run's mesh, with the steady run's materials
    let tm = TireModel::from_footprint(fp, &inp.mesh, &inp.mesh_path.display().to_string())?;
    let m = &tm.model;
    let rings = Streamlines::new(&m.nodes, m.solids.iter().map(|s| s.nodes()))
        .map_err(|e| Error::Model(e.to_string()))?;
    let material_context = inp.material_path.display().to_string();
    let law = Viscoelastic::from_material(&inp.material, op.temperature_c)
        .map_err(|e| Error::Input(format!("{material_context}: {e}")))?;
    let section = crate::section::section_cells(&inp.mesh)
        .map_err(|e| Error::Input(format!("{}: {e}", inp.mesh_path.display())))?;
    let mut a_t = Vec::with_capacity(section.len());
    for &c in &section {
        a_t.push(
            law.shift_factor(st.cell_temperature_c[c as usize])
                .map_err(|e| Error::Input(format!("{material_context}: {e}")))?,
        );
    }
    let v0 = ring_velocities(&x0, &rings, op.omega_rad_s);
    // the rim: the model's held nodes, spun from the state's rate to the run's
    let mut rim: Vec<u32> = m.fixed.iter().map(|&(d, _)| (d / 3) as u32).collect();
    rim.dedup();
    let settle_s = cfg.settle_m / (speed * alpha.cos());
    let spin = Motion::Spin {
        centre: [0.0; 3],
        omega_start: op.omega_rad_s,
        omega_end: omega,
        ramp_s: 0.5 * settle_s,
    };
    let prescribed = vec![Prescribed::all(rim, spin)];
    let (tread, areas) = tread_all_round(&tm, &inp.mesh)?;
    let z_road = -st.result.loaded_radius_m;
    let road = match (&inp.surface, &cfg.surface) {
        (Some(s), Some(path)) => course.road(s, z_road, &path.display().to_string())?,
        _ => roadgrip_mechanics::road::Road::Plane { z0_m: z_road },
    };
    let friction = Friction {
        mu,
        stick_penalty_pa_m: cfg.stick_stiffness_pa_m,
    };
    let mut contact = RoadContact::new(
        tread,
        areas,
        PenaltyLaw {
            penalty_pa_m: fp.contact_penalty_pa_m,
            smoothing_m: fp.contact_smoothing_m,
        },
        Some(friction),
        road,
    );
    contact.road_velocity = [-speed * alpha.cos(), -speed * alpha.sin()];
    // the tractions of the steady state as the stick springs' start (the belt starts twisted
    // by the force it carries)
    let index: std::collections::HashMap<u32, usize> = contact
        .nodes
        .iter()
        .enumerate()
        .map(|(i, &n)| (n, i))
        .collect();
    for (node, shear) in &tractions {
        if let Some(&i) = index.get(node) {
            contact.state[i].traction_pa = [-shear[0], -shear[1], 0.0];
        }
    }
    // the servo's damping: the footprint's secant vertical stiffness times the time constant
    let k_z = fp.result.load_n / fp.result.deflection_m;
    contact.servo = Some(LoadServo {
        load_n: op.load_n,
        damping_n_s_m: k_z * cfg.servo_time_s,
    });
    let mass = lumped_mass(&m.nodes, &m.solids, inp.material.density_kg_m3.value);
    let mut solids = Solids::new(
        &m.nodes,
        &m.solids,
        Rubber::Elastic(NeoHooke {
            g: law.g0,
            k: law.k,
        }),
        cfg.hourglass,
    )
    .map_err(|(e, d)| Error::Model(format!("element {e}: {d}")))?;
    let (mask, _) = fixed_components(m.nodes.len(), &prescribed);
    let step = stable_step(
        &solids,
        law.k - 2.0 * law.g0 / 3.0,
        law.g0,
        &StepInputs {
            x: &x0,
            reference: &m.nodes,
            membranes: &m.membranes,
            layers: &m.layers,
            fibre_reference: m.fibre_reference,
            contact: Some((
                &contact.nodes,
                &contact.areas,
                fp.contact_penalty_pa_m + cfg.stick_stiffness_pa_m,
            )),
            mass: &mass,
            fixed_mask: &mask,
        },
        cfg.safety,
    )
    .map_err(|e| Error::Model(e.to_string()))?;
    let dt = step.dt_s;
    solids.set_rubber(Rubber::viscoelastic(&law, dt, &a_t));
    let history = centre_history(&law, &a_t, op.omega_rad_s, &solids, &m.nodes, &x0, &rings);
    solids.history_mut().copy_from_slice(&history);
    let parts = Parts {
        reference: m.nodes.clone(),
        mass,
        solids,
        rebar: Rebar::new(&m.nodes, &m.membranes, &m.layers, m.fibre_reference),
        faces: m.pressure_faces.clone(),
        pressure_pa: fp.inflation_pa,
        body_acceleration: [0.0; 3],
        contact: Some(contact),
        prescribed,
    };
    let mut ex = Explicit::new(parts, x0, v0, dt).map_err(|e| Error::Model(e.to_string()))?;
    let end_s = course.end_s();
    let n_elements = m.solids.len();
    say(format!(
        "{} elements, {} cords, {} contact nodes; step {:.3e} s ({:.2} of the bound {:.3e} s set \
         at node {}), {} steps to {:.2} ms",
        n_elements,
        m.membranes.len(),
        ex.parts.contact.as_ref().map_or(0, |c| c.nodes.len()),
        dt,
        cfg.safety,
        step.critical_s,
        step.node,
        (end_s / dt).ceil(),
        end_s * 1e3
    ));
    let window = Window::new(course.averaging_s());
    let sample_every = ((1e-3 / SAMPLES_PER_MS / dt).round() as usize).max(1);
    let mut frames = Frames::new(out, cfg.frames, window.span_s);
    let mut record = Record::default();
    let mut window = window;
    let progress = Progress::new("tire-roll transient", ProgressMode::detect(quiet));
    let loop_start = Instant::now();
    let mut worst_error = 0.0f64;
    let mut worst_hourglass = 0.0f64;
    let mut stopped: Option<(String, RunOutcome)> = None;
    while ex.t < end_s {
        if let Err(e) = ex.step() {
            let what = match &e {
                Unstable::Inverted(i) => format!("element {} inverted", i.element),
                Unstable::NonFinite { node } => format!("node {node} left the finite numbers"),
            };
            let msg = format!(
                "unstable at step {}, t = {:.4e} s: {what}; energies {:?}",
                ex.steps, ex.t, ex.energy
            );
            stopped = Some((msg.clone(), RunOutcome::Failed { message: msg }));
            break;
        }
        let err = ex.energy_error();
        worst_error = worst_error.max(err.abs());
        if ex.energy.internal > 0.0 {
            worst_hourglass = worst_hourglass.max(ex.energy.hourglass / ex.energy.internal);
        }
        window.observe(&ex);
        if ex.steps.is_multiple_of(sample_every) {
            record.samples.push(sample(&ex, err));
            frames.observe(&ex, m, window.start_s())?;
        }
        if err.abs() > cfg.max_energy_error && ex.steps > 100 {
            let msg = format!(
                "energy error {err:.3e} beyond {:.3e} at step {}, t = {:.4e} s (the run is \
                 unstable or its step too long): energies {:?}",
                cfg.max_energy_error, ex.steps, ex.t, ex.energy
            );
            stopped = Some((msg.clone(), RunOutcome::Failed { message: msg }));
            break;
        }
        if ex.steps.is_multiple_of(64) {
            if roadgrip_state::interrupt::interrupted() {
                let at = format!("step {}, t = {:.4e} s", ex.steps, ex.t);
                stopped = Some((
                    format!("interrupted at {at}"),
                    RunOutcome::Interrupted { at },
                ));
                break;
            }
            progress.time(&TimeStatus {
                step: ex.steps as u64,
                time_s: ex.t,
                end_s,
                dt_s: dt,
            });
        }
    }
    let loop_s = loop_start.elapsed().as_secs_f64();
    let updates_per_s = (n_elements * ex.steps) as f64 / loop_s.max(1e-9);
    progress.finish(&format!(
        "{} steps in {:.1} s ({:.2e} element-updates/s)",
        ex.steps, loop_s, updates_per_s
    ));
    let run = output::Run {
        cfg,
        inputs: &inp,
        model: m,
        explicit: &ex,
        record: &record,
        window: &window,
        frames: &frames,
        rings: &rings,
        section: &section,
        omega,
        mu,
        worst_energy_error: worst_error,
        hourglass_fraction: worst_hourglass,
        element_updates_per_s: updates_per_s,
        wall: &wall,
    };
    match stopped {
        None => output::write_all(out, &run, prov.finish(RunOutcome::Completed)),
        Some((what, outcome)) => {
            let interrupted = matches!(outcome, RunOutcome::Interrupted { .. });
            output::write_all(out, &run, prov.finish(outcome))?;
            let state = out.join("rolling.ron").display().to_string();
            Err(if interrupted {
                Error::Interrupted(state)
            } else {
                Error::Solve { what, state }
            })
        }
    }
}

/// The sample of the step just taken.
fn sample(ex: &Explicit<'_>, energy_error: f64) -> Sample {
    let c = ex.parts.contact.as_ref().expect("the tire has a road");
    let r = c.last;
    Sample {
        t_s: ex.energy_t,
        x_m: -c.w[0],
        force_n: r.force,
        moment_nm: r.moment,
        hysteretic_n: r.normal[0],
        interface_n: r.tangential[0],
        axle_torque_nm: ex.reactions.first().map_or(0.0, |x| x.moment[1]),
        energy: ex.energy,
        energy_error,
        road_z_m: c.road.z0_m() + c.w[2],
        touching: r.touching,
        sliding: r.sliding,
        traction_over_pressure: r.traction_over_pressure,
    }
}
