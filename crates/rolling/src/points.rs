//! The Gauss points of the rings as streamlines, and the deformation gradient at a point.
//!
//! A hex8 (wedge6) revolved between planes theta_k (nodes 1-4, or 1-3) and theta_k+1 has its
//! Gauss points in two layers, xi_3 = -1/sqrt(3) near theta_k and +1/sqrt(3) near theta_k+1,
//! point q of the lower layer below point q + n_gp/2 of the upper one. Material flows towards
//! decreasing theta, so along a ring of elements (in flow order) the points at in-plane
//! position q form a closed streamline: upper, lower, then the next element's upper, lower...
//! Points are numbered streamline by streamline, so each streamline's data is contiguous.

use crate::streamline::{flow_angle, section_angle, Streamlines};
use roadgrip_fem::shape::{gradients, Hex8, Reference, Wedge6};
use roadgrip_fem::solid::tensor::M3;

/// Gauss points of a hex8 and of a wedge6.
pub const HEX_POINTS: usize = 8;
pub const WEDGE_POINTS: usize = 6;

/// The point streamlines of a revolved mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct PointStreams {
    /// Streamline s holds the points `stream_ptr[s]..stream_ptr[s + 1]`, in flow order.
    pub stream_ptr: Vec<usize>,
    /// Per point: its element and Gauss point index.
    pub element: Vec<u32>,
    pub gauss: Vec<u8>,
    /// Per point: angle from its upstream point, rad (> 0).
    pub dphi: Vec<f64>,
    /// Per element: the point id of each of its Gauss points (`n_gp` entries from
    /// `element_ptr[e]`).
    pub element_ptr: Vec<usize>,
    pub element_points: Vec<u32>,
}

/// Reference position of Gauss point `q` of an element with nodes `x0` (m).
fn gauss_position(x0: &[[f64; 3]]) -> Vec<[f64; 3]> {
    let pos = |n: &[f64], nn: usize| -> [f64; 3] {
        std::array::from_fn(|i| (0..nn).map(|a| n[a] * x0[a][i]).sum())
    };
    match x0.len() {
        8 => Hex8::gauss()
            .iter()
            .map(|(xi, _)| pos(&Hex8::eval(xi).n, 8))
            .collect(),
        6 => Wedge6::gauss()
            .iter()
            .map(|(xi, _)| pos(&Wedge6::eval(xi).n, 6))
            .collect(),
        n => unreachable!("a revolved element has 6 or 8 nodes, not {n}"),
    }
}

impl PointStreams {
    /// The streamlines of the Gauss points of `elements` (node lists, 8 or 6 nodes) on the
    /// element rings of `rings`.
    pub fn new<'a>(
        nodes: &[[f64; 3]],
        element_nodes: impl Fn(usize) -> &'a [u32],
        rings: &Streamlines,
    ) -> Self {
        let n_elements = rings.element_upstream.len();
        let mut element_ptr = Vec::with_capacity(n_elements + 1);
        element_ptr.push(0);
        for e in 0..n_elements {
            element_ptr.push(element_ptr[e] + element_nodes(e).len());
        }
        let n_points = element_ptr[n_elements];
        let mut element_points = vec![0u32; n_points];
        let (mut element, mut gauss, mut dphi) = (
            Vec::with_capacity(n_points),
            Vec::with_capacity(n_points),
            Vec::with_capacity(n_points),
        );
        let mut stream_ptr = vec![0];
        let mut theta = Vec::new();
        for k in 0..rings.n_element_rings() {
            let ring = rings.element_ring(k);
            let ng = element_nodes(ring[0] as usize).len();
            let positions: Vec<Vec<[f64; 3]>> = ring
                .iter()
                .map(|&e| {
                    let x0: Vec<[f64; 3]> = element_nodes(e as usize)
                        .iter()
                        .map(|&n| nodes[n as usize])
                        .collect();
                    gauss_position(&x0)
                })
                .collect();
            for q in 0..ng / 2 {
                theta.clear();
                let start = element.len();
                for (j, &e) in ring.iter().enumerate() {
                    for g in [q + ng / 2, q] {
                        element_points[element_ptr[e as usize] + g] = element.len() as u32;
                        element.push(e);
                        gauss.push(g as u8);
                        theta.push(section_angle(&positions[j][g]));
                    }
                }
                let m = theta.len();
                for j in 0..m {
                    dphi.push(flow_angle(theta[(j + m - 1) % m], theta[j]));
                }
                debug_assert_eq!(element.len() - start, m);
                stream_ptr.push(element.len());
            }
        }
        PointStreams {
            stream_ptr,
            element,
            gauss,
            dphi,
            element_ptr,
            element_points,
        }
    }

    /// The point ids of element `e`'s Gauss points, in Gauss order.
    pub fn element_points_of(&self, e: usize) -> &[u32] {
        &self.element_points[self.element_ptr[e]..self.element_ptr[e + 1]]
    }

    pub fn n_points(&self) -> usize {
        self.element.len()
    }

    pub fn n_streams(&self) -> usize {
        self.stream_ptr.len() - 1
    }
}

/// Rotation about the axle (y) that carries section angle theta to theta - `dphi`: the change
/// of reference frame from a point to the one `dphi` downstream.
pub fn flow_rotation(dphi: f64) -> M3 {
    let (s, c) = dphi.sin_cos();
    [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]
}

/// Carry a history (whole Voigt blocks [11, 22, 33, 12, 23, 13]) into the frame `dphi`
/// downstream: X -> R X R^T for every block, R = [`flow_rotation`]`(dphi)`, written out for the
/// rotation about y (the 22 component stays, (11, 33, 13) and (12, 23) mix).
pub fn rotate_about_axle(hist: &mut [f64], dphi: f64) {
    let (s, c) = dphi.sin_cos();
    let (cc, ss, cs) = (c * c, s * s, c * s);
    for x in hist.chunks_exact_mut(6) {
        let (x11, x33, x12, x23, x13) = (x[0], x[2], x[3], x[4], x[5]);
        x[0] = cc * x11 + 2.0 * cs * x13 + ss * x33;
        x[2] = ss * x11 - 2.0 * cs * x13 + cc * x33;
        x[5] = cs * (x33 - x11) + (cc - ss) * x13;
        x[3] = c * x12 + s * x23;
        x[4] = c * x23 - s * x12;
    }
}

/// Deformation gradient F = I + sum_a u_a x grad_X N_a (as the continuum kernel forms it) and
/// the weight w0 = w det(dX/dxi) (m^3) at Gauss point `q` of an element with reference nodes
/// `x0` and displacements `u`. `None` for a degenerate reference element.
pub fn point_deformation(x0: &[[f64; 3]], u: &[[f64; 3]], q: usize) -> Option<(M3, f64)> {
    fn at<E: Reference<N, 3>, const N: usize>(
        x0: &[[f64; 3]],
        u: &[[f64; 3]],
        q: usize,
    ) -> Option<(M3, f64)> {
        let (xi, w) = &E::gauss()[q];
        let s = E::eval(xi);
        let x0: [[f64; 3]; N] = std::array::from_fn(|a| x0[a]);
        let (det0, g0) = gradients(&s.dn, &x0)?;
        let mut f: M3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        for a in 0..N {
            for i in 0..3 {
                for j in 0..3 {
                    f[i][j] += u[a][i] * g0[a][j];
                }
            }
        }
        Some((f, w * det0))
    }
    match x0.len() {
        8 => at::<Hex8, 8>(x0, u, q),
        6 => at::<Wedge6, 6>(x0, u, q),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::streamline::tests::hex_ring;
    use std::f64::consts::TAU;

    #[test]
    fn test_gauss_point_streamlines_close_and_follow_the_flow() {
        let (nodes, cells) = hex_ring(24);
        let rings = Streamlines::new(&nodes, cells.iter().map(|c| &c[..])).unwrap();
        let ps = PointStreams::new(&nodes, |e| &cells[e][..], &rings);
        assert_eq!(ps.n_points(), 24 * 8);
        assert_eq!(ps.n_streams(), 4);
        for s in 0..4 {
            let pts = ps.stream_ptr[s]..ps.stream_ptr[s + 1];
            assert_eq!(pts.len(), 48);
            let total: f64 = pts.clone().map(|p| ps.dphi[p]).sum();
            assert!((total - TAU).abs() < 1e-12, "{total}");
            // the rotation over the whole streamline is the identity
            let mut r: M3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
            for p in pts {
                let d = flow_rotation(ps.dphi[p]);
                let mut n = [[0.0; 3]; 3];
                for i in 0..3 {
                    for j in 0..3 {
                        n[i][j] = (0..3).map(|k| d[i][k] * r[k][j]).sum();
                    }
                }
                r = n;
            }
            for i in 0..3 {
                for j in 0..3 {
                    let id = if i == j { 1.0 } else { 0.0 };
                    assert!((r[i][j] - id).abs() < 1e-12);
                }
            }
        }
        // every Gauss point of every element is on exactly one streamline
        for e in 0..24 {
            for q in 0..8 {
                let p = ps.element_points[ps.element_ptr[e] + q] as usize;
                assert_eq!((ps.element[p] as usize, ps.gauss[p] as usize), (e, q));
            }
        }
    }

    #[test]
    fn test_rotation_about_the_axle_is_the_congruence_with_the_flow_rotation() {
        use roadgrip_fem::material::rotate_history;
        let h: Vec<f64> = (0..18).map(|i| (i as f64 * 0.37).sin() * 1e5).collect();
        for dphi in [0.0, 0.013, -0.4, 2.9] {
            let mut fast = h.clone();
            rotate_about_axle(&mut fast, dphi);
            let mut slow = h.clone();
            rotate_history(&mut slow, &flow_rotation(dphi));
            for (a, b) in fast.iter().zip(&slow) {
                assert!((a - b).abs() <= 1e-10 * 1e5, "{a} vs {b} at dphi {dphi}");
            }
        }
    }

    #[test]
    fn test_flow_rotation_carries_a_point_downstream() {
        let r = 0.3;
        let (t, d) = (0.7f64, 0.05f64);
        let p = [r * t.sin(), 0.02, -r * t.cos()];
        let m = flow_rotation(d);
        let q: [f64; 3] = std::array::from_fn(|i| (0..3).map(|k| m[i][k] * p[k]).sum());
        assert!((section_angle(&q) - (t - d)).abs() < 1e-12);
        assert!((q[1] - 0.02).abs() < 1e-15);
    }
}
