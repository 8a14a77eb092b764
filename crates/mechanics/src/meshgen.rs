//! Structured hexahedral meshes for verification problems and test pieces: tensor-product
//! grids of parameter values mapped to space (blocks, annular sectors).

use crate::model::Face;
use roadgrip_fem::shape::Hex8;

/// A structured grid of (ni x nj x nk) hexahedra.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    pub nodes: Vec<[f64; 3]>,
    pub hexes: Vec<[u32; 8]>,
    pub ni: usize,
    pub nj: usize,
    pub nk: usize,
}

/// One of the six sides of a grid.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    IMin,
    IMax,
    JMin,
    JMax,
    KMin,
    KMax,
}

impl Grid {
    /// The grid of parameter values `s`, `t`, `w` (ascending) mapped by `map`; the map must
    /// preserve orientation (positive Jacobian).
    pub fn tensor(
        s: &[f64],
        t: &[f64],
        w: &[f64],
        map: impl Fn(f64, f64, f64) -> [f64; 3],
    ) -> Self {
        let (ni, nj, nk) = (s.len() - 1, t.len() - 1, w.len() - 1);
        let mut nodes = Vec::with_capacity(s.len() * t.len() * w.len());
        for &wk in w {
            for &tj in t {
                for &si in s {
                    nodes.push(map(si, tj, wk));
                }
            }
        }
        let id = |i: usize, j: usize, k: usize| (i + (ni + 1) * (j + (nj + 1) * k)) as u32;
        let mut hexes = Vec::with_capacity(ni * nj * nk);
        for k in 0..nk {
            for j in 0..nj {
                for i in 0..ni {
                    hexes.push([
                        id(i, j, k),
                        id(i + 1, j, k),
                        id(i + 1, j + 1, k),
                        id(i, j + 1, k),
                        id(i, j, k + 1),
                        id(i + 1, j, k + 1),
                        id(i + 1, j + 1, k + 1),
                        id(i, j + 1, k + 1),
                    ]);
                }
            }
        }
        Grid {
            nodes,
            hexes,
            ni,
            nj,
            nk,
        }
    }

    /// A box [0, lx] x [0, ly] x [0, lz] of nx x ny x nz elements.
    pub fn block(n: [usize; 3], l: [f64; 3]) -> Self {
        let lin = |m: usize, len: f64| {
            (0..=m)
                .map(|i| len * i as f64 / m as f64)
                .collect::<Vec<_>>()
        };
        Self::tensor(
            &lin(n[0], l[0]),
            &lin(n[1], l[1]),
            &lin(n[2], l[2]),
            |a, b, c| [a, b, c],
        )
    }

    /// An annular sector in the x-z plane, `thickness` thick along -y: radii `r` (ascending),
    /// angles `theta` (rad, ascending) measured from +x towards +z.
    pub fn annulus(r: &[f64], theta: &[f64], thickness: f64) -> Self {
        Self::tensor(r, theta, &[0.0, thickness], |r, t, w| {
            [r * t.cos(), -w, r * t.sin()]
        })
    }

    /// Element index of cell (i, j, k).
    pub fn cell(&self, i: usize, j: usize, k: usize) -> usize {
        i + self.ni * (j + self.nj * k)
    }

    /// The boundary faces of a side with outward normals (the hexahedron faces S1..S6 of
    /// [`Hex8::FACES`] on the sides k min, k max, j min, i max, j max, i min).
    pub fn faces(&self, side: Side) -> Vec<Face> {
        let (ni, nj, nk) = (self.ni, self.nj, self.nk);
        let mut out = Vec::new();
        let (range, local): (Vec<(usize, usize, usize)>, [usize; 4]) = match side {
            Side::KMin => (
                (0..nj)
                    .flat_map(|j| (0..ni).map(move |i| (i, j, 0)))
                    .collect(),
                Hex8::FACES[0],
            ),
            Side::KMax => (
                (0..nj)
                    .flat_map(|j| (0..ni).map(move |i| (i, j, nk - 1)))
                    .collect(),
                Hex8::FACES[1],
            ),
            Side::JMin => (
                (0..nk)
                    .flat_map(|k| (0..ni).map(move |i| (i, 0, k)))
                    .collect(),
                Hex8::FACES[2],
            ),
            Side::IMax => (
                (0..nk)
                    .flat_map(|k| (0..nj).map(move |j| (ni - 1, j, k)))
                    .collect(),
                Hex8::FACES[3],
            ),
            Side::JMax => (
                (0..nk)
                    .flat_map(|k| (0..ni).map(move |i| (i, nj - 1, k)))
                    .collect(),
                Hex8::FACES[4],
            ),
            Side::IMin => (
                (0..nk)
                    .flat_map(|k| (0..nj).map(move |j| (0, j, k)))
                    .collect(),
                Hex8::FACES[5],
            ),
        };
        for (i, j, k) in range {
            let h = self.hexes[self.cell(i, j, k)];
            out.push(Face::Quad(local.map(|a| h[a])));
        }
        out
    }

    /// Node ids on a side.
    pub fn side_nodes(&self, side: Side) -> Vec<u32> {
        let mut ids: Vec<u32> = self
            .faces(side)
            .iter()
            .flat_map(|f| f.nodes().to_vec())
            .collect();
        ids.sort_unstable();
        ids.dedup();
        ids
    }
}

/// `n` intervals from `a` to `b` whose lengths grow geometrically by `ratio` (1 = uniform).
pub fn graded(a: f64, b: f64, n: usize, ratio: f64) -> Vec<f64> {
    let w: Vec<f64> = (0..n).map(|i| ratio.powi(i as i32)).collect();
    let total: f64 = w.iter().sum();
    let mut out = vec![a];
    let mut x = a;
    for wi in w {
        x += (b - a) * wi / total;
        out.push(x);
    }
    *out.last_mut().expect("n >= 0") = b;
    out
}
