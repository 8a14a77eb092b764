//! Quantities with units at the edge of the program: `200kPa`, `4kN`, `70km/h`, `5mm`, `20C`.
//! Everything inside roadgrip is SI; this module converts what people type. A bare number is
//! taken as SI, except a temperature, which must name its unit (`20C` or `293.15K`): a bare
//! `20` is too easily meant as Celsius; and a length, which must name its unit too (`0.25mm`,
//! `5mm`, `0.1461m`; a bare `0` is allowed): the lengths of tires and pavements are
//! millimetres, so a bare `0.25` meant as mm would be read as 250 mm.

use crate::StateError;

/// The physical dimension a command-line value must have.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dimension {
    /// metre
    Length,
    /// pascal
    Pressure,
    /// newton
    Force,
    /// metre per second
    Speed,
    /// second
    Time,
    /// degree Celsius (the one non-SI unit roadgrip stores, in fields named `_c`)
    TemperatureC,
    /// radian
    Angle,
    /// dimensionless; `%` divides by 100
    Ratio,
}

impl Dimension {
    fn units(self) -> &'static [(&'static str, f64)] {
        match self {
            Dimension::Length => &[
                ("m", 1.0),
                ("mm", 1e-3),
                ("cm", 1e-2),
                ("km", 1e3),
                ("um", 1e-6),
                ("in", 0.0254),
            ],
            Dimension::Pressure => &[
                ("Pa", 1.0),
                ("kPa", 1e3),
                ("MPa", 1e6),
                ("GPa", 1e9),
                ("bar", 1e5),
                ("psi", 6894.757293168),
            ],
            Dimension::Force => &[("N", 1.0), ("kN", 1e3), ("lbf", 4.4482216152605)],
            Dimension::Speed => &[
                ("m/s", 1.0),
                ("km/h", 1.0 / 3.6),
                ("kmh", 1.0 / 3.6),
                ("mph", 0.44704),
            ],
            Dimension::Time => &[("s", 1.0), ("ms", 1e-3), ("min", 60.0), ("h", 3600.0)],
            Dimension::TemperatureC => &[],
            Dimension::Angle => &[("rad", 1.0), ("deg", std::f64::consts::PI / 180.0)],
            Dimension::Ratio => &[("%", 0.01)],
        }
    }

    fn name(self) -> &'static str {
        match self {
            Dimension::Length => "a length (m, mm, cm, km, um, in)",
            Dimension::Pressure => "a pressure (Pa, kPa, MPa, GPa, bar, psi)",
            Dimension::Force => "a force (N, kN, lbf)",
            Dimension::Speed => "a speed (m/s, km/h, mph)",
            Dimension::Time => "a time (s, ms, min, h)",
            Dimension::TemperatureC => "a temperature with its unit (20C, 293.15K)",
            Dimension::Angle => "an angle (rad, deg)",
            Dimension::Ratio => "a ratio (0.2 or 20%)",
        }
    }
}

/// Split `"70km/h"` into `(70.0, "km/h")`.
fn split_number(text: &str) -> Result<(f64, &str), StateError> {
    let t = text.trim();
    let end = t
        .char_indices()
        .find(|&(i, c)| {
            !(c.is_ascii_digit()
                || c == '.'
                || c == '+'
                || c == '-'
                || ((c == 'e' || c == 'E')
                    && t[i + 1..]
                        .starts_with(|n: char| n.is_ascii_digit() || n == '-' || n == '+')))
        })
        .map(|(i, _)| i)
        .unwrap_or(t.len());
    let (num, unit) = t.split_at(end);
    let value: f64 = num.parse().map_err(|_| StateError::Quantity {
        text: text.to_string(),
        problem: "expected a number followed by an optional unit".into(),
    })?;
    Ok((value, unit.trim()))
}

/// Parse one quantity of dimension `dim` into SI (degrees Celsius for temperatures).
pub fn parse_quantity(text: &str, dim: Dimension) -> Result<f64, StateError> {
    let (value, unit) = split_number(text)?;
    convert(text, value, unit, dim)
}

fn convert(text: &str, value: f64, unit: &str, dim: Dimension) -> Result<f64, StateError> {
    let bad = |problem: String| StateError::Quantity {
        text: text.to_string(),
        problem,
    };
    if !value.is_finite() {
        return Err(bad("the value is not finite".into()));
    }
    if dim == Dimension::TemperatureC {
        return match unit {
            "C" | "degC" | "°C" => Ok(value),
            "K" => Ok(value - 273.15),
            "" => Err(bad(format!("expected {}", dim.name()))),
            u => Err(bad(format!(
                "unknown unit \"{u}\", expected {}",
                dim.name()
            ))),
        };
    }
    if unit.is_empty() {
        if dim == Dimension::Length && value != 0.0 {
            return Err(bad(format!(
                "a length needs its unit: {value}m or {value}mm (a bare number would be {value} m = {} mm)",
                value * 1e3
            )));
        }
        return Ok(value);
    }
    dim.units()
        .iter()
        .find(|(u, _)| *u == unit)
        .map(|(_, f)| value * f)
        .ok_or_else(|| bad(format!("unknown unit \"{unit}\", expected {}", dim.name())))
}

/// Parse a comma-separated list; a unit written after the last item applies to every item that
/// has none (`1200,2000,4000N`, `40,60,80km/h`).
pub fn parse_list(text: &str, dim: Dimension) -> Result<Vec<f64>, StateError> {
    let items: Vec<&str> = text
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect();
    if items.is_empty() {
        return Err(StateError::Quantity {
            text: text.to_string(),
            problem: "expected a comma-separated list of values".into(),
        });
    }
    let (_, last_unit) = split_number(items[items.len() - 1])?;
    items
        .iter()
        .map(|item| {
            let (value, unit) = split_number(item)?;
            let unit = if unit.is_empty() { last_unit } else { unit };
            convert(item, value, unit, dim)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn converts_the_common_units_to_si() {
        assert_eq!(
            parse_quantity("200kPa", Dimension::Pressure).unwrap(),
            200e3
        );
        assert_eq!(parse_quantity("4kN", Dimension::Force).unwrap(), 4000.0);
        assert!((parse_quantity("72km/h", Dimension::Speed).unwrap() - 20.0).abs() < 1e-12);
        assert!((parse_quantity("5mm", Dimension::Length).unwrap() - 0.005).abs() < 1e-15);
        assert_eq!(parse_quantity("2500s", Dimension::Time).unwrap(), 2500.0);
        assert_eq!(
            parse_quantity("20C", Dimension::TemperatureC).unwrap(),
            20.0
        );
        assert!((parse_quantity("293.15K", Dimension::TemperatureC).unwrap() - 20.0).abs() < 1e-12);
        assert_eq!(parse_quantity("20%", Dimension::Ratio).unwrap(), 0.2);
        assert_eq!(parse_quantity("1.5e3", Dimension::Force).unwrap(), 1500.0);
        assert_eq!(
            parse_quantity("0.1461m", Dimension::Length).unwrap(),
            0.1461
        );
    }

    #[test]
    fn a_unit_after_the_last_item_applies_to_all() {
        assert_eq!(
            parse_list("1200,2000,4000N", Dimension::Force).unwrap(),
            vec![1200.0, 2000.0, 4000.0]
        );
        assert_eq!(
            parse_list("1,2kN", Dimension::Force).unwrap(),
            vec![1000.0, 2000.0]
        );
        assert_eq!(
            parse_list("500N,2kN", Dimension::Force).unwrap(),
            vec![500.0, 2000.0]
        );
    }

    #[test]
    fn refuses_wrong_units_and_bare_temperatures() {
        let e = parse_quantity("200kN", Dimension::Pressure)
            .unwrap_err()
            .to_string();
        assert!(e.contains("kN") && e.contains("pressure"), "{e}");
        assert!(parse_quantity("20", Dimension::TemperatureC).is_err());
        assert!(parse_quantity("abc", Dimension::Length).is_err());
        assert!(parse_quantity("", Dimension::Length).is_err());
    }

    #[test]
    fn test_bare_length_is_refused_with_a_hint() {
        let e = parse_quantity("0.25", Dimension::Length)
            .unwrap_err()
            .to_string();
        assert!(e.contains("0.25mm") && e.contains("250 mm"), "{e}");
        let e = parse_list("100x80".replace('x', ",").as_str(), Dimension::Length)
            .unwrap_err()
            .to_string();
        assert!(e.contains("unit"), "{e}");
        assert_eq!(parse_quantity("0", Dimension::Length).unwrap(), 0.0);
        assert_eq!(
            parse_list("100,80mm", Dimension::Length).unwrap(),
            vec![0.1, 0.08]
        );
        assert_eq!(parse_quantity("200", Dimension::Pressure).unwrap(), 200.0);
    }
}
