//! Benchmark of the explicit solver's step: a block of one-point hexahedra of the PIARC tread
//! rubber (the six-term Prony series prony-fit makes of the embedded DSR set, copied here)
//! pressed on a plane road with friction and sheared by its top, on 1 thread and on all.
//!
//!     cargo run --release -p roadgrip-mechanics --example bench_explicit [-- ELEMENTS_PER_SIDE STEPS]
//!
//! Prints element-updates per second of the whole step (elements x steps / wall) and of the
//! element loop alone.

use roadgrip_fem::material::{NeoHooke, Viscoelastic};
use roadgrip_mechanics::contact::{Friction, PenaltyLaw};
use roadgrip_mechanics::explicit::mass::lumped_mass;
use roadgrip_mechanics::explicit::prescribed::fixed_components;
use roadgrip_mechanics::explicit::rebar::Rebar;
use roadgrip_mechanics::explicit::{
    stable_step, Explicit, Motion, Parts, Prescribed, RoadContact, Rubber, Solids, StepInputs,
};
use roadgrip_mechanics::meshgen::{Grid, Side};
use roadgrip_mechanics::model::{tributary_areas, FibreReference, Solid};
use roadgrip_mechanics::road::Road;
use roadgrip_state::material::{FitReport, Material, PronyTerm, Sourced, Wlf};
use std::time::Instant;

fn sourced(v: f64) -> Sourced {
    Sourced {
        value: v,
        source: "bench".into(),
    }
}

/// The six terms prony-fit gives for data/rheology/piarc_sbr_dsr_synthetic.csv (T_ref 30 C).
fn piarc_tread() -> Material {
    let terms = [
        (4743920.6, 1.7398716e-6),
        (2805931.6, 5.1011198e-3),
        (67624.08, 13.409510),
        (1297979.1, 17.801564),
        (44441.83, 272582.03),
        (60662.10, 284241.88),
    ];
    Material {
        name: "piarc tread".into(),
        g_inf_pa: 1169494.6,
        terms: terms
            .iter()
            .map(|&(g_pa, tau_s)| PronyTerm { g_pa, tau_s })
            .collect(),
        wlf: Wlf {
            c1: 8.86,
            c2_k: 101.6,
            t_ref_c: 30.0,
        },
        poisson: sourced(0.45),
        density_kg_m3: sourced(1200.0),
        conductivity_w_mk: sourced(0.25),
        specific_heat_j_kgk: sourced(1800.0),
        fit: FitReport::default(),
    }
}

fn model(n: usize) -> (Grid, Vec<Solid>) {
    let g = Grid::block([n, n, n / 3], [0.1, 0.1, 0.03]);
    let solids = g.hexes.iter().map(|h| Solid::Hex(*h)).collect();
    (g, solids)
}

fn run(n: usize, steps: usize, law: &Viscoelastic) -> (f64, f64, usize) {
    let (g, solids) = model(n);
    let nodes = &g.nodes;
    let mass = lumped_mass(nodes, &solids, 1200.0);
    let mut s = Solids::new(
        nodes,
        &solids,
        Rubber::Elastic(NeoHooke {
            g: law.g0,
            k: law.k,
        }),
        0.05,
    )
    .unwrap();
    let faces = g.faces(Side::KMin);
    let bottom = g.side_nodes(Side::KMin);
    let areas = tributary_areas(nodes, &faces, &bottom);
    let mut contact = RoadContact::new(
        bottom,
        areas,
        PenaltyLaw {
            penalty_pa_m: 5e9,
            smoothing_m: 1e-5,
        },
        Some(Friction {
            mu: 1.0,
            stick_penalty_pa_m: 1e9,
        }),
        Road::Plane { z0_m: -2e-5 },
    );
    contact.road_velocity = [-1.0, 0.0];
    let top = Prescribed::all(g.side_nodes(Side::KMax), Motion::Fixed);
    let prescribed = vec![top];
    let (mask, _) = fixed_components(nodes.len(), &prescribed);
    let step = stable_step(
        &s,
        law.k - 2.0 * law.g0 / 3.0,
        law.g0,
        &StepInputs {
            x: nodes,
            reference: nodes,
            membranes: &[],
            layers: &[],
            fibre_reference: FibreReference::Circumferential,
            contact: Some((&contact.nodes, &contact.areas, 6e9)),
            mass: &mass,
            fixed_mask: &mask,
        },
        0.9,
    )
    .unwrap();
    s.set_rubber(Rubber::viscoelastic(
        law,
        step.dt_s,
        &vec![1.0; solids.len()],
    ));
    let parts = Parts {
        reference: nodes.clone(),
        mass,
        solids: s,
        rebar: Rebar::new(nodes, &[], &[], FibreReference::Circumferential),
        faces: vec![],
        pressure_pa: 0.0,
        body_acceleration: [0.0; 3],
        contact: Some(contact),
        prescribed,
    };
    let mut ex =
        Explicit::new(parts, nodes.clone(), vec![[0.0; 3]; nodes.len()], step.dt_s).unwrap();
    let t = Instant::now();
    for _ in 0..steps {
        ex.step().unwrap();
    }
    let whole = t.elapsed().as_secs_f64();
    // the element loop alone
    let t = Instant::now();
    for _ in 0..steps {
        ex.parts.solids.update(&ex.x, true).unwrap();
    }
    let elements = ex.parts.solids.len();
    (whole, t.elapsed().as_secs_f64(), elements)
}

fn main() {
    let args: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let n = args.first().copied().unwrap_or(48);
    let steps = args.get(1).copied().unwrap_or(200);
    let m = piarc_tread();
    let law = Viscoelastic::from_material(&m, 30.0).unwrap();
    let threads = rayon::current_num_threads();
    for t in [1, threads] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(t)
            .build()
            .unwrap();
        let (whole, elements_only, ne) = pool.install(|| run(n, steps, &law));
        let updates = (ne * steps) as f64;
        println!(
            "{t} thread(s), {ne} elements x {steps} steps ({} Prony terms): whole step {:.3e} \
             element-updates/s ({:.1} ns per element), element loop alone {:.3e}/s ({:.1} ns)",
            law.terms(),
            updates / whole,
            whole / updates * 1e9,
            updates / elements_only,
            elements_only / updates * 1e9
        );
    }
}
