//! The PIARC 165R15 inflates to 200 kPa on the graded 48-segment mesh that stalled at 20-37 %
//! of the pressure while the mesher laid the steel belts in the lower sidewalls too (issue 4):
//! compressed there by the inflation, the stiff cords buckled the coarse host elements. Under
//! inflation the belts and the cap carry tension (membrane theory of the inflated torus: the
//! crown carries the hoop and meridional tension of order p r); only near the belt edges may
//! a cord be slightly compressed, here by less than a tenth of the largest tension (the
//! misplaced belts were compressed by as much as they were stretched in the crown).

use roadgrip_fem::solid::NeoHooke;
use roadgrip_mechanics::load_path::{RoadControl, Solver, Target};
use roadgrip_mechanics::membrane_forces::layer_cord_forces;
use roadgrip_mechanics::newton::Options;
use roadgrip_mechanics::tire::{layer_kind, TireMaterials, TireModel};
use roadgrip_structure::cli::Mesher;
use tire_static::TireMesher;

#[test]
fn test_piarc_inflates_to_200_kpa_with_the_crown_cords_in_tension() {
    let (mut spec, _) = TireMesher.preset("piarc-165r15").unwrap();
    spec.mesh.segments = 48;
    spec.mesh.element_size_m = 0.012;
    spec.mesh.tread_layers = 2;
    let mesh = TireMesher.mesh(&spec).unwrap();
    let rubber = NeoHooke::from_g_nu(spec.rubber.shear_modulus_pa, spec.rubber.poisson);
    let tm = TireModel::build(&mesh, &TireMaterials::from_mesh(&mesh, rubber), "piarc").unwrap();
    let m = &tm.model;
    let mut solver = Solver::new(
        m,
        Options {
            initial_increment: 0.25,
            ..Options::default()
        },
    )
    .unwrap();
    let report = solver
        .step(
            "inflation",
            Target {
                pressure: 2.0e5,
                fixed_scale: 1.0,
                road: Some(RoadControl::Height(0.0)),
            },
        )
        .expect("the PIARC tire inflates to 200 kPa");
    println!(
        "{} unknowns: {} increments, {} iterations",
        m.n_dofs(),
        report.increments,
        report.iterations
    );
    let forces = layer_cord_forces(m, &solver.u);
    // the layers under test: the steel belts and the cap (the mesher names them)
    let tested: Vec<usize> = (0..mesh.rebar.len())
        .filter(|&l| layer_kind(&mesh.rebar[l].name) == Some("belt") || mesh.rebar[l].name == "CAP")
        .collect();
    let names: Vec<&str> = tested
        .iter()
        .map(|&l| mesh.rebar[l].name.as_str())
        .collect();
    assert_eq!(
        names
            .iter()
            .filter(|n| layer_kind(n) == Some("belt"))
            .count(),
        2,
        "two belts expected among the layers {names:?}"
    );
    assert!(
        names.contains(&"CAP"),
        "a CAP layer expected among {names:?}"
    );
    for &l in &tested {
        let name = &mesh.rebar[l].name;
        let f = forces[l];
        println!(
            "{name}: {} membranes, mean {:.0} N/m, min {:.0}, max {:.0}",
            f.count, f.mean_n_per_m, f.min_n_per_m, f.max_n_per_m
        );
        assert!(f.count > 0, "{name}: the layer has no membranes");
        assert!(
            f.mean_n_per_m > 0.0,
            "{name}: the layer is compressed on average"
        );
        assert!(
            f.min_n_per_m > -0.1 * f.max_n_per_m,
            "{name}: compressed by {:.0} N/m (max {:.0})",
            f.min_n_per_m,
            f.max_n_per_m
        );
    }
}
