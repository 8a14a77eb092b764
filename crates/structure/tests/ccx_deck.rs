//! The CalculiX deck writer and result reader on a block pressed by the rigid road, against
//! the closed-form homogeneous compression of the decoupled neo-Hookean rubber (with a fibre
//! layer along the load on one side face, fibre stress only).
//!
//! Block 0.1 x 0.1 x 0.05 m (2 x 2 x 2 hex8), top face held in z (laterally free, rigid
//! motions removed), the frictionless road below lifted to touch and then loaded to F by load
//! control. Uniaxial stress: lateral stretch mu from sigma_lateral = 0, axial stretch lambda
//! from the load; the cord layer (E A / s per unit width, along z on the face x = 0) adds
//! N w lambda with N = E A / s (lambda^2 - 1) / 2 (Green-Lagrange fibre strain). The road
//! rises by the gap, the shortening h (1 - lambda) and the penalty penetration p / k.
//! Ignored by default (needs `ccx`); `-- --ignored` runs it,
//! and `roadgrip_state::reference_program` says what happens when `ccx` is missing.

use roadgrip_fem::solid::{FibreLayer, NeoHooke};
use roadgrip_mechanics::meshgen::{Grid, Side};
use roadgrip_mechanics::model::{tributary_areas, Contact, FibreReference, Membrane, Model};
use roadgrip_mechanics::road::Road;
use roadgrip_state::reference_program::ccx_or_skip;
use roadgrip_structure::ccx_deck::{
    write_deck, DeckOptions, RoadDrive, RoadLoad, CONTACT_SET, ROAD_SET,
};
use roadgrip_structure::ccx_results::run_ccx;

const L: f64 = 0.1;
const H: f64 = 0.05;
const GAP: f64 = 2.0e-3;
const PENALTY: f64 = 5.0e11;

/// Cauchy stress (axial, lateral) of the decoupled neo-Hookean rubber in uniaxial stretch
/// lambda (z) with lateral stretch mu (x, y), Pa.
fn stress(m: &NeoHooke, lambda: f64, mu: f64) -> (f64, f64) {
    let j = lambda * mu * mu;
    let c = j.powf(-2.0 / 3.0);
    let (ba, bt) = (c * lambda * lambda, c * mu * mu);
    let i1 = (ba + 2.0 * bt) / 3.0;
    let vol = m.k * (j - 1.0);
    (m.g / j * (ba - i1) + vol, m.g / j * (bt - i1) + vol)
}

fn bisect(mut lo: f64, mut hi: f64, f: impl Fn(f64) -> f64) -> f64 {
    let flo = f(lo);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if (f(mid) > 0.0) == (flo > 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// (lambda, mu, contact pressure on the current area) at compressive load `f`.
fn closed_form(m: &NeoHooke, cord: f64, f: f64) -> (f64, f64, f64) {
    let mu_of = |lambda: f64| bisect(0.9, 1.1, |mu| stress(m, lambda, mu).1);
    let load = |lambda: f64| {
        let mu = mu_of(lambda);
        let rubber = stress(m, lambda, mu).0 * mu * mu * L * L;
        let fibre = cord * L * lambda * 0.5 * (lambda * lambda - 1.0);
        -(rubber + fibre) - f
    };
    let lambda = bisect(0.8, 1.0, load);
    let mu = mu_of(lambda);
    (lambda, mu, -stress(m, lambda, mu).0)
}

fn block(
    with_cords: Option<(FibreReference, f64)>,
) -> (Model, Vec<roadgrip_mechanics::model::Face>) {
    let g = Grid::block([2, 2, 2], [L, L, H]);
    let rubber = NeoHooke::from_g_nu(1.0e6, 0.45);
    let mut m = Model::new(
        g.nodes.clone(),
        g.hexes
            .iter()
            .map(|h| roadgrip_mechanics::model::Solid::Hex(*h))
            .collect(),
        rubber,
    );
    m.fix_where(&[2], |p| (p[2] - H).abs() < 1e-12);
    m.fix_where(&[0, 1], |p| {
        (p[2] - H).abs() < 1e-12 && (p[0] - L / 2.0).abs() < 1e-12 && (p[1] - L / 2.0).abs() < 1e-12
    });
    m.fix_where(&[1], |p| {
        (p[2] - H).abs() < 1e-12 && (p[0] - L).abs() < 1e-12 && (p[1] - L / 2.0).abs() < 1e-12
    });
    m.dedup_fixed();
    if let Some((reference, angle)) = with_cords {
        m.layers = vec![FibreLayer {
            youngs_pa: 1.0e9,
            area_m2: 1.0e-6,
            spacing_m: 3.0e-3,
        }];
        m.fibre_reference = reference;
        for f in g.faces(Side::IMin) {
            let n = f.nodes();
            m.membranes.push(Membrane {
                nodes: [n[0], n[1], n[2], n[3]],
                layer: 0,
                angle_rad: angle,
            });
        }
    }
    let faces = g.faces(Side::KMin);
    let nodes = g.side_nodes(Side::KMin);
    let areas = tributary_areas(&m.nodes, &faces, &nodes);
    m.contact = Some(Contact {
        nodes,
        areas,
        penalty_pa_m: PENALTY,
        smoothing_m: 0.0,
        road: Road::Plane { z0_m: -GAP },
        friction: None,
    });
    (m, faces)
}

fn check(name: &str, with_cords: Option<(FibreReference, f64)>) {
    let (m, faces) = block(with_cords);
    let load = 1500.0;
    let opts = DeckOptions {
        road: Some(RoadLoad {
            rise_m: GAP + 0.2e-3,
            drive: RoadDrive::Force(load),
        }),
        ..DeckOptions::default()
    };
    let deck = write_deck(&m, &faces, &opts).unwrap();
    let dir =
        std::env::temp_dir().join(format!("roadgrip-ccx-block-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let run = run_ccx(&dir, "block", &deck.text, 1).unwrap();
    assert_eq!(run.error, None);
    let road = run.dat.last("displacements", ROAD_SET).unwrap();
    assert!(
        (road.time - 3.0).abs() < 1e-9,
        "load step finished: time {}",
        road.time
    );
    let rise = road.rows[0].1[2];
    let cord = m.layers.first().map_or(0.0, |l| l.stiffness());
    let (lambda, mu, p) = closed_form(&m.materials[0], cord, load);
    let expect = GAP + H * (1.0 - lambda) + p / PENALTY;
    // the contact pressure of every bottom node, and the nodes' lateral motion (mu - 1) x
    let cs = run.dat.last("contact stress", "").unwrap();
    let u = run.dat.last("displacements", CONTACT_SET).unwrap();
    let corner = u
        .rows
        .iter()
        .find(|(n, _)| {
            let x = m.nodes[*n as usize - 1];
            x[0].abs() < 1e-12 && x[1].abs() < 1e-12
        })
        .unwrap();
    eprintln!(
        "{name}: road rise {:.6e} m vs closed form {expect:.6e} m (lambda {lambda:.6}, mu {mu:.6}); contact pressure {:.4e}..{:.4e} Pa vs {p:.4e}; corner ux {:.4e} vs {:.4e} m; ccx {:.2} s",
        rise,
        cs.rows.iter().map(|r| r.1[0]).fold(f64::INFINITY, f64::min),
        cs.rows.iter().map(|r| r.1[0]).fold(0.0, f64::max),
        corner.1[0],
        -(mu - 1.0) * L / 2.0,
        run.wall_s
    );
    // shortening within 0.5 % (the hex8 mesh represents the homogeneous field exactly; the
    // tolerance covers ccx's convergence tolerance and, with cords, the larger penetration of
    // the edge nodes that carry the cord force)
    let short = rise - GAP - p / PENALTY;
    assert!(
        (short - H * (1.0 - lambda)).abs() < 5e-3 * H * (1.0 - lambda),
        "{name}: shortening {short} vs {}",
        H * (1.0 - lambda)
    );
    // every bottom node touches; ccx's pressure acts on the current area (mu^2 x the
    // reference tributary area), so the nodal pressures carry the load to 1 %; without
    // cords the pressure is uniform to 1 % (the cords load the nodes of their edge)
    let c = m.contact.as_ref().unwrap();
    assert_eq!(cs.rows.len(), c.nodes.len());
    let total: f64 = cs
        .rows
        .iter()
        .map(|(n, v)| {
            let k = c.nodes.iter().position(|&i| i + 1 == *n).unwrap();
            v[0] * c.areas[k] * mu * mu
        })
        .sum();
    assert!(
        (total - load).abs() < 0.01 * load,
        "{name}: contact force {total} N"
    );
    if cord == 0.0 {
        for (_, v) in &cs.rows {
            assert!(
                (v[0] - p).abs() < 0.01 * p,
                "{name}: pressure {} vs {p}",
                v[0]
            );
        }
    }
    assert!((corner.1[0] + (mu - 1.0) * L / 2.0).abs() < 0.01 * (mu - 1.0) * L / 2.0);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
#[ignore = "needs CalculiX (ccx): run with -- --ignored (CI does)"]
fn test_ccx_rubber_block_pressed_by_rigid_road_matches_uniaxial_neo_hooke() {
    if !ccx_or_skip("test_ccx_rubber_block_pressed_by_rigid_road_matches_uniaxial_neo_hooke") {
        return;
    }
    check("rubber", None);
}

#[test]
#[ignore = "needs CalculiX (ccx): run with -- --ignored (CI does)"]
fn test_ccx_block_with_cords_along_the_load_matches_fibre_only_rule_of_mixtures() {
    if !ccx_or_skip("test_ccx_block_with_cords_along_the_load_matches_fibre_only_rule_of_mixtures")
    {
        return;
    }
    // cords along z: the fixed reference z at angle 0, and the reference y turned by 90 deg
    // about the face normal (-x): both the same cords; their transverse stiffness (an
    // isotropic membrane would be as stiff along y, restraining the Poisson expansion of the
    // face) must not show
    check(
        "cords-z",
        Some((FibreReference::Fixed([0.0, 0.0, 1.0]), 0.0)),
    );
    check(
        "cords-y-turned",
        Some((FibreReference::Fixed([0.0, 1.0, 0.0]), -90f64.to_radians())),
    );
}

#[test]
#[ignore = "needs CalculiX (ccx): run with -- --ignored (CI does)"]
fn test_ccx_block_under_road_displacement_control_reacts_the_closed_form_load() {
    if !ccx_or_skip("test_ccx_block_under_road_displacement_control_reacts_the_closed_form_load") {
        return;
    }
    // the road lifted to the closed-form rise of 1500 N: its reaction is that load
    let (m, faces) = block(None);
    let load = 1500.0;
    let (lambda, _, p) = closed_form(&m.materials[0], 0.0, load);
    let rise = GAP + H * (1.0 - lambda) + p / PENALTY;
    let opts = DeckOptions {
        road: Some(RoadLoad {
            rise_m: GAP + 0.2e-3,
            drive: RoadDrive::Height(rise),
        }),
        ..DeckOptions::default()
    };
    let deck = write_deck(&m, &faces, &opts).unwrap();
    let dir = std::env::temp_dir().join(format!("roadgrip-ccx-block-{}-dc", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let run = run_ccx(&dir, "block", &deck.text, 1).unwrap();
    assert_eq!(run.error, None);
    let f = run.dat.last("forces", ROAD_SET).unwrap();
    assert!((f.time - 3.0).abs() < 1e-9);
    let fz = f.rows[0].1[2].abs();
    eprintln!("displacement control: road reaction {fz:.3} N vs {load} N");
    assert!((fz - load).abs() < 0.005 * load, "reaction {fz} N");
    let _ = std::fs::remove_dir_all(&dir);
}
