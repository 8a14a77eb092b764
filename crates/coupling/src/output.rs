//! The files of a `hydroplane tire` run: per speed the print of the contact patch
//! (`patch_<V>kmh.png`, the dry one beside it), the water pressure on the pavement
//! (`pressure_<V>kmh.png`) and VTU of the tire and the water (`tire_<V>kmh.vtu`,
//! `water_<V>kmh.vtu`); for the run `speeds.csv`, `passes.csv`, the force plot `forces.png`,
//! `summary.csv` and the `hydro` state that says how the run ended.

use crate::error::Error;
use crate::point::PointRun;
use crate::stage::{hydroplaning_speed, Config, Inputs};
use roadgrip_fem::vtu::{CellType, DataArray, UnstructuredGrid};
use roadgrip_hydro::empirical::{nasa_locked_kmh, nasa_rolling_kmh};
use roadgrip_hydro::fluid::Fluid;
use roadgrip_hydro::rigid_tire::fit_lift;
use roadgrip_plot::{Chart, FieldImage, Series};
use roadgrip_state::hydro::{CoupledPoint, Hydro, SpeedPoint};
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::summary::Summary;
use roadgrip_state::table::Table;
use roadgrip_state::{write_document, Document, RunOutcome};
use std::path::Path;

/// File stem of `what` at speed `v` (m/s): `what_80kmh`.
pub fn stem(what: &str, v: f64) -> String {
    format!("{what}_{:.0}kmh", v * 3.6)
}

/// Water fractions below this are left out of the water's VTU.
const WET: f64 = 1e-3;

/// The wet cells of `fluid` as hexahedra with their water fraction, pressure and velocity.
pub fn water_vtu(fluid: &Fluid) -> UnstructuredGrid {
    let g = &fluid.grid;
    let mut out = UnstructuredGrid::default();
    let (mut frac, mut pres, mut vel) = (Vec::new(), Vec::new(), Vec::new());
    for c in 0..g.cells() {
        if fluid.f[c] < WET {
            continue;
        }
        let ijk = g.ijk(c);
        let lo: [f64; 3] = std::array::from_fn(|a| g.origin[a] + ijk[a] as f64 * g.dx);
        let base = out.points.len();
        for k in 0..2 {
            for (i, j) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
                out.points.push([
                    lo[0] + i as f64 * g.dx,
                    lo[1] + j as f64 * g.dx,
                    lo[2] + k as f64 * g.dx,
                ]);
            }
        }
        out.push_cell(
            CellType::Hexahedron,
            &std::array::from_fn::<usize, 8, _>(|q| base + q),
        );
        frac.push(fluid.f[c]);
        pres.push(fluid.p[c]);
        for d in 0..3 {
            let nf = g.face_dims(d);
            let at = |ijk: [usize; 3]| ijk[0] + nf[0] * (ijk[1] + nf[1] * ijk[2]);
            let mut up = ijk;
            up[d] += 1;
            vel.push(0.5 * (fluid.u[d][at(ijk)] + fluid.u[d][at(up)]));
        }
    }
    out.cell_data
        .push(DataArray::scalar("water_fraction", frac));
    out.cell_data.push(DataArray::scalar("pressure_pa", pres));
    out.cell_data.push(DataArray::vector("velocity_m_s", vel));
    out
}

/// The files of one speed.
pub fn write_point(r: &PointRun, out: &Path, plots: bool) -> Result<(), Error> {
    let v = r.point.speed_m_s;
    water_vtu(&r.outcome.fluid).write(&out.join(stem("water", v) + ".vtu"))?;
    if !plots {
        return Ok(());
    }
    let kmh = v * 3.6;
    roadgrip_structure::output::write_print(
        &r.dry.patch.image,
        &format!(
            "dry contact patch before the water, {:.0} cm^2 (kPa)",
            r.dry.patch.area_m2 * 1e4
        ),
        &out.join(stem("patch_dry", v) + ".png"),
    )?;
    roadgrip_structure::output::write_print(
        &r.wet.patch.image,
        &format!(
            "contact patch at {kmh:.0} km/h, {:.0} cm^2, {:.0} % taken by the water (kPa)",
            r.wet.patch.area_m2 * 1e4,
            100.0 * r.point.wetted_fraction
        ),
        &out.join(stem("patch", v) + ".png"),
    )?;
    let g = &r.outcome.fluid.grid;
    let (nx, ny) = (g.n[0], g.n[1]);
    let values: Vec<f64> = (0..nx * ny)
        .map(|c| {
            let solid = r
                .outcome
                .fluid
                .body
                .as_ref()
                .is_some_and(|b| b.phi[c] >= 0.5);
            if solid || r.outcome.fluid.f[c] < WET {
                f64::NAN
            } else {
                r.outcome.fluid.p[c] * 1e-3
            }
        })
        .collect();
    let mm = |x: f64| 1e3 * x;
    FieldImage {
        title: format!("water pressure on the pavement at {kmh:.0} km/h (half tire)"),
        values: &values,
        nx,
        ny,
        extent: (
            (mm(g.origin[0]), mm(g.origin[0] + nx as f64 * g.dx)),
            (0.0, mm(ny as f64 * g.dx)),
        ),
        x_label: "x, direction of travel (mm)".into(),
        y_label: "y from the centre plane (mm)".into(),
        value_label: "pressure (kPa)".into(),
    }
    .write(&out.join(stem("pressure", v)))?;
    Ok(())
}

/// The NASA speed for this run's slip (rolling, or locked at slip ratio 1), km/h.
fn nasa_kmh(cfg: &Config, inp: &Inputs) -> f64 {
    let p = inp.footprint.inflation_pa / 1e3;
    if cfg.slip_ratio >= 1.0 {
        nasa_locked_kmh(p)
    } else {
        nasa_rolling_kmh(p)
    }
}

fn status(failure: Option<&Error>) -> String {
    match failure {
        None => "completed".into(),
        Some(Error::Interrupted(m)) => format!("interrupted: {m}"),
        Some(e) => format!("failed: {e}"),
    }
}

/// The run's headline results, found once for the summary and the state.
pub struct Headline {
    /// Hydroplaning speed, m/s, and how it was found ([`hydroplaning_speed`]).
    pub speed_m_s: Option<f64>,
    pub method: &'static str,
    /// C_L = 2 L / (rho V^2 A) fitted over the speeds, A the footprint's area.
    pub lift_coefficient: Option<f64>,
}

impl Headline {
    pub fn of(inp: &Inputs, runs: &[PointRun]) -> Self {
        let fp = &inp.footprint;
        let points: Vec<_> = runs.iter().map(|r| r.point.clone()).collect();
        let (speed_m_s, method) = hydroplaning_speed(&points, fp.result.load_n);
        let lifts: Vec<SpeedPoint> = points.iter().map(speed_point).collect();
        let lift_coefficient = (!lifts.is_empty())
            .then(|| fit_lift(&lifts, fp.result.area_m2).0)
            .filter(|c| c.is_finite());
        Headline {
            speed_m_s,
            method,
            lift_coefficient,
        }
    }
}

/// The summary rows.
pub fn summary(
    cfg: &Config,
    inp: &Inputs,
    runs: &[PointRun],
    head: &Headline,
    failure: Option<&Error>,
) -> Summary {
    let fp = &inp.footprint;
    let load = fp.result.load_n;
    let points: Vec<_> = runs.iter().map(|r| r.point.clone()).collect();
    let balance = points
        .iter()
        .map(|p| (p.axle_load_n - load).abs() / load)
        .fold(0.0, f64::max);
    let mut s = Summary::new();
    s.num(
        "hydroplaning_speed",
        head.speed_m_s.map_or(f64::NAN, |v| v * 3.6),
        "km/h",
    )
    .text("hydroplaning_speed_method", head.method, "-")
    .num("nasa_speed", nasa_kmh(cfg, inp), "km/h")
    .num(
        "lift_coefficient",
        head.lift_coefficient.unwrap_or(f64::NAN),
        "-",
    )
    .num("wall_time", runs.iter().map(|r| r.wall_s).sum::<f64>(), "s")
    .num(
        "mass_error",
        runs.iter()
            .map(|r| r.outcome.record.mass_error_rel)
            .fold(0.0, f64::max),
        "-",
    )
    .text("tire", &fp.tire, "-")
    .num("wheel_load", load, "N")
    .num("inflation_pressure", fp.inflation_pa, "Pa")
    .num("water_depth", cfg.water_depth, "m")
    .num("cell", cfg.cell, "m")
    .num("film_cells", cfg.water_depth / cfg.cell, "-")
    .num("slip_ratio", cfg.slip_ratio, "-")
    .num("footprint_area", fp.result.area_m2, "m^2")
    .num("speeds_run", runs.len() as f64, "-")
    .num(
        "speeds_converged",
        points.iter().filter(|p| p.converged).count() as f64,
        "-",
    )
    .num("max_force_balance_error", balance, "-")
    .num(
        "coupling_passes",
        points.iter().map(|p| p.iterations).sum::<usize>() as f64,
        "-",
    )
    .text("status", &status(failure), "-");
    s
}

fn speed_point(p: &CoupledPoint) -> SpeedPoint {
    SpeedPoint {
        speed_m_s: p.speed_m_s,
        lift_n: p.lift_n,
        drag_n: p.drag_n,
        contact_force_n: p.contact_force_n,
        min_gap_m: p.min_gap_m,
    }
}

/// `speeds.csv`, `passes.csv`, the force plot and the `hydro` state.
pub fn write_run(
    cfg: &Config,
    inp: &Inputs,
    runs: &[PointRun],
    head: &Headline,
    failure: Option<&Error>,
    out: &Path,
    prov: ProvenanceBuilder,
) -> Result<(), Error> {
    let fp = &inp.footprint;
    let load = fp.result.load_n;
    let mut t = Table::new(&[
        "speed_km_h",
        "lift_n",
        "contact_force_n",
        "drag_n",
        "fx_n",
        "fy_n",
        "wetted_fraction",
        "omega_rad_s",
        "applied_lift_n",
        "axle_load_n",
        "force_balance_error",
        "contact_area_m2",
        "min_gap_m",
        "passes",
        "converged",
        "lift_residual",
        "hydroplaned",
        "rubber_shear_modulus_pa",
        "mass_error",
        "wall_time_s",
    ]);
    for r in runs {
        let p = &r.point;
        t.push(&[
            p.speed_m_s * 3.6,
            p.lift_n,
            p.contact_force_n,
            p.drag_n,
            p.fx_n,
            p.fy_n,
            p.wetted_fraction,
            p.omega_rad_s,
            p.applied_lift_n,
            p.axle_load_n,
            (p.axle_load_n - load) / load,
            p.contact_area_m2,
            p.min_gap_m,
            p.iterations as f64,
            f64::from(u8::from(p.converged)),
            p.lift_residual,
            f64::from(u8::from(p.hydroplaned)),
            p.rubber_shear_modulus_pa,
            r.outcome.record.mass_error_rel,
            r.wall_s,
        ]);
    }
    t.write(&out.join("speeds.csv"))?;
    let mut passes = Table::new(&[
        "speed_km_h",
        "pass",
        "lift_n",
        "applied_lift_n",
        "residual",
        "relaxation",
        "steps",
    ]);
    for r in runs {
        for (k, p) in r.outcome.passes.iter().enumerate() {
            passes.push(&[
                r.point.speed_m_s * 3.6,
                (k + 1) as f64,
                p.lift_n,
                p.applied_lift_n,
                p.residual,
                p.omega,
                p.steps as f64,
            ]);
        }
    }
    passes.write(&out.join("passes.csv"))?;
    let points: Vec<_> = runs.iter().map(|r| r.point.clone()).collect();
    let nasa = nasa_kmh(cfg, inp);
    if cfg.plots && !points.is_empty() {
        let vmax = points
            .iter()
            .map(|p| p.speed_m_s * 3.6)
            .fold(nasa, f64::max);
        let series = |name: &str, f: fn(&CoupledPoint) -> f64| {
            Series::points(
                name,
                points.iter().map(|p| (p.speed_m_s * 3.6, f(p))).collect(),
            )
        };
        let mut chart = Chart::new(
            &format!(
                "{} at {:.0} kPa, {:.0} N, {:.1} mm of water",
                fp.tire,
                fp.inflation_pa / 1e3,
                load,
                cfg.water_depth * 1e3
            ),
            "speed (km/h)",
            "force (N)",
        )
        .with(series("water lift", |p| p.lift_n))
        .with(series("road contact force", |p| p.contact_force_n))
        .with(series("water drag", |p| p.drag_n))
        .with(Series::line("wheel load", vec![(0.0, load), (vmax, load)]))
        .with(Series::line("NASA", vec![(nasa, 0.0), (nasa, load)]));
        if let Some(v) = head.speed_m_s {
            chart = chart.with(Series::line(
                "hydroplaning (this run)",
                vec![(v * 3.6, 0.0), (v * 3.6, load)],
            ));
        }
        chart.write(&out.join("forces"))?;
    }
    let hydro = Hydro {
        inflation_pa: fp.inflation_pa,
        water_depth_m: cfg.water_depth,
        empirical: roadgrip_hydro::empirical::smooth_tire_on_film(
            fp.inflation_pa,
            cfg.water_depth,
        )?,
        speeds: points.iter().map(speed_point).collect(),
        lift_coefficient: head.lift_coefficient,
        hydroplaning_speed_m_s: head.speed_m_s,
        footprint_area_m2: Some(fp.result.area_m2),
        load_n: Some(load),
        solver: runs.iter().map(|r| r.outcome.record.clone()).collect(),
        coupled: points,
    };
    let outcome = match failure {
        None => RunOutcome::Completed,
        Some(Error::Interrupted(m)) => RunOutcome::Interrupted { at: m.clone() },
        Some(e) => RunOutcome::Failed {
            message: e.to_string(),
        },
    };
    write_document(
        &out.join("hydro.ron"),
        &Document::new(hydro, prov.finish(outcome)),
    )?;
    Ok(())
}
