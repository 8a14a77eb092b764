//! The command line only parses into the stage's `Config`: `tire-heat` with quantities as
//! text and the typed call with the same numbers in SI (as the chain makes it) give the same
//! temperature field, node for node, steady and transient; the typed call checks its
//! temperatures like the command line does.

use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::temperature::Temperature;
use roadgrip_state::{read_document, write_document, Document, RunOutcome};
use roadgrip_thermal::sample::tire_section;
use roadgrip_thermal::{Args, Config, Sources, Transient};
use std::path::PathBuf;

fn scratch(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "roadgrip-thermal-typed-{tag}-{}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    let prov = ProvenanceBuilder::new("test", "0").finish(RunOutcome::Completed);
    write_document(
        &d.join("tire_mesh.ron"),
        &Document::new(tire_section(24, 3), prov),
    )
    .unwrap();
    d
}

fn field(dir: &std::path::Path) -> Vec<f64> {
    read_document::<Temperature>(&dir.join("temperature.ron"))
        .unwrap()
        .payload
        .nodal_temperature_c
}

#[test]
fn test_the_command_line_and_the_typed_config_give_the_same_temperatures() {
    let d = scratch("same");
    let args = Args {
        mesh: d.join("tire_mesh.ron"),
        region_source: Some("TREAD=50000,SIDEWALL=2000".into()),
        ambient: Some("15C".into()),
        pavement: Some("35C".into()),
        air: Some("30C".into()),
        speed: Some("90km/h".into()),
        transient: true,
        until: Some("10min".into()),
        stop_at: Some("4min".into()),
        no_plots: true,
        quiet: true,
        out: d.join("cli"),
        ..Default::default()
    };
    roadgrip_thermal::run(&args).unwrap();
    let mut cfg = Config::new(
        d.join("tire_mesh.ron"),
        Sources::Regions(vec![("TREAD".into(), 5e4), ("SIDEWALL".into(), 2e3)]),
    );
    cfg.ambient_c = Some(15.0);
    cfg.pavement_c = Some(35.0);
    cfg.air_c = Some(30.0);
    cfg.speed_m_s = Some(25.0);
    cfg.transient = Some(Transient {
        until_s: Some(600.0),
        stop_at_s: Some(240.0),
        ..Default::default()
    });
    cfg.plots = false;
    cfg.quiet = true;
    roadgrip_thermal::stage::run(&cfg, &d.join("config")).unwrap();
    let (a, b) = (field(&d.join("cli")), field(&d.join("config")));
    assert_eq!(a.len(), b.len());
    let worst = a
        .iter()
        .zip(&b)
        .fold(0.0f64, |w, (x, y)| w.max((x - y).abs()));
    // 90 km/h parses to 25 m/s up to round-off
    assert!(worst < 1e-9, "largest difference {worst} K");
    // the typed call refuses an impossible temperature by its name
    cfg.ambient_c = Some(-300.0);
    let e = roadgrip_thermal::stage::run(&cfg, &d.join("bad"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("ambient") && e.contains("absolute zero"), "{e}");
    // and what the command line's parsing would have caught: a value that is not finite, a
    // region given twice
    cfg.ambient_c = Some(15.0);
    cfg.h = vec![roadgrip_thermal::properties::Override {
        region: "CONTACT".into(),
        value: f64::NAN,
    }];
    let e = roadgrip_thermal::stage::run(&cfg, &d.join("bad"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("--h") && e.contains("not finite"), "{e}");
    cfg.h.clear();
    cfg.sources = Sources::Regions(vec![("TREAD".into(), 5e4), ("TREAD".into(), 1e4)]);
    let e = roadgrip_thermal::stage::run(&cfg, &d.join("bad"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("TREAD") && e.contains("twice"), "{e}");
    assert!(!d.join("bad").join("temperature.ron").exists());
    let _ = std::fs::remove_dir_all(&d);
}
