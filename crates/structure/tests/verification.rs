//! Verification of the structural solver against closed-form solutions: patch tests, Lame's
//! thick cylinder, the finite-strain inflated neo-Hookean tube, Hertz contact, a rebar block
//! against the rule of mixtures, and Newton's quadratic convergence.

use roadgrip_fem::solid::{FibreLayer, NeoHooke};
use roadgrip_mechanics::load_path::{RoadControl, SolveError, Solver, StepReport, Target};
use roadgrip_mechanics::meshgen::{graded, Grid, Side};
use roadgrip_mechanics::model::{tributary_areas, Contact, FibreReference, Membrane, Model, Solid};
use roadgrip_mechanics::newton::{Options, Tangent};
use roadgrip_mechanics::road::Road;
use std::f64::consts::FRAC_PI_2;

/// Solver options converged far below the tolerances of the comparisons.
fn tight() -> Options {
    Options {
        tolerance: 1e-10,
        ..Options::default()
    }
}

fn hex_model(g: &Grid, mat: NeoHooke) -> Model {
    Model::new(
        g.nodes.clone(),
        g.hexes.iter().map(|h| Solid::Hex(*h)).collect(),
        mat,
    )
}

fn full_load(pressure: f64) -> Target {
    Target {
        pressure,
        fixed_scale: 1.0,
        road: None,
    }
}

/// Affine map F of the patch test.
const F: [[f64; 3]; 3] = [[1.2, 0.1, 0.0], [0.05, 0.9, 0.1], [0.0, -0.1, 1.1]];

#[test]
fn test_patch_constant_finite_strain_reproduced_exactly_by_distorted_hex8_and_wedge6() {
    let mut g = Grid::block([3, 3, 3], [1.0, 1.0, 1.0]);
    // distort the interior nodes
    for (i, p) in g.nodes.iter_mut().enumerate() {
        let interior = p.iter().all(|&c| c > 1e-9 && c < 1.0 - 1e-9);
        if interior {
            let s = i as f64;
            p[0] += 0.06 * (1.7 * s).sin();
            p[1] += 0.05 * (2.3 * s).cos();
            p[2] += 0.04 * (0.9 * s).sin();
        }
    }
    // every other hexahedron split into two wedges
    let mut solids = Vec::new();
    // split by columns (i + j odd), so that neighbours share whole faces (conforming)
    for (e, h) in g.hexes.iter().enumerate() {
        let (i, j) = (e % g.ni, (e / g.ni) % g.nj);
        if (i + j) % 2 == 0 {
            solids.push(Solid::Hex(*h));
        } else {
            solids.push(Solid::Wedge([h[0], h[1], h[2], h[4], h[5], h[6]]));
            solids.push(Solid::Wedge([h[0], h[2], h[3], h[4], h[6], h[7]]));
        }
    }
    let mat = NeoHooke { g: 1.0e6, k: 2.0e7 };
    let mut m = Model::new(g.nodes.clone(), solids, mat);
    let on_boundary = |p: &[f64; 3]| p.iter().any(|&c| !(1e-9..=1.0 - 1e-9).contains(&c));
    for c in 0..3 {
        m.prescribe_where(c, on_boundary, |p| {
            (0..3).map(|j| F[c][j] * p[j]).sum::<f64>() - p[c]
        });
    }
    let mut s = Solver::new(&m, tight()).unwrap();
    s.step("affine", full_load(0.0)).unwrap();
    let mut err = 0.0f64;
    for (i, p) in m.nodes.iter().enumerate() {
        for c in 0..3 {
            let exact: f64 = (0..3).map(|j| F[c][j] * p[j]).sum::<f64>() - p[c];
            err = err.max((s.u[3 * i + c] - exact).abs());
        }
    }
    assert!(err < 1e-9, "interior nodes off the affine field by {err} m");
    // the analytic Cauchy stress: G J^(-5/3) dev(F F^T) + K (J - 1) I
    let j = F[0][0] * (F[1][1] * F[2][2] - F[1][2] * F[2][1])
        - F[0][1] * (F[1][0] * F[2][2] - F[1][2] * F[2][0])
        + F[0][2] * (F[1][0] * F[2][1] - F[1][1] * F[2][0]);
    let b = |i: usize, k: usize| (0..3).map(|l| F[i][l] * F[k][l]).sum::<f64>();
    let trb = b(0, 0) + b(1, 1) + b(2, 2);
    let sig = |i: usize, k: usize| {
        mat.g * j.powf(-5.0 / 3.0) * (b(i, k) - if i == k { trb / 3.0 } else { 0.0 })
            + if i == k { mat.k * (j - 1.0) } else { 0.0 }
    };
    let exact = [
        sig(0, 0),
        sig(1, 1),
        sig(2, 2),
        sig(0, 1),
        sig(1, 2),
        sig(0, 2),
    ];
    for st in s.system.stresses(&s.u) {
        let st = st.unwrap();
        for c in 0..6 {
            assert!(
                (st.cauchy[c] - exact[c]).abs() < 1e-6 * mat.g,
                "{:?} vs {exact:?}",
                st.cauchy
            );
        }
    }
}

#[test]
fn test_large_rigid_rotation_of_a_block_gives_no_stress() {
    let g = Grid::block([2, 2, 2], [1.0, 0.5, 0.3]);
    let mut m = hex_model(&g, NeoHooke { g: 1.0e6, k: 1.0e9 });
    let (c, s) = (80f64.to_radians().cos(), 80f64.to_radians().sin());
    // rotation by 80 degrees about y prescribed on every node
    m.prescribe_where(0, |_| true, |p| c * p[0] + s * p[2] - p[0]);
    m.prescribe_where(1, |_| true, |_| 0.0);
    m.prescribe_where(2, |_| true, |p| -s * p[0] + c * p[2] - p[2]);
    let mut solver = Solver::new(&m, tight()).unwrap();
    solver.step("rotate", full_load(0.0)).unwrap();
    let r = solver.residual();
    assert!(
        r.iter().all(|v| v.abs() < 1e-6),
        "reactions of a rigid rotation must vanish"
    );
    for st in solver.system.stresses(&solver.u) {
        let c = st.unwrap().cauchy;
        // round-off of K (J - 1) with K = 1e9 Pa: 1e-3 Pa is 1e-9 of the shear modulus
        assert!(
            c.iter().all(|v| v.abs() < 1e-3),
            "stress of a rigid rotation {c:?}"
        );
    }
}

/// Quarter of a thick cylinder (plane strain, one element thick) with inner pressure.
fn quarter_cylinder(
    a: f64,
    b: f64,
    nr: usize,
    nt: usize,
    mat: NeoHooke,
    p: f64,
    tangent: Tangent,
) -> (Model, Grid, Options, f64) {
    let g = Grid::annulus(
        &graded(a, b, nr, 1.0),
        &graded(0.0, FRAC_PI_2, nt, 1.0),
        0.01,
    );
    let mut m = hex_model(&g, mat);
    m.fix_where(&[1], |_| true); // plane strain
    m.fix_where(&[2], |p| p[2].abs() < 1e-12); // symmetry z = 0
    m.fix_where(&[0], |p| p[0].abs() < 1e-12); // symmetry x = 0
    m.dedup_fixed();
    m.pressure_faces = g.faces(Side::IMin);
    let opts = Options { tangent, ..tight() };
    (m, g, opts, p)
}

fn radial_displacement(m: &Model, u: &[f64], r: f64) -> f64 {
    let ids = m.nodes_where(|p| ((p[0] * p[0] + p[2] * p[2]).sqrt() - r).abs() < 1e-9);
    ids.iter()
        .map(|&i| {
            let p = m.nodes[i as usize];
            let rr = (p[0] * p[0] + p[2] * p[2]).sqrt();
            (u[3 * i as usize] * p[0] + u[3 * i as usize + 2] * p[2]) / rr
        })
        .sum::<f64>()
        / ids.len() as f64
}

#[test]
fn test_lame_thick_cylinder_small_strain_compressible_and_nearly_incompressible() {
    let (a, b, p) = (0.1, 0.2, 1.0e3);
    for nu in [0.3, 0.4999] {
        let e = 1.0e7;
        let (m, _, opts, p) = quarter_cylinder(
            a,
            b,
            12,
            16,
            NeoHooke::from_e_nu(e, nu),
            p,
            Tangent::Symmetric,
        );
        let mut s = Solver::new(&m, opts).unwrap();
        s.step("pressure", full_load(p)).unwrap();
        // Lame, plane strain: u(r) = (1 + nu) / E p a^2 / (b^2 - a^2) ((1 - 2 nu) r + b^2 / r)
        let lame = |r: f64| {
            (1.0 + nu) / e * p * a * a / (b * b - a * a) * ((1.0 - 2.0 * nu) * r + b * b / r)
        };
        for r in [a, b] {
            let fe = radial_displacement(&m, &s.u, r);
            let rel = (fe - lame(r)).abs() / lame(r);
            eprintln!(
                "Lame nu {nu} r {r}: FE {fe:.6e} m vs {:.6e} m ({:.3} %)",
                lame(r),
                100.0 * rel
            );
            // 1 %: linear elements, 12 x 16 mesh; the nearly incompressible case checks locking
            assert!(
                rel < 0.01,
                "nu {nu}, r {r}: FE {fe:e} vs Lame {:e} ({:.3} %)",
                lame(r),
                100.0 * rel
            );
        }
    }
}

/// Inflation pressure of an incompressible neo-Hookean tube (plane strain) that takes the inner
/// radius from A to a: p = G [ln(R/r) - c / (2 r^2)]_a^b, c = a^2 - A^2, b^2 = B^2 + c.
fn tube_pressure(g: f64, a0: f64, b0: f64, a: f64) -> f64 {
    let c = a * a - a0 * a0;
    let b = (b0 * b0 + c).sqrt();
    let f = |r0: f64, r: f64| (r0 / r).ln() - c / (2.0 * r * r);
    g * (f(b0, b) - f(a0, a))
}

#[test]
fn test_inflated_neo_hookean_tube_finite_strain_matches_closed_form() {
    let (a0, b0, gm) = (0.1, 0.2, 1.0e6);
    let a = 0.16; // inner radius stretched by 60 %
    let p = tube_pressure(gm, a0, b0, a);
    for tangent in [Tangent::Unsymmetric, Tangent::Symmetric] {
        let mat = NeoHooke::from_g_nu(gm, 0.4995);
        let (m, _, mut opts, p) = quarter_cylinder(a0, b0, 10, 12, mat, p, tangent);
        opts.initial_increment = 0.25;
        opts.verbose = std::env::var("TUBE_VERBOSE").is_ok();
        let mut s = Solver::new(&m, opts).unwrap();
        let rep = s.step("inflate", full_load(p)).unwrap();
        let fe = a0 + radial_displacement(&m, &s.u, a0);
        let b = (b0 * b0 + a * a - a0 * a0).sqrt();
        let fe_b = b0 + radial_displacement(&m, &s.u, b0);
        eprintln!(
            "tube {tangent:?}: a {fe:.6} vs {a:.6}, b {fe_b:.6} vs {b:.6}, {} iterations",
            rep.iterations
        );
        // 0.5 % on the stretched radii (the closed form is exactly incompressible, K/G = 1000 here)
        assert!(
            (fe - a).abs() / a < 0.005,
            "{tangent:?}: inner radius {fe} vs {a}"
        );
        assert!(
            (fe_b - b).abs() / b < 0.005,
            "{tangent:?}: outer radius {fe_b} vs {b}"
        );
        assert!(rep.iterations > 0);
    }
}

/// Length, width and height of the rebar block, m.
const BLOCK: (f64, f64, f64) = (1.0, 0.5, 0.2);

/// A block of 4 x 2 x 2 hex8 with a cord layer along x on the mid-plane z = h/2, held on its
/// three symmetry planes x = 0, y = 0, z = 0 (the far end x = l is for the test to move).
fn rebar_block(mat: NeoHooke, layer: FibreLayer) -> Model {
    let (l, w, h) = BLOCK;
    let g = Grid::block([4, 2, 2], [l, w, h]);
    let mut m = hex_model(&g, mat);
    m.layers = vec![layer];
    m.fibre_reference = FibreReference::Fixed([1.0, 0.0, 0.0]);
    for j in 0..g.nj {
        for i in 0..g.ni {
            let hx = g.hexes[g.cell(i, j, 0)];
            m.membranes.push(Membrane {
                nodes: [hx[4], hx[5], hx[6], hx[7]],
                layer: 0,
                angle_rad: 0.0,
            });
        }
    }
    m.fix_where(&[0], |p| p[0] < 1e-12);
    m.fix_where(&[1], |p| p[1] < 1e-12);
    m.fix_where(&[2], |p| p[2] < 1e-12);
    m
}

/// The x reaction on the block's far end x = l, N.
fn end_reaction(m: &Model, s: &Solver) -> f64 {
    let r = s.residual();
    m.nodes_where(|p| p[0] > BLOCK.0 - 1e-12)
        .iter()
        .map(|&i| r[3 * i as usize])
        .sum()
}

/// Steel cords of thesis Table 3.1 (E 172 GPa, 0.2 mm2 every 1.14 mm): E A / s = 3.0e7 N/m.
fn stiff_cords() -> FibreLayer {
    FibreLayer {
        youngs_pa: 1.72e11,
        area_m2: 0.2e-6,
        spacing_m: 1.14e-3,
    }
}

#[test]
fn test_rebar_block_in_tension_matches_rule_of_mixtures() {
    let (l, w, h) = BLOCK;
    let mat = NeoHooke::from_e_nu(3.0e6, 0.45);
    let layer = stiff_cords();
    let mut m = rebar_block(mat, layer);
    let eps = 1e-5;
    m.prescribe_where(0, |p| p[0] > l - 1e-12, |_| eps * l);
    m.dedup_fixed();
    let mut s = Solver::new(&m, tight()).unwrap();
    s.step("stretch", full_load(0.0)).unwrap();
    let force = end_reaction(&m, &s);
    // rule of mixtures: F = eps (E_rubber w h + E_cord A / s w)
    let expect = eps * (mat.youngs() * w * h + layer.stiffness() * w);
    eprintln!("rebar block: F {force:.6} N vs rule of mixtures {expect:.6} N");
    assert!(
        (force - expect).abs() / expect < 1e-3,
        "force {force} vs rule of mixtures {expect}"
    );
    // the cords carry most of it
    assert!(layer.stiffness() * w > 5.0 * mat.youngs() * w * h);
}

#[test]
fn test_newton_converges_quadratically_on_a_large_stretch() {
    let g = Grid::block([4, 3, 3], [1.0, 0.6, 0.6]);
    let mut m = hex_model(&g, NeoHooke::from_g_nu(1.0e6, 0.45));
    m.fix_where(&[0, 1, 2], |p| p[0] < 1e-12);
    // stretch by 40 % and shear the far end
    m.prescribe_where(0, |p| p[0] > 1.0 - 1e-12, |_| 0.4);
    m.prescribe_where(2, |p| p[0] > 1.0 - 1e-12, |p| 0.2 * p[1]);
    m.dedup_fixed();
    let opts = Options {
        tolerance: 1e-11,
        verbose: true,
        ..tight()
    };
    let mut s = Solver::new(&m, opts).unwrap();
    let rep = s.step("stretch", full_load(0.0)).unwrap();
    let mut checked = 0;
    for h in &rep.residuals {
        // relative to the first equilibrium error of the increment (after the prescribed move)
        let r0 = h[1];
        let e: Vec<f64> = h[1..]
            .iter()
            .map(|r| r / r0)
            .filter(|&r| r > 1e-13)
            .collect();
        // in the asymptotic range (relative residual below 1e-2) each step squares the error:
        // log e_(k+1) / log e_k >= 1.8
        for w in e.windows(2) {
            if w[0] < 1e-2 && w[1] > 1e-12 {
                let order = w[1].ln() / w[0].ln();
                assert!(order > 1.8, "convergence order {order} in {h:?}");
                checked += 1;
            }
        }
    }
    assert!(
        checked >= 2,
        "no asymptotic iterations seen in {:?}",
        rep.residuals
    );
}

#[test]
fn test_hertz_cylinder_on_rigid_plane_half_width_and_peak_pressure() {
    // plane-strain cylinder of radius R on a rigid plane (quarter model, x >= 0, hub fixed)
    let rr = 1.0;
    let (e, nu) = (1.0e7, 0.3);
    let e_star = e / (1.0 - nu * nu);
    let a_target = 0.05 * rr;
    let force_per_length = std::f64::consts::PI * e_star * a_target * a_target / (4.0 * rr);
    let hfine = a_target / 12.0;
    let fine = 3.0 * a_target;
    let mut radii = graded(0.3 * rr, rr - fine, 14, 0.85);
    radii.pop();
    radii.extend(graded(rr - fine, rr, (fine / hfine) as usize, 1.0));
    let mut angles = graded(
        -FRAC_PI_2,
        -FRAC_PI_2 + fine / rr,
        (fine / hfine) as usize,
        1.0,
    );
    angles.pop();
    angles.extend(graded(-FRAC_PI_2 + fine / rr, 0.0, 16, 1.2));
    let thick = 0.01;
    let g = Grid::annulus(&radii, &angles, thick);
    let mut m = hex_model(&g, NeoHooke::from_e_nu(e, nu));
    m.fix_where(&[1], |_| true);
    m.fix_where(&[0], |p| p[0].abs() < 1e-12);
    m.fix_where(&[0, 2], |p| {
        ((p[0] * p[0] + p[2] * p[2]).sqrt() - 0.3 * rr).abs() < 1e-9
    });
    m.dedup_fixed();
    let outer = g.faces(Side::IMax);
    let nodes: Vec<u32> = g
        .side_nodes(Side::IMax)
        .into_iter()
        .filter(|&i| m.nodes[i as usize][0] < 0.3 * rr)
        .collect();
    let areas = tributary_areas(&m.nodes, &outer, &nodes);
    m.contact = Some(Contact {
        nodes: nodes.clone(),
        areas,
        penalty_pa_m: 1.0e4 * e / rr,
        smoothing_m: 0.0,
        road: Road::Plane { z0_m: -rr - 1e-4 },
        friction: None,
    });
    let mut s = Solver::new(&m, tight()).unwrap();
    s.step(
        "touch",
        Target {
            pressure: 0.0,
            fixed_scale: 1.0,
            road: Some(RoadControl::Height(2e-4)),
        },
    )
    .unwrap();
    // half the cylinder (x >= 0) carries half the load of the slice
    let load = 0.5 * force_per_length * thick;
    s.step(
        "load",
        Target {
            pressure: 0.0,
            fixed_scale: 1.0,
            road: Some(RoadControl::Force(load)),
        },
    )
    .unwrap();
    let total: f64 = s.contact_force();
    assert!(
        (total - load).abs() / load < 1e-6,
        "load control reached {total} of {load}"
    );
    // Hertz: a = sqrt(4 P R / (pi E*)), p0 = 2 P / (pi a), P per unit length
    let a_h = (4.0 * force_per_length * rr / (std::f64::consts::PI * e_star)).sqrt();
    let p0_h = 2.0 * force_per_length / (std::f64::consts::PI * a_h);
    let state = s.system.contact_state(&s.u);
    let pts: Vec<(f64, f64)> = nodes
        .iter()
        .zip(&state)
        .map(|(&i, c)| (m.nodes[i as usize][0] + s.u[3 * i as usize], c.0))
        .collect();
    let peak = pts.iter().map(|p| p.1).fold(0.0, f64::max);
    // the elliptic distribution p^2 = p0^2 (1 - x^2 / a^2) is linear in x^2: fit it on the
    // contact nodes away from the edge
    let fit: Vec<(f64, f64)> = pts
        .iter()
        .filter(|p| p.1 > 0.3 * peak)
        .map(|p| (p.0 * p.0, p.1 * p.1))
        .collect();
    let n = fit.len() as f64;
    let (sx, sy) = fit.iter().fold((0.0, 0.0), |(a, b), p| (a + p.0, b + p.1));
    let (sxx, sxy) = fit
        .iter()
        .fold((0.0, 0.0), |(a, b), p| (a + p.0 * p.0, b + p.0 * p.1));
    let slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    let icpt = (sy - slope * sx) / n;
    let p0_fit = icpt.sqrt();
    let a_fit = (-icpt / slope).sqrt();
    eprintln!("Hertz: a {a_fit:.5} vs {a_h:.5}, p0 fit {p0_fit:.4e} peak {peak:.4e} vs {p0_h:.4e} ({} fit nodes)", fit.len());
    assert!(
        (a_fit - a_h).abs() / a_h < 0.05,
        "half-width {a_fit} vs Hertz {a_h}"
    );
    assert!(
        (peak - p0_h).abs() / p0_h < 0.05,
        "peak pressure {peak} vs Hertz {p0_h}"
    );
    assert!(
        (p0_fit - p0_h).abs() / p0_h < 0.05,
        "fitted peak {p0_fit} vs Hertz {p0_h}"
    );
}

#[test]
fn test_diverging_run_reports_step_load_and_residual_history() {
    // a block pulled to an impossible compression with a tiny iteration budget
    let g = Grid::block([2, 2, 2], [1.0, 1.0, 1.0]);
    let mut m = hex_model(&g, NeoHooke::from_g_nu(1.0e6, 0.45));
    m.fix_where(&[0, 1, 2], |p| p[0] < 1e-12);
    m.prescribe_where(0, |p| p[0] > 1.0 - 1e-12, |_| -1.2); // through the support
    m.dedup_fixed();
    let opts = Options {
        max_iterations: 3,
        min_increment: 0.05,
        ..tight()
    };
    let mut s = Solver::new(&m, opts).unwrap();
    let err = s.step("crush", full_load(0.0)).unwrap_err().to_string();
    assert!(
        err.contains("step \"crush\" diverged at load factor"),
        "{err}"
    );
    assert!(err.contains("residual history"), "{err}");
}

/// The rebar block on a soft rubber (E = 0.3 MPa), compressed
/// by `shortening` along its cords in one step by `tangent`: the reaction (N) and the step's
/// convergence record, or the solver's error.
fn compressed_rebar_block(
    tangent: Tangent,
    shortening: f64,
) -> Result<(f64, StepReport), SolveError> {
    let l = BLOCK.0;
    let mut m = rebar_block(soft_rubber(), stiff_cords());
    m.prescribe_where(0, |p| p[0] > l - 1e-12, |_| -shortening * l);
    m.dedup_fixed();
    let opts = Options {
        tangent,
        tolerance: 1e-11,
        ..Options::default()
    };
    let mut s = Solver::new(&m, opts).unwrap();
    let rep = s.step("compress", full_load(0.0))?;
    let force = end_reaction(&m, &s);
    Ok((force, rep))
}

fn soft_rubber() -> NeoHooke {
    NeoHooke::from_e_nu(3.0e5, 0.45)
}

#[test]
fn test_indefinite_tangent_keeps_newton_quadratic_with_lblt() {
    // Stiff cords (E A / s = 3e7 N/m) in a soft block compressed by 10 % carry
    // N = E A / s (lambda^2 - 1) / 2 = -2.9e6 N/m: their negative geometric stiffness makes the
    // tangent indefinite (Cholesky fails). Tangent::Auto factorises it by LBL^T and converges
    // in one increment, quadratically, to the homogeneous state; the stabilised tangent (the
    // compressed cords' geometric term left out) does not.
    let shortening = 0.1;
    let (force, rep) = compressed_rebar_block(Tangent::Auto, shortening).unwrap();
    let h = &rep.residuals[0];
    eprintln!("LBL^T: {h:?}");
    assert_eq!(rep.increments, 1, "cut-backs with LBL^T");
    // every asymptotic pair squares the error, log e_(k+1) / log e_k > 1.8, down to the
    // round-off of this model's residual (the unloaded block shows 8e-9 N, 1e-11 of the first
    // equilibrium error)
    let e: Vec<f64> = h[1..].iter().map(|r| r / h[1]).collect();
    let floor = 10.0 * h[0] / h[1];
    let pairs: Vec<f64> = e
        .windows(2)
        .filter(|w| w[0] < 1e-1 && w[1] > floor)
        .map(|w| w[1].ln() / w[0].ln())
        .collect();
    assert!(
        !pairs.is_empty() && pairs.iter().all(|&o| o > 1.8),
        "orders {pairs:?}"
    );
    // closed form of the homogeneous state: lateral stretch mu from the rubber's zero lateral
    // stress, G J^(-5/3) (mu^2 - lambda^2) / 3 + K (J - 1) = 0 with J = lambda mu^2; reaction
    // = rubber sigma_11 mu^2 w h + cords N lambda w, sigma_11 = G J^(-5/3) (lambda^2 - mu^2)
    let (lam, (_, w, hgt)) = (1.0 - shortening, BLOCK);
    let rubber = soft_rubber();
    let lateral = |mu: f64| {
        let j = lam * mu * mu;
        rubber.g * j.powf(-5.0 / 3.0) * (mu * mu - lam * lam) / 3.0 + rubber.k * (j - 1.0)
    };
    let (mut lo, mut hi) = (1.0, 1.5);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if lateral(mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let mu = 0.5 * (lo + hi);
    let j = lam * mu * mu;
    let sigma = rubber.g * j.powf(-5.0 / 3.0) * (lam * lam - mu * mu);
    let n = stiff_cords().stiffness() * (lam * lam - 1.0) / 2.0;
    let expect = sigma * mu * mu * w * hgt + n * lam * w;
    eprintln!("compressed rebar block: reaction {force:.6} N, closed form {expect:.6} N");
    assert!(
        (force - expect).abs() <= 1e-6 * expect.abs(),
        "{force} vs {expect}"
    );
    // the stabilised tangent fails this increment (and cuts back) or needs more iterations
    match compressed_rebar_block(Tangent::AutoStabilised, shortening) {
        Err(_) => {}
        Ok((_, r)) => assert!(
            r.increments > 1 || r.iterations > rep.iterations,
            "the stabilised tangent did as well: {r:?}"
        ),
    }
}
