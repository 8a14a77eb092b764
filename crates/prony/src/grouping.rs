//! Measured points grouped into isotherms, and the checks that the grouping is sound:
//! - with a `set` column each label is one sweep, and sets whose mean temperatures lie within
//!   the tolerance (`--temp-tol`) of each other are one isotherm (repeat measurements);
//! - without one, the points sorted by temperature form one isotherm as long as consecutive
//!   temperatures lie within the tolerance.
//!
//! Points of one isotherm at the same frequency (within [`SAME_FREQUENCY`]) are repeat
//! measurements: they must agree within [`REPEAT_AGREEMENT_DECADES`] in storage and in loss
//! modulus, or the file is refused, naming both lines. Joins that the file did not ask for
//! (sweeps at different temperatures joined by the tolerance, sets at one temperature) are
//! reported.

use crate::error::Error;
use crate::isotherm::Isotherm;
use std::collections::HashMap;
use std::f64::consts::TAU;

/// How the points were grouped into isotherms.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Grouping {
    /// by the `set` column
    SetColumn,
    /// by temperature within a tolerance
    Temperature,
}

/// One measured point in SI (degC, rad/s, Pa), with the line it came from.
#[derive(Debug, Clone)]
pub(crate) struct Point {
    pub line: usize,
    pub temperature_c: f64,
    pub omega: f64,
    pub storage: f64,
    pub loss: f64,
    pub set: Option<String>,
}

/// Frequencies within this relative difference are one frequency.
pub const SAME_FREQUENCY: f64 = 0.005;
/// Repeat measurements of one point agree within this many decades (a factor 1.26) in G'
/// and G''; instruments repeat within a few per cent.
pub const REPEAT_AGREEMENT_DECADES: f64 = 0.1;

/// The isotherms and the joins to report.
pub(crate) struct Grouped {
    pub isotherms: Vec<Isotherm>,
    pub merges: Vec<String>,
}

/// Group `points` of `file` into isotherms sorted by temperature, each sorted by frequency.
pub(crate) fn group(
    file: &str,
    points: Vec<Point>,
    grouping: Grouping,
    tol_c: f64,
) -> Result<Grouped, Error> {
    let mut merges = Vec::new();
    let groups = match grouping {
        Grouping::SetColumn => by_set(points, tol_c, &mut merges),
        Grouping::Temperature => by_temperature(points, tol_c, &mut merges),
    };
    let mut isotherms = Vec::with_capacity(groups.len());
    for g in &groups {
        check_repeats(file, g, tol_c)?;
        let n = g.len() as f64;
        let mut iso = Isotherm {
            temperature_c: g.iter().map(|p| p.temperature_c).sum::<f64>() / n,
            omega: g.iter().map(|p| p.omega).collect(),
            storage: g.iter().map(|p| p.storage).collect(),
            loss: g.iter().map(|p| p.loss).collect(),
        };
        iso.sort();
        isotherms.push(iso);
    }
    isotherms.sort_by(|a, b| a.temperature_c.total_cmp(&b.temperature_c));
    Ok(Grouped { isotherms, merges })
}

fn mean_temperature(g: &[Point]) -> f64 {
    g.iter().map(|p| p.temperature_c).sum::<f64>() / g.len() as f64
}

/// Lines of a group, for messages: `12..21` or `12..21, 40..49`.
fn line_span(g: &[Point]) -> String {
    let mut lines: Vec<usize> = g.iter().map(|p| p.line).collect();
    lines.sort_unstable();
    let mut runs: Vec<(usize, usize)> = Vec::new();
    for l in lines {
        match runs.last_mut() {
            Some(r) if l <= r.1 + 3 => r.1 = l,
            _ => runs.push((l, l)),
        }
    }
    runs.iter()
        .map(|(a, b)| format!("{a}..{b}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Sweeps by label; labels at one temperature (within `tol_c`) joined.
fn by_set(points: Vec<Point>, tol_c: f64, merges: &mut Vec<String>) -> Vec<Vec<Point>> {
    let mut sets: Vec<(String, Vec<Point>)> = Vec::new();
    let mut index: HashMap<String, usize> = HashMap::new();
    for p in points {
        let key = p.set.clone().unwrap_or_default();
        let i = *index.entry(key.clone()).or_insert_with(|| {
            sets.push((key, Vec::new()));
            sets.len() - 1
        });
        sets[i].1.push(p);
    }
    let mut sets: Vec<(String, f64, Vec<Point>)> = sets
        .into_iter()
        .map(|(k, g)| (k, mean_temperature(&g), g))
        .collect();
    sets.sort_by(|a, b| a.1.total_cmp(&b.1));
    let mut groups: Vec<Vec<Point>> = Vec::new();
    let mut labels: Vec<Vec<(String, f64)>> = Vec::new();
    let mut last = f64::NEG_INFINITY;
    for (key, t, g) in sets {
        if t - last > tol_c || groups.is_empty() {
            groups.push(Vec::new());
            labels.push(Vec::new());
        }
        last = t;
        groups.last_mut().expect("a group").extend(g);
        labels.last_mut().expect("a group").push((key, t));
    }
    for (l, g) in labels.iter().zip(&groups) {
        if l.len() > 1 {
            let names: Vec<String> = l.iter().map(|(k, t)| format!("`{k}` ({t:.1} C)")).collect();
            merges.push(format!(
                "sets {} lie within --temp-tol {tol_c} C of each other: one isotherm (lines {})",
                names.join(", "),
                line_span(g)
            ));
        }
    }
    groups
}

/// Points by temperature: a new isotherm where the sorted temperatures jump by more than
/// `tol_c`. A group holding one frequency at several temperatures is several sweeps joined.
fn by_temperature(mut points: Vec<Point>, tol_c: f64, merges: &mut Vec<String>) -> Vec<Vec<Point>> {
    points.sort_by(|a, b| a.temperature_c.total_cmp(&b.temperature_c));
    let mut groups: Vec<Vec<Point>> = Vec::new();
    let mut last = f64::NEG_INFINITY;
    for p in points {
        if p.temperature_c - last > tol_c || groups.is_empty() {
            groups.push(Vec::new());
        }
        last = p.temperature_c;
        groups.last_mut().expect("a group exists").push(p);
    }
    for g in &groups {
        let joined = repeated_frequencies(g)
            .iter()
            .any(|&(a, b)| g[a].temperature_c != g[b].temperature_c);
        if joined {
            let lo = g
                .iter()
                .map(|p| p.temperature_c)
                .fold(f64::INFINITY, f64::min);
            let hi = g
                .iter()
                .map(|p| p.temperature_c)
                .fold(f64::NEG_INFINITY, f64::max);
            merges.push(format!(
                "the sweeps at {lo:.1} .. {hi:.1} C (lines {}) were joined into one isotherm by \
                 --temp-tol {tol_c} C (consecutive temperatures at most {tol_c} C apart are one \
                 isotherm when there is no Set column); give a smaller --temp-tol or a Set column \
                 to keep them apart",
                line_span(g)
            ));
        }
    }
    groups
}

/// Pairs (i, j) of points of `g` at one frequency (within [`SAME_FREQUENCY`]).
fn repeated_frequencies(g: &[Point]) -> Vec<(usize, usize)> {
    let mut idx: Vec<usize> = (0..g.len()).collect();
    idx.sort_by(|&a, &b| g[a].omega.total_cmp(&g[b].omega));
    let mut pairs = Vec::new();
    for (k, &a) in idx.iter().enumerate() {
        for &b in &idx[k + 1..] {
            if g[b].omega > g[a].omega * (1.0 + SAME_FREQUENCY) {
                break;
            }
            pairs.push((a.min(b), a.max(b)));
        }
    }
    pairs
}

/// Refuse repeat measurements of one isotherm that contradict each other.
fn check_repeats(file: &str, g: &[Point], tol_c: f64) -> Result<(), Error> {
    for (a, b) in repeated_frequencies(g) {
        let (p, q) = if g[a].line < g[b].line {
            (&g[a], &g[b])
        } else {
            (&g[b], &g[a])
        };
        let ds = (p.storage / q.storage).log10().abs();
        let dl = (p.loss / q.loss).log10().abs();
        if ds.max(dl) > REPEAT_AGREEMENT_DECADES {
            let what = if ds >= dl { "storage" } else { "loss" };
            let joined = if p.temperature_c == q.temperature_c && p.set != q.set {
                format!(
                    " (sets `{}` and `{}`, both at {:.1} C)",
                    p.set.as_deref().unwrap_or(""),
                    q.set.as_deref().unwrap_or(""),
                    p.temperature_c
                )
            } else if p.temperature_c != q.temperature_c {
                format!(
                    " ({:.1} C and {:.1} C are one isotherm because they lie within \
                     --temp-tol {tol_c} C)",
                    p.temperature_c, q.temperature_c
                )
            } else {
                String::new()
            };
            return Err(Error::data(
                file,
                format!(
                    "lines {} and {}: two measurements of one isotherm at {:.4} Hz{joined} whose \
                     {what} moduli differ by {:.2} decades (repeat measurements agree within \
                     {REPEAT_AGREEMENT_DECADES}); contradictory duplicates are not averaged: \
                     remove one, or label the sweeps as different sets",
                    p.line,
                    q.line,
                    p.omega / TAU,
                    ds.max(dl)
                ),
            ));
        }
    }
    Ok(())
}
