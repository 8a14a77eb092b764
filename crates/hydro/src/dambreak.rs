//! The collapse of a water column (width a, height 2a) in a tank 4a wide: the classic test of
//! free-surface codes, compared with the experiment of Martin & Moyce (1952) in the
//! dimensionless front position Z = x/a against T = t sqrt(2g/a) (their n^2 = 2 case).

use crate::fluid::{Fluid, Params};
use crate::grid::{Grid, Side};
use crate::runner;
use roadgrip_state::hydro::SolverRecord;
use roadgrip_state::table::uncommented_lines;

/// Martin & Moyce (1952) surge-front positions, n^2 = 2 (`data/hydro/martin_moyce_1952.csv`).
pub const MARTIN_MOYCE_CSV: &str = include_str!("../../../data/hydro/martin_moyce_1952.csv");

/// The experiment's (T, Z) points.
pub fn martin_moyce() -> Vec<(f64, f64)> {
    uncommented_lines(MARTIN_MOYCE_CSV)
        .filter(|l| !l.starts_with('T'))
        .filter_map(|l| {
            let mut it = l.split(',').map(|s| s.trim().parse::<f64>());
            match (it.next(), it.next()) {
                (Some(Ok(t)), Some(Ok(z))) => Some((t, z)),
                _ => None,
            }
        })
        .collect()
}

/// interFoam (OpenFOAM v1912) on the same case at N = 24 and 48 cells per a
/// (`scripts/openfoam_dambreak/run.sh`; the CSVs' comment heads give mesh, settings, times).
pub const INTERFOAM_N24_CSV: &str = include_str!("../../../data/hydro/interfoam_dambreak_N24.csv");
pub const INTERFOAM_N48_CSV: &str = include_str!("../../../data/hydro/interfoam_dambreak_N48.csv");

/// The experimental points compared: those with Z <= 3.5 (T <= 2.83), before any of the
/// computed fronts reaches the far wall at Z = 4.
pub const COMPARE_Z_MAX: f64 = 3.5;

/// An interFoam front (T, Z) from one of the CSVs above (columns
/// `t_s,T,x_front_iso_m,Z_iso,x_front_sum_m,Z_sum,column_height_m`); `z_column` is `Z_iso`
/// (the alpha.water = 1/2 crossing on the floor) or `Z_sum` (water length of the floor row,
/// roadgrip's definition).
pub fn interfoam_front(
    csv: &str,
    z_column: &str,
) -> std::result::Result<Vec<(f64, f64)>, crate::Error> {
    let bad = |what: String| crate::Error::input("interFoam front CSV", what);
    let mut lines = uncommented_lines(csv);
    let head: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
    let col = |name: &str| {
        head.iter()
            .position(|h| h.trim() == name)
            .ok_or_else(|| bad(format!("no column `{name}` in header {head:?}")))
    };
    let (it, iz) = (col("T")?, col(z_column)?);
    let mut out = Vec::new();
    for (k, l) in lines.enumerate() {
        let v: Vec<&str> = l.split(',').collect();
        let num = |i: usize| {
            v.get(i)
                .and_then(|s| s.trim().parse::<f64>().ok())
                .ok_or_else(|| bad(format!("data row {}: column {i} is not a number", k + 1)))
        };
        out.push((num(it)?, num(iz)?));
    }
    if out.len() < 2 || out.windows(2).any(|w| w[1].0 <= w[0].0) {
        return Err(bad("needs at least two rows with increasing T".into()));
    }
    Ok(out)
}

/// Z of a (T, Z) curve at T by linear interpolation; `None` outside it.
pub fn curve_at(curve: &[(f64, f64)], t: f64) -> Option<f64> {
    curve.windows(2).find_map(|w| {
        let ((ta, za), (tb, zb)) = (w[0], w[1]);
        (t >= ta && t <= tb).then(|| za + (t - ta) / (tb - ta).max(1e-300) * (zb - za))
    })
}

/// Deviation of a computed front from Martin & Moyce over their points with Z <= 3.5.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Deviation {
    /// Root-mean-square of Z_computed(T_i) - Z_experiment_i.
    pub rms: f64,
    /// Largest |Z_computed(T_i) - Z_experiment_i|.
    pub max_abs: f64,
    /// Mean of Z_computed(T_i) - Z_experiment_i (positive: the front runs ahead).
    pub mean: f64,
    pub points: usize,
}

/// Compare a (T, Z) curve with the experiment on the points with Z <= [`COMPARE_Z_MAX`]; the
/// curve must cover all of them.
pub fn deviation_from_experiment(curve: &[(f64, f64)]) -> Option<Deviation> {
    let d: Vec<f64> = martin_moyce()
        .into_iter()
        .filter(|p| p.1 <= COMPARE_Z_MAX)
        .map(|(t, z)| curve_at(curve, t).map(|zc| zc - z))
        .collect::<Option<_>>()?;
    let n = d.len() as f64;
    Some(Deviation {
        rms: (d.iter().map(|x| x * x).sum::<f64>() / n).sqrt(),
        max_abs: d.iter().fold(0.0f64, |a, x| a.max(x.abs())),
        mean: d.iter().sum::<f64>() / n,
        points: d.len(),
    })
}

/// The (T, Z) curve of a run.
pub fn curve(samples: &[Sample]) -> Vec<(f64, f64)> {
    samples.iter().map(|s| (s.t_dimless, s.z)).collect()
}

#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    /// Column width a, m.
    pub a: f64,
    pub cells_per_a: usize,
    /// End time, s.
    pub until_s: f64,
    /// Sound speed, m/s (default: ten times the shallow-water front speed 2 sqrt(2 g a)).
    pub sound_speed: Option<f64>,
    pub viscosity: f64,
    pub progress: bool,
}

/// One sample of the front.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    pub t_s: f64,
    pub x_front_m: f64,
    pub t_dimless: f64,
    pub z: f64,
    pub column_height_m: f64,
}

pub struct Result {
    pub samples: Vec<Sample>,
    pub record: SolverRecord,
    pub sound_speed: f64,
}

/// Gravity, m/s^2.
const G: f64 = 9.81;

/// T = t sqrt(2 g / a).
pub fn time_scale(a: f64) -> f64 {
    (2.0 * G / a).sqrt()
}

/// Default sound speed: 10 x 2 sqrt(g 2a) (Mach < 0.1 for the front).
pub fn default_sound_speed(a: f64) -> f64 {
    10.0 * 2.0 * (G * 2.0 * a).sqrt()
}

pub fn run(cfg: &Config) -> std::result::Result<Result, crate::Error> {
    if !(cfg.a > 0.0 && cfg.a.is_finite()) {
        return Err(crate::Error::input("--a", "must be a column width > 0 m"));
    }
    if cfg.cells_per_a < 2 {
        return Err(crate::Error::input("--cells-per-a", "must be at least 2"));
    }
    if !(cfg.until_s > 0.0 && cfg.until_s.is_finite()) {
        return Err(crate::Error::input("--until-t", "must be > 0"));
    }
    let n = cfg.cells_per_a;
    let dx = cfg.a / n as f64;
    let grid = Grid::new(2, [4 * n, (5 * n).div_ceil(2), 1], dx, [0.0; 3]);
    crate::memory::check("--cells-per-a", &grid, false)?;
    let c = cfg
        .sound_speed
        .unwrap_or_else(|| default_sound_speed(cfg.a));
    let wall = [Side::SlipWall, Side::SlipWall];
    let mut params = Params::water(c, [wall, wall, wall]);
    params.viscosity = cfg.viscosity;
    let mut fluid = Fluid::new(grid, params)?;
    let a = cfg.a;
    fluid.fill_hydrostatic(|x| if x[0] < a { 2.0 * a } else { -1.0 }, 8);
    let ts = time_scale(a);
    let mut samples = vec![sample(&fluid, a, ts)];
    let every = 0.02 / ts;
    let mut next = every;
    let record = runner::advance(&mut fluid, cfg.until_s, "dambreak", cfg.progress, |fl| {
        if fl.time >= next * (1.0 - 1e-9) {
            samples.push(sample(fl, a, ts));
            next += every;
        }
    });
    if samples.last().map(|s| s.t_s) != Some(fluid.time) {
        samples.push(sample(&fluid, a, ts));
    }
    Ok(Result {
        samples,
        record,
        sound_speed: c,
    })
}

/// Front position = water length of the bottom row, column height = water height of the
/// first column (both sub-cell accurate as sums of fractions).
fn sample(fl: &Fluid, a: f64, ts: f64) -> Sample {
    let g = &fl.grid;
    let x: f64 = (0..g.n[0]).map(|i| fl.f[g.idx(i, 0, 0)]).sum::<f64>() * g.dx;
    let h: f64 = (0..g.n[1]).map(|j| fl.f[g.idx(0, j, 0)]).sum::<f64>() * g.dx;
    Sample {
        t_s: fl.time,
        x_front_m: x,
        t_dimless: fl.time * ts,
        z: x / a,
        column_height_m: h,
    }
}

/// Z(T) of a run by linear interpolation.
pub fn z_at(samples: &[Sample], t: f64) -> Option<f64> {
    samples.windows(2).find_map(|w| {
        let (a, b) = (w[0], w[1]);
        (t >= a.t_dimless && t <= b.t_dimless).then(|| {
            let r = (t - a.t_dimless) / (b.t_dimless - a.t_dimless).max(1e-300);
            a.z + r * (b.z - a.z)
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn test_dambreak_coarse_conserves_mass_and_bounds_fractions() {
        let cfg = Config {
            a: 0.1461,
            cells_per_a: 8,
            until_s: 1.0 / time_scale(0.1461),
            sound_speed: None,
            viscosity: 0.0,
            progress: false,
        };
        let r = run(&cfg).unwrap();
        runner::check(&r.record).unwrap();
        assert!(
            r.record.mass_error_rel < 1e-10,
            "{}",
            r.record.mass_error_rel
        );
        // the front has left the column: Z(T=1) > 1.2 (Martin & Moyce: about 1.3)
        let z = r.samples.last().unwrap().z;
        assert!(z > 1.2 && z < 2.0, "Z(T=1) = {z}");
    }

    /// The front converges: N = 24 and N = 48 cells per a agree within 0.05 a while Z <= 3.5.
    /// About 3 CPU seconds, kept out of the default run:
    /// `cargo test --release -p roadgrip-hydro -- --ignored`.
    #[test]
    #[ignore]
    fn test_dambreak_front_converges_24_vs_48_within_005a() {
        let run_n = |n| {
            run(&Config {
                a: 0.1461,
                cells_per_a: n,
                until_s: 3.0 / time_scale(0.1461),
                sound_speed: None,
                viscosity: 0.0,
                progress: false,
            })
            .unwrap()
        };
        let (coarse, fine) = (run_n(24), run_n(48));
        runner::check(&coarse.record).unwrap();
        runner::check(&fine.record).unwrap();
        let mut worst = 0.0f64;
        for s in fine.samples.iter().filter(|s| s.z <= 3.5) {
            if let Some(z) = z_at(&coarse.samples, s.t_dimless) {
                worst = worst.max((z - s.z).abs());
            }
        }
        assert!(worst < 0.05, "max |Z24 - Z48| = {worst}");
    }

    /// The criterion: roadgrip at N = 24 agrees with Martin & Moyce at least as well
    /// as interFoam does on the same case and mesh (committed CSV), RMS over the experimental
    /// points with Z <= 3.5, allowing 0.02 a for the different front definitions (roadgrip:
    /// water length of the floor row; interFoam: its alpha = 1/2 crossing, which differ by
    /// under 0.01 a in interFoam's own fields). About a CPU second.
    #[test]
    fn test_dambreak_n24_agrees_with_martin_moyce_as_well_as_interfoam() {
        let r = run(&Config {
            a: 0.1461,
            cells_per_a: 24,
            until_s: 2.9 / time_scale(0.1461),
            sound_speed: None,
            viscosity: 0.0,
            progress: false,
        })
        .unwrap();
        runner::check(&r.record).unwrap();
        let ours = deviation_from_experiment(&curve(&r.samples)).unwrap();
        let foam = interfoam_front(INTERFOAM_N24_CSV, "Z_iso").unwrap();
        let theirs = deviation_from_experiment(&foam).unwrap();
        assert_eq!(ours.points, 12);
        assert!(
            ours.rms <= theirs.rms + 0.02,
            "RMS dZ roadgrip {:.3} vs interFoam {:.3}",
            ours.rms,
            theirs.rms
        );
        assert!(ours.max_abs <= theirs.max_abs + 0.02);
    }

    #[test]
    fn test_interfoam_front_csv_refuses_missing_column_and_bad_rows() {
        let e = interfoam_front("# c\nT,Z\n0,1\n1,2\n", "Z_iso").unwrap_err();
        assert!(e.to_string().contains("Z_iso"), "{e}");
        let e = interfoam_front("T,Z_iso\n0,1\n0.5,x\n", "Z_iso").unwrap_err();
        assert!(e.to_string().contains("row 2"), "{e}");
        let e = interfoam_front("T,Z_iso\n0,1\n", "Z_iso").unwrap_err();
        assert!(e.to_string().contains("two rows"), "{e}");
        assert_eq!(
            interfoam_front(INTERFOAM_N48_CSV, "Z_sum").unwrap()[0],
            (0.0, 1.0)
        );
    }

    #[test]
    fn test_deviation_of_the_experiment_itself_is_zero() {
        let d = deviation_from_experiment(&martin_moyce()).unwrap();
        assert!(
            d.rms < 1e-12 && d.max_abs < 1e-12 && d.points == 12,
            "{d:?}"
        );
        // a curve that does not reach the last compared point is refused
        assert!(deviation_from_experiment(&[(0.0, 1.0), (2.0, 3.0)]).is_none());
    }

    #[test]
    fn test_martin_moyce_data_are_embedded() {
        let d = martin_moyce();
        assert!(d.len() >= 10);
        assert!(d.windows(2).all(|w| w[1].0 > w[0].0 && w[1].1 > w[0].1));
    }
}
