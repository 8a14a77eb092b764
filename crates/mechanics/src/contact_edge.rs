//! Where the contact patch ends between two tread nodes.
//!
//! With penalty contact a tread node either touches the road (gap g < 0, pressure k (-g)) or
//! not, so the extent of the touching nodes moves in steps of a node spacing h (14 mm around
//! the PIARC preset's contact arc, and the symmetric patch grows by two at a time). The edge
//! lies on a face edge from a touching node a to a free node b, at a + s (b - a) / h with s
//! the smaller of two bounds, each in the node spacing:
//!
//! - **force** (the edge node carries what its covered strip carries): the pressure near the
//!   edge is about that of the inner neighbour i, so the covered fraction of a's tributary
//!   strip (from the midpoint of i-a to that of a-b) is c = clamp(p_a / p_i, 0, 1):
//!   s_f = (c - 1/2) h. A node that just touches puts the edge half-way back to i, one fully
//!   loaded half-way on to b; when b touches, the edge moves on continuously.
//! - **gap** (the tread leaves the road tangentially): past the edge s_e the gap grows as
//!   g(s) = (s - s_e)^2 / (2 rho), so sqrt(g) is linear in s; through b (at s = h) and the
//!   next free node c on the same mesh line (at h + |bc|):
//!   s_g = h - sqrt(g_b) |bc| / (sqrt(g_c) - sqrt(g_b)), clamped to [0, h]; with no such c,
//!   s_g = 0.
//!
//! Distances are in the road plane (x, y), on the deformed tread.

/// A mesh line through a node: the neighbour straightest on from `from` through `at`
/// (within 30 deg), with its distance from `at`.
fn straight_on(
    xy: &[[f64; 2]],
    neighbours: &[Vec<u32>],
    from: usize,
    at: usize,
) -> Option<(usize, f64)> {
    let d = [xy[at][0] - xy[from][0], xy[at][1] - xy[from][1]];
    let l = d[0].hypot(d[1]);
    neighbours[at]
        .iter()
        .map(|&c| c as usize)
        .filter_map(|c| {
            let e = [xy[c][0] - xy[at][0], xy[c][1] - xy[at][1]];
            let len = e[0].hypot(e[1]);
            let cos = (e[0] * d[0] + e[1] * d[1]) / (len * l);
            (len > 0.0 && cos > 0.866).then_some((c, len, cos))
        })
        .max_by(|p, q| p.2.total_cmp(&q.2))
        .map(|(c, len, _)| (c, len))
}

/// Extent of the patch, the lowest and highest x and y reached, m; `None` without contact.
/// Each touching node covers its own position, moved along an axis to the edge point of each
/// face edge that leaves the patch along that axis (the edge's larger component): a node
/// that barely touches covers less than its position.
///
/// `xy` and `gap` are per node (deformed position in the road plane and gap to the road, m;
/// the penalty pressure is proportional to -gap); `edges` are the mesh edges of the tread
/// faces, each once in either direction.
pub fn patch_extent(xy: &[[f64; 2]], gap: &[f64], edges: &[[u32; 2]]) -> Option<[[f64; 2]; 2]> {
    let n = xy.len();
    let mut neighbours: Vec<Vec<u32>> = vec![Vec::new(); n];
    for &[a, b] in edges {
        neighbours[a as usize].push(b);
        neighbours[b as usize].push(a);
    }
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    for a in (0..n).filter(|&a| gap[a] < 0.0) {
        let (mut node_lo, mut node_hi) = (xy[a], xy[a]);
        for &b in &neighbours[a] {
            let b = b as usize;
            if gap[b] < 0.0 {
                continue;
            }
            let d = [xy[b][0] - xy[a][0], xy[b][1] - xy[a][1]];
            let axis = usize::from(d[1].abs() > d[0].abs());
            let p = edge_point(xy, gap, &neighbours, a, b)[axis];
            if d[axis] > 0.0 {
                node_hi[axis] = p;
            } else {
                node_lo[axis] = p;
            }
        }
        for c in 0..2 {
            lo[c] = lo[c].min(node_lo[c]);
            hi[c] = hi[c].max(node_hi[c]);
        }
    }
    (lo[0] <= hi[0]).then_some([lo, hi])
}

/// The edge point on the face edge from the touching node `a` to the free node `b`.
fn edge_point(
    xy: &[[f64; 2]],
    gap: &[f64],
    neighbours: &[Vec<u32>],
    a: usize,
    b: usize,
) -> [f64; 2] {
    let d = [xy[b][0] - xy[a][0], xy[b][1] - xy[a][1]];
    let h = d[0].hypot(d[1]);
    if h <= 0.0 {
        return xy[a];
    }
    let s_gap = match straight_on(xy, neighbours, a, b) {
        Some((c, len)) if gap[c] > gap[b] => {
            let (rb, rc) = (gap[b].sqrt(), gap[c].sqrt());
            (h - rb * len / (rc - rb)).clamp(0.0, h)
        }
        _ => 0.0,
    };
    // the inner neighbour: straight on from b through a
    let cover = match straight_on(xy, neighbours, b, a) {
        Some((i, _)) if gap[i] < 0.0 => (gap[a] / gap[i]).clamp(0.0, 1.0),
        _ => 1.0,
    };
    let s = s_gap.min((cover - 0.5) * h);
    let t = s / h;
    [xy[a][0] + t * d[0], xy[a][1] + t * d[1]]
}

#[cfg(test)]
mod tests {
    use super::*;

    type Grid = (Vec<[f64; 2]>, Vec<f64>, Vec<[u32; 2]>);

    /// A flat grid of nodes (spacing h, (2 nx + 1) x (2 ny + 1)) with the gap of a given
    /// function; its edges along x and y.
    fn grid(h: f64, nx: i32, ny: i32, g: impl Fn(f64, f64) -> f64) -> Grid {
        let (mut xy, mut gap, mut edges) = (Vec::new(), Vec::new(), Vec::new());
        let id = |i: i32, j: i32| ((j + ny) * (2 * nx + 1) + (i + nx)) as u32;
        for j in -ny..=ny {
            for i in -nx..=nx {
                let p = [i as f64 * h, j as f64 * h];
                xy.push(p);
                gap.push(g(p[0], p[1]));
                if i < nx {
                    edges.push([id(i, j), id(i + 1, j)]);
                }
                if j < ny {
                    edges.push([id(i, j), id(i, j + 1)]);
                }
            }
        }
        (xy, gap, edges)
    }

    /// A uniformly pressed patch |x| <= a, |y| <= b: a node touches with the share of its
    /// tributary strip (spacing h) inside the patch times the full penetration (4e-5 m, 200
    /// kPa at the preset's penalty); outside, the gap grows quadratically from the edge
    /// (curvature radius 0.3 m).
    fn pressed(h: f64, a: f64, b: f64) -> impl Fn(f64, f64) -> f64 {
        move |x: f64, y: f64| {
            let share = |s: f64, e: f64| ((e - (s.abs() - 0.5 * h)) / h).clamp(0.0, 1.0);
            let c = share(x, a) * share(y, b);
            if c > 0.0 {
                -4.0e-5 * c
            } else {
                let dx = (x.abs() - a).max(0.0);
                let dy = (y.abs() - b).max(0.0);
                (dx * dx + dy * dy) / 0.6
            }
        }
    }

    #[test]
    fn a_tangential_departure_is_located_between_nodes_by_the_gap() {
        // fully loaded edge nodes (the force bound is half a spacing on): the gap bound finds
        // the edge exactly wherever it falls in the first half spacing past the last node
        let h = 0.014;
        for (a, b) in [(0.0721, 0.0441), (0.0745, 0.0467), (0.0765, 0.0485)] {
            let g = |x: f64, y: f64| {
                let dx = (x.abs() - a).max(0.0);
                let dy = (y.abs() - b).max(0.0);
                if dx == 0.0 && dy == 0.0 {
                    -4.0e-5
                } else {
                    (dx * dx + dy * dy) / 0.6
                }
            };
            let (xy, gap, edges) = grid(h, 10, 7, g);
            let [lo, hi] = patch_extent(&xy, &gap, &edges).unwrap();
            for (got, want) in [(hi[0], a), (-lo[0], a), (hi[1], b), (-lo[1], b)] {
                assert!((got - want).abs() < 1e-9, "edge {got} for {want}");
            }
        }
    }

    #[test]
    fn a_barely_touching_edge_node_moves_the_edge_back_by_its_force() {
        // the last row of nodes carries a tenth of the inner pressure: the edge is 0.4 h
        // short of it, not at it (the touching nodes' extent) nor past it
        let h = 0.014;
        let g = |x: f64, y: f64| {
            if y.abs() > 0.05 {
                1e-3
            } else if x.abs() < 0.06 {
                -4.0e-5
            } else if x.abs() < 0.071 {
                -4.0e-6
            } else {
                (x.abs() - 0.07).powi(2) / 0.6
            }
        };
        let (xy, gap, edges) = grid(h, 10, 7, g);
        let [lo, hi] = patch_extent(&xy, &gap, &edges).unwrap();
        for got in [hi[0], -lo[0]] {
            assert!((got - (0.070 - 0.4 * h)).abs() < 1e-9, "edge {got}");
        }
    }

    #[test]
    fn the_edge_moves_continuously_as_the_next_node_touches() {
        // a patch growing through two node rows: the nodes' extent steps by 2 h, the
        // estimate follows the patch (exactly, for nodes loaded by their covered share)
        let h = 0.014;
        for k in 0..=40 {
            let a = 0.060 + 0.028 * k as f64 / 40.0;
            let (xy, gap, edges) = grid(h, 10, 5, pressed(h, a, 0.03));
            let [lo, hi] = patch_extent(&xy, &gap, &edges).unwrap();
            assert!(
                (hi[0] - a).abs() < 1e-9 && (lo[0] + a).abs() < 1e-9,
                "{lo:?} {hi:?} at {a}"
            );
            assert!((hi[1] - 0.03).abs() < 1e-9, "width edge {} for 0.03", hi[1]);
        }
    }

    #[test]
    fn no_touching_node_no_patch() {
        let (xy, gap, edges) = grid(0.01, 3, 3, |_, _| 1e-3);
        assert!(patch_extent(&xy, &gap, &edges).is_none());
    }
}
