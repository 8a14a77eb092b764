//! `roadgrip.material`: the tread rubber as a generalized Maxwell (Prony) solid with a WLF
//! time-temperature shift, plus the constants later stages need (Poisson's ratio, density,
//! thermal conductivity, specific heat).
//!
//! Shear relaxation modulus (thesis eq. 2.9):
//!   G(t) = g_inf + sum_k g_k exp(-t / tau_k)                       [Pa]
//! Storage and loss moduli at angular frequency omega (thesis eq. 2.10-2.11):
//!   G'(w)  = g_inf + sum_k g_k (w tau_k)^2 / (1 + (w tau_k)^2)     [Pa]
//!   G''(w) =         sum_k g_k (w tau_k)   / (1 + (w tau_k)^2)     [Pa]
//! WLF shift (thesis eq. 2.6): log10 aT = -c1 (T - T_ref) / (c2 + T - T_ref); the response at
//! temperature T and frequency w equals the master curve at the reduced frequency w aT, and at
//! time t the master curve at the reduced time t / aT.

use crate::{StateError, StateKind};
use serde::{Deserialize, Serialize};

/// One Maxwell branch: modulus g_k (Pa) and relaxation time tau_k (s).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PronyTerm {
    pub g_pa: f64,
    pub tau_s: f64,
}

/// Williams-Landel-Ferry shift: log10 aT = -c1 (T - T_ref) / (c2 + T - T_ref).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Wlf {
    pub c1: f64,
    /// K (a temperature difference, so also degrees Celsius)
    pub c2_k: f64,
    pub t_ref_c: f64,
}

impl Wlf {
    /// log10 of the shift factor aT at temperature `t_c` (degC).
    ///
    /// Below T_ref - c2 the WLF form has a pole; temperatures there are outside its validity and
    /// callers refuse them ([`Wlf::valid_at`]).
    pub fn log10_at(&self, t_c: f64) -> f64 {
        let d = t_c - self.t_ref_c;
        -self.c1 * d / (self.c2_k + d)
    }

    /// Whether `t_c` lies above the WLF pole (where c2 + T - T_ref > 0).
    pub fn valid_at(&self, t_c: f64) -> bool {
        self.c2_k + t_c - self.t_ref_c > 0.0
    }
}

/// How well the model fits the data it came from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct FitReport {
    /// "nnls" or "staged"
    pub method: String,
    /// RMS and max of log10(model / measured), decades, against the master curve built with the
    /// measured (optimised) shift factors.
    pub rms_log10_storage: f64,
    pub rms_log10_loss: f64,
    pub rms_log10_complex: f64,
    pub max_log10_storage: f64,
    pub max_log10_loss: f64,
    pub max_log10_complex: f64,
    /// The same errors of the model as written (Prony terms with the WLF shift), decades.
    pub rms_log10_storage_wlf: f64,
    pub rms_log10_loss_wlf: f64,
    pub rms_log10_complex_wlf: f64,
    /// Reduced-time window covered by the data, s: 1/(w_max aT_max) .. 1/(w_min aT_min).
    pub tau_window_s: (f64, f64),
    /// Number of data points and isotherms fitted.
    pub n_points: usize,
    pub n_isotherms: usize,
    /// Findings a user must know (terms outside the window, absorbed into g_inf, ...).
    pub notes: Vec<String>,
}

/// Where each default constant came from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sourced {
    pub value: f64,
    pub source: String,
}

/// The viscoelastic tread rubber.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Material {
    pub name: String,
    /// Long-term (equilibrium) shear modulus, Pa.
    pub g_inf_pa: f64,
    pub terms: Vec<PronyTerm>,
    pub wlf: Wlf,
    pub poisson: Sourced,
    /// kg/m^3
    pub density_kg_m3: Sourced,
    /// W/(m K)
    pub conductivity_w_mk: Sourced,
    /// J/(kg K)
    pub specific_heat_j_kgk: Sourced,
    pub fit: FitReport,
}

impl StateKind for Material {
    const SCHEMA: &'static str = "roadgrip.material";
    const VERSION: u32 = 1;
    fn check(&self, context: &str) -> Result<(), StateError> {
        self.validate(context)
    }
}

/// Thesis Table 2.1: the Prony series of the PIARC 165R15 tread (SBR 1712) at T_ref = 30 C, as
/// (g_k Pa, tau_k s), with its long-term modulus and WLF shift.
pub const TABLE_2_1: [(f64, f64); 4] = [
    (4742623.0, 1.74e-06),
    (2814458.0, 0.005098),
    (1365902.0, 17.55506),
    (105709.0, 279605.4),
];
/// g_inf of thesis Table 2.1, Pa.
pub const TABLE_2_1_G_INF_PA: f64 = 1.17e6;
/// The WLF shift of thesis Table 2.1 (T_ref = 30 C).
pub const TABLE_2_1_WLF: Wlf = Wlf {
    c1: 8.86,
    c2_k: 101.6,
    t_ref_c: 30.0,
};

impl Material {
    /// The thesis Table 2.1 rubber with its first `terms` (1-4) Prony terms, Poisson 0.45 and
    /// density 1200 kg/m^3 (thesis Table 3.1), conductivity 0.25 W/(m K) and specific heat
    /// 1800 J/(kg K) (tread rubber, data/thermal/materials.ron): a known card for checks.
    pub fn table_2_1(terms: usize) -> Material {
        let s = |v: f64, source: &str| Sourced {
            value: v,
            source: source.into(),
        };
        Material {
            name: "SBR (thesis Table 2.1)".into(),
            g_inf_pa: TABLE_2_1_G_INF_PA,
            terms: TABLE_2_1[..terms.clamp(1, 4)]
                .iter()
                .map(|&(g_pa, tau_s)| PronyTerm { g_pa, tau_s })
                .collect(),
            wlf: TABLE_2_1_WLF,
            poisson: s(0.45, "thesis Table 3.1"),
            density_kg_m3: s(1200.0, "thesis Table 3.1"),
            conductivity_w_mk: s(0.25, "tread rubber, data/thermal/materials.ron"),
            specific_heat_j_kgk: s(1800.0, "tread rubber, data/thermal/materials.ron"),
            fit: FitReport::default(),
        }
    }

    /// Instantaneous shear modulus G_0 = g_inf + sum g_k, Pa.
    pub fn g0(&self) -> f64 {
        self.g_inf_pa + self.terms.iter().map(|t| t.g_pa).sum::<f64>()
    }

    /// Shear relaxation modulus G(t) on the master curve (T = T_ref), Pa.
    pub fn relaxation(&self, t_s: f64) -> f64 {
        self.g_inf_pa
            + self
                .terms
                .iter()
                .map(|k| k.g_pa * (-t_s / k.tau_s).exp())
                .sum::<f64>()
    }

    /// G(t) at temperature `t_c`: the master curve at reduced time t / aT, Pa.
    pub fn relaxation_at(&self, t_s: f64, t_c: f64) -> f64 {
        self.relaxation(t_s / 10f64.powf(self.wlf.log10_at(t_c)))
    }

    /// (G', G'') at angular frequency `omega` (rad/s) on the master curve, Pa.
    pub fn complex(&self, omega: f64) -> (f64, f64) {
        let mut gs = self.g_inf_pa;
        let mut gl = 0.0;
        for k in &self.terms {
            let wt = omega * k.tau_s;
            let d = 1.0 + wt * wt;
            gs += k.g_pa * wt * wt / d;
            gl += k.g_pa * wt / d;
        }
        (gs, gl)
    }

    /// (G', G'') at angular frequency `omega` (rad/s) and temperature `t_c` (degC), Pa.
    pub fn complex_at(&self, omega: f64, t_c: f64) -> (f64, f64) {
        self.complex(omega * 10f64.powf(self.wlf.log10_at(t_c)))
    }

    /// Bulk modulus from G_0 and Poisson's ratio: K = 2 G (1 + nu) / (3 (1 - 2 nu)), Pa.
    pub fn bulk_modulus(&self) -> f64 {
        let nu = self.poisson.value;
        2.0 * self.g0() * (1.0 + nu) / (3.0 * (1.0 - 2.0 * nu))
    }

    /// Refuse a physically impossible material; `context` names the file.
    pub fn validate(&self, context: &str) -> Result<(), StateError> {
        let bad = |field: &str, problem: &str| Err(StateError::invalid(context, field, problem));
        if !(self.g_inf_pa >= 0.0 && self.g_inf_pa.is_finite()) {
            return bad("g_inf_pa", "must be a finite modulus >= 0 Pa");
        }
        for (i, t) in self.terms.iter().enumerate() {
            if !(t.g_pa > 0.0 && t.g_pa.is_finite()) {
                return bad(
                    &format!("terms[{i}].g_pa"),
                    "must be a finite modulus > 0 Pa",
                );
            }
            if !(t.tau_s > 0.0 && t.tau_s.is_finite()) {
                return bad(&format!("terms[{i}].tau_s"), "must be a finite time > 0 s");
            }
        }
        if self.g0() <= 0.0 {
            return bad(
                "terms",
                "the instantaneous modulus g_inf + sum g_k must be > 0",
            );
        }
        let nu = self.poisson.value;
        if !(-1.0 < nu && nu < 0.5) {
            return bad("poisson.value", "must lie in (-1, 0.5)");
        }
        for (field, v) in [
            ("density_kg_m3.value", self.density_kg_m3.value),
            ("conductivity_w_mk.value", self.conductivity_w_mk.value),
            ("specific_heat_j_kgk.value", self.specific_heat_j_kgk.value),
            ("wlf.c2_k", self.wlf.c2_k),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return bad(field, "must be finite and > 0");
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    pub(crate) fn table_2_1() -> Material {
        Material::table_2_1(2)
    }

    #[test]
    fn limits_of_the_prony_series() {
        let m = table_2_1();
        assert!((m.relaxation(0.0) - m.g0()).abs() < 1e-6);
        assert!((m.relaxation(1e9) - m.g_inf_pa).abs() < 1e-6);
        let (gs, gl) = m.complex(1e-12);
        assert!((gs - m.g_inf_pa).abs() < 1.0 && gl < 1.0);
        let (gs, _) = m.complex(1e12);
        assert!((gs - m.g0()).abs() / m.g0() < 1e-4);
    }

    #[test]
    fn single_maxwell_branch_loss_peaks_at_omega_tau_one() {
        let mut m = table_2_1();
        m.terms.truncate(1);
        m.g_inf_pa = 0.0;
        let tau = m.terms[0].tau_s;
        let (gs, gl) = m.complex(1.0 / tau);
        assert!((gs - 0.5 * m.terms[0].g_pa).abs() < 1e-6);
        assert!((gl - 0.5 * m.terms[0].g_pa).abs() < 1e-6);
    }

    #[test]
    fn wlf_shift_is_zero_at_reference_and_consistent() {
        let m = table_2_1();
        assert_eq!(m.wlf.log10_at(30.0), 0.0);
        // 10 C above T_ref: log aT = -8.86*10/111.6
        assert!((m.wlf.log10_at(40.0) + 8.86 * 10.0 / 111.6).abs() < 1e-12);
        let w = 10.0;
        let a = 10f64.powf(m.wlf.log10_at(60.0));
        assert_eq!(m.complex_at(w, 60.0), m.complex(w * a));
    }

    #[test]
    fn refuses_impossible_values() {
        let mut m = table_2_1();
        m.terms[1].tau_s = -1.0;
        let e = m.validate("m.ron").unwrap_err().to_string();
        assert!(e.contains("terms[1].tau_s"), "{e}");
        let mut m = table_2_1();
        m.poisson.value = 0.5;
        assert!(m.validate("m.ron").is_err());
    }
}
