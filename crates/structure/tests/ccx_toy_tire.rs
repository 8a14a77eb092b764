//! The whole cross-check path on the toy tire (rubber arch, radial carcass, two +-20 deg steel
//! belts): roadgrip's static footprint against CalculiX on the same model (deck of
//! `ccx_deck`, two ccx runs of `ccx_footprint`, the same patch measurement), 150 kPa and
//! 1000 N, ccx's hexahedra C3D8I. Deflection and contact area within 5 % (the issue's
//! criterion for the PIARC tire); inflated radius within 0.1 mm. Measured (roadgrip / ccx):
//! deflection 6.639 / 6.389 mm (-3.8 %), area 20.13 / 19.95 cm2 (-0.9 %), 64 x 33 mm both.
//! With ccx's fully integrated C3D8 the same case gives -9.0 % and -27 %: that element locks
//! in the bending of the nearly incompressible wall. roadgrip's own fully integrated hex8
//! (`Volumetric::PerPoint`, the volumetric energy at every Gauss point as in C3D8) gives 6.176
//! mm against C3D8's 6.042 mm (-2.2 %): the pair is also checked, deflection within 5 % (the
//! print, one or two node rows long on this mesh, is not). Ignored by default (needs `ccx`);
//! `-- --ignored` runs it, and `roadgrip_state::reference_program` says what happens when `ccx`
//! is missing.

use roadgrip_fem::solid::{NeoHooke, Volumetric};
use roadgrip_mechanics::newton::Options;
use roadgrip_mechanics::tire::{TireMaterials, TireModel};
use roadgrip_mechanics::toy::ToyTire;
use roadgrip_state::reference_program::ccx_or_skip;
use roadgrip_structure::ccx_deck::{DeckOptions, HexElement};
use roadgrip_structure::ccx_footprint::ccx_footprint;
use roadgrip_structure::footprint::{run_static, StaticCase};

#[test]
#[ignore = "needs CalculiX (ccx): run with -- --ignored (CI does)"]
fn test_ccx_toy_tire_footprint_matches_roadgrip() {
    if !ccx_or_skip("test_ccx_toy_tire_footprint_matches_roadgrip") {
        return;
    }
    let mesh = ToyTire {
        n_theta: 24,
        n_arch: 16,
        ..ToyTire::default()
    }
    .mesh();
    let mats = TireMaterials::from_mesh(&mesh, NeoHooke::from_g_nu(1.0e6, 0.45));
    let tm = TireModel::build(&mesh, &mats, "toy").unwrap();
    let (pressure, load) = (150e3, 1000.0);
    let case = StaticCase {
        inflation_pa: pressure,
        loads_n: vec![load],
        options: Options {
            initial_increment: 0.5,
            ..Options::default()
        },
        half_model: false,
    };
    let t = std::time::Instant::now();
    let (res, _) = run_static(&tm, &case, |_| ()).map_err(|f| f.error).unwrap();
    let rg_s = t.elapsed().as_secs_f64();
    let rg = res.points.last().unwrap();
    let dir = std::env::temp_dir().join(format!("roadgrip-ccx-toy-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // ccx from roadgrip's first touch, load-controlled to the wheel load
    let ccx = |tm: &TireModel, touch: f64, hex_element| {
        let opts = DeckOptions {
            hex_element,
            ..DeckOptions::default()
        };
        ccx_footprint(
            tm,
            pressure,
            &[load],
            Some(touch),
            None,
            false,
            &opts,
            &dir,
            1,
            |_| (),
        )
        .unwrap()
        .remove(0)
    };
    let c = ccx(&tm, res.inflated_radius_m, HexElement::C3D8I);
    let d = |a: f64, b: f64| (b - a) / a;
    eprintln!(
        "toy tire {} unknowns: inflated radius {:.3} / {:.3} mm, deflection {:.3} / {:.3} mm ({:+.2} %), area {:.2} / {:.2} cm2 ({:+.2} %), length {:.0} / {:.0} mm, width {:.0} / {:.0} mm; roadgrip {rg_s:.2} s, ccx {:.2} s (+ {:.2} s inflation-only run)",
        tm.model.n_dofs(),
        1e3 * res.inflated_radius_m,
        1e3 * c.inflated_radius_m,
        1e3 * rg.deflection_m,
        1e3 * c.deflection_m,
        100.0 * d(rg.deflection_m, c.deflection_m),
        1e4 * rg.area_m2,
        1e4 * c.patch.area_m2,
        100.0 * d(rg.area_m2, c.patch.area_m2),
        1e3 * rg.length_m,
        1e3 * c.patch.length_m,
        1e3 * rg.width_m,
        1e3 * c.patch.width_m,
        c.wall_s,
        c.inflation_wall_s
    );
    assert!(
        (res.inflated_radius_m - c.inflated_radius_m).abs() < 0.1e-3,
        "inflated radius"
    );
    assert!(
        d(rg.deflection_m, c.deflection_m).abs() < 0.05,
        "deflection"
    );
    assert!(d(rg.area_m2, c.patch.area_m2).abs() < 0.05, "contact area");

    // the like-for-like pair: roadgrip's fully integrated hex8 against ccx's C3D8
    let mut tm = tm;
    tm.model.volumetric = Volumetric::PerPoint;
    let (res, _) = run_static(&tm, &case, |_| ()).map_err(|f| f.error).unwrap();
    let rg = res.points.last().unwrap();
    let c = ccx(&tm, res.inflated_radius_m, HexElement::C3D8);
    eprintln!(
        "per-point hex8 / ccx C3D8: deflection {:.3} / {:.3} mm ({:+.2} %)",
        1e3 * rg.deflection_m,
        1e3 * c.deflection_m,
        100.0 * d(rg.deflection_m, c.deflection_m)
    );
    assert!(
        d(rg.deflection_m, c.deflection_m).abs() < 0.05,
        "deflection, per-point hex8 vs C3D8"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
