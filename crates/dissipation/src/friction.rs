//! The frictional heat of the contact patch on the tread of the thermal section. Each contact
//! node of the rolling state dissipates mu p |v_slip| over its area (W; thesis eq. 4.23's work
//! rate). Summed round the circumference, the nodes of one section node of the rolling mesh
//! (found from the undeformed position, (r, z) = (sqrt(x^2 + z^2), y)) heat that node's strip
//! of the tread: the halves of its two tread edges, in proportion to their lengths. Each half
//! edge passes its power to the thermal section's tread faces in proportion to their overlap in
//! the axial coordinate z (the two sections trace one tread line), or to the nearest face where
//! it is about radial (a shoulder's flank). A face's flux is its power over its revolved area,
//! q_s = P / (2 pi L (r_1 + r_2) / 2): the revolution average of the patch's heat, kept exactly.
//!
//! Tire and road share it (Blok's partition): two bodies brought into sliding contact for a
//! short time take heat in proportion to their thermal effusivities e = sqrt(k rho c), so the
//! tire takes e_tire / (e_tire + e_road) and the road the rest.

use crate::stage::Error;
use roadgrip_fem::section::locate::segment_distance;
use roadgrip_state::heat_source::FaceFlux;
use roadgrip_state::rolling::ContactNode;
use roadgrip_state::tire_mesh::{sets, Mesh2d, TireMesh};

/// Thermal effusivity sqrt(k rho c), W s^0.5 / (m^2 K), of conductivity k (W/(m K)), density
/// rho (kg/m^3) and specific heat c (J/(kg K)).
pub fn effusivity(k: f64, rho: f64, c: f64) -> f64 {
    (k * rho * c).sqrt()
}

/// The tread rubber's effusivity: k 0.28 W/(m K), rho 1150 kg/m^3, c 1900 J/(kg K), the tread
/// compound of `data/thermal/materials.ron` (the thermal stage's).
pub fn tread_rubber_effusivity() -> f64 {
    effusivity(0.28, 1150.0, 1900.0)
}

/// A dense asphalt concrete's effusivity: k 1.2 W/(m K), rho 2350 kg/m^3, c 920 J/(kg K),
/// representative values (measured ones span about 0.8-2 W/(m K)); a run with measured values
/// of its road gives them instead.
pub fn asphalt_effusivity() -> f64 {
    effusivity(1.2, 2350.0, 920.0)
}

/// The share of the frictional heat that enters the tire, e_tire / (e_tire + e_road).
pub fn tire_share(tire_effusivity: f64, road_effusivity: f64) -> f64 {
    tire_effusivity / (tire_effusivity + road_effusivity)
}

/// The frictional heat on the tread faces.
#[derive(Debug, Clone, PartialEq)]
pub struct TreadHeat {
    /// Flux into the tire per tread face, W/m^2.
    pub faces: Vec<FaceFlux>,
    /// Power into the tire, W.
    pub tire_w: f64,
    /// Power of the whole patch (tire and road), W.
    pub patch_w: f64,
    /// Lateral position z of each face's midpoint, m (for the profile).
    pub face_z_m: Vec<f64>,
}

/// The segments (node pairs) of the tread line of `m`; `context` names the mesh.
fn tread_edges(m: &Mesh2d, context: &str) -> Result<Vec<[u32; 2]>, Error> {
    let tread = m.face_set(sets::TREAD_SURFACE).ok_or_else(|| {
        Error::Input(format!(
            "{context}: the section has no {} face set to put the frictional heat on",
            sets::TREAD_SURFACE
        ))
    })?;
    if tread.faces.is_empty() {
        return Err(Error::Input(format!(
            "{context}: the {} face set is empty",
            sets::TREAD_SURFACE
        )));
    }
    Ok(tread
        .faces
        .iter()
        .map(|&(c, f)| m.edge_nodes(c, f))
        .collect())
}

/// Half edges that project onto the axis over less than this share of their length are radial:
/// their power goes to the nearest face.
const RADIAL: f64 = 0.1;

/// Put the frictional power of `contact` (nodes of `rolling_mesh`) on the tread faces of
/// `section`, the tire taking `share` of it; the contexts name the two meshes.
pub fn tread_heat(
    contact: &[ContactNode],
    rolling_mesh: &TireMesh,
    section: &Mesh2d,
    share: f64,
    context: [&str; 2],
) -> Result<TreadHeat, Error> {
    let source = &rolling_mesh.mesh2d;
    let src_edges = tread_edges(source, context[0])?;
    let target_faces = &section
        .face_set(sets::TREAD_SURFACE)
        .map_or(&[][..], |s| &s.faces[..]);
    let ends: Vec<[[f64; 2]; 2]> = tread_edges(section, context[1])?
        .iter()
        .map(|e| e.map(|n| section.nodes[n as usize]))
        .collect();
    let nodes3d = rolling_mesh
        .mesh3d
        .as_ref()
        .map_or(&[][..], |m| &m.nodes[..]);
    // the power of each tread node of the rolling section, summed round the circumference
    let mut tread_nodes: Vec<u32> = src_edges.iter().flatten().copied().collect();
    tread_nodes.sort_unstable();
    tread_nodes.dedup();
    let mut node_w = vec![0.0; source.nodes.len()];
    let mut patch_w = 0.0;
    for (i, n) in contact.iter().enumerate() {
        let p = nodes3d.get(n.node as usize).ok_or_else(|| {
            Error::Input(format!(
                "{}: contact[{i}].node {} is not a node of the rolling mesh ({} nodes)",
                context[0],
                n.node,
                nodes3d.len()
            ))
        })?;
        let x = [p[0].hypot(p[2]), p[1]];
        let nearest = tread_nodes
            .iter()
            .map(|&k| {
                let q = source.nodes[k as usize];
                ((q[0] - x[0]).hypot(q[1] - x[1]), k)
            })
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .map(|(_, k)| k as usize)
            .expect("the tread has nodes");
        node_w[nearest] += n.friction_power_w;
        patch_w += n.friction_power_w;
    }
    // each node's strip: the halves of its tread edges
    let mut strip = vec![0.0; source.nodes.len()];
    let half = |e: &[u32; 2], k: usize| -> [[f64; 2]; 2] {
        let (a, b) = (source.nodes[e[k] as usize], source.nodes[e[1 - k] as usize]);
        [a, [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])]]
    };
    let length = |h: &[[f64; 2]; 2]| (h[1][0] - h[0][0]).hypot(h[1][1] - h[0][1]);
    for e in &src_edges {
        for k in 0..2 {
            strip[e[k] as usize] += length(&half(e, k));
        }
    }
    let mut power = vec![0.0; ends.len()];
    for e in &src_edges {
        for k in 0..2 {
            let n = e[k] as usize;
            if node_w[n] == 0.0 {
                continue;
            }
            let h = half(e, k);
            let w = node_w[n] * length(&h) / strip[n];
            let (z0, z1) = (h[0][1].min(h[1][1]), h[0][1].max(h[1][1]));
            let overlap: Vec<f64> = ends
                .iter()
                .map(|f| {
                    let (a, b) = (f[0][1].min(f[1][1]), f[0][1].max(f[1][1]));
                    (z1.min(b) - z0.max(a)).max(0.0)
                })
                .collect();
            let total: f64 = overlap.iter().sum();
            if total > RADIAL * length(&h) {
                for (p, o) in power.iter_mut().zip(&overlap) {
                    *p += w * o / total;
                }
            } else {
                let mid = h[1];
                let nearest = ends
                    .iter()
                    .enumerate()
                    .map(|(k, f)| (segment_distance(mid, f[0], f[1]), k))
                    .min_by(|a, b| a.0.total_cmp(&b.0))
                    .map(|(_, k)| k)
                    .expect("the tread has faces");
                power[nearest] += w;
            }
        }
    }
    let faces = target_faces
        .iter()
        .zip(&ends)
        .zip(&power)
        .map(|((&(cell, face), e), &p)| {
            let length = (e[1][0] - e[0][0]).hypot(e[1][1] - e[0][1]);
            let area = std::f64::consts::PI * length * (e[0][0] + e[1][0]);
            FaceFlux {
                cell,
                face,
                flux_w_m2: share * p / area,
            }
        })
        .collect();
    Ok(TreadHeat {
        faces,
        tire_w: share * patch_w,
        patch_w,
        face_z_m: ends.iter().map(|e| 0.5 * (e[0][1] + e[1][1])).collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use roadgrip_state::tire_mesh::{Cell2d, FaceSet};

    #[test]
    fn the_partition_follows_the_effusivities() {
        assert!((tire_share(1.0, 1.0) - 0.5).abs() < 1e-15);
        let s = tire_share(tread_rubber_effusivity(), asphalt_effusivity());
        // rubber conducts and stores less heat than asphalt: the road takes the larger part
        assert!(s > 0.25 && s < 0.4, "{s}");
    }

    /// A strip of `n` quads across the tread at r 0.29-0.30 m, z from -0.01 to 0.01 m; the
    /// outer edges (S3, at r = 0.3) are the tread.
    fn strip(n: usize) -> Mesh2d {
        let mut nodes = Vec::new();
        for i in 0..=n {
            let z = -0.01 + 0.02 * i as f64 / n as f64;
            nodes.push([0.29, z]);
            nodes.push([0.30, z]);
        }
        let cells: Vec<Cell2d> = (0..n as u32)
            .map(|i| Cell2d::Quad([2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1]))
            .collect();
        Mesh2d {
            nodes,
            cell_region: vec![0; n],
            face_sets: vec![FaceSet {
                name: sets::TREAD_SURFACE.into(),
                faces: (0..n as u32).map(|c| (c, 3)).collect(),
            }],
            cells,
            ..Default::default()
        }
    }

    #[test]
    fn test_the_frictional_heat_on_the_tread_keeps_the_patch_total() {
        // the rolling section: 2 tread edges (3 nodes at z = -10, 0, 10 mm); its 3D nodes are
        // the section's at the bottom of the tire (x = 0, z = -r)
        let section = strip(2);
        let rolling = TireMesh {
            name: "t".into(),
            regions: vec!["TREAD".into()],
            rebar: vec![],
            mesh3d: Some(roadgrip_state::tire_mesh::Mesh3d {
                nodes: section.nodes.iter().map(|p| [0.0, p[1], -p[0]]).collect(),
                ..Default::default()
            }),
            mesh2d: section,
        };
        let node = |n: u32, w: f64| ContactNode {
            node: n,
            position_m: [0.0; 3],
            pressure_pa: 2e5,
            shear_pa: [0.0; 2],
            slip_velocity_m_s: [0.0; 2],
            sticking: false,
            friction_power_w: w,
        };
        // 4 W at the middle tread node (z = 0): its strip is z in [-5, 5] mm
        let contact = [node(3, 3.0), node(3, 1.0)];
        let target = strip(8);
        let h = tread_heat(&contact, &rolling, &target, 0.5, ["r", "t"]).unwrap();
        assert_eq!(h.patch_w, 4.0);
        assert!((h.tire_w - 2.0).abs() < 1e-12);
        let face_area = std::f64::consts::TAU * 0.3 * 0.0025;
        let heat: Vec<f64> = h.faces.iter().map(|f| f.flux_w_m2 * face_area).collect();
        assert!((heat.iter().sum::<f64>() - 2.0).abs() < 1e-12, "{heat:?}");
        // the strip covers the four middle faces of 2.5 mm evenly, and nothing else
        for (k, q) in heat.iter().enumerate() {
            let expect = if (2..6).contains(&k) { 0.5 } else { 0.0 };
            assert!((q - expect).abs() < 1e-12, "face {k}: {q}");
        }
    }
}
