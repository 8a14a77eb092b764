//! `tire-static calibrate` over a grid of running-surface widths on a coarse PIARC mesh: one
//! row per trial, and the calibrated spec carries the trial that the code's ranking
//! (`calibration_score`: the larger of the relative length and width errors) puts first.
//!
//! The first run gives the two trials' footprints; the second run is given a "measured" print
//! for which that ranking and the root-sum-square of the two errors pick different trials (by
//! at least 5 % in both scores), so a calibration ranking by anything else than the code's
//! rule picks the other trial and fails the test.

use roadgrip_structure::cli::calibration_score;
use std::path::Path;
use std::process::Command;

/// Rows of `calibration.csv` of a `calibrate` run against the measured print `length` x
/// `width` (mm): (tread width, length, width), mm.
fn calibrate(out: &Path, length_mm: f64, width_mm: f64) -> Vec<[f64; 3]> {
    let _ = std::fs::remove_dir_all(out);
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
        .arg(format!("--length={length_mm}mm"))
        .arg(format!("--width={width_mm}mm"))
        .arg("--out")
        .arg(out)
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
    let rows: Vec<[f64; 3]> = lines
        .map(|l| {
            let r: Vec<f64> = l.split(',').map(|v| v.parse().unwrap()).collect();
            [r[0], r[4], r[6]]
        })
        .collect();
    assert_eq!(rows.len(), 2, "{table}");
    rows
}

/// Index of the row of least `score(length error, width error)` against `measured` (mm).
fn pick(rows: &[[f64; 3]], measured: (f64, f64), score: impl Fn(f64, f64) -> f64) -> usize {
    let s = |r: &[f64; 3]| {
        score(
            (r[1] - measured.0) / measured.0,
            (r[2] - measured.1) / measured.1,
        )
    };
    if s(&rows[0]) <= s(&rows[1]) {
        0
    } else {
        1
    }
}

/// Relative gap between the two rows' scores.
fn gap(rows: &[[f64; 3]], measured: (f64, f64), score: impl Fn(f64, f64) -> f64) -> f64 {
    let s: Vec<f64> = rows
        .iter()
        .map(|r| {
            score(
                (r[1] - measured.0) / measured.0,
                (r[2] - measured.1) / measured.1,
            )
        })
        .collect();
    (s[0] - s[1]).abs() / s[0].min(s[1])
}

#[test]
fn test_calibrate_writes_the_trial_ranked_first_by_the_larger_error_not_the_rss() {
    let out = std::env::temp_dir().join(format!("tire-static-calibrate-{}", std::process::id()));
    let first = calibrate(&out, 160.0, 106.0);
    // the print is about as wide as the running surface: a 40 mm wider one prints wider
    let (narrow, wide) = (first[0], first[1]);
    assert!(wide[2] > narrow[2] + 20.0, "{first:?}");

    // a measured print where the larger error and the root-sum-square disagree, by >= 5 %
    let hypot = |a: f64, b: f64| a.hypot(b);
    let (l0, w0) = (0.5 * (narrow[1] + wide[1]), 0.5 * (narrow[2] + wide[2]));
    let mut measured = None;
    let mut best_margin = 0.05;
    for i in 0..=80 {
        for j in 0..=80 {
            let m = (l0 * (0.6 + 0.01 * i as f64), w0 * (0.6 + 0.01 * j as f64));
            if pick(&first, m, calibration_score) == pick(&first, m, hypot) {
                continue;
            }
            let margin = gap(&first, m, calibration_score).min(gap(&first, m, hypot));
            if margin > best_margin {
                best_margin = margin;
                measured = Some(m);
            }
        }
    }
    let measured = measured.unwrap_or_else(|| {
        panic!("no measured print separates the two rankings for the trials {first:?}")
    });

    let rows = calibrate(&out, measured.0, measured.1);
    let by_code = pick(&rows, measured, calibration_score);
    assert_ne!(
        by_code,
        pick(&rows, measured, hypot),
        "{rows:?} vs {measured:?}"
    );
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
    assert!(
        (field("tread_width_m") - rows[by_code][0] / 1e3).abs() < 1e-9,
        "calibrated tread width {} m, the larger-error ranking picks {} mm of {rows:?} against {measured:?}",
        field("tread_width_m"),
        rows[by_code][0]
    );
    assert!((field("tread_crown_radius_m") - 0.35).abs() < 1e-9);
    let summary = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    assert!(summary.contains("calibrated_tread_width"), "{summary}");
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn test_calibration_score_is_the_larger_error_magnitude() {
    // (10 %, 0) and (8 %, 8 %): the larger error prefers the second, the RSS the first
    assert_eq!(calibration_score(-0.10, 0.0), 0.10);
    assert_eq!(calibration_score(0.08, -0.08), 0.08);
    assert!(calibration_score(0.08, 0.08) < calibration_score(0.10, 0.0));
}
