//! Inertia of steady rolling in the axle frame (steady-state transport).
//!
//! A material point's velocity is v = omega dx/dphi and its acceleration a = omega^2
//! d^2x/dphi^2, phi the angle of the rigid rotation along the streamline (the derivative at
//! fixed (r, y) of the reference configuration). Integrating the inertia term by parts along the
//! closed streamline gives the element force and its (symmetric, negative semi-definite) tangent
//!
//! f_ai = - sum_gp rho0 omega^2 (dx_i/dphi) (dN_a/dphi) w0,     (N)
//! K_ai,bj = - delta_ij sum_gp rho0 omega^2 (dN_a/dphi) (dN_b/dphi) w0,     (N/m)
//!
//! with dN_a/dphi = grad_X N_a . t(X), t(X) = e_y x X = (X_z, 0, -X_x) the tangent of the circle
//! through the Gauss point, x = X + u, and w0 the Gauss weight times det(dX/dxi). The part of
//! dx/dphi in X is the centripetal load; the part in u softens the stiffness with omega^2 (the
//! standing-wave speed is where the tangent loses definiteness). Residual convention
//! R = f_int + f_inertia - f_ext.

use roadgrip_fem::shape::{gradients, Reference};

/// Tangent of the circle about the axle (the y axis) through `x`: e_y x x, m/rad.
#[inline]
pub fn circle_tangent(x: &[f64; 3]) -> [f64; 3] {
    [x[2], 0.0, -x[0]]
}

/// Inertia force `f` (3N) and, if asked, tangent `k` (3N x 3N, row-major) of one element of
/// density `rho` (kg/m^3) spinning at `omega` (rad/s), reference nodes `x0` and displacements
/// `u` (m). Returns the element's kinetic energy 1/2 sum rho |v|^2 w0 (J). `None` if the
/// reference element is degenerate.
pub fn inertia_element<E: Reference<N, 3>, const N: usize>(
    rho: f64,
    omega: f64,
    x0: &[[f64; 3]; N],
    u: &[[f64; 3]; N],
    f: &mut [f64],
    k: Option<&mut [f64]>,
) -> Option<f64> {
    f.iter_mut().for_each(|v| *v = 0.0);
    let mut k = k;
    if let Some(k) = k.as_deref_mut() {
        k.iter_mut().for_each(|v| *v = 0.0);
    }
    let n3 = 3 * N;
    let w2 = rho * omega * omega;
    let mut kinetic = 0.0;
    for (xi, w) in E::gauss() {
        let s = E::eval(xi);
        let (det0, g0) = gradients(&s.dn, x0)?;
        let w0 = w * det0;
        let mut xg = [0.0; 3];
        for a in 0..N {
            for i in 0..3 {
                xg[i] += s.n[a] * x0[a][i];
            }
        }
        let t = circle_tangent(&xg);
        let mut dn = [0.0; N];
        for a in 0..N {
            dn[a] = g0[a][0] * t[0] + g0[a][1] * t[1] + g0[a][2] * t[2];
        }
        // dx/dphi = t + sum_a u_a dN_a/dphi (sum_a X_a dN_a/dphi = t exactly)
        let mut dx = t;
        for a in 0..N {
            for i in 0..3 {
                dx[i] += u[a][i] * dn[a];
            }
        }
        kinetic += 0.5 * w2 * (dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2]) * w0;
        for a in 0..N {
            for i in 0..3 {
                f[3 * a + i] -= w2 * dx[i] * dn[a] * w0;
            }
        }
        if let Some(k) = k.as_deref_mut() {
            for a in 0..N {
                for b in 0..N {
                    let v = -w2 * dn[a] * dn[b] * w0;
                    for i in 0..3 {
                        k[(3 * a + i) * n3 + 3 * b + i] += v;
                    }
                }
            }
        }
    }
    Some(kinetic)
}

#[cfg(test)]
mod tests {
    use super::*;
    use roadgrip_fem::shape::Hex8;

    fn segment() -> [[f64; 3]; 8] {
        // a hex of a ring at r = 0.3 m between theta = 0.1 and 0.15 rad
        let mut x = [[0.0; 3]; 8];
        let sec = [[0.30, -0.01], [0.32, -0.01], [0.32, 0.01], [0.30, 0.01]];
        for (plane, t) in [0.1f64, 0.15].iter().enumerate() {
            let (s, c) = t.sin_cos();
            for a in 0..4 {
                x[4 * plane + a] = [sec[a][0] * s, sec[a][1], -sec[a][0] * c];
            }
        }
        x
    }

    #[test]
    fn test_inertia_tangent_matches_finite_differences_of_the_force() {
        let x0 = segment();
        let u: [[f64; 3]; 8] = std::array::from_fn(|a| {
            let s = a as f64;
            [
                1e-3 * (1.3 * s).sin(),
                2e-3 * s.cos(),
                -1e-3 * (0.4 * s).sin(),
            ]
        });
        let (rho, omega) = (1100.0, 60.0);
        let mut f = [0.0; 24];
        let mut k = [0.0; 576];
        inertia_element::<Hex8, 8>(rho, omega, &x0, &u, &mut f, Some(&mut k)).unwrap();
        let scale = k.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let h = 1e-7;
        for b in 0..8 {
            for j in 0..3 {
                let (mut up, mut um) = (u, u);
                up[b][j] += h;
                um[b][j] -= h;
                let (mut fp, mut fm) = ([0.0; 24], [0.0; 24]);
                let ep = inertia_element::<Hex8, 8>(rho, omega, &x0, &up, &mut fp, None).unwrap();
                let em = inertia_element::<Hex8, 8>(rho, omega, &x0, &um, &mut fm, None).unwrap();
                // the force is minus the gradient of the kinetic energy (a softening)
                let de = (ep - em) / (2.0 * h);
                assert!(
                    (de + f[3 * b + j]).abs() < 1e-6 * scale,
                    "{de} {}",
                    f[3 * b + j]
                );
                for r in 0..24 {
                    let fd = (fp[r] - fm[r]) / (2.0 * h);
                    assert!((fd - k[r * 24 + 3 * b + j]).abs() < 1e-8 * scale);
                }
            }
        }
    }

    #[test]
    fn test_centrifugal_work_on_a_radial_expansion_is_eps_i_omega2() {
        // Undeformed and spinning: the virtual work of the inertia force on a radial expansion
        // u = eps X_perp is - rho omega^2 integral t . d(eps X_perp)/dphi = - eps I omega^2,
        // I = integral rho (X_x^2 + X_z^2) dV the element's moment of inertia about the axle:
        // in R = f_int + f_inertia - f_ext it acts as the outward (centrifugal) load. Each
        // element's nodal forces add up to zero (sum_a dN_a/dphi = 0): the integration by parts
        // moves the load between neighbours, and it is a net load only around a closed ring.
        let x0 = segment();
        let (rho, omega, eps) = (1000.0, 50.0, 1e-3);
        let mut f = [0.0; 24];
        inertia_element::<Hex8, 8>(rho, omega, &x0, &[[0.0; 3]; 8], &mut f, None).unwrap();
        let mut inertia_moment = 0.0;
        for (xi, w) in Hex8::gauss() {
            let s = Hex8::eval(xi);
            let (det0, _) = gradients(&s.dn, &x0).unwrap();
            let xg: [f64; 3] =
                std::array::from_fn(|i| (0..8).map(|a| s.n[a] * x0[a][i]).sum::<f64>());
            inertia_moment += rho * w * det0 * (xg[0] * xg[0] + xg[2] * xg[2]);
        }
        let work: f64 = (0..8)
            .map(|a| f[3 * a] * eps * x0[a][0] + f[3 * a + 2] * eps * x0[a][2])
            .sum();
        let expect = -eps * inertia_moment * omega * omega;
        assert!(
            (work - expect).abs() < 1e-10 * expect.abs(),
            "{work} vs {expect}"
        );
        for i in 0..3 {
            let sum: f64 = (0..8).map(|a| f[3 * a + i]).sum();
            assert!(
                sum.abs() < 1e-12 * inertia_moment * omega * omega,
                "{i}: {sum}"
            );
        }
    }
}
