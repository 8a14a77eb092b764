//! Empirical hydroplaning speeds (thesis 6.3-6.4), each in the units of its original report,
//! with the SI conversion at the edge ([`evaluate`]).
//!
//! The thesis text is an imperfect transcription. The original reports (Gallaway et al. 1979,
//! FHWA-RD-79-31; Horne & Dreher 1963, NASA TN D-2056; Anderson et al. 1998, NCHRP Report 415
//! for PAVDRN) were not available in the project's reference corpus, so every formula was
//! checked for internal consistency instead: the imperial forms (Gallaway, Huebner) against the
//! metric forms PAVDRN derives from them (thesis 6.55-6.56), and the NASA coefficients against
//! the lift-coefficient form 6.49. What that check found is written at each function:
//! - Gallaway 1979 (6.53): the texture exponent is 0.14, not the 0.04 printed, and the constant
//!   7.817 (PAVDRN's 35.15 = 28.952 * 25.4^0.06 and its `(0.0393 MTD)^0.14` confirm both).
//! - Gallaway 1971 water depth (6.47): the texture factor is `T^0.11`, not `(I/T)^-0.11`; with
//!   `T^0.11` the imperial constant 3.38e-3 converts exactly to the metric 0.01485 of the
//!   literature, with `(I/T)^-0.11` it does not.
//! - Huebner (6.46) is the imperial form of PAVDRN's 6.55, which PAVDRN applies *below* 2.4 mm;
//!   the thesis sentence "valid above 2.4 mm" contradicts its own 6.55. The conversion of
//!   26.04 mph in^0.259 gives 96.86 km/h mm^0.259 against the 96.3 printed in 6.55 (0.6 %).
//! - NASA 6.50-6.51: 6.36 sqrt(p) km/h (p in kPa) is 6.49 with C_L = 0.641, and 5.43 sqrt(p)
//!   is C_L = 0.879; the thesis' "0.7 rolling, 0.95 sliding" do not reproduce its own constants.
//! - Wambold (6.54) lists four values for five coefficients, so it cannot be evaluated as
//!   printed: it is computed only when the user gives all five (`--wambold-k`).

/// Unit conversions to SI.
pub const PSI_PA: f64 = 6894.757293168;
pub const MPH_M_S: f64 = 0.44704;
pub const KMH_M_S: f64 = 1.0 / 3.6;
pub const INCH_M: f64 = 0.0254;
pub const FOOT_M: f64 = 0.3048;
/// Density of water, kg/m^3.
pub const RHO_WATER: f64 = 1000.0;
/// PAVDRN's switch between Huebner's and Gallaway's equations, m (2.4 mm).
pub const PAVDRN_SWITCH_M: f64 = 2.4e-3;
/// Smallest water depth at which dynamic hydroplaning is observed, m (0.05 in; Horne 1974,
/// thesis Table 6.1: "greater than (0.05-0.10) in").
pub const DYNAMIC_MIN_DEPTH_M: f64 = 0.05 * INCH_M;

/// NASA rolling-tire hydroplaning speed (thesis eq. 6.50), km/h; `p_kpa` inflation in kPa.
/// Exact as printed: 6.36 sqrt(p).
pub fn nasa_rolling_kmh(p_kpa: f64) -> f64 {
    6.36 * p_kpa.sqrt()
}

/// NASA locked-wheel hydroplaning speed (thesis eq. 6.51), km/h; `p_kpa` in kPa.
pub fn nasa_locked_kmh(p_kpa: f64) -> f64 {
    5.43 * p_kpa.sqrt()
}

/// General lift-coefficient form (thesis eq. 6.48-6.49): lift = bearing pressure at
/// v = sqrt(2 p / (rho C_L)); SI in and out (Pa, kg/m^3, m/s).
pub fn lift_balance_m_s(p_pa: f64, rho: f64, c_l: f64) -> f64 {
    (2.0 * p_pa / (rho * c_l)).sqrt()
}

/// The lift coefficient a speed constant k of `v = k sqrt(p)` (km/h, kPa) stands for:
/// C_L = 2 * 3.6^2 * 1000 / (rho k^2).
pub fn lift_coefficient_of_constant(k: f64) -> f64 {
    2.0 * 3.6 * 3.6 * 1000.0 / (RHO_WATER * k * k)
}

/// Horne et al. (1986) footprint-aspect-ratio model (thesis eq. 6.44), mph; `far` = footprint
/// width / length, `p_psi` inflation in psi. A truck-tire correlation.
pub fn horne_far_mph(far: f64, p_psi: f64) -> f64 {
    51.8 - 17.15 * far + 0.72 * p_psi
}

/// NASA spin-down speed for truck tires (Horne 1984; thesis eq. 6.52), mph, `p_psi` in psi:
/// 23.3 p^0.21 (1.4/FAR)^0.5. The thesis gives no units; US units (mph, psi) as in the NASA
/// truck-tire work are assumed.
pub fn horne_spindown_mph(p_psi: f64, far: f64) -> f64 {
    23.3 * p_psi.powf(0.21) * (1.4 / far).sqrt()
}

/// Agarwal & Henry (1977) locked wheel, thin films (thesis eq. 6.45), mph; `t_in` water film
/// thickness in inches; measured below 2.4 mm.
pub fn agarwal_henry_mph(t_in: f64) -> f64 {
    37.5 + 5.28 * t_in.powf(-0.5)
}

/// Huebner et al. (1986) (thesis eq. 6.46), mph; `t_in` water film thickness in inches.
pub fn huebner_mph(t_in: f64) -> f64 {
    26.04 * t_in.powf(-0.259)
}

/// Gallaway et al. (1979) (thesis eq. 6.53, corrected as in the module text), mph:
/// v = SD^0.04 p^0.3 (TRD + 1)^0.06 A, A = max(10.409 / t^0.06 + 3.507,
/// (28.952 / t^0.06 - 7.817) TXD^0.14); SD spin-down in %, p in psi, TRD tread depth in
/// 1/32 in, t water film thickness in in, TXD mean texture depth in in.
pub fn gallaway_1979_mph(sd_pct: f64, p_psi: f64, trd_32: f64, t_in: f64, txd_in: f64) -> f64 {
    let a1 = 10.409 / t_in.powf(0.06) + 3.507;
    let a2 = (28.952 / t_in.powf(0.06) - 7.817) * txd_in.powf(0.14);
    sd_pct.powf(0.04) * p_psi.powf(0.3) * (trd_32 + 1.0).powf(0.06) * a1.max(a2)
}

/// PAVDRN (NCHRP 415; thesis eq. 6.55-6.56), km/h; `t_mm` water film thickness and `mtd_mm`
/// mean texture depth in mm. Below 2.4 mm: 96.3 t^-0.259 (Huebner in metric); from 2.4 mm:
/// 4.94 A with A = max(12.64 / t^0.06 + 3.507, (35.15 / t^0.06 - 7.817) (0.0393 MTD)^0.14)
/// (Gallaway's A with t in mm and the texture in inches; the factor 4.94 holds Gallaway's
/// SD^0.04 p^0.3 (TRD+1)^0.06 at PAVDRN's fixed 10 % spin-down, 165 kPa, in km/h).
pub fn pavdrn_kmh(t_mm: f64, mtd_mm: f64) -> f64 {
    if t_mm < PAVDRN_SWITCH_M * 1e3 {
        96.3 * t_mm.powf(-0.259)
    } else {
        let a1 = 12.64 / t_mm.powf(0.06) + 3.507;
        let a2 = (35.15 / t_mm.powf(0.06) - 7.817) * (0.0393 * mtd_mm).powf(0.14);
        4.94 * a1.max(a2)
    }
}

/// Wambold et al. (1984) as printed in the thesis (eq. 6.54), km/h:
/// v = k1 (TD/25.4 + 1)^k2 MTD^k3 (k4 / WT^k5 + 1) * 3.5, TD tread depth, MTD texture depth,
/// WT water film thickness, all in mm. The coefficients must be given (see the module text).
pub fn wambold_kmh(k: [f64; 5], td_mm: f64, mtd_mm: f64, wt_mm: f64) -> f64 {
    k[0] * (td_mm / 25.4 + 1.0).powf(k[1])
        * mtd_mm.powf(k[2])
        * (k[3] / wt_mm.powf(k[4]) + 1.0)
        * 3.5
}

/// Gallaway et al. (1971) water depth above the texture on an ungrooved pavement (thesis eq.
/// 6.47, corrected as in the module text), in: d = 3.38e-3 T^0.11 L^0.43 I^0.59 S^-0.42 - T;
/// `t_in` texture depth in in, `l_ft` drainage path length in ft, `i_in_h` rainfall intensity
/// in in/h, `s` cross slope in ft/ft. Negative means the water stays within the texture.
pub fn gallaway_water_depth_in(t_in: f64, l_ft: f64, i_in_h: f64, s: f64) -> f64 {
    3.38e-3 * t_in.powf(0.11) * l_ft.powf(0.43) * i_in_h.powf(0.59) * s.powf(-0.42) - t_in
}

/// The same in SI: texture depth, drainage length, depth in m; rainfall in m/s; slope in m/m.
pub fn gallaway_water_depth_m(texture_m: f64, length_m: f64, rain_m_s: f64, slope: f64) -> f64 {
    let i_in_h = rain_m_s * 3600.0 / INCH_M;
    gallaway_water_depth_in(texture_m / INCH_M, length_m / FOOT_M, i_in_h, slope) * INCH_M
}

/// Inputs of [`evaluate`], SI.
#[derive(Debug, Clone, PartialEq)]
pub struct Inputs {
    /// Inflation pressure (gauge), Pa.
    pub pressure_pa: f64,
    /// Water film thickness above the texture, m.
    pub water_depth_m: Option<f64>,
    /// Mean texture depth of the pavement, m.
    pub mtd_m: Option<f64>,
    /// Tire tread depth, m.
    pub tread_depth_m: Option<f64>,
    /// Footprint width / length.
    pub footprint_aspect: Option<f64>,
    /// Wheel spin-down defining hydroplaning in Gallaway's model, %.
    pub spin_down_pct: f64,
    /// Wambold's coefficients k1..k5, when known.
    pub wambold_k: Option<[f64; 5]>,
}

/// One model evaluated.
#[derive(Debug, Clone, PartialEq)]
pub struct Prediction {
    pub name: &'static str,
    /// Hydroplaning speed, m/s; `None` when the model lacks an input.
    pub speed_m_s: Option<f64>,
    /// `ok`, `warning: ...` outside the range of validity, or `not evaluated: ...`.
    pub validity: String,
    pub source: &'static str,
}

impl Prediction {
    /// The prediction as the `hydro` state records it.
    pub fn to_state(&self) -> roadgrip_state::hydro::EmpiricalSpeed {
        roadgrip_state::hydro::EmpiricalSpeed {
            model: self.name.to_string(),
            speed_m_s: self.speed_m_s,
            validity: self.validity.clone(),
            source: self.source.to_string(),
        }
    }
}

/// The empirical speeds of a smooth tire (no tread depth, no texture given) at inflation
/// `pressure_pa` over a film of `depth_m`: what a water-film simulation is set beside.
pub fn smooth_tire_on_film(
    pressure_pa: f64,
    depth_m: f64,
) -> Result<Vec<roadgrip_state::hydro::EmpiricalSpeed>, crate::Error> {
    let inp = Inputs {
        water_depth_m: Some(depth_m),
        tread_depth_m: Some(0.0),
        ..Inputs::new(pressure_pa)
    };
    Ok(evaluate(&inp)?.iter().map(Prediction::to_state).collect())
}

impl Inputs {
    /// At `pressure_pa` only: a flooded surface, the thesis' 10 % spin-down, no texture,
    /// tread, footprint or Wambold coefficients given.
    pub fn new(pressure_pa: f64) -> Self {
        Inputs {
            pressure_pa,
            water_depth_m: None,
            mtd_m: None,
            tread_depth_m: None,
            footprint_aspect: None,
            spin_down_pct: 10.0,
            wambold_k: None,
        }
    }

    /// Refuse physically impossible inputs, naming the option.
    pub fn validate(&self) -> Result<(), crate::Error> {
        let positive = |name: &str, v: Option<f64>| match v {
            Some(x) if !(x > 0.0 && x.is_finite()) => {
                Err(crate::Error::input(name, format!("must be > 0, got {x}")))
            }
            _ => Ok(()),
        };
        roadgrip_state::operating::check_inflation_pa("--pressure", self.pressure_pa)
            .map_err(|problem| crate::Error::input("--pressure", problem))?;
        positive("--water-depth", self.water_depth_m)?;
        positive("--mtd", self.mtd_m)?;
        positive("--footprint-aspect", self.footprint_aspect)?;
        positive("--spin-down", Some(self.spin_down_pct))?;
        if let Some(t) = self.tread_depth_m {
            if !(t >= 0.0 && t.is_finite()) {
                return Err(crate::Error::input(
                    "--tread-depth",
                    format!("must be >= 0, got {t}"),
                ));
            }
        }
        if self.spin_down_pct > 100.0 {
            return Err(crate::Error::input(
                "--spin-down",
                "is a percentage of the free-rolling wheel speed, at most 100",
            ));
        }
        if self
            .wambold_k
            .is_some_and(|k| k.iter().any(|k| !k.is_finite()))
        {
            return Err(crate::Error::input(
                "--wambold-k",
                "expected five finite numbers k1,k2,k3,k4,k5",
            ));
        }
        Ok(())
    }
}

fn ok() -> String {
    "ok".to_string()
}

/// Evaluate every model at the inputs.
pub fn evaluate(inp: &Inputs) -> Result<Vec<Prediction>, crate::Error> {
    inp.validate()?;
    let p_kpa = inp.pressure_pa / 1e3;
    let p_psi = inp.pressure_pa / PSI_PA;
    let depth_validity = match inp.water_depth_m {
        Some(t) if t < DYNAMIC_MIN_DEPTH_M => format!(
            "warning: water depth {:.2} mm is below the 1.3-2.5 mm needed for dynamic hydroplaning (Horne 1974, thesis Table 6.1)",
            t * 1e3
        ),
        Some(_) => ok(),
        None => "ok (assumes a flooded surface, depth > 2.5 mm)".to_string(),
    };
    let mut out = vec![
        Prediction {
            name: "nasa_rolling",
            speed_m_s: Some(nasa_rolling_kmh(p_kpa) * KMH_M_S),
            validity: depth_validity.clone(),
            source: "Horne & Dreher 1963 (NASA TN D-2056); thesis eq. 6.50",
        },
        Prediction {
            name: "nasa_locked",
            speed_m_s: Some(nasa_locked_kmh(p_kpa) * KMH_M_S),
            validity: depth_validity.clone(),
            source: "Horne & Dreher 1963; thesis eq. 6.51",
        },
        Prediction {
            name: "lift_balance_cl_0.7",
            speed_m_s: Some(lift_balance_m_s(inp.pressure_pa, RHO_WATER, 0.7)),
            validity: depth_validity,
            source: "thesis eq. 6.49 with the rolling C_L = 0.7",
        },
    ];
    let far_pred = |name, f: fn(f64, f64) -> f64, swap: bool, source| match inp.footprint_aspect {
        Some(far) => Prediction {
            name,
            speed_m_s: Some(if swap { f(p_psi, far) } else { f(far, p_psi) } * MPH_M_S),
            validity: if (0.3..=1.5).contains(&far) {
                "ok (truck-tire correlation; a passenger tire is an extrapolation)".to_string()
            } else {
                format!("warning: footprint aspect {far} is outside 0.3-1.5")
            },
            source,
        },
        None => Prediction {
            name,
            speed_m_s: None,
            validity: "not evaluated: needs --footprint-aspect".to_string(),
            source,
        },
    };
    out.push(far_pred(
        "horne_far",
        horne_far_mph,
        false,
        "Horne et al. 1986; thesis eq. 6.44",
    ));
    out.push(far_pred(
        "horne_spindown",
        horne_spindown_mph,
        true,
        "Horne 1984; thesis eq. 6.52",
    ));
    let Some(t) = inp.water_depth_m else {
        for (name, source) in [
            ("agarwal_henry", "Agarwal & Henry 1977; thesis eq. 6.45"),
            ("huebner", "Huebner et al. 1986; thesis eq. 6.46"),
            (
                "gallaway_1979",
                "Gallaway et al. 1979 (FHWA-RD-79-31); thesis eq. 6.53",
            ),
            (
                "pavdrn",
                "Anderson et al. 1998 (NCHRP 415); thesis eq. 6.55-6.56",
            ),
            ("wambold", "Wambold et al. 1984; thesis eq. 6.54"),
        ] {
            out.push(Prediction {
                name,
                speed_m_s: None,
                validity: "not evaluated: needs --water-depth".to_string(),
                source,
            });
        }
        return Ok(out);
    };
    let t_in = t / INCH_M;
    let thin = t < PAVDRN_SWITCH_M;
    out.push(Prediction {
        name: "agarwal_henry",
        speed_m_s: Some(agarwal_henry_mph(t_in) * MPH_M_S),
        validity: if thin {
            ok()
        } else {
            "warning: measured for films below 2.4 mm".to_string()
        },
        source: "Agarwal & Henry 1977; thesis eq. 6.45",
    });
    out.push(Prediction {
        name: "huebner",
        speed_m_s: Some(huebner_mph(t_in) * MPH_M_S),
        validity: if thin {
            ok()
        } else {
            "warning: PAVDRN applies it below 2.4 mm only".to_string()
        },
        source: "Huebner et al. 1986; thesis eq. 6.46",
    });
    let source = "Gallaway et al. 1979 (FHWA-RD-79-31); thesis eq. 6.53";
    out.push(match (inp.mtd_m, inp.tread_depth_m) {
        (Some(mtd), Some(trd)) => Prediction {
            name: "gallaway_1979",
            speed_m_s: Some(
                gallaway_1979_mph(
                    inp.spin_down_pct,
                    p_psi,
                    trd / (INCH_M / 32.0),
                    t_in,
                    mtd / INCH_M,
                ) * MPH_M_S,
            ),
            validity: if thin {
                "warning: PAVDRN uses it from 2.4 mm of water".to_string()
            } else {
                ok()
            },
            source,
        },
        _ => Prediction {
            name: "gallaway_1979",
            speed_m_s: None,
            validity: "not evaluated: needs --mtd and --tread-depth".to_string(),
            source,
        },
    });
    let source = "Anderson et al. 1998 (NCHRP 415); thesis eq. 6.55-6.56";
    out.push(match inp.mtd_m {
        Some(mtd) if !thin || mtd > 0.0 => Prediction {
            name: "pavdrn",
            speed_m_s: Some(pavdrn_kmh(t * 1e3, mtd * 1e3) * KMH_M_S),
            validity: if (inp.pressure_pa - 165e3).abs() > 20e3 {
                "warning: PAVDRN's constants hold 165 kPa and 10 % spin-down".to_string()
            } else {
                ok()
            },
            source,
        },
        _ if thin => Prediction {
            name: "pavdrn",
            speed_m_s: Some(pavdrn_kmh(t * 1e3, 1.0) * KMH_M_S),
            validity: ok(),
            source,
        },
        _ => Prediction {
            name: "pavdrn",
            speed_m_s: None,
            validity: "not evaluated: needs --mtd from 2.4 mm of water".to_string(),
            source,
        },
    });
    let source = "Wambold et al. 1984; thesis eq. 6.54";
    out.push(match (inp.wambold_k, inp.mtd_m, inp.tread_depth_m) {
        (Some(k), Some(mtd), Some(td)) => Prediction {
            name: "wambold",
            speed_m_s: Some(wambold_kmh(k, td * 1e3, mtd * 1e3, t * 1e3) * KMH_M_S),
            validity: if (inp.pressure_pa - 165e3).abs() > 20e3 {
                "warning: fitted at 165 kPa and 10 % spin-down".to_string()
            } else {
                ok()
            },
            source,
        },
        (None, _, _) => Prediction {
            name: "wambold",
            speed_m_s: None,
            validity: "not evaluated: the thesis lists 4 of its 5 coefficients; give --wambold-k k1,k2,k3,k4,k5".to_string(),
            source,
        },
        _ => Prediction {
            name: "wambold",
            speed_m_s: None,
            validity: "not evaluated: needs --mtd and --tread-depth".to_string(),
            source,
        },
    });
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, rel: f64) {
        assert!((a - b).abs() <= rel * b.abs(), "{a} vs {b}");
    }

    /// Horne's NASA forms in their own units, knots and psi: 9 sqrt(p) for the rolling tire
    /// (the form the thesis prints with its Table 6.1) and 7.7 sqrt(p) for the locked wheel
    /// (the NASA spin-down companion). The metric 6.36 and 5.43 sqrt(p) km/h (p in kPa) are
    /// their conversions, rounded: within 0.3 % over 100-1000 kPa.
    #[test]
    fn test_nasa_rolling_and_locked_match_horne_9_and_7_7_sqrt_psi_knots() {
        let knot_m_s = 1852.0 / 3600.0;
        for p_kpa in [100.0, 165.0, 200.0, 250.0, 500.0, 1000.0] {
            let p_psi = p_kpa * 1e3 / PSI_PA;
            let rolling_kmh = 9.0 * p_psi.sqrt() * knot_m_s * 3.6;
            let locked_kmh = 7.7 * p_psi.sqrt() * knot_m_s * 3.6;
            close(nasa_rolling_kmh(p_kpa), rolling_kmh, 3e-3);
            close(nasa_locked_kmh(p_kpa), locked_kmh, 3e-3);
        }
    }

    #[test]
    fn test_lift_balance_reproduces_nasa_constant_at_cl_0641() {
        // C_L = 25.92 / 6.36^2 = 0.64079; with it 6.49 must give 6.36 sqrt(p) exactly.
        let cl = lift_coefficient_of_constant(6.36);
        close(cl, 0.640_79, 1e-4);
        let v = lift_balance_m_s(200e3, RHO_WATER, cl) * 3.6;
        close(v, nasa_rolling_kmh(200.0), 1e-12);
        close(lift_coefficient_of_constant(5.43), 0.879_08, 1e-4);
        // hand: sqrt(2 * 200e3 / (1000 * 0.7)) = 23.905 m/s
        close(lift_balance_m_s(200e3, 1000.0, 0.7), 23.904_6, 1e-5);
    }

    #[test]
    fn test_horne_far_hand_value() {
        // 51.8 - 17.15 * 0.7 + 0.72 * 30 = 61.395 mph
        close(horne_far_mph(0.7, 30.0), 61.395, 1e-12);
    }

    #[test]
    fn test_horne_spindown_hand_value() {
        // 23.3 * 100^0.21 * sqrt(2) = 23.3 * 2.630268 * 1.414214 = 86.6704 mph
        close(horne_spindown_mph(100.0, 0.7), 86.670_4, 1e-5);
    }

    #[test]
    fn test_agarwal_henry_hand_value() {
        // 37.5 + 5.28 / sqrt(0.04) = 37.5 + 26.4 = 63.9 mph
        close(agarwal_henry_mph(0.04), 63.9, 1e-12);
    }

    #[test]
    fn test_huebner_hand_value_and_pavdrn_metric_form() {
        // 26.04 * 0.1^-0.259 = 26.04 * 1.815516 = 47.2760 mph
        close(huebner_mph(0.1), 47.276_0, 1e-5);
        // PAVDRN's 96.3 t_mm^-0.259 km/h is Huebner in metric to 0.6 %
        let t_mm = 1.0;
        let huebner_kmh = huebner_mph(t_mm / 25.4) * MPH_M_S * 3.6;
        close(huebner_kmh, 96.86, 1e-3);
        close(pavdrn_kmh(t_mm, 1.0), 96.3, 1e-12);
        assert!((huebner_kmh / pavdrn_kmh(t_mm, 1.0) - 1.0).abs() < 0.007);
    }

    #[test]
    fn test_gallaway_1979_hand_value() {
        // SD 10 %, p 30 psi, TRD 10/32 in, t 0.1 in, TXD 0.04 in:
        // a1 = 10.409 / 0.1^0.06 + 3.507 = 10.409 * 1.148154 + 3.507 = 15.4581
        // a2 = (28.952 * 1.148154 - 7.817) * 0.04^0.14 = 25.4246 * 0.637219 = 16.2009
        // v = 10^0.04 * 30^0.3 * 11^0.06 * 16.2009
        //   = 1.096478 * 2.773198 * 1.154447 * 16.2009 = 56.906 mph
        close(gallaway_1979_mph(10.0, 30.0, 10.0, 0.1, 0.04), 56.906, 2e-4);
    }

    /// PAVDRN's thick-film form (6.56) is Gallaway's A (6.53) with the film in mm and the
    /// texture converted to inches: pavdrn / 4.94 equals Gallaway's speed divided by its
    /// SD^0.04 p^0.3 (TRD + 1)^0.06, within the rounding of 12.64, 35.15 and 0.0393 (0.1 %),
    /// over films of 2.4-20 mm and textures of 0.3-3 mm (both branches of the max).
    #[test]
    fn test_pavdrn_thick_film_is_gallaway_a_with_the_film_in_mm() {
        let (sd, p_psi, trd) = (10.0, 24.0, 8.0);
        let factor = f64::powf(sd, 0.04) * f64::powf(p_psi, 0.3) * f64::powf(trd + 1.0, 0.06);
        for t_mm in [2.4, 3.0, 5.0, 10.0, 20.0] {
            for mtd_mm in [0.3, 1.0, 3.0] {
                let a_gallaway =
                    gallaway_1979_mph(sd, p_psi, trd, t_mm / 25.4, mtd_mm / 25.4) / factor;
                close(pavdrn_kmh(t_mm, mtd_mm) / 4.94, a_gallaway, 1e-3);
            }
        }
    }

    #[test]
    fn test_pavdrn_thick_film_hand_value() {
        // t = 5 mm, MTD = 1 mm: a1 = 12.64 / 5^0.06 + 3.507 = 12.64 / 1.101467 + 3.507 = 14.9830
        // a2 = (35.15 / 1.101467 - 7.817) * 0.0393^0.14 = 24.0950 * 0.635707 = 15.3173
        // v = 4.94 * 15.3173 = 75.667 km/h
        close(pavdrn_kmh(5.0, 1.0), 75.667, 2e-4);
    }

    #[test]
    fn test_wambold_hand_value_with_given_coefficients() {
        // k = (10, 0.05, 0.01, 1.8798, 0.01), TD 8, MTD 1, WT 5 mm:
        // 10 * 1.31496^0.05 * 1 * (1.8798 / 5^0.01 + 1) * 3.5
        // = 10 * 1.013784 * (1.8798 / 1.016224 + 1) * 3.5 = 10 * 1.013784 * 2.849789 * 3.5
        close(
            wambold_kmh([10.0, 0.05, 0.01, 1.8798, 0.01], 8.0, 1.0, 5.0),
            101.117,
            2e-4,
        );
    }

    /// The SI water depth against the metric form of the literature, d = 0.01485 T^0.11
    /// L^0.43 I^0.59 S^-0.42 - T (d, T in mm, L in m, I in mm/h), which the imperial 3.38e-3
    /// with T^0.11 converts to (0.2 %, the rounding of 0.01485).
    #[test]
    fn test_gallaway_water_depth_matches_the_metric_form_with_0_01485() {
        for (t_mm, l_m, i_mm_h, s) in [(1.0, 7.3, 50.0, 0.02), (0.5, 3.5, 25.0, 0.025)] {
            let metric_mm = 0.01485
                * f64::powf(t_mm, 0.11)
                * f64::powf(l_m, 0.43)
                * f64::powf(i_mm_h, 0.59)
                * f64::powf(s, -0.42)
                - t_mm;
            let si_m = gallaway_water_depth_m(t_mm * 1e-3, l_m, i_mm_h * 1e-3 / 3600.0, s);
            // relative to the film above the surface (the texture term is exact in both)
            close(si_m * 1e3 + t_mm, metric_mm + t_mm, 2e-3);
        }
        // hand: T = 0.04 in, L = 24 ft, I = 2 in/h, S = 0.02:
        // 3.38e-3 * 0.04^0.11 * 24^0.43 * 2^0.59 * 0.02^-0.42 - 0.04
        // = 3.38e-3 * 0.701821 * 3.921849 * 1.505247 * 5.170915 - 0.04 = 0.032412 in
        close(
            gallaway_water_depth_in(0.04, 24.0, 2.0, 0.02),
            0.032_412,
            1e-3,
        );
    }

    #[test]
    fn test_evaluate_refuses_negative_pressure_and_names_the_option() {
        let e = evaluate(&Inputs::new(-1.0)).unwrap_err().to_string();
        assert!(e.contains("--pressure"), "{e}");
    }

    #[test]
    fn test_evaluate_flags_thin_film_for_gallaway_and_lists_every_model() {
        let inp = Inputs {
            pressure_pa: 200e3,
            water_depth_m: Some(1e-3),
            mtd_m: Some(1e-3),
            tread_depth_m: Some(8e-3),
            footprint_aspect: Some(0.7),
            spin_down_pct: 10.0,
            wambold_k: None,
        };
        let r = evaluate(&inp).unwrap();
        assert_eq!(r.len(), 10);
        let g = r.iter().find(|p| p.name == "gallaway_1979").unwrap();
        assert!(g.validity.starts_with("warning"), "{}", g.validity);
        let w = r.iter().find(|p| p.name == "wambold").unwrap();
        assert!(w.speed_m_s.is_none());
        assert!(
            r.iter()
                .find(|p| p.name == "nasa_rolling")
                .unwrap()
                .speed_m_s
                .unwrap()
                > 24.0
        );
    }
}
