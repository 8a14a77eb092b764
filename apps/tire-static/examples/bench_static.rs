//! Benchmark of the static footprint solver on the PIARC preset mesh: mesh size, time per
//! assembly and factorisation (Cholesky with nested dissection vs AMD), and the full
//! inflate + load run.
//!
//! `cargo run --release -p tire-static --example bench_static [segments] [element size, m]`

use roadgrip_fem::solid::NeoHooke;
use roadgrip_fem::sparse::{nested_dissection_dofs, DirectSolver, Factorisation, FillOrdering};
use roadgrip_mechanics::assembly::LoadAt;
use roadgrip_mechanics::newton::Ordering;
use roadgrip_mechanics::tire::{TireMaterials, TireModel};
use roadgrip_tiremesh::mesh::{build, RevolveOptions};
use std::time::Instant;

fn main() {
    let (mut spec, _) = roadgrip_tiremesh::presets::preset("piarc-165r15").unwrap();
    if let Some(n) = std::env::args().nth(1) {
        spec.mesh.segments = n.parse().unwrap();
    }
    if let Some(h) = std::env::args().nth(2) {
        spec.mesh.element_size_m = h.parse().unwrap();
    }
    let t = Instant::now();
    let (mesh, _) = build(&spec, RevolveOptions::from(&spec.mesh)).unwrap();
    let m3 = mesh.mesh3d.as_ref().unwrap();
    println!(
        "mesh: {} nodes, {} cells, {} membranes, section {} nodes {} cells, {} segments, built in {:.2} s",
        m3.nodes.len(),
        m3.cells.len(),
        m3.rebar_membranes.iter().map(|m| m.1.len()).sum::<usize>(),
        mesh.mesh2d.nodes.len(),
        mesh.mesh2d.cells.len(),
        m3.section_angles_rad.len(),
        t.elapsed().as_secs_f64()
    );
    let mats = TireMaterials::from_mesh(&mesh, NeoHooke::from_g_nu(1.17e6, 0.45));
    let tm = TireModel::build(&mesh, &mats, "piarc").unwrap();
    println!(
        "model: {} unknowns, {} contact candidates, {} cavity faces",
        tm.model.n_dofs(),
        tm.model.contact.as_ref().unwrap().nodes.len(),
        tm.model.pressure_faces.len()
    );
    let sys = roadgrip_mechanics::assembly::System::new(&tm.model);
    let mut k = roadgrip_fem::sparse::CscMatrix::zeros(sys.pattern.clone());
    let mut r = vec![0.0; tm.model.n_dofs()];
    let u = vec![0.0; tm.model.n_dofs()];
    for _ in 0..2 {
        let t = Instant::now();
        sys.assemble(
            &u,
            &LoadAt {
                pressure: 0.0,
                road_force: 0.0,
            },
            roadgrip_mechanics::newton::TangentKind::Symmetric,
            &mut r,
            Some(&mut k),
        )
        .unwrap();
        println!(
            "assembly with tangent: {:.3} s, nnz {}",
            t.elapsed().as_secs_f64(),
            k.values.len()
        );
    }
    let t = Instant::now();
    sys.assemble(
        &u,
        &LoadAt {
            pressure: 2e5,
            road_force: 0.0,
        },
        roadgrip_mechanics::newton::TangentKind::Symmetric,
        &mut r,
        None,
    )
    .unwrap();
    println!("residual only: {:.3} s", t.elapsed().as_secs_f64());
    let n = tm.model.n_dofs();
    let mut fixed: Vec<usize> = tm.model.fixed.iter().map(|f| f.0).collect();
    let road = 3 * tm.model.road_node().unwrap();
    fixed.extend([road, road + 1, road + 2]);
    let mut b = vec![1.0; n];
    for &d in &fixed {
        k.constrain(d, 0.0, 1e6, &mut b);
    }
    roadgrip_fem::sparse::DirectSolver::set_threads(2);
    for ordering in [Ordering::Amd, Ordering::NestedDissection] {
        let t = Instant::now();
        let fo = match ordering {
            Ordering::Amd => FillOrdering::Amd,
            Ordering::NestedDissection => {
                let mut c = tm.model.nodes.clone();
                c.push([f64::NAN; 3]);
                FillOrdering::Custom(nested_dissection_dofs(&sys.pattern, &c, 3))
            }
        };
        let mut s = DirectSolver::new(&sys.pattern, Factorisation::Cholesky, fo).unwrap();
        println!(
            "{ordering:?}: analysis {:.2} s, factor entries {:.3e}",
            t.elapsed().as_secs_f64(),
            s.factor_entries().unwrap_or(0) as f64
        );
        let t = Instant::now();
        s.factor(&k).unwrap();
        println!(
            "{ordering:?}: Cholesky factorisation {:.2} s",
            t.elapsed().as_secs_f64()
        );
        let t = Instant::now();
        let mut x = b.clone();
        s.solve(&mut x);
        println!("{ordering:?}: solve {:.3} s", t.elapsed().as_secs_f64());
    }
}
