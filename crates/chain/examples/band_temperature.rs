//! The tire band temperature of a `roadgrip sweep` over pavement and ambient temperature
//! against the thesis' sigmoid (eq. 4.42), on one plot:
//!
//!     TT = (a T + b) e^(-k T) + (c T + d) (1 - e^(-k T)),   T = PT + AT  (C)
//!
//! with the thesis' a = -0.413, b = 10.057, c = 0.118, d = 26.249 and k = 0.05 1/C. The same
//! form is also fitted to the sweep's grid (k held at 0.05, so the fit is linear in a, b, c, d).
//!
//! ```sh
//! roadgrip sweep data/studies/band-temperature.ron --out runs/bt
//! cargo run --release -p roadgrip-chain --example band_temperature -- runs/bt
//! ```
//! reads `runs/bt/results.csv` (columns `ambient_c`, `pavement_c`, `avg_TREAD`) and writes
//! `runs/bt/band_temperature.csv`, `band_temperature.png` and `.svg`, and prints the RMS
//! difference and the fitted coefficients.

use roadgrip_chain::study::regression::ols;
use roadgrip_chain::summary_file::split;
use roadgrip_plot::{Chart, Series};
use std::path::{Path, PathBuf};

/// The thesis' coefficients (a, b, c, d) of eq. 4.42 and its rate k, 1/C.
const THESIS: [f64; 4] = [-0.413, 10.057, 0.118, 26.249];
const K_PER_C: f64 = 0.05;

/// The regressors of eq. 4.42 at combined temperature `t` (C): the model is their product
/// with (a, b, c, d).
fn regressors(t: f64) -> [f64; 4] {
    let e = (-K_PER_C * t).exp();
    [t * e, e, t * (1.0 - e), 1.0 - e]
}

/// Eq. 4.42 with coefficients `c` at combined temperature `t` (C), C.
fn sigmoid(c: &[f64; 4], t: f64) -> f64 {
    regressors(t).iter().zip(c).map(|(r, c)| r * c).sum()
}

/// Least-squares (a, b, c, d) of eq. 4.42 through the points (T, TT) and the R^2 of the fit
/// (the regressors hold a constant, e^(-kT) + (1 - e^(-kT)) = 1, so R^2 is about the mean).
fn fit(points: &[(f64, f64)]) -> Result<([f64; 4], f64), String> {
    let rows: Vec<Vec<f64>> = points.iter().map(|p| regressors(p.0).to_vec()).collect();
    let y: Vec<f64> = points.iter().map(|p| p.1).collect();
    let f = ols(&rows, &y, true)?;
    let c = &f.coefficients;
    Ok(([c[0], c[1], c[2], c[3]], f.r2))
}

/// The (PT + AT, tire band temperature) points of the completed cases of `results.csv`.
fn read_points(path: &Path) -> Result<Vec<(f64, f64)>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut lines = text.lines();
    let header = split(
        lines
            .next()
            .ok_or_else(|| format!("{}: empty", path.display()))?,
    );
    let column = |names: &[&str]| {
        header
            .iter()
            .position(|h| names.contains(&h.as_str()))
            .ok_or_else(|| {
                format!(
                    "{}: no column `{}` (a study over ambient_c and pavement_c collecting tire-heat.avg_TREAD)",
                    path.display(),
                    names[0]
                )
            })
    };
    let at = column(&["ambient_c", "operating.ambient_c"])?;
    let pt = column(&["pavement_c", "operating.pavement_c"])?;
    let tt = column(&["avg_TREAD"])?;
    let outcome = column(&["outcome"])?;
    let mut points = vec![];
    for (row, line) in lines.enumerate() {
        let cells = split(line);
        let num = |i: usize| {
            cells
                .get(i)
                .and_then(|v| v.parse::<f64>().ok())
                .filter(|v| v.is_finite())
        };
        let completed = cells.get(outcome).is_some_and(|o| o == "completed");
        match (completed, num(at), num(pt), num(tt)) {
            (true, Some(a), Some(p), Some(t)) => points.push((a + p, t)),
            _ => eprintln!(
                "band_temperature: {} row {}: the case did not complete with a tire band temperature, left out",
                path.display(),
                row + 2
            ),
        }
    }
    if points.len() < 5 {
        return Err(format!(
            "{}: {} completed cases, at least 5 are needed for the fit",
            path.display(),
            points.len()
        ));
    }
    Ok(points)
}

fn main() -> Result<(), String> {
    let dir = PathBuf::from(
        std::env::args()
            .nth(1)
            .ok_or("usage: band_temperature SWEEP_DIR (the --out of roadgrip sweep)")?,
    );
    let points = read_points(&dir.join("results.csv"))?;
    println!("cases: {}", points.len());
    let rms = (points
        .iter()
        .map(|p| (p.1 - sigmoid(&THESIS, p.0)).powi(2))
        .sum::<f64>()
        / points.len() as f64)
        .sqrt();
    let (fitted, r2) = fit(&points)?;
    let mut csv = String::from("combined_c,tire_band_c,thesis_eq_4_42_c,fitted_c\n");
    for p in &points {
        csv.push_str(&format!(
            "{},{},{},{}\n",
            p.0,
            p.1,
            sigmoid(&THESIS, p.0),
            sigmoid(&fitted, p.0)
        ));
    }
    std::fs::write(dir.join("band_temperature.csv"), csv).map_err(|e| e.to_string())?;
    let (lo, hi) = points
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| {
            (l.min(p.0), h.max(p.0))
        });
    let curve = |c: &[f64; 4]| -> Vec<(f64, f64)> {
        (0..=100)
            .map(|i| {
                let t = lo + (hi - lo) * i as f64 / 100.0;
                (t, sigmoid(c, t))
            })
            .collect()
    };
    Chart::new(
        "Tire band temperature against pavement + ambient temperature",
        "PT + AT (C)",
        "tire band temperature (C)",
    )
    .with(Series::points("roadgrip grid", points))
    .with(Series::line("thesis eq. 4.42", curve(&THESIS)))
    .with(Series::line(
        "eq. 4.42 form fitted to the grid",
        curve(&fitted),
    ))
    .write(&dir.join("band_temperature"))
    .map_err(|e| e.to_string())?;
    println!("RMS difference from eq. 4.42: {rms:.2} K");
    println!(
        "fitted: a = {:.4}, b = {:.3}, c = {:.4}, d = {:.3} (thesis -0.413, 10.057, 0.118, 26.249), R^2 = {r2:.4}",
        fitted[0], fitted[1], fitted[2], fitted[3]
    );
    println!(
        "written: {}/band_temperature.csv, .png, .svg",
        dir.display()
    );
    Ok(())
}
