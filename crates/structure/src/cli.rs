//! The command line of `tire-static` (also `roadgrip tire-static`):
//!
//! `tire-static --tire SPEC.ron | --preset piarc-165r15 | --mesh tire_mesh.ron
//!  --pressure 200kPa --loads 1200,2000,3000,4000N --out DIR` inflates once and loads
//! through the list, writing DIR/footprint.ron (last load), DIR/footprints.csv, the pressure
//! prints, the load-deflection chart, DIR/tire_static.vtu and DIR/summary.csv.
//!
//! `tire-static calibrate ...` searches the carcass-ply and belt moduli over the ranges of
//! thesis Table 3.2, and optionally the running surface's width and crown radius (the
//! section drawing, thesis Fig. 3.2, is not in the reference), for the best match to a
//! measured footprint (default: the thesis' calibration point, 200 kPa and 4000 N -> 160 mm x
//! 106 mm) and writes the calibrated spec.
//!
//! Building a mesh from a spec or preset needs the mesher, another stage; the binaries hand
//! it in through [`Mesher`], and without one those inputs fail with a clear message.

use crate::footprint::{node_pressures, run_static, StaticCase, StaticFailure, StaticResult};
use crate::output::{footprint_document, footprint_table, write_curves, write_print, write_vtu};
use roadgrip_fem::solid::NeoHooke;
use roadgrip_fem::sparse::DirectSolver;
use roadgrip_mechanics::newton::{Options, Ordering, Tangent};
use roadgrip_mechanics::tire::{layer_kind, TireMaterials, TireModel};
use roadgrip_state::atomic::create_dir;
use roadgrip_state::footprint::Footprint;
use roadgrip_state::material::Material;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::summary::Summary;
use roadgrip_state::table::Table;
use roadgrip_state::tire::TireSpec;
use roadgrip_state::tire_mesh::TireMesh;
use roadgrip_state::units::{parse_list, parse_quantity, Dimension};
use roadgrip_state::{read_document, write_document, Document, InputFile, RunOutcome, StateError};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Thesis section 3.2.3: the footprint was held on the Fuji film for 2 min.
pub const DEFAULT_LOADING_TIME: &str = "120s";
/// Rubber of a bare mesh without a material file: g_inf of thesis Table 2.1, nu of Table 3.1.
pub const DEFAULT_RUBBER: (f64, f64) = (1.17e6, 0.45);

/// Where the tire comes from and how it is loaded (shared by the run and `calibrate`).
#[derive(Debug, Clone, clap::Args)]
pub struct CaseArgs {
    /// Tire specification (RON, `roadgrip.tire`); meshed by the mesher.
    #[arg(long, conflicts_with_all = ["preset", "mesh"])]
    pub tire: Option<PathBuf>,
    /// Built-in tire (piarc-165r15, ...); meshed by the mesher.
    #[arg(long, conflicts_with = "mesh")]
    pub preset: Option<String>,
    /// A prebuilt `tire-mesh` state (tire_mesh.ron with a 3D mesh).
    #[arg(long)]
    pub mesh: Option<PathBuf>,
    /// Inflation pressure (e.g. 200kPa).
    #[arg(long, default_value = "200kPa", allow_hyphen_values = true)]
    pub pressure: String,
    /// Rubber `material` state (prony-fit output); G(t) at the loading time and temperature.
    #[arg(long)]
    pub material: Option<PathBuf>,
    /// How long the load is held (the relaxed rubber modulus G(t) is used), e.g. 120s.
    #[arg(long, default_value = DEFAULT_LOADING_TIME, allow_hyphen_values = true)]
    pub loading_time: String,
    /// Tire temperature, e.g. 20C.
    #[arg(long, default_value = "20C", allow_hyphen_values = true)]
    pub temperature: String,
    /// Young's modulus of the carcass ply cords (overrides the tire's), e.g. 13000MPa.
    #[arg(long, allow_hyphen_values = true)]
    pub e_ply: Option<String>,
    /// Young's modulus of the belt cords (overrides the tire's), e.g. 193400MPa.
    #[arg(long, allow_hyphen_values = true)]
    pub e_belt: Option<String>,
    /// Circumferential segments of the mesh built from --tire/--preset (the spec's by default).
    #[arg(long)]
    pub segments: Option<u32>,
    /// Element size of the section mesh built from --tire/--preset, e.g. 6mm.
    #[arg(long, allow_hyphen_values = true)]
    pub element_size: Option<String>,
    /// Arc around the contact meshed finely, degrees (the spec's by default).
    #[arg(long, allow_hyphen_values = true)]
    pub contact_arc_deg: Option<f64>,
    /// Segments in that arc (the spec's by default).
    #[arg(long)]
    pub contact_segments: Option<u32>,
    /// Output directory (required).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print Newton's progress.
    #[arg(long)]
    pub verbose: bool,
    /// Factorise the consistent (unsymmetric) tangent with LU instead of Cholesky.
    #[arg(long)]
    pub lu: bool,
}

impl CaseArgs {
    /// The defaults of the command line for a prebuilt mesh written into `out`.
    pub fn for_mesh(mesh: PathBuf, out: PathBuf) -> Self {
        CaseArgs {
            mesh: Some(mesh),
            ..Self::for_tire(None, None, out)
        }
    }

    /// The defaults of the command line for a tire specification file or a preset (one of
    /// them), meshed by the stage's mesher, written into `out`.
    pub fn for_tire(tire: Option<PathBuf>, preset: Option<String>, out: PathBuf) -> Self {
        CaseArgs {
            tire,
            preset,
            mesh: None,
            pressure: "200kPa".into(),
            material: None,
            loading_time: DEFAULT_LOADING_TIME.into(),
            temperature: "20C".into(),
            e_ply: None,
            e_belt: None,
            segments: None,
            element_size: None,
            contact_arc_deg: None,
            contact_segments: None,
            out: Some(out),
            verbose: false,
            lu: false,
        }
    }
}

#[derive(Debug, Clone, clap::Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct Args {
    #[command(subcommand)]
    pub command: Option<Command>,
    #[command(flatten)]
    pub run: RunArgs,
}

/// The plain run.
#[derive(Debug, Clone, clap::Args)]
pub struct RunArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Wheel loads, ascending (e.g. 1200,2000,3000,4000N).
    #[arg(
        long,
        default_value = "1200,2000,3000,4000N",
        allow_hyphen_values = true
    )]
    pub loads: String,
}

#[derive(Debug, Clone, clap::Subcommand)]
pub enum Command {
    /// Fit the carcass-ply and belt moduli to a measured footprint (thesis Table 3.2).
    Calibrate(CalibrateArgs),
}

#[derive(Debug, Clone, clap::Args)]
pub struct CalibrateArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Wheel load of the measurement.
    #[arg(long, default_value = "4000N", allow_hyphen_values = true)]
    pub load: String,
    /// Measured footprint length.
    #[arg(long, default_value = "160mm")]
    pub length: String,
    /// Measured footprint width.
    #[arg(long, default_value = "106mm")]
    pub width: String,
    /// Carcass-ply moduli to try (default: the values of thesis Table 3.2).
    #[arg(long, default_value = "2000,9800,13000MPa")]
    pub ply_grid: String,
    /// Belt moduli to try (default: a spread over the range of thesis Table 3.2).
    #[arg(long, default_value = "8620,86200,193400MPa")]
    pub belt_grid: String,
    /// Widths of the tread's running surface (`geometry.tread_width_m`) to try, e.g.
    /// 100,110,120mm; each is meshed anew (default: the spec's only).
    #[arg(long, allow_hyphen_values = true)]
    pub tread_width_grid: Option<String>,
    /// Crown radii of the running surface (`geometry.tread_crown_radius_m`) to try, e.g.
    /// 300,350,400mm (default: the spec's only).
    #[arg(long, allow_hyphen_values = true)]
    pub crown_radius_grid: Option<String>,
}

#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error(transparent)]
    State(#[from] StateError),
    #[error("{0}")]
    Usage(String),
    #[error("{0}")]
    Mesher(String),
    #[error("{message}; {state} records how the run ended")]
    Solve { message: String, state: String },
    #[error(transparent)]
    Plot(#[from] roadgrip_plot::PlotError),
}

/// The mesher, handed in by the binaries (a stage crate does not depend on another stage).
pub trait Mesher {
    /// The spec of a built-in tire and its RON text.
    fn preset(&self, name: &str) -> Result<(TireSpec, String), String>;
    /// Parse a spec file.
    fn parse_spec(&self, path: &Path, text: &str) -> Result<TireSpec, String>;
    /// Mesh a spec (2D section and 3D revolve).
    fn mesh(&self, spec: &TireSpec) -> Result<TireMesh, String>;
}

/// Run without a mesher (`--mesh` only).
pub fn run(args: &Args) -> Result<Summary, Error> {
    run_with(args, None)
}

/// Run with a mesher for `--tire` and `--preset`.
pub fn run_with(args: &Args, mesher: Option<&dyn Mesher>) -> Result<Summary, Error> {
    DirectSolver::set_threads(rayon::current_num_threads());
    match &args.command {
        Some(Command::Calibrate(c)) => calibrate(c, mesher),
        None => static_run(&args.run, mesher),
    }
}

/// The inputs resolved: mesh, its spec (if any), rubber, case numbers.
struct Resolved {
    mesh: TireMesh,
    spec: Option<TireSpec>,
    rubber: NeoHooke,
    pressure: f64,
    loading_time: f64,
    temperature: f64,
    e_ply: Option<f64>,
    e_belt: Option<f64>,
}

fn read_text(p: &Path) -> Result<String, StateError> {
    std::fs::read_to_string(p).map_err(|source| StateError::Io {
        path: p.to_path_buf(),
        action: "read",
        source,
    })
}

fn resolve(
    c: &CaseArgs,
    mesher: Option<&dyn Mesher>,
    prov: &mut ProvenanceBuilder,
) -> Result<Resolved, Error> {
    if c.out.is_none() {
        return Err(Error::Usage("--out DIR is required".into()));
    }
    let pressure = parse_quantity(&c.pressure, Dimension::Pressure)?;
    if !(pressure > 0.0 && pressure < 2.0e6) {
        return Err(StateError::invalid(
            "--pressure",
            &c.pressure,
            "the inflation pressure must lie in (0, 2 MPa)",
        )
        .into());
    }
    let loading_time = parse_quantity(&c.loading_time, Dimension::Time)?;
    if !(loading_time > 0.0 && loading_time.is_finite()) {
        return Err(
            StateError::invalid("--loading-time", &c.loading_time, "must be a time > 0").into(),
        );
    }
    let temperature = parse_quantity(&c.temperature, Dimension::TemperatureC)?;
    if !(temperature > -273.15 && temperature < 500.0) {
        return Err(StateError::invalid(
            "--temperature",
            &c.temperature,
            "a tire temperature must lie above absolute zero and below 500 C",
        )
        .into());
    }
    let modulus = |s: &Option<String>, flag: &str| -> Result<Option<f64>, Error> {
        match s {
            None => Ok(None),
            Some(t) => {
                let e = parse_quantity(t, Dimension::Pressure)?;
                if !(e > 0.0 && e.is_finite()) {
                    return Err(StateError::invalid(flag, t, "a cord modulus must be > 0").into());
                }
                Ok(Some(e))
            }
        }
    };
    let e_ply = modulus(&c.e_ply, "--e-ply")?;
    let e_belt = modulus(&c.e_belt, "--e-belt")?;
    prov.parameter("pressure", &c.pressure)
        .parameter("loading_time", &c.loading_time)
        .parameter("temperature", &c.temperature);
    let need = |what: &str| {
        Error::Mesher(format!(
            "{what} needs the mesher (tire-mesh) to build the mesh, which this entry point does not have: \
             run the tire-static binary, or mesh first (tire-mesh ... --out DIR) and pass --mesh DIR/tire_mesh.ron"
        ))
    };
    let refine = |spec: TireSpec| static_spec(spec, c);
    if let Some(n) = c.segments {
        prov.parameter("segments", n);
    }
    if let Some(h) = &c.element_size {
        prov.parameter("element_size", h);
    }
    if let Some(a) = c.contact_arc_deg {
        prov.parameter("contact_arc_deg", a);
    }
    if let Some(n) = c.contact_segments {
        prov.parameter("contact_segments", n);
    }
    let (mesh, spec) = match (&c.mesh, &c.preset, &c.tire) {
        (Some(p), None, None) => {
            let doc = read_document::<TireMesh>(p)?;
            prov.input(InputFile::hash(p)?);
            let ctx = p.display().to_string();
            doc.payload.validate(&ctx)?;
            (doc.payload, None)
        }
        (None, Some(name), None) => {
            let m = mesher.ok_or_else(|| need("--preset"))?;
            let (spec, text) = m.preset(name).map_err(Error::Mesher)?;
            prov.input(InputFile::from_bytes(
                &format!("data/tires/{name}.ron (embedded)"),
                text.as_bytes(),
            ));
            (
                m.mesh(&refine(spec.clone())?).map_err(Error::Mesher)?,
                Some(spec),
            )
        }
        (None, None, Some(p)) => {
            let m = mesher.ok_or_else(|| need("--tire"))?;
            let text = read_text(p)?;
            prov.input(InputFile::hash(p)?);
            let spec = m.parse_spec(p, &text).map_err(Error::Mesher)?;
            (
                m.mesh(&refine(spec.clone())?).map_err(Error::Mesher)?,
                Some(spec),
            )
        }
        _ => {
            return Err(Error::Usage(
                "give exactly one of --mesh, --tire, --preset".into(),
            ))
        }
    };
    let rubber = match (&c.material, &spec) {
        (Some(p), _) => {
            let doc = read_document::<Material>(p)?;
            doc.payload.validate(&p.display().to_string())?;
            prov.input(InputFile::hash(p)?);
            NeoHooke::from_material(&doc.payload, loading_time, temperature)
        }
        (None, Some(s)) => NeoHooke::from_g_nu(s.rubber.shear_modulus_pa, s.rubber.poisson),
        (None, None) => NeoHooke::from_g_nu(DEFAULT_RUBBER.0, DEFAULT_RUBBER.1),
    };
    Ok(Resolved {
        mesh,
        spec,
        rubber,
        pressure,
        loading_time,
        temperature,
        e_ply,
        e_belt,
    })
}

/// The spec with the densities the stage meshes with: its static mesh, then the command
/// line's (checked again: they must keep the densities valid).
fn static_spec(mut spec: TireSpec, c: &CaseArgs) -> Result<TireSpec, Error> {
    if let Some(m) = spec.static_mesh.take() {
        spec.mesh = m;
    }
    if let Some(n) = c.segments {
        spec.mesh.segments = n;
    }
    if let Some(t) = &c.element_size {
        let h = parse_quantity(t, Dimension::Length)?;
        if !(h > 0.0 && h < 0.05) {
            return Err(StateError::invalid("--element-size", t, "must lie in (0, 50 mm)").into());
        }
        spec.mesh.element_size_m = h;
    }
    if let Some(a) = c.contact_arc_deg {
        spec.mesh.contact_arc_deg = a;
    }
    if c.contact_segments.is_some() {
        spec.mesh.contact_segments = c.contact_segments;
    }
    spec.validate("the tire with the command line's mesh densities applied")?;
    Ok(spec)
}

fn materials(
    mesh: &TireMesh,
    rubber: NeoHooke,
    e_ply: Option<f64>,
    e_belt: Option<f64>,
) -> TireMaterials {
    let mut mats = TireMaterials::from_mesh(mesh, rubber);
    for (i, l) in mesh.rebar.iter().enumerate() {
        match (layer_kind(&l.name), e_ply, e_belt) {
            (Some("ply"), Some(e), _) | (Some("belt"), _, Some(e)) => mats.rebar_youngs_pa[i] = e,
            _ => {}
        }
    }
    mats
}

/// Newton's options of the stage. Tolerance 1e-4 of the force scale: on the PIARC at 4 kN at
/// most about 11 N out of balance, 0.3 % of the wheel load, about 0.05 mm of deflection at its
/// radial stiffness of about 200 N/mm. (The residual floor that stalled the 150 kPa runs was
/// the linear convergence of the stabilised tangent where the tangent is indefinite;
/// `Tangent::Auto` factorises it by LBL^T, docs/performance.md.)
fn options(c: &CaseArgs) -> Options {
    Options {
        tolerance: 1e-4,
        ordering: Ordering::Amd,
        tangent: if c.lu {
            Tangent::Unsymmetric
        } else {
            Tangent::Auto
        },
        verbose: c.verbose,
        ..Options::default()
    }
}

/// The tire mesh a run used, written beside its footprint.
pub const MESH_FILE: &str = "tire_mesh.ron";

fn static_run(args: &RunArgs, mesher: Option<&dyn Mesher>) -> Result<Summary, Error> {
    let started = Instant::now();
    let mut prov = ProvenanceBuilder::new("tire-static", env!("CARGO_PKG_VERSION"));
    let c = &args.case;
    let loads = parse_list(&args.loads, Dimension::Force)?;
    if loads.is_empty()
        || loads.iter().any(|&w| !(w > 0.0 && w.is_finite()))
        || loads.windows(2).any(|w| w[1] <= w[0])
    {
        return Err(StateError::invalid(
            "--loads",
            &args.loads,
            "expected ascending wheel loads > 0 N",
        )
        .into());
    }
    prov.parameter("loads", &args.loads);
    let r = resolve(c, mesher, &mut prov)?;
    let out = c.out.as_deref().expect("checked by resolve");
    create_dir(out)?;
    let _lock = roadgrip_state::lock::OutputLock::acquire(out, "tire-static")?;
    let mats = materials(&r.mesh, r.rubber, r.e_ply, r.e_belt);
    for (l, e) in r.mesh.rebar.iter().zip(&mats.rebar_youngs_pa) {
        prov.parameter(&format!("rebar {} E (Pa)", l.name), e);
    }
    let ctx = c
        .mesh
        .as_ref()
        .map_or_else(|| "the tire mesh".to_string(), |p| p.display().to_string());
    let tm = TireModel::build(&r.mesh, &mats, &ctx)?;
    let case = StaticCase {
        inflation_pa: r.pressure,
        loads_n: loads,
        options: options(c),
    };
    let state_path = out.join("footprint.ron");
    // the mesh the footprint belongs to, beside it, so a later stage rebuilds the same model
    write_document(
        &out.join(MESH_FILE),
        &Document::new(r.mesh.clone(), prov.finish(RunOutcome::Completed)),
    )?;
    let loading = (r.loading_time, r.temperature);
    let log = |s: &str| {
        if c.verbose {
            eprintln!("tire-static: {s}");
        }
    };
    let (res, solver) = match run_static(&tm, &case, log) {
        Ok(x) => x,
        Err(f) => {
            let StaticFailure { error, reached } = *f;
            let message = error.to_string();
            let res = reached.map(|b| *b).unwrap_or_else(|| StaticResult {
                inflated_radius_m: 0.0,
                points: vec![],
                images: vec![],
                u: vec![0.0; tm.model.n_dofs()],
                z_road: 0.0,
                steps: vec![],
                timing: Default::default(),
            });
            let doc = footprint_document(&tm, &res, vec![], r.pressure, &mats, loading, MESH_FILE);
            write_document(
                &state_path,
                &Document::new(
                    doc,
                    prov.finish(RunOutcome::Failed {
                        message: message.clone(),
                    }),
                ),
            )?;
            return Err(Error::Solve {
                message,
                state: state_path.display().to_string(),
            });
        }
    };
    let contact = node_pressures(&solver);
    let doc: Footprint =
        footprint_document(&tm, &res, contact, r.pressure, &mats, loading, MESH_FILE);
    write_document(
        &state_path,
        &Document::new(doc, prov.finish(RunOutcome::Completed)),
    )?;
    footprint_table(&res.points).write(&out.join("footprints.csv"))?;
    for (p, im) in res.points.iter().zip(&res.images) {
        let title = format!(
            "{} at {:.0} kPa, {:.0} N: {:.0} x {:.0} mm",
            tm.name,
            r.pressure / 1e3,
            p.load_n,
            1e3 * p.length_m,
            1e3 * p.width_m
        );
        write_print(
            im,
            &title,
            &out.join(format!("footprint_{:.0}N.png", p.load_n)),
        )?;
    }
    write_curves(&res.points, &out.join("load_deflection"))?;
    write_vtu(&tm, &solver, &out.join("tire_static.vtu"))?;
    let t = &res.timing;
    let last = res.points.last().expect("at least one load");
    let mut s = Summary::new();
    s.num("footprint_length", 1e3 * last.length_m, "mm")
        .num("footprint_width", 1e3 * last.width_m, "mm")
        .num("contact_area", last.area_m2, "m^2")
        .num("mean_contact_pressure", last.mean_pressure_pa / 1e3, "kPa")
        .num("peak_contact_pressure", last.peak_pressure_pa / 1e3, "kPa")
        .num("deflection", 1e3 * last.deflection_m, "mm")
        .num("loaded_radius", 1e3 * last.loaded_radius_m, "mm")
        .num("inflated_radius", 1e3 * res.inflated_radius_m, "mm")
        .num("wheel_load", last.load_n, "N")
        .num("inflation_pressure", r.pressure / 1e3, "kPa")
        .num("rubber_shear_modulus", r.rubber.g / 1e6, "MPa")
        .num("unknowns", tm.model.n_dofs() as f64, "-")
        .num(
            "newton_iterations",
            res.steps.iter().map(|s| s.1.iterations).sum::<usize>() as f64,
            "-",
        )
        .num("factorisations", t.factorisations as f64, "-")
        .num(
            "time_per_factorisation",
            if t.factorisations > 0 {
                t.factor_s / t.factorisations as f64
            } else {
                0.0
            },
            "s",
        )
        .num("time_assembly", t.assembly_s, "s")
        .num("wall_time", started.elapsed().as_secs_f64(), "s");
    s.write(&out.join("summary.csv"))?;
    Ok(s)
}

/// Relative errors (length, width) of a footprint against the measurement.
fn errors(p: &roadgrip_state::footprint::LoadPoint, length: f64, width: f64) -> (f64, f64) {
    ((p.length_m - length) / length, (p.width_m - width) / width)
}

/// Score of a calibration trial from its relative footprint errors (length, width): the
/// larger magnitude, so the match is judged in both dimensions. The trial of least score wins.
pub fn calibration_score(length_err: f64, width_err: f64) -> f64 {
    length_err.abs().max(width_err.abs())
}

fn calibrate(a: &CalibrateArgs, mesher: Option<&dyn Mesher>) -> Result<Summary, Error> {
    let started = Instant::now();
    let mut prov = ProvenanceBuilder::new("tire-static calibrate", env!("CARGO_PKG_VERSION"));
    let c = &a.case;
    let load = parse_quantity(&a.load, Dimension::Force)?;
    let length = parse_quantity(&a.length, Dimension::Length)?;
    let width = parse_quantity(&a.width, Dimension::Length)?;
    for (v, flag, text) in [
        (load, "--load", &a.load),
        (length, "--length", &a.length),
        (width, "--width", &a.width),
    ] {
        if !(v > 0.0 && v.is_finite()) {
            return Err(StateError::invalid(flag, text, "must be > 0").into());
        }
    }
    let plies = parse_list(&a.ply_grid, Dimension::Pressure)?;
    let belts = parse_list(&a.belt_grid, Dimension::Pressure)?;
    if plies.is_empty()
        || belts.is_empty()
        || plies
            .iter()
            .chain(&belts)
            .any(|&e| e.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater))
    {
        return Err(StateError::invalid(
            "--ply-grid/--belt-grid",
            format!("{} / {}", a.ply_grid, a.belt_grid),
            "expected lists of moduli > 0",
        )
        .into());
    }
    let grid = |text: &Option<String>, flag: &str| -> Result<Option<Vec<f64>>, Error> {
        let Some(t) = text else { return Ok(None) };
        let v = parse_list(t, Dimension::Length)?;
        if v.is_empty() || v.iter().any(|&x| !(x > 0.0 && x.is_finite())) {
            return Err(StateError::invalid(flag, t, "expected a list of lengths > 0").into());
        }
        Ok(Some(v))
    };
    let tread_widths = grid(&a.tread_width_grid, "--tread-width-grid")?;
    let crown_radii = grid(&a.crown_radius_grid, "--crown-radius-grid")?;
    let r = resolve(c, mesher, &mut prov)?;
    let Some(spec) = r.spec.clone() else {
        return Err(Error::Usage(
            "calibrate writes a calibrated tire spec, so it needs --tire or --preset (not --mesh)"
                .into(),
        ));
    };
    let out = c.out.as_deref().expect("checked by resolve");
    create_dir(out)?;
    let _lock = roadgrip_state::lock::OutputLock::acquire(out, "tire-static")?;
    let mut table = Table::new(&[
        "tread_width_mm",
        "crown_radius_mm",
        "e_ply_mpa",
        "e_belt_mpa",
        "length_mm",
        "length_err_pct",
        "width_mm",
        "width_err_pct",
    ]);
    let geometry = &spec.geometry;
    let tread_widths = tread_widths.unwrap_or_else(|| vec![geometry.tread_width_m]);
    let crown_radii = crown_radii.unwrap_or_else(|| vec![geometry.tread_crown_radius_m]);
    let remesh = tread_widths.len() > 1
        || crown_radii.len() > 1
        || tread_widths[0] != geometry.tread_width_m
        || crown_radii[0] != geometry.tread_crown_radius_m;
    // the best trial, the smallest larger error of length and width:
    // (score, tread width, crown radius, E_ply, E_belt, length, width)
    let mut best: Option<(f64, f64, f64, f64, f64, f64, f64)> = None;
    for &tw in &tread_widths {
        for &rc in &crown_radii {
            let mut trial = spec.clone();
            trial.geometry.tread_width_m = tw;
            trial.geometry.tread_crown_radius_m = rc;
            let built;
            let mesh = if remesh {
                let m = mesher.expect("resolve meshed the spec, so there is a mesher");
                let m_built = static_spec(trial, c).and_then(|t| m.mesh(&t).map_err(Error::Mesher));
                built = match m_built {
                    Ok(mesh) => mesh,
                    Err(e) => {
                        eprintln!(
                            "tire-static calibrate: tread width {:.1} mm, crown radius {:.1} mm cannot be meshed: {e}",
                            1e3 * tw,
                            1e3 * rc
                        );
                        continue;
                    }
                };
                &built
            } else {
                &r.mesh
            };
            for &ep in &plies {
                for &eb in &belts {
                    let mats = materials(mesh, r.rubber, Some(ep), Some(eb));
                    let tm = TireModel::build(mesh, &mats, "the tire mesh")?;
                    let case = StaticCase {
                        inflation_pa: r.pressure,
                        loads_n: vec![load],
                        options: options(c),
                    };
                    let trial = format!(
                        "tread width {:.1} mm, crown radius {:.1} mm, E_ply {:.0} MPa, E_belt {:.0} MPa",
                        1e3 * tw,
                        1e3 * rc,
                        ep / 1e6,
                        eb / 1e6
                    );
                    let res = match run_static(&tm, &case, |_| ()) {
                        Ok((res, _)) => res,
                        Err(f) => {
                            eprintln!(
                                "tire-static calibrate: {trial} did not converge: {}",
                                f.error
                            );
                            continue;
                        }
                    };
                    let p = &res.points[0];
                    let (el, ew) = errors(p, length, width);
                    table.push(&[
                        1e3 * tw,
                        1e3 * rc,
                        ep / 1e6,
                        eb / 1e6,
                        1e3 * p.length_m,
                        100.0 * el,
                        1e3 * p.width_m,
                        100.0 * ew,
                    ]);
                    let score = calibration_score(el, ew);
                    if c.verbose {
                        eprintln!(
                            "tire-static calibrate: {trial} -> {:.1} x {:.1} mm",
                            1e3 * p.length_m,
                            1e3 * p.width_m
                        );
                    }
                    if best.is_none_or(|b| score < b.0) {
                        best = Some((score, tw, rc, ep, eb, p.length_m, p.width_m));
                    }
                }
            }
        }
    }
    table.write(&out.join("calibration.csv"))?;
    let Some((score, tw, rc, ep, eb, l, w)) = best else {
        return Err(Error::Usage(
            "no trial of the calibration grid converged".into(),
        ));
    };
    let mut cal = spec.clone();
    cal.geometry.tread_width_m = tw;
    cal.geometry.tread_crown_radius_m = rc;
    for s in &mut cal.rebar {
        match layer_kind(&s.layer.name) {
            Some("ply") => s.layer.material.youngs_modulus_pa = ep,
            Some("belt") => s.layer.material.youngs_modulus_pa = eb,
            _ => {}
        }
    }
    prov.parameter("calibrated_e_ply_pa", ep)
        .parameter("calibrated_e_belt_pa", eb)
        .parameter("calibrated_tread_width_m", tw)
        .parameter("calibrated_tread_crown_radius_m", rc);
    write_document(
        &out.join("calibrated_tire.ron"),
        &Document::new(cal, prov.finish(RunOutcome::Completed)),
    )?;
    let mut s = Summary::new();
    s.num("calibrated_e_ply", ep / 1e6, "MPa")
        .num("calibrated_e_belt", eb / 1e6, "MPa")
        .num("calibrated_tread_width", 1e3 * tw, "mm")
        .num("calibrated_crown_radius", 1e3 * rc, "mm")
        .num("footprint_length", 1e3 * l, "mm")
        .num("footprint_width", 1e3 * w, "mm")
        .num("measured_length", 1e3 * length, "mm")
        .num("measured_width", 1e3 * width, "mm")
        .num("largest_error", 100.0 * score, "%")
        .num("wall_time", started.elapsed().as_secs_f64(), "s");
    s.write(&out.join("summary.csv"))?;
    Ok(s)
}
