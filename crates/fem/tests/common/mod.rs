//! Rubbers and kinematics the viscoelastic tests share.

#![allow(dead_code)] // each test file uses part of it

use roadgrip_state::material::{FitReport, Material, PronyTerm, Sourced, Wlf};
use roadgrip_state::table::is_comment;

fn sourced(value: f64) -> Sourced {
    Sourced {
        value,
        source: "roadgrip-fem test".into(),
    }
}

/// A material with the given long-term modulus and (g_k Pa, tau_k s) terms; WLF with the
/// "universal" constants c1 = 8.86, c2 = 101.6 K about T_ref = 30 degC, nu = 0.45.
pub fn rubber(name: &str, g_inf_pa: f64, terms: &[(f64, f64)]) -> Material {
    Material {
        name: name.into(),
        g_inf_pa,
        terms: terms
            .iter()
            .map(|&(g_pa, tau_s)| PronyTerm { g_pa, tau_s })
            .collect(),
        wlf: Wlf {
            c1: 8.86,
            c2_k: 101.6,
            t_ref_c: 30.0,
        },
        poisson: sourced(0.45),
        density_kg_m3: sourced(1100.0),
        conductivity_w_mk: sourced(0.25),
        specific_heat_j_kgk: sourced(1800.0),
        fit: FitReport::default(),
    }
}

/// A 3-term synthetic rubber, relaxation times one decade apart (1 ms, 10 ms, 100 ms).
pub fn synthetic_rubber() -> Material {
    rubber(
        "synthetic-3",
        1.0e6,
        &[(2.0e6, 1.0e-3), (1.5e6, 1.0e-2), (1.0e6, 1.0e-1)],
    )
}

/// The PIARC 165R15 tread rubber (SBR 1712, thesis Table 2.1) read from
/// data/rheology/prony_piarc_sbr_tref30c.csv: the terms from its rows, g_inf from its header.
pub fn piarc_rubber() -> Material {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/rheology/prony_piarc_sbr_tref30c.csv"
    );
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let g_inf = text
        .lines()
        .filter(|l| is_comment(l))
        .find_map(|l| l.split("g_inf = ").nth(1))
        .and_then(|s| s.split_whitespace().next())
        .and_then(|s| s.parse::<f64>().ok())
        .unwrap_or_else(|| panic!("{path}: no 'g_inf = <Pa>' in the header"));
    let terms: Vec<(f64, f64)> = text
        .lines()
        .filter(|l| !is_comment(l) && !l.starts_with("g_k"))
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let mut c = l.split(',').map(|v| v.trim().parse::<f64>().unwrap());
            (c.next().unwrap(), c.next().unwrap())
        })
        .collect();
    assert_eq!(terms.len(), 4, "{path}: Table 2.1 has 4 terms");
    rubber("piarc-sbr-1712", g_inf, &terms)
}

/// Simple shear F = I + gamma e1 x e2.
pub fn simple_shear(gamma: f64) -> [[f64; 3]; 3] {
    [[1.0, gamma, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
}

/// Rotation by `angle` (rad) about the axis `axis` (any length), Rodrigues.
pub fn rotation(axis: [f64; 3], angle: f64) -> [[f64; 3]; 3] {
    let n = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
    let u = axis.map(|c| c / n);
    let (s, c) = angle.sin_cos();
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let cross = match (i, j) {
                (0, 1) => -u[2],
                (1, 0) => u[2],
                (0, 2) => u[1],
                (2, 0) => -u[1],
                (1, 2) => -u[0],
                (2, 1) => u[0],
                _ => 0.0,
            };
            (if i == j { c } else { 0.0 }) + (1.0 - c) * u[i] * u[j] + s * cross
        })
    })
}

/// The product a b of 3x3 matrices.
pub fn matmul(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

/// The transpose of a 3x3 matrix.
pub fn transpose(a: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| a[j][i]))
}
