//! The inflation load of the PIARC 165R15 mesh (issue 4, inflation stall): the cavity faces of
//! the mesher's mesh must form a consistently oriented surface that ends on fixed RIM nodes
//! only. Then the follower-pressure load stiffness restricted to the free dofs is symmetric
//! (its skew part lives on the open edges of the surface), so the symmetric tangent of
//! `Tangent::Symmetric` is the whole consistent tangent, and an indefinite symmetric tangent
//! is not an artefact of dropping a skew part.

use roadgrip_fem::shape::{Quad4, Tri3};
use roadgrip_fem::solid::{pressure_face, NeoHooke};
use roadgrip_mechanics::model::Face;
use roadgrip_mechanics::tire::{TireMaterials, TireModel};
use roadgrip_state::tire_mesh::sets;
use roadgrip_structure::cli::Mesher;
use std::collections::{HashMap, HashSet};
use tire_static::TireMesher;

#[test]
fn test_piarc_cavity_is_closed_by_rim_nodes_and_its_load_stiffness_is_symmetric() {
    let (mut spec, _) = TireMesher.preset("piarc-165r15").unwrap();
    spec.mesh.segments = 24;
    spec.mesh.element_size_m = 0.012;
    let mesh = TireMesher.mesh(&spec).unwrap();
    let rubber = NeoHooke::from_g_nu(spec.rubber.shear_modulus_pa, spec.rubber.poisson);
    let tm = TireModel::build(&mesh, &TireMaterials::from_mesh(&mesh, rubber), "piarc").unwrap();
    let m = &tm.model;
    let rim: HashSet<u32> = mesh
        .mesh3d
        .as_ref()
        .unwrap()
        .node_set(sets::RIM)
        .unwrap()
        .nodes
        .iter()
        .copied()
        .collect();
    // directed edges: each once (consistent orientation); an edge without its reverse is open
    // and must join two rim nodes
    let mut directed: HashMap<(u32, u32), usize> = HashMap::new();
    for f in &m.pressure_faces {
        let n = f.nodes();
        for i in 0..n.len() {
            *directed.entry((n[i], n[(i + 1) % n.len()])).or_default() += 1;
        }
    }
    assert!(
        directed.values().all(|&c| c == 1),
        "cavity faces disagree in orientation"
    );
    let open: Vec<(u32, u32)> = directed
        .keys()
        .filter(|&&(a, b)| !directed.contains_key(&(b, a)))
        .copied()
        .collect();
    assert!(!open.is_empty(), "the cavity is open at the rim");
    for &(a, b) in &open {
        assert!(
            rim.contains(&a) && rim.contains(&b),
            "open cavity edge ({a}, {b}) has a node off the rim"
        );
    }
    // assembled load stiffness at 200 kPa on the reference configuration, free dofs only
    let fixed: HashSet<usize> = m.fixed.iter().map(|f| f.0).collect();
    let mut k: HashMap<(usize, usize), f64> = HashMap::new();
    let mut scale = 0.0f64;
    for f in &m.pressure_faces {
        let ids = f.nodes();
        let nn = ids.len();
        let mut r = vec![0.0; 3 * nn];
        let mut ke = vec![0.0; 9 * nn * nn];
        match f {
            Face::Quad(q) => {
                let x = q.map(|n| m.nodes[n as usize]);
                pressure_face::<Quad4, 4>(2.0e5, &x, &mut r, Some(&mut ke));
            }
            Face::Tri(t) => {
                let x = t.map(|n| m.nodes[n as usize]);
                pressure_face::<Tri3, 3>(2.0e5, &x, &mut r, Some(&mut ke));
            }
        }
        for a in 0..3 * nn {
            for b in 0..3 * nn {
                let (i, j) = (
                    3 * ids[a / 3] as usize + a % 3,
                    3 * ids[b / 3] as usize + b % 3,
                );
                if !fixed.contains(&i) && !fixed.contains(&j) {
                    *k.entry((i, j)).or_default() += ke[a * 3 * nn + b];
                }
            }
        }
    }
    for v in k.values() {
        scale = scale.max(v.abs());
    }
    let skew = k
        .iter()
        .map(|(&(i, j), v)| (v - k.get(&(j, i)).copied().unwrap_or(0.0)).abs())
        .fold(0.0f64, f64::max);
    println!("load stiffness: max |K| = {scale:.4e} N/m, max |K - K^T| = {skew:.4e} N/m");
    // round-off of a sum of a few face terms
    assert!(skew < 1e-10 * scale, "skew part {skew} against {scale}");
    // the preset's rubber is tread-like (MPa), not a balloon
    assert!(rubber.g > 5.0e5, "G = {} Pa", rubber.g);
}
