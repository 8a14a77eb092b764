//! The cornering friction mu_y = -Fy / Fz against the slip angle of several `tire-roll steady`
//! runs on one chart (thesis 5.5: the trends with load, pressure and speed), and a table of
//! each run at the slip angle asked for:
//!
//! ```sh
//! cargo run --release -p roadgrip-chain --example cornering_trends -- OUT_STEM 5 \
//!     "1.5 kN=runs/a_1500" "4 kN=runs/a_4000" ...
//! ```
//! reads each `DIR/operating_points.csv` (columns `slip_angle_deg`, `fy_n`, `fz_n`) and writes
//! `OUT_STEM.png` and `.svg`; prints `label, mu_y at the slip angle (deg)` per run. Fy < 0 at a
//! positive slip angle (SAE J670), so mu_y > 0 is the friction the tire turns with.

use roadgrip_chain::summary_file::split;
use roadgrip_plot::{Chart, Series};
use std::path::{Path, PathBuf};

/// (slip angle deg, mu_y) of each point of `dir/operating_points.csv`, in file order, without
/// the repeated free-rolling row.
fn cornering(dir: &Path) -> Result<Vec<(f64, f64)>, String> {
    let path = dir.join("operating_points.csv");
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut lines = text.lines();
    let header = split(lines.next().unwrap_or_default());
    let column = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| format!("{}: no column `{name}`", path.display()))
    };
    let (alpha, fy, fz) = (column("slip_angle_deg")?, column("fy_n")?, column("fz_n")?);
    let mut points: Vec<(f64, f64)> = vec![];
    for (row, line) in lines.enumerate() {
        let cells = split(line);
        let num = |i: usize| -> Result<f64, String> {
            cells
                .get(i)
                .and_then(|v| v.parse::<f64>().ok())
                .ok_or_else(|| format!("{} row {}: not a number", path.display(), row + 2))
        };
        let p = (num(alpha)?, -num(fy)? / num(fz)?);
        if points.last() != Some(&p) {
            points.push(p);
        }
    }
    Ok(points)
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: cornering_trends OUT_STEM SLIP_ANGLE_DEG LABEL=DIR ...";
    let [stem, at, runs @ ..] = args.as_slice() else {
        return Err(usage.into());
    };
    let at: f64 = at
        .parse()
        .map_err(|_| format!("{usage}: `{at}` is not a slip angle in degrees"))?;
    let mut chart = Chart::new(
        "Cornering friction against slip angle",
        "slip angle (deg)",
        "mu_y = -Fy / Fz",
    );
    println!("run, mu_y at {at} deg");
    for run in runs {
        let (label, dir) = run
            .split_once('=')
            .ok_or_else(|| format!("{usage}: `{run}` is not LABEL=DIR"))?;
        let points = cornering(&PathBuf::from(dir))?;
        match points.iter().find(|p| (p.0 - at).abs() < 1e-6) {
            Some(p) => println!("{label}, {:.4}", p.1),
            None => println!("{label}, no point at {at} deg"),
        }
        chart = chart.with(Series::line(label, points));
    }
    chart.write(Path::new(stem)).map_err(|e| e.to_string())?;
    println!("written: {stem}.png, {stem}.svg");
    Ok(())
}
