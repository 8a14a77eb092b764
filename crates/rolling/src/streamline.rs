//! The streamlines of steady rolling: the circumferential rings of the revolved mesh.
//!
//! In steady-state transport the material flows through the fixed mesh along circles about the
//! axle. Every node of a revolved mesh lies on a ring of nodes with the same (r, y), and every
//! element on a ring of elements revolved from the same cross-section cell; a ring is a closed
//! streamline (no seam). A material point takes dt = dtheta / omega to go from one node of its
//! ring to the next, and flows towards decreasing theta (see the crate's conventions).

use std::collections::HashMap;

/// Section angle theta of a point in the axle frame, in [0, 2 pi): x = r sin theta,
/// z = -r cos theta.
#[inline]
pub fn section_angle(p: &[f64; 3]) -> f64 {
    let t = p[0].atan2(-p[2]);
    if t < 0.0 {
        t + std::f64::consts::TAU
    } else {
        t
    }
}

/// Distance from the axle (the y axis), m.
#[inline]
pub fn axle_distance(p: &[f64; 3]) -> f64 {
    p[0].hypot(p[2])
}

/// Angle from `from` to `to` along the flow (decreasing theta), in (0, 2 pi].
#[inline]
pub fn flow_angle(from: f64, to: f64) -> f64 {
    let d = (from - to).rem_euclid(std::f64::consts::TAU);
    if d == 0.0 {
        std::f64::consts::TAU
    } else {
        d
    }
}

/// Rings of nodes and of elements, each in flow order.
#[derive(Debug, Clone, PartialEq)]
pub struct Streamlines {
    /// Node rings: `node_rings[node_ring_ptr[k]..node_ring_ptr[k + 1]]` in flow order.
    pub node_ring_ptr: Vec<usize>,
    pub node_rings: Vec<u32>,
    /// Per node: the node upstream on its ring and the angle from it, rad (> 0).
    pub node_upstream: Vec<u32>,
    pub node_dtheta: Vec<f64>,
    /// Element rings in flow order, as for nodes.
    pub element_ring_ptr: Vec<usize>,
    pub element_rings: Vec<u32>,
    /// Per element: the element upstream on its ring.
    pub element_upstream: Vec<u32>,
}

/// A mesh that is not a revolved ring structure.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StreamlineError {
    #[error("node {0} lies on the axle (r = 0): a revolved tire has no node there")]
    OnAxle(u32),
    #[error("ring of nodes at r = {r_m:.6} m, y = {y_m:.6} m has {count} node(s): a closed streamline needs at least 3")]
    ShortRing { r_m: f64, y_m: f64, count: usize },
    #[error("element {0} is not revolved from a cross-section cell (its nodes do not lie on 3 or 4 node rings)")]
    NotRevolved(u32),
}

/// Quantum of the (r, y) key that identifies a ring, m (far below any element size, far above
/// the round-off of x = r sin theta, z = -r cos theta).
const KEY_QUANTUM_M: f64 = 1.0e-8;

impl Streamlines {
    /// The rings of a revolved mesh: `nodes` in the axle frame, `elements` as node lists.
    pub fn new<'a>(
        nodes: &[[f64; 3]],
        elements: impl Iterator<Item = &'a [u32]>,
    ) -> Result<Self, StreamlineError> {
        let key = |p: &[f64; 3]| {
            (
                (axle_distance(p) / KEY_QUANTUM_M).round() as i64,
                (p[1] / KEY_QUANTUM_M).round() as i64,
            )
        };
        let mut by_key: HashMap<(i64, i64), u32> = HashMap::new();
        let mut node_ring = vec![0u32; nodes.len()];
        let mut members: Vec<Vec<u32>> = Vec::new();
        for (i, p) in nodes.iter().enumerate() {
            if axle_distance(p) < KEY_QUANTUM_M {
                return Err(StreamlineError::OnAxle(i as u32));
            }
            let next = by_key.len() as u32;
            let k = *by_key.entry(key(p)).or_insert(next);
            if k as usize == members.len() {
                members.push(Vec::new());
            }
            members[k as usize].push(i as u32);
            node_ring[i] = k;
        }
        let theta: Vec<f64> = nodes.iter().map(section_angle).collect();
        let mut node_ring_ptr = vec![0];
        let mut node_rings = Vec::with_capacity(nodes.len());
        let mut node_upstream = vec![0u32; nodes.len()];
        let mut node_dtheta = vec![0.0; nodes.len()];
        for ring in &mut members {
            if ring.len() < 3 {
                let p = &nodes[ring[0] as usize];
                return Err(StreamlineError::ShortRing {
                    r_m: axle_distance(p),
                    y_m: p[1],
                    count: ring.len(),
                });
            }
            // flow order: decreasing theta
            ring.sort_by(|&a, &b| theta[b as usize].total_cmp(&theta[a as usize]));
            let n = ring.len();
            for j in 0..n {
                let (up, here) = (ring[(j + n - 1) % n], ring[j]);
                node_upstream[here as usize] = up;
                node_dtheta[here as usize] = flow_angle(theta[up as usize], theta[here as usize]);
            }
            node_rings.extend_from_slice(ring);
            node_ring_ptr.push(node_rings.len());
        }

        let mut by_cell: HashMap<Vec<u32>, usize> = HashMap::new();
        let mut element_members: Vec<Vec<(f64, u32)>> = Vec::new();
        for (e, ids) in elements.enumerate() {
            let mut rings: Vec<u32> = ids.iter().map(|&n| node_ring[n as usize]).collect();
            rings.sort_unstable();
            rings.dedup();
            if !(rings.len() == 3 || rings.len() == 4) || rings.len() * 2 != ids.len() {
                return Err(StreamlineError::NotRevolved(e as u32));
            }
            // the element's angular position: the mean of its two planes' angles on the circle
            let (mut s, mut c) = (0.0, 0.0);
            for &n in ids {
                let (ts, tc) = theta[n as usize].sin_cos();
                s += ts;
                c += tc;
            }
            let t = section_angle(&[s, 0.0, -c]);
            let next = by_cell.len();
            let k = *by_cell.entry(rings).or_insert(next);
            if k == element_members.len() {
                element_members.push(Vec::new());
            }
            element_members[k].push((t, e as u32));
        }
        let n_elements: usize = element_members.iter().map(Vec::len).sum();
        let mut element_ring_ptr = vec![0];
        let mut element_rings = Vec::with_capacity(n_elements);
        let mut element_upstream = vec![0u32; n_elements];
        for ring in &mut element_members {
            ring.sort_by(|a, b| b.0.total_cmp(&a.0));
            let n = ring.len();
            for j in 0..n {
                element_upstream[ring[j].1 as usize] = ring[(j + n - 1) % n].1;
            }
            element_rings.extend(ring.iter().map(|r| r.1));
            element_ring_ptr.push(element_rings.len());
        }
        Ok(Streamlines {
            node_ring_ptr,
            node_rings,
            node_upstream,
            node_dtheta,
            element_ring_ptr,
            element_rings,
            element_upstream,
        })
    }

    /// Number of node rings.
    pub fn n_node_rings(&self) -> usize {
        self.node_ring_ptr.len() - 1
    }

    /// Node ring `k` in flow order.
    pub fn node_ring(&self, k: usize) -> &[u32] {
        &self.node_rings[self.node_ring_ptr[k]..self.node_ring_ptr[k + 1]]
    }

    /// Number of element rings.
    pub fn n_element_rings(&self) -> usize {
        self.element_ring_ptr.len() - 1
    }

    /// Element ring `k` in flow order.
    pub fn element_ring(&self, k: usize) -> &[u32] {
        &self.element_rings[self.element_ring_ptr[k]..self.element_ring_ptr[k + 1]]
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use std::f64::consts::TAU;

    /// A ring of `k` hex8 elements revolved from one square cell at radius 0.3 m, graded.
    pub fn hex_ring(k: usize) -> (Vec<[f64; 3]>, Vec<[u32; 8]>) {
        let section = [[0.30, -0.01], [0.32, -0.01], [0.32, 0.01], [0.30, 0.01]];
        // graded angles: finer near theta = 0
        let angles: Vec<f64> = (0..k)
            .map(|i| {
                let s = i as f64 / k as f64;
                TAU * (s - 0.1 * (TAU * s).sin() / TAU)
            })
            .collect();
        let mut nodes = Vec::new();
        for &t in &angles {
            let (s, c) = t.sin_cos();
            for p in &section {
                nodes.push([p[0] * s, p[1], -p[0] * c]);
            }
        }
        let id = |plane: usize, a: usize| ((plane % k) * 4 + a) as u32;
        let cells = (0..k)
            .map(|i| {
                [
                    id(i, 0),
                    id(i, 1),
                    id(i, 2),
                    id(i, 3),
                    id(i + 1, 0),
                    id(i + 1, 1),
                    id(i + 1, 2),
                    id(i + 1, 3),
                ]
            })
            .collect();
        (nodes, cells)
    }

    #[test]
    fn test_revolved_ring_gives_closed_streamlines_in_flow_order() {
        let (nodes, cells) = hex_ring(24);
        let s = Streamlines::new(&nodes, cells.iter().map(|c| &c[..])).unwrap();
        assert_eq!(s.n_node_rings(), 4);
        assert_eq!(s.n_element_rings(), 1);
        for k in 0..4 {
            let ring = s.node_ring(k);
            assert_eq!(ring.len(), 24);
            // the angles around a ring add up to one revolution: no seam, no gap
            let total: f64 = ring.iter().map(|&n| s.node_dtheta[n as usize]).sum();
            assert!((total - TAU).abs() < 1e-12, "{total}");
            // flow order is decreasing theta: each node's upstream has the larger angle
            for &n in ring {
                let up = s.node_upstream[n as usize] as usize;
                let d = flow_angle(section_angle(&nodes[up]), section_angle(&nodes[n as usize]));
                assert!((d - s.node_dtheta[n as usize]).abs() < 1e-12);
                assert!(d < 0.5, "neighbours, not across the ring");
            }
        }
        // elements: element i spans planes i and i + 1; the flow comes from element i + 1
        let ring = s.element_ring(0);
        assert_eq!(ring.len(), 24);
        for e in 0..24u32 {
            assert_eq!(s.element_upstream[e as usize], (e + 1) % 24);
        }
    }

    #[test]
    fn test_a_mesh_that_is_not_revolved_is_refused() {
        let (mut nodes, cells) = hex_ring(24);
        nodes[5][1] += 1e-3; // one node off its ring: a ring of one node appears
        let e = Streamlines::new(&nodes, cells.iter().map(|c| &c[..])).unwrap_err();
        assert!(
            matches!(e, StreamlineError::ShortRing { count: 1, .. }),
            "{e}"
        );
    }
}
