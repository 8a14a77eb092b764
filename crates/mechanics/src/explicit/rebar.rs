//! The rebar membranes in the explicit solver: the fibre membrane of
//! `roadgrip_fem::solid::membrane` (N = E A / s E_ff, E_ff = (|F a0|^2 - 1) / 2) evaluated for
//! its forces only, with what does not change over a run formed once per Gauss point: the
//! derivative along the cord g_a = dN_a/ds of each node (1/m) and the reference area dA0 (m^2),
//!
//! t = sum_a x_a g_a,  f_a = sum_q N t g_a dA0,  energy = sum_q E A / (2 s) E_ff^2 dA0.
//!
//! The cords carry no mass of their own here (the host rubber's does; the steel's is a few
//! per cent of the tread band's and is left out, as is the rubber volume they displace).

use crate::model::{FibreReference, Membrane};
use rayon::prelude::*;
use roadgrip_fem::shape::{Quad4, Reference};
use roadgrip_fem::solid::tensor::{cross, dot, norm};
use roadgrip_fem::solid::{fibre_direction, surface_basis, FibreLayer};

/// Reference data of one membrane's Gauss point.
#[derive(Debug, Clone, Copy, PartialEq)]
struct CordPoint {
    g: [f64; 4],
    area: f64,
}

/// The membranes of a model with their per-point data and the forces of the last step.
pub struct Rebar {
    pub nodes: Vec<[u32; 4]>,
    /// Axial stiffness per unit width E A / s of each membrane's layer, N/m.
    pub stiffness: Vec<f64>,
    points: Vec<[CordPoint; 4]>,
    /// Force on each node of each membrane at the last step, N.
    pub force: Vec<[[f64; 3]; 4]>,
    /// Energy of each membrane at the last step, J.
    pub energy: Vec<f64>,
}

impl Rebar {
    /// The data of `membranes` on reference nodes `nodes`.
    pub fn new(
        nodes: &[[f64; 3]],
        membranes: &[Membrane],
        layers: &[FibreLayer],
        reference: FibreReference,
    ) -> Self {
        let mut points = Vec::with_capacity(membranes.len());
        for m in membranes {
            let x0 = m.nodes.map(|n| nodes[n as usize]);
            let mut pts = [CordPoint {
                g: [0.0; 4],
                area: 0.0,
            }; 4];
            for (q, (xi, w)) in Quad4::gauss().iter().enumerate() {
                let s = Quad4::eval(xi);
                let (g1, g2, p) = surface_basis(&x0, &s);
                let a0 = fibre_direction(&g1, &g2, &reference.at(&p), m.angle_rad);
                let (m11, m12, m22) = (dot(&g1, &g1), dot(&g1, &g2), dot(&g2, &g2));
                let (r1, r2) = (dot(&a0, &g1), dot(&a0, &g2));
                let det = m11 * m22 - m12 * m12;
                let c1 = (m22 * r1 - m12 * r2) / det;
                let c2 = (m11 * r2 - m12 * r1) / det;
                pts[q] = CordPoint {
                    g: std::array::from_fn(|a| c1 * s.dn[a][0] + c2 * s.dn[a][1]),
                    area: norm(&cross(&g1, &g2)) * w,
                };
            }
            points.push(pts);
        }
        Rebar {
            nodes: membranes.iter().map(|m| m.nodes).collect(),
            stiffness: membranes
                .iter()
                .map(|m| layers[m.layer].stiffness())
                .collect(),
            force: vec![[[0.0; 3]; 4]; membranes.len()],
            energy: vec![0.0; membranes.len()],
            points,
        }
    }

    /// Forces and energies of every membrane at the current positions `x`.
    pub fn update(&mut self, x: &[[f64; 3]]) {
        let (nodes, stiffness, points) = (&self.nodes, &self.stiffness, &self.points);
        self.force
            .par_iter_mut()
            .zip(self.energy.par_iter_mut())
            .enumerate()
            .with_min_len(512)
            .for_each(|(m, (f, energy))| {
                let xe = nodes[m].map(|n| x[n as usize]);
                *f = [[0.0; 3]; 4];
                *energy = 0.0;
                for p in &points[m] {
                    let mut t = [0.0; 3];
                    for a in 0..4 {
                        for i in 0..3 {
                            t[i] += xe[a][i] * p.g[a];
                        }
                    }
                    let e_ff = 0.5 * (dot(&t, &t) - 1.0);
                    let nf = stiffness[m] * e_ff;
                    *energy += 0.5 * stiffness[m] * e_ff * e_ff * p.area;
                    for a in 0..4 {
                        for i in 0..3 {
                            f[a][i] += nf * t[i] * p.g[a] * p.area;
                        }
                    }
                }
            });
    }

    /// Total energy of the cords at the last step, J.
    pub fn total_energy(&self) -> f64 {
        self.energy.iter().sum()
    }
}
