//! The hydro stage chained through its state files: the empirical step at the default
//! scenario's inflation pressure, a coarse dam break, the rigid tire on a `footprint` state
//! file (as the structure stage hands it over), and the deforming tire (`hydroplane tire`) on
//! prony-fit's material and tire-static's footprint of the coarse PIARC, read back as the next
//! stage would.

use roadgrip_chain_tests::scratch;
use roadgrip_hydro::cli::{run, Args, Command, DamBreakArgs, EmpiricalArgs, RigidTireArgs};
use roadgrip_hydro::synthetic_footprint::FlattenedTorus;
use roadgrip_state::footprint::Footprint;
use roadgrip_state::hydro::Hydro;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::scenario::Scenario;
use roadgrip_state::{read_document, write_document, Document, RunOutcome};
use std::path::{Path, PathBuf};

const SCENARIO: &str = include_str!("../../data/scenarios/default.ron");

#[test]
fn test_chain_hydro_empirical_at_scenario_pressure_reads_back() {
    let sc = Scenario::parse(Path::new("default.ron"), SCENARIO).unwrap();
    let dir = scratch("hydro-empirical");
    let args = Args {
        command: Command::Empirical(EmpiricalArgs {
            pressure: format!("{}Pa", sc.operating.inflation_pa),
            water_depth: Some("5mm".into()),
            mtd: Some("1mm".into()),
            tread_depth: Some("8mm".into()),
            footprint_aspect: Some(0.66),
            spin_down: 10.0,
            wambold_k: None,
            out: dir.clone(),
        }),
    };
    let summary = run(&args).unwrap();
    let doc = read_document::<Hydro>(&dir.join("hydro.ron")).unwrap();
    doc.payload.validate("hydro.ron").unwrap();
    assert_eq!(doc.provenance.outcome, RunOutcome::Completed);
    let nasa = doc
        .payload
        .empirical
        .iter()
        .find(|e| e.model == "nasa_rolling")
        .and_then(|e| e.speed_m_s)
        .unwrap();
    // 6.36 sqrt(200 kPa) km/h
    let expected = 6.36 * (sc.operating.inflation_pa / 1e3).sqrt() / 3.6;
    assert!((nasa - expected).abs() < 1e-9 * expected);
    assert!(summary.get("nasa_rolling_speed").is_some());
    assert!(dir.join("empirical.csv").exists() && dir.join("speed_vs_pressure.png").exists());
}

#[test]
fn test_chain_hydro_dambreak_state_records_conservation() {
    let dir = scratch("hydro-dambreak");
    let args = Args {
        command: Command::Dambreak(DamBreakArgs {
            cells_per_a: 8,
            a: "0.1461m".into(),
            until_t: "1.0".into(),
            sound_speed: None,
            viscosity: 0.0,
            out: dir.clone(),
            quiet: true,
        }),
    };
    run(&args).unwrap();
    let doc = read_document::<Hydro>(&dir.join("hydro.ron")).unwrap();
    let rec = &doc.payload.solver[0];
    assert_eq!(rec.status, "completed");
    assert!(rec.mass_error_rel < 1e-10 && rec.fraction_excursion <= 1e-12);
    let front = std::fs::read_to_string(dir.join("front.csv")).unwrap();
    assert!(front.starts_with("t_s,x_front_m,T,Z,column_height_m"));
}

/// Write a footprint state the way the structure stage does (a completed run's document).
fn write_footprint_state(dir: &Path, fp: Footprint) -> PathBuf {
    let path = dir.join("footprint.ron");
    let prov =
        ProvenanceBuilder::new("test: synthetic footprint", "0").finish(RunOutcome::Completed);
    write_document(&path, &Document::new(fp, prov)).unwrap();
    path
}

#[test]
fn test_chain_hydro_rigid_tire_reads_a_footprint_state_file() {
    let dir = scratch("hydro-rigid-footprint");
    let torus = FlattenedTorus::small();
    let fp = torus.footprint();
    let (load, area, inflation) = (fp.result.load_n, fp.result.area_m2, fp.inflation_pa);
    let path = write_footprint_state(&dir, fp);
    let out = dir.join("hydro");
    let args = Args {
        command: Command::RigidTire(RigidTireArgs {
            footprint: Some(path),
            geometry: None,
            load: None,
            pressure: None,
            water_depth: "7mm".into(),
            speeds: "50,100km/h".into(),
            cell: "7mm".into(),
            flow_throughs: 1.0,
            out: out.clone(),
            quiet: true,
        }),
    };
    let summary = run(&args).unwrap();
    assert_eq!(summary.get("tire_shape"), Some("fe-footprint"));
    let doc = read_document::<Hydro>(&out.join("hydro.ron")).unwrap();
    doc.payload.validate("hydro.ron").unwrap();
    assert_eq!(doc.provenance.outcome, RunOutcome::Completed);
    assert!(doc.provenance.inputs[0].path.ends_with("footprint.ron"));
    let h = doc.payload;
    // the footprint's own load, area and pressure, not the geometric tire's defaults
    assert_eq!(h.load_n, Some(load));
    assert_eq!(h.footprint_area_m2, Some(area));
    assert_eq!(h.inflation_pa, inflation);
    assert_eq!(h.speeds.len(), 2);
    assert!(h.speeds[0].lift_n > 0.0 && h.speeds[1].lift_n > h.speeds[0].lift_n);
    assert!(h.speeds.iter().all(|p| p.min_gap_m == 0.0));
    let cl = h.lift_coefficient.unwrap();
    let liftoff = h.hydroplaning_speed_m_s.unwrap();
    // lift-off where C_L (rho / 2) A V^2 equals the document's wheel load
    assert!((0.5 * 1000.0 * cl * area * liftoff * liftoff / load - 1.0).abs() < 1e-9);
    let csv = std::fs::read_to_string(out.join("lift.csv")).unwrap();
    assert!(csv.starts_with("speed_kmh,speed_m_s,lift_n,drag_n,contact_force_n,min_gap_m"));
}

#[test]
fn test_chain_hydroplane_tire_couples_the_fe_footprint_through_state_files() {
    use clap::Parser;
    let dir = scratch("hydro-tire");
    let material = roadgrip_chain_tests::embedded_material(&dir.join("prony-fit"));
    let fp = roadgrip_chain_tests::coarse_piarc_footprint(&dir, &material, 4000.0);
    let out = dir.join("hydroplane-tire");
    // the command line as the tests outside the repo drive it, coarse and short
    let tire = |rest: &[&str]| {
        let fp = fp.join("footprint.ron");
        let mut a = vec!["hydroplane", "tire", "--footprint", fp.to_str().unwrap()];
        a.extend(["--material", material.to_str().unwrap()]);
        a.extend(rest);
        roadgrip_coupling::cli::Args::try_parse_from(a).unwrap()
    };
    let args = tire(&[
        "--water-depth",
        "7mm",
        "--speeds",
        "70km/h",
        "--cell",
        "8mm",
        "--max-iterations",
        "3",
        "--quiet",
        "--no-plots",
        "--out",
        out.to_str().unwrap(),
    ]);
    let summary = roadgrip_coupling::cli::run(&args).unwrap();
    let doc = read_document::<Hydro>(&out.join("hydro.ron")).unwrap();
    assert_eq!(doc.provenance.outcome, RunOutcome::Completed);
    let h = doc.payload;
    assert_eq!(h.coupled.len(), 1);
    let p = &h.coupled[0];
    // the water lifts the tire, the road carries the rest, the axle the whole wheel load
    assert!(p.lift_n > 0.0 && p.contact_force_n > 0.0, "{p:?}");
    assert!((p.axle_load_n - 4000.0).abs() < 0.01 * 4000.0, "{p:?}");
    assert!(
        (p.applied_lift_n + p.contact_force_n - 4000.0).abs() < 0.01 * 4000.0,
        "{p:?}"
    );
    assert!(h.solver[0].mass_error_rel < 1e-9);
    let table = std::fs::read_to_string(out.join("speeds.csv")).unwrap();
    assert!(table.starts_with(
        "speed_km_h,lift_n,contact_force_n,drag_n,fx_n,fy_n,wetted_fraction,omega_rad_s"
    ));
    for row in [
        "hydroplaning_speed",
        "nasa_speed",
        "lift_coefficient",
        "wall_time",
        "mass_error",
    ] {
        assert!(summary.get(row).is_some(), "summary row {row}");
    }
    let nasa: f64 = summary.get("nasa_speed").unwrap().parse().unwrap();
    assert!((nasa - 6.36 * 200f64.sqrt()).abs() < 1e-9);
    // a slip ratio beyond the locked wheel's is refused before any work
    let bad = dir.join("bad");
    let locked = tire(&["--slip-ratio", "1.5", "--out", bad.to_str().unwrap()]);
    let e = roadgrip_coupling::cli::run(&locked)
        .unwrap_err()
        .to_string();
    assert!(e.contains("--slip-ratio"), "{e}");
}
