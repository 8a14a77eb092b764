//! Which cross-section cell each element of the revolved mesh comes from (the 2D cell whose
//! revolution it is), found geometrically: an element's nodes lie at the (r, z) of the 2D
//! cell's nodes, so the map needs no numbering convention of the revolve.

use roadgrip_state::tire_mesh::{Cell2d, Cell3d, TireMesh};
use std::collections::HashMap;

/// Quantum of the (r, z) key, m.
const KEY_QUANTUM_M: f64 = 1.0e-8;

fn key(r: f64, z: f64) -> (i64, i64) {
    (
        (r / KEY_QUANTUM_M).round() as i64,
        (z / KEY_QUANTUM_M).round() as i64,
    )
}

/// The cross-section cell of every 3D cell of `mesh`.
pub fn section_cells(mesh: &TireMesh) -> Result<Vec<u32>, String> {
    let m2 = &mesh.mesh2d;
    let m3 = mesh.mesh3d.as_ref().ok_or("the mesh has no 3D mesh")?;
    let node2: HashMap<(i64, i64), u32> = m2
        .nodes
        .iter()
        .enumerate()
        .map(|(i, p)| (key(p[0], p[1]), i as u32))
        .collect();
    let mut cell2: HashMap<Vec<u32>, u32> = HashMap::new();
    for (i, c) in m2.cells.iter().enumerate() {
        let mut ids: Vec<u32> = match c {
            Cell2d::Quad(q) => q.to_vec(),
            Cell2d::Tri(t) => t.to_vec(),
        };
        ids.sort_unstable();
        cell2.insert(ids, i as u32);
    }
    m3.cells
        .iter()
        .enumerate()
        .map(|(e, c)| {
            let plane: &[u32] = match c {
                Cell3d::Hex(h) => &h[..4],
                Cell3d::Wedge(w) => &w[..3],
            };
            let mut ids = Vec::with_capacity(4);
            for &n in plane {
                let p = m3.nodes[n as usize];
                let id = node2
                    .get(&key(p[0].hypot(p[2]), p[1]))
                    .ok_or_else(|| format!("node {n} of 3D cell {e} lies on no section node"))?;
                ids.push(*id);
            }
            ids.sort_unstable();
            cell2
                .get(&ids)
                .copied()
                .ok_or_else(|| format!("3D cell {e} is not the revolution of a section cell"))
        })
        .collect()
}
