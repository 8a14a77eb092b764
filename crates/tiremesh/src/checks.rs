//! Checks of a finished mesh: positive Jacobian at every Gauss point and corner of every
//! element, the volume of the revolved mesh against the exact chord-faceted revolution of the
//! section, and rebar lying on its host elements.
//!
//! Volume of the chord-faceted revolution. A section cell revolved between the planes theta_k
//! and theta_k+1 = theta_k + dtheta with straight edges is, in coordinates centred on the
//! mid-plane, x = zeta r(xi, eta) sin(dtheta/2), y = z(xi, eta), w = -r(xi, eta) cos(dtheta/2),
//! zeta in [-1, 1]: a trilinear map with det J = sin(dtheta/2) cos(dtheta/2) r det J_2d. Its
//! volume is therefore sin(dtheta) * integral(r dA) over the cell, exactly, and the whole
//! mesh has V = sum_k sin(dtheta_k) * integral(r dA) (-> 2 pi integral(r dA) as dtheta -> 0).

use crate::Error;
use rayon::prelude::*;
use roadgrip_fem::shape::{min_jacobian, Hex8, Quad4, Reference, Tri3, Wedge6};
use roadgrip_state::tire_mesh::{Cell2d, Cell3d, Mesh2d, Mesh3d};
use std::collections::HashSet;

/// Coordinates of a 2D cell in (r, z).
fn quad_x(m: &Mesh2d, q: &[u32; 4]) -> [[f64; 2]; 4] {
    q.map(|n| m.nodes[n as usize])
}

fn tri_x(m: &Mesh2d, t: &[u32; 3]) -> [[f64; 2]; 3] {
    t.map(|n| m.nodes[n as usize])
}

fn inverted_error(what: &str, bad: Vec<u32>) -> Result<(), Error> {
    if bad.is_empty() {
        return Ok(());
    }
    Err(Error::Inverted {
        what: what.into(),
        count: bad.len(),
        first: bad.iter().take(10).map(|i| i + 1).collect(),
    })
}

/// Refuse a 2D mesh with any non-positive det J (at Gauss points and corners) or a node at
/// r <= 0 (axisymmetric elements need r > 0).
pub fn check_jacobians_2d(m: &Mesh2d) -> Result<(), Error> {
    let bad: Vec<u32> = m
        .cells
        .par_iter()
        .enumerate()
        .filter(|(_, c)| {
            let (jmin, rmin) = match c {
                Cell2d::Quad(q) => {
                    let x = quad_x(m, q);
                    (
                        min_jacobian::<Quad4, 4, 2>(&x),
                        x.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min),
                    )
                }
                Cell2d::Tri(t) => {
                    let x = tri_x(m, t);
                    (
                        min_jacobian::<Tri3, 3, 2>(&x),
                        x.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min),
                    )
                }
            };
            !(jmin > 0.0 && rmin > 0.0)
        })
        .map(|(i, _)| i as u32)
        .collect();
    inverted_error("2D section", bad)
}

/// Refuse a 3D mesh with any non-positive det J.
pub fn check_jacobians_3d(m: &Mesh3d) -> Result<(), Error> {
    let bad: Vec<u32> = m
        .cells
        .par_iter()
        .enumerate()
        .filter(|(_, c)| {
            let j = match c {
                Cell3d::Hex(h) => min_jacobian::<Hex8, 8, 3>(&h.map(|n| m.nodes[n as usize])),
                Cell3d::Wedge(w) => min_jacobian::<Wedge6, 6, 3>(&w.map(|n| m.nodes[n as usize])),
            };
            j.is_nan() || j <= 0.0
        })
        .map(|(i, _)| i as u32)
        .collect();
    inverted_error("3D mesh", bad)
}

/// integral(r dA) of each 2D cell, m^3 (Gauss rules exact for the bilinear integrand).
pub fn cell_moments(m: &Mesh2d) -> Vec<f64> {
    fn integrate<E: Reference<N, 2>, const N: usize>(x: &[[f64; 2]; N]) -> f64 {
        E::gauss()
            .iter()
            .map(|(p, w)| {
                let s = E::eval(p);
                let j = roadgrip_fem::shape::jacobian(&s.dn, x);
                let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
                let r: f64 = (0..N).map(|a| s.n[a] * x[a][0]).sum();
                w * r * det
            })
            .sum()
    }
    m.cells
        .iter()
        .map(|c| match c {
            Cell2d::Quad(q) => integrate::<Quad4, 4>(&quad_x(m, q)),
            Cell2d::Tri(t) => integrate::<Tri3, 3>(&tri_x(m, t)),
        })
        .collect()
}

/// Section area of each 2D cell, m^2.
pub fn cell_areas(m: &Mesh2d) -> Vec<f64> {
    m.cells
        .iter()
        .map(|c| {
            let pts: Vec<[f64; 2]> = match c {
                Cell2d::Quad(q) => q.iter().map(|&n| m.nodes[n as usize]).collect(),
                Cell2d::Tri(t) => t.iter().map(|&n| m.nodes[n as usize]).collect(),
            };
            let k = pts.len();
            0.5 * (0..k)
                .map(|a| {
                    let (p, q) = (pts[a], pts[(a + 1) % k]);
                    p[0] * q[1] - q[0] * p[1]
                })
                .sum::<f64>()
        })
        .collect()
}

/// Volume of the 3D mesh by Gauss quadrature of det J (2x2x2 for hex8 and 3x2 for wedge6,
/// exact for the polynomial det J of these maps), m^3.
pub fn volume_3d(m: &Mesh3d) -> f64 {
    fn integrate<E: Reference<N, 3>, const N: usize>(x: &[[f64; 3]; N]) -> f64 {
        E::gauss()
            .iter()
            .map(|(p, w)| {
                let s = E::eval(p);
                let j = roadgrip_fem::shape::jacobian(&s.dn, x);
                w * roadgrip_fem::shape::det_inv(&j).0
            })
            .sum()
    }
    // Per-cell volumes in parallel, summed in cell order so the result is the same on every
    // run (a parallel reduction would add in a schedule-dependent order).
    let v: Vec<f64> = m
        .cells
        .par_iter()
        .map(|c| match c {
            Cell3d::Hex(h) => integrate::<Hex8, 8>(&h.map(|n| m.nodes[n as usize])),
            Cell3d::Wedge(w) => integrate::<Wedge6, 6>(&w.map(|n| m.nodes[n as usize])),
        })
        .collect();
    v.iter().sum()
}

/// The exact chord-faceted volume of the full revolution: sum_k sin(dtheta_k) integral(r dA).
pub fn faceted_volume(section: &Mesh2d, angles: &[f64]) -> f64 {
    let moment: f64 = cell_moments(section).iter().sum();
    segment_widths(angles).iter().map(|d| d.sin()).sum::<f64>() * moment
}

/// dtheta_k of the segments between successive planes (the last one closes the circle).
pub fn segment_widths(angles: &[f64]) -> Vec<f64> {
    let k = angles.len();
    (0..k)
        .map(|i| {
            if i + 1 < k {
                angles[i + 1] - angles[i]
            } else {
                std::f64::consts::TAU - angles[i] + angles[0]
            }
        })
        .collect()
}

/// Every 2D rebar segment must be an edge of a cell, every 3D membrane a face of a cell
/// (the rebar is embedded on nodes shared with its hosts).
pub fn check_rebar_hosts(m2: &Mesh2d, m3: Option<&Mesh3d>) -> Result<(), Error> {
    let mut edges = HashSet::new();
    for c in 0..m2.cells.len() as u32 {
        let nf = if matches!(m2.cells[c as usize], Cell2d::Quad(_)) {
            4
        } else {
            3
        };
        for f in 1..=nf {
            let [a, b] = m2.edge_nodes(c, f);
            edges.insert((a.min(b), a.max(b)));
        }
    }
    for (layer, segs) in &m2.rebar_lines {
        if let Some(s) = segs
            .iter()
            .find(|s| !edges.contains(&(s[0].min(s[1]), s[0].max(s[1]))))
        {
            return Err(Error::Check {
                what: format!("rebar layer {layer}"),
                message: format!(
                    "segment {s:?} is not an edge of any host element (rebar outside the rubber)"
                ),
            });
        }
    }
    if let Some(m) = m3 {
        let mut faces = HashSet::new();
        for c in &m.cells {
            let quads: Vec<[u32; 4]> = match c {
                Cell3d::Hex(h) => Hex8::FACES.iter().map(|f| f.map(|k| h[k])).collect(),
                Cell3d::Wedge(w) => Wedge6::QUAD_FACES.iter().map(|f| f.map(|k| w[k])).collect(),
            };
            for mut q in quads {
                q.sort_unstable();
                faces.insert(q);
            }
        }
        for (layer, quads) in &m.rebar_membranes {
            if let Some(q) = quads.iter().find(|q| {
                let mut s = **q;
                s.sort_unstable();
                !faces.contains(&s)
            }) {
                return Err(Error::Check {
                    what: format!("rebar layer {layer}"),
                    message: format!("membrane {q:?} is not a face of any host element"),
                });
            }
        }
    }
    Ok(())
}
