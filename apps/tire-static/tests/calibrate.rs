//! `tire-static calibrate` over a grid of running-surface widths on a coarse PIARC mesh: one
//! row per trial, and the calibrated spec carries the trial nearest to the measurement.

use std::process::Command;

#[test]
fn test_calibrate_meshes_each_geometry_and_writes_the_best_trial_into_the_spec() {
    let out = std::env::temp_dir().join(format!("tire-static-calibrate-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let o = Command::new(env!("CARGO_BIN_EXE_tire-static"))
        .args(["calibrate", "--preset", "piarc-165r15"])
        .args(["--segments", "24", "--element-size", "14mm"])
        .args([
            "--load",
            "3000N",
            "--ply-grid",
            "9800MPa",
            "--belt-grid",
            "193400MPa",
        ])
        .args([
            "--tread-width-grid",
            "100,140mm",
            "--crown-radius-grid",
            "350mm",
        ])
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    let table = std::fs::read_to_string(out.join("calibration.csv")).unwrap();
    let mut lines = table.lines();
    assert_eq!(
        lines.next().unwrap(),
        "tread_width_mm,crown_radius_mm,e_ply_mpa,e_belt_mpa,length_mm,length_err_pct,width_mm,width_err_pct"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 2, "{table}");
    // the print is about as wide as the running surface: a 40 mm wider one prints wider
    let (narrow, wide) = (&rows[0], &rows[1]);
    assert!(wide[6] > narrow[6] + 20.0, "{table}");
    let score = |r: &Vec<f64>| r[5].hypot(r[7]);
    let best = if score(narrow) <= score(wide) {
        narrow
    } else {
        wide
    };
    let spec = std::fs::read_to_string(out.join("calibrated_tire.ron")).unwrap();
    let field = |name: &str| -> f64 {
        let key = format!("{name}: ");
        let at = spec
            .find(&key)
            .unwrap_or_else(|| panic!("{key} not in the spec"))
            + key.len();
        let v = &spec[at..];
        v[..v.find(',').unwrap()].trim().parse().unwrap()
    };
    assert!((field("tread_width_m") - best[0] / 1e3).abs() < 1e-9);
    assert!((field("tread_crown_radius_m") - 0.35).abs() < 1e-9);
    let summary = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    assert!(summary.contains("calibrated_tread_width"), "{summary}");
    let _ = std::fs::remove_dir_all(&out);
}
