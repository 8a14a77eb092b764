//! The 3D tire: the cross-section revolved about the axle (thesis 3.3.2). A section cell
//! revolved between two planes becomes a hex8 (quad) or wedge6 (triangle) with straight
//! edges; rebar segments become 4-node membranes on the shared nodes; lateral grooves remove
//! the tread cells of their angular pitch; named face and node sets carry over.
//!
//! Coordinates (see `roadgrip_state::tire_mesh`): x = r sin(theta), y = z, z = -r cos(theta),
//! theta = 0 at the road. (r, z, theta) is right-handed (det = r), so a section cell with
//! positive Jacobian in (r, z) gives a hex (nodes 1-4 at theta_k, 5-8 at theta_k+1) with
//! positive Jacobian; a 2D edge S_f becomes the hex/wedge face S_(f+2).

use roadgrip_fem::shape::{Hex8, Wedge6};
use roadgrip_state::tire_mesh::{Cell2d, Cell3d, FaceSet, Mesh2d, Mesh3d, NodeSet};
use std::collections::HashMap;
use std::f64::consts::TAU;

/// Plane angles over [0, 2 pi): `segments` segments, the fine ones uniform over the contact
/// arc (centred on theta = 0), the coarse ones growing geometrically towards theta = pi.
///
/// Rule: n_fine = `contact_segments` if given, else the even number nearest to 3 N arc / 360
/// (three times the uniform density in the arc), at least 2; if that leaves fewer than 2
/// coarse segments, or the coarse segments would be finer than the fine ones, the spacing is
/// uniform.
pub fn section_angles(
    segments: u32,
    contact_arc_deg: f64,
    contact_segments: Option<u32>,
) -> Vec<f64> {
    let n = segments as usize;
    let arc = contact_arc_deg.to_radians().min(TAU);
    let uniform = || {
        (0..n)
            .map(|k| TAU * k as f64 / n as f64)
            .collect::<Vec<f64>>()
    };
    let n_fine = match contact_segments {
        Some(k) => k as usize,
        None => ((3.0 * n as f64 * arc / TAU / 2.0).round() as usize * 2).max(2),
    };
    if n_fine + 2 > n {
        return uniform();
    }
    let d_fine = arc / n_fine as f64;
    let n_coarse = n - n_fine;
    let rest = TAU - arc;
    let Some(coarse) = coarse_sizes(d_fine, n_coarse, rest) else {
        return uniform();
    };
    let mut angles = Vec::with_capacity(n);
    for k in 0..n_fine / 2 {
        angles.push(d_fine * k as f64);
    }
    let mut t = arc / 2.0;
    for d in coarse {
        angles.push(t);
        t += d;
    }
    for k in 0..n_fine / 2 {
        angles.push(TAU - arc / 2.0 + d_fine * k as f64);
    }
    angles
}

/// Sizes of `n_coarse` segments filling `rest` (rad) next to segments of `d_fine`:
/// d_fine q^min(m+1, n_coarse-m), m = 0..n_coarse-1, growing geometrically from both ends of
/// the stretch towards its middle, q > 1 solved so that they sum to `rest`. `None` when the
/// stretch is too short for segments coarser than the fine ones.
fn coarse_sizes(d_fine: f64, n_coarse: usize, rest: f64) -> Option<Vec<f64>> {
    if n_coarse == 0 || rest / n_coarse as f64 <= d_fine {
        return None;
    }
    let sizes = |q: f64| -> Vec<f64> {
        (0..n_coarse)
            .map(|m| d_fine * q.powi((m + 1).min(n_coarse - m) as i32))
            .collect()
    };
    let (mut lo, mut hi) = (1.0, 2.0);
    while sizes(hi).iter().sum::<f64>() < rest {
        hi *= 2.0;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if sizes(mid).iter().sum::<f64>() < rest {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let coarse = sizes(0.5 * (lo + hi));
    let scale = rest / coarse.iter().sum::<f64>();
    Some(coarse.into_iter().map(|d| d * scale).collect())
}

/// Plane angles over [0, 2 pi), ascending, fine over the arc from `from` to `to` (rad,
/// `from` < `to`, either side of theta = 0 allowed): planes at from + j d_fine up to the
/// first at or beyond `to` (n_fine segments), then `n_coarse` segments growing geometrically
/// towards the middle of the rest of the turn (the rule of `coarse_sizes`): n_fine + n_coarse
/// planes. Uniform at d_fine (rounded to fill the turn) when the rest is too short to be
/// coarser. A transient run's mesh: the material that
/// will pass through the contact patch while the tire turns is fine where the steady mesh
/// had only the patch fine.
pub fn refined_angles(from: f64, to: f64, d_fine: f64, n_coarse: usize) -> Vec<f64> {
    let n_fine = ((to - from) / d_fine - 1e-9).ceil().max(1.0) as usize;
    let rest = TAU - n_fine as f64 * d_fine;
    let mut angles: Vec<f64> = match coarse_sizes(d_fine, n_coarse, rest) {
        Some(coarse) => {
            let mut a: Vec<f64> = (0..=n_fine).map(|j| from + j as f64 * d_fine).collect();
            let mut t = from + n_fine as f64 * d_fine;
            for d in &coarse[..coarse.len() - 1] {
                t += d;
                a.push(t);
            }
            a
        }
        None => {
            let n = (TAU / d_fine).round().max(3.0) as usize;
            (0..n).map(|j| from + TAU * j as f64 / n as f64).collect()
        }
    };
    for a in &mut angles {
        *a = a.rem_euclid(TAU);
        // a plane a rounding off theta = 0 (either side) is the plane at 0
        if *a < 1e-12 || TAU - *a < 1e-12 {
            *a = 0.0;
        }
    }
    angles.sort_by(f64::total_cmp);
    angles
}

/// Add planes at the edges of `count` lateral grooves of half-angle `half` centred at
/// theta_g = (g + 1/2) 2 pi / count. An edge within 0.3 of the local spacing of a plane not
/// yet moved takes that plane; otherwise a plane is inserted. Returns the angles and, per
/// segment, whether it lies inside a groove.
pub fn with_lateral_grooves(angles: &[f64], count: u32, half: f64) -> (Vec<f64>, Vec<bool>) {
    let mut a: Vec<(f64, bool)> = angles.iter().map(|&t| (t, false)).collect();
    let pitch = TAU / count as f64;
    let centres: Vec<f64> = (0..count).map(|g| (g as f64 + 0.5) * pitch).collect();
    for &c in &centres {
        for e in [c - half, c + half] {
            let e = e.rem_euclid(TAU);
            let k = a.partition_point(|p| p.0 < e);
            let n = a.len();
            let (prev, next) = ((k + n - 1) % n, k % n);
            let gap = (a[next].0 - a[prev].0).rem_euclid(TAU);
            let dp = (e - a[prev].0).rem_euclid(TAU);
            let dn = (a[next].0 - e).rem_euclid(TAU);
            if dp < 0.3 * gap && !a[prev].1 {
                a[prev] = (e, true);
            } else if dn < 0.3 * gap && !a[next].1 {
                a[next] = (e, true);
            } else {
                a.insert(k, (e, true));
            }
        }
    }
    let out: Vec<f64> = a.iter().map(|p| p.0).collect();
    let widths = crate::checks::segment_widths(&out);
    let inside = out
        .iter()
        .zip(&widths)
        .map(|(&t, &d)| {
            let m = t + 0.5 * d;
            centres
                .iter()
                .any(|&c| ((m - c + TAU / 2.0).rem_euclid(TAU) - TAU / 2.0).abs() < half)
        })
        .collect();
    (out, inside)
}

/// Nodes of face `f` (1-based, Abaqus S1..S6 of C3D8, S1..S5 of C3D6) of a 3D cell.
pub fn face_nodes(c: &Cell3d, f: u8) -> Vec<u32> {
    let f = f as usize - 1;
    match c {
        Cell3d::Hex(h) => Hex8::FACES[f].iter().map(|&k| h[k]).collect(),
        Cell3d::Wedge(w) if f < 2 => Wedge6::TRI_FACES[f].iter().map(|&k| w[k]).collect(),
        Cell3d::Wedge(w) => Wedge6::QUAD_FACES[f - 2].iter().map(|&k| w[k]).collect(),
    }
}

/// Revolve `m` through the planes `angles`; `removed(cell, segment)` cuts cells (lateral
/// grooves); their exposed faces join `TREAD_SURFACE`.
pub fn revolve(m: &Mesh2d, angles: &[f64], removed: impl Fn(usize, usize) -> bool) -> Mesh3d {
    let n2 = m.nodes.len();
    let c2 = m.cells.len();
    let k3 = angles.len();
    let raw = |n: u32, k: usize| (k % k3) * n2 + n as usize;
    let mut cell_id = vec![u32::MAX; k3 * c2];
    let mut cells = Vec::with_capacity(k3 * c2);
    let mut cell_region = Vec::with_capacity(k3 * c2);
    for k in 0..k3 {
        for (c, cell) in m.cells.iter().enumerate() {
            if removed(c, k) {
                continue;
            }
            cell_id[k * c2 + c] = cells.len() as u32;
            cells.push(match cell {
                Cell2d::Quad(q) => Cell3d::Hex([
                    raw(q[0], k) as u32,
                    raw(q[1], k) as u32,
                    raw(q[2], k) as u32,
                    raw(q[3], k) as u32,
                    raw(q[0], k + 1) as u32,
                    raw(q[1], k + 1) as u32,
                    raw(q[2], k + 1) as u32,
                    raw(q[3], k + 1) as u32,
                ]),
                Cell2d::Tri(t) => Cell3d::Wedge([
                    raw(t[0], k) as u32,
                    raw(t[1], k) as u32,
                    raw(t[2], k) as u32,
                    raw(t[0], k + 1) as u32,
                    raw(t[1], k + 1) as u32,
                    raw(t[2], k + 1) as u32,
                ]),
            });
            cell_region.push(m.cell_region[c]);
        }
    }
    // Compact the nodes to those of live cells.
    let mut new_id = vec![u32::MAX; n2 * k3];
    for c in &cells {
        let ids: &[u32] = match c {
            Cell3d::Hex(h) => h,
            Cell3d::Wedge(w) => w,
        };
        for &n in ids {
            new_id[n as usize] = 0;
        }
    }
    let mut nodes = Vec::with_capacity(n2 * k3);
    for (k, &theta) in angles.iter().enumerate() {
        let (s, co) = theta.sin_cos();
        for (n, p) in m.nodes.iter().enumerate() {
            let i = k * n2 + n;
            if new_id[i] == 0 {
                new_id[i] = nodes.len() as u32;
                nodes.push([p[0] * s, p[1], -p[0] * co]);
            }
        }
    }
    for c in &mut cells {
        let ids: &mut [u32] = match c {
            Cell3d::Hex(h) => h,
            Cell3d::Wedge(w) => w,
        };
        for n in ids {
            *n = new_id[*n as usize];
        }
    }
    let node3 = |n: u32, k: usize| new_id[raw(n, k)];

    // Face sets: 2D faces revolved, plus the walls and bottoms of lateral grooves.
    let mut face_sets: Vec<FaceSet> = m
        .face_sets
        .iter()
        .map(|s| {
            let mut faces = Vec::with_capacity(s.faces.len() * k3);
            for k in 0..k3 {
                for &(c, f) in &s.faces {
                    let id = cell_id[k * c2 + c as usize];
                    if id != u32::MAX {
                        faces.push((id, f + 2));
                    }
                }
            }
            FaceSet {
                name: s.name.clone(),
                faces,
            }
        })
        .collect();
    let mut exposed = Vec::new();
    if cell_id.contains(&u32::MAX) {
        let mut edge_owner: HashMap<(u32, u32), Vec<(u32, u8)>> = HashMap::new();
        for c in 0..c2 as u32 {
            let nf = if matches!(m.cells[c as usize], Cell2d::Quad(_)) {
                4
            } else {
                3
            };
            for f in 1..=nf {
                let [a, b] = m.edge_nodes(c, f);
                edge_owner
                    .entry((a.min(b), a.max(b)))
                    .or_default()
                    .push((c, f));
            }
        }
        for k in 0..k3 {
            for c in 0..c2 {
                if cell_id[k * c2 + c] != u32::MAX {
                    continue;
                }
                let prev = cell_id[((k + k3 - 1) % k3) * c2 + c];
                if prev != u32::MAX {
                    exposed.push((prev, 2u8));
                }
                let next = cell_id[((k + 1) % k3) * c2 + c];
                if next != u32::MAX {
                    exposed.push((next, 1u8));
                }
                let nf = if matches!(m.cells[c], Cell2d::Quad(_)) {
                    4
                } else {
                    3
                };
                for f in 1..=nf {
                    let [a, b] = m.edge_nodes(c as u32, f);
                    for &(o, of) in &edge_owner[&(a.min(b), a.max(b))] {
                        let id = cell_id[k * c2 + o as usize];
                        if o as usize != c && id != u32::MAX {
                            exposed.push((id, of + 2));
                        }
                    }
                }
            }
        }
    }
    if let Some(t) = face_sets
        .iter_mut()
        .find(|s| s.name == roadgrip_state::tire_mesh::sets::TREAD_SURFACE)
    {
        t.faces.extend(exposed);
    }
    for s in &mut face_sets {
        s.faces.sort_unstable();
        s.faces.dedup();
    }
    let node_sets = face_sets
        .iter()
        .map(|s| {
            let mut nodes: Vec<u32> = s
                .faces
                .iter()
                .flat_map(|&(c, f)| face_nodes(&cells[c as usize], f))
                .collect();
            nodes.sort_unstable();
            nodes.dedup();
            NodeSet {
                name: s.name.clone(),
                nodes,
            }
        })
        .collect();
    let rebar_membranes = m
        .rebar_lines
        .iter()
        .map(|(layer, segs)| {
            let mut quads = Vec::with_capacity(segs.len() * k3);
            for k in 0..k3 {
                for s in segs {
                    quads.push([
                        node3(s[0], k),
                        node3(s[1], k),
                        node3(s[1], k + 1),
                        node3(s[0], k + 1),
                    ]);
                }
            }
            (*layer, quads)
        })
        .collect();
    Mesh3d {
        nodes,
        cells,
        cell_region,
        rebar_membranes,
        section_angles_rad: angles.to_vec(),
        node_sets,
        face_sets,
    }
}
