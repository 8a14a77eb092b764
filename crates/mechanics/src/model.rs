//! The discrete structural model: reference nodes, rubber elements, rebar membranes,
//! pressure faces, prescribed displacements and the rigid road with its contact nodes.
//!
//! Unknowns are the nodal displacements, 3 per node (`3 node + component`), followed by the
//! road's reference node (3 dofs, only the vertical one free) when the model has a road.

use crate::contact::{Friction, PenaltyLaw};
use crate::road::Road;
use roadgrip_fem::shape::{Hex8, Wedge6};
use roadgrip_fem::solid::{FibreLayer, NeoHooke, Volumetric};

/// A rubber element: its nodes (Abaqus order) and material index.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Solid {
    Hex([u32; 8]),
    Wedge([u32; 6]),
}

impl Solid {
    pub fn nodes(&self) -> &[u32] {
        match self {
            Solid::Hex(n) => n,
            Solid::Wedge(n) => n,
        }
    }
}

/// Where the cord angle of a membrane is measured from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FibreReference {
    /// A fixed direction (blocks, test pieces).
    Fixed([f64; 3]),
    /// The circumferential direction about the axle (the y axis): e_theta = (-z, 0, x) / r.
    Circumferential,
}

impl FibreReference {
    pub fn at(&self, p: &[f64; 3]) -> [f64; 3] {
        match self {
            FibreReference::Fixed(d) => *d,
            FibreReference::Circumferential => {
                let r = (p[0] * p[0] + p[2] * p[2]).sqrt();
                [-p[2] / r, 0.0, p[0] / r]
            }
        }
    }
}

/// A rebar membrane: 4 nodes shared with the host elements, its layer, cord angle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Membrane {
    pub nodes: [u32; 4],
    pub layer: usize,
    /// Cord angle to the reference direction, rad.
    pub angle_rad: f64,
}

/// A face loaded by the follower pressure, nodes ordered with the outward normal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Face {
    Quad([u32; 4]),
    Tri([u32; 3]),
}

impl Face {
    pub fn nodes(&self) -> &[u32] {
        match self {
            Face::Quad(n) => n,
            Face::Tri(n) => n,
        }
    }
}

/// Penalty contact of nodes against the road ([`Road`], the road below), with Coulomb
/// friction where [`Contact::friction`] is given ([`crate::contact`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Contact {
    /// Nodes that may touch the road.
    pub nodes: Vec<u32>,
    /// Tributary (reference) area of each contact node, m^2.
    pub areas: Vec<f64>,
    /// Penalty stiffness per unit area, Pa/m: contact pressure = penalty x penetration.
    pub penalty_pa_m: f64,
    /// Half-width delta of the band around first touch where the penalty law is smoothed, m
    /// (0: the plain law); see [`PenaltyLaw::pressure`].
    pub smoothing_m: f64,
    /// The road surface (its vertical position the road node's dof).
    pub road: Road,
    /// Coulomb friction with elastic stick; `None`: frictionless (the static footprint).
    pub friction: Option<Friction>,
}

impl Contact {
    /// The normal penalty law.
    #[inline]
    pub fn law(&self) -> PenaltyLaw {
        PenaltyLaw {
            penalty_pa_m: self.penalty_pa_m,
            smoothing_m: self.smoothing_m,
        }
    }

    /// Contact pressure (Pa) and its slope (Pa/m) at penetration g (m), [`PenaltyLaw::pressure`].
    #[inline]
    pub fn pressure(&self, g: f64) -> (f64, f64) {
        self.law().pressure(g)
    }
}

/// The whole model.
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    /// Reference coordinates, m.
    pub nodes: Vec<[f64; 3]>,
    pub solids: Vec<Solid>,
    pub solid_material: Vec<u16>,
    pub materials: Vec<NeoHooke>,
    pub membranes: Vec<Membrane>,
    pub layers: Vec<FibreLayer>,
    pub fibre_reference: FibreReference,
    pub pressure_faces: Vec<Face>,
    /// Prescribed dofs and their value at full load (the load factor scales them), m.
    pub fixed: Vec<(usize, f64)>,
    pub contact: Option<Contact>,
    /// Where the solids' volumetric energy is evaluated (mean dilatation unless a cross-check
    /// against a fully integrated element asks otherwise).
    pub volumetric: Volumetric,
}

impl Model {
    /// A model of rubber elements only, one material.
    pub fn new(nodes: Vec<[f64; 3]>, solids: Vec<Solid>, material: NeoHooke) -> Self {
        let n = solids.len();
        Model {
            nodes,
            solids,
            solid_material: vec![0; n],
            materials: vec![material],
            membranes: vec![],
            layers: vec![],
            fibre_reference: FibreReference::Fixed([1.0, 0.0, 0.0]),
            pressure_faces: vec![],
            fixed: vec![],
            contact: None,
            volumetric: Volumetric::MeanDilatation,
        }
    }

    /// Index of the road's reference node (after the mesh nodes), if the model has a road.
    pub fn road_node(&self) -> Option<usize> {
        self.contact.as_ref().map(|_| self.nodes.len())
    }

    /// Number of unknowns.
    pub fn n_dofs(&self) -> usize {
        3 * (self.nodes.len() + usize::from(self.contact.is_some()))
    }

    /// Fix components `comps` of every node that satisfies `pred`, to zero.
    pub fn fix_where(&mut self, comps: &[usize], pred: impl Fn(&[f64; 3]) -> bool) {
        for (i, p) in self.nodes.iter().enumerate() {
            if pred(p) {
                for &c in comps {
                    self.fixed.push((3 * i + c, 0.0));
                }
            }
        }
    }

    /// Prescribe the displacement `value(x)` of component `comp` on nodes where `pred` holds.
    pub fn prescribe_where(
        &mut self,
        comp: usize,
        pred: impl Fn(&[f64; 3]) -> bool,
        value: impl Fn(&[f64; 3]) -> f64,
    ) {
        for (i, p) in self.nodes.iter().enumerate() {
            if pred(p) {
                self.fixed.push((3 * i + comp, value(p)));
            }
        }
    }

    /// Node ids where `pred` holds.
    pub fn nodes_where(&self, pred: impl Fn(&[f64; 3]) -> bool) -> Vec<u32> {
        (0..self.nodes.len() as u32)
            .filter(|&i| pred(&self.nodes[i as usize]))
            .collect()
    }

    /// Remove duplicate prescriptions of a dof (the last one wins).
    pub fn dedup_fixed(&mut self) {
        let mut seen = std::collections::HashMap::new();
        for (k, &(d, _)) in self.fixed.iter().enumerate() {
            seen.insert(d, k);
        }
        let mut keep: Vec<usize> = seen.into_values().collect();
        keep.sort_unstable();
        self.fixed = keep.into_iter().map(|k| self.fixed[k]).collect();
        self.fixed.sort_unstable_by_key(|f| f.0);
    }
}

/// Tributary areas of the nodes of a set of quad/tri faces in the reference configuration
/// (integral of N_a over the faces), m^2, for the given node list.
pub fn tributary_areas(nodes: &[[f64; 3]], faces: &[Face], of: &[u32]) -> Vec<f64> {
    use roadgrip_fem::shape::{Quad4, Reference, Tri3};
    use roadgrip_fem::solid::tensor::{cross, norm};
    let mut area = std::collections::HashMap::<u32, f64>::new();
    let mut add = |ids: &[u32], n: &[f64], dn: &[[f64; 2]], w: f64| {
        let mut t1 = [0.0; 3];
        let mut t2 = [0.0; 3];
        for (a, &id) in ids.iter().enumerate() {
            for i in 0..3 {
                t1[i] += nodes[id as usize][i] * dn[a][0];
                t2[i] += nodes[id as usize][i] * dn[a][1];
            }
        }
        let da = norm(&cross(&t1, &t2)) * w;
        for (a, &id) in ids.iter().enumerate() {
            *area.entry(id).or_insert(0.0) += n[a] * da;
        }
    };
    for f in faces {
        match f {
            Face::Quad(q) => {
                for (xi, w) in Quad4::gauss() {
                    let s = Quad4::eval(xi);
                    add(q, &s.n, &s.dn, *w);
                }
            }
            Face::Tri(t) => {
                for (xi, w) in Tri3::gauss() {
                    let s = Tri3::eval(xi);
                    add(t, &s.n, &s.dn, *w);
                }
            }
        }
    }
    of.iter()
        .map(|id| area.get(id).copied().unwrap_or(0.0))
        .collect()
}

impl Solid {
    /// Face `s` (1-based, Abaqus S1..S6) with outward ordering ([`Hex8::FACES`],
    /// [`Wedge6::TRI_FACES`], [`Wedge6::QUAD_FACES`]).
    pub fn face(&self, s: u8) -> Option<Face> {
        let s = s as usize;
        match self {
            Solid::Hex(n) if (1..=6).contains(&s) => {
                Some(Face::Quad(Hex8::FACES[s - 1].map(|i| n[i])))
            }
            Solid::Wedge(n) if (1..=2).contains(&s) => {
                Some(Face::Tri(Wedge6::TRI_FACES[s - 1].map(|i| n[i])))
            }
            Solid::Wedge(n) if (3..=5).contains(&s) => {
                Some(Face::Quad(Wedge6::QUAD_FACES[s - 3].map(|i| n[i])))
            }
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use roadgrip_fem::shape::{Hex8, Reference, Wedge6};
    use roadgrip_fem::solid::tensor::{cross, dot};

    fn outward(nodes: &[[f64; 3]], solid: Solid, n_faces: u8) {
        let ids = solid.nodes();
        let c: [f64; 3] = std::array::from_fn(|k| {
            ids.iter().map(|&i| nodes[i as usize][k]).sum::<f64>() / ids.len() as f64
        });
        for s in 1..=n_faces {
            let f = solid.face(s).unwrap();
            let fid = f.nodes();
            let p: Vec<[f64; 3]> = fid.iter().map(|&i| nodes[i as usize]).collect();
            let fc: [f64; 3] =
                std::array::from_fn(|k| p.iter().map(|q| q[k]).sum::<f64>() / p.len() as f64);
            let e1: [f64; 3] = std::array::from_fn(|k| p[1][k] - p[0][k]);
            let e2: [f64; 3] = std::array::from_fn(|k| p[p.len() - 1][k] - p[0][k]);
            let n = cross(&e1, &e2);
            let d: [f64; 3] = std::array::from_fn(|k| fc[k] - c[k]);
            assert!(dot(&n, &d) > 0.0, "face S{s} points inward");
        }
    }

    #[test]
    fn test_face_orderings_point_out_of_the_element() {
        let h: Vec<[f64; 3]> = Hex8::nodes().to_vec();
        outward(&h, Solid::Hex([0, 1, 2, 3, 4, 5, 6, 7]), 6);
        let w: Vec<[f64; 3]> = Wedge6::nodes().to_vec();
        outward(&w, Solid::Wedge([0, 1, 2, 3, 4, 5]), 5);
    }
}
