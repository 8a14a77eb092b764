//! The stage's typed call: the command line only parses into its `Config`, so both write
//! the same material, and the typed call refuses what the command line refused, naming the
//! flag.

mod common;

use common::{fit, scratch, synthetic};
use roadgrip_prony::csv_input::ModulusKind;
use roadgrip_prony::fit::GInf;
use roadgrip_prony::stage::{run, Config, Data};
use roadgrip_state::material::Material;
use roadgrip_state::read_document;

#[test]
fn test_the_command_line_and_the_typed_config_write_the_same_material() {
    let dir = scratch("typed");
    let input = synthetic(&dir);
    fit(
        &input,
        &dir,
        &[
            "--modulus",
            "shear",
            "--tref",
            "303.15K",
            "--max-terms",
            "5",
        ],
    )
    .unwrap();
    let mut cfg = Config::new(Data::File(input.into()));
    cfg.modulus = Some(ModulusKind::Shear);
    cfg.fit.t_ref_c = Some(30.0);
    cfg.fit.max_terms = Some(5);
    cfg.plots = false;
    run(&cfg, &dir.join("typed")).unwrap();
    let read = |d: &str| {
        read_document::<Material>(&dir.join(d).join("material.ron"))
            .unwrap()
            .payload
    };
    let (a, b) = (read("out"), read("typed"));
    assert_eq!(a, b);
    assert!(a.terms.len() <= 5);
    // the embedded set is the same data under another name
    let mut embedded = cfg.clone();
    embedded.data = Data::Embedded;
    run(&embedded, &dir.join("embedded")).unwrap();
    let c = read("embedded");
    assert_eq!(
        (c.g_inf_pa, &c.terms, &c.wlf),
        (a.g_inf_pa, &a.terms, &a.wlf)
    );
}

#[test]
fn test_the_typed_config_refuses_impossible_options_naming_the_flag() {
    let dir = scratch("typed-bad");
    let base = Config::new(Data::Embedded);
    let cases: Vec<(Config, &str)> = vec![
        (
            Config {
                poisson: Some(0.5),
                ..base.clone()
            },
            "--poisson",
        ),
        (
            Config {
                temperature_tolerance_k: -1.0,
                ..base.clone()
            },
            "--temp-tol",
        ),
        (
            {
                let mut c = base.clone();
                c.fit.g_inf = GInf::Fixed(-1.0);
                c
            },
            "--g-inf",
        ),
        (
            {
                let mut c = base.clone();
                c.fit.wlf_c2_k = Some(5.0);
                c
            },
            "--wlf-c2",
        ),
        (
            {
                let mut c = base.clone();
                c.fit.max_terms = Some(0);
                c
            },
            "--max-terms",
        ),
        (
            {
                let mut c = base.clone();
                c.fit.t_ref_c = Some(-300.0);
                c
            },
            "--tref",
        ),
        (
            // a shift table in the fit options would bypass the file the provenance records
            {
                let mut c = base.clone();
                c.fit.shift_factors = Some(("table".into(), vec![(20.0, 0.0), (40.0, -1.0)]));
                c
            },
            "--shift-factors",
        ),
    ];
    for (k, (cfg, flag)) in cases.iter().enumerate() {
        let out = dir.join(format!("case-{k}"));
        let e = run(cfg, &out).unwrap_err().to_string();
        assert!(e.contains(flag), "{flag}: {e}");
        assert!(!out.exists(), "{flag}: nothing is written");
    }
}
