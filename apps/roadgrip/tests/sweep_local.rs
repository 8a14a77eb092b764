//! `roadgrip sweep` on this machine, driven exactly as the command line of issue 18 says.

mod common;
use common::*;

/// The quick study (thermal stage, 2 ambient x 2 pavement x 2 contained-air temperatures):
/// the tables, the shared upstream work computed once, and a physical check of the fitted
/// regression. The steady conduction-convection problem with fixed sources is linear in the
/// boundary temperatures (ambient: convection and radiation of tread and sidewall; pavement:
/// tread contact; contained air: cavity and rim), radiation nearly so over 30 K: raising every
/// boundary temperature by dT raises the tread by dT, so the three coefficients sum to 1,
/// within 1 %: the radiative film 4 eps sigma T^3 (6-8 W/(m^2 K) beside 78 W/(m^2 K) of
/// convection at 70 km/h) grows by a quarter over the range, which moves the tread's rise
/// above its sinks by well under 1 % of dT.
#[test]
fn test_quick_study_local_tables_shared_upstream_and_superposition_of_temperatures() {
    let out = scratch("local");
    let r = roadgrip()
        .arg("sweep")
        .arg(quick_study())
        .args(["--local", "--quiet", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    check(&r, "roadgrip sweep quick.ron --local");
    let s = summary(&out);
    assert_eq!(s["cases"], "8");
    assert_eq!(s["completed"], "8");
    assert_eq!(s["failed"], "0");
    assert_eq!(
        s["upstream_computed"], "2",
        "prony-fit and tire-mesh once: {s:?}"
    );
    assert_eq!(
        s["upstream_reused"], "16",
        "2 shared stages x 8 cases: {s:?}"
    );
    let rows = csv(&out.join("results.csv"));
    assert_eq!(rows.len(), 9);
    assert_eq!(
        rows[0][..4],
        ["case", "ambient_c", "pavement_c", "contained_air_c"].map(String::from)
    );
    assert!(rows[1..]
        .iter()
        .all(|r| r.contains(&"completed".to_string())));
    let cases = std::fs::read_dir(&out)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .file_name()
                .to_string_lossy()
                .starts_with("case-")
        })
        .count();
    assert_eq!(cases, 8);
    let reg = csv(&out.join("regressions.csv"));
    assert_eq!(
        reg[0],
        [
            "response",
            "group",
            "term",
            "coefficient",
            "std_error",
            "adjusted_r2"
        ]
        .map(String::from)
    );
    let coef = |term: &str| -> f64 {
        reg.iter().find(|r| r[2] == term).unwrap()[3]
            .parse()
            .unwrap()
    };
    let terms = ["ambient_c", "pavement_c", "contained_air_c"];
    let sum: f64 = terms.iter().map(|t| coef(t)).sum();
    assert!(
        (sum - 1.0).abs() < 0.01,
        "ambient + pavement + contained-air coefficients {sum}"
    );
    assert!(terms.iter().all(|t| coef(t) > 0.0));
    let adj: f64 = reg[1][5].parse().unwrap();
    assert!(adj > 0.99, "adjusted R^2 {adj}");
    assert!(out.join("report.md").exists());
    assert!(out.join("plots/avg_TREAD-vs-ambient_c.png").exists());
    assert!(out.join("plots/avg_TREAD-vs-pavement_c.svg").exists());

    // The same command again: every case is completed, nothing reruns, same table.
    let before = results_without_times(&out);
    let r = roadgrip()
        .arg("sweep")
        .arg(quick_study())
        .args(["--quiet", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    check(&r, "rerun");
    let s = summary(&out);
    assert_eq!(
        (s["cases_run"].as_str(), s["cases_resumed"].as_str()),
        ("0", "8")
    );
    assert_eq!(results_without_times(&out), before);
    std::fs::remove_dir_all(out).unwrap();
}

#[test]
fn a_dry_run_lists_cases_and_upstream_work_and_writes_nothing() {
    let out = scratch("dry").join("study");
    let r = roadgrip()
        .arg("sweep")
        .arg(repo().join("data/studies/footprint-temperatures.ron"))
        .args(["--dry-run", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    check(&r, "--dry-run");
    let text = String::from_utf8_lossy(&r.stdout);
    assert_eq!(text.matches("case-").count(), 20, "{text}");
    assert!(
        text.contains("tire-static") && text.contains("used by 20 cases"),
        "{text}"
    );
    assert!(!out.exists(), "a dry run writes nothing");
}

#[test]
fn a_bad_study_file_is_refused_before_any_case_runs() {
    let dir = scratch("bad");
    let study = dir.join("bad.ron");
    let default = repo().join("data/scenarios/default.ron");
    let text = std::fs::read_to_string(quick_study())
        .unwrap()
        .replace("../scenarios/default.ron", &default.display().to_string())
        .replace("List([10.0, 40.0])", "List([10.0, -400.0])");
    std::fs::write(&study, text).unwrap();
    let out = dir.join("out");
    let r = roadgrip()
        .arg("sweep")
        .arg(&study)
        .args(["--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(!r.status.success());
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(
        err.contains("bad.ron") && err.contains("parameters.ambient_c"),
        "{err}"
    );
    assert!(!out.exists(), "nothing is written for a refused study");
    std::fs::remove_dir_all(dir).unwrap();
}
