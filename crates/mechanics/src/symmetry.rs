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

use crate::model::{FibreReference, Model};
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
                    "node {i} at ({:.4}, {:.4}, {:.4}) m has no image at ({:.4}, {:.4}, {:.4}) m",
                    p[0], p[1], p[2], q[0], q[1], q[2]
                ))
            }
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
    // the elements, with their material
    let solids: HashMap<[u32; 8], u16> = model
        .solids
        .iter()
        .zip(&model.solid_material)
        .map(|(s, &m)| (sorted::<8>(s.nodes(), |i| i), m))
        .collect();
    for (e, (s, m)) in model.solids.iter().zip(&model.solid_material).enumerate() {
        if solids.get(&sorted::<8>(s.nodes(), map)) != Some(m) {
            return Err(format!(
                "solid {e} has no image of the same material in the mesh"
            ));
        }
    }
    // the cords: the image membrane of the same layer (layers may share a surface) has the
    // image of the cord (a line: either sense)
    let membranes: HashMap<([u32; 4], usize), usize> = model
        .membranes
        .iter()
        .enumerate()
        .map(|(k, mb)| ((sorted::<4>(&mb.nodes, |i| i), mb.layer), k))
        .collect();
    let centre = Quad4::eval(&[0.0, 0.0]);
    let cord = |k: usize| {
        let mb = &model.membranes[k];
        let x0 = mb.nodes.map(|i| model.nodes[i as usize]);
        let (g1, g2, p) = surface_basis(&x0, &centre);
        let reference = match model.fibre_reference {
            FibreReference::Circumferential => FibreReference::Circumferential.at(&p),
            FibreReference::Fixed(d) => d,
        };
        fibre_direction(&g1, &g2, &reference, mb.angle_rad)
    };
    for (k, mb) in model.membranes.iter().enumerate() {
        let Some(&j) = membranes.get(&(sorted::<4>(&mb.nodes, map), mb.layer)) else {
            return Err(format!(
                "membrane {k} (layer {}) has no image in its layer",
                mb.layer
            ));
        };
        let a = cord(k);
        let qa = [SIGN[0] * a[0], SIGN[1] * a[1], SIGN[2] * a[2]];
        if norm(&cross(&qa, &cord(j))) > 1e-6 {
            return Err(format!(
                "membrane {k} (layer {}): the cords of its image {j} are not the image of its cords",
                mb.layer
            ));
        }
    }
    let faces: std::collections::HashSet<[u32; 4]> = model
        .pressure_faces
        .iter()
        .map(|f| sorted::<4>(f.nodes(), |i| i))
        .collect();
    for (k, f) in model.pressure_faces.iter().enumerate() {
        if !faces.contains(&sorted::<4>(f.nodes(), map)) {
            return Err(format!("pressure face {k} has no image"));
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
        let area: HashMap<u32, f64> = c
            .nodes
            .iter()
            .copied()
            .zip(c.areas.iter().copied())
            .collect();
        for (&n, &a) in c.nodes.iter().zip(&c.areas) {
            if !area
                .get(&map(n))
                .is_some_and(|&b| (a - b).abs() <= 1e-9 * a.abs().max(b.abs()))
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
            ties.extend([
                Tie::Zero,
                Tie::Zero,
                Tie::To {
                    reduced: next,
                    sign: 1.0,
                },
            ]);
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
        ties.extend([
            Tie::Zero,
            Tie::Zero,
            Tie::To {
                reduced: next,
                sign: 1.0,
            },
        ]);
    }
    Ok(ties)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::Friction;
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
        assert!(why.contains("solid 3"), "{why}");
    }
}
