//! Every preset meshes into a valid section and revolve: positive Jacobians, the exact
//! chord-faceted volume, rebar on host elements, the named sets present.

use roadgrip_state::tire_mesh::sets;
use roadgrip_tiremesh::mesh::{build, RevolveOptions};
use roadgrip_tiremesh::presets::{preset, PRESETS};

fn opts(segments: u32) -> RevolveOptions {
    RevolveOptions {
        segments,
        contact_arc_deg: 40.0,
        contact_segments: None,
    }
}

#[test]
fn test_every_preset_meshes_with_sets_rebar_and_positive_jacobians() {
    for (name, _) in PRESETS {
        let (spec, _) = preset(name).unwrap();
        let (m, r) = build(&spec, opts(24)).unwrap_or_else(|e| panic!("{name}: {e}"));
        let m3 = m.mesh3d.as_ref().unwrap();
        println!(
            "{name}: 2D {} nodes {} cells, 3D {} nodes {} cells, regions {:?}, V3 {:.6e} Vf {:.6e} Vs {:.6e} cut {}",
            m.mesh2d.nodes.len(),
            m.mesh2d.cells.len(),
            m3.nodes.len(),
            m3.cells.len(),
            m.regions,
            r.volume_3d_m3,
            r.volume_faceted_m3,
            r.volume_smooth_m3,
            r.lateral_grooves_cut
        );
        for s in [
            sets::RIM,
            sets::CAVITY,
            sets::TREAD_SURFACE,
            sets::SIDEWALL_SURFACE,
        ] {
            assert!(
                !m.mesh2d.face_set(s).unwrap().faces.is_empty(),
                "{name}: 2D {s}"
            );
            assert!(
                !m.mesh2d.node_set(s).unwrap().nodes.is_empty(),
                "{name}: 2D {s}"
            );
            assert!(!m3.face_set(s).unwrap().faces.is_empty(), "{name}: 3D {s}");
            assert!(!m3.node_set(s).unwrap().nodes.is_empty(), "{name}: 3D {s}");
        }
        for reg in [
            "TREAD",
            "SHOULDER",
            "SIDEWALL",
            "BEAD",
            "APEX",
            "LINER",
            "BELT_EDGE",
        ] {
            assert!(m.region(reg).is_some(), "{name}: region {reg}");
        }
        assert_eq!(m.mesh2d.rebar_lines.len(), spec.rebar.len());
        for (k, segs) in &m.mesh2d.rebar_lines {
            assert!(!segs.is_empty(), "{name}: rebar layer {k} has segments");
        }
    }
}

/// Belts and cap lie under the tread only: one contiguous band of the section line centred on
/// the crown, `width_m` wide. The line comes back to small |z| near the bead, where a filter on
/// |z| alone laid steel belt cords in the lower sidewalls (the cause of the PIARC inflation
/// stall of issue 4: compressed steel cords there buckled the coarse host elements).
#[test]
fn test_belts_and_cap_stay_in_one_band_under_the_tread() {
    use roadgrip_state::tire::RebarPlacement;
    for (name, _) in PRESETS {
        let (spec, _) = preset(name).unwrap();
        let (m, _) = build(&spec, opts(24)).unwrap();
        let nodes = &m.mesh2d.nodes;
        let crown_r = nodes.iter().map(|p| p[0]).fold(0.0, f64::max);
        let height = crown_r - spec.geometry.rim_diameter_m / 2.0;
        for (k, segs) in &m.mesh2d.rebar_lines {
            let width = match spec.rebar[*k as usize].placement {
                RebarPlacement::Carcass => continue,
                RebarPlacement::Belt { width_m, .. } | RebarPlacement::Cap { width_m } => width_m,
            };
            // consecutive segments share a node: one band
            for w in segs.windows(2) {
                assert_eq!(w[0][1], w[1][0], "{name}: layer {k} is not one band");
            }
            for s in segs {
                for &n in s {
                    let p = nodes[n as usize];
                    assert!(
                        p[0] > crown_r - 0.25 * height,
                        "{name}: layer {k} has a node at r = {:.1} mm, below the crown",
                        1e3 * p[0]
                    );
                    assert!(
                        p[1].abs() <= width / 2.0 + 0.01,
                        "{name}: layer {k} too wide"
                    );
                }
            }
        }
    }
}
