//! Verification: a thin annular disk spinning about its axis grows radially as the plane-stress
//! closed form says (Timoshenko & Goodier, Theory of Elasticity, rotating disks):
//!
//! sigma_r = (3 + nu)/8 rho w^2 (a^2 + b^2 - a^2 b^2 / r^2 - r^2),
//! sigma_t = (3 + nu)/8 rho w^2 (a^2 + b^2 + a^2 b^2 / r^2) - (1 + 3 nu)/8 rho w^2 r^2,
//! u_r = r / E (sigma_t - nu sigma_r),
//!
//! free at the inner radius a and the outer radius b. The steady-rolling residual carries the
//! convective inertia of the spin, so with no road and no pressure it solves this problem.

use roadgrip_fem::material::NeoHooke;
use roadgrip_mechanics::model::{Model, Solid};
use roadgrip_rolling::drive::Drive;
use roadgrip_rolling::newton_krylov::Options;
use roadgrip_rolling::problem::{Rolling, Rubber};
use roadgrip_rolling::steady::Solver;
use std::f64::consts::TAU;

/// A ring of hex8 revolved from an (r, y) grid: `nr` x `ny` cells, `nk` planes around.
fn revolved_disk(a: f64, b: f64, h: f64, nr: usize, ny: usize, nk: usize) -> Model {
    let n2 = (nr + 1) * (ny + 1);
    let mut nodes = Vec::with_capacity(n2 * nk);
    for k in 0..nk {
        let t = TAU * k as f64 / nk as f64;
        for j in 0..=ny {
            for i in 0..=nr {
                let r = a + (b - a) * i as f64 / nr as f64;
                let y = -h / 2.0 + h * j as f64 / ny as f64;
                nodes.push([r * t.sin(), y, -r * t.cos()]);
            }
        }
    }
    let id = |i: usize, j: usize, k: usize| ((k % nk) * n2 + j * (nr + 1) + i) as u32;
    let mut solids = Vec::new();
    for k in 0..nk {
        for j in 0..ny {
            for i in 0..nr {
                // (r, y, theta) is right-handed: a counter-clockwise (r, y) cell revolved
                // towards increasing theta has a positive Jacobian
                solids.push(Solid::Hex([
                    id(i, j, k),
                    id(i + 1, j, k),
                    id(i + 1, j + 1, k),
                    id(i, j + 1, k),
                    id(i, j, k + 1),
                    id(i + 1, j, k + 1),
                    id(i + 1, j + 1, k + 1),
                    id(i, j + 1, k + 1),
                ]));
            }
        }
    }
    let (e, nu) = (3.0e6, 0.3);
    let mut m = Model::new(nodes, solids, NeoHooke::from_e_nu(e, nu));
    // rigid-body modes: y on one face; tangential displacement at three points of the bore
    m.fix_where(&[1], |p| (p[1] + h / 2.0).abs() < 1e-12);
    let bore = |t: f64| {
        let k = (t / TAU * nk as f64).round() as usize;
        id(0, 0, k) as usize
    };
    m.fixed.push((3 * bore(0.0), 0.0));
    m.fixed.push((3 * bore(TAU / 4.0) + 2, 0.0));
    m.fixed.push((3 * bore(TAU / 2.0), 0.0));
    m.dedup_fixed();
    m
}

#[test]
fn test_spinning_annular_disk_grows_as_the_plane_stress_closed_form() {
    let (a, b, h) = (0.2, 0.3, 0.004);
    // small strains (u_r(b) / b = 0.2 %): the closed form is linear elasticity
    let (rho, omega) = (1100.0, 10.0);
    let model = revolved_disk(a, b, h, 6, 1, 72);
    let rubber = Rubber::Elastic(model.materials[0]);
    let drive = Drive {
        speed_m_s: omega * b,
        omega_rad_s: omega,
        slip_angle_rad: 0.0,
        load_n: 0.0,
        pressure_pa: 0.0,
        mu: 0.0,
        stick_stiffness_pa_m: 1.0e9,
    };
    let mut p = Rolling::new(&model, rubber, rho, drive).unwrap();
    let mut solver = Solver::new(
        &p,
        Options {
            tolerance: 1e-9,
            ..Options::default()
        },
    )
    .unwrap();
    let mut u = vec![0.0; model.n_dofs()];
    let rep = solver.solve(&mut p, &mut u).unwrap();
    assert!(rep.converged, "{rep:?}");
    let (e, nu) = (3.0e6, 0.3);
    let c = rho * omega * omega / 8.0;
    let closed = |r: f64| {
        let sr = (3.0 + nu) * c * (a * a + b * b - a * a * b * b / (r * r) - r * r);
        let st = (3.0 + nu) * c * (a * a + b * b + a * a * b * b / (r * r))
            - (1.0 + 3.0 * nu) * c * r * r;
        r / e * (st - nu * sr)
    };
    // radial displacement of every node against the closed form at its radius
    let mut worst: f64 = 0.0;
    for (i, x0) in model.nodes.iter().enumerate() {
        let r = x0[0].hypot(x0[2]);
        let ur = (x0[0] * u[3 * i] + x0[2] * u[3 * i + 2]) / r;
        let ex = closed(r);
        worst = worst.max((ur - ex).abs() / closed(b).abs());
    }
    // linear hexes, 6 across the annulus, 72 around: 1 % of the rim growth
    assert!(
        worst < 0.01,
        "largest deviation {:.3} % of u_r(b) = {:.3e} m",
        100.0 * worst,
        closed(b)
    );
    // the spin is not a rotation of the disk: no tangential displacement
    let tang: f64 = model
        .nodes
        .iter()
        .enumerate()
        .map(|(i, x0)| {
            let r = x0[0].hypot(x0[2]);
            ((-x0[2] * u[3 * i] + x0[0] * u[3 * i + 2]) / r).abs()
        })
        .fold(0.0, f64::max);
    assert!(tang < 1e-6 * closed(b).abs(), "tangential {tang:.3e} m");
}
