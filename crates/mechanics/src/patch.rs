//! The contact patch as a Fuji-film print would show it.
//!
//! The gap g = z - z_road of the deformed tread is interpolated linearly over the tread faces
//! (each quad split into two triangles) and sampled on a raster of the road plane; the patch is
//! where g < 0 (the penalty pressure p = k (-g) > 0 there), the area is its raster area and
//! the print image its pressure. Length (along x, the rolling direction) and width (along y,
//! the axle) are the extents of the patch with its edges placed between the nodes
//! ([`crate::contact_edge`]): the touching nodes alone step the length by two node spacings
//! at a time (28 mm on the PIARC preset).

use crate::model::Face;
use crate::tire::TireModel;
use roadgrip_state::footprint::PressureImage;

/// Raster cell of the pressure print, m.
pub const CELL_M: f64 = 1.0e-3;

/// A print of the contact patch.
#[derive(Debug, Clone, PartialEq)]
pub struct Patch {
    pub image: PressureImage,
    pub length_m: f64,
    pub width_m: f64,
    pub area_m2: f64,
}

/// Measure the contact patch of the tread faces at displacements `u` against the road at
/// height `z_road` with penalty `k` (Pa/m).
pub fn measure(tm: &TireModel, u: &[f64], z_road: f64, k: f64) -> Patch {
    let m = &tm.model;
    let pos = |n: u32| {
        let p = m.nodes[n as usize];
        let i = 3 * n as usize;
        [p[0] + u[i], p[1] + u[i + 1], p[2] + u[i + 2]]
    };
    let mut tris: Vec<[[f64; 3]; 3]> = Vec::new();
    for f in &tm.tread_faces {
        let ids: Vec<[f64; 3]> = f.nodes().iter().map(|&n| pos(n)).collect();
        let list: Vec<[usize; 3]> = match f {
            Face::Quad(_) => vec![[0, 1, 2], [0, 2, 3]],
            Face::Tri(_) => vec![[0, 1, 2]],
        };
        for t in list {
            let p = [ids[t[0]], ids[t[1]], ids[t[2]]];
            if p.iter().any(|q| q[2] < z_road) {
                tris.push(p);
            }
        }
    }
    if tris.is_empty() {
        return Patch {
            image: PressureImage {
                nx: 0,
                ny: 0,
                origin_m: [0.0, 0.0],
                cell_m: CELL_M,
                pressure_pa: vec![],
            },
            length_m: 0.0,
            width_m: 0.0,
            area_m2: 0.0,
        };
    }
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for t in &tris {
        for p in t {
            for c in 0..2 {
                lo[c] = lo[c].min(p[c]);
                hi[c] = hi[c].max(p[c]);
            }
        }
    }
    let pad = 5.0 * CELL_M;
    let origin = [lo[0] - pad, lo[1] - pad];
    let nx = ((hi[0] - lo[0] + 2.0 * pad) / CELL_M).ceil() as usize;
    let ny = ((hi[1] - lo[1] + 2.0 * pad) / CELL_M).ceil() as usize;
    let mut pr = vec![0.0f64; nx * ny];
    for t in &tris {
        let (x0, y0) = (t[0][0], t[0][1]);
        let (ax, ay) = (t[1][0] - x0, t[1][1] - y0);
        let (bx, by) = (t[2][0] - x0, t[2][1] - y0);
        let det = ax * by - ay * bx;
        if det.abs() < 1e-18 {
            continue; // a face seen edge-on from the road
        }
        let i0 = ((t.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min) - origin[0]) / CELL_M)
            .floor()
            .max(0.0) as usize;
        let i1 = (((t.iter().map(|p| p[0]).fold(f64::NEG_INFINITY, f64::max) - origin[0]) / CELL_M)
            .ceil() as usize)
            .min(nx);
        let j0 = ((t.iter().map(|p| p[1]).fold(f64::INFINITY, f64::min) - origin[1]) / CELL_M)
            .floor()
            .max(0.0) as usize;
        let j1 = (((t.iter().map(|p| p[1]).fold(f64::NEG_INFINITY, f64::max) - origin[1]) / CELL_M)
            .ceil() as usize)
            .min(ny);
        for j in j0..j1 {
            for i in i0..i1 {
                let cx = origin[0] + (i as f64 + 0.5) * CELL_M - x0;
                let cy = origin[1] + (j as f64 + 0.5) * CELL_M - y0;
                let s = (cx * by - cy * bx) / det;
                let r = (ax * cy - ay * cx) / det;
                if s < -1e-12 || r < -1e-12 || s + r > 1.0 + 1e-12 {
                    continue;
                }
                let z = t[0][2] + s * (t[1][2] - t[0][2]) + r * (t[2][2] - t[0][2]);
                let p = k * (z_road - z);
                if p > pr[i + nx * j] {
                    pr[i + nx * j] = p;
                }
            }
        }
    }
    let cells = pr.iter().filter(|&&p| p > 0.0).count();
    let (length, width) = match edge_extent(tm, u, z_road) {
        Some([lo, hi]) if cells > 0 => (hi[0] - lo[0], hi[1] - lo[1]),
        _ => (0.0, 0.0),
    };
    Patch {
        image: PressureImage {
            nx,
            ny,
            origin_m: origin,
            cell_m: CELL_M,
            pressure_pa: pr,
        },
        length_m: length,
        width_m: width,
        area_m2: cells as f64 * CELL_M * CELL_M,
    }
}

/// The patch extent of [`crate::contact_edge::patch_extent`] on the deformed tread faces.
fn edge_extent(tm: &TireModel, u: &[f64], z_road: f64) -> Option<[[f64; 2]; 2]> {
    let mut local = std::collections::HashMap::new();
    let (mut xy, mut gap) = (Vec::new(), Vec::new());
    let mut edges = Vec::new();
    for f in &tm.tread_faces {
        let ids: Vec<u32> = f
            .nodes()
            .iter()
            .map(|&n| {
                *local.entry(n).or_insert_with(|| {
                    let (p, i) = (tm.model.nodes[n as usize], 3 * n as usize);
                    xy.push([p[0] + u[i], p[1] + u[i + 1]]);
                    gap.push(p[2] + u[i + 2] - z_road);
                    xy.len() as u32 - 1
                })
            })
            .collect();
        for (k, &a) in ids.iter().enumerate() {
            let b = ids[(k + 1) % ids.len()];
            edges.push([a.min(b), a.max(b)]);
        }
    }
    // each edge once, in a deterministic order of the neighbours
    edges.sort_unstable();
    edges.dedup();
    crate::contact_edge::patch_extent(&xy, &gap, &edges)
}
