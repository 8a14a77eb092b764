//! `hydroplane empirical`: the empirical hydroplaning speeds at one inflation pressure, their
//! table, charts against pressure and water depth, and state.

use super::report::write_state;
use super::{opt_quantity, quantity};
use crate::empirical::{self, Inputs, KMH_M_S};
use crate::Error;
use roadgrip_plot::{Chart, Series};
use roadgrip_state::atomic::create_dir;
use roadgrip_state::hydro::Hydro;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::summary::Summary;
use roadgrip_state::table::Table;
use roadgrip_state::units::Dimension;
use roadgrip_state::RunOutcome;
use std::path::{Path, PathBuf};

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
        empirical: preds.iter().map(|p| p.to_state()).collect(),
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

pub(super) fn run_empirical(a: &EmpiricalArgs) -> Result<Summary, Error> {
    let inp = empirical_inputs(a)?;
    let mut prov = ProvenanceBuilder::new("hydroplane empirical", env!("CARGO_PKG_VERSION"));
    prov.parameter("pressure", &a.pressure);
    if let Some(t) = &a.water_depth {
        prov.parameter("water_depth", t);
    }
    empirical_to_dir(&inp, &a.out, &prov)
}
