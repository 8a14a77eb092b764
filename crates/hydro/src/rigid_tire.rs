//! The rigid rolling tire over a water film (thesis 7.5.3): the tire's outer surface is fixed
//! in space and spins tangentially; pavement and water stream past at the driving speed. For
//! each speed the lift (vertical water force on the tire), the drag and the contact force
//! left to the pavement are averaged over the last third of the run; the lift coefficient is
//! C_L = 2 F_lift / (rho V^2 A_footprint) (thesis eq. 6.48), fitted over the speeds, and the
//! lift-off speed is where lift equals the wheel load, V = sqrt(2 W / (rho C_L A)).
//!
//! The tire is either the structure stage's loaded FE tire (`footprint` state, placed by
//! [`crate::footprint_body`]) or the geometric plane-cut tire ([`crate::tire_surface`]); both
//! become a [`TireBody`]. The box covers half the tire (slip wall at the centre plane y = 0,
//! forces doubled) and is sized from the part of the tire below its top
//! ([`TireBody::half_box`]): water enters at the front (+x) with the film depth, leaves at the
//! back and the outer side, the floor is the pavement moving at -V.
//!
//! What the rigid model misses: the tire does not deform, so the water wedge cannot lift the
//! tread off the road and the footprint stays in full contact at every speed (the gap stays
//! zero); the sidewall and tread do not bulge under the hydrodynamic pressure, so the
//! contact area does not shrink and the pressure does not redistribute; lift-off is found by
//! extrapolating lift = C_L q A to the load, not by a contact force that falls to zero.

use crate::body::{pressure_load, rasterize, DEFAULT_SUB};
use crate::empirical::{nasa_rolling_kmh, KMH_M_S};
use crate::fluid::{BodyField, Fluid, Params};
use crate::grid::{Grid, Side};
use crate::runner;
use crate::tire_body::TireBody;
use crate::tire_surface::TireShape;
use crate::{footprint_body, Error};
use roadgrip_plot::{Chart, FieldImage, Series};
use roadgrip_state::atomic::create_dir;
use roadgrip_state::hydro::{Hydro, SolverRecord, SpeedPoint};
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::summary::Summary;
use roadgrip_state::table::Table;
use roadgrip_state::trisurface::TriSurface;
use roadgrip_state::{write_document, Document, RunOutcome};
use std::path::{Path, PathBuf};

/// Where the tire surface comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum TireSource {
    /// The structure stage's `footprint` state: the loaded FE tire, with its wheel load,
    /// footprint area and inflation pressure.
    Footprint(PathBuf),
    /// A geometric plane-cut tire preset (`piarc-165r15`) at the given wheel load (N) and
    /// inflation pressure (Pa, for the NASA comparison).
    Geometry {
        name: String,
        load_n: f64,
        pressure_pa: f64,
    },
}

#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    pub tire: TireSource,
    /// Water film depth, m.
    pub water_depth: f64,
    /// Water speeds, m/s.
    pub speeds: Vec<f64>,
    /// Cell size, m.
    pub cell: f64,
    /// Simulated time in box lengths / speed.
    pub flow_throughs: f64,
    pub progress: bool,
}

impl Config {
    /// Check the parameters and build the tire body (reading the footprint state), before any
    /// run starts.
    pub fn validate(&self) -> Result<TireBody, Error> {
        for (name, v) in [
            ("--water-depth", self.water_depth),
            ("--cell", self.cell),
            ("--flow-throughs", self.flow_throughs),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(Error::input(name, format!("must be > 0, got {v}")));
            }
        }
        if self.speeds.is_empty() || self.speeds.iter().any(|&v| !(v > 0.0 && v.is_finite())) {
            return Err(Error::input("--speeds", "needs one or more speeds > 0"));
        }
        if self.cell > self.water_depth {
            return Err(Error::input(
                "--cell",
                format!(
                    "a cell of {:.1} mm cannot resolve a {:.1} mm film; use at most the film depth",
                    self.cell * 1e3,
                    self.water_depth * 1e3
                ),
            ));
        }
        if self.water_depth > 0.05 {
            return Err(Error::input(
                "--water-depth",
                "must be at most 50 mm (the box height)",
            ));
        }
        match &self.tire {
            TireSource::Footprint(path) => footprint_body::read(path),
            TireSource::Geometry {
                name,
                load_n,
                pressure_pa,
            } => {
                for (flag, v) in [("--load", *load_n), ("--pressure", *pressure_pa)] {
                    if !(v > 0.0 && v.is_finite()) {
                        return Err(Error::input(flag, format!("must be > 0, got {v}")));
                    }
                }
                match name.as_str() {
                    "piarc-165r15" => {
                        let shape = TireShape::piarc_165r15();
                        // The body at the requested cell takes long to build: size the grid on
                        // a coarse one first, so that a grid too large is refused at once.
                        let coarse = shape.body(self.cell.max(COARSE_CELL), *load_n, *pressure_pa);
                        crate::memory::check(
                            "--cell",
                            &grid_for(&coarse, self.water_depth, self.cell),
                            true,
                        )?;
                        Ok(shape.body(self.cell, *load_n, *pressure_pa))
                    }
                    g => Err(Error::input(
                        "--geometry",
                        format!("unknown tire \"{g}\", expected piarc-165r15"),
                    )),
                }
            }
        }
    }
}

/// The result at one speed.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedRun {
    pub point: SpeedPoint,
    /// (t, lift) history, s and N.
    pub history: Vec<(f64, f64)>,
    pub record: SolverRecord,
}

/// Cell size of the body that sizes the grid before the body at the requested cell is built, m.
const COARSE_CELL: f64 = 4e-3;

/// The half box of `body` over a film of `depth` in cells of `dx` (m).
pub fn grid_for(body: &TireBody, depth: f64, dx: f64) -> Grid {
    let hb = body.half_box(depth);
    let nx = ((hb.x.1 - hb.x.0) / dx).round() as usize;
    let ny = (hb.y / dx).round() as usize;
    let nz = (hb.height / dx).ceil() as usize;
    Grid::new(3, [nx, ny, nz], dx, [hb.x.0, 0.0, 0.0])
}

/// Courant number of the rigid-tire runs (the solver caps it at 80 % of its acoustic limit).
pub const RIGID_TIRE_CFL: f64 = 0.4;

/// The tire as the grid sees it, shared by every speed: the cut-cell geometry (solid
/// fraction, normals) is computed once because the shape is fixed in space, and the body
/// velocity, proportional to the speed, once at 1 m/s.
pub struct Placed {
    pub body: TireBody,
    pub grid: Grid,
    /// The rasterized body at a water speed of 1 m/s.
    pub field: BodyField,
    /// The surface with its node velocities at 1 m/s.
    pub surface: TriSurface,
}

impl Placed {
    /// The half box of `body` over a film of `depth` in cells of `dx` (m), and the body on it.
    pub fn new(body: TireBody, depth: f64, dx: f64) -> Result<Self, Error> {
        let grid = grid_for(&body, depth, dx);
        crate::memory::check("--cell", &grid, true)?;
        let surface = body.moving_surface(1.0);
        let field = rasterize(&grid, &surface, DEFAULT_SUB)?;
        Ok(Placed {
            body,
            grid,
            field,
            surface,
        })
    }

    /// The body field at water speed `speed` (m/s).
    pub fn field_at(&self, speed: f64) -> BodyField {
        let mut f = self.field.clone();
        for v in &mut f.velocity {
            for c in v.iter_mut() {
                *c *= speed;
            }
        }
        f
    }

    /// The solid fraction of the pavement cells (the bottom layer: the contact patch as the
    /// water sees it, half tire) as `stem.png` / `stem.svg`; white where there is no body.
    pub fn write_patch_image(&self, stem: &Path) -> Result<(), Error> {
        let g = &self.grid;
        let values: Vec<f64> = self.field.phi[..g.n[0] * g.n[1]]
            .iter()
            .map(|&p| if p > 0.0 { p } else { f64::NAN })
            .collect();
        let mm = |v: f64| 1e3 * v;
        FieldImage {
            title: format!(
                "{}: body in the pavement cells, footprint {:.0} cm^2",
                self.body.shape,
                1e4 * self.body.footprint_area
            ),
            values: &values,
            nx: g.n[0],
            ny: g.n[1],
            extent: (
                (mm(g.origin[0]), mm(g.origin[0] + g.n[0] as f64 * g.dx)),
                (0.0, mm(g.n[1] as f64 * g.dx)),
            ),
            x_label: "x, direction of travel (mm)".into(),
            y_label: "y from the centre plane (mm)".into(),
            value_label: "solid fraction".into(),
        }
        .write(stem)?;
        Ok(())
    }

    /// Area of the columns whose pavement cell the body fills completely (`full`) and of those
    /// it touches at all, both halves of the tire, m^2: they bracket the contact patch.
    pub fn patch_bracket(&self) -> (f64, f64) {
        let g = &self.grid;
        let col = 2.0 * g.dx * g.dx;
        let bottom = &self.field.phi[..g.n[0] * g.n[1]];
        (
            col * bottom.iter().filter(|&&p| p >= 1.0 - 1e-12).count() as f64,
            col * bottom.iter().filter(|&&p| p > 0.0).count() as f64,
        )
    }
}

/// The flow at water speed `speed` (m/s) over a film of `depth` (m) around the placed tire,
/// at rest relative to the pavement, with Courant number `cfl`.
pub fn flow(placed: &Placed, depth: f64, speed: f64, cfl: f64) -> Result<Fluid, Error> {
    flow_around(&placed.grid, placed.field_at(speed), depth, speed, cfl)
}

/// The flow at water speed `speed` (m/s) over a film of `depth` (m) on the half box `grid`
/// around the body `field` (its velocities at that speed), with Courant number `cfl`: water
/// enters at the front with the film's depth and the speed of the pavement, leaves at the back
/// and the outer side, the centre plane y = 0 is a slip wall and the floor the pavement moving
/// at -V.
pub fn flow_around(
    grid: &Grid,
    field: BodyField,
    depth: f64,
    speed: f64,
    cfl: f64,
) -> Result<Fluid, Error> {
    let v = [-speed, 0.0, 0.0];
    let sides = [
        [
            Side::Outflow,
            Side::Inflow {
                velocity: v,
                level: depth,
            },
        ],
        [Side::SlipWall, Side::Outflow],
        [Side::MovingWall(v), Side::Outflow],
    ];
    let mut params = Params::water(10.0 * speed, sides);
    params.cfl = cfl;
    let mut fluid = Fluid::new(grid.clone(), params)?;
    fluid.body = Some(field);
    fluid.fill_hydrostatic(|_| depth, 2);
    fluid.set_uniform_velocity(v);
    Ok(fluid)
}

/// Run one water speed with Courant number `cfl` (capped by the solver's acoustic limit).
pub fn run_speed(cfg: &Config, placed: &Placed, speed: f64, cfl: f64) -> Result<SpeedRun, Error> {
    let box_length = placed.grid.n[0] as f64 * placed.grid.dx;
    let mut fluid = flow(placed, cfg.water_depth, speed, cfl)?;
    let surf = &placed.surface;
    let t_end = cfg.flow_throughs * box_length / speed;
    let mut history = Vec::new();
    let every = t_end / 120.0;
    let mut next = every;
    let label = format!("rigid-tire {:.0} km/h", speed / KMH_M_S);
    let record = runner::advance(&mut fluid, t_end, &label, cfg.progress, |fl| {
        if fl.time >= next {
            let load = pressure_load(fl, surf);
            history.push((fl.time, 2.0 * load.total[2]));
            next += every;
        }
    });
    runner::check(&record)?;
    let load = pressure_load(&fluid, surf);
    let tail: Vec<f64> = history
        .iter()
        .filter(|(t, _)| *t >= 2.0 / 3.0 * t_end)
        .map(|h| h.1)
        .collect();
    let lift = if tail.is_empty() {
        2.0 * load.total[2]
    } else {
        tail.iter().sum::<f64>() / tail.len() as f64
    };
    Ok(SpeedRun {
        point: SpeedPoint {
            speed_m_s: speed,
            lift_n: lift,
            drag_n: -2.0 * load.total[0],
            contact_force_n: placed.body.load_n - lift,
            min_gap_m: placed.body.min_gap(),
        },
        history,
        record,
    })
}

/// Least-squares C_L of F = C_L (rho/2) A V^2 and the log-log slope of F(V).
pub fn fit_lift(points: &[SpeedPoint], area: f64) -> (f64, f64) {
    let q: Vec<(f64, f64)> = points
        .iter()
        .map(|p| (0.5 * 1000.0 * area * p.speed_m_s * p.speed_m_s, p.lift_n))
        .collect();
    let cl = q.iter().map(|(a, f)| a * f).sum::<f64>() / q.iter().map(|(a, _)| a * a).sum::<f64>();
    let logs: Vec<(f64, f64)> = points
        .iter()
        .filter(|p| p.lift_n > 0.0)
        .map(|p| (p.speed_m_s.ln(), p.lift_n.ln()))
        .collect();
    let slope = if logs.len() >= 2 {
        let n = logs.len() as f64;
        let (mx, my) = (
            logs.iter().map(|l| l.0).sum::<f64>() / n,
            logs.iter().map(|l| l.1).sum::<f64>() / n,
        );
        logs.iter().map(|l| (l.0 - mx) * (l.1 - my)).sum::<f64>()
            / logs.iter().map(|l| (l.0 - mx).powi(2)).sum::<f64>()
    } else {
        f64::NAN
    };
    (cl, slope)
}

/// Run every speed, write `lift.csv`, `lift_history.csv`, `summary.csv`, the lift plot, the
/// patch image and the `hydro` state.
pub fn run_to_dir(cfg: &Config, out: &Path, prov: &ProvenanceBuilder) -> Result<Summary, Error> {
    let body = cfg.validate()?;
    create_dir(out)?;
    let area = body.footprint_area;
    let (load_n, pressure_pa) = (body.load_n, body.inflation_pa);
    let placed = Placed::new(body, cfg.water_depth, cfg.cell)?;
    placed.write_patch_image(&out.join("patch"))?;
    let mut runs = Vec::new();
    let mut failure = None;
    for &v in &cfg.speeds {
        // an unstable run is repeated once at CFL 0.2 and its record says so
        let attempt = match run_speed(cfg, &placed, v, RIGID_TIRE_CFL) {
            Err(Error::Unstable(first)) => run_speed(cfg, &placed, v, 0.2).map(|mut r| {
                r.record.status = format!("completed at CFL 0.2 after: {first}");
                r
            }),
            other => other,
        };
        match attempt {
            Ok(r) => {
                let stop = !r.record.status.starts_with("completed");
                runs.push(r);
                if stop {
                    break;
                }
            }
            Err(e) => {
                failure = Some(e);
                break;
            }
        }
    }
    let points: Vec<SpeedPoint> = runs.iter().map(|r| r.point.clone()).collect();
    let (cl, slope) = if points.is_empty() {
        (f64::NAN, f64::NAN)
    } else {
        fit_lift(&points, area)
    };
    let liftoff = (2.0 * load_n / (1000.0 * cl * area)).sqrt();
    let mut t = Table::new(&[
        "speed_kmh",
        "speed_m_s",
        "lift_n",
        "drag_n",
        "contact_force_n",
        "min_gap_m",
        "lift_coefficient",
        "mass_error",
    ]);
    for r in &runs {
        let p = &r.point;
        t.push(&[
            p.speed_m_s / KMH_M_S,
            p.speed_m_s,
            p.lift_n,
            p.drag_n,
            p.contact_force_n,
            p.min_gap_m,
            2.0 * p.lift_n / (1000.0 * p.speed_m_s * p.speed_m_s * area),
            r.record.mass_error_rel,
        ]);
    }
    t.write(&out.join("lift.csv"))?;
    let mut h = Table::new(&["speed_kmh", "t_s", "lift_n"]);
    for r in &runs {
        for &(tt, l) in &r.history {
            h.push(&[r.point.speed_m_s / KMH_M_S, tt, l]);
        }
    }
    h.write(&out.join("lift_history.csv"))?;
    let nasa = nasa_rolling_kmh(pressure_pa / 1e3);
    let vmax = cfg
        .speeds
        .iter()
        .cloned()
        .fold(0.0, f64::max)
        .max(liftoff.min(100.0));
    let fit: Vec<(f64, f64)> = (0..=50)
        .map(|i| {
            let v = vmax * i as f64 / 50.0;
            (v / KMH_M_S, 0.5 * 1000.0 * cl * area * v * v)
        })
        .collect();
    let body = &placed.body;
    Chart::new(
        &format!("Rigid tire ({}): water lift vs speed", body.shape),
        "speed (km/h)",
        "force (N)",
    )
    .with(Series::points(
        "lift (VOF)",
        points
            .iter()
            .map(|p| (p.speed_m_s / KMH_M_S, p.lift_n))
            .collect(),
    ))
    .with(Series::line(&format!("C_L = {cl:.3} fit"), fit))
    .with(Series::line(
        "wheel load",
        vec![(0.0, load_n), (vmax / KMH_M_S, load_n)],
    ))
    .with(Series::line(
        "NASA 6.36 sqrt(p)",
        vec![(nasa, 0.0), (nasa, load_n)],
    ))
    .write(&out.join("lift"))?;
    let mut s = Summary::new();
    let (patch_full, patch_any) = placed.patch_bracket();
    s.text("tire_shape", body.shape, "-")
        .text("tire", &body.label, "-")
        .num("wheel_load", load_n, "N")
        .num("inflation_pressure", pressure_pa, "Pa")
        .num("rolling_radius", body.axle_z, "m")
        .num("rim_caps", body.caps as f64, "-")
        .num("min_gap", body.min_gap(), "m")
        .num("footprint_area", area, "m^2")
        .num("patch_cells_full_area", patch_full, "m^2")
        .num("patch_cells_touched_area", patch_any, "m^2")
        .num("lift_coefficient", cl, "-")
        .num("lift_speed_exponent", slope, "-")
        .num("liftoff_speed", liftoff / KMH_M_S, "km/h")
        .num("nasa_rolling_speed", nasa, "km/h")
        .num(
            "nasa_lift_coefficient",
            crate::empirical::lift_coefficient_of_constant(6.36),
            "-",
        )
        .num("speeds_run", runs.len() as f64, "-")
        .num(
            "max_mass_error",
            runs.iter()
                .map(|r| r.record.mass_error_rel)
                .fold(0.0, f64::max),
            "-",
        )
        .num(
            "wall_time",
            runs.iter()
                .map(|r| runner::wall_time(&r.record))
                .sum::<f64>(),
            "s",
        );
    if let Some(r) = runs.first() {
        s.num("cells", r.record.cells as f64, "-");
    }
    let status = match (
        &failure,
        runs.iter()
            .find(|r| !r.record.status.starts_with("completed")),
    ) {
        (Some(Error::Interrupted(m)), _) => m.clone(),
        (Some(e), _) => format!("failed: {e}"),
        (None, Some(r)) => r.record.status.clone(),
        _ => "completed".to_string(),
    };
    s.text("status", &status, "-");
    let hydro = Hydro {
        inflation_pa: pressure_pa,
        water_depth_m: cfg.water_depth,
        empirical: crate::empirical::smooth_tire_on_film(pressure_pa, cfg.water_depth)?,
        speeds: points,
        lift_coefficient: cl.is_finite().then_some(cl),
        hydroplaning_speed_m_s: liftoff.is_finite().then_some(liftoff),
        footprint_area_m2: Some(area),
        load_n: Some(load_n),
        solver: runs.iter().map(|r| r.record.clone()).collect(),
        coupled: vec![],
    };
    let outcome = if status == "completed" {
        RunOutcome::Completed
    } else if status.starts_with("interrupted") {
        RunOutcome::Interrupted { at: status.clone() }
    } else {
        RunOutcome::Failed {
            message: status.clone(),
        }
    };
    write_document(
        &out.join("hydro.ron"),
        &Document::new(hydro, prov.finish(outcome)),
    )?;
    s.write(&out.join("summary.csv"))?;
    match failure {
        Some(e) => Err(e),
        None if status.starts_with("unstable") => Err(Error::Unstable(status)),
        None => Ok(s),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn test_rigid_tire_refuses_a_cell_coarser_than_the_film() {
        let piarc = |name: &str, load_n: f64| TireSource::Geometry {
            name: name.into(),
            load_n,
            pressure_pa: 200e3,
        };
        let cfg = Config {
            tire: piarc("piarc-165r15", 4000.0),
            water_depth: 0.007,
            speeds: vec![20.0],
            cell: 0.02,
            flow_throughs: 1.0,
            progress: false,
        };
        let e = cfg.validate().unwrap_err().to_string();
        assert!(e.contains("--cell"), "{e}");
        let bad = Config {
            tire: piarc("bicycle", 4000.0),
            cell: 0.005,
            ..cfg.clone()
        };
        let e = bad.validate().unwrap_err().to_string();
        assert!(e.contains("--geometry"), "{e}");
        let unloaded = Config {
            tire: piarc("piarc-165r15", 0.0),
            cell: 0.005,
            ..cfg
        };
        let e = unloaded.validate().unwrap_err().to_string();
        assert!(e.contains("--load"), "{e}");
    }

    #[test]
    fn test_lift_fit_recovers_a_quadratic_law() {
        let area = 0.0133;
        let pts: Vec<SpeedPoint> = [10.0, 20.0, 30.0]
            .iter()
            .map(|&v| SpeedPoint {
                speed_m_s: v,
                lift_n: 0.5 * 1000.0 * 0.65 * area * v * v,
                drag_n: 0.0,
                contact_force_n: 0.0,
                min_gap_m: 0.0,
            })
            .collect();
        let (cl, slope) = fit_lift(&pts, area);
        assert!((cl - 0.65).abs() < 1e-12 && (slope - 2.0).abs() < 1e-12);
    }
}
