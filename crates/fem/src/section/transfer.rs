//! Carrying per-cell powers (W) from one cross-section mesh of a tire onto another without
//! losing any. The rolling stage's section (the static-footprint density) and the thermal
//! stage's (finer) are two meshes of one outline. A source cell's power is spread uniformly per
//! unit volume: target cell t gets the share w(s, t) = int r dA over (S n T) / int r dA over
//! S n (the target section) of source cell S's power, the overlaps found exactly by clipping the
//! cells' triangles against each other (Sutherland-Hodgman; every triangle is convex) and
//! integrated by the polygon rule int r dA = 1/6 sum (r_i + r_j)(r_i z_j - r_j z_i). The
//! shares of a source cell sum to one, so the target's total equals the source's to round-off;
//! the part of a source cell outside the target section (where two meshes trace the outline
//! differently) is reported and given to the cells it overlaps, or to the nearest cell if it
//! overlaps none.

use super::locate::{triangles, Locator};
use roadgrip_state::tire_mesh::Mesh2d;

/// The weights w(s, t) with sum_t w(s, t) = 1 for every source cell s.
#[derive(Debug, Clone)]
pub struct SectionMap {
    /// Entries of source cell s: `entries[start[s]..start[s + 1]]`, (target cell, weight).
    start: Vec<usize>,
    entries: Vec<(u32, f64)>,
    n_target: usize,
    /// Share of the source's revolved volume outside the target section.
    pub outside_fraction: f64,
    /// The two meshes are one (same cells and nodes): the map is the identity.
    pub identical: bool,
}

/// Do `a` and `b` have the same cells on the same nodes (to 1 um)?
fn same_mesh(a: &Mesh2d, b: &Mesh2d) -> bool {
    a.cells == b.cells
        && a.nodes.len() == b.nodes.len()
        && a.nodes
            .iter()
            .zip(&b.nodes)
            .all(|(p, q)| (p[0] - q[0]).abs() < 1e-6 && (p[1] - q[1]).abs() < 1e-6)
}

/// int r dA over the polygon `p` (either orientation), m^3.
pub fn polygon_int_r(p: &[[f64; 2]]) -> f64 {
    let mut s = 0.0;
    for i in 0..p.len() {
        let (a, b) = (p[i], p[(i + 1) % p.len()]);
        s += (a[0] + b[0]) * (a[0] * b[1] - b[0] * a[1]);
    }
    (s / 6.0).abs()
}

/// The part of the convex polygon `subject` inside the triangle `t` (Sutherland-Hodgman).
fn clip(subject: &[[f64; 2]], t: &[[f64; 2]; 3]) -> Vec<[f64; 2]> {
    let orient = ((t[1][0] - t[0][0]) * (t[2][1] - t[0][1])
        - (t[2][0] - t[0][0]) * (t[1][1] - t[0][1]))
        .signum();
    let mut poly = subject.to_vec();
    for e in 0..3 {
        let (a, b) = (t[e], t[(e + 1) % 3]);
        let side =
            |p: [f64; 2]| orient * ((b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]));
        let input = std::mem::take(&mut poly);
        for i in 0..input.len() {
            let (p, q) = (input[i], input[(i + 1) % input.len()]);
            let (sp, sq) = (side(p), side(q));
            if sp >= 0.0 {
                poly.push(p);
            }
            if (sp >= 0.0) != (sq >= 0.0) {
                let s = sp / (sp - sq);
                poly.push([p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])]);
            }
        }
        if poly.len() < 3 {
            return Vec::new();
        }
    }
    poly
}

impl SectionMap {
    /// The map from the cells of `source` to the cells of `target`.
    pub fn new(source: &Mesh2d, target: &Mesh2d) -> Self {
        let n_source = source.cells.len();
        if same_mesh(source, target) {
            return SectionMap {
                start: (0..=n_source).collect(),
                entries: (0..n_source).map(|c| (c as u32, 1.0)).collect(),
                n_target: n_source,
                outside_fraction: 0.0,
                identical: true,
            };
        }
        let locator = Locator::new(target);
        let mut per_cell: Vec<Vec<(u32, f64)>> = vec![Vec::new(); n_source];
        let (mut outside, mut total) = (0.0, 0.0);
        for (c, t) in triangles(source) {
            let whole = polygon_int_r(&t);
            let mut inside = 0.0;
            let list = &mut per_cell[c as usize];
            for k in locator.candidates(&t) {
                let (target_cell, tt) = locator.triangle(k);
                let w = polygon_int_r(&clip(&t, tt));
                if w > 0.0 {
                    inside += w;
                    match list.iter_mut().find(|(k, _)| k == target_cell) {
                        Some(e) => e.1 += w,
                        None => list.push((*target_cell, w)),
                    }
                }
            }
            total += whole;
            outside += (whole - inside).max(0.0);
            if list.is_empty() {
                let centroid = [
                    (t[0][0] + t[1][0] + t[2][0]) / 3.0,
                    (t[0][1] + t[1][1] + t[2][1]) / 3.0,
                ];
                list.push((locator.nearest_cell(centroid) as u32, whole));
            }
        }
        let mut start = Vec::with_capacity(n_source + 1);
        let mut entries = Vec::new();
        start.push(0);
        for list in per_cell {
            let sum: f64 = list.iter().map(|e| e.1).sum();
            entries.extend(list.into_iter().map(|(k, w)| (k, w / sum)));
            start.push(entries.len());
        }
        SectionMap {
            start,
            entries,
            n_target: target.cells.len(),
            outside_fraction: if total > 0.0 { outside / total } else { 0.0 },
            identical: false,
        }
    }

    /// Per-source-cell averages of the per-target-cell values `target` (a temperature):
    /// sum_t w(s, t) v_t, the mean over the source cell's revolved volume.
    pub fn average(&self, target: &[f64]) -> Vec<f64> {
        assert_eq!(target.len(), self.n_target, "one value per target cell");
        (0..self.start.len() - 1)
            .map(|s| {
                self.entries[self.start[s]..self.start[s + 1]]
                    .iter()
                    .map(|&(t, w)| w * target[t as usize])
                    .sum()
            })
            .collect()
    }

    /// Per-target-cell powers of the per-source-cell powers `source_w` (W): sum_s w(s, t) P_s.
    pub fn transfer(&self, source_w: &[f64]) -> Vec<f64> {
        assert_eq!(
            source_w.len() + 1,
            self.start.len(),
            "one power per source cell"
        );
        let mut out = vec![0.0; self.n_target];
        for (s, p) in source_w.iter().enumerate() {
            for &(t, w) in &self.entries[self.start[s]..self.start[s + 1]] {
                out[t as usize] += w * p;
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use roadgrip_state::tire_mesh::Cell2d;

    /// An n x m grid of quads over r in [0.3, 0.32], z in [-0.01, 0.01], optionally with the
    /// inner nodes moved (a distorted but valid mesh of the same square).
    fn grid(n: usize, m: usize, distort: f64) -> Mesh2d {
        let mut nodes = Vec::new();
        for j in 0..=m {
            for i in 0..=n {
                let (s, t) = (i as f64 / n as f64, j as f64 / m as f64);
                let inner = i > 0 && i < n && j > 0 && j < m;
                let d = if inner {
                    distort * ((7 * i + 3 * j) % 5) as f64 / 5.0
                } else {
                    0.0
                };
                nodes.push([
                    0.3 + 0.02 * t + d * 0.02 / m as f64,
                    -0.01 + 0.02 * s + d * 0.01 / n as f64,
                ]);
            }
        }
        let id = |i: usize, j: usize| (j * (n + 1) + i) as u32;
        let mut cells = Vec::new();
        for j in 0..m {
            for i in 0..n {
                cells.push(Cell2d::Quad([
                    id(i, j),
                    id(i + 1, j),
                    id(i + 1, j + 1),
                    id(i, j + 1),
                ]));
            }
        }
        Mesh2d {
            nodes,
            cell_region: vec![0; cells.len()],
            cells,
            ..Default::default()
        }
    }

    #[test]
    fn test_the_mapping_keeps_the_total_power_to_round_off() {
        let (source, target) = (grid(5, 4, 0.0), grid(13, 11, 0.4));
        let map = SectionMap::new(&source, &target);
        assert!(!map.identical);
        assert!(map.outside_fraction < 1e-12, "{}", map.outside_fraction);
        let p: Vec<f64> = (0..source.cells.len())
            .map(|c| 1.0 + (c * 37 % 11) as f64)
            .collect();
        let total: f64 = p.iter().sum();
        let mapped: f64 = map.transfer(&p).iter().sum();
        assert!(
            ((mapped - total) / total).abs() < 1e-12,
            "{mapped} vs {total}"
        );
    }

    #[test]
    fn test_a_uniform_rate_stays_uniform_on_the_target_mesh() {
        // a uniform volumetric rate q on the source: each target cell gets about q V_t
        let (source, target) = (grid(6, 5, 0.0), grid(9, 7, 0.3));
        let map = SectionMap::new(&source, &target);
        let q = 1e5;
        let p: Vec<f64> = (0..source.cells.len())
            .map(|c| q * source.revolved_volume(c))
            .collect();
        for (t, w) in map.transfer(&p).iter().enumerate() {
            let rate = w / target.revolved_volume(t);
            // the overlaps are exact: the rate is q to round-off
            assert!((rate / q - 1.0).abs() < 1e-9, "cell {t}: {rate} vs {q}");
        }
    }

    #[test]
    fn a_linear_field_averages_to_its_value_at_the_cells_centroids_of_volume() {
        // T = a + b r + c z on the fine target; the average over a coarse source cell is T at
        // the cell's volume centroid (int r T dA / int r dA), to the target's discretisation
        let (source, target) = (grid(4, 3, 0.0), grid(40, 30, 0.0));
        let map = SectionMap::new(&source, &target);
        let field = |x: [f64; 2]| 20.0 + 300.0 * (x[0] - 0.3) + 150.0 * x[1];
        let centroid = |m: &Mesh2d, c: usize| {
            let p = m.corners(c);
            [
                p.iter().map(|q| q[0]).sum::<f64>() / 4.0,
                p.iter().map(|q| q[1]).sum::<f64>() / 4.0,
            ]
        };
        let t: Vec<f64> = (0..target.cells.len())
            .map(|c| field(centroid(&target, c)))
            .collect();
        for (s, v) in map.average(&t).iter().enumerate() {
            // the r-weighting moves the centroid outward by about h^2 / (12 r): under 0.01 K
            assert!(
                (v - field(centroid(&source, s))).abs() < 0.01,
                "cell {s}: {v}"
            );
        }
    }

    #[test]
    fn one_mesh_maps_onto_itself_as_the_identity() {
        let m = grid(3, 3, 0.2);
        let map = SectionMap::new(&m, &m);
        assert!(map.identical);
        assert_eq!(
            map.transfer(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]),
            vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]
        );
    }

    #[test]
    fn a_triangle_clipped_by_itself_is_itself_and_by_a_far_one_is_empty() {
        let t = [[0.3, 0.0], [0.32, 0.001], [0.305, 0.02]];
        let whole = polygon_int_r(&t);
        assert!((polygon_int_r(&clip(&t, &t)) - whole).abs() < 1e-15);
        let far = [[0.4, 0.0], [0.41, 0.0], [0.4, 0.01]];
        assert!(clip(&t, &far).is_empty());
        // half of a right triangle cut by the reversed (clockwise) copy of a bigger one
        let big = [[0.3, 0.0], [0.3, 0.04], [0.34, 0.0]];
        let cut = clip(&[[0.3, 0.0], [0.32, 0.0], [0.3, 0.02]], &big);
        assert!(
            (polygon_int_r(&cut) - polygon_int_r(&[[0.3, 0.0], [0.32, 0.0], [0.3, 0.02]])).abs()
                < 1e-15
        );
    }
}
