//! The half-turn symmetry of a tire standing on a plane road: the rotation by 180 degrees
//! about the vertical axis through the wheel centre, Q (x, y, z) = (-x, -y, z) (x forward, y
//! along the axle, z up). It maps the tire onto itself, cross-ply and +-21 degree belts
//! included: a cord at angle a to the circumferential direction at (x, y, z) goes to a cord at
//! the same angle at (-x, -y, z), where the two mirror planes (x = 0, y = 0) would swap +a and
//! -a. The inflation pressure, the rim, the frictionless plane road and the wheel load are
//! invariant too, so the static footprint is a symmetric field, u(Q X) = Q u(X), and Newton's
//! corrections can be solved on half the unknowns ([`roadgrip_fem::sparse::Reduction`]):
//! each pair of image nodes shares one displacement (the image's x and y components negated),
//! and a node on the axis (x = y = 0) moves only vertically.
//!
//! Friction, a rolling direction, a road texture or an external load break the symmetry; so
//! does a mesh that is not its own image. [`half_turn`] checks every part of the model and
//! says what breaks it.

use crate::model::{Model, Solid};
use crate::road::Road;
use roadgrip_fem::shape::{Quad4, Reference};
use roadgrip_fem::solid::tensor::{cross, norm};
use roadgrip_fem::solid::{fibre_direction, surface_basis};
use roadgrip_fem::sparse::Tie;
use std::collections::HashMap;

/// The image Q p of a point.
fn image(p: &[f64; 3]) -> [f64; 3] {
    [-p[0], -p[1], p[2]]
}

/// Q's sign on component c of a vector.
const SIGN: [f64; 3] = [-1.0, -1.0, 1.0];

/// The image node of every mesh node (itself on the axis), found within `tol` (m) of the
/// image point on a hash grid of that size; the first node without an image is the error.
fn image_nodes(nodes: &[[f64; 3]], tol: f64) -> Result<Vec<u32>, String> {
    let key = |p: &[f64; 3]| p.map(|c| (c / tol).round() as i64);
    let mut grid: HashMap<[i64; 3], Vec<u32>> = HashMap::with_capacity(nodes.len());
    for (i, p) in nodes.iter().enumerate() {
        grid.entry(key(p)).or_default().push(i as u32);
    }
    let mut out = Vec::with_capacity(nodes.len());
    for (i, p) in nodes.iter().enumerate() {
        let q = image(p);
        let k = key(&q);
        let mut found = None;
        'search: for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    let Some(ids) = grid.get(&[k[0] + dx, k[1] + dy, k[2] + dz]) else {
                        continue;
                    };
                    for &j in ids {
                        let r = nodes[j as usize];
                        if (0..3).all(|c| (r[c] - q[c]).abs() <= tol) {
                            found = Some(j);
                            break 'search;
                        }
                    }
                }
            }
        }
        match found {
            Some(j) => out.push(j),
            None => {
                return Err(format!(
                    "node {i} at ({:.6}, {:.6}, {:.6}) m has no image within {tol:.1e} m of \
                     ({:.6}, {:.6}, {:.6}) m",
                    p[0], p[1], p[2], q[0], q[1], q[2]
                ))
            }
        }
    }
    // the half turn is an involution: a node is the image of its image (coincident nodes
    // would map two nodes onto one)
    for (i, &j) in out.iter().enumerate() {
        if out[j as usize] as usize != i {
            return Err(format!(
                "nodes {i} and {} have the same image, node {j} (coincident nodes)",
                out[j as usize]
            ));
        }
    }
    Ok(out)
}

fn sorted<const N: usize>(ids: &[u32], map: impl Fn(u32) -> u32) -> [u32; N] {
    let mut k = [u32::MAX; N];
    for (slot, &i) in k.iter_mut().zip(ids) {
        *slot = map(i);
    }
    k.sort_unstable();
    k
}

/// A face's nodes in their cyclic order from the smallest, the sense kept: the key of an
/// oriented face (the half turn, a rotation, keeps the sense of the image's nodes).
fn cyclic(ids: &[u32], map: impl Fn(u32) -> u32) -> [u32; 4] {
    let mapped: Vec<u32> = ids.iter().map(|&i| map(i)).collect();
    let start = (0..mapped.len())
        .min_by_key(|&k| mapped[k])
        .expect("a face has nodes");
    let mut k = [u32::MAX; 4];
    for (a, slot) in k.iter_mut().enumerate().take(mapped.len()) {
        *slot = mapped[(start + a) % mapped.len()];
    }
    k
}

/// How often each key occurs.
fn counts<K: std::hash::Hash + Eq>(keys: impl Iterator<Item = K>) -> HashMap<K, usize> {
    let mut c = HashMap::new();
    for k in keys {
        *c.entry(k).or_insert(0) += 1;
    }
    c
}

/// The dof ties of the half-turn symmetry of `model` (one per dof, [`Model::n_dofs`]), or
/// what breaks it: a node without an image, an element, cord, pressure face, prescribed
/// displacement or contact node whose image differs, friction, a road that is not a plane.
pub fn half_turn(model: &Model) -> Result<Vec<Tie>, String> {
    let extent = model
        .nodes
        .iter()
        .flat_map(|p| p.iter())
        .fold(0.0f64, |m, c| m.max(c.abs()));
    // far below any element size, far above the round-off of a revolved mesh
    let tol = 1e-7 * extent.max(1e-3);
    let img = image_nodes(&model.nodes, tol)?;
    let map = |i: u32| img[i as usize];
    // the elements with their material, each as often as its image
    let solid_key = |s: &Solid, m: u16, f: &dyn Fn(u32) -> u32| (sorted::<8>(s.nodes(), f), m);
    let solids = counts(
        model
            .solids
            .iter()
            .zip(&model.solid_material)
            .map(|(s, &m)| solid_key(s, m, &|i| i)),
    );
    for (e, (s, &m)) in model.solids.iter().zip(&model.solid_material).enumerate() {
        if solids.get(&solid_key(s, m, &map)) != solids.get(&solid_key(s, m, &|i| i)) {
            return Err(format!(
                "solid {e} (material {m}) has no image of the same material in the mesh"
            ));
        }
    }
    // the cords: the membranes of a layer on the image's nodes (layers may share a surface),
    // as many as on its own, one with the image of its cord (a line: either sense); the cord
    // is checked at the centre, the reference direction being Q-equivariant everywhere
    let mut membranes: HashMap<([u32; 4], usize), Vec<usize>> = HashMap::new();
    for (k, mb) in model.membranes.iter().enumerate() {
        membranes
            .entry((sorted::<4>(&mb.nodes, |i| i), mb.layer))
            .or_default()
            .push(k);
    }
    let centre = Quad4::eval(&[0.0, 0.0]);
    let cord = |k: usize| {
        let mb = &model.membranes[k];
        let x0 = mb.nodes.map(|i| model.nodes[i as usize]);
        let (g1, g2, p) = surface_basis(&x0, &centre);
        fibre_direction(&g1, &g2, &model.fibre_reference.at(&p), mb.angle_rad)
    };
    for (k, mb) in model.membranes.iter().enumerate() {
        let own = membranes[&(sorted::<4>(&mb.nodes, |i| i), mb.layer)].len();
        let Some(images) = membranes.get(&(sorted::<4>(&mb.nodes, map), mb.layer)) else {
            return Err(format!(
                "membrane {k} (layer {}) has no image in its layer",
                mb.layer
            ));
        };
        let a = cord(k);
        let qa = [SIGN[0] * a[0], SIGN[1] * a[1], SIGN[2] * a[2]];
        let parallel = |j: &usize| norm(&cross(&qa, &cord(*j))) <= 1e-6;
        if images.len() != own || !images.iter().any(parallel) {
            return Err(format!(
                "membrane {k} (layer {}): the cords of its image are not the image of its cords",
                mb.layer
            ));
        }
    }
    // the pressure faces, oriented, each as often as its image
    let faces = counts(
        model
            .pressure_faces
            .iter()
            .map(|f| cyclic(f.nodes(), |i| i)),
    );
    for (k, f) in model.pressure_faces.iter().enumerate() {
        if faces.get(&cyclic(f.nodes(), map)) != faces.get(&cyclic(f.nodes(), |i| i)) {
            return Err(format!(
                "pressure face {k} has no image of the same orientation"
            ));
        }
    }
    let n_mesh = model.nodes.len();
    // prescribed displacements: the image dof prescribed to the image value
    let fixed: HashMap<usize, f64> = model.fixed.iter().copied().collect();
    let scale = model.fixed.iter().fold(0.0f64, |m, f| m.max(f.1.abs()));
    for &(d, v) in &model.fixed {
        let (node, c) = (d / 3, d % 3);
        let want = SIGN[c] * v;
        let ok = if node < n_mesh {
            let image_dof = 3 * img[node] as usize + c;
            fixed
                .get(&image_dof)
                .is_some_and(|&w| (w - want).abs() <= 1e-12 * scale.max(1e-30))
        } else {
            // the road node is on the axis: only its height may be prescribed away from zero
            c == 2 || v == 0.0
        };
        if !ok {
            return Err(format!(
                "the prescribed displacement of dof {d} has no image"
            ));
        }
    }
    if let Some(c) = &model.contact {
        if c.friction.is_some() {
            return Err("friction acts on the road contact".into());
        }
        if !matches!(c.road, Road::Plane { .. }) {
            return Err("the road is not a plane".into());
        }
        let mut area: HashMap<u32, Vec<f64>> = HashMap::new();
        for (&n, &a) in c.nodes.iter().zip(&c.areas) {
            area.entry(n).or_default().push(a);
        }
        for (&n, &a) in c.nodes.iter().zip(&c.areas) {
            let same = |b: &f64| (a - b).abs() <= 1e-9 * a.abs().max(b.abs());
            let own = area[&n].len();
            if !area
                .get(&map(n))
                .is_some_and(|b| b.len() == own && b.iter().any(same))
            {
                return Err(format!("contact node {n} has no image of the same area"));
            }
        }
    }
    // the ties: a pair of image nodes shares the dofs of the first of the two
    let mut ties = Vec::with_capacity(model.n_dofs());
    let mut first: Vec<u32> = vec![u32::MAX; n_mesh];
    let mut next = 0usize;
    for i in 0..n_mesh {
        let j = img[i] as usize;
        if j == i {
            ties.extend(on_axis(next));
            next += 1;
        } else if first[j] != u32::MAX {
            let g = first[j] as usize;
            ties.extend((0..3).map(|c| Tie::To {
                reduced: g + c,
                sign: SIGN[c],
            }));
        } else {
            first[i] = next as u32;
            ties.extend((0..3).map(|c| Tie::To {
                reduced: next + c,
                sign: 1.0,
            }));
            next += 3;
        }
    }
    if model.road_node().is_some() {
        ties.extend(on_axis(next));
    }
    Ok(ties)
}

/// The ties of a node on the axis (its own image): x and y held at zero, z the reduced dof
/// `reduced`.
fn on_axis(reduced: usize) -> [Tie; 3] {
    [Tie::Zero, Tie::Zero, Tie::To { reduced, sign: 1.0 }]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::Friction;
    use crate::model::Face;
    use crate::tire::{TireMaterials, TireModel};
    use crate::toy::ToyTire;
    use roadgrip_fem::solid::NeoHooke;

    fn toy() -> Model {
        let mesh = ToyTire {
            n_arch: 8,
            n_theta: 24,
            ..ToyTire::default()
        }
        .mesh();
        let mats = TireMaterials::from_mesh(&mesh, NeoHooke::from_g_nu(1.9e6, 0.45));
        TireModel::build(&mesh, &mats, "toy").unwrap().model
    }

    #[test]
    fn test_the_toy_tire_has_the_half_turn_symmetry_and_each_pair_of_nodes_shares_its_dofs() {
        let m = toy();
        let ties = half_turn(&m).unwrap();
        assert_eq!(ties.len(), m.n_dofs());
        // nodes on the axis (the crown's centre line at the top and bottom) and the road
        // node keep only their vertical dof
        let on_axis = m
            .nodes
            .iter()
            .filter(|p| p[0].abs() < 1e-9 && p[1].abs() < 1e-9)
            .count();
        let zero = ties.iter().filter(|t| **t == Tie::Zero).count();
        assert!(on_axis > 0);
        assert_eq!(zero, 2 * (on_axis + 1));
        let reduced = ties
            .iter()
            .filter_map(|t| match t {
                Tie::To { reduced, .. } => Some(*reduced + 1),
                Tie::Zero => None,
            })
            .max()
            .unwrap();
        // the pairs share their three dofs, the axis keeps one of three
        assert_eq!(reduced, (m.n_dofs() - 3 * (on_axis + 1)) / 2 + on_axis + 1);
    }

    #[test]
    fn test_what_breaks_the_half_turn_symmetry_is_named() {
        let broken = |change: &dyn Fn(&mut Model)| {
            let mut m = toy();
            change(&mut m);
            half_turn(&m).unwrap_err()
        };
        let why = broken(&|m| {
            m.contact.as_mut().unwrap().friction = Some(Friction {
                mu: 0.8,
                stick_penalty_pa_m: 1e9,
            })
        });
        assert!(why.contains("friction"), "{why}");
        let why = broken(&|m| m.nodes[5][0] += 1e-4);
        assert!(why.contains("has no image"), "{why}");
        // a belt membrane with the opposite cord angle: the mirror image, not the half-turn's
        let why = broken(&|m| {
            let k = m
                .membranes
                .iter()
                .position(|mb| {
                    mb.angle_rad.to_degrees().abs() > 10.0 && mb.angle_rad.to_degrees().abs() < 80.0
                })
                .unwrap();
            m.membranes[k].angle_rad = -m.membranes[k].angle_rad;
        });
        assert!(why.contains("cords"), "{why}");
        let why = broken(&|m| m.fixed.push((3 * 7, 1e-3)));
        assert!(why.contains("prescribed"), "{why}");
        let why = broken(&|m| m.solid_material[3] = 1);
        assert!(why.contains("has no image of the same material"), "{why}");
        // a pressure face turned inside out on one side
        let why = broken(&|m| {
            m.pressure_faces[2] = match m.pressure_faces[2] {
                Face::Quad([a, b, c, d]) => Face::Quad([a, d, c, b]),
                Face::Tri([a, b, c]) => Face::Tri([a, c, b]),
            };
        });
        assert!(why.contains("pressure face"), "{why}");
        // a solid given twice
        let why = broken(&|m| {
            m.solids.push(m.solids[0]);
            m.solid_material.push(m.solid_material[0]);
        });
        assert!(why.contains("no image of the same material"), "{why}");
    }
}
