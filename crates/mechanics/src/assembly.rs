//! Residual R(u) = f_int(u) - f_ext(u) and tangent dR/du of a [`Model`], assembled in parallel
//! (rayon over chunks of elements, deterministic serial scatter) on a sparsity pattern built
//! once from every element, membrane, pressure face and contact pair.

use crate::contact::{frictional_point, PointResponse};
use crate::model::{Contact, Face, Model, Solid};
use crate::newton::TangentKind;
use rayon::prelude::*;
use roadgrip_fem::shape::{Hex8, Quad4, Tri3, Wedge6};
use roadgrip_fem::solid::{
    fibre_direction, fibre_membrane, pressure_face, solid_element, ElementStress,
};
use roadgrip_fem::sparse::{CscMatrix, ElementPositions, SparsityPattern};
use std::sync::Arc;

/// The loads at one instant of a step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadAt {
    /// Inflation pressure on the cavity faces, Pa.
    pub pressure: f64,
    /// Upward force on the road's reference node (load control), N.
    pub road_force: f64,
}

#[derive(Debug, Clone, Copy)]
enum Item {
    Solid(usize),
    Membrane(usize),
    Pressure(usize),
    Contact(usize),
}

/// The assembled system's fixed structure: items, their connectivity, pattern and positions.
pub struct System<'m> {
    pub model: &'m Model,
    items: Vec<Item>,
    item_ptr: Vec<usize>,
    item_nodes: Vec<u32>,
    pub pattern: Arc<SparsityPattern>,
    positions: ElementPositions,
    /// The frictional history, where the model's contact has friction.
    pub friction: Option<FrictionHistory>,
}

/// The history of frictional contact at the last accepted state, per contact node.
#[derive(Debug, Clone, PartialEq)]
pub struct FrictionHistory {
    /// Node positions, m.
    pub position_m: Vec<[f64; 3]>,
    /// The road's displacement, m.
    pub road_m: [f64; 3],
    /// Tangential traction the tire puts on the road, Pa ([`crate::contact`]).
    pub traction_pa: Vec<[f64; 3]>,
    /// Energy dissipated by friction since the start, J.
    pub dissipated_j: f64,
}

const CHUNK: usize = 4096;

/// One element's slot in a chunk: its index, residual and tangent buffers.
type Job<'a> = (usize, &'a mut [f64], Option<&'a mut [f64]>);

impl<'m> System<'m> {
    pub fn new(model: &'m Model) -> Self {
        let mut items = Vec::new();
        let mut item_ptr = vec![0];
        let mut item_nodes = Vec::new();
        let mut push = |it: Item, nodes: &[u32]| {
            items.push(it);
            item_nodes.extend_from_slice(nodes);
            item_ptr.push(item_nodes.len());
        };
        for (i, s) in model.solids.iter().enumerate() {
            push(Item::Solid(i), s.nodes());
        }
        for (i, m) in model.membranes.iter().enumerate() {
            push(Item::Membrane(i), &m.nodes);
        }
        for (i, f) in model.pressure_faces.iter().enumerate() {
            push(Item::Pressure(i), f.nodes());
        }
        if let (Some(c), Some(road)) = (&model.contact, model.road_node()) {
            for (i, &n) in c.nodes.iter().enumerate() {
                push(Item::Contact(i), &[road as u32, n]);
            }
        }
        let n_nodes = model.n_dofs() / 3;
        let slices = || (0..items.len()).map(|e| &item_nodes[item_ptr[e]..item_ptr[e + 1]]);
        let pattern = Arc::new(SparsityPattern::from_elements(n_nodes, 3, slices()));
        // every node couples to itself (a road node without contact nodes, free nodes)
        let positions = ElementPositions::new(&pattern, 3, slices());
        let friction = model
            .contact
            .as_ref()
            .filter(|c| c.friction.is_some())
            .map(|c| FrictionHistory {
                position_m: c.nodes.iter().map(|&n| model.nodes[n as usize]).collect(),
                road_m: [0.0; 3],
                traction_pa: vec![[0.0; 3]; c.nodes.len()],
                dissipated_j: 0.0,
            });
        System {
            model,
            items,
            item_ptr,
            item_nodes,
            pattern,
            positions,
            friction,
        }
    }

    /// Current coordinates of node `n` (the road node's "position" is its displacement).
    #[inline]
    fn x(&self, u: &[f64], n: u32) -> ([f64; 3], [f64; 3]) {
        let n = n as usize;
        let x0 = self.model.nodes.get(n).copied().unwrap_or([0.0; 3]);
        (
            x0,
            [x0[0] + u[3 * n], x0[1] + u[3 * n + 1], x0[2] + u[3 * n + 2]],
        )
    }

    /// Reference coordinates and displacements of the nodes `ids`.
    fn gather_u<const N: usize>(&self, u: &[f64], ids: &[u32]) -> ([[f64; 3]; N], [[f64; 3]; N]) {
        let x0 = std::array::from_fn(|a| self.model.nodes[ids[a] as usize]);
        let d = std::array::from_fn(|a| {
            let n = ids[a] as usize;
            [u[3 * n], u[3 * n + 1], u[3 * n + 2]]
        });
        (x0, d)
    }

    fn gather<const N: usize>(&self, u: &[f64], ids: &[u32]) -> ([[f64; 3]; N], [[f64; 3]; N]) {
        let mut x0 = [[0.0; 3]; N];
        let mut x = [[0.0; 3]; N];
        for a in 0..N {
            (x0[a], x[a]) = self.x(u, ids[a]);
        }
        (x0, x)
    }

    /// Local residual (and tangent) of one item; `Err(solid id)` for an inverted element.
    fn local(
        &self,
        e: usize,
        u: &[f64],
        load: &LoadAt,
        tangent: TangentKind,
        r: &mut [f64],
        k: Option<&mut [f64]>,
    ) -> Result<(), usize> {
        let ids = &self.item_nodes[self.item_ptr[e]..self.item_ptr[e + 1]];
        let m = self.model;
        match self.items[e] {
            Item::Solid(s) => {
                let mat = &m.materials[m.solid_material[s] as usize];
                let res = match m.solids[s] {
                    Solid::Hex(_) => {
                        let (x0, d) = self.gather_u::<8>(u, ids);
                        solid_element::<Hex8, 8>(mat, m.volumetric, &x0, &d, r, k)
                    }
                    Solid::Wedge(_) => {
                        let (x0, d) = self.gather_u::<6>(u, ids);
                        solid_element::<Wedge6, 6>(mat, m.volumetric, &x0, &d, r, k)
                    }
                };
                res.map(|_| ()).map_err(|_| s)
            }
            Item::Membrane(i) => {
                let mb = &m.membranes[i];
                let (x0, x) = self.gather::<4>(u, ids);
                let refd = m.fibre_reference;
                let dir = |p: &[f64; 3], g1: &[f64; 3], g2: &[f64; 3]| {
                    fibre_direction(g1, g2, &refd.at(p), mb.angle_rad)
                };
                fibre_membrane(
                    &m.layers[mb.layer],
                    &x0,
                    &x,
                    dir,
                    r,
                    k,
                    tangent == TangentKind::Stabilised,
                );
                Ok(())
            }
            Item::Pressure(i) => {
                let mut k = k;
                let n = match m.pressure_faces[i] {
                    Face::Quad(_) => {
                        let (_, x) = self.gather::<4>(u, ids);
                        pressure_face::<Quad4, 4>(load.pressure, &x, r, k.as_deref_mut());
                        12
                    }
                    Face::Tri(_) => {
                        let (_, x) = self.gather::<3>(u, ids);
                        pressure_face::<Tri3, 3>(load.pressure, &x, r, k.as_deref_mut());
                        9
                    }
                };
                match (tangent, k) {
                    // the symmetric part of the load stiffness (the whole of it on a cavity
                    // closed by fixed rim nodes)
                    (TangentKind::Symmetric, Some(k)) => {
                        for a in 0..n {
                            for b in a + 1..n {
                                let s = 0.5 * (k[a * n + b] + k[b * n + a]);
                                k[a * n + b] = s;
                                k[b * n + a] = s;
                            }
                        }
                    }
                    // the stabilised tangent leaves the load stiffness out: on a tire whose
                    // cords do not yet carry the pressure it makes the tangent indefinite
                    (TangentKind::Stabilised, Some(k)) => k.iter_mut().for_each(|v| *v = 0.0),
                    _ => {}
                }
                Ok(())
            }
            Item::Contact(i) => {
                let c = m.contact.as_ref().expect("contact items need a road");
                let road = ids[0] as usize;
                let (_, xa) = self.x(u, ids[1]);
                let w = [u[3 * road], u[3 * road + 1], u[3 * road + 2]];
                let resp = self.contact_point(c, i, &xa, &w);
                let (a, n) = (c.areas[i], c.road.gap_and_normal(&xa, &w).normal);
                // the road's force on the node F = A (p n - t); the node's residual is -F, the
                // road's +F
                for d in 0..3 {
                    let f = a * (resp.pressure_pa * n[d] - resp.traction_pa[d]);
                    r[d] = f;
                    r[3 + d] = -f;
                }
                if let Some(k) = k {
                    // D = dF/dx (A folded in); F depends on x - w, so dF/dw = -D
                    let mut dd = [[0.0; 3]; 3];
                    for (d, row) in dd.iter_mut().enumerate() {
                        for (j, v) in row.iter_mut().enumerate() {
                            *v = a * (n[d] * resp.dp_dx[j] - resp.dt_dx[d][j]);
                        }
                    }
                    if resp.sliding && tangent != TangentKind::Consistent {
                        for d in 0..3 {
                            for j in d + 1..3 {
                                let s = 0.5 * (dd[d][j] + dd[j][d]);
                                dd[d][j] = s;
                                dd[j][d] = s;
                            }
                        }
                    }
                    for d in 0..3 {
                        for j in 0..3 {
                            let v = dd[d][j];
                            k[d * 6 + j] = -v;
                            k[d * 6 + 3 + j] = v;
                            k[(3 + d) * 6 + j] = v;
                            k[(3 + d) * 6 + 3 + j] = -v;
                        }
                    }
                }
                Ok(())
            }
        }
    }

    /// The frictional contact point `i` of `c` at node position `xa` and road displacement
    /// `w` (m), against the history of the last accepted state ([`crate::contact`]).
    #[inline]
    fn contact_point(&self, c: &Contact, i: usize, xa: &[f64; 3], w: &[f64; 3]) -> PointResponse {
        let q = c.road.gap_and_normal(xa, w);
        match (&c.friction, &self.friction) {
            (Some(f), Some(h)) => {
                let (x0, w0) = (h.position_m[i], h.road_m);
                let dx = std::array::from_fn(|d| (xa[d] - x0[d]) - (w[d] - w0[d]));
                frictional_point(&q, &dx, &h.traction_pa[i], &c.law(), Some(f))
            }
            _ => frictional_point(&q, &[0.0; 3], &[0.0; 3], &c.law(), None),
        }
    }

    /// Accept `u` as the end of a step: the frictional history moves to it. Returns the
    /// energy friction dissipated over the step, J (0 without friction).
    pub fn commit(&mut self, u: &[f64]) -> f64 {
        let (Some(c), Some(road)) = (&self.model.contact, self.model.road_node()) else {
            return 0.0;
        };
        if self.friction.is_none() {
            return 0.0;
        }
        let w = [u[3 * road], u[3 * road + 1], u[3 * road + 2]];
        let (mut traction, mut position) = (Vec::new(), Vec::new());
        let mut dissipated = 0.0;
        for (i, &n) in c.nodes.iter().enumerate() {
            let (_, xa) = self.x(u, n);
            let resp = self.contact_point(c, i, &xa, &w);
            dissipated += c.areas[i] * resp.dissipation_j_m2;
            traction.push(resp.traction_pa);
            position.push(xa);
        }
        let h = self.friction.as_mut().expect("checked above");
        h.traction_pa = traction;
        h.position_m = position;
        h.road_m = w;
        h.dissipated_j += dissipated;
        dissipated
    }

    /// Assemble R (length `n_dofs`) and, if given, the tangent. Returns the force scale
    /// sqrt(sum of squared element force entries) (N), the reference of the convergence test,
    /// or the ids of inverted solid elements as the error.
    pub fn assemble(
        &self,
        u: &[f64],
        load: &LoadAt,
        tangent: TangentKind,
        r: &mut [f64],
        mut k: Option<&mut CscMatrix>,
    ) -> Result<f64, Vec<usize>> {
        r.iter_mut().for_each(|v| *v = 0.0);
        if let Some(k) = k.as_deref_mut() {
            k.fill_zero();
        }
        let want_k = k.is_some();
        let mut inverted = Vec::new();
        let mut scale2 = 0.0;
        let n_items = self.items.len();
        let mut rbuf = Vec::new();
        let mut kbuf = Vec::new();
        for start in (0..n_items).step_by(CHUNK) {
            let end = (start + CHUNK).min(n_items);
            let r_len = 3 * (self.item_ptr[end] - self.item_ptr[start]);
            rbuf.clear();
            rbuf.resize(r_len, 0.0);
            let k_len = if want_k {
                self.positions.offsets[end] - self.positions.offsets[start]
            } else {
                0
            };
            kbuf.clear();
            kbuf.resize(k_len, 0.0);
            let mut jobs: Vec<Job> = Vec::with_capacity(end - start);
            let mut rrest = rbuf.as_mut_slice();
            let mut krest = kbuf.as_mut_slice();
            for e in start..end {
                let (rh, rt) = rrest.split_at_mut(3 * (self.item_ptr[e + 1] - self.item_ptr[e]));
                rrest = rt;
                let kh = if want_k {
                    let (kh, kt) = krest
                        .split_at_mut(self.positions.offsets[e + 1] - self.positions.offsets[e]);
                    krest = kt;
                    Some(kh)
                } else {
                    None
                };
                jobs.push((e, rh, kh));
            }
            let bad: Vec<usize> = jobs
                .into_par_iter()
                .filter_map(|(e, rl, kl)| self.local(e, u, load, tangent, rl, kl).err())
                .collect();
            inverted.extend(bad);
            scale2 += rbuf.iter().map(|v| v * v).sum::<f64>();
            let mut off = 0;
            for e in start..end {
                for &n in &self.item_nodes[self.item_ptr[e]..self.item_ptr[e + 1]] {
                    for i in 0..3 {
                        r[3 * n as usize + i] += rbuf[off];
                        off += 1;
                    }
                }
            }
            if let Some(k) = k.as_deref_mut() {
                let pos = &self.positions.positions
                    [self.positions.offsets[start]..self.positions.offsets[end]];
                for (&p, &v) in pos.iter().zip(&kbuf) {
                    k.values[p] += v;
                }
            }
        }
        if let Some(road) = self.model.road_node() {
            r[3 * road + 2] -= load.road_force;
        }
        if inverted.is_empty() {
            Ok(scale2.sqrt() + load.road_force.abs())
        } else {
            inverted.sort_unstable();
            Err(inverted)
        }
    }

    /// Element stresses of every solid at displacement `u` (inverted elements give `None`).
    pub fn stresses(&self, u: &[f64]) -> Vec<Option<ElementStress>> {
        let m = self.model;
        (0..m.solids.len())
            .into_par_iter()
            .map(|s| {
                let mat = &m.materials[m.solid_material[s] as usize];
                match m.solids[s] {
                    Solid::Hex(ids) => {
                        let (x0, d) = self.gather_u::<8>(u, &ids);
                        solid_element::<Hex8, 8>(mat, m.volumetric, &x0, &d, &mut [0.0; 24], None)
                            .ok()
                    }
                    Solid::Wedge(ids) => {
                        let (x0, d) = self.gather_u::<6>(u, &ids);
                        solid_element::<Wedge6, 6>(mat, m.volumetric, &x0, &d, &mut [0.0; 18], None)
                            .ok()
                    }
                }
            })
            .collect()
    }

    /// Contact pressure (Pa) and force (N) at each contact node at displacement `u`.
    pub fn contact_state(&self, u: &[f64]) -> Vec<(f64, f64)> {
        self.contact_points(u)
            .iter()
            .zip(
                self.model
                    .contact
                    .as_ref()
                    .map_or(&[][..], |c| &c.areas[..]),
            )
            .map(|(r, &a)| (r.pressure_pa, r.pressure_pa * a))
            .collect()
    }

    /// The contact response (pressure, tangential traction, stick or slip) at each contact
    /// node at displacement `u`, against the history of the last accepted state.
    pub fn contact_points(&self, u: &[f64]) -> Vec<PointResponse> {
        let (Some(c), Some(road)) = (&self.model.contact, self.model.road_node()) else {
            return vec![];
        };
        let w = [u[3 * road], u[3 * road + 1], u[3 * road + 2]];
        c.nodes
            .iter()
            .enumerate()
            .map(|(i, &n)| {
                let (_, x) = self.x(u, n);
                self.contact_point(c, i, &x, &w)
            })
            .collect()
    }
}
