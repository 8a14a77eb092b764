//! Reading rheometer isotherms from CSV.
//!
//! Two layouts are read:
//! - one header row naming the columns with their units in the name: `temperature_c`,
//!   `frequency_hz` (or `omega_rad_s`), and either `storage_pa` + `loss_pa` or
//!   `complex_modulus_pa` + `phase_deg` (an optional `set` column labels the isotherms);
//! - the common instrument export with two header rows: names such as `f,G_stor,G_loss,T,Set`
//!   (or `E_stor,E_loss` for a tensile DMA) and a units row such as `Hz,MPa,MPa,C,-`.
//!
//! The text may be a spreadsheet or instrument export ([`crate::delimited`]: byte-order mark,
//! CRLF, `;` with decimal commas, quoted cells, trailing empty cells, blank lines); lines
//! starting with `#` are comments. Units rows may give moduli in Pa, kPa, MPa or GPa. Every value
//! is converted to SI (rad/s, Pa, degC, rad). A tensile modulus becomes a shear modulus by
//! G = E / (2 (1 + nu)) with the Poisson's ratio of the material (`--poisson`, default 0.45 from
//! thesis Table 3.1; E = 3G is the incompressible limit nu = 0.5, which the cards cannot take
//! since the bulk modulus would be infinite). Log errors are the same in E and G: the factor
//! cancels. The points are then grouped into isotherms ([`crate::grouping`]).

use crate::delimited::{content_lines, Dialect};
use crate::error::Error;
pub use crate::grouping::Grouping;
use crate::grouping::{group, Point};
use crate::isotherm::Isotherm;
use std::collections::HashMap;
use std::f64::consts::PI;

/// Which modulus the rheometer measured.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ModulusKind {
    /// shear modulus G (a dynamic shear rheometer, DSR)
    Shear,
    /// tensile (Young's) modulus E (a dynamic mechanical analyser, DMA)
    Tensile,
}

/// Options of reading.
#[derive(Debug, Clone, Copy)]
pub struct ReadOptions {
    /// `None`: take it from the column names (`E_...` is tensile), else shear.
    pub modulus: Option<ModulusKind>,
    /// Poisson's ratio for E -> G.
    pub poisson: f64,
    /// Points whose temperatures differ by at most this much (degC) are one isotherm when there
    /// is no `set` column.
    pub temperature_tolerance_c: f64,
}

/// The isotherms of one file.
#[derive(Debug, Clone)]
pub struct Reading {
    pub isotherms: Vec<Isotherm>,
    pub modulus: ModulusKind,
    pub grouping: Grouping,
    /// What the grouping joined that the file did not mark as one isotherm (sweeps at
    /// temperatures apart joined by the tolerance, sets at one temperature), for the report.
    pub merges: Vec<String>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
enum Role {
    Temperature,
    Frequency,
    Omega,
    Storage,
    Loss,
    Complex,
    Phase,
    Set,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Unit {
    None,
    Hz,
    RadPerS,
    Pa(f64),
    Celsius,
    Kelvin,
    Degree,
    Radian,
}

const EXPECTED: &str = "temperature_c (or T), frequency_hz (or f) or omega_rad_s, \
storage_pa + loss_pa (or G_stor/G_loss, E_stor/E_loss) or complex_modulus_pa + phase_deg, \
and an optional set";

/// The role of a column and its unit as far as the name says, and whether the name marks a
/// tensile modulus (`E_...`).
fn classify(name: &str) -> Option<(Role, Unit, bool)> {
    let n = name.trim().to_ascii_lowercase();
    let (base, unit) = split_unit(&n);
    let tensile = base.starts_with('e');
    let role = match base {
        "temperature" | "temp" | "t" => Role::Temperature,
        "frequency" | "freq" | "f" => Role::Frequency,
        "omega" | "angular_frequency" | "w" => Role::Omega,
        "storage" | "storage_modulus" | "g_stor" | "e_stor" | "g'" | "e'" | "gp" | "ep" => {
            Role::Storage
        }
        "loss" | "loss_modulus" | "g_loss" | "e_loss" | "g''" | "e''" | "gpp" | "epp" => Role::Loss,
        "complex_modulus" | "complex" | "g*" | "e*" | "|g*|" | "|e*|" | "g_star" | "e_star" => {
            Role::Complex
        }
        "phase" | "phase_angle" | "delta" => Role::Phase,
        "set" => Role::Set,
        _ => return None,
    };
    let tensile = tensile && matches!(role, Role::Storage | Role::Loss | Role::Complex);
    Some((role, unit, tensile))
}

/// Split a unit suffix off a column name: `storage_mpa` -> (`storage`, MPa).
fn split_unit(n: &str) -> (&str, Unit) {
    const SUFFIXES: &[(&str, Unit)] = &[
        ("_rad_s", Unit::RadPerS),
        ("_gpa", Unit::Pa(1e9)),
        ("_mpa", Unit::Pa(1e6)),
        ("_kpa", Unit::Pa(1e3)),
        ("_pa", Unit::Pa(1.0)),
        ("_hz", Unit::Hz),
        ("_deg", Unit::Degree),
        ("_rad", Unit::Radian),
        ("_c", Unit::Celsius),
        ("_k", Unit::Kelvin),
    ];
    for (s, u) in SUFFIXES {
        if let Some(b) = n.strip_suffix(s) {
            if !b.is_empty() {
                return (b, *u);
            }
        }
    }
    (n, Unit::None)
}

/// A unit as written in a units row (`Hz`, `MPa`, `C`, `deg`, `-`).
fn parse_unit(token: &str) -> Option<Unit> {
    let t = token
        .trim()
        .trim_matches(|c| c == '[' || c == ']' || c == '(' || c == ')');
    Some(match t.to_ascii_lowercase().as_str() {
        "" | "-" | "1" => Unit::None,
        "hz" | "1/s" => Unit::Hz,
        "rad/s" | "rad_s" => Unit::RadPerS,
        "pa" => Unit::Pa(1.0),
        "kpa" => Unit::Pa(1e3),
        "mpa" => Unit::Pa(1e6),
        "gpa" => Unit::Pa(1e9),
        "c" | "°c" | "degc" | "deg c" | "celsius" => Unit::Celsius,
        "k" | "kelvin" => Unit::Kelvin,
        "deg" | "°" | "degree" | "degrees" => Unit::Degree,
        "rad" => Unit::Radian,
        _ => return None,
    })
}

/// The default unit of a role when neither name nor units row gives one, and whether `unit`
/// fits the role.
fn unit_fits(role: Role, unit: Unit) -> bool {
    matches!(
        (role, unit),
        (_, Unit::None)
            | (Role::Temperature, Unit::Celsius | Unit::Kelvin)
            | (Role::Frequency, Unit::Hz)
            | (Role::Omega, Unit::RadPerS)
            | (Role::Storage | Role::Loss | Role::Complex, Unit::Pa(_))
            | (Role::Phase, Unit::Degree | Unit::Radian)
    )
}

fn default_unit(role: Role) -> Unit {
    match role {
        Role::Temperature => Unit::Celsius,
        Role::Frequency => Unit::Hz,
        Role::Omega => Unit::RadPerS,
        Role::Storage | Role::Loss | Role::Complex => Unit::Pa(1.0),
        Role::Phase => Unit::Degree,
        Role::Set => Unit::None,
    }
}

struct Column {
    name: String,
    role: Role,
    unit: Unit,
}

/// Read the isotherms of `text`; `file` names it in errors.
pub fn read_isotherms(file: &str, text: &str, opts: &ReadOptions) -> Result<Reading, Error> {
    let mut lines = content_lines(text).peekable();
    let (head_line, head) = lines
        .next()
        .ok_or_else(|| Error::data(file, "no header row (the file is empty)"))?;
    let dialect = Dialect::of_header(head);
    let mut columns = Vec::new();
    let mut tensile_names = Vec::new();
    let mut seen: HashMap<Role, String> = HashMap::new();
    for name in dialect.cells(head) {
        let name = name.as_str();
        let (role, unit, tensile) = classify(name).ok_or_else(|| {
            Error::cell(
                file,
                head_line,
                name,
                format!("unknown column; expected {EXPECTED}"),
            )
        })?;
        if let Some(first) = seen.insert(role, name.to_string()) {
            return Err(Error::cell(
                file,
                head_line,
                name,
                format!("a second column of the same quantity as `{first}`"),
            ));
        }
        if tensile {
            tensile_names.push(name.to_string());
        }
        columns.push(Column {
            name: name.to_string(),
            role,
            unit,
        });
    }
    // A second header row of units (every cell non-numeric).
    if let Some(&(units_line, row)) = lines.peek() {
        let units = dialect.cells(row);
        if units.len() <= columns.len() && units.iter().all(|u| dialect.number(u).is_none()) {
            lines.next();
            for (col, token) in columns.iter_mut().zip(&units) {
                let unit = parse_unit(token).ok_or_else(|| {
                    Error::cell(
                        file,
                        units_line,
                        &col.name,
                        format!("unknown unit \"{token}\""),
                    )
                })?;
                if !unit_fits(col.role, unit) {
                    return Err(Error::cell(
                        file,
                        units_line,
                        &col.name,
                        format!("unit \"{token}\" does not fit this quantity"),
                    ));
                }
                if unit != Unit::None {
                    if col.unit != Unit::None && col.unit != unit {
                        return Err(Error::cell(
                            file,
                            units_line,
                            &col.name,
                            format!("unit \"{token}\" contradicts the unit in the column name"),
                        ));
                    }
                    col.unit = unit;
                }
            }
        }
    }
    for col in &mut columns {
        if col.unit == Unit::None {
            col.unit = default_unit(col.role);
        }
    }
    let has = |r: Role| columns.iter().any(|c| c.role == r);
    let missing = |what: &str| {
        Error::cell(
            file,
            head_line,
            what,
            format!("missing; the header must name {EXPECTED}"),
        )
    };
    if !has(Role::Temperature) {
        return Err(missing("temperature_c"));
    }
    if has(Role::Frequency) == has(Role::Omega) {
        return Err(missing("frequency_hz or omega_rad_s (exactly one)"));
    }
    let polar = has(Role::Complex) || has(Role::Phase);
    let cartesian = has(Role::Storage) || has(Role::Loss);
    if polar == cartesian
        || (cartesian && !(has(Role::Storage) && has(Role::Loss)))
        || (polar && !(has(Role::Complex) && has(Role::Phase)))
    {
        return Err(missing(
            "storage_pa + loss_pa or complex_modulus_pa + phase_deg (one pair)",
        ));
    }
    let modulus = match (opts.modulus, tensile_names.first()) {
        (Some(ModulusKind::Shear), Some(name)) => {
            return Err(Error::cell(
                file,
                head_line,
                name,
                "holds a tensile modulus (E) but --modulus shear was given",
            ))
        }
        (Some(m), _) => m,
        (None, Some(_)) => ModulusKind::Tensile,
        (None, None) => ModulusKind::Shear,
    };
    let to_shear = match modulus {
        ModulusKind::Shear => 1.0,
        ModulusKind::Tensile => 1.0 / (2.0 * (1.0 + opts.poisson)),
    };

    let mut points = Vec::new();
    for (line, row) in lines {
        let values = dialect.cells(row);
        if values.len() != columns.len() {
            return Err(Error::cell(
                file,
                line,
                &columns[columns.len().min(values.len()).saturating_sub(1)].name,
                format!(
                    "the row has {} cells, the header {}",
                    values.len(),
                    columns.len()
                ),
            ));
        }
        let mut p = Point {
            line,
            temperature_c: 0.0,
            omega: 0.0,
            storage: 0.0,
            loss: 0.0,
            set: None,
        };
        let (mut complex, mut phase) = (0.0, 0.0);
        for (col, cell) in columns.iter().zip(&values) {
            if col.role == Role::Set {
                p.set = Some(cell.to_string());
                continue;
            }
            let v: f64 = dialect.number(cell).ok_or_else(|| {
                Error::cell(file, line, &col.name, format!("not a number: \"{cell}\""))
            })?;
            let bad = |problem: &str| {
                Error::cell(file, line, &col.name, format!("{problem}, found {cell}"))
            };
            match col.role {
                Role::Temperature => {
                    p.temperature_c = if col.unit == Unit::Kelvin {
                        v - 273.15
                    } else {
                        v
                    };
                    if p.temperature_c <= -273.15 {
                        return Err(bad("a temperature must lie above absolute zero"));
                    }
                }
                Role::Frequency | Role::Omega => {
                    if v <= 0.0 {
                        return Err(bad("a frequency must be > 0"));
                    }
                    p.omega = if col.role == Role::Frequency {
                        2.0 * PI * v
                    } else {
                        v
                    };
                }
                Role::Storage | Role::Loss | Role::Complex => {
                    if v <= 0.0 {
                        return Err(bad("a modulus must be > 0"));
                    }
                    let scale = match col.unit {
                        Unit::Pa(s) => s,
                        _ => 1.0,
                    } * to_shear;
                    match col.role {
                        Role::Storage => p.storage = v * scale,
                        Role::Loss => p.loss = v * scale,
                        _ => complex = v * scale,
                    }
                }
                Role::Phase => {
                    let deg = if col.unit == Unit::Radian {
                        v.to_degrees()
                    } else {
                        v
                    };
                    if !(deg > 0.0 && deg < 90.0) {
                        return Err(bad("the phase angle must lie in (0, 90) degrees"));
                    }
                    phase = deg.to_radians();
                }
                Role::Set => unreachable!("handled above"),
            }
        }
        if polar {
            p.storage = complex * phase.cos();
            p.loss = complex * phase.sin();
        }
        points.push(p);
    }
    if points.is_empty() {
        return Err(Error::data(file, "no data rows after the header"));
    }
    let grouping = if has(Role::Set) {
        Grouping::SetColumn
    } else {
        Grouping::Temperature
    };
    let grouped = group(file, points, grouping, opts.temperature_tolerance_c)?;
    Ok(Reading {
        isotherms: grouped.isotherms,
        modulus,
        grouping,
        merges: grouped.merges,
    })
}

/// Shift-factor rows closer than this (degC) are one temperature.
pub const SAME_TEMPERATURE_C: f64 = 0.01;

/// Read a shift-factor file: a header naming the temperature (`T` or `temperature_c`) and the
/// shift (`log_aT` or `log10_aT`), then rows; returns (degC, log10 aT) sorted by temperature.
pub fn read_shift_factors(file: &str, text: &str) -> Result<Vec<(f64, f64)>, Error> {
    let mut lines = content_lines(text);
    let (head_line, head) = lines
        .next()
        .ok_or_else(|| Error::data(file, "no header row (the file is empty)"))?;
    let dialect = Dialect::of_header(head);
    let names = dialect.cells(head);
    let mut t_col = None;
    let mut a_col = None;
    let mut kelvin = false;
    for (i, name) in names.iter().enumerate() {
        match name.to_ascii_lowercase().as_str() {
            "t" | "temperature" | "temperature_c" | "temp" => t_col = Some(i),
            "temperature_k" => {
                t_col = Some(i);
                kelvin = true;
            }
            "log_at" | "log10_at" | "log_a_t" | "log10_a_t" | "logat" => a_col = Some(i),
            _ => {
                return Err(Error::cell(
                    file,
                    head_line,
                    name,
                    "unknown column; expected T (or temperature_c) and log_aT (or log10_aT)",
                ))
            }
        }
    }
    let (Some(tc), Some(ac)) = (t_col, a_col) else {
        return Err(Error::cell(
            file,
            head_line,
            "T, log_aT",
            "missing; the header must name T and log_aT",
        ));
    };
    let mut out = Vec::new();
    for (line, row) in lines {
        let values = dialect.cells(row);
        let get = |c: usize| -> Result<f64, Error> {
            let cell = values.get(c).map_or("", String::as_str);
            dialect.number(cell).ok_or_else(|| {
                Error::cell(file, line, &names[c], format!("not a number: \"{cell}\""))
            })
        };
        let t = get(tc)?;
        out.push((if kelvin { t - 273.15 } else { t }, get(ac)?, line));
    }
    if out.is_empty() {
        return Err(Error::data(file, "no shift factors after the header"));
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    for w in out.windows(2) {
        let ((ta, va, la), (tb, vb, lb)) = (w[0], w[1]);
        if tb - ta < SAME_TEMPERATURE_C {
            let (first, second) = (la.min(lb), la.max(lb));
            return Err(Error::data(
                file,
                format!(
                    "lines {first} and {second}: two shift factors for one temperature \
                     ({ta} C: {va} and {tb} C: {vb}); give each temperature once"
                ),
            ));
        }
    }
    Ok(out.into_iter().map(|(t, v, _)| (t, v)).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn opts() -> ReadOptions {
        ReadOptions {
            modulus: None,
            poisson: 0.5,
            temperature_tolerance_c: 1.0,
        }
    }

    #[test]
    fn two_header_rows_with_units_are_converted_to_si() {
        let text = "# exported\nf,E_stor,E_loss,T,Set\nHz,MPa,MPa,C,-\n1,3,1.5,20.1,A\n10,6,3,19.9,A\n1,2,1,40,B\n";
        let r = read_isotherms("d.csv", text, &opts()).unwrap();
        assert_eq!(r.modulus, ModulusKind::Tensile);
        assert_eq!(r.grouping, Grouping::SetColumn);
        assert_eq!(r.isotherms.len(), 2);
        let a = &r.isotherms[0];
        assert!((a.temperature_c - 20.0).abs() < 1e-12);
        assert!((a.omega[1] - 20.0 * PI).abs() < 1e-12);
        // G = E / (2 (1 + 0.5)) = E / 3
        assert!((a.storage[0] - 1e6).abs() < 1e-6 && (a.loss[0] - 0.5e6).abs() < 1e-6);
    }

    #[test]
    fn polar_columns_and_grouping_by_temperature() {
        let text = "temperature_c,omega_rad_s,complex_modulus_pa,phase_deg\n\
                    30.2,1,2e6,30\n29.8,2,2e6,30\n50,1,1e6,20\n";
        let r = read_isotherms("d.csv", text, &opts()).unwrap();
        assert_eq!(r.grouping, Grouping::Temperature);
        assert_eq!(r.isotherms.len(), 2);
        let a = &r.isotherms[0];
        assert!((a.storage[0] - 2e6 * 30f64.to_radians().cos()).abs() < 1e-6);
        assert!((a.phase(0) - 30f64.to_radians()).abs() < 1e-12);
    }
}
