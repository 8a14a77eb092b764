//! `tire-mesh import` of the stage's own `tire2d.inp`: the section comes back with its cords.

use roadgrip_tiremesh::export_inp::{inp_2d, Rubber};
use roadgrip_tiremesh::import::parse_inp;
use roadgrip_tiremesh::mesh::{build, RevolveOptions};
use roadgrip_tiremesh::presets::preset;

#[test]
fn test_import_of_the_exported_section_keeps_all_four_cord_layers() {
    let (spec, _) = preset("piarc-165r15").unwrap();
    let opts = RevolveOptions {
        segments: 12,
        contact_arc_deg: 360.0,
        contact_segments: None,
    };
    let (m, _) = build(&spec, opts).unwrap();
    assert_eq!(m.rebar.len(), 4, "the PIARC tire has four cord layers");
    let text = inp_2d(&m, &Rubber::from_defaults(&spec.rubber), None);
    let back = parse_inp("tire2d.inp", &text).unwrap();
    assert_eq!(
        back.rebar, m.rebar,
        "layers with their constants, bit for bit"
    );
    assert_eq!(back.mesh2d.rebar_lines, m.mesh2d.rebar_lines);
    // Nodes are written with 13 significant digits: within 1e-13 m of 0.3 m.
    assert_eq!(back.mesh2d.nodes.len(), m.mesh2d.nodes.len());
    let worst = back
        .mesh2d
        .nodes
        .iter()
        .zip(&m.mesh2d.nodes)
        .map(|(a, b)| (a[0] - b[0]).abs().max((a[1] - b[1]).abs()))
        .fold(0.0, f64::max);
    assert!(worst < 1e-13, "nodes moved by {worst} m");
    assert!(
        !back
            .mesh2d
            .node_sets
            .iter()
            .any(|s| s.name.starts_with("REBAR_")),
        "the rebar node sets are read as rebar, not as boundary sets"
    );
}

#[test]
fn test_import_of_a_nan_node_is_refused_with_its_line() {
    let (spec, _) = preset("piarc-165r15").unwrap();
    let opts = RevolveOptions {
        segments: 12,
        contact_arc_deg: 360.0,
        contact_segments: None,
    };
    let (m, _) = build(&spec, opts).unwrap();
    let text = inp_2d(&m, &Rubber::from_defaults(&spec.rubber), None);
    let start = text.find("*NODE").unwrap();
    let line_start = start + text[start..].find('\n').unwrap() + 1;
    let line_end = line_start + text[line_start..].find('\n').unwrap();
    let bad = format!("{}1, NaN, 0.0{}", &text[..line_start], &text[line_end..]);
    let line_no = text[..line_start].lines().count() + 1;
    let e = parse_inp("bad.inp", &bad).unwrap_err().to_string();
    assert!(
        e.starts_with(&format!("bad.inp:{line_no}:")) && e.contains("finite"),
        "{e}"
    );
}
