//! Verification of steady rolling on the toy tire (a small revolved arch with cords):
//! - the elastic tire rolling at vanishing speed on a frictionless road is the static
//!   footprint (same deflection, contact force and displacements);
//! - the elastic tire rolling at speed on a frictionless road needs no axle torque and
//!   dissipates nothing (energy balance);
//! - the viscoelastic tire at free rolling: the dashpots take power, the road holds the tire
//!   back and the axle needs no torque. Its R_e and the power balance are not asserted: the
//!   coarse toy has more than one steady state (its cords buckle in compression) and the
//!   balance is 6.6 % off on it (docs/validation.md, "Rolling").

use roadgrip_fem::material::{NeoHooke, Viscoelastic};
use roadgrip_mechanics::load_path::{RoadControl as Road, Solver as StaticSolver, Target};
use roadgrip_mechanics::newton::Options as StaticOptions;
use roadgrip_mechanics::tire::{TireMaterials, TireModel};
use roadgrip_mechanics::toy::ToyTire;
use roadgrip_rolling::drive::Drive;
use roadgrip_rolling::newton_krylov::Options;
use roadgrip_rolling::problem::{Rolling, Rubber};
use roadgrip_rolling::steady::{figures, free_rolling, roll_up, PointFigures, Solver};
use roadgrip_state::material::Material;

const LOAD_N: f64 = 300.0;
const PRESSURE_PA: f64 = 2.0e5;

/// The toy tire inflated and pressed on the road with LOAD_N; returns the model and the
/// static displacements (road dof included).
fn static_toy(rubber: NeoHooke) -> (TireModel, Vec<f64>) {
    let mesh = ToyTire::default().mesh();
    let mats = TireMaterials::from_mesh(&mesh, rubber);
    let tm = TireModel::build(&mesh, &mats, "toy").unwrap();
    let u = {
        let mut s = StaticSolver::new(
            &tm.model,
            StaticOptions {
                initial_increment: 0.5,
                ..StaticOptions::default()
            },
        )
        .unwrap();
        let c = tm.model.contact.as_ref().unwrap();
        s.step(
            "inflation",
            Target {
                pressure: PRESSURE_PA,
                fixed_scale: 1.0,
                road: Some(Road::Height(0.0)),
            },
        )
        .unwrap();
        let lowest = c
            .nodes
            .iter()
            .map(|&n| tm.model.nodes[n as usize][2] + s.u[3 * n as usize + 2])
            .fold(f64::INFINITY, f64::min);
        s.step(
            "touch",
            Target {
                pressure: PRESSURE_PA,
                fixed_scale: 1.0,
                road: Some(Road::Height(lowest + 1e-5 - c.road.z0_m())),
            },
        )
        .unwrap();
        s.step(
            "load",
            Target {
                pressure: PRESSURE_PA,
                fixed_scale: 1.0,
                road: Some(Road::Force(LOAD_N)),
            },
        )
        .unwrap();
        s.u.clone()
    };
    (tm, u)
}

fn drive(omega: f64, mu: f64) -> Drive {
    Drive {
        speed_m_s: omega * 0.28,
        omega_rad_s: omega,
        slip_angle_rad: 0.0,
        load_n: LOAD_N,
        pressure_pa: PRESSURE_PA,
        mu,
        stick_stiffness_pa_m: 1.0e9,
    }
}

#[test]
fn test_elastic_rolling_at_vanishing_speed_is_the_static_footprint() {
    let rubber = NeoHooke::from_g_nu(1.9e6, 0.45);
    let (tm, u_static) = static_toy(rubber);
    let m = &tm.model;
    let mut p = Rolling::new(m, Rubber::Elastic(rubber), 1100.0, drive(1e-3, 0.0)).unwrap();
    let mut solver = Solver::new(&p, Options::default()).unwrap();
    let mut u = p.initial_state(&u_static);
    let rep = solver.solve(&mut p, &mut u).unwrap();
    // at omega = 1e-3 rad/s the centrifugal load is 1e-6 of the static one: nothing moves
    let umax = u_static.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let du = u
        .iter()
        .zip(&u_static)
        .fold(0.0f64, |a, (x, y)| a.max((x - y).abs()));
    assert!(
        du < 1e-4 * umax,
        "largest change {du:.3e} m of {umax:.3e} m ({rep:?})"
    );
    let f = figures(&mut p, &u).unwrap();
    assert!(
        (f.wrench.fz_n - LOAD_N).abs() < 1e-3 * LOAD_N,
        "Fz {}",
        f.wrench.fz_n
    );
}

#[test]
fn test_elastic_rolling_on_a_frictionless_road_needs_no_torque_and_dissipates_nothing() {
    let rubber = NeoHooke::from_g_nu(1.9e6, 0.45);
    let (tm, u_static) = static_toy(rubber);
    let mut p = Rolling::new(&tm.model, Rubber::Elastic(rubber), 1100.0, drive(50.0, 0.0)).unwrap();
    let mut solver = Solver::new(&p, Options::default()).unwrap();
    let mut u = p.initial_state(&u_static);
    solver.solve(&mut p, &mut u).unwrap();
    let f = figures(&mut p, &u).unwrap();
    // the torque that the road's load could make with a 1 % fore-aft shift of the patch
    let scale = LOAD_N * 0.01 * 0.28;
    assert!(
        f.axle_torque_nm.abs() < 1e-3 * scale,
        "T = {} N m",
        f.axle_torque_nm
    );
    assert!(
        f.wrench.fx_n.abs() < 1e-6 * LOAD_N,
        "Fx = {} N",
        f.wrench.fx_n
    );
    assert_eq!(f.energy.viscous_w, 0.0);
    assert!((f.wrench.fz_n - LOAD_N).abs() < 1e-3 * LOAD_N);
}

/// Thesis Table 2.1's SBR (two Prony terms, WLF at 30 C).
fn table_2_1() -> Material {
    Material::table_2_1(2)
}

/// The viscoelastic toy rolled up from its static state (frictionless, then friction
/// engaged) and rolling free: the figures, the effective rolling radius, and the loaded and
/// the free (unloaded tread) radius.
fn viscoelastic_free_rolling() -> (PointFigures, f64, f64, f64) {
    let mat = table_2_1();
    let law = Viscoelastic::from_material(&mat, 30.0).unwrap();
    // the static footprint with the rubber's relaxed shear modulus and its bulk modulus
    let rubber = NeoHooke {
        g: mat.relaxation_at(0.01, 30.0),
        k: law.k,
    };
    let (tm, u_static) = static_toy(rubber);
    let m = &tm.model;
    let c = m.contact.as_ref().unwrap();
    let road = 3 * m.road_node().unwrap() + 2;
    let loaded = -(c.road.z0_m() + u_static[road]);
    let n = m.solids.len();
    let v = 11.2;
    let mut d = drive(40.0, 0.8);
    d.speed_m_s = v;
    let mut p = Rolling::new(
        m,
        Rubber::Viscoelastic {
            law: &law,
            a_t: vec![1.0; n],
        },
        1200.0,
        d,
    )
    .unwrap();
    let mut solver = Solver::new(&p, Options::default()).unwrap();
    let mut u = p.initial_state(&u_static);
    // the tread's outer radius before loading: the largest radius of a contact node
    let r_free = c
        .nodes
        .iter()
        .map(|&k| m.nodes[k as usize][0].hypot(m.nodes[k as usize][2]))
        .fold(0.0, f64::max);
    let omega0 = v / (r_free - (r_free - loaded) / 3.0);
    // up to speed on a frictionless road from the static state, then friction engaged
    roll_up(
        &mut p,
        &mut solver,
        &mut u,
        v,
        v / omega0,
        rubber.k,
        1e-3,
        |what, r| eprintln!("rolling up: {what}: {} corrections", r.newton),
    )
    .unwrap();
    let (omega, f, reps, stiffness) = free_rolling(&mut p, &mut solver, &mut u, omega0).unwrap();
    let r_e = v / omega;
    eprintln!(
        "free rolling at {omega} rad/s (R_e {r_e} m, loaded {loaded} m, free {r_free} m; \
         {} corrections, {} products; slip stiffness {stiffness} N): {f:?}",
        reps[0].newton, reps[0].krylov
    );
    (f, r_e, loaded, r_free)
}

#[test]
fn test_viscoelastic_free_rolling_resists_and_needs_no_torque() {
    let (f, r_e, loaded, r_free) = viscoelastic_free_rolling();
    // the dashpots take power and the road holds the tire back
    assert!(f.energy.viscous_w > 0.0);
    assert!(f.wrench.fx_n < 0.0, "Fx {}", f.wrench.fx_n);
    // no torque at free rolling: the bordered solve's torque row is within the tolerance
    assert!(
        f.axle_torque_nm.abs() < 1e-3 * LOAD_N * loaded,
        "T {}",
        f.axle_torque_nm
    );
    // a rolling tire's effective radius lies between its loaded and its free radius
    assert!(
        loaded < r_e && r_e < r_free,
        "R_e {r_e} m, loaded {loaded} m, free {r_free} m"
    );
    // the power the road puts in is what the dashpots and friction take: -2.1 % on this
    // 48-segment toy (its discretisation error; the PIARC refinement study is in
    // docs/validation.md), held within 3 %
    assert!(
        f.energy.relative_error.abs() < 0.03,
        "power balance {:+.4}: input {} W, dashpots {} W, friction {} W",
        f.energy.relative_error,
        f.energy.input_w,
        f.energy.viscous_w,
        f.energy.friction_w
    );
}
