//! tire-static in the chain: a small tire mesh written as a state file, run through the
//! structure stage via files, and its footprint state read back as the next stages would.

use roadgrip_mechanics::toy::ToyTire;
use roadgrip_state::footprint::Footprint;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::summary::Summary;
use roadgrip_state::{read_document, write_document, Document, RunOutcome};
use roadgrip_structure::cli::{run, Args, CaseArgs, RunArgs};

/// The toy tire with `n_theta` segments written as a `tire-mesh` state into `dir`.
fn toy_mesh(dir: &std::path::Path, n_theta: usize) -> std::path::PathBuf {
    let mesh_path = dir.join("tire_mesh.ron");
    write_document(
        &mesh_path,
        &Document::new(
            ToyTire {
                n_theta,
                ..ToyTire::default()
            }
            .mesh(),
            ProvenanceBuilder::new("test", "0").finish(RunOutcome::Completed),
        ),
    )
    .unwrap();
    mesh_path
}

#[test]
fn test_chain_structure_toy_tire_footprint_state_reads_back() {
    let dir = roadgrip_chain_tests::scratch("structure");
    let mesh = ToyTire {
        n_theta: 36,
        ..ToyTire::default()
    }
    .mesh();
    let mesh_path = dir.join("tire_mesh.ron");
    write_document(
        &mesh_path,
        &Document::new(
            mesh.clone(),
            ProvenanceBuilder::new("test", "0").finish(RunOutcome::Completed),
        ),
    )
    .unwrap();
    let out = dir.join("tire-static");
    let mut case = CaseArgs::for_mesh(mesh_path, out.clone());
    case.pressure = "150kPa".into();
    let args = Args {
        command: None,
        run: RunArgs {
            case,
            loads: "150,300N".into(),
        },
    };
    let summary = run(&args).unwrap();
    let doc = read_document::<Footprint>(&out.join("footprint.ron")).unwrap();
    assert_eq!(doc.provenance.outcome, RunOutcome::Completed);
    let f = doc.payload;
    f.validate("footprint.ron").unwrap();
    assert_eq!(f.load_deflection.len(), 2);
    assert_eq!(
        f.deformed_nodes_m.len(),
        mesh.mesh3d.as_ref().unwrap().nodes.len()
    );
    assert!(f.result.area_m2 > 0.0 && f.result.deflection_m > f.load_deflection[0].deflection_m);
    // the outer surface for the hydro stage: closed around the tread, outward, non-empty
    assert!(!f.outer_surface.triangles.is_empty());
    let csv = std::fs::read_to_string(out.join("footprints.csv")).unwrap();
    assert!(csv.starts_with(
        "load_n,length_mm,width_mm,area_m2,mean_pressure_pa,peak_pressure_pa,deflection_mm"
    ));
    let s = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    assert!(s.contains("footprint_length"));
    assert!(summary.get("deflection").is_some());
    assert!(out.join("tire_static.vtu").exists());
    let _ = Summary::new();
}

#[test]
fn test_chain_structure_preset_without_mesher_fails_clearly() {
    let dir = roadgrip_chain_tests::scratch("structure-nomesher");
    let mut case = CaseArgs::for_mesh(dir.join("none.ron"), dir.clone());
    case.mesh = None;
    case.preset = Some("piarc-165r15".into());
    let args = Args {
        command: None,
        run: RunArgs {
            case,
            loads: "4000N".into(),
        },
    };
    let e = run(&args).unwrap_err().to_string();
    assert!(e.contains("--preset needs the mesher"), "{e}");
}

#[test]
fn test_chain_structure_refuses_impossible_loads_and_pressure() {
    let dir = roadgrip_chain_tests::scratch("structure-bad");
    let case = CaseArgs::for_mesh(dir.join("none.ron"), dir.clone());
    let args = Args {
        command: None,
        run: RunArgs {
            case: case.clone(),
            loads: "2000,1000N".into(),
        },
    };
    let e = run(&args).unwrap_err().to_string();
    assert!(e.contains("--loads") && e.contains("ascending"), "{e}");
    let mut bad = case;
    bad.pressure = "-5kPa".into();
    let args = Args {
        command: None,
        run: RunArgs {
            case: bad,
            loads: "1000N".into(),
        },
    };
    let e = run(&args).unwrap_err().to_string();
    assert!(e.contains("--pressure"), "{e}");
}

/// The command line only parses into the stage's `Config`: `--pressure 150kPa --loads
/// 150,300N` and the typed call with 150e3 Pa and [150, 300] N (as the chain makes it) give
/// the same footprint state.
#[test]
fn test_the_command_line_and_the_typed_config_give_the_same_footprint() {
    use roadgrip_structure::stage::{Case, Config, TireSource};
    let dir = roadgrip_chain_tests::scratch("structure-typed");
    let mesh_path = toy_mesh(&dir, 24);
    let mut case = CaseArgs::for_mesh(mesh_path.clone(), dir.join("cli"));
    case.pressure = "150kPa".into();
    case.quiet = true;
    run(&Args {
        command: None,
        run: RunArgs {
            case,
            loads: "150,300N".into(),
        },
    })
    .unwrap();
    let mut case = Case::new(TireSource::Mesh(mesh_path));
    case.pressure_pa = 150e3;
    case.quiet = true;
    let cfg = Config {
        case,
        loads_n: vec![150.0, 300.0],
    };
    roadgrip_structure::stage::run(&cfg, &dir.join("config"), None).unwrap();
    let read = |d: &str| {
        read_document::<Footprint>(&dir.join(d).join("footprint.ron"))
            .unwrap()
            .payload
    };
    let (a, b) = (read("cli"), read("config"));
    assert_eq!(a.deformed_nodes_m, b.deformed_nodes_m);
    assert_eq!(a.result, b.result);
    // the typed call refuses what the command line refuses, naming the flag
    let mut bad = cfg.clone();
    bad.loads_n = vec![300.0, 150.0];
    let e = roadgrip_structure::stage::run(&bad, &dir.join("bad"), None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("--loads") && e.contains("ascending"), "{e}");
    assert!(!dir.join("bad").exists());
}

/// One tire, one footprint (issue 13): a static print's rubber is its compound's relaxed
/// modulus g_inf, whichever path gives it. A tire without a material file (the spec's or the
/// default rubber, both g_inf of thesis Table 2.1) and the same tire with prony-fit's
/// material of the embedded rheometer set (as `roadgrip run` chains it), at 20 C and at 60 C,
/// print the same to 0.2 % (the fit's g_inf is within 0.1 % of the table's); before the rule,
/// the material path used G(120 s, 20 C) = 1.9 MPa (the PIARC print 6 % shorter).
#[test]
fn test_one_tire_prints_one_footprint_with_or_without_its_material() {
    use roadgrip_state::material::TABLE_2_1_G_INF_PA;
    use roadgrip_structure::stage::{Case, Config, TireSource, DEFAULT_RUBBER};
    let dir = roadgrip_chain_tests::scratch("structure-one-rule");
    // the preset's and the default rubber are Table 2.1's g_inf
    let (spec, _) = roadgrip_tiremesh::presets::preset("piarc-165r15").unwrap();
    assert_eq!(spec.rubber.shear_modulus_pa, TABLE_2_1_G_INF_PA);
    assert_eq!(DEFAULT_RUBBER.0, TABLE_2_1_G_INF_PA);
    let material = roadgrip_chain_tests::embedded_material(&dir.join("prony-fit"));
    let mesh_path = toy_mesh(&dir, 24);
    let print = |name: &str, material: Option<&std::path::Path>, temperature_c: f64| {
        let mut case = Case::new(TireSource::Mesh(mesh_path.clone()));
        case.pressure_pa = 150e3;
        case.material = material.map(|p| p.to_path_buf());
        case.temperature_c = temperature_c;
        case.quiet = true;
        let cfg = Config {
            case,
            loads_n: vec![300.0],
        };
        let out = dir.join(name);
        roadgrip_structure::stage::run(&cfg, &out, None).unwrap();
        read_document::<Footprint>(&out.join("footprint.ron"))
            .unwrap()
            .payload
    };
    let bare = print("bare", None, 20.0);
    let g_inf = read_document::<roadgrip_state::material::Material>(&material)
        .unwrap()
        .payload
        .g_inf_pa;
    assert_eq!(bare.rubber_shear_modulus_pa, TABLE_2_1_G_INF_PA);
    for (name, t) in [("material-20c", 20.0), ("material-60c", 60.0)] {
        let f = print(name, Some(&material), t);
        assert_eq!(f.rubber_shear_modulus_pa, g_inf, "{name}");
        assert_eq!(f.temperature_c, t, "{name}");
        for (what, a, b) in [
            (
                "deflection",
                f.result.deflection_m,
                bare.result.deflection_m,
            ),
            ("area", f.result.area_m2, bare.result.area_m2),
            ("length", f.result.length_m, bare.result.length_m),
        ] {
            assert!(
                (a / b - 1.0).abs() < 2e-3,
                "{name}: {what} {a} with the material, {b} without"
            );
        }
    }
}
