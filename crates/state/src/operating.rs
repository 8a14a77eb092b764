//! `roadgrip.operating`: the operating condition of a run: wheel load, inflation pressure,
//! speed, slip, and the temperatures of the air, the pavement and the air inside the tire.

use crate::{StateError, StateKind};
use serde::{Deserialize, Serialize};

/// Contained-air temperature above ambient when none is given, K (thesis Table 4.1 note:
/// 14-16 C above ambient at steady state).
pub const CONTAINED_AIR_RISE_K: f64 = 15.0;

/// Interface friction coefficient when none is given: dry tread rubber on a smooth, clean
/// surface (about 1; the reference case of the rolling stage's contract).
pub const DEFAULT_INTERFACE_MU: f64 = 1.0;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Operating {
    /// Vertical wheel load, N.
    pub load_n: f64,
    /// Inflation pressure (gauge), Pa.
    pub inflation_pa: f64,
    /// Forward speed of the wheel centre, m/s.
    pub speed_m_s: f64,
    /// Longitudinal slip ratio, 0 = free rolling, 1 = locked wheel.
    pub slip_ratio: f64,
    /// Slip angle, degrees.
    #[serde(default)]
    pub slip_angle_deg: f64,
    pub ambient_c: f64,
    pub pavement_c: f64,
    /// Contained air; `None` means ambient + 15 C.
    #[serde(default)]
    pub contained_air_c: Option<f64>,
    /// Coulomb friction coefficient of the tread on the smooth road (the interface part of
    /// the friction, thesis eq. 4.21); `None` means [`DEFAULT_INTERFACE_MU`].
    #[serde(default)]
    pub interface_mu: Option<f64>,
    /// Temperature of the tread rubber in the rolling stages (tire-roll, and through its state
    /// the transient and dissipate; the Prony times shifted by its WLF), degC; `None` means
    /// the ambient (a tire that has stood in the air). A thermal study of one rolling state
    /// sets it, so that its cases share the rolling run. The tire in the water film
    /// (hydroplane-tire) is not a rolling stage: it keeps its footprint's temperature.
    #[serde(default)]
    pub rubber_c: Option<f64>,
}

impl StateKind for Operating {
    const SCHEMA: &'static str = "roadgrip.operating";
    const VERSION: u32 = 1;
    fn check(&self, context: &str) -> Result<(), StateError> {
        self.validate(context)
    }
}

impl Operating {
    /// The contained-air temperature, degC.
    pub fn contained_air(&self) -> f64 {
        self.contained_air_c
            .unwrap_or(self.ambient_c + CONTAINED_AIR_RISE_K)
    }

    /// The temperature of the tread rubber in the rolling stages, degC.
    pub fn rubber(&self) -> f64 {
        self.rubber_c.unwrap_or(self.ambient_c)
    }

    /// The interface friction coefficient, -.
    pub fn interface_mu(&self) -> f64 {
        self.interface_mu.unwrap_or(DEFAULT_INTERFACE_MU)
    }

    /// Refuse a physically impossible condition before any work starts. The accepted ranges
    /// ([`LIMITS`]) hold every road vehicle from a scooter to a loaded aircraft tire; a value
    /// outside them is a typing error (a pressure given in Pa where kPa was meant), not a case.
    pub fn validate(&self, context: &str) -> Result<(), StateError> {
        let bad = |field: &str, problem: String| Err(StateError::invalid(context, field, problem));
        for (field, value, (lo, hi), unit, hint) in [
            ("load_n", self.load_n, LIMITS.load_n, "N", ""),
            ("speed_m_s", self.speed_m_s, LIMITS.speed_m_s, "m/s", ""),
        ] {
            if !(lo..=hi).contains(&value) {
                return bad(
                    field,
                    format!("is {value} {unit}; expected {lo} to {hi} {unit}{hint}"),
                );
            }
        }
        check_inflation_pa("inflation_pa", self.inflation_pa)
            .map_err(|problem| StateError::invalid(context, "inflation_pa", problem))?;
        if self.load_n == 0.0 {
            return bad("load_n", "must be a wheel load > 0 N".into());
        }
        if !(0.0..=1.0).contains(&self.slip_ratio) {
            return bad(
                "slip_ratio",
                "must lie in [0, 1] (0 free rolling, 1 locked wheel)".into(),
            );
        }
        if !(self.slip_angle_deg.is_finite() && self.slip_angle_deg.abs() < 90.0) {
            return bad("slip_angle_deg", "must lie in (-90, 90) degrees".into());
        }
        if !(self.interface_mu().is_finite() && self.interface_mu() >= 0.0) {
            return bad(
                "interface_mu",
                format!(
                    "is {}; expected a friction coefficient >= 0",
                    self.interface_mu()
                ),
            );
        }
        let (_, t_max) = LIMITS.temperature_c;
        for (field, t) in [
            ("ambient_c", self.ambient_c),
            ("pavement_c", self.pavement_c),
            ("contained_air_c", self.contained_air()),
            ("rubber_c", self.rubber()),
        ] {
            if !(t > -273.15 && t <= t_max) {
                return bad(
                    field,
                    format!("is {t} C; expected a temperature above absolute zero (-273.15 C) and at most {t_max} C"),
                );
            }
        }
        Ok(())
    }
}

/// Check a gauge inflation pressure against [`LIMITS`]; `Err` says what was expected, with the
/// hint that a bare number is Pa (`field` names where it came from, for the hint's wording).
pub fn check_inflation_pa(field: &str, p: f64) -> Result<(), String> {
    let (lo, hi) = LIMITS.inflation_pa;
    if (lo..=hi).contains(&p) {
        return Ok(());
    }
    let hint = if p > 0.0 && p < lo && field.starts_with("--") {
        format!(" (a bare number is Pa: did you mean {field} {p}kPa?)")
    } else {
        " (gauge pressure in Pa: 200 kPa is 200000)".to_string()
    };
    Err(format!(
        "is {p} Pa; expected an inflation pressure of {lo} to {hi} Pa{hint}"
    ))
}

/// Physical ranges of an operating condition, inclusive (SI; temperatures degC).
pub struct Limits {
    /// Wheel load, N: up to 500 kN (a loaded wide-body aircraft main-gear tire carries ~250 kN).
    pub load_n: (f64, f64),
    /// Gauge inflation, Pa: 10 kPa (a nearly flat tire) to 2 MPa (aircraft tires run ~1.5 MPa;
    /// passenger cars 150-350 kPa, trucks up to 900 kPa).
    pub inflation_pa: (f64, f64),
    /// Speed, m/s: 0 to 150 m/s (540 km/h).
    pub speed_m_s: (f64, f64),
    /// Temperatures of air, pavement and contained air, degC: above absolute zero, at most
    /// 300 C (tread rubber decomposes well below that).
    pub temperature_c: (f64, f64),
}

/// The ranges [`Operating::validate`] accepts.
pub const LIMITS: Limits = Limits {
    load_n: (0.0, 500e3),
    inflation_pa: (10e3, 2e6),
    speed_m_s: (0.0, 150.0),
    temperature_c: (-273.15, 300.0),
};

#[cfg(test)]
mod tests {
    use super::*;

    fn default_case() -> Operating {
        Operating {
            load_n: 4000.0,
            inflation_pa: 200e3,
            speed_m_s: 70.0 / 3.6,
            slip_ratio: 0.2,
            slip_angle_deg: 0.0,
            ambient_c: 20.0,
            pavement_c: 25.0,
            contained_air_c: None,
            interface_mu: None,
            rubber_c: None,
        }
    }

    #[test]
    fn contained_air_defaults_to_ambient_plus_15() {
        assert_eq!(default_case().contained_air(), 35.0);
    }

    #[test]
    fn test_rubber_defaults_to_the_ambient_and_is_refused_below_absolute_zero() {
        let mut o = default_case();
        assert_eq!(o.rubber(), 20.0);
        o.rubber_c = Some(45.0);
        assert_eq!(o.rubber(), 45.0);
        o.rubber_c = Some(-300.0);
        let e = o.validate("s.ron").unwrap_err().to_string();
        assert!(e.contains("s.ron") && e.contains("rubber_c"), "{e}");
    }

    #[test]
    fn refuses_impossible_conditions() {
        let mut o = default_case();
        o.load_n = -4000.0;
        assert!(o.validate("s").unwrap_err().to_string().contains("load_n"));
        let mut o = default_case();
        o.slip_ratio = 1.2;
        assert!(o
            .validate("s")
            .unwrap_err()
            .to_string()
            .contains("slip_ratio"));
        let mut o = default_case();
        o.pavement_c = -300.0;
        assert!(o
            .validate("s")
            .unwrap_err()
            .to_string()
            .contains("pavement_c"));
        assert!(default_case().validate("s").is_ok());
    }

    #[test]
    fn test_inflation_of_1e30_or_200_pa_is_refused_with_the_range() {
        for p in [1e30, 200.0, f64::NAN] {
            let mut o = default_case();
            o.inflation_pa = p;
            let e = o.validate("s.ron").unwrap_err().to_string();
            assert!(e.contains("inflation_pa") && e.contains("2000000"), "{e}");
        }
    }
}
