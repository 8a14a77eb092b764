//! The continuum kernel with the viscoelastic rubber: its tangent against central differences
//! of its force (history at the start of the step held fixed), and its neo-Hookean limits
//! against `solid_element`, the static stage's kernel.

mod common;

use common::{rubber, synthetic_rubber};
use roadgrip_fem::material::{Constitutive, History, NeoHooke, Viscoelastic};
use roadgrip_fem::shape::{Hex8, Reference, Wedge6};
use roadgrip_fem::solid::{solid_element, solid_element_with, Volumetric};

/// A distorted hex8 (positive Jacobian everywhere), m.
const HEX: [[f64; 3]; 8] = [
    [0.0, 0.0, 0.0],
    [1.05, -0.04, 0.03],
    [1.1, 0.95, -0.05],
    [0.02, 1.0, 0.04],
    [-0.06, 0.03, 0.97],
    [0.98, 0.08, 1.1],
    [1.07, 1.04, 1.02],
    [0.05, 0.92, 1.06],
];

fn wedge() -> [[f64; 3]; 6] {
    [HEX[0], HEX[1], HEX[3], HEX[4], HEX[5], HEX[7]]
}

/// A smooth finite deformation of the nodes, scaled by `t` (m).
fn deform<const N: usize>(x0: &[[f64; 3]; N], t: f64) -> [[f64; 3]; N] {
    std::array::from_fn(|a| {
        let (p, s) = (x0[a], a as f64);
        [
            t * (0.25 * p[1] - 0.05 * p[2] + 0.04 * (1.7 * s).sin()),
            t * (-0.12 * p[0] + 0.1 * p[1] + 0.05 * (0.9 * s).cos()),
            t * (0.18 * p[2] + 0.07 * p[0] + 0.03 * (2.3 * s).sin()),
        ]
    })
}

/// History after two steps of a growing deformation (nonzero branch stresses).
fn loaded_history<E: Reference<N, 3>, const N: usize>(
    v: &Viscoelastic,
    x0: &[[f64; 3]; N],
) -> Vec<f64> {
    let len = E::gauss().len() * v.history_len();
    let mut prev = vec![0.0; len];
    let mut next = vec![0.0; len];
    let mut f = vec![0.0; 3 * N];
    for (t, dt) in [(0.4, 2.0e-3), (0.7, 6.0e-3)] {
        let hist = History {
            prev: &prev,
            next: &mut next,
        };
        solid_element_with::<E, N, _>(
            &v.step(dt),
            Volumetric::MeanDilatation,
            x0,
            &deform(x0, t),
            hist,
            &mut f,
            None,
        )
        .unwrap();
        std::mem::swap(&mut prev, &mut next);
    }
    assert!(prev.iter().any(|h| h.abs() > 1e4), "history is loaded");
    prev
}

/// Central differences of the force and of the energy (the step's incremental potential for
/// an inelastic law) against the analytic tangent and force of `law`, at a finite deformation
/// with the history `prev` held fixed.
fn fd_check<E: Reference<N, 3>, const N: usize, M: Constitutive>(
    law: &M,
    prev: &[f64],
    x0: &[[f64; 3]; N],
    vol: Volumetric,
) {
    let mut scratch = vec![0.0; prev.len()];
    let mut eval = |u: &[[f64; 3]; N], f: &mut [f64], k: Option<&mut [f64]>| {
        let hist = History {
            prev,
            next: &mut scratch,
        };
        solid_element_with::<E, N, M>(law, vol, x0, u, hist, f, k).unwrap()
    };
    let x = deform(x0, 1.0);
    let n3 = 3 * N;
    let mut f = vec![0.0; n3];
    let mut k = vec![0.0; n3 * n3];
    eval(&x, &mut f, Some(&mut k));
    let scale = k.iter().fold(0.0f64, |s, v| s.max(v.abs()));
    let h = 1e-7;
    let (mut fp, mut fm) = (vec![0.0; n3], vec![0.0; n3]);
    for b in 0..N {
        for j in 0..3 {
            let mut xp = x;
            xp[b][j] += h;
            let ep = eval(&xp, &mut fp, None);
            let mut xm = x;
            xm[b][j] -= h;
            let em = eval(&xm, &mut fm, None);
            // the force is the gradient of the energy
            let fd_e = (ep.energy - em.energy) / (2.0 * h);
            assert!(
                (fd_e - f[3 * b + j]).abs() < 1e-5 * scale,
                "dPi/dx {fd_e} vs f {}",
                f[3 * b + j]
            );
            // the tangent is the derivative of the force: 1e-6 of its largest entry is far
            // below the g_alg = 0.6-0.9 change a wrong factor makes, far above FD round-off
            for r in 0..n3 {
                let fd = (fp[r] - fm[r]) / (2.0 * h);
                let an = k[r * n3 + 3 * b + j];
                assert!(
                    (fd - an).abs() < 1e-6 * scale,
                    "{vol:?} K[{r}][{}]: analytic {an} vs FD {fd}",
                    3 * b + j
                );
            }
        }
    }
}

/// The viscoelastic check: a loaded history, a step whose tangent is not the glassy one.
fn fd_check_viscoelastic<E: Reference<N, 3>, const N: usize>(x0: &[[f64; 3]; N]) {
    let v = Viscoelastic::from_material(&synthetic_rubber(), 30.0).unwrap();
    let prev = loaded_history::<E, N>(&v, x0);
    let law = v.step(4.0e-3);
    assert!(law.g_alg() < 0.9 && law.g_alg() > v.gamma_inf);
    for vol in [Volumetric::MeanDilatation, Volumetric::PerPoint] {
        fd_check::<E, N, _>(&law, &prev, x0, vol);
    }
}

#[test]
fn test_viscoelastic_hex8_tangent_matches_central_differences_with_loaded_history() {
    fd_check_viscoelastic::<Hex8, 8>(&HEX);
}

#[test]
fn test_viscoelastic_wedge6_tangent_matches_central_differences_with_loaded_history() {
    fd_check_viscoelastic::<Wedge6, 6>(&wedge());
}

#[test]
fn test_neo_hooke_hex8_and_wedge6_tangent_matches_central_differences_of_the_force() {
    let nh = NeoHooke { g: 1.0e6, k: 5.0e7 };
    for vol in [Volumetric::MeanDilatation, Volumetric::PerPoint] {
        fd_check::<Hex8, 8, _>(&nh, &[], &HEX, vol);
        fd_check::<Wedge6, 6, _>(&nh, &[], &wedge(), vol);
    }
}

/// Force, tangent, stress and energy of `law` through the generic kernel and of neo-Hooke
/// through `solid_element`, compared to `rel` of their largest entries.
fn same_as_neo_hooke<E: Reference<N, 3>, const N: usize, M: Constitutive>(
    law: &M,
    prev: &[f64],
    nh: &NeoHooke,
    x0: &[[f64; 3]; N],
    rel: f64,
) {
    let n3 = 3 * N;
    for vol in [Volumetric::MeanDilatation, Volumetric::PerPoint] {
        let u = deform(x0, 0.8);
        let (mut f1, mut k1) = (vec![0.0; n3], vec![0.0; n3 * n3]);
        let (mut f2, mut k2) = (vec![0.0; n3], vec![0.0; n3 * n3]);
        let mut next = vec![0.0; prev.len()];
        let hist = History {
            prev,
            next: &mut next,
        };
        let a = solid_element_with::<E, N, M>(law, vol, x0, &u, hist, &mut f1, Some(&mut k1));
        let b = solid_element::<E, N>(nh, vol, x0, &u, &mut f2, Some(&mut k2));
        let (a, b) = (a.unwrap(), b.unwrap());
        let close = |x: &[f64], y: &[f64], what: &str| {
            let s = y.iter().fold(0.0f64, |s, v| s.max(v.abs()));
            for (i, (p, q)) in x.iter().zip(y).enumerate() {
                assert!((p - q).abs() <= rel * s, "{vol:?} {what}[{i}]: {p} vs {q}");
            }
        };
        close(&f1, &f2, "f");
        close(&k1, &k2, "K");
        close(&a.cauchy, &b.cauchy, "cauchy");
        assert_eq!(a.j_bar, b.j_bar);
    }
}

#[test]
fn test_neo_hooke_through_generic_kernel_equals_solid_element_to_round_off() {
    let nh = NeoHooke::from_g_nu(1.2e6, 0.45);
    same_as_neo_hooke::<Hex8, 8, _>(&nh, &[], &nh, &HEX, 0.0);
    same_as_neo_hooke::<Wedge6, 6, _>(&nh, &[], &nh, &wedge(), 0.0);
    // the viscoelastic law without Prony terms: S_0 in the reference frame, pushed forward
    let m = rubber("elastic", 1.2e6, &[]);
    let v = Viscoelastic::from_material(&m, 30.0).unwrap();
    let nh = NeoHooke {
        g: 1.2e6,
        k: m.bulk_modulus(),
    };
    same_as_neo_hooke::<Hex8, 8, _>(&v.step(1e-3), &[0.0; 48], &nh, &HEX, 1e-12);
    same_as_neo_hooke::<Wedge6, 6, _>(&v.step(1e-3), &[0.0; 36], &nh, &wedge(), 1e-12);
}

#[test]
fn test_viscoelastic_glassy_and_relaxed_limits_equal_neo_hooke_with_g0_and_g_inf() {
    let m = synthetic_rubber();
    let v = Viscoelastic::from_material(&m, 30.0).unwrap();
    // a step at dt = 0 from rest: the glassy solid G_0
    let glassy = NeoHooke {
        g: m.g0(),
        k: m.bulk_modulus(),
    };
    let rest = vec![0.0; 8 * v.history_len()];
    same_as_neo_hooke::<Hex8, 8, _>(&v.step(0.0), &rest, &glassy, &HEX, 1e-12);
    // a step of 1e9 s from a loaded history: the branches have relaxed, g_inf is left
    let relaxed = NeoHooke {
        g: m.g_inf_pa,
        k: m.bulk_modulus(),
    };
    let prev = loaded_history::<Hex8, 8>(&v, &HEX);
    same_as_neo_hooke::<Hex8, 8, _>(&v.step(1e9), &prev, &relaxed, &HEX, 1e-9);
    let prev = loaded_history::<Wedge6, 6>(&v, &wedge());
    same_as_neo_hooke::<Wedge6, 6, _>(&v.step(1e9), &prev, &relaxed, &wedge(), 1e-9);
}
