//! The `hydroplane` command line, shared by the `hydroplane` binary and `roadgrip hydroplane`.

use crate::empirical::{self, Inputs, KMH_M_S};
use crate::{dambreak, rigid_tire, runner, still_water, Error};
use clap::{Parser, Subcommand};
use roadgrip_plot::{Chart, Series};
use roadgrip_state::atomic::create_dir;
use roadgrip_state::hydro::{EmpiricalSpeed, Hydro, SolverRecord};
use roadgrip_state::provenance::{InputFile, ProvenanceBuilder};
use roadgrip_state::summary::Summary;
use roadgrip_state::table::Table;
use roadgrip_state::units::{parse_list, parse_quantity, Dimension};
use roadgrip_state::{write_document, Document, RunOutcome};
use std::path::{Path, PathBuf};

#[derive(Parser, Debug, Clone)]
#[command(
    name = "hydroplane",
    version,
    about = "Hydroplaning: empirical speeds and the VOF water-film solver"
)]
pub struct Args {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug, Clone)]
pub enum Command {
    /// Empirical hydroplaning speeds (thesis 6.4) at one inflation pressure.
    Empirical(EmpiricalArgs),
    /// Collapse of a water column (width a, height 2a) vs Martin & Moyce (1952).
    Dambreak(DamBreakArgs),
    /// A tank of water at rest: hydrostatic pressure and spurious velocities.
    StillWater(StillWaterArgs),
    /// A rigid tire surface over a moving water film: lift, drag, lift-off speed.
    RigidTire(RigidTireArgs),
}

#[derive(clap::Args, Debug, Clone)]
pub struct EmpiricalArgs {
    /// Inflation pressure (gauge), e.g. 200kPa.
    #[arg(long, allow_hyphen_values = true)]
    pub pressure: String,
    /// Water film thickness above the texture, e.g. 5mm.
    #[arg(long)]
    pub water_depth: Option<String>,
    /// Mean texture depth of the pavement, e.g. 1mm.
    #[arg(long)]
    pub mtd: Option<String>,
    /// Tire tread depth, e.g. 8mm.
    #[arg(long)]
    pub tread_depth: Option<String>,
    /// Footprint aspect ratio width / length.
    #[arg(long)]
    pub footprint_aspect: Option<f64>,
    /// Wheel spin-down defining hydroplaning in Gallaway's model, %.
    #[arg(long, default_value_t = 10.0)]
    pub spin_down: f64,
    /// Wambold's five coefficients k1,k2,k3,k4,k5 (the thesis lists only four).
    #[arg(long)]
    pub wambold_k: Option<String>,
    #[arg(long)]
    pub out: PathBuf,
}

#[derive(clap::Args, Debug, Clone)]
pub struct DamBreakArgs {
    /// Cells per column width a.
    #[arg(long)]
    pub cells_per_a: usize,
    /// Column width a (height 2a, tank 4a).
    #[arg(long, default_value = "0.1461m")]
    pub a: String,
    /// End time: a bare number is the dimensionless T = t sqrt(2g/a); with a unit (0.25s) a time.
    #[arg(long, default_value = "3.0")]
    pub until_t: String,
    /// Sound speed of the water (default 10 x 2 sqrt(2 g a), Mach < 0.1).
    #[arg(long)]
    pub sound_speed: Option<String>,
    /// Kinematic viscosity, m^2/s (default inviscid).
    #[arg(long, default_value_t = 0.0)]
    pub viscosity: f64,
    #[arg(long)]
    pub out: PathBuf,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

#[derive(clap::Args, Debug, Clone)]
pub struct StillWaterArgs {
    /// 2 or 3 dimensions.
    #[arg(long, default_value_t = 2)]
    pub dim: usize,
    /// Water depth (not a multiple of the cell size, so the surface cuts cells).
    #[arg(long, default_value = "0.4137m")]
    pub depth: String,
    /// Tank width (and length in 3D).
    #[arg(long, default_value = "0.2m")]
    pub width: String,
    /// Cell size.
    #[arg(long, default_value = "10mm")]
    pub cell: String,
    /// Simulated time.
    #[arg(long, default_value = "1s")]
    pub until: String,
    #[arg(long)]
    pub out: PathBuf,
    #[arg(long)]
    pub quiet: bool,
}

#[derive(clap::Args, Debug, Clone)]
pub struct RigidTireArgs {
    /// Footprint state of the structure stage (footprint.ron): the loaded FE tire's deformed
    /// outer surface, with its wheel load, footprint area and inflation pressure.
    #[arg(long, conflicts_with_all = ["geometry", "load", "pressure"])]
    pub footprint: Option<PathBuf>,
    /// Geometric tire, used when no footprint is given: `piarc-165r15` (undeformed torus
    /// cut by the pavement plane at the deflection; not an FE footprint).
    #[arg(long)]
    pub geometry: Option<String>,
    /// Wheel load of the geometric tire (default 4kN; a footprint brings its own).
    #[arg(long)]
    pub load: Option<String>,
    /// Inflation pressure of the geometric tire, for the NASA comparison (default 200kPa).
    #[arg(long)]
    pub pressure: Option<String>,
    #[arg(long, default_value = "7mm")]
    pub water_depth: String,
    /// Water (and pavement) speeds relative to the axle.
    #[arg(long, default_value = "40,60,80,100,120km/h")]
    pub speeds: String,
    /// Cell size.
    #[arg(long, default_value = "4mm")]
    pub cell: String,
    /// Simulated time per speed in flow-throughs of the box (box length / speed).
    #[arg(long, default_value_t = 1.5)]
    pub flow_throughs: f64,
    #[arg(long)]
    pub out: PathBuf,
    #[arg(long)]
    pub quiet: bool,
}

/// Run the subcommand; returns its headline results (also written to `DIR/summary.csv`).
pub fn run(args: &Args) -> Result<Summary, Error> {
    let (out, program) = match &args.command {
        Command::Empirical(a) => (&a.out, "hydroplane empirical"),
        Command::Dambreak(a) => (&a.out, "hydroplane dambreak"),
        Command::StillWater(a) => (&a.out, "hydroplane still-water"),
        Command::RigidTire(a) => (&a.out, "hydroplane rigid-tire"),
    };
    let _lock = roadgrip_state::lock::OutputLock::acquire(out, program)?;
    match &args.command {
        Command::Empirical(a) => run_empirical(a),
        Command::Dambreak(a) => run_dambreak(a),
        Command::StillWater(a) => run_still_water(a),
        Command::RigidTire(a) => run_rigid_tire(a),
    }
}

fn quantity(text: &str, dim: Dimension, field: &str) -> Result<f64, Error> {
    parse_quantity(text, dim).map_err(|e| Error::input(field, e.to_string()))
}

fn opt_quantity(text: &Option<String>, dim: Dimension, field: &str) -> Result<Option<f64>, Error> {
    text.as_deref().map(|t| quantity(t, dim, field)).transpose()
}

fn outcome_of(rec: &SolverRecord) -> RunOutcome {
    if rec.status == "completed" {
        RunOutcome::Completed
    } else if rec.status.starts_with("interrupted") {
        RunOutcome::Interrupted {
            at: rec.status.clone(),
        }
    } else {
        RunOutcome::Failed {
            message: rec.status.clone(),
        }
    }
}

fn write_state(
    out: &Path,
    hydro: Hydro,
    prov: &ProvenanceBuilder,
    outcome: RunOutcome,
) -> Result<(), Error> {
    write_document(
        &out.join("hydro.ron"),
        &Document::new(hydro, prov.finish(outcome)),
    )?;
    Ok(())
}

/// The empirical inputs of the `empirical` subcommand.
pub fn empirical_inputs(a: &EmpiricalArgs) -> Result<Inputs, Error> {
    let wambold_k = match &a.wambold_k {
        Some(s) => {
            let v: Result<Vec<f64>, _> = s.split(',').map(|x| x.trim().parse::<f64>()).collect();
            match v {
                Ok(v) if v.len() == 5 && v.iter().all(|k| k.is_finite()) => {
                    Some([v[0], v[1], v[2], v[3], v[4]])
                }
                _ => {
                    return Err(Error::input(
                        "--wambold-k",
                        "expected five finite numbers k1,k2,k3,k4,k5",
                    ))
                }
            }
        }
        None => None,
    };
    Ok(Inputs {
        pressure_pa: quantity(&a.pressure, Dimension::Pressure, "--pressure")?,
        water_depth_m: opt_quantity(&a.water_depth, Dimension::Length, "--water-depth")?,
        mtd_m: opt_quantity(&a.mtd, Dimension::Length, "--mtd")?,
        tread_depth_m: opt_quantity(&a.tread_depth, Dimension::Length, "--tread-depth")?,
        footprint_aspect: a.footprint_aspect,
        spin_down_pct: a.spin_down,
        wambold_k,
    })
}

/// Evaluate, tabulate and plot the empirical models into `out`.
pub fn empirical_to_dir(
    inp: &Inputs,
    out: &Path,
    prov: &ProvenanceBuilder,
) -> Result<Summary, Error> {
    let preds = empirical::evaluate(inp)?;
    create_dir(out)?;
    let mut table = Table::new(&["name", "speed_kmh", "validity", "speed_m_s", "source"]);
    for p in &preds {
        table.push_cells(vec![
            p.name.to_string(),
            p.speed_m_s
                .map_or(String::new(), |v| format!("{:.3}", v / KMH_M_S)),
            p.validity.clone(),
            p.speed_m_s.map_or(String::new(), |v| format!("{v:.4}")),
            p.source.to_string(),
        ]);
    }
    table.write(&out.join("empirical.csv"))?;
    let mut s = Summary::new();
    s.num("inflation_pressure", inp.pressure_pa / 1e3, "kPa");
    if let Some(t) = inp.water_depth_m {
        s.num("water_depth", t * 1e3, "mm");
    }
    for p in &preds {
        if let Some(v) = p.speed_m_s {
            s.num(
                &format!("{}_speed", p.name),
                (v / KMH_M_S * 1000.0).round() / 1000.0,
                "km/h",
            );
        }
    }
    plot_empirical(inp, out)?;
    let hydro = Hydro {
        inflation_pa: inp.pressure_pa,
        water_depth_m: inp.water_depth_m.unwrap_or(0.0),
        empirical: preds
            .iter()
            .map(|p| EmpiricalSpeed {
                model: p.name.to_string(),
                speed_m_s: p.speed_m_s,
                validity: p.validity.clone(),
                source: p.source.to_string(),
            })
            .collect(),
        ..Hydro::default()
    };
    write_state(out, hydro, prov, RunOutcome::Completed)?;
    s.write(&out.join("summary.csv"))?;
    Ok(s)
}

fn plot_empirical(inp: &Inputs, out: &Path) -> Result<(), Error> {
    let curve = |name: &str, vary: &dyn Fn(f64) -> Inputs, xs: &[f64], scale: f64| {
        xs.iter()
            .filter_map(|&x| {
                let preds = empirical::evaluate(&vary(x)).ok()?;
                let p = preds.into_iter().find(|p| p.name == name)?;
                Some((x * scale, p.speed_m_s? / KMH_M_S))
            })
            .collect::<Vec<_>>()
    };
    let pressures: Vec<f64> = (0..=30).map(|i| 100e3 + 10e3 * i as f64).collect();
    let by_p = |p: f64| Inputs {
        pressure_pa: p,
        ..inp.clone()
    };
    let mut chart = Chart::new(
        "Hydroplaning speed vs inflation pressure",
        "inflation pressure (kPa)",
        "hydroplaning speed (km/h)",
    );
    for name in [
        "nasa_rolling",
        "nasa_locked",
        "lift_balance_cl_0.7",
        "horne_far",
        "horne_spindown",
        "gallaway_1979",
    ] {
        let pts = curve(name, &by_p, &pressures, 1e-3);
        if !pts.is_empty() {
            chart = chart.with(Series::line(name, pts));
        }
    }
    chart.write(&out.join("speed_vs_pressure"))?;
    let depths: Vec<f64> = (0..=40).map(|i| 0.5e-3 + 0.25e-3 * i as f64).collect();
    let by_t = |t: f64| Inputs {
        water_depth_m: Some(t),
        mtd_m: inp.mtd_m.or(Some(1e-3)),
        tread_depth_m: inp.tread_depth_m.or(Some(8e-3)),
        ..inp.clone()
    };
    let mut chart = Chart::new(
        "Hydroplaning speed vs water depth (MTD, tread depth as given or 1 mm, 8 mm)",
        "water film thickness (mm)",
        "hydroplaning speed (km/h)",
    );
    for name in [
        "nasa_rolling",
        "agarwal_henry",
        "huebner",
        "gallaway_1979",
        "pavdrn",
    ] {
        let pts = curve(name, &by_t, &depths, 1e3);
        if !pts.is_empty() {
            chart = chart.with(Series::line(name, pts));
        }
    }
    chart.write(&out.join("speed_vs_water_depth"))?;
    Ok(())
}

fn run_empirical(a: &EmpiricalArgs) -> Result<Summary, Error> {
    let inp = empirical_inputs(a)?;
    let mut prov = ProvenanceBuilder::new("hydroplane empirical", env!("CARGO_PKG_VERSION"));
    prov.parameter("pressure", &a.pressure);
    if let Some(t) = &a.water_depth {
        prov.parameter("water_depth", t);
    }
    empirical_to_dir(&inp, &a.out, &prov)
}

fn run_dambreak(a: &DamBreakArgs) -> Result<Summary, Error> {
    let width = quantity(&a.a, Dimension::Length, "--a")?;
    if width <= 0.0 || width.is_nan() {
        return Err(Error::input("--a", "must be a column width > 0 m"));
    }
    let until_s = if a.until_t.trim().ends_with('s') {
        quantity(&a.until_t, Dimension::Time, "--until-t")?
    } else {
        let t: f64 = a.until_t.trim().parse().map_err(|_| {
            Error::input(
                "--until-t",
                "expected a dimensionless T (3.0) or a time (0.25s)",
            )
        })?;
        t / dambreak::time_scale(width)
    };
    let cfg = dambreak::Config {
        a: width,
        cells_per_a: a.cells_per_a,
        until_s,
        sound_speed: opt_quantity(&a.sound_speed, Dimension::Speed, "--sound-speed")?,
        viscosity: a.viscosity,
        progress: !a.quiet,
    };
    let mut prov = ProvenanceBuilder::new("hydroplane dambreak", env!("CARGO_PKG_VERSION"));
    prov.parameter("cells_per_a", a.cells_per_a)
        .parameter("a", &a.a)
        .parameter("until_t", &a.until_t);
    let r = dambreak::run(&cfg)?;
    create_dir(&a.out)?;
    let mut t = Table::new(&["t_s", "x_front_m", "T", "Z", "column_height_m"]);
    for s in &r.samples {
        t.push(&[s.t_s, s.x_front_m, s.t_dimless, s.z, s.column_height_m]);
    }
    t.write(&a.out.join("front.csv"))?;
    let exp = dambreak::martin_moyce();
    let in_range: Vec<(f64, f64)> = exp
        .iter()
        .copied()
        .filter(|&(tt, z)| z <= 3.5 && dambreak::z_at(&r.samples, tt).is_some())
        .collect();
    let worst = in_range
        .iter()
        .map(|&(tt, z)| (dambreak::z_at(&r.samples, tt).unwrap_or(f64::NAN) - z).abs())
        .fold(0.0, f64::max);
    Chart::new(
        &format!(
            "Dam break, {} cells per a, vs Martin & Moyce (1952)",
            a.cells_per_a
        ),
        "T = t sqrt(2g/a)",
        "Z = x_front / a",
    )
    .with(Series::line(
        &format!("roadgrip VOF, N = {}", a.cells_per_a),
        r.samples.iter().map(|s| (s.t_dimless, s.z)).collect(),
    ))
    .with(Series::points("Martin & Moyce 1952, n^2 = 2", exp.clone()))
    .write(&a.out.join("front"))?;
    let rec = r.record.clone();
    let mut s = solver_summary(&rec);
    s.num("fraction_excursion", rec.fraction_excursion, "-")
        .num("sound_speed", r.sound_speed, "m/s")
        .num(
            "final_T",
            r.samples.last().map_or(0.0, |x| x.t_dimless),
            "-",
        )
        .num("final_Z", r.samples.last().map_or(0.0, |x| x.z), "-")
        .num("max_abs_dZ_vs_martin_moyce", worst, "-")
        .text("status", &rec.status, "-");
    finish_solver_run(&a.out, rec, &prov, s)
}

/// The rows every solver case reports: grid size, steps, speed and conservation.
fn solver_summary(rec: &SolverRecord) -> Summary {
    let mut s = Summary::new();
    s.num("cells", rec.cells as f64, "-")
        .num("steps", rec.steps as f64, "-")
        .num("wall_time", runner::wall_time(rec), "s")
        .num("cell_updates_per_s", rec.cell_updates_per_s.round(), "1/s")
        .num("mass_error", rec.mass_error_rel, "-");
    s
}

/// Write the `hydro` state and `summary.csv` of a solver case, then fail if the run did not
/// complete (so the files say how it ended either way).
fn finish_solver_run(
    out: &Path,
    rec: SolverRecord,
    prov: &ProvenanceBuilder,
    s: Summary,
) -> Result<Summary, Error> {
    let outcome = outcome_of(&rec);
    let hydro = Hydro {
        solver: vec![rec.clone()],
        ..Hydro::default()
    };
    write_state(out, hydro, prov, outcome)?;
    s.write(&out.join("summary.csv"))?;
    runner::check(&rec)?;
    Ok(s)
}

fn run_still_water(a: &StillWaterArgs) -> Result<Summary, Error> {
    let cfg = still_water::Config {
        dim: a.dim,
        depth: quantity(&a.depth, Dimension::Length, "--depth")?,
        width: quantity(&a.width, Dimension::Length, "--width")?,
        cell: quantity(&a.cell, Dimension::Length, "--cell")?,
        until_s: quantity(&a.until, Dimension::Time, "--until")?,
        progress: !a.quiet,
    };
    let mut prov = ProvenanceBuilder::new("hydroplane still-water", env!("CARGO_PKG_VERSION"));
    prov.parameter("dim", a.dim)
        .parameter("depth", &a.depth)
        .parameter("cell", &a.cell);
    let r = still_water::run(&cfg)?;
    create_dir(&a.out)?;
    let mut t = Table::new(&["z_m", "pressure_pa", "rho_g_depth_pa", "relative_error"]);
    for row in &r.profile {
        t.push(&[row.0, row.1, row.2, (row.1 - row.2) / row.2]);
    }
    t.write(&a.out.join("pressure.csv"))?;
    Chart::new("Still water: pressure vs height", "pressure (Pa)", "z (m)")
        .with(Series::points(
            "roadgrip VOF",
            r.profile.iter().map(|p| (p.1, p.0)).collect(),
        ))
        .with(Series::line(
            "rho g (h - z)",
            r.profile.iter().map(|p| (p.2, p.0)).collect(),
        ))
        .write(&a.out.join("pressure"))?;
    let rec = r.record.clone();
    let mut s = solver_summary(&rec);
    s.num("max_pressure_error", r.max_rel_pressure_error, "-")
        .num("max_spurious_velocity", r.max_spurious_velocity, "m/s")
        .text("status", &rec.status, "-");
    finish_solver_run(&a.out, rec, &prov, s)
}

fn run_rigid_tire(a: &RigidTireArgs) -> Result<Summary, Error> {
    let mut prov = ProvenanceBuilder::new("hydroplane rigid-tire", env!("CARGO_PKG_VERSION"));
    let tire = match &a.footprint {
        Some(path) => {
            prov.input(InputFile::hash(path)?)
                .parameter("footprint", path.display());
            rigid_tire::TireSource::Footprint(path.clone())
        }
        None => {
            let name = a.geometry.as_deref().unwrap_or("piarc-165r15");
            let load = a.load.as_deref().unwrap_or("4kN");
            let pressure = a.pressure.as_deref().unwrap_or("200kPa");
            prov.parameter("geometry", name)
                .parameter("load", load)
                .parameter("pressure", pressure);
            rigid_tire::TireSource::Geometry {
                name: name.to_string(),
                load_n: quantity(load, Dimension::Force, "--load")?,
                pressure_pa: quantity(pressure, Dimension::Pressure, "--pressure").and_then(
                    |p| {
                        roadgrip_state::operating::check_inflation_pa("--pressure", p)
                            .map_err(|problem| Error::input("--pressure", problem))?;
                        Ok(p)
                    },
                )?,
            }
        }
    };
    let cfg = rigid_tire::Config {
        tire,
        water_depth: quantity(&a.water_depth, Dimension::Length, "--water-depth")?,
        speeds: parse_list(&a.speeds, Dimension::Speed)
            .map_err(|e| Error::input("--speeds", e.to_string()))?,
        cell: quantity(&a.cell, Dimension::Length, "--cell")?,
        flow_throughs: a.flow_throughs,
        progress: !a.quiet,
    };
    prov.parameter("water_depth", &a.water_depth)
        .parameter("speeds", &a.speeds)
        .parameter("cell", &a.cell)
        .parameter("flow_throughs", a.flow_throughs);
    rigid_tire::run_to_dir(&cfg, &a.out, &prov)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::synthetic_footprint::FlattenedTorus;
    use roadgrip_state::footprint::Footprint;
    use roadgrip_state::read_document;

    fn tmp(name: &str) -> PathBuf {
        let d =
            std::env::temp_dir().join(format!("roadgrip-hydro-cli-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        d
    }

    fn dambreak(out: &Path, n: usize, c: Option<&str>) -> DamBreakArgs {
        DamBreakArgs {
            cells_per_a: n,
            a: "0.1461m".into(),
            until_t: "1.0".into(),
            sound_speed: c.map(str::to_string),
            viscosity: 0.0,
            out: out.to_path_buf(),
            quiet: true,
        }
    }

    #[test]
    fn test_unstable_dambreak_stops_with_message_and_failed_state() {
        // a sound speed below the flow speed breaks the advective CFL limit
        let out = tmp("unstable");
        let e = run_dambreak(&dambreak(&out, 8, Some("0.2m/s")))
            .unwrap_err()
            .to_string();
        assert!(e.contains("CFL") || e.contains("non-finite"), "{e}");
        assert!(!e.contains("--cfl"), "no such option: {e}");
        let doc = roadgrip_state::read_record::<Hydro>(&out.join("hydro.ron")).unwrap();
        assert!(matches!(doc.provenance.outcome, RunOutcome::Failed { .. }));
        let e = read_document::<Hydro>(&out.join("hydro.ron"))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("failed"),
            "a failed run's state is no input: {e}"
        );
        assert!(doc.payload.solver[0].status.starts_with("unstable"));
    }

    #[test]
    fn test_dambreak_refuses_one_cell_per_a() {
        let e = run_dambreak(&dambreak(&tmp("one"), 1, None))
            .unwrap_err()
            .to_string();
        assert!(e.contains("--cells-per-a"), "{e}");
    }

    fn rigid(footprint: Option<PathBuf>, out: PathBuf, speeds: &str) -> RigidTireArgs {
        RigidTireArgs {
            footprint,
            geometry: None,
            load: None,
            pressure: None,
            water_depth: "7mm".into(),
            speeds: speeds.into(),
            cell: "5mm".into(),
            flow_throughs: 1.0,
            out,
            quiet: true,
        }
    }

    fn write_footprint(dir: &Path, fp: Footprint) -> PathBuf {
        create_dir(dir).unwrap();
        let path = dir.join("footprint.ron");
        let prov = ProvenanceBuilder::new("test", "0").finish(RunOutcome::Completed);
        write_document(&path, &Document::new(fp, prov)).unwrap();
        path
    }

    #[test]
    fn test_rigid_tire_on_synthetic_footprint_lift_grows_with_speed() {
        let torus = FlattenedTorus::small();
        let fp = torus.footprint();
        let (area, load) = (fp.result.area_m2, fp.result.load_n);
        let dir = tmp("fp-run");
        let path = write_footprint(&dir, fp);
        let out = dir.join("hydro");
        let s = run_rigid_tire(&rigid(Some(path), out.clone(), "40,70,100km/h")).unwrap();
        let text = std::fs::read_to_string(out.join("summary.csv")).unwrap();
        assert!(text.contains("tire_shape,fe-footprint"), "{text}");
        let num = |k: &str| s.get(k).and_then(|v| v.parse::<f64>().ok()).unwrap();
        // the document's figures are the ones used
        assert_eq!(num("footprint_area"), area);
        assert_eq!(num("wheel_load"), load);
        assert!((num("rolling_radius") - (torus.outer_radius - torus.deflection)).abs() < 1e-12);
        assert_eq!(num("rim_caps"), 2.0);
        // placed on the road: the gap is zero over the flat patch, and the pavement cells the
        // body fills completely / touches at all bracket the document's patch area
        assert_eq!(num("min_gap"), 0.0);
        let (full, touched) = (
            num("patch_cells_full_area"),
            num("patch_cells_touched_area"),
        );
        println!("patch {full:.5} <= {area:.5} <= {touched:.5} m^2");
        assert!(
            full > 0.3 * area && full <= area && area <= touched,
            "{full} {area} {touched}"
        );
        let doc = read_document::<Hydro>(&out.join("hydro.ron")).unwrap();
        assert_eq!(doc.provenance.outcome, RunOutcome::Completed);
        assert_eq!(doc.provenance.inputs.len(), 1);
        let lift: Vec<f64> = doc.payload.speeds.iter().map(|p| p.lift_n).collect();
        println!("lift {lift:?} N, C_L {:?}", doc.payload.lift_coefficient);
        assert!(
            lift[0] > 0.0 && lift[1] > lift[0] && lift[2] > lift[1],
            "{lift:?}"
        );
        assert!(doc.payload.solver.iter().all(|r| r.mass_error_rel < 1e-10));
        assert!(s.get("liftoff_speed").is_some() && s.get("lift_coefficient").is_some());
        let csv = std::fs::read_to_string(out.join("lift.csv")).unwrap();
        assert_eq!(csv.lines().count(), 4, "{csv}");
        assert!(out.join("patch.png").exists() && out.join("lift.png").exists());
    }

    #[test]
    fn test_rigid_tire_body_sits_where_the_footprint_says() {
        let torus = FlattenedTorus::small();
        let body = crate::footprint_body::body_of(&torus.footprint(), "fp.ron").unwrap();
        let placed = rigid_tire::Placed::new(body, 0.007, 0.004).unwrap();
        let g = &placed.grid;
        let (l, w) = torus.patch_size();
        let phi = |x: f64, y: f64, k: usize| {
            let i = ((x - g.origin[0]) / g.dx).floor() as usize;
            let j = (y / g.dx).floor() as usize;
            placed.field.phi[i + g.n[0] * (j + g.n[1] * k)]
        };
        // solid on the road at the patch centre, water side beyond the patch ends and edge
        assert_eq!(phi(0.001, 0.001, 0), 1.0);
        assert_eq!(phi(0.5 * l + 0.012, 0.001, 0), 0.0);
        assert_eq!(phi(-0.5 * l - 0.012, 0.001, 0), 0.0);
        assert_eq!(phi(0.001, 0.5 * w + 0.012, 0), 0.0);
        // the patch moves with the pavement: body velocity -1 m/s (at 1 m/s) at its centre
        let i = ((0.001 - g.origin[0]) / g.dx).floor() as usize;
        let v = placed.field.velocity[i];
        assert!((v[0] + 1.0).abs() < 1e-3 && v[2].abs() < 1e-3, "{v:?}");
    }

    #[test]
    fn test_rigid_tire_refuses_bad_footprint_files_naming_file_and_field() {
        let dir = tmp("fp-bad");
        let out = dir.join("hydro");
        // an empty outer surface
        let mut fp = FlattenedTorus::small().footprint();
        fp.outer_surface = Default::default();
        let path = write_footprint(&dir, fp);
        let e = run_rigid_tire(&rigid(Some(path.clone()), out.clone(), "60km/h"))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("footprint.ron") && e.contains("outer_surface.triangles"),
            "{e}"
        );
        // a state of another kind
        let prov = ProvenanceBuilder::new("test", "0").finish(RunOutcome::Completed);
        write_document(&path, &Document::new(Hydro::default(), prov)).unwrap();
        let e = run_rigid_tire(&rigid(Some(path.clone()), out.clone(), "60km/h"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("footprint.ron") && e.contains("schema"), "{e}");
        // an unloaded tire
        let mut fp = FlattenedTorus::small().footprint();
        fp.result.area_m2 = 0.0;
        let path = write_footprint(&dir, fp);
        let e = run_rigid_tire(&rigid(Some(path), out.clone(), "60km/h"))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("footprint.ron") && e.contains("result.area_m2"),
            "{e}"
        );
        // a surface that does not reach the road plane
        let mut fp = FlattenedTorus::small().footprint();
        fp.result.loaded_radius_m += 0.005;
        let path = write_footprint(&dir, fp);
        let e = run_rigid_tire(&rigid(Some(path), out.clone(), "60km/h"))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("outer_surface.nodes") && e.contains("road plane"),
            "{e}"
        );
        // inward triangles
        let mut fp = FlattenedTorus::small().footprint();
        for t in &mut fp.outer_surface.triangles {
            t.swap(1, 2);
        }
        let path = write_footprint(&dir, fp);
        let e = run_rigid_tire(&rigid(Some(path), out.clone(), "60km/h"))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("outer_surface.triangles") && e.contains("outward"),
            "{e}"
        );
        // a missing file
        let e = run_rigid_tire(&rigid(Some(dir.join("none.ron")), out.clone(), "60km/h"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("none.ron"), "{e}");
        assert!(!out.join("summary.csv").exists(), "refused before any run");
    }

    #[test]
    fn test_rigid_tire_footprint_conflicts_with_geometric_load() {
        let e = Args::try_parse_from([
            "hydroplane",
            "rigid-tire",
            "--footprint",
            "f.ron",
            "--load",
            "3kN",
            "--out",
            "o",
        ])
        .unwrap_err()
        .to_string();
        assert!(e.contains("--load"), "{e}");
    }

    #[test]
    fn test_empirical_bad_wambold_coefficients_are_named() {
        let a = EmpiricalArgs {
            pressure: "200kPa".into(),
            water_depth: None,
            mtd: None,
            tread_depth: None,
            footprint_aspect: None,
            spin_down: 10.0,
            wambold_k: Some("1,2".into()),
            out: tmp("wk"),
        };
        let e = empirical_inputs(&a).unwrap_err().to_string();
        assert!(e.contains("--wambold-k"), "{e}");
    }

    fn empirical_at(pressure: &str, wambold_k: Option<&str>) -> EmpiricalArgs {
        EmpiricalArgs {
            pressure: pressure.into(),
            water_depth: None,
            mtd: None,
            tread_depth: None,
            footprint_aspect: None,
            spin_down: 10.0,
            wambold_k: wambold_k.map(str::to_string),
            out: tmp("absurd"),
        }
    }

    #[test]
    fn test_empirical_pressure_of_1e30_or_200_pa_is_refused() {
        for p in ["1e30", "200", "200Pa"] {
            let e = run_empirical(&empirical_at(p, None))
                .unwrap_err()
                .to_string();
            assert!(
                e.contains("--pressure") && e.contains("2000000"),
                "{p}: {e}"
            );
        }
        let e = run_empirical(&empirical_at("200", None))
            .unwrap_err()
            .to_string();
        assert!(e.contains("200kPa"), "the hint names the unit: {e}");
        assert!(!tmp("absurd").join("hydro.ron").exists(), "nothing written");
    }

    #[test]
    fn test_empirical_nan_in_wambold_k_is_refused() {
        let e = empirical_inputs(&empirical_at("200kPa", Some("1,NaN,3,4,5")))
            .unwrap_err()
            .to_string();
        assert!(e.contains("--wambold-k") && e.contains("finite"), "{e}");
    }

    #[test]
    fn test_dambreak_with_100000_cells_per_a_is_refused_with_the_memory_figure() {
        let out = tmp("huge_dambreak");
        let e = run_dambreak(&dambreak(&out, 100_000, None))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("--cells-per-a") && e.contains("GB") && e.contains("limit"),
            "{e}"
        );
    }

    #[test]
    fn test_still_water_with_1um_cells_is_refused_with_the_memory_figure() {
        let a = StillWaterArgs {
            dim: 3,
            depth: "0.4137m".into(),
            width: "0.2m".into(),
            cell: "1um".into(),
            until: "1s".into(),
            out: tmp("huge_still"),
            quiet: true,
        };
        let e = run_still_water(&a).unwrap_err().to_string();
        assert!(e.contains("--cell") && e.contains("limit"), "{e}");
    }

    #[test]
    fn test_rigid_tire_with_0_01mm_cells_is_refused_with_the_memory_figure() {
        let mut a = rigid(None, tmp("huge_rigid"), "80km/h");
        a.cell = "0.01mm".into();
        let t0 = std::time::Instant::now();
        let e = run_rigid_tire(&a).unwrap_err().to_string();
        assert!(e.contains("--cell") && e.contains("limit"), "{e}");
        assert!(
            t0.elapsed().as_secs_f64() < 2.0,
            "refused before the body is built at 0.01 mm (seconds of work)"
        );
    }
}
