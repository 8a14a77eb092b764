//! The static footprint: mount (rim fixed), inflate (follower pressure), bring the road into
//! contact by displacement, then load control through the list of wheel loads; at each load
//! measure the contact patch as a Fuji-film print would show it
//! ([`roadgrip_mechanics::patch::measure`]).

use roadgrip_mechanics::load_path::{
    RoadControl, SolveError, Solver, StepReport, Symmetry, Target,
};
use roadgrip_mechanics::newton::{Options, Timing};
use roadgrip_mechanics::patch::measure;
use roadgrip_mechanics::tire::TireModel;
use roadgrip_state::footprint::{LoadPoint, NodePressure, PressureImage};

/// Penetration of the first touch of the road after inflation, m.
const TOUCH_M: f64 = 0.5e-3;

/// The load case.
#[derive(Debug, Clone, PartialEq)]
pub struct StaticCase {
    pub inflation_pa: f64,
    /// Wheel loads, N, ascending.
    pub loads_n: Vec<f64>,
    pub options: Options,
    /// Solve the corrections on half the unknowns where the tire has the half-turn symmetry
    /// about the vertical axis (`roadgrip_mechanics::symmetry`); the results are those of the
    /// whole tire.
    pub half_model: bool,
}

/// Results of a static run.
#[derive(Debug, Clone)]
pub struct StaticResult {
    pub inflated_radius_m: f64,
    pub points: Vec<LoadPoint>,
    /// The print at each load.
    pub images: Vec<PressureImage>,
    /// Displacements at the last load, m.
    pub u: Vec<f64>,
    pub z_road: f64,
    pub steps: Vec<(String, StepReport)>,
    pub timing: Timing,
    /// Unknowns of the factorised system: half the model's under the half-turn symmetry.
    pub solved_unknowns: usize,
}

/// A failed run: the error and what was reached before it.
#[derive(Debug)]
pub struct StaticFailure {
    pub error: SolveError,
    pub reached: Option<Box<StaticResult>>,
}

/// Contact pressure at each contact candidate node.
pub fn node_pressures(solver: &Solver) -> Vec<NodePressure> {
    let m = solver.system.model;
    let c = m.contact.as_ref().expect("a tire model has a road");
    solver
        .system
        .contact_state(&solver.u)
        .iter()
        .zip(&c.nodes)
        .map(|(s, &n)| {
            let p = m.nodes[n as usize];
            let i = 3 * n as usize;
            NodePressure {
                node: n,
                position_m: [
                    p[0] + solver.u[i],
                    p[1] + solver.u[i + 1],
                    p[2] + solver.u[i + 2],
                ],
                pressure_pa: s.0,
            }
        })
        .collect()
}

/// Lowest point of the deformed contact candidates, m.
fn lowest(solver: &Solver) -> f64 {
    let m = solver.system.model;
    let c = m.contact.as_ref().expect("a tire model has a road");
    c.nodes
        .iter()
        .map(|&n| m.nodes[n as usize][2] + solver.u[3 * n as usize + 2])
        .fold(f64::INFINITY, f64::min)
}

/// Inflate and load the tire through the list of loads.
pub fn run_static<'m>(
    tm: &'m TireModel,
    case: &StaticCase,
    mut log: impl FnMut(&str),
) -> Result<(StaticResult, Solver<'m>), Box<StaticFailure>> {
    let fail = |error: SolveError| StaticFailure {
        error,
        reached: None,
    };
    let mut solver = if case.half_model {
        Solver::with_symmetry(&tm.model, case.options.clone())
    } else {
        Solver::new(&tm.model, case.options.clone())
    }
    .map_err(fail)?;
    let (solved, all) = (solver.newton.solved_dofs(), tm.model.n_dofs());
    match &solver.symmetry {
        Symmetry::HalfTurn => log(&format!(
            "half-turn symmetry about the vertical axis: {solved} of {all} unknowns solved"
        )),
        Symmetry::Broken(why) => log(&format!(
            "no half-turn symmetry ({why}): all {all} unknowns solved"
        )),
        Symmetry::Full => {}
    }
    let c = tm.model.contact.as_ref().expect("a tire model has a road");
    let (k, z0) = (c.penalty_pa_m, c.road.z0_m());
    let mut steps = Vec::new();
    log(&format!("inflating to {:.0} kPa", case.inflation_pa / 1e3));
    // each step starts with the options' first increment (the whole step by default: the
    // PIARC tire inflates to 200 kPa in one increment of 8 Newton iterations) and cuts back
    // where Newton fails
    let rep = solver
        .step(
            "inflation",
            Target {
                pressure: case.inflation_pa,
                fixed_scale: 1.0,
                road: Some(RoadControl::Height(0.0)),
            },
        )
        .map_err(fail)?;
    steps.push(("inflation".to_string(), rep));
    let inflated_radius = -lowest(&solver);
    let touch = (-inflated_radius + TOUCH_M) - z0;
    let rep = solver
        .step(
            "road contact",
            Target {
                pressure: case.inflation_pa,
                fixed_scale: 1.0,
                road: Some(RoadControl::Height(touch)),
            },
        )
        .map_err(fail)?;
    steps.push(("road contact".to_string(), rep));
    let mut result = StaticResult {
        inflated_radius_m: inflated_radius,
        points: vec![],
        images: vec![],
        u: vec![],
        z_road: z0,
        steps,
        timing: Timing::default(),
        solved_unknowns: solved,
    };
    // the wheel loads by exact Newton: there the contact set changes with every iteration,
    // and with reused factorisations |R| rose four times in a row and the PIARC tire's 4 kN
    // step was cut back (docs/performance.md)
    solver.newton.options.reuse_factor = false;
    for &w in &case.loads_n {
        let name = format!("wheel load {w:.0} N");
        log(&name);
        match solver.step(
            &name,
            Target {
                pressure: case.inflation_pa,
                fixed_scale: 1.0,
                road: Some(RoadControl::Force(w)),
            },
        ) {
            Ok(rep) => result.steps.push((name, rep)),
            Err(error) => {
                result.u = solver.u.clone();
                result.timing = solver.timing();
                return Err(Box::new(StaticFailure {
                    error,
                    reached: Some(Box::new(result)),
                }));
            }
        }
        let z_road = z0 + solver.road_height();
        let patch = measure(tm, &solver.u, z_road, k);
        let peak = node_pressures(&solver)
            .iter()
            .map(|p| p.pressure_pa)
            .fold(0.0, f64::max);
        let force = solver.contact_force();
        // the nodes' own (tributary) area in contact: the mean pressure is the force over it
        let touching: f64 = solver
            .system
            .contact_state(&solver.u)
            .iter()
            .zip(&c.areas)
            .filter(|(s, _)| s.0 > 0.0)
            .map(|(_, a)| a)
            .sum();
        result.points.push(LoadPoint {
            load_n: w,
            deflection_m: inflated_radius + z_road,
            loaded_radius_m: -z_road,
            length_m: patch.length_m,
            width_m: patch.width_m,
            area_m2: patch.area_m2,
            mean_pressure_pa: if touching > 0.0 {
                force / touching
            } else {
                0.0
            },
            peak_pressure_pa: peak,
        });
        result.images.push(patch.image);
        result.z_road = z_road;
    }
    result.u = solver.u.clone();
    result.timing = solver.timing();
    Ok((result, solver))
}
