//! Total-Lagrangian finite-strain hex8 and wedge6 elements for nearly incompressible rubber,
//! locking-free by mean dilatation (Nagtegaal, Parks and Rice; Simo, Taylor and Pister).
//!
//! The element energy is the decoupled neo-Hookean energy with the volumetric part evaluated
//! at the element's mean dilatation J_bar = v / V0 (current over reference volume):
//!
//! Pi_e = sum_gp G/2 (I1_bar - 3) w0 + V0 U(J_bar),  U(J) = K/2 (J - 1)^2,
//!
//! which is the F-bar energy W(F_bar), F_bar = (J_bar / J)^(1/3) F, of a decoupled material.
//! Its gradient and Hessian are exact (symmetric tangent):
//!
//! f_ai = sum_gp tau_ij dN_a/dx_j w0 + p dv/dx_ai,   p = U'(J_bar) = K (J_bar - 1),
//! dv/dx_ai = sum_gp J dN_a/dx_i w0,
//! K_ai,bj = sum_gp [ dN_a/dx_k c_ikjl dN_b/dx_l + delta_ij dN_a/dx_k tau_kl dN_b/dx_l ] w0
//!           + K / V0 dv/dx_ai dv/dx_bj + p sum_gp J (dN_a/dx_i dN_b/dx_j - dN_a/dx_j dN_b/dx_i) w0,
//!
//! with tau = mu_bar dev(b) the isochoric Kirchhoff stress (mu_bar = G J^(-2/3), b = F F^T),
//! c = 2/3 mu_bar tr(b) (I_sym - 1/3 1 x 1) - 2/3 (tau x 1 + 1 x tau) its spatial tangent, and
//! w0 = Gauss weight x det(dX/dxi). Cauchy stress sigma = tau / J + p 1 (Pa).
//!
//! [`solid_element_with`] takes the isochoric part from any [`Constitutive`] law with
//! Gauss-point history: tau in the force and the geometric term is the law's total isochoric
//! Kirchhoff stress, and c is built from the law's (mu_alg, tau_alg) in the same structured
//! form, the tangent of its update. For an inelastic law the energy summed is the law's
//! incremental potential, so f is still its gradient.
//!
//! [`Volumetric::PerPoint`] evaluates U at every Gauss point instead (the plain, fully
//! integrated element, as CalculiX's C3D8 and C3D6): f_ai gains sum_gp p_q J_q dN_a/dx_i w0 with
//! p_q = K (J_q - 1), and K_ai,bj gains sum_gp [K J_q^2 dN_a/dx_i dN_b/dx_j + p_q J_q (dN_a/dx_i
//! dN_b/dx_j - dN_a/dx_j dN_b/dx_i)] w0. It locks for nearly incompressible rubber; it is the
//! like-for-like partner of ccx's C3D8 in the cross-checks.

use super::tensor::{det3, inv3, M3};
use crate::material::{Constitutive, History, NeoHooke};
use crate::shape::{gradients, Reference};

/// Element result: mean Cauchy stress and mean dilatation.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ElementStress {
    /// Volume-averaged Cauchy stress [xx, yy, zz, xy, yz, xz], Pa.
    pub cauchy: [f64; 6],
    /// Mean dilatation v / V0.
    pub j_bar: f64,
    /// Strain energy of the element, J (for an inelastic law: the step's incremental
    /// potential, up to a constant).
    pub energy: f64,
    /// Dissipation rate of the element after the update, sum_gp D w0 (W): the dashpot rate of
    /// the viscoelastic rubber, zero for neo-Hooke.
    pub dissipation_w: f64,
}

/// An element turned inside out (det F <= 0 or a non-positive reference Jacobian).
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("inverted element (det F <= 0 at a Gauss point, or J_bar <= 0)")]
pub struct Inverted;

/// Where the volumetric energy U(J) is evaluated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Volumetric {
    /// Once per element at the mean dilatation J_bar (locking-free; the default).
    #[default]
    MeanDilatation,
    /// At every Gauss point (fully integrated; locks as J -> 1 is enforced pointwise).
    PerPoint,
}

const MAX_GP: usize = 8;

/// Internal force `f` (3N) and, if asked, the tangent `k` (3N x 3N row-major) of a neo-Hookean
/// solid element with reference nodes `x0` and nodal displacements `u` (m), its volumetric
/// energy evaluated as `vol` says: [`solid_element_with`] for the law without history.
/// Forces in N, stiffness N/m.
pub fn solid_element<E: Reference<N, 3>, const N: usize>(
    mat: &NeoHooke,
    vol: Volumetric,
    x0: &[[f64; 3]; N],
    u: &[[f64; 3]; N],
    f: &mut [f64],
    k: Option<&mut [f64]>,
) -> Result<ElementStress, Inverted> {
    solid_element_with::<E, N, NeoHooke>(mat, vol, x0, u, History::none(), f, k)
}

/// Internal force `f` (3N) and, if asked, the tangent `k` (3N x 3N row-major) of a solid
/// element of the law `mat` with reference nodes `x0` and nodal displacements `u` (m), its
/// volumetric energy evaluated as `vol` says. F = I + sum_a u_a x dN_a/dX is formed from the
/// displacements, which keeps small strains free of the round-off of x0 + u. The law updates
/// every Gauss point from `hist.prev` into `hist.next` (n_gp x `mat.history_len()` values,
/// [`crate::material::history`]); the tangent is the tangent of that update, history at the
/// start of the step held fixed. Forces in N, stiffness N/m.
pub fn solid_element_with<E: Reference<N, 3>, const N: usize, M: Constitutive>(
    mat: &M,
    vol: Volumetric,
    x0: &[[f64; 3]; N],
    u: &[[f64; 3]; N],
    hist: History<'_>,
    f: &mut [f64],
    k: Option<&mut [f64]>,
) -> Result<ElementStress, Inverted> {
    let gauss = E::gauss();
    assert!(gauss.len() <= MAX_GP);
    let ng = gauss.len();
    let hl = mat.history_len();
    assert!(
        hist.prev.len() == ng * hl && hist.next.len() == ng * hl,
        "element history: {} and {} values for {ng} points of {hl}",
        hist.prev.len(),
        hist.next.len()
    );
    let kb = mat.bulk_modulus();
    // Spatial gradients dN/dx, F, det F and w0 at every Gauss point.
    let mut gx = [[[0.0f64; 3]; N]; MAX_GP];
    let mut jac = [0.0f64; MAX_GP];
    let mut w0 = [0.0f64; MAX_GP];
    let mut fmat = [[[0.0f64; 3]; 3]; MAX_GP];
    let mut v0 = 0.0;
    let mut v = 0.0;
    for (q, (xi, w)) in gauss.iter().enumerate() {
        let s = E::eval(xi);
        let (det0, g0) = gradients(&s.dn, x0).ok_or(Inverted)?;
        let mut fm: M3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        for a in 0..N {
            for i in 0..3 {
                for j in 0..3 {
                    fm[i][j] += u[a][i] * g0[a][j];
                }
            }
        }
        let jf = det3(&fm);
        if jf <= 0.0 || !jf.is_finite() {
            return Err(Inverted);
        }
        let fi = inv3(&fm, jf);
        for a in 0..N {
            for i in 0..3 {
                gx[q][a][i] = (0..3).map(|kk| g0[a][kk] * fi[kk][i]).sum();
            }
        }
        fmat[q] = fm;
        jac[q] = jf;
        w0[q] = w * det0;
        v0 += w0[q];
        v += jf * w0[q];
    }
    let j_bar = v / v0;
    if j_bar <= 0.0 {
        return Err(Inverted);
    }
    let p = kb * (j_bar - 1.0);
    f.iter_mut().for_each(|x| *x = 0.0);
    // dv/dx (mean dilatation) and the volumetric force sum_gp p_q J_q dN/dx w0
    let mut gv = [[0.0f64; 3]; N];
    let mut fv = [[0.0f64; 3]; N];
    let mut sigma = [[0.0f64; 3]; 3];
    let mut pv = 0.0; // sum_gp p_q J_q w0: the mean pressure times v
    let mut energy = match vol {
        Volumetric::MeanDilatation => v0 * 0.5 * kb * (j_bar - 1.0).powi(2),
        Volumetric::PerPoint => 0.0,
    };
    let mut dissipation_w = 0.0;
    let mut k = k;
    if let Some(k) = k.as_deref_mut() {
        k.iter_mut().for_each(|x| *x = 0.0);
    }
    let n3 = 3 * N;
    for q in 0..ng {
        let jf = jac[q];
        let pq = match vol {
            Volumetric::MeanDilatation => p,
            Volumetric::PerPoint => {
                energy += 0.5 * kb * (jf - 1.0).powi(2) * w0[q];
                kb * (jf - 1.0)
            }
        };
        pv += pq * jf * w0[q];
        // the per-point rank-one term K J^2 (mean dilatation adds K / V0 dv dv after the loop)
        let kj2 = match vol {
            Volumetric::MeanDilatation => 0.0,
            Volumetric::PerPoint => kb * jf * jf,
        };
        let r = mat.update(
            q,
            &fmat[q],
            &hist.prev[q * hl..(q + 1) * hl],
            &mut hist.next[q * hl..(q + 1) * hl],
        );
        let tau = &r.tau;
        energy += r.energy * w0[q];
        dissipation_w += mat.dissipation_rate(&hist.next[q * hl..(q + 1) * hl]) * w0[q];
        let g = &gx[q];
        let w = w0[q];
        for i in 0..3 {
            for j in 0..3 {
                sigma[i][j] += tau[i][j] * w; // Kirchhoff over V0 = Cauchy over v
            }
        }
        let mut tg = [[0.0f64; 3]; N]; // tau . grad N_a (force and geometric stiffness)
        for a in 0..N {
            for i in 0..3 {
                tg[a][i] = (0..3).map(|j| tau[i][j] * g[a][j]).sum();
                f[3 * a + i] += tg[a][i] * w;
                gv[a][i] += jf * g[a][i] * w;
                fv[a][i] += pq * jf * g[a][i] * w;
            }
        }
        if let Some(k) = k.as_deref_mut() {
            let c1 = 2.0 / 3.0 * r.mu_alg * r.tr_b;
            let c2 = 2.0 / 3.0;
            let mut ta = [[0.0f64; 3]; N]; // tau_alg . grad N_a (material stiffness)
            for a in 0..N {
                for i in 0..3 {
                    ta[a][i] = (0..3).map(|j| r.tau_alg[i][j] * g[a][j]).sum();
                }
            }
            for a in 0..N {
                for bb in 0..N {
                    let ga = &g[a];
                    let gb = &g[bb];
                    let gab = ga[0] * gb[0] + ga[1] * gb[1] + ga[2] * gb[2];
                    let geo = ga[0] * tg[bb][0] + ga[1] * tg[bb][1] + ga[2] * tg[bb][2];
                    for i in 0..3 {
                        for j in 0..3 {
                            let mut v = c1
                                * (0.5 * gb[i] * ga[j] - gb[j] * ga[i] / 3.0
                                    + if i == j { 0.5 * gab } else { 0.0 })
                                - c2 * (ta[a][i] * gb[j] + ga[i] * ta[bb][j]);
                            if i == j {
                                v += geo;
                            }
                            // volumetric geometric term p J (ga_i gb_j - ga_j gb_i)
                            v += pq * jf * (ga[i] * gb[j] - ga[j] * gb[i]) + kj2 * ga[i] * gb[j];
                            k[(3 * a + i) * n3 + 3 * bb + j] += v * w;
                        }
                    }
                }
            }
        }
    }
    for a in 0..N {
        for i in 0..3 {
            f[3 * a + i] += fv[a][i];
        }
    }
    if let (Some(k), Volumetric::MeanDilatation) = (k, vol) {
        let kv = kb / v0;
        for a in 0..N {
            for i in 0..3 {
                for bb in 0..N {
                    for j in 0..3 {
                        k[(3 * a + i) * n3 + 3 * bb + j] += kv * gv[a][i] * gv[bb][j];
                    }
                }
            }
        }
    }
    let mut cauchy = [0.0; 6];
    for (c, (i, j)) in [(0, 0), (1, 1), (2, 2), (0, 1), (1, 2), (0, 2)]
        .iter()
        .enumerate()
    {
        cauchy[c] = (sigma[*i][*j] + if i == j { pv } else { 0.0 }) / v;
    }
    Ok(ElementStress {
        cauchy,
        j_bar,
        energy,
        dissipation_w,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shape::Hex8;

    // The tangents of this kernel (neo-Hooke and the viscoelastic rubber, hex8 and wedge6)
    // are checked against finite differences in `crates/fem/tests/viscoelastic_element.rs`.

    /// A distorted hex8 (positive Jacobian everywhere).
    fn distorted_hex() -> [[f64; 3]; 8] {
        [
            [0.0, 0.0, 0.0],
            [1.1, 0.05, -0.02],
            [1.0, 0.9, 0.1],
            [-0.1, 1.05, 0.0],
            [0.05, -0.03, 1.0],
            [1.0, 0.1, 1.2],
            [1.15, 1.0, 0.95],
            [0.0, 0.95, 1.1],
        ]
    }

    #[test]
    fn test_large_rigid_rotation_gives_zero_stress_and_force() {
        let x0 = distorted_hex();
        // 70 degrees about an oblique axis plus a translation
        let (axis, ang) = ([1.0f64, 2.0, -0.5], 70f64.to_radians());
        let nrm = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
        let u = axis.map(|c| c / nrm);
        let (s, c) = ang.sin_cos();
        let r = [
            [
                c + u[0] * u[0] * (1.0 - c),
                u[0] * u[1] * (1.0 - c) - u[2] * s,
                u[0] * u[2] * (1.0 - c) + u[1] * s,
            ],
            [
                u[1] * u[0] * (1.0 - c) + u[2] * s,
                c + u[1] * u[1] * (1.0 - c),
                u[1] * u[2] * (1.0 - c) - u[0] * s,
            ],
            [
                u[2] * u[0] * (1.0 - c) - u[1] * s,
                u[2] * u[1] * (1.0 - c) + u[0] * s,
                c + u[2] * u[2] * (1.0 - c),
            ],
        ];
        let x = x0.map(|p| {
            let mut q = [0.3, -1.0, 2.0];
            for i in 0..3 {
                for j in 0..3 {
                    q[i] += r[i][j] * p[j];
                }
            }
            q
        });
        let mat = NeoHooke { g: 1.0e6, k: 1.0e9 };
        let mut f = vec![0.0; 24];
        let u: [[f64; 3]; 8] = std::array::from_fn(|a| std::array::from_fn(|i| x[a][i] - x0[a][i]));
        for vol in [Volumetric::MeanDilatation, Volumetric::PerPoint] {
            let st = solid_element::<Hex8, 8>(&mat, vol, &x0, &u, &mut f, None).unwrap();
            // stresses relative to G: zero to round-off
            assert!(
                st.cauchy.iter().all(|s| s.abs() < 1e-6 * mat.g),
                "{vol:?}: {:?}",
                st.cauchy
            );
            assert!(f.iter().all(|v| v.abs() < 1e-6 * mat.g), "{vol:?}: {f:?}");
            assert!((st.j_bar - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn test_inverted_element_is_refused() {
        let x0 = distorted_hex();
        let mut x = [[0.0; 3]; 8];
        x[6] = [-1.05, -0.9, -0.85]; // node 7 pushed through the element
        x[5] = [-1.0, -0.1, -1.7];
        let mut f = vec![0.0; 24];
        let mat = NeoHooke { g: 1.0, k: 10.0 };
        assert_eq!(
            solid_element::<Hex8, 8>(&mat, Volumetric::MeanDilatation, &x0, &x, &mut f, None),
            Err(Inverted)
        );
    }
}
