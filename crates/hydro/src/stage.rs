//! Stage 6, part I, as a typed call: the empirical hydroplaning speeds at one inflation
//! pressure (thesis 6.4), their table, charts against pressure and water depth, and state.
//! [`Config`] holds the models' inputs in SI; the command line (`hydroplane empirical`) only
//! parses into it, the chain builds one directly.

use crate::cli::report::write_state;
use crate::empirical::{self, Inputs, KMH_M_S};
use crate::Error;
use roadgrip_plot::{Chart, Series};
use roadgrip_state::atomic::create_dir;
use roadgrip_state::hydro::Hydro;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::summary::Summary;
use roadgrip_state::table::Table;
use roadgrip_state::RunOutcome;
use std::path::Path;

/// One run of the stage: the inputs of the empirical models, SI.
pub type Config = Inputs;

/// Evaluate, tabulate and plot the empirical models into `out` (`empirical.csv`,
/// `summary.csv`, `hydro.ron`, the charts against pressure and water depth). The inputs are
/// checked before anything is written.
pub fn run(inp: &Config, out: &Path) -> Result<Summary, Error> {
    let preds = empirical::evaluate(inp)?;
    let _lock = roadgrip_state::lock::OutputLock::acquire(out, "hydroplane empirical")?;
    let mut prov = ProvenanceBuilder::new("hydroplane empirical", env!("CARGO_PKG_VERSION"));
    prov.parameter("inflation_pa", inp.pressure_pa)
        .parameter("spin_down_pct", inp.spin_down_pct);
    let optional = [
        ("water_depth_m", inp.water_depth_m),
        ("mtd_m", inp.mtd_m),
        ("tread_depth_m", inp.tread_depth_m),
        ("footprint_aspect", inp.footprint_aspect),
    ];
    for (name, v) in optional {
        if let Some(v) = v {
            prov.parameter(name, v);
        }
    }
    if let Some(k) = inp.wambold_k {
        prov.parameter("wambold_k", format!("{k:?}"));
    }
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
    write_state(out, hydro, &prov, RunOutcome::Completed)?;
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
    // one line per model that predicts along the axis
    let lines =
        |mut chart: Chart, names: &[&str], vary: &dyn Fn(f64) -> Inputs, xs: &[f64], scale: f64| {
            for name in names {
                let pts = curve(name, vary, xs, scale);
                if !pts.is_empty() {
                    chart = chart.with(Series::line(name, pts));
                }
            }
            chart
        };
    let pressures: Vec<f64> = (0..=30).map(|i| 100e3 + 10e3 * i as f64).collect();
    let by_p = |p: f64| Inputs {
        pressure_pa: p,
        ..inp.clone()
    };
    let chart = Chart::new(
        "Hydroplaning speed vs inflation pressure",
        "inflation pressure (kPa)",
        "hydroplaning speed (km/h)",
    );
    let names = [
        "nasa_rolling",
        "nasa_locked",
        "lift_balance_cl_0.7",
        "horne_far",
        "horne_spindown",
        "gallaway_1979",
    ];
    lines(chart, &names, &by_p, &pressures, 1e-3).write(&out.join("speed_vs_pressure"))?;
    let depths: Vec<f64> = (0..=40).map(|i| 0.5e-3 + 0.25e-3 * i as f64).collect();
    let by_t = |t: f64| Inputs {
        water_depth_m: Some(t),
        mtd_m: inp.mtd_m.or(Some(1e-3)),
        tread_depth_m: inp.tread_depth_m.or(Some(8e-3)),
        ..inp.clone()
    };
    let chart = Chart::new(
        "Hydroplaning speed vs water depth (MTD, tread depth as given or 1 mm, 8 mm)",
        "water film thickness (mm)",
        "hydroplaning speed (km/h)",
    );
    let names = [
        "nasa_rolling",
        "agarwal_henry",
        "huebner",
        "gallaway_1979",
        "pavdrn",
    ];
    lines(chart, &names, &by_t, &depths, 1e3).write(&out.join("speed_vs_water_depth"))?;
    Ok(())
}
