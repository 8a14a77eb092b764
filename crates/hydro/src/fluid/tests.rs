//! The solver against flows whose answer is known: a drop carried by a uniform stream, and the
//! row ranges against visiting every row in full.

use super::{Fluid, Params};
use crate::grid::{Grid, Side};
use crate::runner;

/// Fill a disc (2D) or ball (3D) by sub-sampling.
fn ball(fl: &mut Fluid, c: [f64; 3], r: f64) {
    let g = fl.grid.clone();
    let s = 8;
    for cell in 0..g.cells() {
        let x0 = g.center(g.ijk(cell));
        let mut inside = 0;
        let nk = if g.dim == 3 { s } else { 1 };
        for a in 0..s {
            for b in 0..s {
                for k in 0..nk {
                    let q = |i: usize| (i as f64 + 0.5) / s as f64 - 0.5;
                    let x = [
                        x0[0] + q(a) * g.dx,
                        x0[1] + q(b) * g.dx,
                        x0[2] + if g.dim == 3 { q(k) * g.dx } else { 0.0 },
                    ];
                    let d2: f64 = (0..g.dim).map(|i| (x[i] - c[i]).powi(2)).sum();
                    inside += (d2 < r * r) as usize;
                }
            }
        }
        let f = inside as f64 / (s * s * nk) as f64;
        fl.f[cell] = f;
        fl.m[cell] = f * fl.params.rho0;
    }
    fl.update_pressure();
    fl.mass0 = fl.mass();
}

fn centroid(fl: &Fluid) -> [f64; 3] {
    let g = &fl.grid;
    let mut c = [0.0; 3];
    let mut v = 0.0;
    for cell in 0..g.cells() {
        let x = g.center(g.ijk(cell));
        for a in 0..3 {
            c[a] += fl.f[cell] * x[a];
        }
        v += fl.f[cell];
    }
    c.map(|x| x / v)
}

#[test]
fn test_vof_translates_a_drop_to_within_005_cells_2d_and_3d() {
    // a drop in void moving at a uniform velocity stays a drop: its centroid moves by u t
    for dim in [2, 3] {
        let n = if dim == 2 { [40, 30, 1] } else { [24, 20, 20] };
        let wall = [Side::SlipWall, Side::SlipWall];
        let mut p = Params::water(20.0, [wall, wall, wall]);
        p.gravity = 0.0;
        let mut fl = Fluid::new(Grid::new(dim, n, 0.01, [0.0; 3]), p).unwrap();
        let c0 = [0.08, 0.08, 0.08];
        ball(&mut fl, c0, 0.045);
        let u = [1.0, 0.5, 0.25];
        fl.set_uniform_velocity(u);
        let t = 0.08;
        let rec = runner::advance(&mut fl, t, "translation", false, |_| {});
        runner::check(&rec).unwrap();
        let c = centroid(&fl);
        for a in 0..dim {
            let err = (c[a] - (c0[a] + u[a] * t)).abs();
            assert!(
                err < 0.05 * 0.01,
                "dim {dim} axis {a}: centroid off by {err} m"
            );
        }
        assert!(fl.mass_error() < 1e-12, "{}", fl.mass_error());
        assert!(fl.excursion <= 1e-12);
    }
}

#[test]
fn test_row_ranges_change_nothing_against_whole_rows_3d() {
    // Each case twice, with the row ranges and with every row visited in full; both runs
    // must agree exactly. A falling, drifting drop in a closed box, and a film entering
    // through an inflow side (below 0.03 m at 1 m/s) and leaving through an outflow side,
    // with the drop above it.
    let run = |inflow: bool, whole: bool| {
        let wall = [Side::SlipWall, Side::SlipWall];
        let x = if inflow {
            [
                Side::Inflow {
                    velocity: [1.0, 0.0, 0.0],
                    level: 0.03,
                },
                Side::Outflow,
            ]
        } else {
            wall
        };
        let p = Params::water(20.0, [x, wall, wall]);
        let mut fl = Fluid::new(Grid::new(3, [24, 16, 16], 0.01, [0.0; 3]), p).unwrap();
        fl.whole_rows = whole;
        ball(&mut fl, [0.07, 0.06, 0.09], 0.035);
        fl.set_uniform_velocity([0.6, 0.4, -0.3]);
        for _ in 0..80 {
            fl.step(f64::INFINITY).unwrap();
        }
        fl
    };
    for inflow in [false, true] {
        let (ranged, full) = (run(inflow, false), run(inflow, true));
        assert!(ranged.ext.iter().any(|&(lo, hi)| hi - lo < 24));
        let worst = ranged
            .f
            .iter()
            .zip(&full.f)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0f64, f64::max);
        assert!(worst == 0.0, "inflow {inflow}: fractions differ by {worst}");
        assert_eq!(ranged.m, full.m, "inflow {inflow}");
        assert_eq!(ranged.mass_in, full.mass_in);
        assert!(ranged.mass_error() < 1e-12 && ranged.excursion <= 1e-12);
        if inflow {
            assert!(ranged.mass_in > 0.0);
        }
    }
}
