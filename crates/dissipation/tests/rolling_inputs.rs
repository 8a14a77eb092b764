//! What `dissipate` makes of a rolling state's rings (thesis eq. 4.40), and what it refuses
//! before any work: a rolling state of another tire than the mesh, a state left by a failed
//! rolling run, impossible effusivities.

use roadgrip_dissipation::viscous::ring_heat_w;
use roadgrip_dissipation::{run, Config};
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::rolling::RingLoss;
use roadgrip_state::rolling::{EnergyBalance, OperatingPoint, PointResult, Rolling, Wrench};
use roadgrip_state::tire_mesh::{Cell2d, Mesh2d, TireMesh};
use roadgrip_state::{write_document, Document, RunOutcome};
use std::path::{Path, PathBuf};

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("roadgrip-dissipate-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A tire mesh of one quad (r 0.30-0.31 m, z 0-0.01 m), no 3D mesh.
fn mesh(name: &str) -> TireMesh {
    TireMesh {
        name: name.into(),
        regions: vec!["TREAD".into()],
        rebar: vec![],
        mesh2d: Mesh2d {
            nodes: vec![[0.3, 0.0], [0.31, 0.0], [0.31, 0.01], [0.3, 0.01]],
            cells: vec![Cell2d::Quad([0, 1, 2, 3])],
            cell_region: vec![0],
            ..Default::default()
        },
        mesh3d: None,
    }
}

/// A rolling state of one point at 20 m/s, 60 rad/s, no rings or contact.
fn rolling(tire: &str) -> Rolling {
    let point = PointResult {
        operating: OperatingPoint {
            speed_m_s: 20.0,
            omega_rad_s: 60.0,
            slip_ratio: 0.0,
            slip_angle_deg: 0.0,
            load_n: 4000.0,
            inflation_pa: 2e5,
            mu: 1.0,
            temperature_c: 25.0,
        },
        wrench: Wrench::default(),
        axle_torque_nm: 0.0,
        rolling_resistance_n: 16.0,
        energy: EnergyBalance::default(),
        loaded_radius_m: 0.3,
        newton_iterations: 3,
        converged: true,
    };
    Rolling {
        tire: tire.into(),
        mesh_file: "tire_mesh.ron".into(),
        material: "m".into(),
        footprint_file: String::new(),
        material_file: String::new(),
        cell_temperature_c: vec![],
        result: point.clone(),
        points: vec![point],
        free_rolling_omega_rad_s: Some(60.0),
        effective_rolling_radius_m: Some(1.0 / 3.0),
        element_energy_per_revolution_j: vec![],
        rings: vec![],
        contact: vec![],
        deformed_nodes_m: vec![],
        definitions: String::new(),
        transient: None,
    }
}

/// Write `payload` as a state file whose run ended with `outcome`.
fn write<T: roadgrip_state::StateKind + serde::Serialize>(
    path: &Path,
    payload: T,
    outcome: RunOutcome,
) {
    write_document(
        path,
        &Document::new(payload, ProvenanceBuilder::new("t", "0").finish(outcome)),
    )
    .unwrap();
}

#[test]
fn a_ring_losing_one_joule_per_turn_heats_at_omega_over_two_pi() {
    let mut r = rolling("t");
    r.result.operating.omega_rad_s = 60.0;
    r.rings = vec![RingLoss {
        section_cell: 1,
        energy_per_revolution_j: 1.0,
        strain_cycle: vec![],
    }];
    let q = ring_heat_w(&r, 3, "r.ron").unwrap();
    assert_eq!(q[0], 0.0);
    assert!((q[1] - 60.0 / std::f64::consts::TAU).abs() < 1e-12);
    // a ring named twice is no ring
    r.rings.push(r.rings[0].clone());
    let e = ring_heat_w(&r, 3, "r.ron").unwrap_err().to_string();
    assert!(e.contains("r.ron") && e.contains("rings[1]"), "{e}");
}

#[test]
fn test_a_rolling_state_of_another_tire_than_the_mesh_is_refused_naming_both() {
    let d = scratch("tire");
    write(
        &d.join("tire_mesh.ron"),
        mesh("piarc-165r15"),
        RunOutcome::Completed,
    );
    write(
        &d.join("rolling.ron"),
        rolling("astm-e524"),
        RunOutcome::Completed,
    );
    let out = d.join("out");
    let e = run(
        &Config::new(d.join("rolling.ron"), d.join("tire_mesh.ron")),
        &out,
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("astm-e524") && e.contains("piarc-165r15") && e.contains("rolling.ron"),
        "{e}"
    );
    assert!(!out.exists(), "nothing is written for a refused run");
}

#[test]
fn test_a_rolling_state_of_a_failed_run_is_refused() {
    let d = scratch("failed");
    write(&d.join("tire_mesh.ron"), mesh("t"), RunOutcome::Completed);
    write(
        &d.join("rolling.ron"),
        rolling("t"),
        RunOutcome::Failed {
            message: "kappa = 0.2: no convergence".into(),
        },
    );
    let out = d.join("out");
    let e = run(
        &Config::new(d.join("rolling.ron"), d.join("tire_mesh.ron")),
        &out,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("rolling.ron") && e.contains("failed"), "{e}");
    assert!(!out.exists());
}

#[test]
fn test_a_negative_effusivity_is_refused_naming_the_flag() {
    let mut cfg = Config::new("r.ron".into(), "m.ron".into());
    cfg.tire_effusivity = -5.0;
    let e = run(&cfg, &scratch("eff").join("out"))
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("--tire-effusivity"), "{e}");
}
