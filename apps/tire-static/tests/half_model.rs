//! The command line's `--full-model`: by default `tire-static` solves the footprint's Newton
//! corrections on the unknowns of the tire's half-turn symmetry and says so; with the flag on
//! all of them. The print is the same either way.

use roadgrip_mechanics::toy::ToyTire;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::{write_document, Document, RunOutcome};
use std::path::{Path, PathBuf};
use std::process::Command;

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("tire-static-half-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A summary row's value.
fn row(dir: &Path, quantity: &str) -> f64 {
    let text = std::fs::read_to_string(dir.join("summary.csv")).unwrap();
    text.lines()
        .find_map(|l| {
            let mut cells = l.split(',');
            (cells.next() == Some(quantity)).then(|| cells.next().unwrap().parse().unwrap())
        })
        .unwrap_or_else(|| panic!("no row {quantity} in {}", dir.display()))
}

#[test]
fn test_full_model_flag_solves_all_unknowns_and_prints_what_the_half_model_prints() {
    let dir = scratch("toy");
    let mesh = dir.join("tire_mesh.ron");
    write_document(
        &mesh,
        &Document::new(
            ToyTire {
                n_theta: 36,
                ..ToyTire::default()
            }
            .mesh(),
            ProvenanceBuilder::new("test", "0").finish(RunOutcome::Completed),
        ),
    )
    .unwrap();
    let run = |name: &str, extra: &[&str]| {
        let out = dir.join(name);
        let o = Command::new(env!("CARGO_BIN_EXE_tire-static"))
            .arg("--mesh")
            .arg(&mesh)
            .args(["--pressure", "200kPa", "--loads", "300N", "--quiet"])
            .args(extra)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        assert!(
            o.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        out
    };
    let half = run("half", &[]);
    let full = run("full", &["--full-model"]);
    let n = row(&full, "unknowns");
    assert_eq!(row(&full, "solved_unknowns"), n);
    assert_eq!(row(&half, "unknowns"), n);
    assert!(
        row(&half, "solved_unknowns") < 0.51 * n,
        "the half model solved {} of {n} unknowns",
        row(&half, "solved_unknowns")
    );
    // the same print: both runs stop within Newton's tolerance of the same equilibrium (the
    // library test of the half model holds them to 1e-6 at a tolerance of 1e-8)
    for q in [
        "deflection",
        "footprint_length",
        "footprint_width",
        "contact_area",
    ] {
        let (a, b) = (row(&full, q), row(&half, q));
        assert!(
            (a - b).abs() <= 1e-4 * a.abs(),
            "{q}: whole tire {a}, half model {b}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
