//! The transient run's mesh: the steady state carried onto a revolve that is fine over the arc
//! the tire turns through.
//!
//! The steady mesh is fine only over the contact arc, because there the material flows
//! through a mesh that stays put. In the explicit run the mesh turns with the material, so the
//! fine arc leaves the patch after a few degrees of roll and coarse segments roll into it.
//! Material at section angle theta_0 at the start (flowing towards decreasing theta) is at
//! theta_0 - omega t, so everything that passes through the patch during a run that turns by
//! Delta = omega T started in [from, to + Delta], [from, to] the steady mesh's fine arc. The
//! section is revolved again, fine at the steady spacing d over that arc
//! ([`roadgrip_tiremesh::revolve::refined_angles`]: its planes from + j d are the steady mesh's
//! own over the patch), with as many coarse segments as the steady mesh has over the rest.
//!
//! The steady state is carried over ring by ring: each section node's deformed positions,
//! rotated back to the plane theta = 0, l_k = R(-theta_k) x_k, are interpolated linearly in
//! theta between the bracketing steady planes and turned to the new plane,
//! x(theta) = R(theta) l(theta), R the rotation about the axle (exact for an axisymmetric
//! state, the steady one itself on the planes the two meshes share: every fine plane of the
//! graded revolve is a steady one, the whole patch included). The contact tractions
//! (x, y), road-plane vectors of the axle frame, are interpolated between the same nodes (zero
//! where the steady node was off the road); the
//! velocities and the rubber's history follow from the positions ([`super::start`]).

use roadgrip_state::rolling::ContactNode;
use roadgrip_state::tire_mesh::TireMesh;
use roadgrip_tiremesh::revolve::{refined_angles, revolve};
use std::f64::consts::TAU;

/// The steady state on the transient mesh.
#[derive(Debug, Clone)]
pub struct Remeshed {
    pub mesh: TireMesh,
    /// Deformed positions of the new mesh's nodes, m.
    pub x: Vec<[f64; 3]>,
    /// Tangential tractions (x, y) on the tire at the new tread nodes, Pa.
    pub tractions: Vec<(u32, [f64; 2])>,
    /// Start of the fine arc, rad (negative: behind theta = 0).
    pub fine_from: f64,
    /// End of the fine arc, rad.
    pub fine_to: f64,
    /// Spacing of the planes over the fine arc, rad.
    pub d_fine: f64,
}

/// Why the steady mesh is kept.
#[derive(Debug, Clone, PartialEq)]
pub enum Keep {
    /// Its fine arc already holds everything that passes through the patch.
    Covered,
    /// It cannot be revolved again (cells cut by lateral grooves, or no 3D mesh).
    NotRevolvable(String),
}

/// The fine arc of the planes `angles` (ascending over [0, 2 pi)): the contiguous segments
/// around theta = 0 as wide as the one that starts at theta = 0 (to 1e-6 of it), as (from, to,
/// spacing), rad; the spacing is the arc over its segments.
pub fn fine_arc(angles: &[f64]) -> (f64, f64, f64) {
    let n = angles.len();
    let width = |k: usize| (angles[(k + 1) % n] - angles[k]).rem_euclid(TAU);
    // the segment holding theta = 0 (the plane at 0 starts it)
    let start = angles.iter().rposition(|&t| t <= 1e-12).unwrap_or(n - 1);
    let d0 = width(start);
    let fine = |k: usize| (width(k) - d0).abs() <= 1e-6 * d0;
    let (mut lo, mut hi) = (start, start);
    let mut count = 1;
    while count < n && fine((lo + n - 1) % n) {
        lo = (lo + n - 1) % n;
        count += 1;
    }
    while count < n && fine((hi + 1) % n) {
        hi = (hi + 1) % n;
        count += 1;
    }
    let signed = |t: f64| if t > TAU / 2.0 { t - TAU } else { t };
    let from = signed(angles[lo]);
    let arc: f64 = (lo..lo + count).map(|k| width(k % n)).sum();
    (from, from + arc, arc / count as f64)
}

/// Carry the steady state (`x`: deformed nodes of `mesh`; `contact`: its print) onto a
/// revolve fine over the steady fine arc extended by `turn_rad` upstream, or say why the
/// steady mesh is kept.
pub fn resegment(
    mesh: &TireMesh,
    x: &[[f64; 3]],
    contact: &[ContactNode],
    turn_rad: f64,
) -> Result<Remeshed, Keep> {
    let m3 = mesh
        .mesh3d
        .as_ref()
        .ok_or_else(|| Keep::NotRevolvable("the mesh has no 3D revolve".into()))?;
    let angles = &m3.section_angles_rad;
    let (n2, k3) = (mesh.mesh2d.nodes.len(), angles.len());
    let (from, to, d) = fine_arc(angles);
    let needed = to + turn_rad;
    if to - from >= TAU - 1e-9 || needed <= to + 0.5 * d {
        return Err(Keep::Covered);
    }
    if m3.cells.len() != k3 * mesh.mesh2d.cells.len() || m3.nodes.len() != k3 * n2 {
        return Err(Keep::NotRevolvable(
            "cells are cut from its revolve (lateral grooves): the planes carry the pattern".into(),
        ));
    }
    let n_fine_old = ((to - from) / d).round() as usize;
    let n_coarse = k3.saturating_sub(n_fine_old);
    let new_angles = refined_angles(from, needed.min(from + TAU), d, n_coarse);
    let m3_new = revolve(&mesh.mesh2d, &new_angles, |_, _| false);
    let k_new = new_angles.len();
    debug_assert_eq!(
        m3_new.nodes.len(),
        k_new * n2,
        "an uncut revolve keeps every node"
    );
    // each new plane's bracket among the steady planes and its weight
    let bracket = |theta: f64| -> (usize, usize, f64) {
        let k = angles.partition_point(|&t| t <= theta + 1e-12);
        let lo = (k + k3 - 1) % k3;
        let hi = k % k3;
        let span = (angles[hi] - angles[lo]).rem_euclid(TAU);
        // the signed offset from the lower plane: a plane shared with the steady mesh may
        // come out a rounding below it
        let offset = (theta - angles[lo] + TAU / 2.0).rem_euclid(TAU) - TAU / 2.0;
        let w = if span > 0.0 {
            (offset / span).clamp(0.0, 1.0)
        } else {
            0.0
        };
        // a shared plane takes its steady node as it is
        let w = if w < 1e-9 {
            0.0
        } else if w > 1.0 - 1e-9 {
            1.0
        } else {
            w
        };
        (lo, hi, w)
    };
    let back = |p: &[f64; 3], theta: f64| rotate(p, -theta);
    let mut x_new = vec![[0.0; 3]; k_new * n2];
    let mut brackets = Vec::with_capacity(k_new);
    for (k, &theta) in new_angles.iter().enumerate() {
        let (lo, hi, w) = bracket(theta);
        brackets.push((lo, hi, w));
        for s in 0..n2 {
            let a = back(&x[lo * n2 + s], angles[lo]);
            let b = back(&x[hi * n2 + s], angles[hi]);
            let l: [f64; 3] = std::array::from_fn(|c| (1.0 - w) * a[c] + w * b[c]);
            x_new[k * n2 + s] = rotate(&l, theta);
        }
    }
    // tractions: zero at the steady nodes off the road
    let mut shear = vec![[0.0; 2]; k3 * n2];
    for c in contact {
        if let Some(v) = shear.get_mut(c.node as usize) {
            *v = c.shear_pa;
        }
    }
    let mut tractions = Vec::new();
    for (k, &(lo, hi, w)) in brackets.iter().enumerate() {
        for s in 0..n2 {
            let (a, b) = (shear[lo * n2 + s], shear[hi * n2 + s]);
            // the road-plane traction (x, y) of the axle frame: no turn with the plane
            let t = [(1.0 - w) * a[0] + w * b[0], (1.0 - w) * a[1] + w * b[1]];
            if t != [0.0; 2] {
                tractions.push(((k * n2 + s) as u32, t));
            }
        }
    }
    Ok(Remeshed {
        mesh: TireMesh {
            name: mesh.name.clone(),
            regions: mesh.regions.clone(),
            rebar: mesh.rebar.clone(),
            mesh2d: mesh.mesh2d.clone(),
            mesh3d: Some(m3_new),
        },
        x: x_new,
        tractions,
        fine_from: from,
        fine_to: needed.min(from + TAU),
        d_fine: d,
    })
}

/// `p` turned by `theta` about the axle (+y), the rotation that takes the section plane
/// theta = 0 to the plane theta (x = r sin theta, z = -r cos theta).
fn rotate(p: &[f64; 3], theta: f64) -> [f64; 3] {
    let (s, c) = theta.sin_cos();
    [c * p[0] - s * p[2], p[1], s * p[0] + c * p[2]]
}

#[cfg(test)]
mod tests {
    use super::*;
    use roadgrip_mechanics::toy::ToyTire;
    use roadgrip_tiremesh::revolve::section_angles;

    const DEG: f64 = std::f64::consts::PI / 180.0;

    /// The toy tire revolved like the structure stage's meshes: 24 planes, 8 fine over 40 deg.
    fn graded_toy() -> TireMesh {
        let mut mesh = ToyTire::default().mesh();
        mesh.mesh3d = Some(revolve(
            &mesh.mesh2d,
            &section_angles(24, 40.0, Some(8)),
            |_, _| false,
        ));
        mesh
    }

    /// A deformed state of `mesh`: every section node moved by (0.01 r + 1 mm radially,
    /// 0.5 mm axially) in its plane, plus `wave` x 1 mm cos(theta) radially.
    fn deformed(mesh: &TireMesh, wave: f64) -> Vec<[f64; 3]> {
        let m3 = mesh.mesh3d.as_ref().unwrap();
        let n2 = mesh.mesh2d.nodes.len();
        let mut x = Vec::new();
        for &theta in &m3.section_angles_rad {
            for p in &mesh.mesh2d.nodes {
                let r = p[0] * 1.01 + 1e-3 + wave * 1e-3 * theta.cos();
                x.push(rotate(&[0.0, p[1] + 5e-4, -r], theta));
            }
        }
        assert_eq!(x.len(), m3.section_angles_rad.len() * n2);
        x
    }

    #[test]
    fn test_the_fine_arc_of_a_graded_revolve_is_the_contact_arc() {
        // the default PIARC revolve, and a fine one whose first coarse segment is only 1 %
        // wider than the fine ones (3 N arc / 360 = 240 fine segments of 1/6 deg)
        for (n, fine) in [(48, Some(16)), (720, None)] {
            let (from, to, d) = fine_arc(&section_angles(n, 40.0, fine));
            assert!((from + 20.0 * DEG).abs() < 1e-12, "{n}: {}", from / DEG);
            assert!((to - 20.0 * DEG).abs() < 1e-12, "{n}: {}", to / DEG);
            let n_fine = fine.map_or(240, |k| k as usize);
            assert!((d - 40.0 * DEG / n_fine as f64).abs() < 1e-14, "{n}");
        }
        // a uniform revolve is fine all round
        let (from, to, _) = fine_arc(&section_angles(36, 360.0, Some(36)));
        assert!((to - from - TAU).abs() < 1e-12);
    }

    #[test]
    fn test_refined_angles_are_fine_over_the_arc_and_grow_outside_it() {
        let d = 2.5 * DEG;
        let a = refined_angles(-20.0 * DEG, 61.0 * DEG, d, 32);
        assert!(a.windows(2).all(|w| w[0] < w[1]) && a[0] >= 0.0 && a[a.len() - 1] < TAU);
        // 33 fine segments (ceil(81 / 2.5)) and the 32 coarse ones
        assert_eq!(a.len(), 33 + 32);
        for j in 0..=33 {
            let t = (-20.0 * DEG + j as f64 * d).rem_euclid(TAU);
            assert!(
                a.iter().any(|&p| (p - t).abs() < 1e-12),
                "fine plane {j} missing"
            );
        }
        let w = roadgrip_tiremesh::checks::segment_widths(&a);
        assert!((w.iter().sum::<f64>() - TAU).abs() < 1e-12);
        let coarse: Vec<f64> = w.iter().copied().filter(|&x| x > 1.0001 * d).collect();
        assert_eq!(coarse.len(), 32);
        // growing from both ends of the coarse stretch towards its middle
        assert!(coarse[..16].windows(2).all(|p| p[1] > p[0]), "{coarse:?}");
        assert!(coarse[16..].windows(2).all(|p| p[1] < p[0]), "{coarse:?}");
        assert!(coarse.iter().all(|&x| x < 20.0 * DEG), "{coarse:?}");
    }

    #[test]
    fn test_an_axisymmetric_state_carries_over_exactly_and_any_state_on_the_shared_planes() {
        let mesh = graded_toy();
        let old = mesh.mesh3d.as_ref().unwrap();
        let n2 = mesh.mesh2d.nodes.len();
        // a traction at the steady plane at 20 deg (index 4), the first of the coarse ones
        let contact = vec![ContactNode {
            node: 4 * n2 as u32,
            position_m: [0.0; 3],
            pressure_pa: 1e5,
            shear_pa: [-3e4, 1e3],
            slip_velocity_m_s: [0.0; 2],
            sticking: false,
            friction_power_w: 0.0,
        }];
        let next = old.section_angles_rad[5];
        let turn = 50.0 * DEG;
        for wave in [0.0, 1.0] {
            let x = deformed(&mesh, wave);
            let r = resegment(&mesh, &x, &contact, turn).expect("revolved again");
            let m3 = r.mesh.mesh3d.as_ref().unwrap();
            assert_eq!(m3.nodes.len(), m3.section_angles_rad.len() * n2);
            assert!((r.fine_to - 70.0 * DEG).abs() < 1e-12);
            let exact = deformed(&r.mesh, wave);
            let mut worst: f64 = 0.0;
            for (k, &theta) in m3.section_angles_rad.iter().enumerate() {
                let shared = old
                    .section_angles_rad
                    .iter()
                    .any(|&t| (t - theta).abs() < 1e-9);
                for s in 0..n2 {
                    let i = k * n2 + s;
                    let e = (0..3)
                        .map(|c| (r.x[i][c] - exact[i][c]).abs())
                        .fold(0.0, f64::max);
                    if wave == 0.0 || shared {
                        assert!(e < 1e-12, "plane {k} node {s}: {e:e} m");
                    }
                    worst = worst.max(e);
                }
            }
            if wave > 0.0 {
                // between the steady planes, the linear rule's error on the 1 mm cos(theta)
                // wave: at most h^2 / 8 max|f''| = h^2 / 8 x 1 mm over the widest segment h
                let h = roadgrip_tiremesh::checks::segment_widths(&old.section_angles_rad)
                    .into_iter()
                    .fold(0.0, f64::max);
                let bound = h * h / 8.0 * 1e-3;
                assert!(
                    worst > 1e-9 && worst <= 1.01 * bound,
                    "{worst:e} against {bound:e}"
                );
            }
            // the traction on its own plane, and on the new plane at 25 deg by the linear rule
            let at = |theta: f64| {
                let k = m3
                    .section_angles_rad
                    .iter()
                    .position(|&t| (t - theta).abs() < 1e-9)
                    .unwrap();
                r.tractions
                    .iter()
                    .find(|(n, _)| *n as usize == k * n2)
                    .map_or([0.0; 2], |t| t.1)
            };
            assert_eq!(at(20.0 * DEG), [-3e4, 1e3]);
            let w = 5.0 * DEG / (next - 20.0 * DEG);
            assert!((at(25.0 * DEG)[0] + (1.0 - w) * 3e4).abs() < 1e-6);
            assert_eq!(at(15.0 * DEG), [0.0; 2]);
            let between = m3
                .section_angles_rad
                .iter()
                .filter(|&&t| t > 20.0 * DEG + 1e-9 && t < next - 1e-9)
                .count();
            assert!(between >= 1);
            assert_eq!(r.tractions.len(), 1 + between);
        }
        assert_eq!(
            resegment(&mesh, &deformed(&mesh, 0.0), &contact, 0.0).unwrap_err(),
            Keep::Covered
        );
    }
}
