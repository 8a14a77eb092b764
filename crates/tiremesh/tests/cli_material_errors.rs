//! The command line: a `material` state sets the rubber of the .inp files (neo-Hookean from
//! G_0 = g_inf + sum g_k, thesis Table 2.1); impossible specifications and wrong usage give
//! clear errors before any file is written.

use roadgrip_state::material::Material;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::{write_document, Document, RunOutcome};
use roadgrip_tiremesh::cli::{run, Args};
use std::path::PathBuf;

fn args(out: PathBuf) -> Args {
    Args {
        command: None,
        spec: None,
        preset: Some("piarc-165r15".into()),
        groove_depth: None,
        segments: Some(16),
        contact_arc: None,
        material: None,
        inflation: None,
        out: Some(out),
    }
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("roadgrip-tm-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn test_material_state_sets_neo_hookean_c10_from_g0_of_table_2_1() {
    let dir = scratch("material");
    // Thesis Table 2.1: g_inf 1.17 MPa and four Prony terms; G_0 = 10.198692 MPa.
    let m = Material::table_2_1(4);
    let mp = dir.join("material.ron");
    write_document(
        &mp,
        &Document::new(
            m,
            ProvenanceBuilder::new("t", "0").finish(RunOutcome::Completed),
        ),
    )
    .unwrap();
    let mut a = args(dir.join("out"));
    a.material = Some(mp);
    a.inflation = Some("200kPa".into());
    run(&a).unwrap();
    let inp = std::fs::read_to_string(dir.join("out/tire2d.inp")).unwrap();
    let c10 = 10_198_692.0 / 2.0;
    let line = inp
        .lines()
        .skip_while(|l| !l.starts_with("*HYPERELASTIC"))
        .nth(1)
        .unwrap();
    let got: f64 = line.split(',').next().unwrap().trim().parse().unwrap();
    assert!((got - c10).abs() / c10 < 1e-9, "C10 {got} vs {c10}");
    assert!(inp.contains("*DLOAD") && inp.contains(", P4, 200000"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn test_impossible_specs_and_usage_are_refused_before_writing() {
    let dir = scratch("errors");
    // A spec whose maximum-width height cannot be reached by the shoulder.
    let text = roadgrip_tiremesh::presets::PRESETS[0].1.replace(
        "max_width_height_ratio: 0.5",
        "max_width_height_ratio: 0.89",
    );
    let spec = dir.join("tall.ron");
    std::fs::write(&spec, text).unwrap();
    let mut a = args(dir.join("o1"));
    a.preset = None;
    a.spec = Some(spec);
    let e = run(&a).unwrap_err().to_string();
    assert!(
        e.contains("piarc-165r15") && e.contains("max_width_height_ratio"),
        "{e}"
    );
    assert!(!dir.join("o1/tire_mesh.ron").exists());
    // Negative thickness in a spec file: file and field named.
    let text = roadgrip_tiremesh::presets::PRESETS[0]
        .1
        .replace("liner_thickness_m: 0.0015", "liner_thickness_m: -0.0015");
    let spec = dir.join("neg.ron");
    std::fs::write(&spec, text).unwrap();
    a.spec = Some(spec);
    let e = run(&a).unwrap_err().to_string();
    assert!(
        e.contains("neg.ron") && e.contains("geometry.liner_thickness_m"),
        "{e}"
    );
    // Groove depth on a smooth tire; both a preset and a file; no output directory.
    let mut b = args(dir.join("o2"));
    b.groove_depth = Some("5mm".into());
    assert!(run(&b).unwrap_err().to_string().contains("no grooves"));
    let mut c = args(dir.join("o3"));
    c.spec = Some("x.ron".into());
    assert!(run(&c).unwrap_err().to_string().contains("either --preset"));
    let mut d = args(dir.join("o4"));
    d.out = None;
    assert!(run(&d).unwrap_err().to_string().contains("--out"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn test_negative_inflation_is_refused_before_any_file_is_written() {
    let dir = scratch("inflation");
    for p in ["-5kPa", "1e30Pa", "200"] {
        let mut a = args(dir.join("out"));
        a.inflation = Some(p.into());
        let e = run(&a).unwrap_err().to_string();
        assert!(
            e.contains("--inflation") && e.contains("2000000"),
            "{p}: {e}"
        );
        assert!(
            !dir.join("out").join("tire_mesh.ron").exists(),
            "{p}: nothing written"
        );
    }
}

/// The command line only parses into the stage's `Config`: a worn E501 with `--groove-depth
/// 5mm --segments 16` and the typed call with 0.005 m and 16 segments (as the chain makes it)
/// write the same mesh.
#[test]
fn test_the_command_line_and_the_typed_config_write_the_same_mesh() {
    use roadgrip_state::read_document;
    use roadgrip_state::tire_mesh::TireMesh;
    use roadgrip_tiremesh::stage::{self, Config, Source};
    let dir = scratch("typed");
    let mut a = args(dir.join("cli"));
    a.preset = Some("astm-e501".into());
    a.groove_depth = Some("5mm".into());
    run(&a).unwrap();
    let mut cfg = Config::new(Source::Preset("astm-e501".into()));
    cfg.groove_depth_m = Some(0.005);
    cfg.segments = Some(16);
    stage::run(&cfg, &dir.join("config")).unwrap();
    let read = |d: &str| {
        read_document::<TireMesh>(&dir.join(d).join("tire_mesh.ron"))
            .unwrap()
            .payload
    };
    assert_eq!(read("cli"), read("config"));
    let _ = std::fs::remove_dir_all(&dir);
}
