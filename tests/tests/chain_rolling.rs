//! tire-roll in the chain: prony-fit's rubber and tire-static's footprint of a coarse PIARC
//! 165R15 (24 segments, 16 mm section elements: about 20 000 unknowns, the footprint within
//! 1 % of the default mesh's), both written as state files, rolled by the steady-rolling stage
//! through files, and its rolling state, tables and summary read back as the tests outside the
//! repo read them; then the dissipation stage turns the rolling state into heat sources on the
//! thermal mesh's section and the thermal stage solves with them; and the transient stage rolls
//! the braking state over an SMA patch through files, its state read by the dissipation stage.

use roadgrip_chain::thermo_loop::{passes, warm_up, LoopInputs, LoopOptions};
use roadgrip_chain_tests::coarse_piarc_footprint;
use roadgrip_dissipation::{run as dissipate, Config as DissipationConfig};
use roadgrip_rolling::stage::{run as roll, Config};
use roadgrip_state::footprint::Footprint;
use roadgrip_state::heat_source::{HeatSource, SourceOrigin};
use roadgrip_state::material::Material;
use roadgrip_state::operating::Operating;
use roadgrip_state::rolling::{PointResult, Rolling};
use roadgrip_state::tire_mesh::TireMesh;
use roadgrip_state::{read_document, write_document, RunOutcome};
use std::path::{Path, PathBuf};

const LOAD_N: f64 = 4000.0;
const MU: f64 = 1.0;

#[test]
fn test_chain_rolling_piarc_rolls_free_and_brakes_through_state_files() {
    let dir = roadgrip_chain_tests::scratch("rolling");
    // the rubber of the embedded PIARC data
    let material = roadgrip_chain_tests::embedded_material(&dir.join("prony-fit"));
    let fp_dir = coarse_piarc_footprint(&dir, &material, LOAD_N);
    let footprint = read_document::<Footprint>(&fp_dir.join("footprint.ron"))
        .unwrap()
        .payload;
    // free rolling at 70 km/h, then braking at 2 % slip
    let out = dir.join("tire-roll");
    let mut cfg = Config::new(
        fp_dir.join("footprint.ron"),
        material.clone(),
        70.0 / 3.6,
        MU,
    );
    cfg.slip_ratios = vec![0.02];
    cfg.quiet = true;
    let summary = roll(&cfg, &out).unwrap();

    let doc = read_document::<Rolling>(&out.join("rolling.ron")).unwrap();
    assert_eq!(doc.provenance.outcome, RunOutcome::Completed);
    let st = doc.payload;
    assert_eq!(st.points.len(), 2, "free rolling and one slip point");
    let (free, braking) = (&st.points[0], &st.points[1]);
    assert!(free.converged && braking.converged);
    // the load held, within the solver's tolerance
    assert!(
        (free.wrench.fz_n - LOAD_N).abs() < 1e-3 * LOAD_N,
        "Fz {}",
        free.wrench.fz_n
    );
    // free rolling: no axle torque (the secant's tolerance), the dashpots take power, the road
    // holds the tire back, and R_e lies between the loaded and the inflated radius
    assert!(free.axle_torque_nm.abs() < 1e-3 * LOAD_N * free.loaded_radius_m);
    assert!(free.energy.viscous_w > 0.0 && free.wrench.fx_n < 0.0);
    let r_e = st.effective_rolling_radius_m.unwrap();
    assert!(
        r_e > free.loaded_radius_m && r_e < footprint.inflated_radius_m,
        "R_e {r_e}, loaded {}, inflated {}",
        free.loaded_radius_m,
        footprint.inflated_radius_m
    );
    // braking: a larger braking force, within the friction limit mu Fz
    assert!(braking.wrench.fx_n < free.wrench.fx_n);
    assert!(braking.wrench.fx_n.abs() <= MU * braking.wrench.fz_n * (1.0 + 1e-3));

    let csv = std::fs::read_to_string(out.join("operating_points.csv")).unwrap();
    assert!(csv.starts_with(
        "slip_ratio,slip_angle_deg,omega_rad_s,fx_n,fy_n,fz_n,mx_nm,my_nm,mz_nm,rolling_resistance_n,dissipation_w"
    ));
    assert_eq!(csv.lines().count(), 3);
    for row in [
        "effective_rolling_radius",
        "rolling_resistance_coefficient",
        "longitudinal_slip_stiffness",
        "fx_over_fz",
        "fy_over_fz",
        "wall_time",
    ] {
        assert!(summary.get(row).is_some(), "summary row {row}");
    }
    let rrc: f64 = summary
        .get("rolling_resistance_coefficient")
        .unwrap()
        .parse()
        .unwrap();
    // passenger tires: 0.005-0.015 (ISO 28580); the coarse mesh only has to land in the range
    assert!(rrc > 0.002 && rrc < 0.03, "C_rr {rrc}");
    assert!(out.join("tire_roll.vtu").exists());
    // with a slip point the run also writes its free rolling; a run started from it finds the
    // same two points without rolling up from the footprint
    let free_state = read_document::<Rolling>(&out.join("rolling_free.ron"))
        .unwrap()
        .payload;
    assert_eq!(free_state.result.operating.slip_ratio, 0.0);
    let mut warm = cfg.clone();
    warm.start = Some(out.join("rolling_free.ron"));
    roll(&warm, &dir.join("tire-roll-warm")).unwrap();
    let again = read_document::<Rolling>(&dir.join("tire-roll-warm/rolling.ron"))
        .unwrap()
        .payload;
    for (a, b) in again.points.iter().zip(&st.points) {
        assert!(
            (a.wrench.fx_n - b.wrench.fx_n).abs() < 2e-3 * LOAD_N,
            "Fx {} vs {}",
            a.wrench.fx_n,
            b.wrench.fx_n
        );
    }
    // a state that ends braking is no free rolling to start from
    let mut from_braking = cfg.clone();
    from_braking.start = Some(out.join("rolling.ron"));
    let e = roll(&from_braking, &dir.join("tire-roll-start"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("--start") && e.contains("not free rolling"),
        "{e}"
    );

    dissipate_and_heat(
        &dir,
        &out.join("rolling.ron"),
        &fp_dir.join("tire_mesh.ron"),
        braking,
    );
    transient_over_sma(
        &dir,
        &out.join("rolling.ron"),
        &fp_dir.join("tire_mesh.ron"),
    );
}

/// `tire-roll transient` from the braking state `rolling` over 10 mm of an SMA patch (a short
/// run: the chain through files, not the friction figures, which need the default mesh).
fn transient_over_sma(dir: &Path, rolling: &Path, mesh: &Path) {
    use clap::Parser;
    let surf = dir.join("pave-surface");
    let args = roadgrip_pavement::cli::Args::parse_from([
        "pave-surface",
        "--mix",
        "SMA",
        "--seed",
        "1",
        "--size",
        "40x30mm",
        "--dx",
        "0.5mm",
        "--out",
        surf.to_str().unwrap(),
    ]);
    roadgrip_pavement::cli::run(&args).unwrap();
    let mut cfg = roadgrip_rolling::transient::Config::new(
        rolling.to_path_buf(),
        Some(surf.join("surface.ron")),
        0.02,
        0.01,
    );
    cfg.settle_m = 0.005;
    cfg.quiet = true;
    cfg.plots = false;
    cfg.frames = 2;
    let out = dir.join("tire-roll-transient");
    let summary = roadgrip_rolling::transient::run::run(&cfg, &out).unwrap();
    let doc = read_document::<Rolling>(&out.join("rolling.ron")).unwrap();
    assert_eq!(doc.provenance.outcome, RunOutcome::Completed);
    let st = doc.payload;
    let tr = st.transient.as_ref().expect("a transient record");
    // the run's own mesh, revolved again fine over the arc the tire turns through, written
    // beside the state, which names it; the steady state's mesh is fine over the patch only
    let steady = read_document::<Rolling>(rolling).unwrap().payload;
    let planes = |path: &Path| {
        let m = read_document::<TireMesh>(path).unwrap().payload;
        let m3 = m.mesh3d.unwrap();
        (m3.section_angles_rad.len(), m3.nodes.len(), m3.cells.len())
    };
    let steady_dir = rolling.parent().unwrap();
    let (steady_planes, _, _) = planes(&steady_dir.join(&steady.mesh_file));
    let run_mesh = out.join("transient_mesh.ron");
    let (run_planes, run_nodes, run_cells) = planes(&run_mesh);
    assert!(
        run_planes > steady_planes,
        "{run_planes} planes against {steady_planes}"
    );
    assert_eq!(
        Path::new(&st.mesh_file),
        std::fs::canonicalize(&run_mesh).unwrap()
    );
    assert_eq!(st.deformed_nodes_m.len(), run_nodes);
    assert_eq!(tr.elements, run_cells);
    // the load held by the servo, the energy account closed, braking friction below mu
    assert!(
        (st.result.wrench.fz_n / LOAD_N - 1.0).abs() < 0.1,
        "Fz {}",
        st.result.wrench.fz_n
    );
    assert!(
        tr.worst_energy_error < 0.01,
        "energy error {}",
        tr.worst_energy_error
    );
    assert!(
        tr.mu_x[0] < 0.0 && tr.mu_x[0] > -1.2 * MU,
        "mu_x {}",
        tr.mu_x[0]
    );
    assert!((tr.mu_hysteretic + tr.mu_interface - tr.mu_x[0]).abs() < 1e-9);
    let head = std::fs::read_to_string(out.join("history.csv")).unwrap();
    assert!(head.starts_with(
        "t_s,x_m,fx_n,fy_n,fz_n,mx_nm,my_nm,mz_nm,mu_x,mu_y,mu_hysteretic,mu_interface"
    ));
    for row in [
        "mu_x",
        "mu_y",
        "mu_hysteretic",
        "mu_interface",
        "energy_error",
        "hourglass_fraction",
        "time_step",
        "steps",
        "element_updates_per_s",
        "wall_time",
    ] {
        assert!(summary.get(row).is_some(), "summary row {row}");
    }
    assert!(out.join("tire_roll.pvd").exists() && out.join("frames/tire_001.vtu").exists());
    // the dissipation stage reads the transient state as a steady one
    let diss = dissipate(
        &DissipationConfig::new(out.join("rolling.ron"), mesh.to_path_buf()),
        &dir.join("dissipate-transient"),
    )
    .unwrap();
    let num = |row: &str| -> f64 { diss.get(row).unwrap().parse().unwrap() };
    let heat = num("heat_viscous");
    assert!(heat > 0.0 && heat.is_finite(), "heat_viscous {heat}");
    // the tire turns through the patch during the window: all of the window's dashpot and
    // friction power reaches the dissipation stage, not only that of the middle's print
    let energy = &st.result.energy;
    assert!(
        (heat / energy.viscous_w - 1.0).abs() < 1e-9,
        "heat_viscous {heat} W against the run's {} W",
        energy.viscous_w
    );
    let friction = num("friction_power");
    assert!(
        (friction / energy.friction_w - 1.0).abs() < 1e-9,
        "friction_power {friction} W against the run's {} W",
        energy.friction_w
    );
    // a run held to an energy error it cannot keep stops at once, says where, and its state
    // records the failure
    let mut strict = cfg.clone();
    strict.max_energy_error = 1e-14;
    let failed = dir.join("tire-roll-transient-strict");
    let e = roadgrip_rolling::transient::run::run(&strict, &failed)
        .unwrap_err()
        .to_string();
    assert!(e.contains("energy error") && e.contains("at step"), "{e}");
    let doc = roadgrip_state::read_record::<Rolling>(&failed.join("rolling.ron")).unwrap();
    assert!(
        matches!(&doc.provenance.outcome, RunOutcome::Failed { message } if message.contains("energies")),
        "{:?}",
        doc.provenance.outcome
    );
    assert!(failed.join("history.csv").exists());
    // a transient state is no start for another transient run
    let mut again = cfg.clone();
    again.from = out.join("rolling.ron");
    let e = roadgrip_rolling::transient::run::run(&again, &dir.join("tire-roll-transient-2"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("a transient state"), "{e}");
}

/// The tire-mesh stage's PIARC mesh (the thermal stage's section) in `dir/tire-mesh`.
fn thermal_mesh(dir: &Path) -> PathBuf {
    let mesh_dir = dir.join("tire-mesh");
    roadgrip_chain_tests::piarc_mesh(mesh_dir.clone());
    mesh_dir.join("tire_mesh.ron")
}

/// The heat sources of the braking point on the rolling mesh's own section (the identity
/// map) and on the tire-mesh stage's finer section, and the thermal stage on the latter.
fn dissipate_and_heat(dir: &Path, rolling: &Path, rolling_mesh: &Path, point: &PointResult) {
    let thermal_mesh = thermal_mesh(dir);
    let num = |s: &roadgrip_state::summary::Summary, q: &str| -> f64 {
        s.get(q)
            .unwrap_or_else(|| panic!("summary row {q}"))
            .parse()
            .unwrap()
    };
    let viscous = point.energy.viscous_w;
    for (name, mesh) in [("own", rolling_mesh), ("thermal", thermal_mesh.as_path())] {
        let mut cfg = DissipationConfig::new(rolling.to_path_buf(), mesh.to_path_buf());
        cfg.plots = name == "thermal";
        let out = dir.join(format!("dissipate-{name}"));
        let s = dissipate(&cfg, &out).unwrap();
        // the rings' dashpot heat is the rolling state's dissipation, and no heat is lost on
        // the way to the section
        assert!(num(&s, "mapping_error") < 1e-9, "{name}");
        assert!(
            (num(&s, "heat_viscous") - viscous).abs() < 1e-9 * viscous,
            "{name}: {} vs {viscous}",
            num(&s, "heat_viscous")
        );
        let patch = num(&s, "friction_power");
        assert!((patch - point.energy.friction_w).abs() < 1e-9 * patch.max(1.0));
        let share = num(&s, "friction_share_tire");
        assert!((num(&s, "heat_friction") - share * patch).abs() < 1e-9 * patch.max(1.0));
        // the dissipated power against the power the road and axle put in, as the rolling
        // stage balanced them (this coarse mesh closes that balance to only about 25 % at
        // 2 % slip; it converges with refinement: docs/validation.md)
        let (from_loss, from_axle) = (
            num(&s, "rolling_resistance_from_dissipation"),
            num(&s, "rolling_resistance_from_axle"),
        );
        let error = (from_axle - from_loss) / from_axle.abs().max(from_loss.abs());
        assert!(
            (error - point.energy.relative_error).abs() < 1e-9,
            "{from_loss} vs {from_axle}: {error} vs {}",
            point.energy.relative_error
        );
        let doc = read_document::<HeatSource>(&out.join("heat_source.ron")).unwrap();
        assert!(matches!(doc.payload.origin, SourceOrigin::Computed { .. }));
        if name == "thermal" {
            assert!(
                out.join("heat_rate_field.png").exists() && out.join("tread_flux.csv").exists()
            );
            // the thermal stage on these sources generates exactly their heat
            let heat = roadgrip_thermal::Args {
                mesh: thermal_mesh.clone(),
                source: Some(out.join("heat_source.ron")),
                no_plots: true,
                out: dir.join("tire-heat"),
                ..Default::default()
            };
            let t = roadgrip_thermal::run(&heat).unwrap();
            let total = num(&s, "heat_total");
            assert!(
                (num(&t, "heat_generated") - total).abs() < 1e-6 * total,
                "{} vs {total}",
                num(&t, "heat_generated")
            );
        }
    }
}

#[test]
fn test_loop_on_a_rubber_without_temperature_dependence_settles_after_one_pass() {
    let dir = roadgrip_chain_tests::scratch("loop");
    // the embedded PIARC rubber with its WLF switched off (c1 = 0: a_T = 1 at any temperature)
    let fitted = roadgrip_chain_tests::embedded_material(&dir.join("prony-fit"));
    let mut doc = read_document::<Material>(&fitted).unwrap();
    doc.payload.wlf.c1 = 0.0;
    let material = dir.join("material.ron");
    write_document(&material, &doc).unwrap();
    let inputs = LoopInputs {
        footprint: coarse_piarc_footprint(&dir, &material, LOAD_N).join("footprint.ron"),
        material,
        mesh: thermal_mesh(&dir),
        operating: Operating {
            load_n: LOAD_N,
            inflation_pa: 2e5,
            speed_m_s: 70.0 / 3.6,
            slip_ratio: 0.0,
            slip_angle_deg: 0.0,
            ambient_c: 20.0,
            pavement_c: 25.0,
            contained_air_c: Some(35.0),
            interface_mu: Some(MU),
            rubber_c: None,
        },
    };
    let opts = LoopOptions {
        max_passes: 4,
        relaxation: 0.5,
        quiet: true,
        plots: false,
    };
    let out = dir.join("loop");
    let r = passes(&inputs, &out, &opts).unwrap();
    // the rubber does not feel the temperatures of pass 1, so pass 2 (started from pass 1's
    // free rolling) finds it again, to the solver's tolerance: settled at the first comparison
    assert!(r.settled, "{:?}", r.passes);
    assert_eq!(r.passes.len(), 2);
    let p = &r.passes[1];
    assert!(p.temperature_change_k.unwrap() < 0.1, "{p:?}");
    assert!(p.mu_change.unwrap().abs() < 2e-4, "{p:?}");
    // the dissipated heat warms the tread above the air and road
    assert!(
        r.passes[0].heat_total_w > 0.0 && r.passes[0].tire_band_c > 25.0,
        "{:?}",
        r.passes[0]
    );
    // pass 2 rolled the rubber at pass 1's temperatures, not the footprint's
    let rolled = |n: usize| {
        read_document::<Rolling>(&out.join(format!("pass-{n}/tire-roll/rolling.ron")))
            .unwrap()
            .payload
            .result
            .operating
            .temperature_c
    };
    assert!(
        (rolled(2) - rolled(1)).abs() > 1.0,
        "{} {}",
        rolled(1),
        rolled(2)
    );
    // the warm-up and cool-down on the last pass's sources: the tread rises to 95 % of its
    // steady rise within the hour and comes back down after the stop; the distance is the
    // time at the speed
    let w = warm_up(
        &inputs,
        &out.join("pass-2/dissipate/heat_source.ron"),
        &out,
        false,
    )
    .unwrap();
    let t95 = w.time_s.expect("the tread reaches 95 % of its rise");
    assert!(t95 > 10.0 && t95 < 3600.0, "{w:?}");
    assert!((w.distance_m.unwrap() - t95 * 70.0 / 3.6).abs() < 1e-6 * t95 * 20.0);
    assert!(
        w.cool_down_s.is_some_and(|t| t > 10.0 && t < 3600.0),
        "{w:?}"
    );
    // a second run reads the complete passes back
    let again = passes(&inputs, &out, &opts).unwrap();
    assert!(again.settled && again.passes.iter().all(|p| p.reused));
    assert_eq!(
        again.passes,
        r.passes
            .iter()
            .cloned()
            .map(|mut p| {
                p.reused = true;
                p
            })
            .collect::<Vec<_>>()
    );
}
