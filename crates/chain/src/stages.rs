//! The stages of the chain, in order, each with what it reads from the scenario (its cache key),
//! which upstream stages it reads from, the quantities its `summary.csv` holds and the call that
//! runs it. `roadgrip run` and `roadgrip sweep` both go through this table, so a stage is called
//! one way in both.

use crate::layout::{Upstream, FOOTPRINT, HEAT_SOURCE, MATERIAL, ROLLING, SURFACE, TIRE_MESH};
use crate::mesher::TireMesher;
use roadgrip_state::operating::Operating;
use roadgrip_state::scenario::Scenario;
use roadgrip_state::summary::Summary;
use roadgrip_state::tire_mesh::TireMesh;
use roadgrip_state::{read_document, InputFile};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// What a stage hands back: its headline results, or why it failed.
pub type StageResult = Result<Summary, String>;

/// The scenario inputs a stage reads, as (name, value) pairs.
pub type Inputs = Vec<(&'static str, String)>;

/// Everything a stage call needs: the scenario, its own output directory, where its upstream
/// stages wrote, and whether to draw its plots (a study's cases skip them).
pub struct StageCall<'a> {
    pub scenario: &'a Scenario,
    pub dir: PathBuf,
    pub upstream: &'a Upstream,
    pub plots: bool,
}

/// One stage of the chain.
pub struct Stage {
    pub name: &'static str,
    /// Upstream stages whose files this stage reads (when they ran); a study runs them too.
    pub needs: &'static [&'static str],
    /// Upstream stages whose files this stage reads if they ran in the same run or case, and
    /// does without otherwise (a study does not run them for it).
    pub uses: &'static [&'static str],
    /// The scenario inputs this stage reads, as (name, value) pairs: with the keys of its
    /// upstream stages they make its cache key. Files are named by their SHA-256.
    pub inputs: fn(&Scenario) -> Result<Inputs, String>,
    /// The quantities of its `summary.csv` a study may collect (`avg_*`: one per region).
    pub writes: &'static [&'static str],
    /// The rows shown on screen by `roadgrip run`.
    pub headline: &'static [&'static str],
    pub run: fn(&StageCall) -> StageResult,
}

impl Stage {
    /// Does this stage's summary hold `quantity` (a `prefix_*` entry matches any suffix)?
    pub fn writes(&self, quantity: &str) -> bool {
        self.writes.iter().any(|w| match w.strip_suffix('*') {
            Some(prefix) => quantity.starts_with(prefix) && quantity.len() > prefix.len(),
            None => *w == quantity,
        })
    }
}

/// The stages of the chain, in order. A stage joins here when its crate exists.
pub const STAGES: &[Stage] = &[
    Stage {
        name: "prony-fit",
        needs: &[],
        uses: &[],
        inputs: prony_inputs,
        writes: &[
            "n_terms",
            "g_inf",
            "wlf_c1",
            "wlf_c2",
            "t_ref",
            "rms_log10_storage",
            "rms_log10_loss",
            "rms_log10_complex",
            "rms_log10_storage_wlf",
            "rms_log10_loss_wlf",
        ],
        headline: &[
            "n_terms",
            "g_inf",
            "wlf_c1",
            "wlf_c2",
            "rms_log10_storage_wlf",
            "rms_log10_loss_wlf",
        ],
        run: prony_fit,
    },
    Stage {
        name: "tire-mesh",
        needs: &[],
        uses: &[],
        inputs: tire_inputs,
        writes: &[
            "tire",
            "nodes_2d",
            "elements_2d",
            "nodes_3d",
            "elements_3d",
            "volume_rubber",
            "section_area",
            "mass_rubber",
        ],
        headline: &[
            "tire",
            "elements_2d",
            "elements_3d",
            "volume_rubber",
            "mass_rubber",
        ],
        run: tire_mesh,
    },
    Stage {
        name: "pave-surface",
        needs: &[],
        uses: &[],
        inputs: |s| Ok(vec![("mix", s.mix.clone()), ("seed", s.seed.to_string())]),
        writes: &[
            "mpd",
            "etd",
            "rms_height",
            "porosity",
            "connected_porosity",
            "particles",
        ],
        headline: &["mpd", "etd", "rms_height", "porosity", "connected_porosity"],
        run: pave_surface,
    },
    Stage {
        name: "tire-static",
        needs: &["prony-fit"],
        uses: &[],
        inputs: |s| {
            let mut v = tire_inputs(s)?;
            v.push(("inflation_pa", s.operating.inflation_pa.to_string()));
            v.push(("load_n", s.operating.load_n.to_string()));
            Ok(v)
        },
        writes: &[
            "footprint_length",
            "footprint_width",
            "contact_area",
            "deflection",
        ],
        headline: &[
            "footprint_length",
            "footprint_width",
            "contact_area",
            "deflection",
            "wall_time",
        ],
        run: tire_static,
    },
    Stage {
        name: "tire-roll",
        needs: &["prony-fit", "tire-static"],
        uses: &[],
        inputs: |s| {
            let op = &s.operating;
            Ok(vec![
                ("speed_m_s", op.speed_m_s.to_string()),
                ("slip_ratio", op.slip_ratio.to_string()),
                ("slip_angle_deg", op.slip_angle_deg.to_string()),
                ("interface_mu", op.interface_mu().to_string()),
                ("rubber_c", op.rubber().to_string()),
            ])
        },
        writes: &[
            "effective_rolling_radius",
            "rolling_resistance_coefficient",
            "longitudinal_slip_stiffness",
            "cornering_stiffness",
            "fx_over_fz",
            "fy_over_fz",
        ],
        headline: &[
            "effective_rolling_radius",
            "rolling_resistance_coefficient",
            "fx_over_fz",
            "fy_over_fz",
            "wall_time",
        ],
        run: tire_roll,
    },
    Stage {
        name: "tire-roll-transient",
        needs: &["tire-roll", "pave-surface"],
        uses: &[],
        inputs: |_| Ok(vec![("length_m", TRANSIENT_LENGTH_M.to_string())]),
        writes: &[
            "mu_x",
            "mu_y",
            "mu_hysteretic",
            "mu_interface",
            "energy_error",
            "hourglass_fraction",
            "time_step",
            "steps",
            "element_updates_per_s",
        ],
        headline: &[
            "mu_x",
            "mu_hysteretic",
            "mu_interface",
            "energy_error",
            "wall_time",
        ],
        run: tire_roll_transient,
    },
    Stage {
        name: "dissipate",
        needs: &["tire-roll", "tire-mesh"],
        uses: &[],
        inputs: |_| Ok(vec![]),
        writes: &[
            "heat_total",
            "heat_viscous",
            "heat_friction",
            "friction_power",
            "rolling_resistance_from_dissipation",
            "rolling_resistance_from_axle",
            "energy_balance_error",
            "mapping_error",
            "heat_*",
        ],
        headline: &[
            "heat_total",
            "heat_viscous",
            "heat_friction",
            "rolling_resistance_from_dissipation",
            "energy_balance_error",
        ],
        run: dissipate,
    },
    Stage {
        name: "tire-heat",
        needs: &["prony-fit", "tire-mesh"],
        uses: &["dissipate"],
        inputs: |s| {
            let op = &s.operating;
            Ok(vec![
                ("load_n", op.load_n.to_string()),
                ("speed_m_s", op.speed_m_s.to_string()),
                ("ambient_c", op.ambient_c.to_string()),
                ("pavement_c", op.pavement_c.to_string()),
                ("contained_air_c", op.contained_air().to_string()),
            ])
        },
        writes: &[
            "peak_temperature",
            "avg_*",
            "heat_generated",
            "boundary_out",
            "relative_imbalance",
            "contact_fraction",
            "h_tread_air",
            "prescribed_rolling_loss",
        ],
        headline: &[
            "source",
            "peak_temperature",
            "avg_TREAD",
            "avg_SHOULDER",
            "avg_BELT_EDGE",
            "avg_SIDEWALL",
            "heat_generated",
        ],
        run: tire_heat,
    },
    Stage {
        name: "hydroplane",
        needs: &[],
        uses: &[],
        inputs: |s| Ok(vec![("inflation_pa", s.operating.inflation_pa.to_string())]),
        writes: &[
            "inflation_pressure",
            "nasa_rolling_speed",
            "nasa_locked_speed",
        ],
        headline: &["nasa_rolling_speed", "nasa_locked_speed"],
        run: hydroplane,
    },
    Stage {
        name: "hydroplane-tire",
        needs: &["tire-static", "prony-fit"],
        uses: &[],
        inputs: |_| {
            Ok(vec![
                ("water_depth_m", HYDRO_WATER_DEPTH_M.to_string()),
                ("speeds_of_nasa", format!("{HYDRO_SPEEDS_OF_NASA:?}")),
                ("cell_m", HYDRO_CELL_M.to_string()),
            ])
        },
        writes: &[
            "hydroplaning_speed",
            "nasa_speed",
            "lift_coefficient",
            "mass_error",
            "max_force_balance_error",
        ],
        headline: &[
            "hydroplaning_speed",
            "hydroplaning_speed_method",
            "nasa_speed",
            "lift_coefficient",
            "wall_time",
        ],
        run: hydroplane_tire,
    },
];

/// Stages of the design that are not built yet; a run names them instead of pretending.
pub const NOT_BUILT: &[&str] = &[];

/// The stage called `name`.
pub fn stage(name: &str) -> Option<&'static Stage> {
    STAGES.iter().find(|s| s.name == name)
}

/// The names of all stages, for messages.
pub fn stage_names() -> String {
    STAGES.iter().map(|s| s.name).collect::<Vec<_>>().join(", ")
}

/// A scenario file named by its content: `sha256:<hex>`.
fn file_key(path: &Path) -> Result<String, String> {
    InputFile::hash(path)
        .map(|f| format!("sha256:{}", f.sha256))
        .map_err(|e| e.to_string())
}

fn prony_inputs(s: &Scenario) -> Result<Inputs, String> {
    let rheology = match &s.rheology {
        Some(p) => file_key(p)?,
        None => "embedded".into(),
    };
    Ok(vec![
        ("rheology", rheology),
        ("modulus", s.modulus.clone()),
        ("t_ref_c", s.t_ref_c.to_string()),
    ])
}

fn tire_inputs(s: &Scenario) -> Result<Inputs, String> {
    let tire = if s.tire.ends_with(".ron") {
        file_key(Path::new(&s.tire))?
    } else {
        s.tire.clone()
    };
    Ok(vec![("tire", tire)])
}

/// The scenario's tire: a specification file (a `.ron` path) or a preset name.
enum ScenarioTire<'a> {
    Spec(PathBuf),
    Preset(&'a str),
}

fn scenario_tire(tire: &str) -> ScenarioTire<'_> {
    if tire.ends_with(".ron") {
        ScenarioTire::Spec(PathBuf::from(tire))
    } else {
        ScenarioTire::Preset(tire)
    }
}

/// Stage 1: the scenario's rheometer data (or the embedded synthetic DSR set) -> material.ron.
fn prony_fit(call: &StageCall) -> StageResult {
    use roadgrip_prony::csv_input::ModulusKind;
    use roadgrip_prony::stage::{run, Config, Data};
    let s = call.scenario;
    let mut cfg = Config::new(s.rheology.clone().map_or(Data::Embedded, Data::File));
    cfg.modulus = Some(match s.modulus.as_str() {
        "shear" => ModulusKind::Shear,
        "tensile" => ModulusKind::Tensile,
        other => {
            return Err(format!(
                "scenario field `modulus`: must be \"shear\" or \"tensile\", found \"{other}\""
            ))
        }
    });
    cfg.fit.t_ref_c = Some(s.t_ref_c);
    cfg.plots = call.plots;
    run(&cfg, &call.dir)
        .map(|o| o.summary)
        .map_err(|e| e.to_string())
}

/// Stage 2a on the scenario's tire: a preset name or a specification file.
fn tire_mesh(call: &StageCall) -> StageResult {
    use roadgrip_tiremesh::stage::{run, Config, Source};
    let source = match scenario_tire(&call.scenario.tire) {
        ScenarioTire::Spec(spec) => Source::Spec(spec),
        ScenarioTire::Preset(name) => Source::Preset(name.to_string()),
    };
    run(&Config::new(source), &call.dir).map_err(|e| e.to_string())
}

/// The chain's pavement patch (100 x 80 mm, m) and grid spacing (0.25 mm, m): about 0.3 s.
const PAVEMENT_PATCH_M: (f64, f64) = (0.100, 0.080);
const PAVEMENT_DX_M: f64 = 0.25e-3;

/// Stage 2b: the scenario's mix on the chain's patch.
fn pave_surface(call: &StageCall) -> StageResult {
    let s = call.scenario;
    let cfg =
        roadgrip_pavement::stage::Config::mix(&s.mix, s.seed, PAVEMENT_PATCH_M, PAVEMENT_DX_M);
    roadgrip_pavement::stage::run(&cfg, &call.dir).map_err(|e| e.to_string())
}

/// Stage 5 on the tire-mesh (and prony-fit) outputs, with the heat sources the dissipation
/// stage computed from the rolling tire when it ran, and otherwise the prescribed region
/// sources of a rolling loss P = C_rr * F_z * V (a study of the thermal stage alone).
fn tire_heat(call: &StageCall) -> StageResult {
    let op = &call.scenario.operating;
    let mesh_path = call.upstream.file("tire-mesh", TIRE_MESH).ok_or_else(|| {
        "tire-heat needs the cross-section mesh written by the tire-mesh stage, which has not run"
            .to_string()
    })?;
    let computed = call.upstream.file("dissipate", HEAT_SOURCE);
    let power =
        roadgrip_thermal::sources::ROLLING_RESISTANCE_COEFFICIENT * op.load_n * op.speed_m_s;
    let sources = match &computed {
        Some(file) => roadgrip_thermal::Sources::File(file.clone()),
        None => roadgrip_thermal::Sources::Regions(region_sources(&mesh_path, power)?),
    };
    let cfg = thermal_config(
        op,
        mesh_path,
        sources,
        call.upstream.file("prony-fit", MATERIAL),
        call.plots,
    );
    let mut s = roadgrip_thermal::stage::run(&cfg, &call.dir).map_err(|e| e.to_string())?;
    if computed.is_none() {
        s.num("prescribed_rolling_loss", power, "W");
    }
    Ok(s)
}

/// The thermal stage's run for the operating condition `op` on `mesh` with `sources` (and the
/// rubber's thermal constants from `material` when given).
pub fn thermal_config(
    op: &Operating,
    mesh: PathBuf,
    sources: roadgrip_thermal::Sources,
    material: Option<PathBuf>,
    plots: bool,
) -> roadgrip_thermal::Config {
    let mut cfg = roadgrip_thermal::Config::new(mesh, sources);
    cfg.material = material;
    cfg.ambient_c = Some(op.ambient_c);
    cfg.pavement_c = Some(op.pavement_c);
    cfg.air_c = Some(op.contained_air());
    cfg.speed_m_s = Some(op.speed_m_s);
    cfg.plots = plots;
    cfg
}

/// Stage 4: the heat sources of the rolling tire (tire-roll's last point) on the tire-mesh
/// stage's cross-section.
fn dissipate(call: &StageCall) -> StageResult {
    let rolling = call.upstream.file("tire-roll", ROLLING).ok_or_else(|| {
        "dissipate needs the rolling state written by the tire-roll stage, which has not run"
            .to_string()
    })?;
    let mesh = call.upstream.file("tire-mesh", TIRE_MESH).ok_or_else(|| {
        "dissipate needs the cross-section mesh written by the tire-mesh stage, which has not run"
            .to_string()
    })?;
    let mut cfg = roadgrip_dissipation::Config::new(rolling, mesh);
    cfg.plots = call.plots;
    roadgrip_dissipation::run(&cfg, &call.dir).map_err(|e| e.to_string())
}

/// The prescribed per-region rates (W/m^3) of a rolling loss `power_w` on the mesh in
/// `mesh_path`. The mesh file holds the 3D revolve too and takes longer to read than the
/// steady solve takes, so the rates are kept for the life of the process, keyed by the file
/// (path, length, modification time) and the power: a study's cases at one load and speed
/// read it once here.
fn region_sources(mesh_path: &Path, power_w: f64) -> Result<Vec<(String, f64)>, String> {
    type Key = (PathBuf, u64, std::time::SystemTime, u64);
    type Rates = Vec<(String, f64)>;
    static KNOWN: Mutex<BTreeMap<Key, Rates>> = Mutex::new(BTreeMap::new());
    let meta = std::fs::metadata(mesh_path).map_err(|e| format!("{}: {e}", mesh_path.display()))?;
    let key: Key = (
        mesh_path.to_path_buf(),
        meta.len(),
        meta.modified().map_err(|e| e.to_string())?,
        power_w.to_bits(),
    );
    if let Some(rates) = KNOWN.lock().expect("no panic while holding it").get(&key) {
        return Ok(rates.clone());
    }
    let mesh = read_document::<TireMesh>(mesh_path)
        .map_err(|e| e.to_string())?
        .payload;
    let volumes = roadgrip_thermal::model::cell_volumes(&mesh).map_err(|e| e.to_string())?;
    let rates = roadgrip_thermal::sources::rolling_loss_rates(&mesh, &volumes, power_w);
    KNOWN
        .lock()
        .expect("no panic while holding it")
        .insert(key, rates.clone());
    Ok(rates)
}

/// Stage 3 (static) on the scenario's tire, meshed at the spec's static-footprint density (its
/// `static_mesh`; the tire-mesh stage's finer section is for the thermal and rolling stages),
/// with prony-fit's material when that stage ran, inflated to the scenario's pressure and
/// loaded to half and then the full wheel load.
fn tire_static(call: &StageCall) -> StageResult {
    use roadgrip_structure::stage::{run, Case, Config, TireSource};
    let op = &call.scenario.operating;
    let tire = match scenario_tire(&call.scenario.tire) {
        ScenarioTire::Spec(spec) => TireSource::Spec(spec),
        ScenarioTire::Preset(name) => TireSource::Preset(name.to_string()),
    };
    let mut case = Case::new(tire);
    case.pressure_pa = op.inflation_pa;
    case.material = call.upstream.file("prony-fit", MATERIAL);
    // the chain reports the stages itself
    case.quiet = true;
    let cfg = Config {
        case,
        loads_n: vec![0.5 * op.load_n, op.load_n],
    };
    run(&cfg, &call.dir, Some(&TireMesher)).map_err(|e| e.to_string())
}

/// Stage 3b: steady rolling of the tire-static footprint with prony-fit's rubber at the
/// scenario's speed and interface friction: free rolling, then the scenario's slip ratio and
/// slip angle (each point continued from free rolling). The rubber is at the scenario's
/// rubber temperature, the ambient unless set (the footprint's relaxed print does not depend on
/// temperature, so a study of temperatures shares one footprint).
fn tire_roll(call: &StageCall) -> StageResult {
    let op = &call.scenario.operating;
    let footprint = call
        .upstream
        .file("tire-static", FOOTPRINT)
        .ok_or_else(|| {
            "tire-roll needs the footprint written by the tire-static stage, which has not run"
                .to_string()
        })?;
    let material = call.upstream.file("prony-fit", MATERIAL).ok_or_else(|| {
        "tire-roll needs the rubber written by the prony-fit stage, which has not run".to_string()
    })?;
    if op.slip_ratio >= 1.0 {
        return Err(format!(
            "tire-roll: the scenario's slip_ratio {} is a locked wheel, which does not roll; \
             steady rolling takes slip ratios below 1",
            op.slip_ratio
        ));
    }
    let mut cfg =
        roadgrip_rolling::stage::Config::new(footprint, material, op.speed_m_s, op.interface_mu());
    if op.slip_ratio != 0.0 {
        cfg.slip_ratios = vec![op.slip_ratio];
    }
    if op.slip_angle_deg != 0.0 {
        cfg.slip_angles_deg = vec![op.slip_angle_deg];
    }
    cfg.temperature = roadgrip_rolling::stage::RubberTemperature::Uniform(op.rubber());
    cfg.plots = call.plots;
    roadgrip_rolling::stage::run(&cfg, &call.dir).map_err(|e| e.to_string())
}

/// Texture the chain's transient run crosses, m: the window with the whole patch on the mix
/// is this length less nothing (the patch's centre crosses it), 5 ms at 70 km/h, and the run's
/// mesh grows with the arc the tire turns through (docs/transient.md).
const TRANSIENT_LENGTH_M: f64 = 0.1;

/// Stage 3c: the steady state at the scenario's slip rolled over the scenario's mix.
fn tire_roll_transient(call: &StageCall) -> StageResult {
    let op = &call.scenario.operating;
    let rolling = call.upstream.file("tire-roll", ROLLING).ok_or_else(|| {
        "tire-roll-transient needs the rolling state written by the tire-roll stage, which has \
         not run"
            .to_string()
    })?;
    let surface = call.upstream.file("pave-surface", SURFACE).ok_or_else(|| {
        "tire-roll-transient needs the surface written by the pave-surface stage, which has \
         not run"
            .to_string()
    })?;
    let mut cfg = roadgrip_rolling::transient::Config::new(
        rolling,
        Some(surface),
        op.slip_ratio,
        TRANSIENT_LENGTH_M,
    );
    cfg.slip_angle_deg = op.slip_angle_deg;
    cfg.mu = Some(op.interface_mu());
    cfg.plots = call.plots;
    roadgrip_rolling::transient::run::run(&cfg, &call.dir).map_err(|e| e.to_string())
}

/// Stage 6: the empirical hydroplaning speeds at the scenario's inflation pressure.
fn hydroplane(call: &StageCall) -> StageResult {
    let cfg = roadgrip_hydro::stage::Config::new(call.scenario.operating.inflation_pa);
    roadgrip_hydro::stage::run(&cfg, &call.dir).map_err(|e| e.to_string())
}

/// The deforming tire's water film in the chain: 7 mm of water (the case), 4 mm cells,
/// free rolling at two speeds below NASA's rolling-tire speed (where the coupled tire of this
/// stage hydroplanes: docs/validation.md), at most four coupling passes each.
const HYDRO_WATER_DEPTH_M: f64 = 0.007;
const HYDRO_CELL_M: f64 = 0.004;
const HYDRO_SPEEDS_OF_NASA: [f64; 2] = [0.75, 0.95];

/// Stage 6, part II: the scenario's tire (its footprint) in the water film at its pressure and
/// load, the hydroplaning speed next to NASA's (`hydroplane tire`).
fn hydroplane_tire(call: &StageCall) -> StageResult {
    let op = &call.scenario.operating;
    let footprint = call
        .upstream
        .file("tire-static", FOOTPRINT)
        .ok_or_else(|| {
            "hydroplane-tire needs the footprint written by the tire-static stage, which has \
             not run"
                .to_string()
        })?;
    let material = call.upstream.file("prony-fit", MATERIAL).ok_or_else(|| {
        "hydroplane-tire needs the rubber written by the prony-fit stage, which has not run"
            .to_string()
    })?;
    let nasa = roadgrip_hydro::empirical::nasa_rolling_kmh(op.inflation_pa / 1e3) / 3.6;
    let cfg = roadgrip_coupling::stage::Config {
        footprint,
        material,
        water_depth: HYDRO_WATER_DEPTH_M,
        speeds: HYDRO_SPEEDS_OF_NASA.iter().map(|f| f * nasa).collect(),
        slip_ratio: 0.0,
        slip_angle_deg: 0.0,
        surface: None,
        cell: HYDRO_CELL_M,
        rubber: roadgrip_coupling::stage::Rubber::ContactTime,
        coupling: roadgrip_coupling::scheme::Options {
            max_iterations: 4,
            tolerance: 0.03,
            ..Default::default()
        },
        quiet: true,
        plots: call.plots,
    };
    roadgrip_coupling::stage::run_to_dir(&cfg, &call.dir).map_err(|e| e.to_string())
}
