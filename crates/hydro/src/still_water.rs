//! A tank of water at rest (2D or 3D): the hydrostatic pressure p = rho g (h - z) and the
//! spurious velocities a free-surface scheme develops. The depth is chosen off the cell grid
//! so the free surface cuts a row of cells.

use crate::fluid::{Fluid, Params};
use crate::grid::{Grid, Side};
use crate::runner;
use roadgrip_state::hydro::SolverRecord;

#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    pub dim: usize,
    /// Water depth, m.
    pub depth: f64,
    /// Tank width (and length in 3D), m.
    pub width: f64,
    /// Cell size, m.
    pub cell: f64,
    /// Simulated time, s.
    pub until_s: f64,
    pub progress: bool,
}

pub struct Result {
    /// (z, p, rho g (h - z)) of the wet cells of the middle column, bottom up.
    pub profile: Vec<(f64, f64, f64)>,
    /// max |p - rho g (h - z)| / (rho g (h - z)) over wet cells at least one cell below the
    /// surface.
    pub max_rel_pressure_error: f64,
    /// Largest face speed between wet cells at the end, m/s.
    pub max_spurious_velocity: f64,
    pub record: SolverRecord,
}

pub fn run(cfg: &Config) -> std::result::Result<Result, crate::Error> {
    if cfg.dim != 2 && cfg.dim != 3 {
        return Err(crate::Error::input("--dim", "must be 2 or 3"));
    }
    for (name, v) in [
        ("--depth", cfg.depth),
        ("--width", cfg.width),
        ("--cell", cfg.cell),
        ("--until", cfg.until_s),
    ] {
        if !(v > 0.0 && v.is_finite()) {
            return Err(crate::Error::input(name, format!("must be > 0, got {v}")));
        }
    }
    if cfg.depth < 4.0 * cfg.cell {
        return Err(crate::Error::input(
            "--depth",
            "must span at least four cells",
        ));
    }
    let nw = (cfg.width / cfg.cell).round().max(2.0) as usize;
    let nh = ((cfg.depth * 1.25) / cfg.cell).ceil() as usize + 1;
    let n = if cfg.dim == 2 {
        [nw, nh, 1]
    } else {
        [nw, nw, nh]
    };
    let grid = Grid::new(cfg.dim, n, cfg.cell, [0.0; 3]);
    crate::memory::check("--cell", &grid, false)?;
    let wall = [Side::SlipWall, Side::SlipWall];
    // sound speed: ten times the gravity-wave speed sqrt(g h)
    let c = 10.0 * (9.81 * cfg.depth).sqrt();
    let mut fluid = Fluid::new(grid, Params::water(c, [wall, wall, wall]))?;
    let h = cfg.depth;
    fluid.fill_hydrostatic(|_| h, 1);
    let record = runner::advance(&mut fluid, cfg.until_s, "still-water", cfg.progress, |_| {});
    let g = &fluid.grid;
    let up = g.up();
    let rho_g = fluid.params.rho0 * fluid.params.gravity;
    let mut profile = Vec::new();
    let mut worst = 0.0f64;
    let mid = [g.n[0] / 2, g.n[1] / 2, 0];
    for c in 0..g.cells() {
        let ijk = g.ijk(c);
        let z = g.center(ijk)[up];
        let exact = rho_g * (h - z);
        if fluid.f[c] < 0.5 || h - z < g.dx {
            continue;
        }
        worst = worst.max(((fluid.p[c] - exact) / exact).abs());
        let on_mid = if g.dim == 2 {
            ijk[0] == mid[0]
        } else {
            ijk[0] == mid[0] && ijk[1] == mid[1]
        };
        if on_mid {
            profile.push((z, fluid.p[c], exact));
        }
    }
    Ok(Result {
        profile,
        max_rel_pressure_error: worst,
        max_spurious_velocity: fluid.max_water_speed(),
        record,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Pressure within 1 % of rho g h and spurious velocities under 1 mm/s (issue 6).
    fn assert_hydrostatic_and_quiet(config: Config) {
        let r = run(&config).unwrap();
        runner::check(&r.record).unwrap();
        assert!(
            r.max_rel_pressure_error < 0.01,
            "{}",
            r.max_rel_pressure_error
        );
        assert!(
            r.max_spurious_velocity < 1e-3,
            "{}",
            r.max_spurious_velocity
        );
    }

    #[test]
    fn test_still_water_2d_hydrostatic_within_1_percent_and_quiet() {
        assert_hydrostatic_and_quiet(Config {
            dim: 2,
            depth: 0.2137,
            width: 0.1,
            cell: 0.01,
            until_s: 0.5,
            progress: false,
        });
    }

    #[test]
    fn test_still_water_3d_hydrostatic_within_1_percent_and_quiet() {
        assert_hydrostatic_and_quiet(Config {
            dim: 3,
            depth: 0.0837,
            width: 0.05,
            cell: 0.01,
            until_s: 0.1,
            progress: false,
        });
    }

    #[test]
    fn test_still_water_refuses_a_depth_of_less_than_four_cells() {
        let e = run(&Config {
            dim: 2,
            depth: 0.02,
            width: 0.1,
            cell: 0.01,
            until_s: 0.1,
            progress: false,
        })
        .err()
        .unwrap()
        .to_string();
        assert!(e.contains("--depth"), "{e}");
    }
}
