//! The FE tire as the water sees it, and the water's forces back on the FE tire.
//!
//! The wetted surface is the tire model's outer surface (tread and sidewalls,
//! [`roadgrip_structure::output::outer_surface_ids`]) at the current displacements, placed in
//! the water frame and capped at the rim ([`roadgrip_hydro::footprint_body::place`]): pavement
//! at z = 0, the tire's centre plane at y = 0, the axle at height `axle_z`, the surface nodes
//! spinning about the axle ([`roadgrip_hydro::tire_body::TireBody::spin_velocities`]).
//!
//! The water box holds the half y >= 0 behind a symmetry plane, so the water solver's nodal
//! forces f_i (thesis eq. 6.81) are those of the half of the load field inside the box. The
//! whole tire's load is its symmetric extension: with p(i) the node mirrored about the centre
//! plane and M = diag(1, -1, 1),
//!
//!   F_i = f_i + M f_p(i),
//!
//! exact for a mesh symmetric about its centre plane (a centre-plane node is its own mirror
//! and gets twice its x and z share, no y). Forces on the caps' centre nodes (the rim disc) go
//! to the rigid rim and are not applied to the mesh.

use crate::error::Error;
use roadgrip_hydro::footprint_body::place;
use roadgrip_mechanics::tire::TireModel;
use roadgrip_state::trisurface::TriSurface;
use std::collections::HashMap;

/// How far a node's mirror image may lie from the mesh node taken as its partner, m.
const MIRROR_TOLERANCE: f64 = 1e-6;

/// The outer surface of a tire model, with the mirror pairing of its nodes.
#[derive(Debug, Clone)]
pub struct Wetted {
    /// Mesh node of each surface node.
    pub ids: Vec<u32>,
    triangles: Vec<[u32; 3]>,
    /// Surface node that is the mirror image of each surface node.
    partner: Vec<u32>,
    /// The centre plane y = yc of the undeformed tire (axle frame), m.
    pub yc: f64,
}

impl Wetted {
    /// The outer surface of `tm`; `context` names the mesh file for the error when the mesh is
    /// not symmetric about its centre plane.
    pub fn new(tm: &TireModel, context: &str) -> Result<Self, Error> {
        let (ids, triangles) = roadgrip_structure::output::outer_surface_ids(tm);
        let x: Vec<[f64; 3]> = ids.iter().map(|&n| tm.model.nodes[n as usize]).collect();
        let (lo, hi) = x.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, p| {
            (a.0.min(p[1]), a.1.max(p[1]))
        });
        let yc = 0.5 * (lo + hi);
        let key = |p: [f64; 3]| p.map(|c| (c / MIRROR_TOLERANCE).round() as i64);
        let mut at: HashMap<[i64; 3], u32> = HashMap::with_capacity(x.len());
        for (i, p) in x.iter().enumerate() {
            at.insert(key(*p), i as u32);
        }
        let mut partner = Vec::with_capacity(x.len());
        for (i, p) in x.iter().enumerate() {
            let m = [p[0], 2.0 * yc - p[1], p[2]];
            let k = key(m);
            // the rounded key of the image may fall one unit off in any component
            let mut found = None;
            'search: for dx in -1..=1 {
                for dy in -1..=1 {
                    for dz in -1..=1 {
                        if let Some(&j) = at.get(&[k[0] + dx, k[1] + dy, k[2] + dz]) {
                            let q = x[j as usize];
                            let d = (0..3).map(|c| (q[c] - m[c]).powi(2)).sum::<f64>().sqrt();
                            if d <= 2.0 * MIRROR_TOLERANCE {
                                found = Some(j);
                                break 'search;
                            }
                        }
                    }
                }
            }
            let j = found.ok_or_else(|| {
                Error::input(
                    context,
                    format!(
                        "the tire mesh is not symmetric about its centre plane y = {yc:.6} m: \
                         outer node {} at ({:.6}, {:.6}, {:.6}) m has no mirror image; the water \
                         box holds half the tire and needs a symmetric mesh",
                        ids[i], p[0], p[1], p[2]
                    ),
                )
            })?;
            partner.push(j);
        }
        Ok(Wetted {
            ids,
            triangles,
            partner,
            yc,
        })
    }

    /// Number of surface nodes of the mesh (the caps' centres follow them).
    pub fn len(&self) -> usize {
        self.ids.len()
    }

    pub fn is_empty(&self) -> bool {
        self.ids.is_empty()
    }

    /// The deformed outer surface (axle frame) at displacements `u`, m.
    pub fn deformed(&self, tm: &TireModel, u: &[f64]) -> TriSurface {
        TriSurface {
            nodes: self
                .ids
                .iter()
                .map(|&n| {
                    let p = tm.model.nodes[n as usize];
                    let i = 3 * n as usize;
                    [p[0] + u[i], p[1] + u[i + 1], p[2] + u[i + 2]]
                })
                .collect(),
            velocities: vec![],
            triangles: self.triangles.clone(),
        }
    }

    /// The closed surface in the water frame at displacements `u` over the road plane at
    /// `road_z` (axle frame), and the number of capped loops.
    pub fn placed(
        &self,
        tm: &TireModel,
        u: &[f64],
        road_z: f64,
        context: &str,
    ) -> Result<(TriSurface, usize), Error> {
        let capped = place(&self.deformed(tm, u), road_z, self.yc).map_err(|e| {
            Error::input(
                context,
                format!(
                    "the deformed outer surface cannot be closed: {}: {}",
                    e.field, e.problem
                ),
            )
        })?;
        Ok((capped.surface, capped.loops))
    }

    /// The whole tire's nodal forces, one per dof of a model with `n_dofs` unknowns, from the
    /// half box's forces on the placed surface (3 per surface node, caps included), N.
    pub fn to_dofs(&self, load: &[f64], n_dofs: usize) -> Vec<f64> {
        let mut f = vec![0.0; n_dofs];
        for (i, &n) in self.ids.iter().enumerate() {
            let p = self.partner[i] as usize;
            let d = 3 * n as usize;
            f[d] += load[3 * i] + load[3 * p];
            f[d + 1] += load[3 * i + 1] - load[3 * p + 1];
            f[d + 2] += load[3 * i + 2] + load[3 * p + 2];
        }
        f
    }

    /// The whole tire's resultant of the half box's forces on the mesh's surface nodes, N.
    pub fn resultant(&self, load: &[f64]) -> [f64; 3] {
        let mut s = [0.0; 3];
        for f in load[..3 * self.len()].chunks_exact(3) {
            for c in 0..3 {
                s[c] += f[c];
            }
        }
        [2.0 * s[0], 0.0, 2.0 * s[2]]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use roadgrip_fem::solid::NeoHooke;
    use roadgrip_mechanics::tire::TireMaterials;
    use roadgrip_mechanics::toy::ToyTire;

    fn toy() -> TireModel {
        let mesh = ToyTire {
            n_theta: 24,
            ..ToyTire::default()
        }
        .mesh();
        let mats = TireMaterials::from_mesh(&mesh, NeoHooke { g: 1e6, k: 5e8 });
        TireModel::build(&mesh, &mats, "toy").unwrap()
    }

    #[test]
    fn test_every_outer_node_of_a_symmetric_tire_has_its_mirror_image() {
        let tm = toy();
        let w = Wetted::new(&tm, "toy").unwrap();
        for (i, &p) in w.partner.iter().enumerate() {
            let a = tm.model.nodes[w.ids[i] as usize];
            let b = tm.model.nodes[w.ids[p as usize] as usize];
            assert!((a[0] - b[0]).abs() < 1e-9 && (a[2] - b[2]).abs() < 1e-9);
            assert!((a[1] + b[1] - 2.0 * w.yc).abs() < 1e-9);
            // the pairing is an involution
            assert_eq!(w.partner[p as usize] as usize, i);
        }
    }

    #[test]
    fn test_mirrored_forces_sum_to_the_resultant_and_balance_sideways() {
        let tm = toy();
        let w = Wetted::new(&tm, "toy").unwrap();
        // a load on the half y > yc only (as the water box gives it), caps' nodes included
        let n = w.len() + 2;
        let load: Vec<f64> = (0..3 * n)
            .map(|d| {
                let i = d / 3;
                let on_half = i < w.len() && tm.model.nodes[w.ids[i] as usize][1] >= w.yc;
                if on_half {
                    ((d * 7919) % 13) as f64 - 6.0
                } else {
                    0.0
                }
            })
            .collect();
        let f = w.to_dofs(&load, tm.model.n_dofs());
        let sum = |c: usize| f.iter().skip(c).step_by(3).sum::<f64>();
        let r = w.resultant(&load);
        assert!((sum(0) - r[0]).abs() < 1e-9 && (sum(2) - r[2]).abs() < 1e-9);
        assert!(sum(1).abs() < 1e-9, "side force {}", sum(1));
        // the whole load is the half's twice in x and z
        let half = |c: usize| load[..3 * w.len()].iter().skip(c).step_by(3).sum::<f64>();
        assert!((r[2] - 2.0 * half(2)).abs() < 1e-9);
    }

    #[test]
    fn test_an_asymmetric_mesh_is_refused_with_the_node() {
        let mut tm = toy();
        let (ids, _) = roadgrip_structure::output::outer_surface_ids(&tm);
        tm.model.nodes[ids[5] as usize][0] += 1e-3;
        let e = Wetted::new(&tm, "tire_mesh.ron").unwrap_err().to_string();
        assert!(
            e.contains("tire_mesh.ron") && e.contains("not symmetric"),
            "{e}"
        );
    }
}
