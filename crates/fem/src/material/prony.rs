//! Finite-strain viscoelastic rubber: a Prony series acting on the isochoric stress
//! (J.C. Simo, CMAME 60 (1987); M. Kaliske & H. Rothert, Comput. Mech. 19 (1997); its
//! small-strain form is thesis eq. 4.25-4.35).
//!
//! Energy split W = U(J) + W_iso(C_bar) with U = K/2 (J - 1)^2 (the kernel's) and the
//! instantaneous isochoric neo-Hookean energy G_0/2 (I1_bar - 3), G_0 = g_inf + sum_k g_k the
//! glassy shear modulus (Pa). Its isochoric second Piola-Kirchhoff stress is
//!
//! S_0 = G_0 J^(-2/3) (I - 1/3 tr(C) C^-1),  C = F^T F.
//!
//! Branch k (modulus g_k, relaxation time tau_k) carries the internal stress h_k (Pa, reference
//! frame); with gamma_inf = g_inf / G_0 and gamma_k = g_k / G_0 the recursive update over a step
//! dt (exact for S_0 linear in time over the step) and the stress are
//!
//! h_k^{n+1} = e_k h_k^n + gamma_k c_k (S_0^{n+1} - S_0^n),
//! e_k = exp(-dt / tau_k(T)),  c_k = (1 - e_k) / (dt / tau_k(T))   (c_k = 1 at dt = 0),
//! S_iso = gamma_inf S_0 + sum_k h_k,   tau = F S_iso F^T (isochoric Kirchhoff, Pa),
//!
//! so that a step strain held from t = 0 gives S_iso(t) = G(t) / G_0 S_0 (thesis eq. 2.9).
//! (The h_k are combinations of S_0 at earlier deformations, so tau is deviatoric only in the
//! elastic limits; its trace is part of the pressure the Cauchy stress reports.)
//! Temperature enters through the relaxation times, tau_k(T) = a_T tau_k(T_ref), with
//! log10 a_T = -c1 (T - T_ref) / (c2 + T - T_ref) (WLF, thesis eq. 2.6).
//!
//! The history h_k^n is fixed during the step, so dS_iso/dC = g_alg dS_0/dC with
//! g_alg = gamma_inf + sum_k gamma_k c_k: the algorithmic tangent is g_alg times the
//! instantaneous neo-Hookean one (mu_alg = g_alg G_0 J^(-2/3), tau_alg = g_alg G_0 J^(-2/3)
//! dev(b)), and the geometric stiffness takes the total tau. The step is variational: its
//! incremental potential is psi = g_alg G_0/2 (I1_bar - 3) + H : E with the constant
//! H = sum_k (e_k h_k^n - gamma_k c_k S_0^n) and E = (C - I)/2, so dpsi/dE = S_iso.
//!
//! History per Gauss point (6 (1 + n) values, Voigt [11, 22, 33, 12, 23, 13], Pa, reference
//! frame): [S_0 (6), h_1 (6), ..., h_n (6)], in the order of `Material::terms`. All zero in
//! the undeformed state.
//!
//! Dashpot dissipation rate per unit reference volume (W/m^3; the small-strain form is thesis
//! eq. 4.36-4.40): D = sum_k |h_k|^2 / (2 g_k tau_k(T)), |.| the Frobenius norm.

use super::sym::{congruence, ddot, full, inverse, right_gram, Sym};
use super::{Constitutive, PointStress};
use crate::solid::tensor::{det3, M3};
use roadgrip_state::material::{Material, Wlf};
use roadgrip_state::StateError;

/// The most Prony terms a [`Viscoelastic`] holds (its step coefficients are fixed arrays).
pub const MAX_TERMS: usize = 24;

/// A material that cannot be built.
#[derive(Debug, thiserror::Error)]
pub enum MaterialError {
    #[error(transparent)]
    Invalid(#[from] StateError),
    #[error("material '{name}': {n} Prony terms, at most {MAX_TERMS} are supported")]
    TooManyTerms { name: String, n: usize },
    #[error(
        "material '{name}': temperature {t_c} degC lies at or below the WLF pole \
         (T_ref - c2 = {pole_c} degC); the shift is undefined there"
    )]
    BelowWlfPole { name: String, t_c: f64, pole_c: f64 },
}

/// The viscoelastic rubber of a `material` state, at a temperature.
#[derive(Debug, Clone, PartialEq)]
pub struct Viscoelastic {
    name: String,
    /// Instantaneous (glassy) shear modulus G_0 = g_inf + sum g_k, Pa.
    pub g0: f64,
    /// Bulk modulus, Pa: from G_0 and Poisson's ratio ([`Material::bulk_modulus`]).
    pub k: f64,
    /// g_inf / G_0.
    pub gamma_inf: f64,
    /// g_k / G_0 of the first `n` terms.
    gamma: [f64; MAX_TERMS],
    /// Relaxation times on the master curve (T_ref), s.
    tau_ref_s: [f64; MAX_TERMS],
    n: usize,
    wlf: Wlf,
    /// The shift factor a_T at the temperature the material was built for.
    pub a_t: f64,
}

/// The coefficients of one step (dt, a_T) of a [`Viscoelastic`]: what the Gauss-point update
/// uses. Build once per step and element temperature, use at every Gauss point.
#[derive(Debug, Clone, Copy)]
pub struct ViscoelasticStep<'a> {
    mat: &'a Viscoelastic,
    /// e_k = exp(-dt / tau_k(T))
    decay: [f64; MAX_TERMS],
    /// gamma_k c_k
    gain: [f64; MAX_TERMS],
    /// g_alg = gamma_inf + sum_k gamma_k c_k
    g_alg: f64,
    /// The shift factor a_T of the step.
    a_t: f64,
}

impl Viscoelastic {
    /// The rubber of `m` at `temperature_c` (degC); refuses an invalid material, more than
    /// [`MAX_TERMS`] terms and a temperature at or below the WLF pole.
    pub fn from_material(m: &Material, temperature_c: f64) -> Result<Self, MaterialError> {
        m.validate(&format!("material '{}'", m.name))?;
        let n = m.terms.len();
        if n > MAX_TERMS {
            return Err(MaterialError::TooManyTerms {
                name: m.name.clone(),
                n,
            });
        }
        let g0 = m.g0();
        let mut gamma = [0.0; MAX_TERMS];
        let mut tau_ref_s = [0.0; MAX_TERMS];
        for (i, t) in m.terms.iter().enumerate() {
            gamma[i] = t.g_pa / g0;
            tau_ref_s[i] = t.tau_s;
        }
        let mut v = Viscoelastic {
            name: m.name.clone(),
            g0,
            k: m.bulk_modulus(),
            gamma_inf: m.g_inf_pa / g0,
            gamma,
            tau_ref_s,
            n,
            wlf: m.wlf,
            a_t: 1.0,
        };
        v.a_t = v.shift_factor(temperature_c)?;
        Ok(v)
    }

    /// Number of Prony terms.
    pub fn terms(&self) -> usize {
        self.n
    }

    /// Relaxation time of term `k` on the master curve (at T_ref), s.
    pub fn relaxation_time_s(&self, k: usize) -> f64 {
        self.tau_ref_s[..self.n][k]
    }

    /// Values per Gauss point: 6 (1 + terms).
    pub fn history_len(&self) -> usize {
        6 * (1 + self.n)
    }

    /// The WLF shift factor a_T at `t_c` (degC), refused at or below the pole.
    pub fn shift_factor(&self, t_c: f64) -> Result<f64, MaterialError> {
        if !self.wlf.valid_at(t_c) {
            return Err(MaterialError::BelowWlfPole {
                name: self.name.clone(),
                t_c,
                pole_c: self.wlf.t_ref_c - self.wlf.c2_k,
            });
        }
        Ok(10f64.powf(self.wlf.log10_at(t_c)))
    }

    /// The step coefficients for a step of `dt_s` (s, >= 0) at the material's temperature.
    pub fn step(&self, dt_s: f64) -> ViscoelasticStep<'_> {
        self.step_shifted(dt_s, self.a_t)
    }

    /// The step coefficients for a step of `dt_s` (s, >= 0) with the shift factor `a_t` (> 0)
    /// of another temperature (an element's own, from [`Self::shift_factor`]).
    pub fn step_shifted(&self, dt_s: f64, a_t: f64) -> ViscoelasticStep<'_> {
        assert!(dt_s >= 0.0 && dt_s.is_finite(), "time step {dt_s} s");
        assert!(a_t > 0.0 && a_t.is_finite(), "shift factor {a_t}");
        let mut decay = [0.0; MAX_TERMS];
        let mut gain = [0.0; MAX_TERMS];
        let mut g_alg = self.gamma_inf;
        for k in 0..self.n {
            let x = dt_s / (a_t * self.tau_ref_s[k]);
            decay[k] = (-x).exp();
            let c = if x > 0.0 { -(-x).exp_m1() / x } else { 1.0 };
            gain[k] = self.gamma[k] * c;
            g_alg += gain[k];
        }
        ViscoelasticStep {
            mat: self,
            decay,
            gain,
            g_alg,
            a_t,
        }
    }

    /// The glassy isochoric stress S_0 = G_0 J^(-2/3) (I - 1/3 tr(C) C^-1) (Pa, Voigt) of the
    /// deformation `f` with C = F^T F given as `c`, and J^(-2/3).
    pub fn glassy_isochoric(&self, f: &M3, c: &Sym) -> (Sym, f64) {
        let jf = det3(f);
        let tr_c = c[0] + c[1] + c[2];
        let ci = inverse(c, jf * jf);
        let j23 = jf.powf(-2.0 / 3.0);
        let mu0 = self.g0 * j23;
        let s0 =
            std::array::from_fn(|i| mu0 * (if i < 3 { 1.0 } else { 0.0 } - tr_c / 3.0 * ci[i]));
        (s0, j23)
    }

    /// The isochoric second Piola-Kirchhoff stress S_iso = gamma_inf S_0 + sum_k h_k of one
    /// Gauss point's history (Pa, Voigt): the stress of the update that wrote it. The full
    /// S adds the volumetric part p J C^-1, p the kernel's pressure.
    pub fn pk2(&self, hist: &[f64]) -> Sym {
        let hist = &hist[..self.history_len()];
        let mut s: Sym = std::array::from_fn(|i| self.gamma_inf * hist[i]);
        for h in hist[6..].chunks_exact(6) {
            for i in 0..6 {
                s[i] += h[i];
            }
        }
        s
    }

    /// Dashpot dissipation rate of one Gauss point's history, D = sum_k |h_k|^2 /
    /// (2 g_k a_T tau_k) (W per m^3 of reference volume), `a_t` the point's shift factor.
    pub fn dissipation_rate(&self, a_t: f64, hist: &[f64]) -> f64 {
        let hist = &hist[..self.history_len()];
        hist[6..]
            .chunks_exact(6)
            .enumerate()
            .map(|(k, h)| {
                let h: &Sym = h.try_into().expect("chunks of 6");
                ddot(h, h) / (2.0 * self.gamma[k] * self.g0 * a_t * self.tau_ref_s[k])
            })
            .sum()
    }
}

impl ViscoelasticStep<'_> {
    /// The algorithmic factor g_alg = gamma_inf + sum_k gamma_k c_k of the isochoric tangent
    /// (1 at dt = 0, gamma_inf as dt -> infinity).
    pub fn g_alg(&self) -> f64 {
        self.g_alg
    }

    /// The history recursion of the step alone, for the new glassy stress `s0` (Pa, Voigt):
    /// h_k = e_k h_k,prev + gamma_k c_k (S_0 - S_0,prev) into `next` (with S_0 itself in its
    /// first block), from the history `prev` ([S_0,prev, h_1,prev, ...]); returns the isochoric
    /// stress S_iso = gamma_inf S_0 + sum_k h_k (Pa). What [`Constitutive::update`] does
    /// once it has S_0; the transport of a history along a streamline needs only this.
    pub fn advance(&self, s0: &Sym, prev: &[f64], next: &mut [f64]) -> Sym {
        let m = self.mat;
        let len = m.history_len();
        let (prev, next) = (&prev[..len], &mut next[..len]);
        let ds0: Sym = std::array::from_fn(|i| s0[i] - prev[i]);
        let mut s: Sym = s0.map(|v| m.gamma_inf * v);
        let branches = prev[6..].chunks_exact(6).zip(next[6..].chunks_exact_mut(6));
        let coefficients = self.decay.iter().zip(&self.gain);
        for ((hp, hn), (&e, &g)) in branches.zip(coefficients) {
            for i in 0..6 {
                hn[i] = e * hp[i] + g * ds0[i];
                s[i] += hn[i];
            }
        }
        next[..6].copy_from_slice(s0);
        s
    }
}

impl ViscoelasticStep<'_> {
    /// The recursion's coefficients of the step, per term: the decay e_k and the gain
    /// gamma_k c_k (what a fused update, such as the explicit solver's, runs on).
    pub fn coefficients(&self) -> (&[f64], &[f64]) {
        let n = self.mat.n;
        (&self.decay[..n], &self.gain[..n])
    }
}

impl Viscoelastic {
    /// The branch moduli g_k = gamma_k G_0 of the terms, Pa.
    pub fn branch_moduli(&self) -> Vec<f64> {
        self.gamma[..self.n].iter().map(|g| g * self.g0).collect()
    }
}

impl Constitutive for ViscoelasticStep<'_> {
    fn bulk_modulus(&self) -> f64 {
        self.mat.k
    }

    fn history_len(&self) -> usize {
        self.mat.history_len()
    }

    fn update(&self, _q: usize, f: &M3, prev: &[f64], next: &mut [f64]) -> PointStress {
        let m = self.mat;
        let c = right_gram(f);
        let tr_c = c[0] + c[1] + c[2];
        let (s0, j23) = m.glassy_isochoric(f, &c);
        let mu0 = m.g0 * j23;
        let s = self.advance(&s0, prev, next);
        let tau = full(&congruence(f, &s));
        // tau_alg = g_alg mu0 dev(b), formed from b directly (tr b = tr C)
        let mu_alg = self.g_alg * mu0;
        let mut tau_alg: M3 = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                let b = f[i][0] * f[j][0] + f[i][1] * f[j][1] + f[i][2] * f[j][2];
                tau_alg[i][j] = mu_alg * (b - if i == j { tr_c / 3.0 } else { 0.0 });
            }
        }
        // incremental potential g_alg W_0 + H : E, H = S_iso - g_alg S_0
        let h: Sym = std::array::from_fn(|i| s[i] - self.g_alg * s0[i]);
        let e: Sym = std::array::from_fn(|i| 0.5 * (c[i] - if i < 3 { 1.0 } else { 0.0 }));
        PointStress {
            tau,
            tau_alg,
            mu_alg,
            tr_b: tr_c,
            energy: self.g_alg * 0.5 * m.g0 * (j23 * tr_c - 3.0) + ddot(&h, &e),
        }
    }

    fn dissipation_rate(&self, hist: &[f64]) -> f64 {
        self.mat.dissipation_rate(self.a_t, hist)
    }
}
