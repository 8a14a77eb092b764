//! Compressible neo-Hookean rubber in the decoupled form (as Abaqus and CalculiX define it):
//!
//! W = G/2 (I1_bar - 3) + K/2 (J - 1)^2,  I1_bar = J^(-2/3) tr(b),
//!
//! G the shear modulus (Pa), K the bulk modulus (Pa). The static footprint's rubber is the
//! relaxed one, G = g_inf of the Prony series (thesis eq. 2.9 at t -> infinity, the same at
//! every temperature), and K follows from Poisson's ratio nu: K = 2 G (1 + nu) / (3 (1 - 2 nu)).
//!
//! As a [`Constitutive`] law it has no history; its isochoric Kirchhoff stress is
//! tau = mu dev(b), mu = G J^(-2/3), b = F F^T, and its tangent is the structured form of
//! [`crate::material`] with tau_alg = tau and mu_alg = mu.

use super::{Constitutive, PointStress};
use crate::solid::tensor::{det3, M3};
use roadgrip_state::material::Material;

/// The decoupled neo-Hookean solid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NeoHooke {
    /// Shear modulus, Pa.
    pub g: f64,
    /// Bulk modulus, Pa.
    pub k: f64,
}

impl NeoHooke {
    /// From the small-strain Young's modulus (Pa) and Poisson's ratio.
    pub fn from_e_nu(e: f64, nu: f64) -> Self {
        NeoHooke {
            g: e / (2.0 * (1.0 + nu)),
            k: e / (3.0 * (1.0 - 2.0 * nu)),
        }
    }

    /// From shear modulus (Pa) and Poisson's ratio.
    pub fn from_g_nu(g: f64, nu: f64) -> Self {
        NeoHooke {
            g,
            k: 2.0 * g * (1.0 + nu) / (3.0 * (1.0 - 2.0 * nu)),
        }
    }

    /// The fully relaxed rubber of a `material`: G = g_inf = G(t -> infinity), the same at
    /// every temperature (the WLF shift moves only the relaxation times); K from the
    /// material's Poisson's ratio.
    pub fn relaxed(m: &Material) -> Self {
        Self::from_g_nu(m.g_inf_pa, m.poisson.value)
    }

    /// Small-strain Young's modulus E = 9 K G / (3 K + G), Pa.
    pub fn youngs(&self) -> f64 {
        9.0 * self.k * self.g / (3.0 * self.k + self.g)
    }

    /// Small-strain Poisson's ratio (3 K - 2 G) / (2 (3 K + G)).
    pub fn poisson(&self) -> f64 {
        (3.0 * self.k - 2.0 * self.g) / (2.0 * (3.0 * self.k + self.g))
    }
}

impl Constitutive for NeoHooke {
    fn bulk_modulus(&self) -> f64 {
        self.k
    }

    fn history_len(&self) -> usize {
        0
    }

    fn update(&self, _q: usize, f: &M3, _prev: &[f64], _next: &mut [f64]) -> PointStress {
        let mut b: M3 = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                b[i][j] = (0..3).map(|kk| f[i][kk] * f[j][kk]).sum();
            }
        }
        let jf = det3(f);
        let tr_b = b[0][0] + b[1][1] + b[2][2];
        let mu = self.g * jf.powf(-2.0 / 3.0);
        let mut tau: M3 = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                tau[i][j] = mu * (b[i][j] - if i == j { tr_b / 3.0 } else { 0.0 });
            }
        }
        PointStress {
            tau,
            tau_alg: tau,
            mu_alg: mu,
            tr_b,
            energy: 0.5 * self.g * (jf.powf(-2.0 / 3.0) * tr_b - 3.0),
        }
    }

    fn dissipation_rate(&self, _hist: &[f64]) -> f64 {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn elastic_constants_round_trip() {
        let m = NeoHooke::from_e_nu(5.0e6, 0.45);
        assert!((m.youngs() - 5.0e6).abs() < 1e-6);
        assert!((m.poisson() - 0.45).abs() < 1e-12);
    }
}
