//! The PIARC 165R15 inflates to 200 kPa on the graded 48-segment mesh that stalled at 20-37 %
//! of the pressure while the mesher laid the steel belts in the lower sidewalls too (issue 4):
//! compressed there by the inflation, the stiff cords buckled the coarse host elements. Under
//! inflation the belts and the cap carry tension (membrane theory of the inflated torus: the
//! crown carries the hoop and meridional tension of order p r); only near the belt edges may
//! a cord be slightly compressed, here by less than a tenth of the largest tension (the
//! misplaced belts were compressed by as much as they were stretched in the crown).

use roadgrip_fem::solid::{fibre_direction, fibre_membrane, NeoHooke};
use roadgrip_mechanics::load_path::{RoadControl, Solver, Target};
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
    let u = &solver.u;
    // per layer: (sum N, count, min N, max N)
    let mut stats = vec![(0.0, 0usize, f64::INFINITY, f64::NEG_INFINITY); m.layers.len()];
    for mb in &m.membranes {
        let name = &mesh.rebar[mb.layer].name;
        if layer_kind(name) != Some("belt") && name != "CAP" {
            continue;
        }
        let x0: [[f64; 3]; 4] = std::array::from_fn(|a| m.nodes[mb.nodes[a] as usize]);
        let x: [[f64; 3]; 4] = std::array::from_fn(|a| {
            let d = 3 * mb.nodes[a] as usize;
            [x0[a][0] + u[d], x0[a][1] + u[d + 1], x0[a][2] + u[d + 2]]
        });
        let refd = m.fibre_reference;
        let dir = |p: &[f64; 3], g1: &[f64; 3], g2: &[f64; 3]| {
            fibre_direction(g1, g2, &refd.at(p), mb.angle_rad)
        };
        let mut f = [0.0; 12];
        let n = fibre_membrane(&m.layers[mb.layer], &x0, &x, dir, &mut f, None, false);
        let st = &mut stats[mb.layer];
        *st = (st.0 + n, st.1 + 1, st.2.min(n), st.3.max(n));
    }
    for (l, &(sum, count, min, max)) in stats.iter().enumerate() {
        if count == 0 {
            continue;
        }
        let name = &mesh.rebar[l].name;
        println!(
            "{name}: mean {:.0} N/m, min {min:.0}, max {max:.0}",
            sum / count as f64
        );
        assert!(sum > 0.0, "{name}: the layer is compressed on average");
        assert!(
            min > -0.1 * max,
            "{name}: compressed by {min:.0} N/m (max {max:.0})"
        );
    }
}
