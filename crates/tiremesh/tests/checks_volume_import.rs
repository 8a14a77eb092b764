//! Mesh checks against results the mesher does not produce: the exact volume of the
//! chord-faceted revolution and its limit 2 pi integral(r dA) (Pappus), the volume of a
//! revolved rectangle in closed form, Jacobian refusal of inverted elements, the Abaqus
//! import (regions, surfaces, rebar, errors with file and line), deterministic output.

use roadgrip_state::tire_mesh::{sets, Cell2d, Mesh2d, TireMesh};
use roadgrip_tiremesh::checks::{check_jacobians_2d, faceted_volume, volume_3d};
use roadgrip_tiremesh::import::parse_inp;
use roadgrip_tiremesh::mesh::{build, revolve_section, RevolveOptions};
use roadgrip_tiremesh::presets::preset;
use roadgrip_tiremesh::revolve::{revolve, section_angles};
use std::f64::consts::TAU;

fn opts(segments: u32, arc: f64) -> RevolveOptions {
    RevolveOptions {
        segments,
        contact_arc_deg: arc,
        contact_segments: None,
    }
}

#[test]
fn test_volume_equals_chord_faceted_revolution_for_smooth_and_rib_presets() {
    for name in ["piarc-165r15", "astm-e524", "astm-e501"] {
        let (spec, _) = preset(name).unwrap();
        let (m, r) = build(&spec, opts(72, 40.0)).unwrap();
        let m3 = m.mesh3d.as_ref().unwrap();
        let v = volume_3d(m3);
        let vf = faceted_volume(&m.mesh2d, &m3.section_angles_rad);
        assert!(((v - vf) / vf).abs() < 1e-9, "{name}: {v} vs {vf}");
        assert_eq!(r.volume_3d_m3, v);
    }
}

#[test]
fn test_faceted_volume_tends_to_pappus_volume_as_segments_shrink() {
    let (spec, _) = preset("piarc-165r15").unwrap();
    let mut last = f64::INFINITY;
    for n in [16, 64, 256] {
        let (_, r) = build(&spec, opts(n, 360.0)).unwrap();
        let gap = (r.volume_smooth_m3 - r.volume_3d_m3) / r.volume_smooth_m3;
        // uniform segments: 1 - sin(d)/d ~ d^2/6
        let d = TAU / n as f64;
        assert!((gap - (1.0 - d.sin() / d)).abs() < 1e-12, "n = {n}: {gap}");
        assert!(gap > 0.0 && gap < last);
        last = gap;
    }
}

#[test]
fn test_revolved_rectangle_volume_is_closed_form_sin_sum_times_moment() {
    // Rectangle r in [1, 2], z in [0, 1]: integral(r dA) = 1.5; mixed quad + triangles.
    let mesh = Mesh2d {
        nodes: vec![[1.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0], [1.5, 0.5]],
        cells: vec![
            Cell2d::Tri([0, 1, 4]),
            Cell2d::Tri([1, 2, 4]),
            Cell2d::Tri([2, 3, 4]),
            Cell2d::Tri([3, 0, 4]),
        ],
        cell_region: vec![0; 4],
        ..Default::default()
    };
    check_jacobians_2d(&mesh).unwrap();
    let angles = section_angles(36, 60.0, None);
    let m3 = revolve(&mesh, &angles, |_, _| false);
    assert!(m3
        .cells
        .iter()
        .all(|c| matches!(c, roadgrip_state::tire_mesh::Cell3d::Wedge(_))));
    let w = roadgrip_tiremesh::checks::segment_widths(&angles);
    let exact = 1.5 * w.iter().map(|d| d.sin()).sum::<f64>();
    assert!(((volume_3d(&m3) - exact) / exact).abs() < 1e-12);
    roadgrip_tiremesh::checks::check_jacobians_3d(&m3).unwrap();
}

#[test]
fn test_inverted_element_is_refused_with_its_id() {
    let mesh = Mesh2d {
        nodes: vec![[1.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0]],
        cells: vec![Cell2d::Quad([0, 3, 2, 1])],
        cell_region: vec![0],
        ..Default::default()
    };
    let e = check_jacobians_2d(&mesh).unwrap_err().to_string();
    assert!(e.contains("[1]"), "{e}");
}

#[test]
fn test_contact_arc_is_fine_and_the_rest_coarse() {
    let a = section_angles(72, 40.0, None);
    assert_eq!(a.len(), 72);
    assert_eq!(a[0], 0.0);
    let w = roadgrip_tiremesh::checks::segment_widths(&a);
    assert!((w.iter().sum::<f64>() - TAU).abs() < 1e-12);
    let fine = 40f64.to_radians() / 24.0;
    assert!((w[0] - fine).abs() < 1e-12 && (w[71] - fine).abs() < 1e-12);
    assert!(w[36] > 4.0 * fine, "coarse at the top: {}", w[36]);
}

#[test]
fn test_explicit_contact_segments_set_the_fine_spacing() {
    let a = section_angles(48, 34.0, Some(28));
    let w = roadgrip_tiremesh::checks::segment_widths(&a);
    assert_eq!(a.len(), 48);
    assert!((w.iter().sum::<f64>() - TAU).abs() < 1e-12);
    let fine = 34f64.to_radians() / 28.0;
    let n_fine = w.iter().filter(|&&d| (d - fine).abs() < 1e-12).count();
    assert_eq!(n_fine, 28, "{w:?}");
    // the default rule at the same density puts 2 round(3 x 48 x 34 / 720) = 14 there
    let d = roadgrip_tiremesh::checks::segment_widths(&section_angles(48, 34.0, None));
    assert!((d[0] - 34f64.to_radians() / 14.0).abs() < 1e-12);
}

#[test]
fn test_contact_segments_that_leave_no_coarse_ones_are_refused() {
    let (mut spec, _) = preset("piarc-165r15").unwrap();
    spec.mesh.segments = 48;
    for bad in [1, 7, 48, 47] {
        spec.mesh.contact_segments = Some(bad);
        let e = spec.validate("piarc").unwrap_err().to_string();
        assert!(e.contains("mesh.contact_segments"), "{bad}: {e}");
    }
    spec.mesh.contact_segments = Some(46);
    spec.validate("piarc").unwrap();
}

const ANNULUS: &str = "** a small annulus: 3 x 2 CAX4 plus one CAX3, a rebar line
*Node
1, 0.25, -0.01
2, 0.25, 0.0
3, 0.25, 0.01
4, 0.27, -0.01
5, 0.27, 0.0
6, 0.27, 0.01
7, 0.29, -0.01
8, 0.29, 0.0
9, 0.29,
 0.01
10, 0.30, 0.0
*element, type=CAX4, elset=Tread
1, 1, 4, 5, 2
2, 2, 5, 6, 3
3, 4, 7, 8, 5
4, 5, 8, 9, 6
*ELEMENT, TYPE=CAX3, ELSET=cap_rubber
5, 7, 10, 8
*ELSET, ELSET=_CAV
1, 2
*SURFACE, NAME=cavity, TYPE=ELEMENT
_CAV, S4
*NSET, NSET=RIM
1, 4, 7
*ELEMENT, TYPE=SFMGA1, ELSET=BELTS
20, 4, 5
21, 5, 6
*SURFACE SECTION, ELSET=BELTS
*REBAR LAYER
BELT1, 0.2e-6, 1.14e-3, 0.0, STEEL, 21.0
*MATERIAL, NAME=steel
*ELASTIC
1.72e11, 0.3
*DENSITY
6500.
";

#[test]
fn test_import_reads_regions_surfaces_node_sets_and_rebar() {
    let m: TireMesh = parse_inp("annulus.inp", ANNULUS).unwrap();
    assert_eq!(
        m.regions,
        vec!["Tread".to_string(), "cap_rubber".to_string()]
    );
    assert_eq!(m.mesh2d.cells.len(), 5);
    assert_eq!(
        m.mesh2d.face_set(sets::CAVITY).unwrap().faces,
        vec![(0, 4), (1, 4)]
    );
    assert_eq!(
        m.mesh2d.node_set(sets::CAVITY).unwrap().nodes,
        vec![0, 1, 2]
    );
    // RIM given by nodes: the boundary faces between them.
    assert_eq!(
        m.mesh2d.face_set(sets::RIM).unwrap().faces,
        vec![(0, 1), (2, 1)]
    );
    assert_eq!(m.rebar.len(), 1);
    assert_eq!(m.rebar[0].material.youngs_modulus_pa, 1.72e11);
    assert_eq!(m.mesh2d.rebar_lines[0].1, vec![[3, 4], [4, 5]]);
    let mut m = m;
    let r = revolve_section(&mut m, opts(12, 360.0)).unwrap();
    let exact = faceted_volume(&m.mesh2d, &m.mesh3d.as_ref().unwrap().section_angles_rad);
    assert!(((r.volume_3d_m3 - exact) / exact).abs() < 1e-9);
}

#[test]
fn test_import_errors_name_file_and_line() {
    let bad = ANNULUS.replace("5, 7, 10, 8", "5, 7, 11, 8");
    let e = parse_inp("m.inp", &bad).unwrap_err().to_string();
    assert!(e.starts_with("m.inp:") && e.contains("node 11"), "{e}");
    let bad = ANNULUS.replace("1, 1, 4, 5, 2", "1, 1, 2, 5, 4");
    let e = parse_inp("m.inp", &bad).unwrap_err().to_string();
    assert!(e.contains("inverted") && e.contains("[1]"), "{e}");
    let bad = ANNULUS.replace(
        "*REBAR LAYER\nBELT1, 0.2e-6, 1.14e-3, 0.0, STEEL, 21.0\n",
        "",
    );
    let e = parse_inp("m.inp", &bad).unwrap_err().to_string();
    assert!(e.contains("REBAR LAYER"), "{e}");
    let bad = ANNULUS.replace("type=CAX4", "type=CPS4");
    let e = parse_inp("m.inp", &bad).unwrap_err().to_string();
    assert!(e.starts_with("m.inp:14:") && e.contains("CPS4"), "{e}");
}

#[test]
fn test_output_files_are_byte_identical_on_rerun() {
    use roadgrip_tiremesh::cli::{run, Args};
    let dirs: Vec<_> = (0..2)
        .map(|k| std::env::temp_dir().join(format!("roadgrip-det-{}-{k}", std::process::id())))
        .collect();
    for d in &dirs {
        run(&Args {
            command: None,
            spec: None,
            preset: Some("passenger-185-60r15".into()),
            groove_depth: None,
            segments: Some(24),
            contact_arc: None,
            material: None,
            inflation: None,
            out: Some(d.clone()),
        })
        .unwrap();
    }
    for f in ["tire2d.vtu", "tire3d.vtu", "tire2d.inp", "tire3d.inp"] {
        let a = std::fs::read(dirs[0].join(f)).unwrap();
        let b = std::fs::read(dirs[1].join(f)).unwrap();
        assert!(a == b, "{f} differs between runs");
    }
    // summary.csv: every row but the wall time.
    let rows = |d: &std::path::Path| -> Vec<String> {
        std::fs::read_to_string(d.join("summary.csv"))
            .unwrap()
            .lines()
            .filter(|l| !l.starts_with("wall_time"))
            .map(str::to_string)
            .collect()
    };
    assert_eq!(rows(&dirs[0]), rows(&dirs[1]));
    // The state differs only in its provenance (start time, wall time).
    let strip = |p: &std::path::Path| {
        let t = std::fs::read_to_string(p).unwrap();
        t[t.find("payload:").unwrap()..].to_string()
    };
    assert!(strip(&dirs[0].join("tire_mesh.ron")) == strip(&dirs[1].join("tire_mesh.ron")));
    for d in dirs {
        let _ = std::fs::remove_dir_all(d);
    }
}
