//! Physically impossible or mismatched input is refused before any work starts, with a
//! message naming the option or file, the field and what was expected.

use roadgrip_state::heat_source::{HeatSource, SourceOrigin};
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::{write_document, Document, RunOutcome};
use roadgrip_thermal::sample::annulus;
use roadgrip_thermal::Args;
use std::path::PathBuf;

fn setup(tag: &str) -> (PathBuf, Args) {
    let d = std::env::temp_dir().join(format!(
        "roadgrip-thermal-refuse-{tag}-{}",
        std::process::id()
    ));
    std::fs::create_dir_all(&d).unwrap();
    let mesh = d.join("tire_mesh.ron");
    let prov = ProvenanceBuilder::new("test", "0").finish(RunOutcome::Completed);
    write_document(
        &mesh,
        &Document::new(annulus(0.25, 0.29, 0.01, 6, 2, false, false), prov),
    )
    .unwrap();
    let args = Args {
        mesh,
        region_source: Some("TREAD=50000".into()),
        ambient: Some("20C".into()),
        no_plots: true,
        out: d.join("out"),
        ..Default::default()
    };
    (d, args)
}

fn refused(args: &Args) -> String {
    let e = roadgrip_thermal::run(args).unwrap_err().to_string();
    assert!(
        !args.out.join("temperature.ron").exists(),
        "no result for refused input: {e}"
    );
    e
}

#[test]
fn test_temperature_below_absolute_zero_is_refused() {
    let (_, mut a) = setup("abs0");
    a.ambient = Some("-300C".into());
    let e = refused(&a);
    assert!(
        e.contains("--ambient") && e.contains("absolute zero"),
        "{e}"
    );
    let (_, mut a) = setup("abs0k");
    a.pavement = Some("-1K".into());
    assert!(refused(&a).contains("--pavement"));
}

#[test]
fn test_source_file_for_another_mesh_is_refused() {
    let (d, mut a) = setup("src");
    let src = d.join("heat_source.ron");
    let prov = ProvenanceBuilder::new("test", "0").finish(RunOutcome::Completed);
    let hs = HeatSource {
        mesh_name: "other".into(),
        volumetric_w_m3: vec![1e4; 13],
        surface_flux: vec![],
        total_volumetric_w: 1.0,
        total_surface_w: 0.0,
        origin: SourceOrigin::Computed {
            program: "test".into(),
        },
    };
    write_document(&src, &Document::new(hs, prov)).unwrap();
    a.region_source = None;
    a.source = Some(src);
    let e = refused(&a);
    assert!(
        e.contains("heat_source.ron") && e.contains("volumetric_w_m3") && e.contains("12 cells"),
        "{e}"
    );
}

#[test]
fn test_negative_coefficients_and_properties_are_refused() {
    let (_, mut a) = setup("neg");
    a.h = vec!["CAVITY=-1".into()];
    assert!(refused(&a).contains(">= 0"));
    let (_, mut a) = setup("negk");
    a.k = vec!["TREAD=-0.25".into()];
    assert!(refused(&a).contains("--k TREAD=-0.25"));
    let (_, mut a) = setup("negrc");
    a.rho_c = vec!["TREAD=0".into()];
    assert!(refused(&a).contains("--rho-c"));
    let (_, mut a) = setup("eps");
    a.emissivity = Some(1.2);
    assert!(refused(&a).contains("--emissivity"));
    let (_, mut a) = setup("negq");
    a.region_source = Some("TREAD=-5".into());
    assert!(refused(&a).contains(">= 0 W/m^3"));
}

#[test]
fn test_unknown_region_names_are_refused() {
    let (_, mut a) = setup("reg");
    a.region_source = Some("TRED=50000".into());
    let e = refused(&a);
    assert!(e.contains("TRED") && e.contains("TREAD"), "{e}");
    let (_, mut a) = setup("regk");
    a.k = vec!["BELT=50".into()];
    assert!(refused(&a).contains("no region \"BELT\""));
    let (_, mut a) = setup("set");
    a.h = vec!["ROOF=5".into()];
    assert!(refused(&a).contains("unknown boundary set"));
}

fn material(g_inf_pa: f64, tau_s: f64, poisson: f64) -> roadgrip_state::material::Material {
    use roadgrip_state::material::{FitReport, Material, PronyTerm, Sourced, Wlf};
    let s = |v: f64| Sourced {
        value: v,
        source: "test".into(),
    };
    Material {
        name: "tread".into(),
        g_inf_pa,
        terms: vec![PronyTerm { g_pa: 2.8e6, tau_s }],
        wlf: Wlf {
            c1: 8.86,
            c2_k: 101.6,
            t_ref_c: 30.0,
        },
        poisson: s(poisson),
        density_kg_m3: s(1200.0),
        conductivity_w_mk: s(0.25),
        specific_heat_j_kgk: s(1800.0),
        fit: FitReport::default(),
    }
}

#[test]
fn test_material_with_negative_g_inf_or_tau_or_nu_one_half_is_refused() {
    for (tag, m, field) in [
        ("ginf", material(-1e6, 0.005, 0.45), "g_inf_pa"),
        ("tau", material(1.17e6, -0.005, 0.45), "tau_s"),
        ("nu", material(1.17e6, 0.005, 0.5), "poisson"),
    ] {
        let (d, mut a) = setup(tag);
        let p = d.join("material.ron");
        let prov = ProvenanceBuilder::new("test", "0").finish(RunOutcome::Completed);
        write_document(&p, &Document::new(m, prov)).unwrap();
        a.material = Some(p);
        let e = refused(&a);
        assert!(
            e.contains("material.ron") && e.contains(field),
            "{tag}: {e}"
        );
    }
}

#[test]
fn test_operating_file_below_absolute_zero_names_the_file_field_not_a_flag() {
    let (d, mut a) = setup("opfile");
    let p = d.join("operating.ron");
    let op = roadgrip_state::operating::Operating {
        load_n: 4000.0,
        inflation_pa: 200e3,
        speed_m_s: 19.4,
        slip_ratio: 0.0,
        slip_angle_deg: 0.0,
        ambient_c: -300.0,
        pavement_c: 25.0,
        contained_air_c: Some(35.0),
        interface_mu: None,
        rubber_c: None,
    };
    let prov = ProvenanceBuilder::new("test", "0").finish(RunOutcome::Completed);
    write_document(&p, &Document::new(op, prov)).unwrap();
    a.operating = Some(p);
    a.ambient = None;
    let e = refused(&a);
    assert!(
        e.contains("operating.ron") && e.contains("ambient_c") && !e.contains("--ambient"),
        "{e}"
    );
}

#[test]
fn test_failed_solve_leaves_no_heat_source_marked_completed() {
    let (_, mut a) = setup("nan");
    a.region_source = Some("TREAD=1e308".into());
    let e = refused(&a);
    assert!(
        !a.out.join("heat_source.ron").exists(),
        "heat_source.ron written for a failed run: {e}"
    );
}

#[test]
fn test_interrupted_source_file_is_refused_as_input() {
    let (d, mut a) = setup("srcint");
    let mesh = roadgrip_state::read_document::<roadgrip_state::tire_mesh::TireMesh>(&a.mesh)
        .unwrap()
        .payload;
    let volumes = roadgrip_thermal::model::cell_volumes(&mesh).unwrap();
    let src = roadgrip_thermal::sources::prescribed(&mesh, &[("TREAD".into(), 5e4)], &volumes);
    let p = d.join("heat_source.ron");
    let prov = ProvenanceBuilder::new("dissipate", "0").finish(RunOutcome::Interrupted {
        at: "revolution 2".into(),
    });
    write_document(&p, &Document::new(src, prov)).unwrap();
    a.source = Some(p);
    a.region_source = None;
    let e = refused(&a);
    assert!(
        e.contains("heat_source.ron") && e.contains("interrupted"),
        "{e}"
    );
}
