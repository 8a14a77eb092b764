//! A block pressed on the road and sheared: frictional contact in the implicit driver against
//! the closed form of a Coulomb (elastic-perfectly-plastic) spring.
//!
//! A 10 x 10 x 5 mm block of 2 x 2 x 1 hex8 (neo-Hooke, G = 1 GPa: rigid-ish) has its top held
//! at z = 0 and driven along x by delta; the plane road below pushes it up with the normal
//! force N (load control on the road's dof) through penalty contact with Coulomb friction
//! (mu, stick penalty k_T). With the block stiff against the contact's stick spring the
//! pressure is uniform, every bottom node sticks or slides at once, and the tangential force
//! F(delta) is that of an elastic-perfectly-plastic spring of stiffness
//!
//!   k = 1 / (H / (G A) + 1 / (k_T A))   (the block in simple shear in series with the stick
//!                                        springs, A the contact area, H the height)
//!
//! (H / (G A) is 0.05 % of the compliance here; the bending of the short block, clamped at the
//! top and loaded at its bottom face, adds about 4 times that, still well inside the 1 %
//! tolerance — at G = 50 MPa it made the stick slope 4 % softer than the formula) and yield
//! force mu N: on first loading F = min(k delta, mu N); unloading from delta_max,
//! F = max(mu N - k (delta_max - delta), -mu N); reloading from -delta_max,
//! F = min(-mu N + k (delta + delta_max), mu N). One closed loop between -delta_max and
//! delta_max dissipates its area 4 mu N (delta_max - mu N / k) in friction.

use roadgrip_fem::solid::NeoHooke;
use roadgrip_mechanics::contact::Friction;
use roadgrip_mechanics::load_path::{RoadControl, Solver, Target};
use roadgrip_mechanics::meshgen::{Grid, Side};
use roadgrip_mechanics::model::{tributary_areas, Contact, Model, Solid};
use roadgrip_mechanics::newton::{Options, Tangent};
use roadgrip_mechanics::road::Road;

const L: f64 = 0.01;
const H: f64 = 0.005;
const G: f64 = 1.0e9;
const KT: f64 = 1.0e8;
const MU: f64 = 0.8;
const N: f64 = 20.0;

/// The closed-form force of the elastic-perfectly-plastic spring along the path.
#[derive(Clone, Copy)]
enum Branch {
    Loading,
    Unloading { from: f64 },
    Reloading { from: f64 },
}

fn closed_form(branch: Branch, delta: f64, k: f64, fy: f64) -> f64 {
    match branch {
        Branch::Loading => (k * delta).min(fy),
        Branch::Unloading { from } => (fy - k * (from - delta)).max(-fy),
        Branch::Reloading { from } => (-fy + k * (delta - from)).min(fy),
    }
}

#[test]
fn test_block_pressed_and_sheared_on_the_road_follows_the_coulomb_spring_hysteresis() {
    let g = Grid::block([2, 2, 1], [L, L, H]);
    let solids = g.hexes.iter().map(|h| Solid::Hex(*h)).collect();
    let mut m = Model::new(g.nodes.clone(), solids, NeoHooke::from_g_nu(G, 0.3));
    let area = L * L;
    let k = 1.0 / (H / (G * area) + 1.0 / (KT * area));
    let fy = MU * N;
    let delta_max = 3.0 * fy / k;
    // the top: held in y and z, driven in x by delta_max x the load path's scale
    let top = g.side_nodes(Side::KMax);
    for &n in &top {
        let d = 3 * n as usize;
        m.fixed.push((d, delta_max));
        m.fixed.push((d + 1, 0.0));
        m.fixed.push((d + 2, 0.0));
    }
    let bottom = g.side_nodes(Side::KMin);
    let areas = tributary_areas(&m.nodes, &g.faces(Side::KMin), &bottom);
    assert!((areas.iter().sum::<f64>() - area).abs() < 1e-15);
    m.contact = Some(Contact {
        nodes: bottom.clone(),
        areas: areas.clone(),
        // 20 um penetration at N
        penalty_pa_m: 1.0e10,
        smoothing_m: 5.0e-6,
        road: Road::Plane { z0_m: 0.0 },
        friction: Some(Friction {
            mu: MU,
            stick_penalty_pa_m: KT,
        }),
    });
    let options = Options {
        tangent: Tangent::Unsymmetric,
        tolerance: 1e-10,
        ..Options::default()
    };
    let mut s = Solver::new(&m, options).unwrap();
    let target = |scale: f64| Target {
        pressure: 0.0,
        fixed_scale: scale,
        road: Some(RoadControl::Force(N)),
    };
    s.step("press", target(0.0)).unwrap();
    assert!((s.contact_force() - N).abs() < 1e-6 * N);
    let tangential = |s: &Solver| -> f64 {
        let h = s.system.friction.as_ref().unwrap();
        h.traction_pa
            .iter()
            .zip(&areas)
            .map(|(t, a)| a * t[0])
            .sum()
    };
    // the force the top's support puts on the block along x (the reaction) balances the
    // road's friction on the bottom
    let top_reaction = |s: &Solver| -> f64 {
        let r = s.residual();
        top.iter().map(|&n| r[3 * n as usize]).sum()
    };
    let n_steps = 24;
    let mut path = Vec::new();
    for i in 1..=n_steps {
        path.push((i as f64 / n_steps as f64, Branch::Loading));
    }
    for i in 1..=2 * n_steps {
        path.push((
            1.0 - i as f64 / n_steps as f64,
            Branch::Unloading { from: delta_max },
        ));
    }
    for i in 1..=2 * n_steps {
        path.push((
            -1.0 + i as f64 / n_steps as f64,
            Branch::Reloading { from: -delta_max },
        ));
    }
    let mut worst = 0.0f64;
    let mut stick_slopes = Vec::new();
    let mut dissipated_at_max = 0.0;
    for (i, &(scale, branch)) in path.iter().enumerate() {
        s.step(&format!("shear {i}"), target(scale)).unwrap();
        let delta = scale * delta_max;
        let f = tangential(&s);
        let expected = closed_form(branch, delta, k, fy);
        worst = worst.max((f - expected).abs());
        assert!(
            (top_reaction(&s) - f).abs() < 1e-6 * fy,
            "step {i}: reaction {} vs friction {f}",
            top_reaction(&s)
        );
        assert!(
            (s.contact_force() - N).abs() < 1e-6 * N,
            "normal force held"
        );
        if matches!(branch, Branch::Loading) && k * delta < 0.9 * fy {
            stick_slopes.push(f / delta);
        }
        if i + 1 == n_steps {
            dissipated_at_max = s.friction_dissipation_j;
        }
    }
    // stick: the slope of the series springs, within 1 %
    assert!(!stick_slopes.is_empty());
    for slope in &stick_slopes {
        assert!(
            (slope - k).abs() < 0.01 * k,
            "stick slope {slope} vs {k} N/m"
        );
    }
    // saturation at mu N and the loop: every point within 1 % of mu N of the closed form
    assert!(
        worst < 0.01 * fy,
        "largest deviation {worst} N of mu N = {fy} N"
    );
    let f_end = tangential(&s);
    assert!(
        (f_end - fy).abs() < 0.01 * fy,
        "saturated at {f_end} vs mu N = {fy}"
    );
    // the loop from +delta_max round to +delta_max dissipates its area
    let loop_area = 4.0 * fy * (delta_max - fy / k);
    let dissipated = s.friction_dissipation_j - dissipated_at_max;
    assert!(
        (dissipated - loop_area).abs() < 0.01 * loop_area,
        "friction dissipated {dissipated} J over the loop, area {loop_area} J"
    );
}
