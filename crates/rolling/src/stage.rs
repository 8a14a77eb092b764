//! The `tire-roll steady` stage: a typed [`Config`] (SI numbers, paths) and one [`run`] that
//! reads the footprint (and the tire mesh it names), the rubber's material and optionally a
//! temperature field, rolls the tire at the operating points and writes the results.
//!
//! Order of the points: free rolling first (the spin at which the axle torque vanishes, which
//! defines R_e = V / omega_free), then the slip ratios at alpha = 0 (omega = omega_free (1 -
//! kappa)), then the slip angles at free-rolling spin, each continued from the last solution.

use crate::drive::Drive;
use crate::newton_krylov::{self, Report};
use crate::problem::{Rolling, Rubber};
use crate::steady::{figures, free_rolling, move_point, roll_up, PointFigures, Solver};
use roadgrip_fem::material::{NeoHooke, Viscoelastic};
use roadgrip_mechanics::tire::TireModel;
use roadgrip_state::footprint::Footprint;
use roadgrip_state::material::Material;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::rolling::{OperatingPoint, PointResult, Rolling as RollingState};
use roadgrip_state::summary::Summary;
use roadgrip_state::temperature::Temperature;
use roadgrip_state::tire_mesh::TireMesh;
use roadgrip_state::{read_document, write_document, Document, InputFile, RunOutcome, StateError};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The temperature of the rubber.
#[derive(Debug, Clone, PartialEq)]
pub enum RubberTemperature {
    /// The footprint's temperature.
    Footprint,
    /// One temperature, degC.
    Uniform(f64),
    /// Per cross-section cell, from a `temperature` state (tire-heat).
    Field(PathBuf),
    /// Per cell of the section of the tire mesh `mesh` (the thermal stage's), degC.
    Cells { mesh: PathBuf, cells_c: Vec<f64> },
}

/// Everything a steady-rolling run needs (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    pub footprint: PathBuf,
    pub material: PathBuf,
    pub speed_m_s: f64,
    pub mu: f64,
    pub slip_ratios: Vec<f64>,
    pub slip_angles_deg: Vec<f64>,
    pub temperature: RubberTemperature,
    /// Tangential stick penalty per unit area, Pa/m.
    pub stick_stiffness_pa_m: f64,
    /// Roll the rubber elastic (its long-term modulus, no dashpots): a check of the mechanics.
    pub elastic: bool,
    /// A free-rolling state of this footprint's tire (`rolling.ron` whose last point is free
    /// rolling) to start from instead of rolling up from the footprint: the thermo-mechanical
    /// loop's later passes, whose rubber differs from the pass before only by its temperature.
    pub start: Option<PathBuf>,
    pub options: newton_krylov::Options,
    pub quiet: bool,
    /// Draw the plots (a study's cases skip them).
    pub plots: bool,
}

impl Config {
    /// A free-rolling run at `speed_m_s` with interface friction `mu`.
    pub fn new(footprint: PathBuf, material: PathBuf, speed_m_s: f64, mu: f64) -> Self {
        Config {
            footprint,
            material,
            speed_m_s,
            mu,
            slip_ratios: vec![],
            slip_angles_deg: vec![],
            temperature: RubberTemperature::Footprint,
            stick_stiffness_pa_m: DEFAULT_STICK_STIFFNESS_PA_M,
            elastic: false,
            start: None,
            options: newton_krylov::Options::default(),
            quiet: false,
            plots: true,
        }
    }

    /// Refuse impossible inputs before any work.
    pub fn validate(&self) -> Result<(), Error> {
        let bad = |field: &str, msg: String| Err(Error::Input(format!("{field}: {msg}")));
        if !(self.speed_m_s > 0.0 && self.speed_m_s.is_finite()) {
            return bad(
                "--speed",
                format!("{} m/s: the speed must be > 0", self.speed_m_s),
            );
        }
        if !(self.mu >= 0.0 && self.mu.is_finite()) {
            return bad(
                "--mu",
                format!("{}: the friction coefficient must be >= 0", self.mu),
            );
        }
        if self.mu == 0.0 && !self.elastic {
            return bad(
                "--mu",
                "0: on a frictionless road the road takes no longitudinal force, so the \
                 dashpots' power can come only from the axle and the torque never vanishes \
                 (no free rolling); give mu > 0, or --elastic for the frictionless check"
                    .into(),
            );
        }
        if let Some(k) = self
            .slip_ratios
            .iter()
            .find(|k| !(-1.0..=1.0).contains(*k) || k.abs() >= 1.0 - 1e-9)
        {
            return bad(
                "--slip-ratios",
                format!(
                    "{k}: a slip ratio lies in (-1, 1) (1 is a locked wheel, which does not roll)"
                ),
            );
        }
        if let Some(a) = self
            .slip_angles_deg
            .iter()
            .find(|a| a.is_nan() || a.abs() > 45.0)
        {
            return bad(
                "--slip-angles",
                format!("{a} deg: a slip angle lies within +-45 deg"),
            );
        }
        if !(self.stick_stiffness_pa_m > 0.0 && self.stick_stiffness_pa_m.is_finite()) {
            return bad("--stick-stiffness", "must be > 0 Pa/m".into());
        }
        if let RubberTemperature::Uniform(t) = self.temperature {
            if !(t > -273.15 && t < 300.0) {
                return bad(
                    "--temperature",
                    format!("{t} C is not a rubber temperature"),
                );
            }
        }
        Ok(())
    }
}

/// Default stick penalty: ten times the shear stiffness G/h of a 10 mm tread of 1 MPa rubber,
/// so the elastic stick adds a tenth to the tread's own compliance (0.2 mm of elastic slip at
/// mu p = 200 kPa).
pub const DEFAULT_STICK_STIFFNESS_PA_M: f64 = 1.0e9;

#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error(transparent)]
    State(#[from] StateError),
    #[error("{0}")]
    Input(String),
    #[error("{0}")]
    Model(String),
    #[error("{what}; the rolling state records the failure in {state}")]
    Solve { what: String, state: String },
    #[error("interrupted; the rolling state records it in {0}")]
    Interrupted(String),
}

/// The rolling model's inputs, read and checked.
struct Inputs {
    footprint: Footprint,
    mesh: TireMesh,
    mesh_path: PathBuf,
    material: Material,
    /// Temperature per 3D element and per cross-section cell, degC.
    element_temperature_c: Vec<f64>,
    cell_temperature_c: Vec<f64>,
    /// The footprint and material files, absolute.
    footprint_path: PathBuf,
    material_path: PathBuf,
    warnings: Vec<String>,
}

fn read_inputs(cfg: &Config, prov: &mut ProvenanceBuilder) -> Result<Inputs, Error> {
    let fp: Document<Footprint> = read_document(&cfg.footprint)?;
    fp.payload.validate(&cfg.footprint.display().to_string())?;
    prov.input(InputFile::hash(&cfg.footprint)?);
    let dir = cfg.footprint.parent().unwrap_or(Path::new("."));
    let mesh_file = fp.payload.mesh_file.as_deref().ok_or_else(|| {
        Error::Input(format!(
            "{}: the footprint names no tire mesh (mesh_file): made by a tire-static before \
             version 2 of the footprint state; rerun tire-static",
            cfg.footprint.display()
        ))
    })?;
    // absolute, so the rolling state names it wherever it is read from
    let mesh_path = std::fs::canonicalize(dir.join(mesh_file)).unwrap_or(dir.join(mesh_file));
    let mesh: Document<TireMesh> = read_document(&mesh_path)?;
    mesh.payload.validate(&mesh_path.display().to_string())?;
    prov.input(InputFile::hash(&mesh_path)?);
    let mat: Document<Material> = read_document(&cfg.material)?;
    mat.payload.validate(&cfg.material.display().to_string())?;
    prov.input(InputFile::hash(&cfg.material)?);
    let m3 = mesh.payload.mesh3d.as_ref().ok_or_else(|| {
        Error::Input(format!(
            "{}: the tire mesh has no 3D mesh",
            mesh_path.display()
        ))
    })?;
    if fp.payload.deformed_nodes_m.len() != m3.nodes.len() {
        return Err(Error::Input(format!(
            "{}: {} deformed nodes, but its mesh {} has {}: a footprint of another mesh",
            cfg.footprint.display(),
            fp.payload.deformed_nodes_m.len(),
            mesh_path.display(),
            m3.nodes.len()
        )));
    }
    if fp.payload.tire != mesh.payload.name {
        return Err(Error::Input(format!(
            "{}: the footprint is of tire '{}' but its mesh is of '{}'",
            cfg.footprint.display(),
            fp.payload.tire,
            mesh.payload.name
        )));
    }
    let mut warnings = Vec::new();
    let t_fp = fp.payload.temperature_c;
    let g_fp = fp.payload.rubber_shear_modulus_pa;
    let g_mat = mat.payload.g_inf_pa;
    if (g_mat - g_fp).abs() > 0.05 * g_fp {
        warnings.push(format!(
            "the footprint's rubber (G = {:.3} MPa) is not the material's relaxed modulus \
             g_inf = {:.3} MPa: the static state is only the starting guess",
            g_fp * 1e-6,
            g_mat * 1e-6
        ));
    }
    let n_cells = mesh.payload.mesh2d.cells.len();
    let cell_temperature_c = match &cfg.temperature {
        RubberTemperature::Footprint => vec![t_fp; n_cells],
        RubberTemperature::Uniform(t) => vec![*t; n_cells],
        RubberTemperature::Field(path) => {
            let t: Document<Temperature> = read_document(path)?;
            prov.input(InputFile::hash(path)?);
            let t = t.payload;
            let context = path.display().to_string();
            section_temperatures(
                &t.element_temperature_c,
                Path::new(&t.mesh_file),
                Some(&t.mesh_name),
                &context,
                &mesh.payload,
                &mesh_path,
            )?
        }
        RubberTemperature::Cells {
            mesh: source,
            cells_c,
        } => {
            let context = "the rubber's temperatures".to_string();
            section_temperatures(cells_c, source, None, &context, &mesh.payload, &mesh_path)?
        }
    };
    let element_temperature_c = per_element(&cell_temperature_c, &mesh.payload, &mesh_path)?;
    let absolute = |p: &Path| std::fs::canonicalize(p).unwrap_or(p.to_path_buf());
    Ok(Inputs {
        footprint: fp.payload,
        mesh: mesh.payload,
        mesh_path,
        material: mat.payload,
        element_temperature_c,
        cell_temperature_c,
        footprint_path: absolute(&cfg.footprint),
        material_path: absolute(&cfg.material),
        warnings,
    })
}

/// The temperature of each 3D element of `mesh` (file `mesh_path`) from one per section cell.
fn per_element(cells: &[f64], mesh: &TireMesh, mesh_path: &Path) -> Result<Vec<f64>, Error> {
    let section = crate::section::section_cells(mesh)
        .map_err(|e| Error::Input(format!("{}: {e}", mesh_path.display())))?;
    Ok(section.iter().map(|&c| cells[c as usize]).collect())
}

/// The temperature of each section cell of `mesh` (file `mesh_path`) from `values`, one per
/// cell of the section of the tire mesh in `source` (of tire `name`, or the name that mesh
/// file gives; `context` names where the values come from): the values themselves when they
/// are of this mesh, else their cells averaged over each of ours by the overlaps of the two
/// sections (a thermal mesh of the same tire, usually finer). The other mesh is read once.
fn section_temperatures(
    values: &[f64],
    source: &Path,
    name: Option<&str>,
    context: &str,
    mesh: &TireMesh,
    mesh_path: &Path,
) -> Result<Vec<f64>, Error> {
    let same = std::fs::canonicalize(mesh_path).ok() == std::fs::canonicalize(source).ok();
    let theirs = if same {
        None
    } else {
        Some(read_document::<TireMesh>(source)?.payload)
    };
    let name = name.map(str::to_string).unwrap_or_else(|| {
        theirs
            .as_ref()
            .map_or(mesh.name.clone(), |m| m.name.clone())
    });
    if name != mesh.name {
        return Err(Error::Input(format!(
            "{context}: a temperature field of tire '{name}', but the footprint's mesh is of '{}'",
            mesh.name
        )));
    }
    let section = theirs.as_ref().map_or(&mesh.mesh2d, |m| &m.mesh2d);
    if values.len() != section.cells.len() {
        return Err(Error::Input(format!(
            "{context}: {} temperatures, but the section of {} has {} cells",
            values.len(),
            source.display(),
            section.cells.len()
        )));
    }
    Ok(match &theirs {
        None => values.to_vec(),
        Some(m) => roadgrip_fem::section::SectionMap::new(&mesh.mesh2d, &m.mesh2d).average(values),
    })
}

/// The rolling state in `path` to start from: of this tire's mesh (`n_nodes` nodes), ending at
/// free rolling, from a completed run.
fn free_rolling_start(path: &Path, n_nodes: usize, tire: &str) -> Result<RollingState, Error> {
    let st = read_document::<RollingState>(path)?.payload;
    let bad = |why: String| Err(Error::Input(format!("--start {}: {why}", path.display())));
    if st.tire != tire {
        return bad(format!("a state of tire '{}', not '{tire}'", st.tire));
    }
    if st.deformed_nodes_m.len() != n_nodes {
        return bad(format!(
            "{} deformed nodes, the footprint's mesh has {n_nodes}: a state of another mesh",
            st.deformed_nodes_m.len()
        ));
    }
    let op = &st.result.operating;
    if op.slip_ratio != 0.0 || op.slip_angle_deg != 0.0 {
        return bad(format!(
            "its last point is kappa = {}, alpha = {} deg, not free rolling",
            op.slip_ratio, op.slip_angle_deg
        ));
    }
    Ok(st)
}

fn point_result(
    drive: &Drive,
    slip_ratio: f64,
    temperature_c: f64,
    f: &PointFigures,
    rep: &Report,
) -> PointResult {
    let lost = f.energy.viscous_w + f.energy.friction_w;
    PointResult {
        operating: OperatingPoint {
            speed_m_s: drive.speed_m_s,
            omega_rad_s: drive.omega_rad_s,
            slip_ratio,
            slip_angle_deg: drive.slip_angle_rad.to_degrees(),
            load_n: drive.load_n,
            inflation_pa: drive.pressure_pa,
            mu: drive.mu,
            temperature_c,
        },
        wrench: f.wrench,
        axle_torque_nm: f.axle_torque_nm,
        rolling_resistance_n: lost / drive.speed_m_s,
        energy: f.energy,
        loaded_radius_m: f.loaded_radius_m,
        newton_iterations: rep.newton,
        converged: rep.converged,
    }
}

/// Run the stage: write `rolling.ron`, `operating_points.csv`, `summary.csv`, plots and VTU
/// into `out`.
pub fn run(cfg: &Config, out: &Path) -> Result<Summary, Error> {
    let start = Instant::now();
    cfg.validate()?;
    let mut prov = ProvenanceBuilder::new("tire-roll steady", env!("CARGO_PKG_VERSION"));
    prov.parameter("speed_m_s", cfg.speed_m_s)
        .parameter("mu", cfg.mu)
        .parameter("slip_ratios", format!("{:?}", cfg.slip_ratios))
        .parameter("slip_angles_deg", format!("{:?}", cfg.slip_angles_deg))
        .parameter("stick_stiffness_pa_m", cfg.stick_stiffness_pa_m)
        .parameter("elastic", cfg.elastic);
    let inp = read_inputs(cfg, &mut prov)?;
    if let Some(p) = &cfg.start {
        prov.input(InputFile::hash(p)?);
    }
    for w in &inp.warnings {
        eprintln!("tire-roll: warning: {w}");
    }
    // two runs into one directory would mix their files
    let _lock = roadgrip_state::lock::OutputLock::acquire(out, "tire-roll steady")?;
    let fp = &inp.footprint;
    let tm = TireModel::from_footprint(fp, &inp.mesh, &inp.mesh_path.display().to_string())?;
    let t_mean =
        inp.element_temperature_c.iter().sum::<f64>() / inp.element_temperature_c.len() as f64;
    let law = Viscoelastic::from_material(&inp.material, t_mean)
        .map_err(|e| Error::Input(format!("{}: {e}", cfg.material.display())))?;
    let rubber = if cfg.elastic {
        Rubber::Elastic(NeoHooke::from_g_nu(
            inp.material.g_inf_pa,
            inp.material.poisson.value,
        ))
    } else {
        let mut a_t = Vec::with_capacity(inp.element_temperature_c.len());
        for &t in &inp.element_temperature_c {
            a_t.push(
                law.shift_factor(t)
                    .map_err(|e| Error::Input(format!("{}: {e}", cfg.material.display())))?,
            );
        }
        Rubber::Viscoelastic { law: &law, a_t }
    };
    let m = &tm.model;
    let r_free = fp.inflated_radius_m;
    let deflection = fp.result.deflection_m;
    // R_u - delta/3 of the static footprint: the roll-up's spin until it knows better
    let radius0 = r_free - deflection / 3.0;
    let drive = Drive {
        speed_m_s: cfg.speed_m_s,
        omega_rad_s: cfg.speed_m_s / radius0,
        slip_angle_rad: 0.0,
        load_n: fp.result.load_n,
        pressure_pa: fp.inflation_pa,
        mu: cfg.mu,
        stick_stiffness_pa_m: cfg.stick_stiffness_pa_m,
    };
    let mut problem = Rolling::new(m, rubber, inp.material.density_kg_m3.value, drive)
        .map_err(|e| Error::Model(e.to_string()))?;
    let start_state = match &cfg.start {
        Some(p) => Some(free_rolling_start(p, m.nodes.len(), &inp.footprint.tire)?),
        None => None,
    };
    let (start_nodes, start_loaded) = match &start_state {
        Some(st) => (&st.deformed_nodes_m, st.result.loaded_radius_m),
        None => (&fp.deformed_nodes_m, fp.result.loaded_radius_m),
    };
    let mut u = vec![0.0; m.n_dofs()];
    for (i, (x, x0)) in start_nodes.iter().zip(&m.nodes).enumerate() {
        for c in 0..3 {
            u[3 * i + c] = x[c] - x0[c];
        }
    }
    let road = problem
        .road_dof()
        .ok_or_else(|| Error::Model("the tire model has no road".into()))?;
    u[road] = -start_loaded - m.contact.as_ref().map_or(0.0, |c| c.road.z0_m());
    let mut u = problem.initial_state(&u);
    let mut solver = Solver::new(&problem, cfg.options.clone()).map_err(Error::Model)?;
    let quiet = cfg.quiet;
    let say = |msg: String| {
        if !quiet {
            eprintln!("tire-roll: {msg}");
        }
    };
    let pre = &solver.preconditioner;
    say(format!(
        "{} unknowns; preconditioner: {}{}; analysis {:.1} s",
        problem.n_unknowns(),
        pre.kind.name(),
        pre.factor_entries().map_or(String::new(), |e| format!(
            ", {:.2} GB of factor",
            e as f64 * 8e-9
        )),
        solver.analyse_s
    ));
    let state_path = out.join("rolling.ron");
    let mut points: Vec<PointResult> = Vec::new();
    let mut reports: Vec<Report> = Vec::new();
    let fail = |what: String, points: &[PointResult], outcome: RunOutcome| -> Error {
        let _ = write_failed(&state_path, &prov, &inp, points, &what, outcome.clone());
        match outcome {
            RunOutcome::Interrupted { .. } => Error::Interrupted(state_path.display().to_string()),
            _ => Error::Solve {
                what,
                state: state_path.display().to_string(),
            },
        }
    };
    if !quiet {
        problem.on_progress = Some(Box::new(|p: &newton_krylov::Progress| {
            eprintln!(
                "tire-roll:   correction {:>2}: |R| {:.3e} N (target {:.1e}), {} J-products, step {}, {} factorisations",
                p.iteration, p.residual, p.target, p.krylov, p.step, p.factorisations
            )
        }));
    }
    match &start_state {
        // from the free rolling of the state: its spin scaled to this speed
        Some(st) => {
            let op = &st.result.operating;
            problem.drive.omega_rad_s = op.omega_rad_s * cfg.speed_m_s / op.speed_m_s;
            say(format!(
                "starting from the free rolling of {}",
                cfg.start
                    .as_ref()
                    .map_or(String::new(), |p| p.display().to_string())
            ));
        }
        // up to speed from the static state, then free rolling
        None => {
            let ramp = roll_up(
                &mut problem,
                &mut solver,
                &mut u,
                cfg.speed_m_s,
                radius0,
                fp.rubber_bulk_modulus_pa,
                RAMP_TOLERANCE,
                |what, rep| {
                    say(format!(
                        "rolling up: {what} solved in {} corrections ({} J-products, {} factorisations)",
                        rep.newton, rep.krylov, rep.factorisations
                    ))
                },
            );
            match ramp {
                Ok(reps) => reports.extend(reps),
                Err(e) => {
                    let outcome = outcome_of("rolling up to speed", &e);
                    return Err(fail(e, &points, outcome));
                }
            }
        }
    }
    let omega0 = problem.drive.omega_rad_s; // V / R_e estimated at speed by the roll-up
    let free = free_rolling(&mut problem, &mut solver, &mut u, omega0);
    let (omega_free, free_fig, free_reps, slip_stiffness) = match free {
        Ok(v) => v,
        Err(e) => {
            let outcome = outcome_of("free rolling", &e);
            return Err(fail(format!("free rolling: {e}"), &points, outcome));
        }
    };
    say(format!(
        "free rolling at omega {omega_free:.4} rad/s: axle torque {:.2e} N m, Fx {:.2} N, {} corrections ({} J-products); slip stiffness {:.1} kN",
        free_fig.axle_torque_nm,
        free_fig.wrench.fx_n,
        free_reps[0].newton,
        free_reps[0].krylov,
        slip_stiffness / 1e3
    ));
    let last_rep = free_reps.last().cloned().unwrap_or_default();
    reports.extend(free_reps);
    problem.drive.omega_rad_s = omega_free;
    points.push(point_result(
        &problem.drive,
        0.0,
        t_mean,
        &free_fig,
        &last_rep,
    ));
    let section = crate::section::section_cells(&inp.mesh)
        .map_err(|e| Error::Input(format!("{}: {e}", inp.mesh_path.display())))?;
    let (mesh_file, footprint_file, material_file) = (
        inp.mesh_path.display().to_string(),
        inp.footprint_path.display().to_string(),
        inp.material_path.display().to_string(),
    );
    let files = crate::output::RunFiles {
        mesh: &mesh_file,
        footprint: &footprint_file,
        material: &material_file,
        cell_temperature_c: &inp.cell_temperature_c,
    };
    // the rolling state of the solution `u` whose points are `points` (the last one solved)
    let state_of = |problem: &Rolling<'_>, u: &[f64], points: &[PointResult]| {
        crate::output::state(
            &inp.footprint,
            &files,
            &inp.material,
            &section,
            problem,
            u,
            points,
            omega_free,
        )
    };
    // the sweeps
    let mut plan: Vec<(f64, f64)> = cfg.slip_ratios.iter().map(|&k| (k, 0.0)).collect();
    plan.extend(cfg.slip_angles_deg.iter().map(|&a| (0.0, a)));
    if !plan.is_empty() {
        // the free-rolling state too, for a later run to start from (`--start`): the state
        // of a sweep ends at its last point
        let free = state_of(&problem, &u, &points);
        write_document(
            &out.join(FREE_ROLLING_STATE),
            &Document::new(free, prov.finish(RunOutcome::Completed)),
        )?;
    }
    let mut at = (omega_free, 0.0);
    for (kappa, alpha_deg) in plan {
        let next = (omega_free * (1.0 - kappa), alpha_deg.to_radians());
        let mut reps = Vec::new();
        let moved = move_point(&mut problem, &mut solver, &mut u, at, next, &mut reps);
        let corrections: usize = reps.iter().map(|r| r.newton).sum();
        let last = reps.last().cloned().unwrap_or_default();
        reports.extend(reps);
        if let Err(e) = moved {
            let what = format!("the point kappa = {kappa}, alpha = {alpha_deg} deg: {e}");
            let outcome = outcome_of(&format!("kappa = {kappa}, alpha = {alpha_deg} deg"), &e);
            return Err(fail(what, &points, outcome));
        }
        at = next;
        let f = figures(&mut problem, &u).map_err(Error::Model)?;
        say(format!(
            "kappa {kappa:.4}, alpha {alpha_deg:.2} deg: Fx {:.1} N, Fy {:.1} N, Fz {:.1} N ({corrections} corrections)",
            f.wrench.fx_n, f.wrench.fy_n, f.wrench.fz_n
        ));
        points.push(point_result(&problem.drive, kappa, t_mean, &f, &last));
    }
    let state = state_of(&problem, &u, &points);
    let doc = Document::new(state, prov.finish(RunOutcome::Completed));
    Ok(crate::output::write_all(
        out,
        &problem,
        &doc,
        &reports,
        slip_stiffness,
        solver.analyse_s,
        start,
        cfg.plots,
    )?)
}

/// How a phase of the run that failed with `message` ended: interrupted (at `phase`) or
/// failed.
fn outcome_of(phase: &str, message: &str) -> RunOutcome {
    if roadgrip_state::interrupt::interrupted() {
        RunOutcome::Interrupted { at: phase.into() }
    } else {
        RunOutcome::Failed {
            message: message.into(),
        }
    }
}

/// The free-rolling state a run with slip points also writes, beside `rolling.ron`.
pub const FREE_ROLLING_STATE: &str = "rolling_free.ron";

/// The continuation in speed solves its intermediate speeds to this relative residual.
const RAMP_TOLERANCE: f64 = 1e-3;

fn write_failed(
    path: &Path,
    prov: &ProvenanceBuilder,
    inp: &Inputs,
    points: &[PointResult],
    what: &str,
    outcome: RunOutcome,
) -> Result<(), StateError> {
    let state = RollingState {
        tire: inp.footprint.tire.clone(),
        mesh_file: inp.mesh_path.display().to_string(),
        material: inp.material.name.clone(),
        footprint_file: inp.footprint_path.display().to_string(),
        material_file: inp.material_path.display().to_string(),
        cell_temperature_c: inp.cell_temperature_c.clone(),
        result: points.last().cloned().unwrap_or_else(|| PointResult {
            operating: OperatingPoint {
                speed_m_s: 0.0,
                omega_rad_s: 0.0,
                slip_ratio: 0.0,
                slip_angle_deg: 0.0,
                load_n: inp.footprint.result.load_n,
                inflation_pa: inp.footprint.inflation_pa,
                mu: 0.0,
                temperature_c: inp.footprint.temperature_c,
            },
            wrench: Default::default(),
            axle_torque_nm: 0.0,
            rolling_resistance_n: 0.0,
            energy: Default::default(),
            loaded_radius_m: 0.0,
            newton_iterations: 0,
            converged: false,
        }),
        points: points.to_vec(),
        free_rolling_omega_rad_s: None,
        effective_rolling_radius_m: None,
        element_energy_per_revolution_j: vec![],
        rings: vec![],
        contact: vec![],
        deformed_nodes_m: vec![],
        definitions: format!("the run did not finish: {what}"),
        transient: None,
    };
    write_document(path, &Document::new(state, prov.finish(outcome)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn refused(change: impl FnOnce(&mut Config), field: &str) {
        let mut cfg = Config::new("fp.ron".into(), "mat.ron".into(), 19.4, 1.0);
        change(&mut cfg);
        match cfg.validate() {
            Err(Error::Input(m)) => assert!(m.starts_with(field), "{m}"),
            other => panic!("{field}: expected a refusal, got {other:?}"),
        }
    }

    #[test]
    fn test_impossible_operating_points_are_refused_before_any_work() {
        assert!(Config::new("fp.ron".into(), "mat.ron".into(), 19.4, 1.0)
            .validate()
            .is_ok());
        refused(|c| c.speed_m_s = 0.0, "--speed");
        refused(|c| c.speed_m_s = -3.0, "--speed");
        refused(|c| c.mu = -0.1, "--mu");
        refused(|c| c.mu = 0.0, "--mu");
        refused(|c| c.slip_ratios = vec![0.0, 1.2], "--slip-ratios");
        refused(|c| c.slip_ratios = vec![-1.0], "--slip-ratios");
        refused(|c| c.slip_angles_deg = vec![60.0], "--slip-angles");
        refused(|c| c.stick_stiffness_pa_m = 0.0, "--stick-stiffness");
        refused(
            |c| c.temperature = RubberTemperature::Uniform(-300.0),
            "--temperature",
        );
        // the frictionless road is allowed for the elastic check
        let mut cfg = Config::new("fp.ron".into(), "mat.ron".into(), 19.4, 0.0);
        cfg.elastic = true;
        assert!(cfg.validate().is_ok());
    }
}
