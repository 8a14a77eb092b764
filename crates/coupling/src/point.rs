//! One water speed of the deforming tire: the tire model with the rubber of this speed,
//! brought to equilibrium under the wheel load from the footprint's state, the half water box
//! sized on that dry shape, and the coupled iteration ([`crate::scheme::couple`]).

use crate::error::Error;
use crate::scheme::{couple, Options, Outcome};
use crate::tire::{Figures, TireStructure};
use roadgrip_hydro::body::{rasterize, DEFAULT_SUB};
use roadgrip_hydro::rigid_tire::{flow_around, grid_for, RIGID_TIRE_CFL};
use roadgrip_mechanics::newton::{Ordering, Tangent};
use roadgrip_mechanics::tire::TireModel;
use roadgrip_state::footprint::Footprint;
use roadgrip_state::hydro::CoupledPoint;
use roadgrip_state::tire_mesh::TireMesh;
use std::path::Path;
use std::time::Instant;

/// What one speed needs.
pub struct PointInputs<'a> {
    pub footprint: &'a Footprint,
    pub mesh: &'a TireMesh,
    /// Names the footprint in messages.
    pub context: &'a str,
    pub speed_m_s: f64,
    pub slip_ratio: f64,
    /// The rubber's shear modulus at this speed, Pa.
    pub shear_modulus_pa: f64,
    pub water_depth_m: f64,
    pub cell_m: f64,
    pub coupling: &'a Options,
    pub quiet: bool,
    /// Where the deformed tire's VTU goes.
    pub tire_vtu: &'a Path,
}

/// The result of one speed, with what the files of the run need.
pub struct PointRun {
    pub point: CoupledPoint,
    pub outcome: Outcome,
    pub dry: Figures,
    pub wet: Figures,
    pub wall_s: f64,
}

/// Newton's options of the tire's solves: those of tire-static.
fn options(quiet: bool) -> roadgrip_mechanics::newton::Options {
    roadgrip_mechanics::newton::Options {
        tolerance: 1e-4,
        ordering: Ordering::Amd,
        tangent: Tangent::Auto,
        verbose: !quiet,
        ..Default::default()
    }
}

/// Run one speed.
pub fn run_point(inp: &PointInputs) -> Result<PointRun, Error> {
    let started = Instant::now();
    let v = inp.speed_m_s;
    let case = format!("{:.0} km/h", v * 3.6);
    let mut fp = inp.footprint.clone();
    fp.rubber_shear_modulus_pa = inp.shear_modulus_pa;
    let model = TireModel::from_footprint(&fp, inp.mesh, inp.context)?;
    let spin = (1.0 - inp.slip_ratio) * v;
    let mut tire = TireStructure::start(&model, &fp, options(inp.quiet), spin, inp.context)?;
    let dry = tire.figures();
    let body = tire.body()?;
    let grid = grid_for(&body, inp.water_depth_m, inp.cell_m);
    roadgrip_hydro::memory::check("--cell", &grid, true)?;
    let (depth, cfl) = (inp.water_depth_m, RIGID_TIRE_CFL);
    let flow_for = |surface: &roadgrip_state::trisurface::TriSurface| {
        let field = rasterize(&grid, surface, DEFAULT_SUB)?;
        Ok(flow_around(&grid, field, depth, v, cfl)?)
    };
    let box_length = grid.n[0] as f64 * grid.dx;
    let outcome = couple(flow_for, v, box_length, &mut tire, inp.coupling, &case)?;
    let wet = tire.figures();
    let water = tire.dofs(&outcome.computed);
    let sum = |c: usize| water.iter().skip(c).step_by(3).sum::<f64>();
    let (fx, fy, lift) = (sum(0), sum(1), sum(2));
    let applied = tire.dofs(&outcome.applied);
    let applied_lift: f64 = applied.iter().skip(2).step_by(3).sum();
    let last = outcome
        .passes
        .last()
        .expect("a coupling makes one pass at least");
    let point = CoupledPoint {
        speed_m_s: v,
        omega_rad_s: tire.omega(),
        slip_ratio: inp.slip_ratio,
        rubber_shear_modulus_pa: inp.shear_modulus_pa,
        lift_n: lift,
        applied_lift_n: applied_lift,
        drag_n: -fx,
        fx_n: fx,
        fy_n: fy,
        contact_force_n: wet.contact_force_n,
        axle_load_n: wet.axle_load_n,
        contact_area_m2: wet.patch.area_m2,
        wetted_fraction: if dry.patch.area_m2 > 0.0 {
            (1.0 - wet.patch.area_m2 / dry.patch.area_m2).max(0.0)
        } else {
            0.0
        },
        min_gap_m: wet.min_gap_m,
        iterations: outcome.passes.len(),
        converged: outcome.converged,
        lift_residual: last.residual,
        hydroplaned: outcome.saturated,
    };
    roadgrip_structure::output::write_vtu(&model, &tire.solver, inp.tire_vtu)?;
    Ok(PointRun {
        point,
        outcome,
        dry,
        wet,
        wall_s: started.elapsed().as_secs_f64(),
    })
}
