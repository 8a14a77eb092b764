//! The subcommands on bad and extreme inputs, and the rigid tire on a synthetic footprint.

use super::dambreak::run_dambreak;
use super::empirical::run_empirical;
use super::rigid_tire::run_rigid_tire;
use super::still_water::run_still_water;
use super::*;
use crate::rigid_tire;
use crate::synthetic_footprint::FlattenedTorus;
use clap::Parser;
use roadgrip_state::atomic::create_dir;
use roadgrip_state::footprint::Footprint;
use roadgrip_state::hydro::Hydro;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::read_document;
use roadgrip_state::{write_document, Document, RunOutcome};
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("roadgrip-hydro-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn dambreak(out: &Path, n: usize, c: Option<&str>) -> DamBreakArgs {
    DamBreakArgs {
        cells_per_a: n,
        a: "0.1461m".into(),
        until_t: "1.0".into(),
        sound_speed: c.map(str::to_string),
        viscosity: 0.0,
        out: out.to_path_buf(),
        quiet: true,
    }
}

#[test]
fn test_unstable_dambreak_stops_with_message_and_failed_state() {
    // a sound speed below the flow speed breaks the advective CFL limit
    let out = tmp("unstable");
    let e = run_dambreak(&dambreak(&out, 8, Some("0.2m/s")))
        .unwrap_err()
        .to_string();
    assert!(e.contains("CFL") || e.contains("non-finite"), "{e}");
    assert!(!e.contains("--cfl"), "no such option: {e}");
    let doc = roadgrip_state::read_record::<Hydro>(&out.join("hydro.ron")).unwrap();
    assert!(matches!(doc.provenance.outcome, RunOutcome::Failed { .. }));
    let e = read_document::<Hydro>(&out.join("hydro.ron"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("failed"),
        "a failed run's state is no input: {e}"
    );
    assert!(doc.payload.solver[0].status.starts_with("unstable"));
}

#[test]
fn test_dambreak_refuses_one_cell_per_a() {
    let e = run_dambreak(&dambreak(&tmp("one"), 1, None))
        .unwrap_err()
        .to_string();
    assert!(e.contains("--cells-per-a"), "{e}");
}

fn rigid(footprint: Option<PathBuf>, out: PathBuf, speeds: &str) -> RigidTireArgs {
    RigidTireArgs {
        footprint,
        geometry: None,
        load: None,
        pressure: None,
        water_depth: "7mm".into(),
        speeds: speeds.into(),
        cell: "5mm".into(),
        flow_throughs: 1.0,
        out,
        quiet: true,
    }
}

fn write_footprint(dir: &Path, fp: Footprint) -> PathBuf {
    create_dir(dir).unwrap();
    let path = dir.join("footprint.ron");
    let prov = ProvenanceBuilder::new("test", "0").finish(RunOutcome::Completed);
    write_document(&path, &Document::new(fp, prov)).unwrap();
    path
}

#[test]
fn test_rigid_tire_on_synthetic_footprint_lift_grows_with_speed() {
    let torus = FlattenedTorus::small();
    let fp = torus.footprint();
    let (area, load) = (fp.result.area_m2, fp.result.load_n);
    let dir = tmp("fp-run");
    let path = write_footprint(&dir, fp);
    let out = dir.join("hydro");
    let s = run_rigid_tire(&rigid(Some(path), out.clone(), "40,70,100km/h")).unwrap();
    let text = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    assert!(text.contains("tire_shape,fe-footprint"), "{text}");
    let num = |k: &str| s.get(k).and_then(|v| v.parse::<f64>().ok()).unwrap();
    // the document's figures are the ones used
    assert_eq!(num("footprint_area"), area);
    assert_eq!(num("wheel_load"), load);
    assert!((num("rolling_radius") - (torus.outer_radius - torus.deflection)).abs() < 1e-12);
    assert_eq!(num("rim_caps"), 2.0);
    // placed on the road: the gap is zero over the flat patch, and the pavement cells the
    // body fills completely / touches at all bracket the document's patch area
    assert_eq!(num("min_gap"), 0.0);
    let (full, touched) = (
        num("patch_cells_full_area"),
        num("patch_cells_touched_area"),
    );
    println!("patch {full:.5} <= {area:.5} <= {touched:.5} m^2");
    assert!(
        full > 0.3 * area && full <= area && area <= touched,
        "{full} {area} {touched}"
    );
    let doc = read_document::<Hydro>(&out.join("hydro.ron")).unwrap();
    assert_eq!(doc.provenance.outcome, RunOutcome::Completed);
    assert_eq!(doc.provenance.inputs.len(), 1);
    let lift: Vec<f64> = doc.payload.speeds.iter().map(|p| p.lift_n).collect();
    println!("lift {lift:?} N, C_L {:?}", doc.payload.lift_coefficient);
    assert!(
        lift[0] > 0.0 && lift[1] > lift[0] && lift[2] > lift[1],
        "{lift:?}"
    );
    assert!(doc.payload.solver.iter().all(|r| r.mass_error_rel < 1e-10));
    assert!(s.get("liftoff_speed").is_some() && s.get("lift_coefficient").is_some());
    let csv = std::fs::read_to_string(out.join("lift.csv")).unwrap();
    assert_eq!(csv.lines().count(), 4, "{csv}");
    assert!(out.join("patch.png").exists() && out.join("lift.png").exists());
}

#[test]
fn test_rigid_tire_body_sits_where_the_footprint_says() {
    let torus = FlattenedTorus::small();
    let body = crate::footprint_body::body_of(&torus.footprint(), "fp.ron").unwrap();
    let placed = rigid_tire::Placed::new(body, 0.007, 0.004).unwrap();
    let g = &placed.grid;
    let (l, w) = torus.patch_size();
    let phi = |x: f64, y: f64, k: usize| {
        let i = ((x - g.origin[0]) / g.dx).floor() as usize;
        let j = (y / g.dx).floor() as usize;
        placed.field.phi[i + g.n[0] * (j + g.n[1] * k)]
    };
    // solid on the road at the patch centre, water side beyond the patch ends and edge
    assert_eq!(phi(0.001, 0.001, 0), 1.0);
    assert_eq!(phi(0.5 * l + 0.012, 0.001, 0), 0.0);
    assert_eq!(phi(-0.5 * l - 0.012, 0.001, 0), 0.0);
    assert_eq!(phi(0.001, 0.5 * w + 0.012, 0), 0.0);
    // the patch moves with the pavement: body velocity -1 m/s (at 1 m/s) at its centre
    let i = ((0.001 - g.origin[0]) / g.dx).floor() as usize;
    let v = placed.field.velocity[i];
    assert!((v[0] + 1.0).abs() < 1e-3 && v[2].abs() < 1e-3, "{v:?}");
}

#[test]
fn test_rigid_tire_refuses_bad_footprint_files_naming_file_and_field() {
    let dir = tmp("fp-bad");
    let out = dir.join("hydro");
    // an empty outer surface
    let mut fp = FlattenedTorus::small().footprint();
    fp.outer_surface = Default::default();
    let path = write_footprint(&dir, fp);
    let e = run_rigid_tire(&rigid(Some(path.clone()), out.clone(), "60km/h"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("footprint.ron") && e.contains("outer_surface.triangles"),
        "{e}"
    );
    // a state of another kind
    let prov = ProvenanceBuilder::new("test", "0").finish(RunOutcome::Completed);
    write_document(&path, &Document::new(Hydro::default(), prov)).unwrap();
    let e = run_rigid_tire(&rigid(Some(path.clone()), out.clone(), "60km/h"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("footprint.ron") && e.contains("schema"), "{e}");
    // an unloaded tire
    let mut fp = FlattenedTorus::small().footprint();
    fp.result.area_m2 = 0.0;
    let path = write_footprint(&dir, fp);
    let e = run_rigid_tire(&rigid(Some(path), out.clone(), "60km/h"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("footprint.ron") && e.contains("result.area_m2"),
        "{e}"
    );
    // a surface that does not reach the road plane
    let mut fp = FlattenedTorus::small().footprint();
    fp.result.loaded_radius_m += 0.005;
    let path = write_footprint(&dir, fp);
    let e = run_rigid_tire(&rigid(Some(path), out.clone(), "60km/h"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("outer_surface.nodes") && e.contains("road plane"),
        "{e}"
    );
    // inward triangles
    let mut fp = FlattenedTorus::small().footprint();
    for t in &mut fp.outer_surface.triangles {
        t.swap(1, 2);
    }
    let path = write_footprint(&dir, fp);
    let e = run_rigid_tire(&rigid(Some(path), out.clone(), "60km/h"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("outer_surface.triangles") && e.contains("outward"),
        "{e}"
    );
    // a missing file
    let e = run_rigid_tire(&rigid(Some(dir.join("none.ron")), out.clone(), "60km/h"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("none.ron"), "{e}");
    assert!(!out.join("summary.csv").exists(), "refused before any run");
}

#[test]
fn test_rigid_tire_footprint_conflicts_with_geometric_load() {
    let e = Args::try_parse_from([
        "hydroplane",
        "rigid-tire",
        "--footprint",
        "f.ron",
        "--load",
        "3kN",
        "--out",
        "o",
    ])
    .unwrap_err()
    .to_string();
    assert!(e.contains("--load"), "{e}");
}

#[test]
fn test_empirical_bad_wambold_coefficients_are_named() {
    let a = EmpiricalArgs {
        pressure: "200kPa".into(),
        water_depth: None,
        mtd: None,
        tread_depth: None,
        footprint_aspect: None,
        spin_down: 10.0,
        wambold_k: Some("1,2".into()),
        out: tmp("wk"),
    };
    let e = empirical_inputs(&a).unwrap_err().to_string();
    assert!(e.contains("--wambold-k"), "{e}");
}

fn empirical_at(pressure: &str, wambold_k: Option<&str>) -> EmpiricalArgs {
    EmpiricalArgs {
        pressure: pressure.into(),
        water_depth: None,
        mtd: None,
        tread_depth: None,
        footprint_aspect: None,
        spin_down: 10.0,
        wambold_k: wambold_k.map(str::to_string),
        out: tmp("absurd"),
    }
}

#[test]
fn test_empirical_pressure_of_1e30_or_200_pa_is_refused() {
    for p in ["1e30", "200", "200Pa"] {
        let e = run_empirical(&empirical_at(p, None))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("--pressure") && e.contains("2000000"),
            "{p}: {e}"
        );
    }
    let e = run_empirical(&empirical_at("200", None))
        .unwrap_err()
        .to_string();
    assert!(e.contains("200kPa"), "the hint names the unit: {e}");
    assert!(!tmp("absurd").join("hydro.ron").exists(), "nothing written");
}

#[test]
fn test_empirical_nan_in_wambold_k_is_refused() {
    let e = run_empirical(&empirical_at("200kPa", Some("1,NaN,3,4,5")))
        .unwrap_err()
        .to_string();
    assert!(e.contains("--wambold-k") && e.contains("finite"), "{e}");
}

#[test]
fn test_dambreak_with_100000_cells_per_a_is_refused_with_the_memory_figure() {
    let out = tmp("huge_dambreak");
    let e = run_dambreak(&dambreak(&out, 100_000, None))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("--cells-per-a") && e.contains("GB") && e.contains("limit"),
        "{e}"
    );
}

#[test]
fn test_still_water_with_1um_cells_is_refused_with_the_memory_figure() {
    let a = StillWaterArgs {
        dim: 3,
        depth: "0.4137m".into(),
        width: "0.2m".into(),
        cell: "1um".into(),
        until: "1s".into(),
        out: tmp("huge_still"),
        quiet: true,
    };
    let e = run_still_water(&a).unwrap_err().to_string();
    assert!(e.contains("--cell") && e.contains("limit"), "{e}");
}

#[test]
fn test_rigid_tire_with_0_01mm_cells_is_refused_with_the_memory_figure() {
    let mut a = rigid(None, tmp("huge_rigid"), "80km/h");
    a.cell = "0.01mm".into();
    let t0 = std::time::Instant::now();
    let e = run_rigid_tire(&a).unwrap_err().to_string();
    assert!(e.contains("--cell") && e.contains("limit"), "{e}");
    assert!(
        t0.elapsed().as_secs_f64() < 2.0,
        "refused before the body is built at 0.01 mm (seconds of work)"
    );
}

/// The command line only parses into the stage's typed inputs: `--pressure 200kPa
/// --water-depth 5mm` and the typed call with 2e5 Pa and 5e-3 m (as the chain makes it)
/// write the same table and state; the typed call refuses what the command line refuses.
#[test]
fn test_the_command_line_and_the_typed_config_give_the_same_speeds() {
    use crate::stage::{run, Config};
    let mut a = empirical_at("200kPa", None);
    a.water_depth = Some("5mm".into());
    a.out = tmp("typed-cli");
    run_empirical(&a).unwrap();
    let mut cfg = Config::new(2e5);
    cfg.water_depth_m = Some(5e-3);
    let out = tmp("typed-config");
    run(&cfg, &out).unwrap();
    let read = |d: &PathBuf, f: &str| std::fs::read_to_string(d.join(f)).unwrap();
    assert_eq!(read(&a.out, "empirical.csv"), read(&out, "empirical.csv"));
    assert_eq!(read(&a.out, "summary.csv"), read(&out, "summary.csv"));
    let state = |d: &PathBuf| {
        roadgrip_state::read_document::<roadgrip_state::hydro::Hydro>(&d.join("hydro.ron"))
            .unwrap()
            .payload
    };
    assert_eq!(state(&a.out), state(&out));
    cfg.wambold_k = Some([1.0, f64::NAN, 3.0, 4.0, 5.0]);
    let bad = tmp("typed-bad");
    let e = run(&cfg, &bad).unwrap_err().to_string();
    assert!(e.contains("--wambold-k") && e.contains("finite"), "{e}");
    assert!(!bad.exists(), "nothing written");
}
