//! Cross-check against CalculiX (ccx): the same mesh, properties, sources and boundary
//! conditions written as a DCAX4/DCAX3 heat-transfer deck, run by ccx, nodal temperatures
//! compared. Ignored by default (needs `ccx`); `-- --ignored` runs it,
//! and `roadgrip_state::reference_program` says what happens when `ccx` is missing.

mod common;

use common::{film, props};
use roadgrip_state::heat_source::{FaceFlux, HeatSource, SourceOrigin};
use roadgrip_state::reference_program::ccx_or_skip;
use roadgrip_state::tire_mesh::{sets, TireMesh};
use roadgrip_thermal::boundary::Condition;
use roadgrip_thermal::ccx::{self, CcxAnalysis};
use roadgrip_thermal::model::{cell_volumes, Model};
use roadgrip_thermal::sample::{annulus, tire_section};
use roadgrip_thermal::steady::{self, LinearSystem, SteadyOptions};
use roadgrip_thermal::transient::{self, TransientOptions};
use std::time::Instant;

fn work(tag: &str) -> std::path::PathBuf {
    std::env::temp_dir().join(format!("roadgrip-ccx-{tag}-{}", std::process::id()))
}

/// A tire-like section with region sources, a frictional flux on the tread and every
/// Table 4.1 condition with radiation on tread and sidewall.
fn section_case() -> (TireMesh, HeatSource, Vec<Condition>) {
    let mesh = tire_section(60, 6);
    let rates = [6.0e4, 2.0e4, 3.0e4, 1.0e4];
    let q: Vec<f64> = mesh
        .mesh2d
        .cell_region
        .iter()
        .map(|&r| rates[r as usize])
        .collect();
    let flux: Vec<FaceFlux> = mesh
        .mesh2d
        .face_set(sets::TREAD_SURFACE)
        .unwrap()
        .faces
        .iter()
        .map(|&(cell, face)| FaceFlux {
            cell,
            face,
            flux_w_m2: 300.0,
        })
        .collect();
    let v = cell_volumes(&mesh).unwrap();
    let src = HeatSource {
        mesh_name: mesh.name.clone(),
        total_volumetric_w: q.iter().zip(&v).map(|(a, b)| a * b).sum(),
        volumetric_w_m3: q,
        surface_flux: flux,
        total_surface_w: 0.0,
        origin: SourceOrigin::Computed {
            program: "test".into(),
        },
    };
    let conds = vec![
        film(&mesh, sets::TREAD_SURFACE, 1018.0, 24.6, 0.87),
        film(&mesh, sets::SIDEWALL_SURFACE, 77.84, 20.0, 0.95),
        film(&mesh, sets::RIM, 88000.0, 35.0, 0.0),
        film(&mesh, sets::CAVITY, 5.9, 35.0, 0.0),
    ];
    (mesh, src, conds)
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

#[test]
#[ignore = "needs CalculiX (ccx): run with -- --ignored (CI does)"]
fn test_ccx_steady_tire_section_and_triangle_annulus_within_0_05_k() {
    if !ccx_or_skip("test_ccx_steady_tire_section_and_triangle_annulus_within_0_05_k") {
        return;
    }
    let (mesh, src, conds) = section_case();
    let pr = props(&mesh, 0.28, 2.185e6);
    let started = Instant::now();
    let model = Model::build(&mesh, &pr, &src, &conds).unwrap();
    let mut sys = LinearSystem::new(&model).unwrap();
    let ours = steady::solve(
        &model,
        &mut sys,
        &vec![20.0; model.n],
        1.0,
        SteadyOptions::default(),
    )
    .unwrap();
    let our_s = started.elapsed().as_secs_f64();
    let deck = ccx::deck(&mesh, &pr, &src, &conds, 20.0, CcxAnalysis::Steady);
    let (theirs, ccx_s) = ccx::run(&deck, &work("steady"), "steady", model.n).unwrap();
    let d = max_diff(&ours.t, &theirs);
    let peak = ours.t.iter().cloned().fold(f64::MIN, f64::max);
    eprintln!(
        "ccx steady, tire section {} cells: max |dT| = {d:.2e} K (peak {peak:.2} C); roadgrip {our_s:.4} s, ccx {ccx_s:.3} s",
        mesh.mesh2d.cells.len()
    );
    // Same discretisation (bilinear, 2x2 Gauss): agreement to 0.05 K.
    assert!(d < 0.05, "max difference {d} K");

    // Triangles (DCAX3) with films and radiation on both faces.
    // Triangles: ccx integrates sources and radiation of its expanded wedges with other rules
    // than roadgrip (both consistent): the two differ by 0.21 K on 3.3 mm cells, 0.069 K on
    // 1.7 mm, converging together; 1.1 mm cells are compared here.
    let mesh = annulus(0.25, 0.29, 0.01, 36, 18, true, true);
    let q = vec![5.0e4; mesh.mesh2d.cells.len()];
    let v = cell_volumes(&mesh).unwrap();
    let src = HeatSource {
        mesh_name: mesh.name.clone(),
        total_volumetric_w: q.iter().zip(&v).map(|(a, b)| a * b).sum(),
        volumetric_w_m3: q,
        surface_flux: vec![],
        total_surface_w: 0.0,
        origin: SourceOrigin::Computed {
            program: "test".into(),
        },
    };
    let conds = vec![
        film(&mesh, sets::TREAD_SURFACE, 100.0, 20.0, 0.95),
        film(&mesh, sets::CAVITY, 10.0, 35.0, 0.0),
        film(&mesh, sets::SIDEWALL_SURFACE, 40.0, 20.0, 0.95),
    ];
    let pr = props(&mesh, 0.25, 2.0e6);
    let model = Model::build(&mesh, &pr, &src, &conds).unwrap();
    let mut sys = LinearSystem::new(&model).unwrap();
    let ours = steady::solve(
        &model,
        &mut sys,
        &vec![20.0; model.n],
        1.0,
        SteadyOptions::default(),
    )
    .unwrap();
    let deck = ccx::deck(&mesh, &pr, &src, &conds, 20.0, CcxAnalysis::Steady);
    let (theirs, _) = ccx::run(&deck, &work("tri"), "tri", model.n).unwrap();
    let d = max_diff(&ours.t, &theirs);
    eprintln!("ccx steady, triangle annulus: max |dT| = {d:.2e} K");
    assert!(d < 0.05, "max difference {d} K");
}

#[test]
#[ignore = "needs CalculiX (ccx): run with -- --ignored (CI does)"]
fn test_ccx_transient_tire_section_warm_up_and_cool_down_within_0_05_k() {
    if !ccx_or_skip("test_ccx_transient_tire_section_warm_up_and_cool_down_within_0_05_k") {
        return;
    }
    let (mesh, src, conds) = section_case();
    let pr = props(&mesh, 0.28, 2.185e6);
    let (until, stop) = (60.0, 30.0);
    let started = Instant::now();
    let model = Model::build(&mesh, &pr, &src, &conds).unwrap();
    let mut sys = LinearSystem::new(&model).unwrap();
    let mut opts = TransientOptions::new(until, Some(stop));
    opts.tolerance_k = 1e-4;
    let ours = transient::solve(
        &model,
        &mut sys,
        &vec![20.0; model.n],
        &opts,
        |_, _| {},
        || false,
    )
    .unwrap();
    let our_s = started.elapsed().as_secs_f64();
    // ccx integrates heat transfer with backward Euler (first order): a fine fixed step.
    let dt = 0.5;
    let deck = ccx::deck(
        &mesh,
        &pr,
        &src,
        &conds,
        20.0,
        CcxAnalysis::Transient {
            dt_s: dt,
            until_s: until,
            stop_at_s: Some(stop),
        },
    );
    let (theirs, ccx_s) = ccx::run(&deck, &work("transient"), "transient", model.n).unwrap();
    let d = max_diff(&ours.t, &theirs);
    let peak = ours.t.iter().cloned().fold(f64::MIN, f64::max);
    eprintln!(
        "ccx transient, sources off after {stop} s, to {until} s: max |dT| = {d:.2e} K (peak {peak:.2} C); roadgrip {} steps {our_s:.4} s, ccx {} steps {ccx_s:.3} s",
        ours.steps,
        (until / dt) as usize
    );
    assert!(d < 0.05, "max difference {d} K");
}
