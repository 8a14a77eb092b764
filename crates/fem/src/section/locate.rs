//! Searching a tire cross-section by place. The cells are split into triangles (a quad along
//! its 1-3 diagonal: the section's cells have straight edges) and the triangles binned on a
//! uniform grid over the section by their bounding boxes, so the triangles that may overlap a
//! given one are those of the bins its box touches; the cell nearest to a point is found by
//! its distance to the triangles.

use roadgrip_state::tire_mesh::{Cell2d, Mesh2d};

/// A triangle of a cell: the cell and its three corners (r, z), m.
pub type Triangle = (u32, [[f64; 2]; 3]);

/// Point location in one section mesh.
pub struct Locator {
    triangles: Vec<Triangle>,
    origin: [f64; 2],
    /// Bin size in r and z, m.
    bin: [f64; 2],
    bins: [usize; 2],
    /// Triangles of bin b: `members[start[b]..start[b + 1]]`.
    start: Vec<usize>,
    members: Vec<u32>,
}

/// The triangles of the cells of `mesh` (two per quad, along the 1-3 diagonal).
pub fn triangles(mesh: &Mesh2d) -> Vec<Triangle> {
    let p = |i: u32| mesh.nodes[i as usize];
    let mut out = Vec::with_capacity(2 * mesh.cells.len());
    for (c, cell) in mesh.cells.iter().enumerate() {
        match *cell {
            Cell2d::Quad(q) => {
                out.push((c as u32, [p(q[0]), p(q[1]), p(q[2])]));
                out.push((c as u32, [p(q[0]), p(q[2]), p(q[3])]));
            }
            Cell2d::Tri(t) => out.push((c as u32, [p(t[0]), p(t[1]), p(t[2])])),
        }
    }
    out
}

/// Barycentric coordinates of `x` in the triangle `t`, or None for a degenerate triangle.
fn barycentric(t: &[[f64; 2]; 3], x: [f64; 2]) -> Option<[f64; 3]> {
    let det = (t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[2][0] - t[0][0]) * (t[1][1] - t[0][1]);
    if det == 0.0 {
        return None;
    }
    let l1 =
        ((x[0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[2][0] - t[0][0]) * (x[1] - t[0][1])) / det;
    let l2 =
        ((t[1][0] - t[0][0]) * (x[1] - t[0][1]) - (x[0] - t[0][0]) * (t[1][1] - t[0][1])) / det;
    Some([1.0 - l1 - l2, l1, l2])
}

/// Distance from `x` to the segment a-b, m.
pub fn segment_distance(x: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let d = [b[0] - a[0], b[1] - a[1]];
    let len2 = d[0] * d[0] + d[1] * d[1];
    let s = if len2 > 0.0 {
        (((x[0] - a[0]) * d[0] + (x[1] - a[1]) * d[1]) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (x[0] - a[0] - s * d[0]).hypot(x[1] - a[1] - s * d[1])
}

/// Distance from `x` to the triangle `t` (0 inside), m.
fn triangle_distance(t: &[[f64; 2]; 3], x: [f64; 2]) -> f64 {
    if barycentric(t, x).is_some_and(|l| l.iter().all(|&v| v >= 0.0)) {
        return 0.0;
    }
    (0..3)
        .map(|i| segment_distance(x, t[i], t[(i + 1) % 3]))
        .fold(f64::INFINITY, f64::min)
}

impl Locator {
    pub fn new(mesh: &Mesh2d) -> Self {
        let triangles = triangles(mesh);
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in &mesh.nodes {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        // about one triangle per bin
        let side = (triangles.len().max(1) as f64).sqrt().ceil() as usize;
        let bins = [side, side];
        let bin = [
            ((hi[0] - lo[0]) / side as f64).max(1e-12),
            ((hi[1] - lo[1]) / side as f64).max(1e-12),
        ];
        let mut loc = Locator {
            triangles,
            origin: lo,
            bin,
            bins,
            start: vec![0; bins[0] * bins[1] + 1],
            members: Vec::new(),
        };
        let ranges: Vec<[std::ops::RangeInclusive<usize>; 2]> =
            loc.triangles.iter().map(|(_, t)| loc.box_bins(t)).collect();
        for [ri, rj] in &ranges {
            for i in ri.clone() {
                for j in rj.clone() {
                    loc.start[i * bins[1] + j + 1] += 1;
                }
            }
        }
        for b in 0..bins[0] * bins[1] {
            loc.start[b + 1] += loc.start[b];
        }
        let mut fill = loc.start.clone();
        loc.members = vec![0; loc.start[bins[0] * bins[1]]];
        for (k, [ri, rj]) in ranges.iter().enumerate() {
            for i in ri.clone() {
                for j in rj.clone() {
                    let b = i * bins[1] + j;
                    loc.members[fill[b]] = k as u32;
                    fill[b] += 1;
                }
            }
        }
        loc
    }

    /// The bin of coordinate `x` along axis `k`, clamped to the grid.
    fn bin_of(&self, x: f64, k: usize) -> usize {
        (((x - self.origin[k]) / self.bin[k]).floor().max(0.0) as usize).min(self.bins[k] - 1)
    }

    /// The bins the bounding box of triangle `t` overlaps, along r and z.
    fn box_bins(&self, t: &[[f64; 2]; 3]) -> [std::ops::RangeInclusive<usize>; 2] {
        std::array::from_fn(|k| {
            let lo = t.iter().map(|p| p[k]).fold(f64::INFINITY, f64::min);
            let hi = t.iter().map(|p| p[k]).fold(f64::NEG_INFINITY, f64::max);
            self.bin_of(lo, k)..=self.bin_of(hi, k)
        })
    }

    /// The triangles whose bins the bounding box of `t` overlaps (each once), as indices
    /// into [`Locator::triangle`].
    pub fn candidates(&self, t: &[[f64; 2]; 3]) -> Vec<usize> {
        let [ri, rj] = self.box_bins(t);
        let mut out: Vec<usize> = Vec::new();
        for i in ri {
            for j in rj.clone() {
                let b = i * self.bins[1] + j;
                out.extend(
                    self.members[self.start[b]..self.start[b + 1]]
                        .iter()
                        .map(|&k| k as usize),
                );
            }
        }
        out.sort_unstable();
        out.dedup();
        out
    }

    /// Triangle `k`: its cell and corners.
    pub fn triangle(&self, k: usize) -> &Triangle {
        &self.triangles[k]
    }

    /// The cell nearest to `x` (distance to its triangles), for points just outside the
    /// section where two meshes of one tire trace its outline differently.
    pub fn nearest_cell(&self, x: [f64; 2]) -> usize {
        self.triangles
            .iter()
            .map(|(c, t)| (triangle_distance(t, x), *c))
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .map_or(0, |(_, c)| c as usize)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 3 x 2 grid of unit-millimetre quads at r 0.3 m, and a triangle on top.
    pub fn patch() -> Mesh2d {
        let mut nodes = Vec::new();
        for j in 0..3 {
            for i in 0..4 {
                nodes.push([0.3 + 1e-3 * j as f64, 1e-3 * i as f64]);
            }
        }
        nodes.push([0.303, 0.0005]);
        let n = |i: u32, j: u32| j * 4 + i;
        let mut cells = Vec::new();
        for j in 0..2 {
            for i in 0..3 {
                cells.push(Cell2d::Quad([
                    n(i, j),
                    n(i + 1, j),
                    n(i + 1, j + 1),
                    n(i, j + 1),
                ]));
            }
        }
        cells.push(Cell2d::Tri([n(0, 2), n(1, 2), 12]));
        Mesh2d {
            nodes,
            cell_region: vec![0; cells.len()],
            cells,
            ..Default::default()
        }
    }

    #[test]
    fn a_point_is_found_in_its_own_cell_or_the_nearest_outside() {
        let m = patch();
        let loc = Locator::new(&m);
        for c in 0..m.cells.len() {
            let p = m.corners(c);
            let centroid = [
                p.iter().map(|q| q[0]).sum::<f64>() / p.len() as f64,
                p.iter().map(|q| q[1]).sum::<f64>() / p.len() as f64,
            ];
            assert_eq!(loc.nearest_cell(centroid), c, "centroid of cell {c}");
        }
        assert_eq!(
            loc.nearest_cell([0.2995, 0.0015]),
            1,
            "just below the middle quad"
        );
        assert_eq!(
            loc.nearest_cell([0.3025, 0.0028]),
            5,
            "beside the top triangle"
        );
        // the triangles whose bins a far-off triangle touches do not include the top one
        let far = [[0.2995, 0.0], [0.2996, 0.0], [0.2995, 0.0001]];
        assert!(!loc.candidates(&far).iter().any(|&k| loc.triangle(k).0 == 6));
    }
}
