//! `hydroplane dambreak`: the collapse of a water column against Martin & Moyce (1952), its
//! front history, chart and state.

use super::report::{finish_solver_run, solver_summary};
use super::{opt_quantity, quantity};
use crate::{dambreak, Error};
use roadgrip_plot::{Chart, Series};
use roadgrip_state::atomic::create_dir;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::summary::Summary;
use roadgrip_state::table::Table;
use roadgrip_state::units::Dimension;
use std::path::PathBuf;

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

pub(super) fn run_dambreak(a: &DamBreakArgs) -> Result<Summary, Error> {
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
