//! Stability of the coupling on a flexible plate in a water channel: a planing flap (60 x 20 x
//! 2 mm, shear modulus 30 MPa: a stiff rubber) clamped at its front (upstream) end above the
//! film, inclined so that its free rear end dips 2 mm into the 8 mm film streaming past at
//! 5 m/s, like the water wedge ahead of a tire's contact. The water lifts the rear end; as it
//! rises out of the film the lift falls, so the water's force falls with the load
//! that shapes the plate (the fixed-point slope is negative), and a soft plate makes it steeper
//! than -1: the plain partitioned iteration (relaxation 1) swings between a plate pressed out
//! of the film and one dropped back into it and never settles, while Aitken's relaxation
//! converges to the lift the plate's bending carries. (The rubber/water density ratio near 1
//! plays no part: the quasi-steady iteration has no structural inertia, so there is no added
//! mass; this slope is what makes a partitioned scheme unstable here.)

use roadgrip_coupling::relaxation::Relaxation;
use roadgrip_coupling::scheme::{couple, Options, Outcome, Structure};
use roadgrip_coupling::Error;
use roadgrip_fem::solid::NeoHooke;
use roadgrip_hydro::body::{rasterize, DEFAULT_SUB};
use roadgrip_hydro::grid::Grid;
use roadgrip_hydro::rigid_tire::flow_around;
use roadgrip_mechanics::load_path::{Solver, Target};
use roadgrip_mechanics::meshgen;
use roadgrip_mechanics::model::{Face, Model, Solid};
use roadgrip_mechanics::newton::Options as NewtonOptions;
use roadgrip_mechanics::tire::boundary_faces;
use roadgrip_state::trisurface::TriSurface;
use std::collections::HashMap;

/// Plate length (along the flow), width, thickness, m; the heights of its underside above
/// the channel floor at the front (clamped) and at the rear, m.
const L: f64 = 0.06;
const W: f64 = 0.02;
const T: f64 = 0.002;
const Z_FRONT: f64 = 0.012;
const Z_REAR: f64 = 0.006;
const DEPTH: f64 = 0.008;
const SPEED: f64 = 5.0;
const CELL: f64 = 0.002;

struct Plate<'m> {
    model: &'m Model,
    solver: Solver<'m>,
    ids: Vec<u32>,
    triangles: Vec<[u32; 3]>,
    scale: f64,
}

fn plate_model(g: f64) -> Model {
    let mesh = meshgen::Grid::block([15, 5, 2], [L, W, T]);
    let nodes: Vec<[f64; 3]> = mesh
        .nodes
        .iter()
        .map(|p| {
            let s = p[0] / L;
            [p[0], 0.004 + p[1], Z_REAR + s * (Z_FRONT - Z_REAR) + p[2]]
        })
        .collect();
    let solids = mesh.hexes.iter().map(|h| Solid::Hex(*h)).collect();
    let mut m = Model::new(nodes, solids, NeoHooke::from_g_nu(g, 0.45));
    m.fix_where(&[0, 1, 2], |p| p[0] > L - 1e-9);
    m
}

impl<'m> Plate<'m> {
    fn new(model: &'m Model) -> Self {
        let faces = boundary_faces(&model.solids);
        let mut map = HashMap::new();
        let mut ids = Vec::new();
        let mut id = |n: u32| {
            *map.entry(n).or_insert_with(|| {
                ids.push(n);
                ids.len() as u32 - 1
            })
        };
        let mut triangles = Vec::new();
        for f in &faces {
            if let Face::Quad(q) = f {
                let q = q.map(&mut id);
                triangles.push([q[0], q[1], q[2]]);
                triangles.push([q[0], q[2], q[3]]);
            }
        }
        let options = NewtonOptions {
            initial_increment: 0.25,
            ..NewtonOptions::default()
        };
        Plate {
            model,
            solver: Solver::new(model, options).unwrap(),
            ids,
            triangles,
            scale: 1.0,
        }
    }
}

impl Structure for Plate<'_> {
    fn surface(&self) -> Result<TriSurface, String> {
        let u = &self.solver.u;
        Ok(TriSurface {
            nodes: self
                .ids
                .iter()
                .map(|&n| {
                    let p = self.model.nodes[n as usize];
                    let i = 3 * n as usize;
                    [p[0] + u[i], p[1] + u[i + 1], p[2] + u[i + 2]]
                })
                .collect(),
            velocities: vec![[0.0; 3]; self.ids.len()],
            triangles: self.triangles.clone(),
        })
    }

    fn solve(&mut self, load: &[f64]) -> Result<(), String> {
        let mut f = vec![0.0; self.solver.u.len()];
        for (i, &n) in self.ids.iter().enumerate() {
            for c in 0..3 {
                f[3 * n as usize + c] = load[3 * i + c];
            }
        }
        self.solver.set_external(f);
        let target = Target {
            pressure: 0.0,
            fixed_scale: 1.0,
            road: None,
        };
        self.solver
            .step("water", target)
            .map(|_| ())
            .map_err(|e| e.to_string())
    }

    fn resultant(&self, load: &[f64]) -> [f64; 3] {
        let mut s = [0.0; 3];
        for f in load.chunks_exact(3) {
            for c in 0..3 {
                s[c] += f[c];
            }
        }
        s
    }

    fn force_scale(&self) -> f64 {
        self.scale
    }
}

/// Couple the plate of shear modulus `g` with `relaxation`, residuals relative to `scale`
/// (N): the passes, or the error that stopped the iteration.
fn run(g: f64, relaxation: Relaxation, scale: f64) -> Result<Outcome, Error> {
    let model = plate_model(g);
    let mut plate = Plate::new(&model);
    plate.scale = scale;
    let grid = Grid::new(3, [70, 16, 9], CELL, [-0.06, 0.0, 0.0]);
    let flow_for = |surface: &TriSurface| {
        let field = rasterize(&grid, surface, DEFAULT_SUB)?;
        Ok(flow_around(&grid, field, DEPTH, SPEED, 0.4)?)
    };
    let opts = Options {
        flow_throughs: 0.8,
        max_iterations: 8,
        max_step: f64::INFINITY,
        tolerance: 0.05,
        relaxation,
        divergence: f64::INFINITY,
        ..Options::default()
    };
    let out = couple(flow_for, SPEED, 0.14, &mut plate, &opts, "plate")?;
    for p in &out.passes {
        eprintln!(
            "  lift {:.3} N on {:.3} N, residual {:.3}, omega {:.2}",
            p.lift_n, p.applied_lift_n, p.residual, p.omega
        );
    }
    assert!(
        out.record.mass_error_rel < 1e-9,
        "mass {}",
        out.record.mass_error_rel
    );
    Ok(out)
}

#[test]
fn test_the_plain_iteration_fails_on_a_soft_plate_and_aitken_converges() {
    // the lift on the (nearly) rigid plate sets the scale of the residuals
    let rigid = run(1e11, Relaxation::Fixed(1.0), 1.0).unwrap();
    let scale = rigid.passes.last().unwrap().lift_n;
    assert!(
        rigid.converged && scale > 0.0,
        "the water must lift the plate"
    );
    let g = 3e7;
    eprintln!("plain iteration:");
    match run(g, Relaxation::Fixed(1.0), scale) {
        Ok(plain) => {
            let r: Vec<f64> = plain.passes.iter().map(|p| p.residual).collect();
            assert!(!plain.converged, "the plain iteration converged: {r:?}");
            let tail = r[r.len() - 3..].iter().fold(0.0f64, |a, &b| a.max(b));
            assert!(tail > 0.3, "the plain iteration settled: {r:?}");
        }
        // swinging between the full lift and none, the plate's own solve can give up too
        Err(e @ Error::Structure { .. }) => eprintln!("  stopped: {e}"),
        Err(e) => panic!("{e}"),
    }
    eprintln!("Aitken:");
    let aitken = run(
        g,
        Relaxation::Aitken {
            start: 0.5,
            max: 2.5,
        },
        scale,
    )
    .unwrap();
    let r: Vec<f64> = aitken.passes.iter().map(|p| p.residual).collect();
    assert!(aitken.converged, "Aitken did not converge: {r:?}");
    // the soft plate, bent up out of the film, carries part of the rigid plate's lift
    let lift = aitken.passes.last().unwrap().lift_n;
    assert!(
        lift > 0.05 * scale && lift < 0.9 * scale,
        "lift {lift} of {scale}"
    );
}
