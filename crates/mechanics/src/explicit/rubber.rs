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
//! the strain. The rate sum_k |h_k|^2 / (2 g_k tau_k) of the dashpots, integrated exactly over
//! the step ([`roadgrip_fem::material::ViscoelasticStep::advance_with_energy`]), is its
//! small-strain form; both are reported, their difference the finite-strain part.

use roadgrip_fem::material::sym::{inverse, right_gram, Sym};
use roadgrip_fem::material::{NeoHooke, Viscoelastic, ViscoelasticStep};
use roadgrip_fem::solid::tensor::{det3, M3};

/// The rubber of the explicit solids.
pub enum Rubber<'m> {
    /// One elastic neo-Hookean solid.
    Elastic(NeoHooke),
    /// The Prony-series rubber: a table of step coefficients (one per distinct temperature) and
    /// each element's entry in it.
    Viscoelastic {
        law: &'m Viscoelastic,
        steps: Vec<ViscoelasticStep<'m>>,
        of_element: Vec<u32>,
    },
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
    /// The same by the small-strain dashpot rate, J/m^3.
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
                steps.push(law.step_shifted(dt_s, a));
                steps.len() as u32 - 1
            });
            of_element.push(k);
        }
        Rubber::Viscoelastic {
            law,
            steps,
            of_element,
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

    /// The stress of element `e` at deformation `f` from history `prev` (new history into
    /// `next`) and the strain state of the step before `before`; `None` for an inverted
    /// element (J <= 0).
    #[inline]
    pub fn stress(
        &self,
        e: usize,
        f: &M3,
        prev: &[f64],
        next: &mut [f64],
        before: &StrainState,
    ) -> Option<CentreStress> {
        let j = det3(f);
        if j <= 0.0 {
            return None;
        }
        let c = right_gram(f);
        let ci = inverse(&c, j * j);
        let tr_c = c[0] + c[1] + c[2];
        let j23 = j.powf(-2.0 / 3.0);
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
            } => {
                let step = &steps[of_element[e] as usize];
                let (s, energy) = step.advance_with_energy(&s0, prev, next);
                let branch_sum = |h: &[f64]| -> Sym {
                    let mut out = [0.0; 6];
                    for b in h[6..law.history_len()].chunks_exact(6) {
                        for i in 0..6 {
                            out[i] += b[i];
                        }
                    }
                    out
                };
                let (h_prev, h_new) = (branch_sum(prev), branch_sum(next));
                let work: f64 = (0..6)
                    .map(|i| {
                        let w = if i < 3 { 1.0 } else { 2.0 };
                        w * 0.5 * (h_prev[i] + h_new[i]) * 0.5 * (c[i] - before[i])
                    })
                    .sum();
                strain[6] = energy.branches;
                (
                    s,
                    law.gamma_inf * w0 + u + energy.branches,
                    work - (energy.branches - before[6]),
                    energy.dissipated,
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
