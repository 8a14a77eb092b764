//! Verification of the coupled water film and deforming tire (`hydroplane tire`) on the toy
//! tire, small enough for the test suite.
//!
//! - Rigid limit: a tire a hundred times stiffer than the toy tire (rubber, cords and inflation
//!   pressure scaled together, the wheel load with them, so its footprint has the toy tire's
//!   shape) barely moves under the water's load, which is under 1 % of its wheel load; its
//!   coupled lift must then be the rigid-tire lift of hydro I on its footprint's surface
//!   (`hydroplane rigid-tire`, a separate code path: the footprint state's surface, its own
//!   flow, sampling and averaging) to within 2 %: both run 1.5 flow-throughs on the shape and
//!   average over the last third (the lift of the weakly compressible water swings by about
//!   8 % from sample to sample with its acoustic waves).
//! - At every converged point the axle carries the wheel load: lift + road contact force = W
//!   to 1 %, from the structure's residual (the rim's reactions), not from the applied loads.
//! - Water mass is conserved through the passes (the body jumps between shapes) to 1e-9.

use roadgrip_coupling::point::{run_point, PointInputs};
use roadgrip_coupling::relaxation::Relaxation;
use roadgrip_coupling::scheme::Options;
use roadgrip_fem::solid::NeoHooke;
use roadgrip_hydro::footprint_body::body_of;
use roadgrip_hydro::rigid_tire::{run_speed, Config as RigidConfig, Placed, TireSource};
use roadgrip_mechanics::newton::Options as NewtonOptions;
use roadgrip_mechanics::tire::{TireMaterials, TireModel};
use roadgrip_mechanics::toy::ToyTire;
use roadgrip_state::footprint::Footprint;
use roadgrip_state::tire_mesh::TireMesh;
use roadgrip_structure::footprint::{node_pressures, run_static, StaticCase};
use roadgrip_structure::output::footprint_document;

/// The toy tire's footprint with everything that resists (rubber, cords, inflation) and the
/// load scaled by `scale`.
fn toy_footprint(scale: f64, load_n: f64) -> (Footprint, TireMesh) {
    let mesh = ToyTire {
        rim_radius: 0.12,
        height: 0.06,
        width: 0.1,
        thickness: 0.008,
        n_arch: 12,
        n_thick: 2,
        n_theta: 36,
    }
    .mesh();
    let mut mats = TireMaterials::from_mesh(&mesh, NeoHooke::from_g_nu(scale * 1.9e6, 0.45));
    for e in &mut mats.rebar_youngs_pa {
        *e *= scale;
    }
    mats.penalty_pa_m *= scale;
    let tm = TireModel::build(&mesh, &mats, "toy").unwrap();
    let case = StaticCase {
        inflation_pa: scale * 2.0e5,
        loads_n: vec![scale * load_n],
        options: NewtonOptions {
            initial_increment: 0.5,
            ..NewtonOptions::default()
        },
        half_model: false,
    };
    let (res, solver) = run_static(&tm, &case, |_| {}).map_err(|f| f.error).unwrap();
    let contact = node_pressures(&solver);
    let fp = footprint_document(
        &tm,
        &res,
        contact,
        case.inflation_pa,
        &mats,
        20.0,
        "tire_mesh.ron",
    );
    (fp, mesh)
}

const DEPTH: f64 = 0.004;
const CELL: f64 = 0.002;
const SPEED: f64 = 20.0;

#[test]
fn test_a_stiff_tire_reproduces_the_rigid_tire_lift_and_the_forces_balance() {
    let (fp, mesh) = toy_footprint(100.0, 200.0);
    let dir = std::env::temp_dir().join(format!("roadgrip-coupled-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // the whole lift at once (a stiff tire needs no relaxation), then one pass to check it;
    // each pass the rigid-tire run's length and window
    let opts = Options {
        flow_throughs: 1.5,
        tolerance: 0.002,
        max_iterations: 2,
        relaxation: Relaxation::Fixed(1.0),
        ..Options::default()
    };
    let run = run_point(&PointInputs {
        footprint: &fp,
        mesh: &mesh,
        context: "toy footprint",
        speed_m_s: SPEED,
        slip_ratio: 0.0,
        shear_modulus_pa: fp.rubber_shear_modulus_pa,
        water_depth_m: DEPTH,
        cell_m: CELL,
        coupling: &opts,
        quiet: true,
        tire_vtu: &dir.join("tire.vtu"),
    })
    .unwrap();
    let p = &run.point;
    let w = fp.result.load_n;
    eprintln!("coupled: {p:?}");
    eprintln!("passes: {:?}", run.outcome.passes);
    assert!(p.converged, "not converged");
    assert!(p.lift_n > 0.0 && p.lift_n < 0.01 * w, "lift {}", p.lift_n);
    assert!(
        (p.axle_load_n - w).abs() < 0.01 * w,
        "axle {} against W {w}",
        p.axle_load_n
    );
    assert!(
        (p.applied_lift_n + p.contact_force_n - w).abs() < 0.01 * w,
        "lift {} + contact {} against W {w}",
        p.applied_lift_n,
        p.contact_force_n
    );
    assert!(
        run.outcome.record.mass_error_rel < 1e-9,
        "mass {}",
        run.outcome.record.mass_error_rel
    );
    // hydro I on the footprint's own surface
    let body = body_of(&fp, "toy footprint").unwrap();
    let placed = Placed::new(body, DEPTH, CELL).unwrap();
    let cfg = RigidConfig {
        tire: TireSource::Footprint("toy".into()),
        water_depth: DEPTH,
        speeds: vec![SPEED],
        cell: CELL,
        flow_throughs: 1.5,
        progress: false,
    };
    let rigid = run_speed(&cfg, &placed, SPEED, 0.4).unwrap();
    eprintln!("rigid: {:?}", rigid.point);
    let rel = (p.lift_n - rigid.point.lift_n) / rigid.point.lift_n;
    assert!(
        rel.abs() < 0.02,
        "coupled lift {} against rigid {} ({:+.2} %)",
        p.lift_n,
        rigid.point.lift_n,
        100.0 * rel
    );
    let _ = std::fs::remove_dir_all(&dir);
}
