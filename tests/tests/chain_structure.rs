//! tire-static in the chain: a small tire mesh written as a state file, run through the
//! structure stage via files, and its footprint state read back as the next stages would.

use roadgrip_mechanics::toy::ToyTire;
use roadgrip_state::footprint::Footprint;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::summary::Summary;
use roadgrip_state::{read_document, write_document, Document, RunOutcome};
use roadgrip_structure::cli::{run, Args, CaseArgs, RunArgs};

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
    let mesh_path = dir.join("tire_mesh.ron");
    write_document(
        &mesh_path,
        &Document::new(
            ToyTire {
                n_theta: 24,
                ..ToyTire::default()
            }
            .mesh(),
            ProvenanceBuilder::new("test", "0").finish(RunOutcome::Completed),
        ),
    )
    .unwrap();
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
