//! The explicit solver against what it did not produce: the wave speed of a bar, the energy of
//! a bouncing block, the loss of a viscoelastic block in forced shear against G'', the
//! deceleration of a sliding block against mu g, and the horizontal force of a block dragged
//! over a sinusoidal road without interface friction (hysteresis only).

use roadgrip_fem::material::{NeoHooke, Viscoelastic};
use roadgrip_mechanics::contact::{Friction, PenaltyLaw};
use roadgrip_mechanics::explicit::mass::lumped_mass;
use roadgrip_mechanics::explicit::prescribed::fixed_components;
use roadgrip_mechanics::explicit::rebar::Rebar;
use roadgrip_mechanics::explicit::{
    stable_step, Explicit, LoadServo, Motion, Parts, Prescribed, RoadContact, Rubber, Solids,
    StepInputs,
};
use roadgrip_mechanics::meshgen::{Grid, Side};
use roadgrip_mechanics::model::{tributary_areas, FibreReference, Solid};
use roadgrip_mechanics::road::{HeightField, Placement, Road};
use roadgrip_state::material::{FitReport, Material, PronyTerm, Sourced, Wlf};
use roadgrip_state::surface::{Surface, TextureMetrics};
use std::f64::consts::PI;

const RHO: f64 = 1200.0;
/// Hourglass coefficient of the tests (the solver's default).
const C_HG: f64 = 0.05;

fn sourced(value: f64) -> Sourced {
    Sourced {
        value,
        source: "explicit verification".into(),
    }
}

/// A rubber of long-term modulus `g_inf` with one Prony term (g, tau), nu = 0.45.
fn one_term_rubber(g_inf: f64, g: f64, tau: f64) -> Material {
    Material {
        name: "one-term".into(),
        g_inf_pa: g_inf,
        terms: vec![PronyTerm {
            g_pa: g,
            tau_s: tau,
        }],
        wlf: Wlf {
            c1: 8.86,
            c2_k: 101.6,
            t_ref_c: 30.0,
        },
        poisson: sourced(0.45),
        density_kg_m3: sourced(RHO),
        conductivity_w_mk: sourced(0.25),
        specific_heat_j_kgk: sourced(1800.0),
        fit: FitReport::default(),
    }
}

/// A block of hexahedra and what every case builds from it.
struct Block {
    grid: Grid,
    solids: Vec<Solid>,
    mass: Vec<f64>,
}

impl Block {
    fn new(n: [usize; 3], l: [f64; 3]) -> Self {
        let grid = Grid::block(n, l);
        let solids: Vec<Solid> = grid.hexes.iter().map(|h| Solid::Hex(*h)).collect();
        let mass = lumped_mass(&grid.nodes, &solids, RHO);
        Block { grid, solids, mass }
    }

    /// Nodes where `pred` holds.
    fn nodes_where(&self, pred: impl Fn(&[f64; 3]) -> bool) -> Vec<u32> {
        (0..self.grid.nodes.len() as u32)
            .filter(|&i| pred(&self.grid.nodes[i as usize]))
            .collect()
    }

    /// The explicit model with `rubber` (for the time step: elastic moduli `g`, `k`), the
    /// `contact` and the `prescribed` sets, starting undeformed at velocities `v0`, a step of
    /// `safety` times the stable one.
    #[allow(clippy::too_many_arguments)]
    fn explicit<'m>(
        &self,
        rubber: Rubber<'m>,
        law: Option<(&'m Viscoelastic, f64)>,
        contact: Option<RoadContact>,
        prescribed: Vec<Prescribed>,
        v0: Vec<[f64; 3]>,
        gravity: [f64; 3],
        safety: f64,
    ) -> Explicit<'m> {
        let nodes = &self.grid.nodes;
        let mut solids = Solids::new(nodes, &self.solids, rubber, C_HG).unwrap();
        let (g, k) = solids.rubber.moduli();
        let (mask, _) = fixed_components(nodes.len(), &prescribed);
        let step = stable_step(
            &solids,
            k - 2.0 * g / 3.0,
            g,
            &StepInputs {
                x: nodes,
                reference: nodes,
                membranes: &[],
                layers: &[],
                fibre_reference: FibreReference::Fixed([1.0, 0.0, 0.0]),
                contact: contact.as_ref().map(|c| {
                    let kt = c.friction.map_or(0.0, |f| f.stick_penalty_pa_m);
                    (&c.nodes[..], &c.areas[..], c.law.penalty_pa_m + kt)
                }),
                mass: &self.mass,
                fixed_mask: &mask,
            },
            safety,
        )
        .unwrap();
        if let Some((law, a_t)) = law {
            solids.set_rubber(Rubber::viscoelastic(
                law,
                step.dt_s,
                &vec![a_t; self.solids.len()],
            ));
        }
        let parts = Parts {
            reference: nodes.clone(),
            mass: self.mass.clone(),
            solids,
            rebar: Rebar::new(nodes, &[], &[], FibreReference::Fixed([1.0, 0.0, 0.0])),
            faces: vec![],
            pressure_pa: 0.0,
            body_acceleration: gravity,
            contact,
            prescribed,
        };
        Explicit::new(parts, nodes.clone(), v0, step.dt_s).unwrap()
    }

    /// Contact of the bottom face with `road`.
    fn bottom_contact(&self, road: Road, penalty: f64, friction: Option<Friction>) -> RoadContact {
        let faces = self.grid.faces(Side::KMin);
        let nodes = self.grid.side_nodes(Side::KMin);
        let areas = tributary_areas(&self.grid.nodes, &faces, &nodes);
        RoadContact::new(
            nodes,
            areas,
            PenaltyLaw {
                penalty_pa_m: penalty,
                smoothing_m: 0.0,
            },
            friction,
            road,
        )
    }
}

/// Fixed-free bar in its fundamental mode v(x) = v0 sin(pi x / 2L): the end's displacement
/// oscillates at omega_1 = pi c / 2L, so c = 2 L omega_1 / pi from the period measured over
/// three cycles; c = sqrt(E / rho) within 1 % (nu = 0.3: the lateral-inertia correction of a
/// 10 mm square bar 200 mm long is 5e-5).
#[test]
fn test_bar_longitudinal_wave_speed_equals_sqrt_e_over_rho() {
    let (l, b) = (0.2, 0.01);
    let block = Block::new([80, 2, 2], [l, b, b]);
    let rubber = NeoHooke::from_e_nu(5.0e6, 0.3);
    let c0 = (rubber.youngs() / RHO).sqrt();
    let fixed = Prescribed::all(block.nodes_where(|p| p[0] < 1e-9), Motion::Fixed);
    let v0: Vec<[f64; 3]> = block
        .grid
        .nodes
        .iter()
        .map(|p| [1e-3 * (PI * p[0] / (2.0 * l)).sin(), 0.0, 0.0])
        .collect();
    let mut ex = block.explicit(
        Rubber::Elastic(rubber),
        None,
        None,
        vec![fixed],
        v0,
        [0.0; 3],
        0.9,
    );
    let end = block.nodes_where(|p| (p[0] - l).abs() < 1e-9)[0] as usize;
    let period_guess = 4.0 * l / c0;
    let mut crossings = Vec::new();
    let mut last = 0.0;
    let mut worst_error = 0.0f64;
    while ex.t < 3.3 * period_guess {
        ex.step().unwrap();
        let u = ex.x[end][0] - block.grid.nodes[end][0];
        // upward zero crossings of the end's velocity = the end at its most negative
        let vel = ex.v[end][0];
        if last < 0.0 && vel >= 0.0 {
            crossings.push(ex.t - ex.dt * vel / (vel - last));
        }
        last = vel;
        let _ = u;
        worst_error = worst_error.max(ex.energy_error().abs());
    }
    assert!(crossings.len() >= 3, "{crossings:?}");
    let period = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    let c = 4.0 * l / period;
    println!(
        "bar: c = {c:.3} m/s, sqrt(E/rho) = {c0:.3} m/s ({:+.3} %), dt {:.3e} s, {} steps, \
         worst energy error {worst_error:.2e}",
        100.0 * (c / c0 - 1.0),
        ex.dt,
        ex.steps
    );
    assert!((c / c0 - 1.0).abs() < 0.01, "c = {c} vs {c0}");
    assert!(worst_error < 1e-3, "energy error {worst_error}");
}

/// A free elastic block falls at 1 m/s onto a frictionless plane road, bounces and leaves it:
/// kinetic + strain + penalty energy stays the start's kinetic energy within 0.5 % at every
/// step, and the block leaves the road moving up.
#[test]
fn test_free_elastic_block_hits_the_road_bounces_and_conserves_energy() {
    let block = Block::new([4, 4, 2], [0.02, 0.02, 0.01]);
    let rubber = NeoHooke::from_e_nu(5.0e6, 0.45);
    // the road 0.1 mm below the block
    let mut contact = block.bottom_contact(Road::Plane { z0_m: -1e-4 }, 1e8, None);
    contact.law.smoothing_m = 2e-5;
    let v0 = vec![[0.0, 0.0, -1.0]; block.grid.nodes.len()];
    let mut ex = block.explicit(
        Rubber::Elastic(rubber),
        None,
        Some(contact),
        vec![],
        v0,
        [0.0; 3],
        0.9,
    );
    let k0 = ex.energy.kinetic;
    let mut worst = 0.0f64;
    let mut touched = false;
    while ex.t < 2e-3 {
        ex.step().unwrap();
        let e = &ex.energy;
        let total = e.kinetic + e.internal + e.hourglass + e.contact + e.friction;
        worst = worst.max((total / k0 - 1.0).abs());
        touched |= ex.parts.contact.as_ref().unwrap().last.touching > 0;
    }
    let vz: f64 =
        ex.v.iter()
            .zip(&ex.parts.mass)
            .map(|(v, m)| v[2] * m)
            .sum::<f64>()
            / ex.parts.mass.iter().sum::<f64>();
    println!(
        "bounce: worst |E/E0 - 1| {worst:.2e}, rebound velocity {vz:.3} m/s, {} steps of {:.2e} s",
        ex.steps, ex.dt
    );
    assert!(touched, "the block never reached the road");
    assert!(
        vz > 0.5,
        "the block should leave the road upwards, v_z = {vz}"
    );
    assert!(worst < 0.005, "energy drift {worst}");
}

/// A 5 mm cube of one-term rubber (g_inf 0.5 MPa, g_1 1 MPa, tau 10 ms) in simple shear
/// u_x = gamma0 z sin(omega t) at omega = 1/tau, driven through its boundary nodes (the inner
/// ones free): after the warm-up the drive's
/// work over a cycle and the dashpots' dissipation both equal pi G'' gamma0^2 V (1 %), G'' =
/// g_1 omega tau / (1 + (omega tau)^2). (The first shear resonance is 190 times the drive's
/// frequency: the shear is uniform to 3e-5.)
#[test]
fn test_viscoelastic_block_in_forced_shear_loses_pi_g2_gamma2_v_per_cycle() {
    let h = 0.005;
    let block = Block::new([3, 3, 3], [h, h, h]);
    let (g_inf, g1, tau) = (0.5e6, 1.0e6, 0.01);
    let m = one_term_rubber(g_inf, g1, tau);
    let law = Viscoelastic::from_material(&m, m.wlf.t_ref_c).unwrap();
    let omega = 1.0 / tau;
    let gamma0 = 1e-3;
    // simple shear u = gamma(t) z e_x on the whole boundary (on the sides too: simple shear
    // needs the shear traction there), the inner nodes free
    let on_boundary = |p: &[f64; 3]| p.iter().any(|&c| c.abs() < 1e-9 || (c - h).abs() < 1e-9);
    let mut sets = Vec::new();
    for k in 0..=3 {
        let z = h * k as f64 / 3.0;
        let nodes = block.nodes_where(|p| on_boundary(p) && (p[2] - z).abs() < 1e-9);
        sets.push(Prescribed::all(
            nodes,
            Motion::Harmonic {
                amplitude: [gamma0 * z, 0.0, 0.0],
                omega,
            },
        ));
    }
    let n = block.grid.nodes.len();
    // start at rest at the drive's start velocity profile (the motion starts with velocity)
    let v0: Vec<[f64; 3]> = block
        .grid
        .nodes
        .iter()
        .map(|p| [gamma0 * omega * p[2], 0.0, 0.0])
        .collect();
    let rubber = Rubber::Elastic(NeoHooke {
        g: law.g0,
        k: law.k,
    });
    let mut ex = block.explicit(rubber, Some((&law, law.a_t)), None, sets, v0, [0.0; 3], 0.9);
    assert_eq!(ex.x.len(), n);
    let period = 2.0 * PI / omega;
    let warm = 6.0 * period;
    let (mut w0, mut d0) = (0.0, 0.0);
    while ex.t < warm {
        ex.step().unwrap();
        w0 = ex.energy.drive_work;
        d0 = ex.energy.viscous;
    }
    let t0 = ex.t;
    while ex.t < t0 + period {
        ex.step().unwrap();
    }
    // the cycle ends at t0 + period to within a step: correct the work by the drive's power
    let work = ex.energy.drive_work - w0;
    let dissipated = ex.energy.viscous - d0;
    let overshoot = ex.t - (t0 + period);
    let g2 = g1 * omega * tau / (1.0 + (omega * tau).powi(2));
    let loss = PI * g2 * gamma0 * gamma0 * h * h * h;
    println!(
        "forced shear: drive work {work:.5e} J, dashpots {dissipated:.5e} J, pi G'' gamma0^2 V \
         {loss:.5e} J ({:+.3} %, {:+.3} %), cycle overshoot {overshoot:.2e} s, {} steps",
        100.0 * (work / loss - 1.0),
        100.0 * (dissipated / loss - 1.0),
        ex.steps
    );
    assert!(
        (work / loss - 1.0).abs() < 0.01,
        "drive work {work} vs {loss}"
    );
    assert!(
        (dissipated / loss - 1.0).abs() < 0.01,
        "dissipated {dissipated} vs {loss}"
    );
}

/// An elastic block sliding at 2 m/s on a plane road under gravity with mu = 0.5 decelerates at
/// mu g (1 %), measured from its centre of mass over 0.1 s of sliding.
#[test]
fn test_block_sliding_with_coulomb_friction_decelerates_at_mu_g() {
    let block = Block::new([4, 4, 2], [0.02, 0.02, 0.01]);
    let rubber = NeoHooke::from_e_nu(5.0e6, 0.45);
    let (mu, g) = (0.5, 9.81);
    let friction = Friction {
        mu,
        stick_penalty_pa_m: 1e8,
    };
    // resting at its static penetration (weight / (penalty x area))
    let weight = g * block.mass.iter().sum::<f64>();
    let penalty = 1e8;
    let d = weight / (penalty * 0.02 * 0.02);
    let contact = block.bottom_contact(Road::Plane { z0_m: d }, penalty, Some(friction));
    let v0 = vec![[2.0, 0.0, 0.0]; block.grid.nodes.len()];
    let mut ex = block.explicit(
        Rubber::Elastic(rubber),
        None,
        Some(contact),
        vec![],
        v0,
        [0.0, 0.0, -g],
        0.9,
    );
    let total_mass: f64 = ex.parts.mass.iter().sum();
    let vx = |ex: &Explicit| -> f64 {
        ex.v.iter()
            .zip(&ex.parts.mass)
            .map(|(v, m)| v[0] * m)
            .sum::<f64>()
            / total_mass
    };
    // let the stick springs load and the contact settle
    while ex.t < 0.01 {
        ex.step().unwrap();
    }
    let (t0, v_start) = (ex.t, vx(&ex));
    let mut worst = 0.0f64;
    while ex.t < t0 + 0.1 {
        ex.step().unwrap();
        worst = worst.max(ex.energy_error().abs());
    }
    let decel = (v_start - vx(&ex)) / (ex.t - t0);
    println!(
        "sliding: deceleration {decel:.4} m/s^2 vs mu g {:.4} ({:+.3} %), friction work {:.4e} J, \
         worst energy error {worst:.2e}",
        mu * g,
        100.0 * (decel / (mu * g) - 1.0),
        ex.energy.friction
    );
    assert!(
        (decel / (mu * g) - 1.0).abs() < 0.01,
        "deceleration {decel}"
    );
    assert!(worst < 0.01, "energy error {worst}");
}

/// A sinusoidal road (amplitude 0.1 mm, wavelength 5 mm, along x) sampled on a periodic grid.
fn sine_road(amplitude: f64, wavelength: f64, z0: f64) -> Road {
    let n = 64;
    let dx = wavelength / n as f64;
    let heights: Vec<f64> = (0..n)
        .map(|i| amplitude * (2.0 * PI * i as f64 * dx / wavelength).cos())
        .collect();
    let surface = Surface {
        source: "sine road".into(),
        nx: n,
        ny: 1,
        dx_m: dx,
        dy_m: dx,
        periodic: true,
        heights_m: heights,
        metrics: TextureMetrics::default(),
        voids: None,
    };
    let placement = Placement {
        origin_m: [0.0, 0.0],
        tiled: true,
    };
    Road::HeightField(Box::new(
        HeightField::new(surface, placement, z0, "sine road").unwrap(),
    ))
}

/// Drag a block over the sine road at 0.5 m/s (the road moves, the block's top is held) without
/// interface friction, pressed at 20 N by the road's load servo; the mean horizontal force
/// over whole wavelengths after the settling, and the energy the dashpots took meanwhile.
fn drag_over_sine(law: Option<&Viscoelastic>) -> (f64, f64, f64, f64) {
    let (amp, wavelength, speed) = (1e-4, 5e-3, 0.5);
    let block = Block::new([8, 4, 4], [0.02, 0.01, 0.005]);
    let top = Prescribed::all(
        block.nodes_where(|p| (p[2] - 0.005).abs() < 1e-9),
        Motion::Fixed,
    );
    let mut contact = block.bottom_contact(sine_road(amp, wavelength, -amp), 1e10, None);
    contact.road_velocity = [-speed, 0.0];
    contact.servo = Some(LoadServo {
        load_n: 20.0,
        damping_n_s_m: 500.0,
    });
    let v0 = vec![[0.0; 3]; block.grid.nodes.len()];
    let elastic = NeoHooke::from_g_nu(1.5e6, 0.45);
    let mut ex = match law {
        Some(l) => block.explicit(
            Rubber::Elastic(NeoHooke { g: l.g0, k: l.k }),
            Some((l, l.a_t)),
            Some(contact),
            vec![top],
            v0,
            [0.0; 3],
            0.9,
        ),
        None => block.explicit(
            Rubber::Elastic(elastic),
            None,
            Some(contact),
            vec![top],
            v0,
            [0.0; 3],
            0.9,
        ),
    };
    let settle = 3.0 * wavelength / speed;
    while ex.t < settle {
        ex.step().unwrap();
    }
    // the road's height held from here on: its work is the drag's alone
    ex.parts.contact.as_mut().unwrap().servo = None;
    let (t0, d0) = (ex.t, ex.energy.viscous);
    let (mut fx, mut fz, mut n) = (0.0, 0.0, 0usize);
    let mut worst = 0.0f64;
    while ex.t < t0 + 2.0 * wavelength / speed {
        ex.step().unwrap();
        let r = ex.parts.contact.as_ref().unwrap().last;
        fx += r.force[0];
        fz += r.force[2];
        n += 1;
        worst = worst.max(ex.energy_error().abs());
    }
    let dissipated = ex.energy.viscous - d0;
    (fx / n as f64, fz / n as f64, dissipated, worst)
}

/// Without interface friction the road pulls the block along only through the pressure on the
/// sine's inclined faces: an elastic block feels no mean horizontal force (under 2 % of the
/// viscoelastic block's), a viscoelastic one feels the hysteresis, and the road's work on it,
/// -Fx x distance (the road moves along -x), is what its dashpots dissipate (2 %: the energy
/// balance error of the run is 5e-4).
#[test]
fn test_block_dragged_over_a_sine_road_feels_only_its_hysteresis() {
    let distance = 2.0 * 5e-3;
    let (fx_el, fz_el, _, err_el) = drag_over_sine(None);
    let m = one_term_rubber(0.5e6, 1.0e6, 5e-3 / 0.5 / (2.0 * PI));
    let law = Viscoelastic::from_material(&m, m.wlf.t_ref_c).unwrap();
    let (fx_ve, fz_ve, dissipated, err_ve) = drag_over_sine(Some(&law));
    let road_work = -fx_ve * distance;
    println!(
        "sine road: elastic Fx/Fz {:.2e} (Fz {fz_el:.2} N, energy error {err_el:.1e}); \
         viscoelastic Fx/Fz {:.4} (Fz {fz_ve:.2} N), road work {road_work:.4e} J vs dashpots \
         {dissipated:.4e} J ({:+.2} %, energy error {err_ve:.1e})",
        fx_el / fz_el,
        fx_ve / fz_ve,
        100.0 * (road_work / dissipated - 1.0)
    );
    // the load the servo set before the road was held (the viscoelastic block relaxes a little
    // under the held road)
    assert!((fz_el / 20.0 - 1.0).abs() < 0.1 && (fz_ve / 20.0 - 1.0).abs() < 0.1);
    assert!(
        fx_el.abs() < 0.02 * fx_ve.abs(),
        "elastic block: Fx = {fx_el} N where the viscoelastic one feels {fx_ve} N"
    );
    assert!(
        fx_ve < 0.0,
        "hysteresis pulls the block along with the road (-x): {fx_ve}"
    );
    assert!(
        (road_work / dissipated - 1.0).abs() < 0.02,
        "{road_work} vs {dissipated}"
    );
}
