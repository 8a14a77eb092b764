//! Readers of measured surfaces: height maps (CSV grid, ASCII XYZ) and 2D laser profiles.
//! Lengths in these files are in mm (the way scanners write them); they are converted to m.
//!
//! - CSV grid: one row of heights per line (y index), one value per column (x index),
//!   separated by commas, semicolons, tabs or blanks; spacing given by the caller (`--dx`).
//! - ASCII XYZ (`.xyz`): three columns x, y, z on a regular grid, in any order.
//! - Profile: two columns x, z, equally spaced; an optional header row.
//!
//! Lines starting with `#` are comments. Decimal commas (European exports: `0,25;1,5` or
//! `0,25 1,5`) are read as decimal marks. A non-numeric or non-finite value, a ragged row, an
//! irregular spacing or a height beyond [`MAX_HEIGHT_MM`] is refused with the file and line.

use roadgrip_state::table::is_comment;
use roadgrip_state::StateError;
use std::path::Path;

/// Largest height magnitude a pavement file may hold, mm: texture is millimetres deep, and a
/// scan's offset from its datum stays well under a metre.
pub const MAX_HEIGHT_MM: f64 = 1000.0;

/// Refuse a height beyond [`MAX_HEIGHT_MM`], naming the line.
fn check_height(path: &Path, line: usize, z_mm: f64) -> Result<(), StateError> {
    if z_mm.abs() > MAX_HEIGHT_MM {
        return Err(invalid(
            path,
            &format!("line {line}"),
            format!("holds the height {z_mm:e} mm; heights must lie within +-{MAX_HEIGHT_MM} mm (the file's lengths are mm)"),
        ));
    }
    Ok(())
}

/// A height field read from a file: nx x ny heights (m), row-major x fastest.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    pub nx: usize,
    pub ny: usize,
    pub dx_m: f64,
    pub dy_m: f64,
    pub heights_m: Vec<f64>,
}

fn read(path: &Path) -> Result<String, StateError> {
    std::fs::read_to_string(path).map_err(|source| StateError::Io {
        path: path.to_path_buf(),
        action: "read",
        source,
    })
}

/// How the numbers of a file are written.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Separators {
    /// Commas, semicolons, tabs or blanks separate; `.` is the decimal point.
    Point,
    /// A European export: semicolons (or blanks) separate and `,` is the decimal point.
    Comma,
}

/// Whether the data lines use decimal commas: any `;` (spreadsheets in locales with a decimal
/// comma separate by `;`), or blank-separated cells each written `digits,digits` (`0,25 1,5`).
fn separators(data: &[&str]) -> Separators {
    let decimal_comma_cell = |t: &str| {
        let t = t.strip_prefix(['-', '+']).unwrap_or(t);
        let mut parts = t.split(',');
        let digits = |p: Option<&str>| {
            p.is_some_and(|p| !p.is_empty() && p.bytes().all(|b| b.is_ascii_digit()))
        };
        digits(parts.next()) && digits(parts.next()) && parts.next().is_none()
    };
    let blank_separated_commas = |l: &&str| {
        let cells: Vec<&str> = l.split_whitespace().collect();
        cells.len() >= 2 && cells.iter().all(|c| decimal_comma_cell(c))
    };
    if data.iter().any(|l| l.contains(';')) || data.iter().any(blank_separated_commas) {
        Separators::Comma
    } else {
        Separators::Point
    }
}

/// The numbers of one line, parsed under `sep`.
fn parse_line(line: &str, sep: Separators) -> Result<Vec<f64>, std::num::ParseFloatError> {
    match sep {
        Separators::Point => line
            .split(|c: char| c == ',' || c == ';' || c.is_whitespace())
            .filter(|s| !s.is_empty())
            .map(str::parse::<f64>)
            .collect(),
        Separators::Comma => line
            .split(|c: char| c == ';' || c.is_whitespace())
            .filter(|s| !s.is_empty())
            .map(|s| s.replace(',', ".").parse::<f64>())
            .collect(),
    }
}

/// Numeric rows of a text file: (line number, values), with `.` or `,` as the decimal mark
/// ([`separators`]). With `allow_header` the first data line may be a header, but only one in
/// which no cell is a number (`x_mm,z_mm`): a first row holding numbers and a `NaN` is data,
/// and refused like any other non-finite value.
fn numeric_rows(
    path: &Path,
    text: &str,
    allow_header: bool,
) -> Result<Vec<(usize, Vec<f64>)>, StateError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let lines: Vec<(usize, &str)> = text
        .lines()
        .enumerate()
        .map(|(n, l)| (n + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !is_comment(l))
        .collect();
    let is_header = |l: &str| {
        l.split(|c: char| c == ',' || c == ';' || c.is_whitespace())
            .filter(|s| !s.is_empty())
            .all(|s| s.parse::<f64>().is_err())
    };
    let skip = usize::from(allow_header && lines.first().is_some_and(|(_, l)| is_header(l)));
    let data = &lines[skip..];
    let sep = separators(&data.iter().map(|(_, l)| *l).collect::<Vec<_>>());
    let mut rows = Vec::with_capacity(data.len());
    for &(n, line) in data {
        match parse_line(line, sep) {
            Ok(v) if v.iter().all(|x| x.is_finite()) => rows.push((n, v)),
            _ => {
                return Err(StateError::Parse {
                    path: path.to_path_buf(),
                    line: n,
                    column: 1,
                    message: format!(
                        "expected finite numbers separated by {}, found \"{line}\"",
                        match sep {
                            Separators::Point => "commas, semicolons or blanks",
                            Separators::Comma => "semicolons or blanks (decimal commas)",
                        }
                    ),
                })
            }
        }
    }
    Ok(rows)
}

fn invalid(path: &Path, field: &str, problem: String) -> StateError {
    StateError::invalid(path.display().to_string(), field, problem)
}

/// A CSV grid of heights in mm with spacing `dx_m` in x and y.
pub fn read_csv_grid(path: &Path, dx_m: f64) -> Result<Grid, StateError> {
    let text = read(path)?;
    let rows = numeric_rows(path, &text, true)?;
    let nx = rows.first().map_or(0, |r| r.1.len());
    if rows.len() < 2 || nx < 2 {
        return Err(invalid(
            path,
            "grid",
            "needs at least 2 rows of at least 2 heights".into(),
        ));
    }
    let mut heights_m = Vec::with_capacity(nx * rows.len());
    for (line, r) in &rows {
        if r.len() != nx {
            return Err(invalid(
                path,
                &format!("line {line}"),
                format!("has {} heights, expected {nx} like the first row", r.len()),
            ));
        }
        for &z in r {
            check_height(path, *line, z)?;
        }
        heights_m.extend(r.iter().map(|z| z * 1e-3));
    }
    Ok(Grid {
        nx,
        ny: rows.len(),
        dx_m,
        dy_m: dx_m,
        heights_m,
    })
}

/// Distinct sorted values (to 1e-6 of the range) and the uniform spacing between them.
fn axis(path: &Path, name: &str, mut v: Vec<f64>) -> Result<(Vec<f64>, f64), StateError> {
    v.sort_by(|a, b| a.total_cmp(b));
    let span = (v[v.len() - 1] - v[0]).abs().max(1e-12);
    v.dedup_by(|a, b| (*a - *b).abs() <= 1e-6 * span);
    if v.len() < 2 {
        return Err(invalid(
            path,
            name,
            "needs at least 2 distinct values".into(),
        ));
    }
    let d = (v[v.len() - 1] - v[0]) / (v.len() - 1) as f64;
    for w in v.windows(2) {
        if ((w[1] - w[0]) - d).abs() > 1e-3 * d {
            return Err(invalid(
                path,
                name,
                format!(
                    "is not on a regular grid: step {} mm between {} and {}, expected {d} mm",
                    w[1] - w[0],
                    w[0],
                    w[1]
                ),
            ));
        }
    }
    Ok((v, d))
}

/// An ASCII XYZ file (x, y, z in mm) on a regular grid.
pub fn read_xyz(path: &Path) -> Result<Grid, StateError> {
    let text = read(path)?;
    let rows = numeric_rows(path, &text, true)?;
    if let Some((line, r)) = rows.iter().find(|r| r.1.len() != 3) {
        return Err(invalid(
            path,
            &format!("line {line}"),
            format!("has {} values, expected x y z", r.len()),
        ));
    }
    if rows.len() < 4 {
        return Err(invalid(
            path,
            "points",
            "needs at least a 2 x 2 grid".into(),
        ));
    }
    let (xs, dx) = axis(path, "x", rows.iter().map(|r| r.1[0]).collect())?;
    let (ys, dy) = axis(path, "y", rows.iter().map(|r| r.1[1]).collect())?;
    let (nx, ny) = (xs.len(), ys.len());
    let mut heights_m = vec![f64::NAN; nx * ny];
    for (line, r) in &rows {
        let i = ((r[0] - xs[0]) / dx).round() as usize;
        let j = ((r[1] - ys[0]) / dy).round() as usize;
        if !heights_m[j * nx + i].is_nan() {
            return Err(invalid(
                path,
                &format!("line {line}"),
                format!("repeats the point x = {}, y = {}", r[0], r[1]),
            ));
        }
        check_height(path, *line, r[2])?;
        heights_m[j * nx + i] = r[2] * 1e-3;
    }
    if let Some(k) = heights_m.iter().position(|h| h.is_nan()) {
        return Err(invalid(
            path,
            "points",
            format!(
                "the grid misses the point x = {}, y = {} mm ({} of {nx} x {ny} given)",
                xs[k % nx],
                ys[k / nx],
                rows.len()
            ),
        ));
    }
    Ok(Grid {
        nx,
        ny,
        dx_m: dx * 1e-3,
        dy_m: dy * 1e-3,
        heights_m,
    })
}

/// A laser profile: columns x, z (mm), equally spaced in x; an optional header row.
pub fn read_profile(path: &Path) -> Result<Grid, StateError> {
    let text = read(path)?;
    let rows = numeric_rows(path, &text, true)?;
    if let Some((line, r)) = rows.iter().find(|r| r.1.len() != 2) {
        return Err(invalid(
            path,
            &format!("line {line}"),
            format!("has {} values, expected two columns x, z (mm)", r.len()),
        ));
    }
    if rows.len() < 3 {
        return Err(invalid(path, "profile", "needs at least 3 points".into()));
    }
    let n = rows.len();
    let dx = (rows[n - 1].1[0] - rows[0].1[0]) / (n - 1) as f64;
    if dx <= 0.0 {
        return Err(invalid(path, "x", "must increase along the profile".into()));
    }
    for w in rows.windows(2) {
        let step = w[1].1[0] - w[0].1[0];
        if (step - dx).abs() > 0.01 * dx {
            return Err(invalid(
                path,
                &format!("line {}", w[1].0),
                format!("x steps by {step} mm, expected equal spacing of {dx} mm"),
            ));
        }
    }
    for (line, r) in &rows {
        check_height(path, *line, r[1])?;
    }
    Ok(Grid {
        nx: n,
        ny: 1,
        dx_m: dx * 1e-3,
        dy_m: dx * 1e-3,
        heights_m: rows.iter().map(|r| r.1[1] * 1e-3).collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tmp(name: &str, text: &str) -> std::path::PathBuf {
        let dir =
            std::env::temp_dir().join(format!("roadgrip-pave-readers-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p
    }

    #[test]
    fn profile_with_header_in_mm() {
        let p = tmp("p.csv", "x_mm,z_mm\n0,0.5\n0.5,-0.25\n1.0,1\n");
        let g = read_profile(&p).unwrap();
        assert_eq!((g.nx, g.ny), (3, 1));
        assert!((g.dx_m - 0.5e-3).abs() < 1e-15);
        assert_eq!(g.heights_m, vec![0.5e-3, -0.25e-3, 1e-3]);
    }

    #[test]
    fn irregular_profile_is_refused_with_the_line() {
        let p = tmp("q.csv", "0 0\n0.5 0\n1.4 0\n1.5 0\n");
        let e = read_profile(&p).unwrap_err().to_string();
        assert!(e.contains("line 3") && e.contains("equal spacing"), "{e}");
    }

    #[test]
    fn csv_grid_and_ragged_row() {
        let p = tmp("g.csv", "1,2,3\n4,5,6\n");
        let g = read_csv_grid(&p, 1e-4).unwrap();
        assert_eq!((g.nx, g.ny), (3, 2));
        assert!((g.heights_m[4] - 5e-3).abs() < 1e-15);
        let p = tmp("h.csv", "1,2,3\n4,5\n");
        let e = read_csv_grid(&p, 1e-4).unwrap_err().to_string();
        assert!(e.contains("line 2") && e.contains("expected 3"), "{e}");
        let p = tmp("k.csv", "1,2,3\n4,x,6\n");
        let e = read_csv_grid(&p, 1e-4).unwrap_err().to_string();
        assert!(e.contains(":2:"), "{e}");
    }

    #[test]
    fn xyz_grid_in_any_order() {
        let p = tmp(
            "s.xyz",
            "# scan\n0.2 0 3\n0 0 1\n0.1 0 2\n0 0.2 4\n0.1 0.2 5\n0.2 0.2 6\n",
        );
        let g = read_xyz(&p).unwrap();
        assert_eq!((g.nx, g.ny), (3, 2));
        assert!((g.dx_m - 1e-4).abs() < 1e-12 && (g.dy_m - 2e-4).abs() < 1e-12);
        assert_eq!(
            g.heights_m
                .iter()
                .map(|h| (h * 1e3).round() as i32)
                .collect::<Vec<_>>(),
            vec![1, 2, 3, 4, 5, 6]
        );
        let p = tmp("t.xyz", "0 0 1\n0.1 0 2\n0.2 0 3\n0 0.2 4\n0.1 0.2 5\n");
        let e = read_xyz(&p).unwrap_err().to_string();
        assert!(e.contains("misses"), "{e}");
    }

    #[test]
    fn test_heightmap_with_decimal_commas_is_read_as_decimals() {
        let p = tmp("eu.csv", "0,5;1,25;2\n-0,5;3,0;4,75\n");
        let g = read_csv_grid(&p, 1e-4).unwrap();
        assert_eq!((g.nx, g.ny), (3, 2));
        assert!(
            (g.heights_m[1] - 1.25e-3).abs() < 1e-15 && (g.heights_m[5] - 4.75e-3).abs() < 1e-15
        );
        let p = tmp("eu_blank.csv", "0,5 1,25 2,0\n-0,5 3,0 4,75\n");
        let g = read_csv_grid(&p, 1e-4).unwrap();
        assert_eq!((g.nx, g.ny), (3, 2));
        assert!((g.heights_m[3] + 0.5e-3).abs() < 1e-15);
        let p = tmp("eu.xyz", "0;0;1,5\n0,1;0;2\n0;0,1;3\n0,1;0,1;4\n");
        let g = read_xyz(&p).unwrap();
        assert!((g.dx_m - 1e-4).abs() < 1e-12 && (g.heights_m[0] - 1.5e-3).abs() < 1e-15);
    }

    #[test]
    fn test_heightmap_first_row_with_nan_is_an_error_not_a_header() {
        let p = tmp("nan.csv", "1,NaN,3\n4,5,6\n7,8,9\n");
        let e = read_csv_grid(&p, 1e-4).unwrap_err().to_string();
        assert!(e.contains(":1:") && e.contains("NaN"), "{e}");
        let p = tmp("hdr.csv", "x,y,z\n1,2,3\n4,5,6\n");
        assert_eq!(
            read_csv_grid(&p, 1e-4).unwrap().ny,
            2,
            "a word header is skipped"
        );
    }

    #[test]
    fn test_heightmap_with_height_1e300_is_refused() {
        let p = tmp("huge.csv", "1,2,3\n4,1e300,6\n");
        let e = read_csv_grid(&p, 1e-4).unwrap_err().to_string();
        assert!(e.contains("line 2") && e.contains("1e300"), "{e}");
        let p = tmp("huge_p.csv", "0 0\n1 1e300\n2 0\n");
        assert!(read_profile(&p).is_err());
    }
}
