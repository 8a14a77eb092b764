//! The toy tire through inflation and a wheel load: a footprint, and the forces in balance.
//!
//! Balance (statics of the converged state): the road, load-controlled at W, pushes the tire
//! up by the contact force, which Newton's stop (|R_free| <= tolerance x reference force)
//! holds at W to within that bound; the rim carries the same load down (the sum of the
//! vertical reactions at the fixed rim dofs is -W: the elements' internal forces sum to zero
//! and the follower pressure on the cavity, bounded by the fixed rim, has no net vertical
//! force), to within the sum of the free residuals.

use roadgrip_fem::solid::NeoHooke;
use roadgrip_mechanics::assembly::LoadAt;
use roadgrip_mechanics::newton::TangentKind;
use roadgrip_mechanics::newton::{Options, Tangent};
use roadgrip_mechanics::tire::{TireMaterials, TireModel};
use roadgrip_mechanics::toy::ToyTire;
use roadgrip_structure::footprint::{run_static, StaticCase};

#[test]
fn test_toy_tire_inflates_and_makes_a_footprint() {
    let mesh = ToyTire::default().mesh();
    let mats = TireMaterials::from_mesh(&mesh, NeoHooke::from_g_nu(1.9e6, 0.45));
    let tm = TireModel::build(&mesh, &mats, "toy").unwrap();
    let case = StaticCase {
        inflation_pa: 2.0e5,
        loads_n: vec![150.0, 300.0],
        options: Options {
            verbose: true,
            initial_increment: 0.5,
            ..Options::default()
        },
        half_model: false,
    };
    let t = std::time::Instant::now();
    let (res, solver) = run_static(&tm, &case, |s| eprintln!("{s}"))
        .map_err(|f| f.error)
        .unwrap();
    eprintln!(
        "{:?} in {:.2} s, {:?}",
        res.points,
        t.elapsed().as_secs_f64(),
        res.timing
    );
    let last = res.points.last().unwrap();
    assert!(last.deflection_m > 0.0 && last.area_m2 > 0.0);
    // the peak nodal pressure bounds the mean from above; the road carries the load
    assert!(last.mean_pressure_pa > 0.0 && last.mean_pressure_pa <= last.peak_pressure_pa);
    assert!(res.points[1].deflection_m > res.points[0].deflection_m);

    // force balance at the last load
    let w = *case.loads_n.last().unwrap();
    let m = &tm.model;
    let mut r = vec![0.0; solver.u.len()];
    let reference = solver
        .system
        .assemble(
            &solver.u,
            &LoadAt {
                pressure: case.inflation_pa,
                road_force: w,
            },
            TangentKind::Symmetric,
            &mut r,
            None,
        )
        .expect("the converged state has no inverted element");
    let bound = case.options.tolerance * reference;
    let road_z = 3 * m.road_node().expect("the tire model has a road") + 2;
    let mut fixed = vec![false; r.len()];
    for &(d, _) in &m.fixed {
        fixed[d] = true;
    }
    let free_sum_z: f64 = (0..r.len())
        .filter(|&d| !fixed[d] && d % 3 == 2)
        .map(|d| r[d].abs())
        .sum();
    let rim_z: f64 = m
        .fixed
        .iter()
        .filter(|&&(d, _)| d % 3 == 2 && d != road_z)
        .map(|&(d, _)| r[d])
        .sum();
    let contact = solver.contact_force();
    eprintln!(
        "W = {w} N: contact force {contact:.6} N, rim reaction {rim_z:.6} N; Newton bound {bound:.3e} N, sum of free |R_z| {free_sum_z:.3e} N"
    );
    assert!(
        (contact - w).abs() <= bound,
        "contact force {contact} N against the wheel load {w} N (Newton bound {bound:.3e} N)"
    );
    assert!(
        (rim_z + w).abs() <= free_sum_z + 1e-9 * w,
        "rim reaction {rim_z} N against -{w} N (free residuals {free_sum_z:.3e} N)"
    );
    assert!(free_sum_z < 1e-3 * w, "free residuals {free_sum_z} N");
}

/// The half model (the corrections solved on the dofs of the half-turn symmetry about the
/// vertical axis) against the whole tire on all its unknowns: the same footprint, and the
/// whole tire's own solution is the symmetric field u(Q X) = Q u(X) the half model assumes.
#[test]
fn test_the_half_model_of_the_toy_tire_gives_the_whole_tires_footprint() {
    use roadgrip_mechanics::load_path::Symmetry;
    let mesh = ToyTire::default().mesh();
    let mats = TireMaterials::from_mesh(&mesh, NeoHooke::from_g_nu(1.9e6, 0.45));
    let tm = TireModel::build(&mesh, &mats, "toy").unwrap();
    let run = |half_model: bool| {
        let case = StaticCase {
            inflation_pa: 2.0e5,
            loads_n: vec![300.0],
            // the static stage's solver: LBL^T where the tangent is indefinite, GMRES on an
            // earlier factorisation while it converges (both on the reduced system here)
            options: Options {
                tangent: Tangent::Auto,
                reuse_factor: true,
                initial_increment: 0.5,
                tolerance: 1e-8,
                ..Options::default()
            },
            half_model,
        };
        let (res, solver) = run_static(&tm, &case, |s| eprintln!("{s}"))
            .map_err(|f| f.error)
            .unwrap();
        (res, solver.symmetry.clone())
    };
    let (full, full_symmetry) = run(false);
    let (half, half_symmetry) = run(true);
    assert_eq!(full_symmetry, Symmetry::Full);
    assert_eq!(half_symmetry, Symmetry::HalfTurn);
    let n = tm.model.n_dofs();
    assert_eq!(full.solved_unknowns, n);
    // a pair of image nodes shares three dofs, a node on the axis and the road keep one of
    // three
    let on_axis = tm
        .model
        .nodes
        .iter()
        .filter(|p| p[0].abs() < 1e-9 && p[1].abs() < 1e-9)
        .count()
        + 1;
    assert_eq!(half.solved_unknowns, (n - 3 * on_axis) / 2 + on_axis);
    assert!(
        half.timing.reuses + half.timing.reuse_failures > 0,
        "the reduced GMRES was not tried: {:?}",
        half.timing
    );
    // the same print: Newton stops both at 1e-8 of the force scale
    let (a, b) = (&full.points[0], &half.points[0]);
    for (what, x, y) in [
        ("deflection", a.deflection_m, b.deflection_m),
        ("length", a.length_m, b.length_m),
        ("width", a.width_m, b.width_m),
        ("area", a.area_m2, b.area_m2),
    ] {
        assert!(
            (x - y).abs() <= 1e-6 * x.abs(),
            "{what}: whole tire {x}, half model {y}"
        );
    }
    // the same displacements everywhere
    let u_max = full.u.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let apart = full
        .u
        .iter()
        .zip(&half.u)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(
        apart <= 1e-6 * u_max,
        "the half model's displacements differ by {apart:.3e} m (max |u| {u_max:.3e} m)"
    );
    // the whole tire's displacement field has the symmetry: each node's image moves by Q u
    let nodes = &tm.model.nodes;
    let mut worst = 0.0f64;
    for (i, p) in nodes.iter().enumerate() {
        let j = nodes
            .iter()
            .position(|q| (q[0] + p[0]).abs() + (q[1] + p[1]).abs() + (q[2] - p[2]).abs() < 1e-9)
            .expect("every node of the toy tire has an image");
        for (c, s) in [-1.0, -1.0, 1.0].into_iter().enumerate() {
            worst = worst.max((full.u[3 * j + c] - s * full.u[3 * i + c]).abs());
        }
    }
    assert!(
        worst <= 1e-6 * u_max,
        "the whole tire's solution departs from the symmetry by {worst:.3e} m (max |u| {u_max:.3e} m)"
    );
}
