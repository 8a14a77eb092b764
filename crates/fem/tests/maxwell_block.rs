//! The viscoelastic rubber against the linear viscoelasticity of its own `material` state:
//! cyclic shear (loss per cycle, amplitude and phase from G*), relaxation after a step (G(t)),
//! the WLF shift of the relaxation, and objectivity and change of frame of its history.

mod common;

use common::{matmul, piarc_rubber, rotation, simple_shear, synthetic_rubber, transpose};
use roadgrip_fem::material::sym::ddot;
use roadgrip_fem::material::{rotate_history, Constitutive, History, Viscoelastic};
use roadgrip_fem::shape::Hex8;
use roadgrip_fem::solid::{solid_element_with, Volumetric};
use roadgrip_state::material::Material;
use std::f64::consts::PI;

/// Small shear amplitude: linear viscoelasticity holds to (gamma0)^2 ~ 1e-6.
const GAMMA0: f64 = 1e-3;
/// Time steps per cycle: the update's error in G'' is O((omega dt)^2) ~ 4e-5.
const STEPS: usize = 1000;

/// The cycles to run before the measured one: 8 relaxation times of every branch that is not
/// elastic at `omega` (omega tau < 1e4; slower branches only carry a constant offset that does
/// no work over a cycle and has no first harmonic).
fn warm_up_cycles(m: &Material, omega: f64) -> usize {
    let tau_max = m
        .terms
        .iter()
        .map(|t| t.tau_s)
        .filter(|&t| omega * t < 1e4)
        .fold(0.0, f64::max);
    2 + (8.0 * tau_max * omega / (2.0 * PI)).ceil() as usize
}

/// What one cycle of gamma0 sin(omega t) at a single Gauss point gives, per unit volume.
struct Cycle {
    /// Cycle integral of S : dE, J/m^3.
    work: f64,
    /// Cycle integral of the dashpot dissipation rate, J/m^3.
    dashpot: f64,
    /// First harmonic of the shear stress tau_12: in phase (G' gamma0) and in quadrature
    /// (G'' gamma0), Pa.
    in_phase: f64,
    quadrature: f64,
}

fn cyclic_shear_gauss_point(m: &Material, omega: f64) -> Cycle {
    let v = Viscoelastic::from_material(m, m.wlf.t_ref_c).unwrap();
    let period = 2.0 * PI / omega;
    let dt = period / STEPS as f64;
    let law = v.step(dt);
    let len = v.history_len();
    let (mut prev, mut next) = (vec![0.0; len], vec![0.0; len]);
    let warm = warm_up_cycles(m, omega);
    let mut c = Cycle {
        work: 0.0,
        dashpot: 0.0,
        in_phase: 0.0,
        quadrature: 0.0,
    };
    let (mut s_old, mut e_old, mut d_old) = ([0.0; 6], [0.0; 6], 0.0);
    for n in 1..=(warm + 1) * STEPS {
        let t = n as f64 * dt;
        let gamma = GAMMA0 * (omega * t).sin();
        let r = law.update(0, &simple_shear(gamma), &prev, &mut next);
        let s = v.pk2(&next);
        // Green-Lagrange E = (C - I)/2 of simple shear
        let e = [0.0, 0.5 * gamma * gamma, 0.0, 0.5 * gamma, 0.0, 0.0];
        let d = v.dissipation_rate(v.a_t, &next);
        if n > warm * STEPS {
            let de: [f64; 6] = std::array::from_fn(|i| e[i] - e_old[i]);
            let s_mid: [f64; 6] = std::array::from_fn(|i| 0.5 * (s[i] + s_old[i]));
            c.work += ddot(&s_mid, &de);
            c.dashpot += 0.5 * (d + d_old) * dt;
            c.in_phase += 2.0 / period * r.tau[0][1] * (omega * t).sin() * dt;
            c.quadrature += 2.0 / period * r.tau[0][1] * (omega * t).cos() * dt;
        }
        (s_old, e_old, d_old) = (s, e, d);
        std::mem::swap(&mut prev, &mut next);
    }
    c
}

/// Loss per cycle, amplitude and phase at `omega` against G*(omega) of the material state.
fn check_cycle(m: &Material, omega: f64) {
    let (gs, gl) = m.complex(omega);
    let c = cyclic_shear_gauss_point(m, omega);
    let loss = PI * gl * GAMMA0 * GAMMA0; // V = 1 m^3
    let tol = 0.01;
    let what = format!("{} at omega = {omega:.4e} rad/s", m.name);
    let amp = c.in_phase.hypot(c.quadrature);
    let amp_ref = gs.hypot(gl) * GAMMA0;
    let (delta, delta_ref) = (c.quadrature.atan2(c.in_phase), gl.atan2(gs));
    println!(
        "{what}: relative error of S:dE {:+.2e}, dashpot {:+.2e}, |tau_12| {:+.2e}, delta {:+.2e}",
        c.work / loss - 1.0,
        c.dashpot / loss - 1.0,
        amp / amp_ref - 1.0,
        delta / delta_ref - 1.0
    );
    assert!(
        (c.work / loss - 1.0).abs() < tol,
        "{what}: cycle integral of S:dE {:.6e} vs pi G'' gamma0^2 {loss:.6e}",
        c.work
    );
    assert!(
        (c.dashpot / loss - 1.0).abs() < tol,
        "{what}: dashpot dissipation {:.6e} vs pi G'' gamma0^2 {loss:.6e}",
        c.dashpot
    );
    assert!(
        (amp / amp_ref - 1.0).abs() < tol,
        "{what}: stress amplitude {amp:.6e} vs |G*| gamma0 {amp_ref:.6e}"
    );
    assert!(
        (delta / delta_ref - 1.0).abs() < tol,
        "{what}: phase lag {delta:.6} vs atan(G''/G') {delta_ref:.6} rad"
    );
}

#[test]
fn test_maxwell_gauss_point_cyclic_shear_dissipation_equals_pi_g2_gamma2_synthetic_3_terms() {
    let m = synthetic_rubber();
    // a decade below the slowest branch, at each branch's 1/tau and between, a decade above
    for omega in [1.0, 10.0, 31.6, 100.0, 316.0, 1000.0, 1.0e4] {
        check_cycle(&m, omega);
    }
}

#[test]
fn test_maxwell_gauss_point_cyclic_shear_dissipation_equals_pi_g2_gamma2_piarc_table_2_1() {
    let m = piarc_rubber();
    // at 1/tau_k of the three faster branches (the fourth, 2.8e5 s, is beyond any rolling)
    for omega in [1.0 / 17.55506, 1.0 / 0.005098, 1.0 / 1.74e-6] {
        check_cycle(&m, omega);
    }
}

/// A unit-cube hex8 (edge `l`) driven through the kernel in homogeneous simple shear
/// u = gamma(t) Y e1: the work of the nodal forces over a cycle and the dashpot rate summed
/// over the Gauss points both equal pi G'' gamma0^2 V.
#[test]
fn test_maxwell_block_hex8_cyclic_shear_dissipation_equals_pi_g2_gamma2_v() {
    let m = synthetic_rubber();
    let v = Viscoelastic::from_material(&m, 30.0).unwrap();
    let l = 0.02;
    let x0: [[f64; 3]; 8] = [
        [0.0, 0.0, 0.0],
        [l, 0.0, 0.0],
        [l, l, 0.0],
        [0.0, l, 0.0],
        [0.0, 0.0, l],
        [l, 0.0, l],
        [l, l, l],
        [0.0, l, l],
    ];
    let vol = l * l * l;
    let omega = 100.0;
    let period = 2.0 * PI / omega;
    let dt = period / STEPS as f64;
    let law = v.step(dt);
    let len = 8 * v.history_len();
    let (mut prev, mut next) = (vec![0.0; len], vec![0.0; len]);
    let (mut f, mut f_old, mut u_old) = ([0.0; 24], [0.0; 24], [[0.0; 3]; 8]);
    let (mut work, mut dashpot, mut d_old) = (0.0, 0.0, 0.0);
    let warm = warm_up_cycles(&m, omega);
    for n in 1..=(warm + 1) * STEPS {
        let gamma = GAMMA0 * (omega * n as f64 * dt).sin();
        let u = x0.map(|p| [gamma * p[1], 0.0, 0.0]);
        let hist = History {
            prev: &prev,
            next: &mut next,
        };
        let st = solid_element_with::<Hex8, 8, _>(
            &law,
            Volumetric::MeanDilatation,
            &x0,
            &u,
            hist,
            &mut f,
            None,
        )
        .unwrap();
        assert!((st.j_bar - 1.0).abs() < 1e-12, "simple shear is isochoric");
        // the kernel's sum against the points' rates with the 8 equal weights of a cube
        let d = st.dissipation_w;
        let d_points: f64 = next
            .chunks_exact(v.history_len())
            .map(|h| v.dissipation_rate(v.a_t, h) * vol / 8.0)
            .sum();
        assert!((d - d_points).abs() <= 1e-12 * d_points);
        if n > warm * STEPS {
            for a in 0..8 {
                for i in 0..3 {
                    work += 0.5 * (f[3 * a + i] + f_old[3 * a + i]) * (u[a][i] - u_old[a][i]);
                }
            }
            dashpot += 0.5 * (d + d_old) * dt;
        }
        (f_old, u_old, d_old) = (f, u, d);
        std::mem::swap(&mut prev, &mut next);
    }
    let loss = PI * m.complex(omega).1 * GAMMA0 * GAMMA0 * vol;
    println!(
        "hex8 block at {omega} rad/s: relative error of the nodal work {:+.2e}, dashpot {:+.2e}",
        work / loss - 1.0,
        dashpot / loss - 1.0
    );
    assert!(
        (work / loss - 1.0).abs() < 0.01,
        "nodal work per cycle {work:.6e} J vs pi G'' gamma0^2 V {loss:.6e} J"
    );
    assert!(
        (dashpot / loss - 1.0).abs() < 0.01,
        "dashpot loss per cycle {dashpot:.6e} J vs pi G'' gamma0^2 V {loss:.6e} J"
    );
}

/// Shear step gamma0 at t = 0 (a step of dt = 0 from rest), then held over steps of growing
/// length: tau_12(t) / gamma0 at the end of each, against G(t) of the state at `t_c`.
fn relaxation_after_step(m: &Material, v: &Viscoelastic, a_t: f64, t_c: f64) {
    let len = v.history_len();
    let (mut prev, mut next) = (vec![0.0; len], vec![0.0; len]);
    let f = simple_shear(GAMMA0);
    let r = v.step_shifted(0.0, a_t).update(0, &f, &prev, &mut next);
    assert!(
        (r.tau[0][1] / (m.g0() * GAMMA0) - 1.0).abs() < 1e-12,
        "glassy"
    );
    std::mem::swap(&mut prev, &mut next);
    let mut t = 0.0;
    let mut worst = 0.0f64;
    // log-spaced times from 1e-7 s to 1e6 s, 4 per decade: uneven steps
    for i in 0..=52 {
        let t_next = 10f64.powf(-7.0 + 0.25 * i as f64);
        let r = v
            .step_shifted(t_next - t, a_t)
            .update(0, &f, &prev, &mut next);
        t = t_next;
        let g = m.relaxation_at(t, t_c);
        worst = worst.max((r.tau[0][1] / GAMMA0 / g - 1.0).abs());
        assert!(
            (r.tau[0][1] / GAMMA0 / g - 1.0).abs() < 0.005,
            "{} at {t_c} degC, t = {t:.3e} s: tau_12 / gamma0 {:.6e} vs G(t) {g:.6e} Pa",
            m.name,
            r.tau[0][1] / GAMMA0
        );
        std::mem::swap(&mut prev, &mut next);
    }
    println!(
        "{} at {t_c} degC (a_T = {a_t:.4e}): largest relative error of G(t), 1e-7..1e6 s: {worst:.2e}",
        m.name
    );
}

#[test]
fn test_relaxation_after_step_shear_equals_g_of_t_of_the_material_state() {
    for m in [piarc_rubber(), synthetic_rubber()] {
        let v = Viscoelastic::from_material(&m, m.wlf.t_ref_c).unwrap();
        assert_eq!(v.a_t, 1.0);
        relaxation_after_step(&m, &v, v.a_t, m.wlf.t_ref_c);
    }
}

#[test]
fn test_relaxation_away_from_t_ref_equals_g_of_t_over_a_t_wlf_shift() {
    let m = piarc_rubber();
    for t_c in [0.0, 55.0, 90.0] {
        // built at the temperature, and built at T_ref with the element's shift factor
        let v = Viscoelastic::from_material(&m, t_c).unwrap();
        let a_t = 10f64.powf(m.wlf.log10_at(t_c));
        assert!((v.a_t / a_t - 1.0).abs() < 1e-14);
        relaxation_after_step(&m, &v, v.a_t, t_c);
        let at_ref = Viscoelastic::from_material(&m, m.wlf.t_ref_c).unwrap();
        relaxation_after_step(&m, &at_ref, at_ref.shift_factor(t_c).unwrap(), t_c);
        // G(t) at T is the master curve at t / a_T, a real shift: at 1 s it differs
        let g_t = m.relaxation_at(1.0, t_c);
        assert!((g_t / m.relaxation(1.0 / a_t) - 1.0).abs() < 1e-14);
        assert!((g_t / m.relaxation(1.0) - 1.0).abs() > 0.01, "{t_c} degC");
    }
}

/// A general finite deformation path, three steps of different length, from rest.
fn loaded(v: &Viscoelastic) -> (Vec<f64>, [[f64; 3]; 3]) {
    let len = v.history_len();
    let (mut prev, mut next) = (vec![0.0; len], vec![0.0; len]);
    let path = |s: f64| {
        [
            [1.0 + 0.2 * s, 0.3 * s, -0.1 * s],
            [0.05 * s, 0.9, 0.25 * s],
            [-0.15 * s, 0.1 * s, 1.0 + 0.1 * s],
        ]
    };
    for (s, dt) in [(0.5, 3e-3), (1.0, 1e-2), (0.8, 2e-2)] {
        v.step(dt).update(0, &path(s), &prev, &mut next);
        std::mem::swap(&mut prev, &mut next);
    }
    (prev, path(0.9))
}

/// Distance of two 3x3 matrices relative to `scale`.
fn dist(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3], scale: f64) -> f64 {
    (0..9).fold(0.0f64, |s, k| {
        s.max((a[k / 3][k % 3] - b[k / 3][k % 3]).abs())
    }) / scale
}

#[test]
fn test_large_rigid_rotation_after_viscoelastic_history_rotates_the_stress_objectivity() {
    let m = synthetic_rubber();
    let v = Viscoelastic::from_material(&m, 30.0).unwrap();
    let (prev, f) = loaded(&v);
    let q = rotation([1.0, -2.0, 0.7], 2.3);
    let law = v.step(5e-3);
    let len = v.history_len();
    let (mut n1, mut n2) = (vec![0.0; len], vec![0.0; len]);
    let r1 = law.update(0, &f, &prev, &mut n1);
    // a superposed rigid rotation F -> Q F: the reference-frame history and S do not change,
    // the Kirchhoff stress turns with Q; 1e-12 of G_0 is round-off
    let r2 = law.update(0, &matmul(&q, &f), &prev, &mut n2);
    let turned = matmul(&matmul(&q, &r1.tau), &transpose(&q));
    assert!(dist(&r2.tau, &turned, m.g0()) < 1e-12, "{:?}", r2.tau);
    let alg = matmul(&matmul(&q, &r1.tau_alg), &transpose(&q));
    assert!(dist(&r2.tau_alg, &alg, m.g0()) < 1e-12);
    assert!((r2.mu_alg - r1.mu_alg).abs() < 1e-12 * m.g0());
    assert!(n1
        .iter()
        .zip(&n2)
        .all(|(a, b)| (a - b).abs() < 1e-12 * m.g0()));
    assert!(
        dist(&r1.tau, &[[0.0; 3]; 3], m.g0()) > 0.1,
        "a loaded state"
    );
}

#[test]
fn test_history_rotated_with_the_reference_frame_gives_the_rotated_stress() {
    // a ring of a revolved tire: the point at angle theta sees the deformation of the point at
    // 0 in a frame turned by R about the axle, F' = R F R^T, its history is R h R^T
    let m = piarc_rubber();
    let v = Viscoelastic::from_material(&m, 30.0).unwrap();
    let (mut prev, f) = loaded(&v);
    let r = rotation([0.0, 1.0, 0.0], 1.1);
    let law = v.step(2e-3);
    let len = v.history_len();
    let (mut n1, mut n2) = (vec![0.0; len], vec![0.0; len]);
    let r1 = law.update(0, &f, &prev, &mut n1);
    let d1 = v.dissipation_rate(v.a_t, &n1);
    rotate_history(&mut prev, &r);
    let f_rot = matmul(&matmul(&r, &f), &transpose(&r));
    let r2 = law.update(0, &f_rot, &prev, &mut n2);
    let turned = matmul(&matmul(&r, &r1.tau), &transpose(&r));
    assert!(dist(&r2.tau, &turned, m.g0()) < 1e-12, "{:?}", r2.tau);
    // the new history is the rotated new history, the dissipation the same
    rotate_history(&mut n1, &r);
    assert!(n1
        .iter()
        .zip(&n2)
        .all(|(a, b)| (a - b).abs() < 1e-12 * m.g0()));
    assert!((v.dissipation_rate(v.a_t, &n2) / d1 - 1.0).abs() < 1e-12);
    assert!(d1 > 0.0);
}

#[test]
fn test_viscoelastic_refuses_too_many_terms_and_a_temperature_below_the_wlf_pole() {
    let m = synthetic_rubber();
    let e = Viscoelastic::from_material(&m, 30.0 - 101.6 - 1.0).unwrap_err();
    assert!(e.to_string().contains("WLF pole"), "{e}");
    let many: Vec<(f64, f64)> = (0..25).map(|k| (1e5, 10f64.powi(k - 12))).collect();
    let e = Viscoelastic::from_material(&common::rubber("many", 1e6, &many), 30.0).unwrap_err();
    assert!(e.to_string().contains("25 Prony terms"), "{e}");
    let mut bad = synthetic_rubber();
    bad.terms[1].tau_s = 0.0;
    let e = Viscoelastic::from_material(&bad, 30.0).unwrap_err();
    assert!(e.to_string().contains("terms[1].tau_s"), "{e}");
}
