//! The toy tire through inflation and a wheel load.

use roadgrip_fem::solid::NeoHooke;
use roadgrip_mechanics::newton::Options;
use roadgrip_mechanics::tire::{TireMaterials, TireModel};
use roadgrip_mechanics::toy::ToyTire;
use roadgrip_structure::footprint::{run_static, StaticCase};

#[test]
fn test_toy_tire_inflates_and_makes_a_footprint() {
    let mesh = ToyTire::default().mesh();
    let mats = TireMaterials::from_mesh(&mesh, NeoHooke::from_g_nu(1.9e6, 0.45));
    let tm = TireModel::build(&mesh, &mats, "toy").unwrap();
    let case = StaticCase {
        inflation_pa: 2.0e5,
        loads_n: vec![150.0, 300.0],
        options: Options {
            verbose: true,
            initial_increment: 0.5,
            ..Options::default()
        },
    };
    let t = std::time::Instant::now();
    let (res, _) = run_static(&tm, &case, |s| eprintln!("{s}"))
        .map_err(|f| f.error)
        .unwrap();
    eprintln!(
        "{:?} in {:.2} s, {:?}",
        res.points,
        t.elapsed().as_secs_f64(),
        res.timing
    );
    let last = res.points.last().unwrap();
    assert!(last.deflection_m > 0.0 && last.area_m2 > 0.0);
    // the peak nodal pressure bounds the mean from above; the road carries the load
    assert!(last.mean_pressure_pa > 0.0 && last.mean_pressure_pa <= last.peak_pressure_pa);
    assert!(res.points[1].deflection_m > res.points[0].deflection_m);
}
