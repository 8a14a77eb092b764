//! The thermal stage chained through its state files: a cross-section mesh written as a
//! tire-mesh state (made in code), tire-heat run from that file (steady, and a warm-up /
//! cool-down transient), and temperature.ron read back as the next stage would.

use roadgrip_state::operating::Operating;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::temperature::{Analysis, Temperature};
use roadgrip_state::{read_document, write_document, Document, RunOutcome};
use roadgrip_thermal::sample::tire_section;
use roadgrip_thermal::Args;
use std::path::PathBuf;

fn dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "roadgrip-chain-thermal-{tag}-{}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn write_mesh(run: &std::path::Path) -> PathBuf {
    let mesh = tire_section(48, 5);
    let path = run.join("tire-mesh").join("tire_mesh.ron");
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    let prov = ProvenanceBuilder::new("test", "0").finish(RunOutcome::Completed);
    write_document(&path, &Document::new(mesh, prov)).unwrap();
    path
}

/// The thermal stage on the chain's configuration for `op` (`stages::thermal_config`) on the
/// tire-mesh stage's file in `run`, with the sources the chain prescribes without a
/// dissipation stage: the rolling loss C_rr F_z V split over the regions; returns the summary.
fn chain_heat(
    run: &std::path::Path,
    op: &Operating,
) -> Result<roadgrip_state::summary::Summary, roadgrip_thermal::Error> {
    let mesh_path = run.join("tire-mesh").join("tire_mesh.ron");
    let mesh = read_document::<roadgrip_state::tire_mesh::TireMesh>(&mesh_path)?.payload;
    let volumes = roadgrip_thermal::model::cell_volumes(&mesh)?;
    let power =
        roadgrip_thermal::sources::ROLLING_RESISTANCE_COEFFICIENT * op.load_n * op.speed_m_s;
    let rates = roadgrip_thermal::sources::rolling_loss_rates(&mesh, &volumes, power);
    let cfg = roadgrip_chain::stages::thermal_config(
        op,
        mesh_path,
        roadgrip_thermal::Sources::Regions(rates),
        None,
        false,
    );
    roadgrip_thermal::stage::run(&cfg, &run.join("tire-heat"))
}

#[test]
fn test_chain_thermal_steady_and_transient_from_files() {
    let run = dir("files");
    let mesh = write_mesh(&run);
    let out = run.join("heat");
    let args = Args {
        mesh: mesh.clone(),
        region_source: Some("TREAD=60000,SIDEWALL=20000,BEAD=10000".into()),
        ambient: Some("20C".into()),
        pavement: Some("25C".into()),
        speed: Some("70km/h".into()),
        no_plots: true,
        out: out.clone(),
        ..Default::default()
    };
    let s = roadgrip_thermal::run(&args).unwrap();
    assert_eq!(s.get("source"), Some("prescribed"));
    let t: Temperature = read_document(&out.join("temperature.ron")).unwrap().payload;
    assert_eq!(t.source, "prescribed");
    assert!(matches!(t.analysis, Analysis::Steady { .. }));
    assert!(
        t.heat_balance.relative_imbalance < 1e-8,
        "{:?}",
        t.heat_balance
    );
    // the hottest point is inside the tire, above every sink (contained air 35 C)
    assert!(t.peak.temperature_c > 35.0);
    let names: Vec<&str> = t.averages.iter().map(|a| a.name.as_str()).collect();
    for probe in ["tread", "shoulder", "belt_edge", "sidewall", "bead"] {
        assert!(names.contains(&probe), "{probe} missing from {names:?}");
    }
    let csv = std::fs::read_to_string(out.join("nodal_temperature.csv")).unwrap();
    assert!(csv.starts_with("node,r_m,z_m,temperature_c\n"));
    assert_eq!(csv.lines().count(), t.nodal_temperature_c.len() + 1);

    // The same sources as a heat-source file (the one the prescribed run wrote).
    let out2 = run.join("heat-transient");
    let args2 = Args {
        mesh,
        source: Some(out.join("heat_source.ron")),
        region_source: None,
        transient: true,
        until: Some("1200s".into()),
        stop_at: Some("600s".into()),
        out: out2.clone(),
        ..args
    };
    roadgrip_thermal::run(&args2).unwrap();
    let tt: Temperature = read_document(&out2.join("temperature.ron"))
        .unwrap()
        .payload;
    let h = tt.history.expect("a transient has a history");
    let tread = &h.columns.iter().find(|c| c.0 == "tread").unwrap().1;
    let (k_stop, _) = h
        .time_s
        .iter()
        .enumerate()
        .min_by(|a, b| (a.1 - 600.0).abs().total_cmp(&(b.1 - 600.0).abs()))
        .unwrap();
    // warms up to the stop, cools after it, stays below the steady tread temperature
    assert!(tread[k_stop] > tread[0] + 1.0 && *tread.last().unwrap() < tread[k_stop]);
    let steady_tread = t
        .averages
        .iter()
        .find(|a| a.name == "tread")
        .unwrap()
        .temperature_c;
    assert!(tread.iter().all(|&v| v <= steady_tread + 1e-6));
    assert!(std::fs::read_to_string(out2.join("history.csv"))
        .unwrap()
        .starts_with("time_s,"));
}

#[test]
fn test_chain_thermal_configuration_reads_the_tire_mesh_file() {
    let run = dir("step");
    write_mesh(&run);
    let op = Operating {
        load_n: 4000.0,
        inflation_pa: 200e3,
        speed_m_s: 70.0 / 3.6,
        slip_ratio: 0.0,
        slip_angle_deg: 0.0,
        ambient_c: 21.0,
        pavement_c: 21.0,
        contained_air_c: Some(36.0),
        interface_mu: None,
        rubber_c: None,
    };
    let s = chain_heat(&run, &op).unwrap();
    assert_eq!(s.get("source"), Some("prescribed"));
    let heat: f64 = s.get("heat_generated").unwrap().parse().unwrap();
    let power = 0.010 * 4000.0 * 70.0 / 3.6;
    assert!(
        (heat - power).abs() < 1e-9 * power,
        "{heat} W against {power} W"
    );
    let t: Temperature = read_document(&run.join("tire-heat").join("temperature.ron"))
        .unwrap()
        .payload;
    assert!(t.heat_balance.relative_imbalance < 1e-8);
    // without the tire-mesh stage's file the stage names the file it could not read
    let cfg = roadgrip_chain::stages::thermal_config(
        &op,
        dir("empty").join("tire-mesh").join("tire_mesh.ron"),
        roadgrip_thermal::Sources::Regions(vec![("TREAD".into(), 1e4)]),
        None,
        false,
    );
    let e = roadgrip_thermal::stage::run(&cfg, &dir("empty").join("tire-heat"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("tire_mesh.ron"), "{e}");
}

/// tire-mesh (PIARC 165R15 preset) -> tire-heat through the run directory, as `roadgrip run`
/// chains them.
#[test]
fn test_chain_tiremesh_preset_then_thermal() {
    let run = dir("preset");
    roadgrip_chain_tests::piarc_mesh(run.join("tire-mesh"));
    let op = Operating {
        load_n: 4000.0,
        inflation_pa: 200e3,
        speed_m_s: 70.0 / 3.6,
        slip_ratio: 0.0,
        slip_angle_deg: 0.0,
        ambient_c: 20.0,
        pavement_c: 25.0,
        contained_air_c: None,
        interface_mu: None,
        rubber_c: None,
    };
    chain_heat(&run, &op).unwrap();
    let t: Temperature = read_document(&run.join("tire-heat").join("temperature.ron"))
        .unwrap()
        .payload;
    assert!(t.heat_balance.relative_imbalance < 1e-8);
    let names: Vec<&str> = t.averages.iter().map(|a| a.name.as_str()).collect();
    for probe in ["tread", "shoulder", "belt_edge", "sidewall", "bead"] {
        assert!(names.contains(&probe), "{probe} missing from {names:?}");
    }
}
