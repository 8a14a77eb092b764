//! Study files checked and planned before anything runs: bad files refused naming the field,
//! case ids that do not depend on the order of the axes, and upstream work shared by key.

use roadgrip_chain::study::plan::Plan;
use std::path::{Path, PathBuf};

fn studies_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/studies")
}

/// A study text as if it were a file beside the shipped studies (so `base` resolves).
fn plan(text: &str) -> Result<Plan, String> {
    Plan::from_text(&studies_dir().join("test.ron"), text).map_err(|e| e.to_string())
}

const GOOD: &str = r#"(
    name: "t",
    base: "../scenarios/default.ron",
    parameters: [
        Vary(field: "ambient_c", values: List([10.0, 30.0])),
        Vary(field: "pavement_c", values: Range(from: 20.0, to: 40.0, step: 10.0)),
    ],
    stages: ["tire-heat"],
    collect: ["tire-heat.avg_TREAD"],
    regressions: [(formula: "avg_TREAD ~ 1 + ambient_c + pavement_c")],
)"#;

fn refused(text: &str, field: &str) {
    let e = plan(text).expect_err("a bad study must be refused");
    assert!(
        e.contains(field) && e.contains("test.ron"),
        "the message must name the file and `{field}`: {e}"
    );
}

#[test]
fn the_shipped_studies_plan() {
    for (name, cases) in [
        ("quick.ron", 8),
        ("thermal-pt-at.ron", 100),
        ("footprint-temperatures.ron", 20),
        ("band-temperature.ron", 100),
    ] {
        let p = Plan::load(&studies_dir().join(name)).unwrap();
        assert_eq!(p.cases.len(), cases, "{name}");
    }
    assert_eq!(plan(GOOD).unwrap().cases.len(), 6);
}

#[test]
fn an_unknown_study_field_is_refused_naming_it() {
    refused(&GOOD.replace("collect:", "colect:"), "colect");
}

#[test]
fn a_misspelt_field_of_an_inline_base_scenario_is_refused_naming_it() {
    let inline = GOOD.replace(
        r#"base: "../scenarios/default.ron","#,
        r#"base: (name: "b", tyre: "astm-e524", operating: (load_n: 4000, inflation_pa: 200000,
            speed_m_s: 19.4, slip_ratio: 0.2, ambient_c: 20, pavement_c: 25)),"#,
    );
    refused(&inline, "base.tyre");
}

#[test]
fn an_empty_range_is_refused_naming_the_parameter() {
    refused(
        &GOOD.replace("from: 20.0, to: 40.0", "from: 40.0, to: 20.0"),
        "parameters.pavement_c",
    );
}

#[test]
fn a_temperature_below_absolute_zero_is_refused_naming_the_parameter() {
    refused(
        &GOOD.replace("List([10.0, 30.0])", "List([10.0, -300.0])"),
        "parameters.ambient_c",
    );
}

#[test]
fn a_slip_ratio_above_one_is_refused_naming_the_parameter() {
    let text = GOOD.replace(
        r#"Vary(field: "ambient_c", values: List([10.0, 30.0])),"#,
        r#"Vary(field: "ambient_c", values: List([10.0, 30.0])),
        Vary(field: "slip_ratio", values: List([0.1, 1.5])),"#,
    );
    refused(&text, "parameters.slip_ratio");
}

#[test]
fn an_unknown_parameter_is_refused_naming_it() {
    refused(
        &GOOD.replace("\"pavement_c\"", "\"pavement_C\""),
        "parameters.pavement_C",
    );
}

#[test]
fn a_quantity_no_stage_writes_is_refused_naming_the_entry() {
    refused(
        &GOOD.replace(
            "tire-heat.avg_TREAD\"]",
            "tire-heat.avg_TREAD\", \"tire-heat.mu_x\"]",
        ),
        "collect[1]",
    );
    refused(
        &GOOD.replace(
            "tire-heat.avg_TREAD\"]",
            "tire-heat.avg_TREAD\", \"tire-static.contact_area\"]",
        ),
        "collect[1]",
    );
}

#[test]
fn a_regression_on_a_quantity_not_collected_is_refused() {
    refused(
        &GOOD.replace("avg_TREAD ~", "avg_SIDEWALL ~"),
        "regressions[0].formula",
    );
}

#[test]
fn a_regression_with_more_terms_than_cases_per_group_is_refused() {
    let text = GOOD.replace(
        r#"(formula: "avg_TREAD ~ 1 + ambient_c + pavement_c")"#,
        r#"(formula: "avg_TREAD ~ 1 + ambient_c", by: ["pavement_c"])"#,
    );
    refused(&text, "regressions[0].formula");
}

#[test]
fn zipped_lists_of_different_lengths_are_refused() {
    let text = GOOD.replace(
        r#"Vary(field: "ambient_c", values: List([10.0, 30.0])),"#,
        r#"Zip([(field: "ambient_c", values: List([10.0, 30.0])),
                (field: "speed_m_s", values: List([10.0, 20.0, 30.0]))]),"#,
    );
    refused(&text, "parameters.speed_m_s");
}

#[test]
fn case_ids_do_not_depend_on_the_order_of_the_axes() {
    let a = plan(GOOD).unwrap();
    let swapped = GOOD.replace(
        r#"Vary(field: "ambient_c", values: List([10.0, 30.0])),
        Vary(field: "pavement_c", values: Range(from: 20.0, to: 40.0, step: 10.0)),"#,
        r#"Vary(field: "pavement_c", values: List([40.0, 30.0, 20.0])),
        Vary(field: "ambient_c", values: List([30.0, 10.0])),"#,
    );
    let b = plan(&swapped).unwrap();
    let mut ia: Vec<_> = a.cases.iter().map(|c| c.id.clone()).collect();
    let mut ib: Vec<_> = b.cases.iter().map(|c| c.id.clone()).collect();
    assert_ne!(ia, ib, "the order of the cases differs");
    ia.sort();
    ib.sort();
    assert_eq!(ia, ib);
}

#[test]
fn a_study_that_varies_only_temperatures_plans_the_footprint_once() {
    let p = Plan::load(&studies_dir().join("footprint-temperatures.ron")).unwrap();
    let shared = p.shared_work();
    let footprint: Vec<_> = shared
        .iter()
        .filter(|(s, _, _)| s == "tire-static")
        .collect();
    assert_eq!(footprint.len(), 1, "{shared:?}");
    assert_eq!(
        footprint[0].2,
        p.cases.len(),
        "every case uses the one footprint"
    );
    for stage in ["prony-fit", "tire-mesh"] {
        assert_eq!(
            shared.iter().filter(|(s, _, _)| s == stage).count(),
            1,
            "{stage}"
        );
    }
    assert!(
        p.cases
            .iter()
            .all(|c| c.stages.iter().any(|s| s.stage == "tire-heat" && !s.shared)),
        "the thermal stage depends on the temperatures: one per case"
    );
}

#[test]
fn a_study_that_varies_the_load_plans_one_footprint_per_load() {
    let text = GOOD
        .replace(
            r#"stages: ["tire-heat"]"#,
            r#"stages: ["tire-static", "tire-heat"]"#,
        )
        .replace(
            r#"Vary(field: "ambient_c", values: List([10.0, 30.0])),"#,
            r#"Vary(field: "load_n", values: List([3000.0, 4000.0])),"#,
        )
        .replace("1 + ambient_c", "1 + load_n");
    let p = plan(&text).unwrap();
    let n = p
        .shared_work()
        .iter()
        .filter(|(s, _, _)| s == "tire-static")
        .count();
    assert_eq!(n, 2);
}
