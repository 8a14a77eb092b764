//! tire-roll in the chain: prony-fit's rubber and tire-static's footprint of a coarse PIARC
//! 165R15 (24 segments, 16 mm section elements: about 20 000 unknowns, the footprint within
//! 1 % of the default mesh's), both written as state files, rolled by the steady-rolling stage
//! through files, and its rolling state, tables and summary read back as the dissipation stage
//! and the tests outside the repo read them.

use roadgrip_chain::TireMesher;
use roadgrip_rolling::stage::{run as roll, Config};
use roadgrip_state::footprint::Footprint;
use roadgrip_state::rolling::Rolling;
use roadgrip_state::{read_document, RunOutcome};
use roadgrip_structure::cli::{run_with as press, Args, CaseArgs, RunArgs};

const LOAD_N: f64 = 4000.0;
const MU: f64 = 1.0;

#[test]
fn test_chain_rolling_piarc_rolls_free_and_brakes_through_state_files() {
    let dir = roadgrip_chain_tests::scratch("rolling");
    // the rubber of the embedded PIARC data
    let mat_dir = dir.join("prony-fit");
    roadgrip_prony::stage::run_scenario(None, "shear", 30.0, &mat_dir).unwrap();
    // the static footprint of the coarse tire with that rubber
    let fp_dir = dir.join("tire-static");
    let mut case = CaseArgs::for_tire(None, Some("piarc-165r15".into()), fp_dir.clone());
    case.material = Some(mat_dir.join("material.ron"));
    case.segments = Some(24);
    case.element_size = Some("16mm".into());
    let args = Args {
        command: None,
        run: RunArgs {
            case,
            loads: format!("{LOAD_N}N"),
        },
    };
    press(&args, Some(&TireMesher)).unwrap();
    let footprint = read_document::<Footprint>(&fp_dir.join("footprint.ron"))
        .unwrap()
        .payload;
    // free rolling at 70 km/h, then braking at 2 % slip
    let out = dir.join("tire-roll");
    let mut cfg = Config::new(
        fp_dir.join("footprint.ron"),
        mat_dir.join("material.ron"),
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
}
