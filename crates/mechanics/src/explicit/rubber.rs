//! The rubber at an element's centre in the explicit solver: the second Piola-Kirchhoff
//! stress of the mean deformation gradient, the free energy it stores and, for the Prony-series
//! rubber, the energy its dashpots dissipate over the step.
//!
//! Both laws split the energy as the implicit ones do (`roadgrip_fem::material`):
//! U(J) = K/2 (J - 1)^2 with S_vol = K (J - 1) J C^-1, and the isochoric neo-Hookean part
//! S_0 = G J^(-2/3) (I - tr C / 3 C^-1). The elastic law takes S = S_0 + S_vol with the free
//! energy G/2 (J^(-2/3) tr C - 3) + U; the viscoelastic one takes S_0 with the glassy modulus
//! G_0 through the recursion of [`roadgrip_fem::material::prony`],
//! S = gamma_inf S_0 + H + S_vol with H = sum_k h_k.
//!
//! The viscoelastic energy account: gamma_inf W_0 + U is hyperelastic (its stress is its
//! gradient), so the stress power beyond its rate is H : dE/dt, the work into the branches.
//! Their springs hold B = sum_k |h_k|^2 / (4 g_k) (the shear energy g eps:eps of each branch's
//! elastic strain: exact in the small-strain limit), and the dashpots dissipate the rest,
//!
//! D_step = 1/2 (H_prev + H) : (E - E_prev) - (B - B_prev),  E = (C - I) / 2,
//!
//! the work-based dissipation, which over a closed strain cycle is the cycle's work whatever
//! the strain. The dashpot rate sum_k |h_k|^2 / (2 g_k tau_k), its small-strain form, is kept
//! too (times the step, at the step's end): never negative, it shares a total among elements
//! where the work account, over a stretch shorter than a cycle, can dip below zero.
//!
//! The recursion h_k = e_k h_k,prev + gamma_k c_k (S_0 - S_0,prev) is that of
//! [`roadgrip_fem::material::ViscoelasticStep::advance`], fused here with the sums H_prev, H
//! and B in one pass over the branches (the explicit step's hottest loop).

use roadgrip_fem::material::sym::{inverse, right_gram, Sym};
use roadgrip_fem::material::{NeoHooke, Viscoelastic, ViscoelasticStep, MAX_TERMS};
use roadgrip_fem::solid::tensor::{det3, M3};

/// J^(-1/3) by Newton's iteration y <- y (4 - J y^3) / 3 from the series about J = 1 (to
/// round-off in four iterations for J within 0.7-1.4, rubber's range; the library's cube
/// root beyond it).
#[inline]
fn inverse_cube_root(j: f64) -> f64 {
    if !(0.7..=1.4).contains(&j) {
        return 1.0 / j.cbrt();
    }
    let d = j - 1.0;
    let mut y = 1.0 - d / 3.0 + 2.0 * d * d / 9.0;
    for _ in 0..4 {
        y *= (4.0 - j * y * y * y) / 3.0;
    }
    y
}

/// The rubber of the explicit solids.
pub enum Rubber<'m> {
    /// One elastic neo-Hookean solid.
    Elastic(NeoHooke),
    /// The Prony-series rubber: a table of step coefficients (one per distinct temperature),
    /// each element's entry in it and 1 / (4 g_k) of each branch.
    Viscoelastic {
        law: &'m Viscoelastic,
        steps: Vec<Coefficients>,
        of_element: Vec<u32>,
        quarter_compliance: Vec<f64>,
    },
}

/// One step's recursion coefficients per branch: decay e_k, gain gamma_k c_k and the dashpot
/// rate's weight dt / (2 g_k tau_k).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coefficients {
    decay: [f64; MAX_TERMS],
    gain: [f64; MAX_TERMS],
    rate: [f64; MAX_TERMS],
}

impl Coefficients {
    fn of(law: &Viscoelastic, step: &ViscoelasticStep<'_>, dt_s: f64, a_t: f64) -> Self {
        let (d, g) = step.coefficients();
        let mut c = Coefficients {
            decay: [0.0; MAX_TERMS],
            gain: [0.0; MAX_TERMS],
            rate: [0.0; MAX_TERMS],
        };
        c.decay[..d.len()].copy_from_slice(d);
        c.gain[..g.len()].copy_from_slice(g);
        for (k, gk) in law.branch_moduli().into_iter().enumerate() {
            if gk > 0.0 {
                c.rate[k] = dt_s / (2.0 * gk * a_t * law.relaxation_time_s(k));
            }
        }
        c
    }
}

/// What the viscoelastic account carries from one step to the next at an element centre:
/// C (Voigt) and the branch energy B (J/m^3).
pub type StrainState = [f64; 7];

/// What the law gives back at one element centre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CentreStress {
    /// First Piola-Kirchhoff stress P = F S, Pa.
    pub p: M3,
    /// Free energy per unit reference volume, J/m^3.
    pub stored: f64,
    /// Energy the dashpots dissipated over the step by the work account, J/m^3.
    pub dissipated: f64,
    /// The same by the dashpot rate at the step's end times the step, J/m^3.
    pub dashpot: f64,
    /// C and B of this step, for the next.
    pub strain: StrainState,
}

impl<'m> Rubber<'m> {
    /// The Prony rubber `law` stepping by `dt_s` with the shift factor `a_t[e]` of each
    /// element; the distinct shift factors share one step each.
    pub fn viscoelastic(law: &'m Viscoelastic, dt_s: f64, a_t: &[f64]) -> Self {
        let mut steps = Vec::new();
        let mut keys: std::collections::HashMap<u64, u32> = Default::default();
        let mut of_element = Vec::with_capacity(a_t.len());
        for &a in a_t {
            let k = *keys.entry(a.to_bits()).or_insert_with(|| {
                steps.push(Coefficients::of(law, &law.step_shifted(dt_s, a), dt_s, a));
                steps.len() as u32 - 1
            });
            of_element.push(k);
        }
        let quarter_compliance = law
            .branch_moduli()
            .into_iter()
            .map(|g| if g > 0.0 { 0.25 / g } else { 0.0 })
            .collect();
        Rubber::Viscoelastic {
            law,
            steps,
            of_element,
            quarter_compliance,
        }
    }

    /// History values per element (the viscoelastic layout of one Gauss point; none for the
    /// elastic law).
    pub fn history_len(&self) -> usize {
        match self {
            Rubber::Elastic(_) => 0,
            Rubber::Viscoelastic { law, .. } => law.history_len(),
        }
    }

    /// Shear modulus the stable step and the hourglass control are made for (the glassy one),
    /// and bulk modulus, Pa.
    pub fn moduli(&self) -> (f64, f64) {
        match self {
            Rubber::Elastic(m) => (m.g, m.k),
            Rubber::Viscoelastic { law, .. } => (law.g0, law.k),
        }
    }

    /// The stress of element `e` at deformation `f`, its history `hist` advanced in place,
    /// from the strain state of the step before `before`; `None` for an inverted element
    /// (J <= 0).
    #[inline]
    pub fn stress(
        &self,
        e: usize,
        f: &M3,
        hist: &mut [f64],
        before: &StrainState,
    ) -> Option<CentreStress> {
        let j = det3(f);
        if j <= 0.0 {
            return None;
        }
        let c = right_gram(f);
        let ci = inverse(&c, j * j);
        let tr_c = c[0] + c[1] + c[2];
        let j13 = inverse_cube_root(j);
        let j23 = j13 * j13;
        let (g, k) = self.moduli();
        let mu = g * j23;
        let s0: Sym =
            std::array::from_fn(|i| mu * (if i < 3 { 1.0 } else { 0.0 } - tr_c / 3.0 * ci[i]));
        let w0 = 0.5 * g * (j23 * tr_c - 3.0);
        let u = 0.5 * k * (j - 1.0) * (j - 1.0);
        let pv = k * (j - 1.0) * j;
        let mut strain: StrainState = [c[0], c[1], c[2], c[3], c[4], c[5], 0.0];
        let (s_iso, stored, dissipated, dashpot) = match self {
            Rubber::Elastic(_) => (s0, w0 + u, 0.0, 0.0),
            Rubber::Viscoelastic {
                law,
                steps,
                of_element,
                quarter_compliance,
            } => {
                let co = &steps[of_element[e] as usize];
                let n = law.terms();
                let ds0: Sym = std::array::from_fn(|i| s0[i] - hist[i]);
                let (mut h_prev, mut h_new) = ([0.0; 6], [0.0; 6]);
                let (mut branches, mut dashpot) = (0.0, 0.0);
                for (k, hb) in hist[6..6 * (n + 1)].chunks_exact_mut(6).enumerate() {
                    let (d, g) = (co.decay[k], co.gain[k]);
                    let mut sq = 0.0;
                    for i in 0..6 {
                        let hp = hb[i];
                        let h = d * hp + g * ds0[i];
                        hb[i] = h;
                        h_prev[i] += hp;
                        h_new[i] += h;
                        sq += if i < 3 { h * h } else { 2.0 * h * h };
                    }
                    branches += sq * quarter_compliance[k];
                    dashpot += sq * co.rate[k];
                }
                hist[..6].copy_from_slice(&s0);
                // H_mid : (E - E_prev), E = (C - I) / 2, Voigt shear entries counted twice
                let mut work = 0.0;
                for i in 0..6 {
                    let w = if i < 3 { 0.25 } else { 0.5 };
                    work += w * (h_prev[i] + h_new[i]) * (c[i] - before[i]);
                }
                strain[6] = branches;
                let s: Sym = std::array::from_fn(|i| law.gamma_inf * s0[i] + h_new[i]);
                (
                    s,
                    law.gamma_inf * w0 + u + branches,
                    work - (branches - before[6]),
                    dashpot,
                )
            }
        };
        let s: Sym = std::array::from_fn(|i| s_iso[i] + pv * ci[i]);
        let sm = roadgrip_fem::material::sym::full(&s);
        let mut p = [[0.0; 3]; 3];
        for a in 0..3 {
            for b in 0..3 {
                p[a][b] = f[a][0] * sm[0][b] + f[a][1] * sm[1][b] + f[a][2] * sm[2][b];
            }
        }
        Some(CentreStress {
            p,
            stored,
            dissipated,
            dashpot,
            strain,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn test_inverse_cube_root_is_exact_to_round_off() {
        for j in [0.3, 0.7, 0.8, 0.97, 1.0, 1.02, 1.3, 1.4, 2.5] {
            let y = inverse_cube_root(j);
            assert!((y * y * y * j - 1.0).abs() < 4e-16, "{j}: {y}");
        }
    }
}
