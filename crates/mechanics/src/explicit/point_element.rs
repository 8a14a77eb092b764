//! The one-point hexahedron of the explicit solver (Flanagan & Belytschko, IJNME 17 (1981)),
//! total Lagrangian, with stiffness hourglass control; a wedge is the hexahedron with its
//! third and seventh nodes repeated (nodes [0, 1, 2, 2, 3, 4, 5, 5]).
//!
//! Reference data, formed once per element: the mean gradient operator
//! B_aI = (1/V0) int_V0 dN_a/dX_I dV (so that sum_a B_aI X_aJ = delta_IJ and F = sum_a x_a B_a
//! is the element's mean deformation gradient), the volume V0, and the four hourglass vectors
//! gamma^m_a = h^m_a - (sum_b h^m_b X_bI) B_aI, with h^m the products xi eta, eta zeta,
//! zeta xi, xi eta zeta of the nodes' reference signs. gamma^m is orthogonal to every linear
//! field, so a rigid motion or a homogeneous strain has no hourglass part, and the hourglass
//! generalised displacements q^m = sum_a gamma^m_a u_a rotate with the body.
//!
//! Forces: with the first Piola-Kirchhoff stress P = F S at the centre,
//!
//! f_a = V0 P B_a + k_hg sum_m gamma^m_a q^m,   E_hg = k_hg / 2 sum_m |q^m|^2,
//!
//! evaluated without forming gamma: with the moments H^m = sum_b h^m_b X_b (stored) and
//! sum_a x_a (x) B_a = F, q^m = sum_a h^m_a x_a - F H^m (the current positions serve as well as
//! the displacements, gamma^m being orthogonal to X), and with M = sum_m q^m (x) H^m,
//! f_a = (V0 P - k_hg M) B_a + k_hg sum_m h^m_a q^m: one product with B for both parts.
//!
//! k_hg = c_hg G V0 sum_a |B_a|^2 / 8 (N/m), G the shear modulus the time step is made for
//! (the glassy one of a Prony series), c_hg the hourglass coefficient (0.05 by default; the
//! hourglass energy is reported with every run).

use roadgrip_fem::shape::{Hex8, Reference};

/// The hexahedron's node slots of a wedge's six nodes (the repeated ones collapse an edge).
pub const WEDGE_SLOTS: [usize; 8] = [0, 1, 2, 2, 3, 4, 5, 5];

/// The hourglass base vectors h^m_a: xi eta, eta zeta, zeta xi, xi eta zeta of the nodes.
const H: [[f64; 8]; 4] = [
    [1.0, -1.0, 1.0, -1.0, 1.0, -1.0, 1.0, -1.0],
    [1.0, 1.0, -1.0, -1.0, -1.0, -1.0, 1.0, 1.0],
    [1.0, -1.0, -1.0, 1.0, -1.0, 1.0, 1.0, -1.0],
    [-1.0, 1.0, -1.0, 1.0, 1.0, -1.0, 1.0, -1.0],
];

/// The reference data of one element.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointGeometry {
    /// Mean gradient operator B_aI, 1/m.
    pub b: [[f64; 3]; 8],
    /// Moments H^m = sum_b h^m_b X_b of the hourglass base vectors, m.
    pub moments: [[f64; 3]; 4],
    /// Reference volume, m^3.
    pub volume: f64,
}

/// A reference element with a non-positive Jacobian somewhere inside.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("the element is inverted or degenerate (det J = {0:.3e} at a Gauss point)")]
pub struct Degenerate(pub f64);

impl PointGeometry {
    /// The data of the hexahedron with reference nodes `x0` (m), integrated with the 2x2x2
    /// rule (exact for B and V0 of a trilinear map).
    pub fn new(x0: &[[f64; 3]; 8]) -> Result<Self, Degenerate> {
        let mut b = [[0.0; 3]; 8];
        let mut volume = 0.0;
        for (xi, w) in Hex8::gauss() {
            let s = Hex8::eval(xi);
            let j = roadgrip_fem::shape::jacobian(&s.dn, x0);
            let (det, inv) = roadgrip_fem::shape::det_inv(&j);
            let inv = match inv {
                Some(inv) if det > 0.0 => inv,
                _ => return Err(Degenerate(det)),
            };
            for a in 0..8 {
                for i in 0..3 {
                    let d: f64 = (0..3).map(|r| s.dn[a][r] * inv[r][i]).sum();
                    b[a][i] += d * det * w;
                }
            }
            volume += det * w;
        }
        for row in &mut b {
            for v in row.iter_mut() {
                *v /= volume;
            }
        }
        let moments = H.map(|h| std::array::from_fn(|i| (0..8).map(|a| h[a] * x0[a][i]).sum()));
        Ok(PointGeometry { b, moments, volume })
    }

    /// The hourglass vectors gamma^m_a = h^m_a - H^m . B_a (-).
    pub fn gamma(&self) -> [[f64; 8]; 4] {
        std::array::from_fn(|m| {
            std::array::from_fn(|a| {
                H[m][a]
                    - (0..3)
                        .map(|i| self.moments[m][i] * self.b[a][i])
                        .sum::<f64>()
            })
        })
    }

    /// sum_a |B_a|^2, 1/m^2.
    pub fn b_norm2(&self) -> f64 {
        self.b.iter().flatten().map(|v| v * v).sum()
    }

    /// The hourglass stiffness k_hg = c_hg G V0 sum_a |B_a|^2 / 8 for shear modulus `g` (Pa),
    /// N/m.
    pub fn hourglass_stiffness(&self, c_hg: f64, g: f64) -> f64 {
        c_hg * g * self.volume * self.b_norm2() / 8.0
    }

    /// The mean deformation gradient F = sum_a x_a B_a of current nodes `x`.
    #[inline]
    pub fn deformation(&self, x: &[[f64; 3]; 8]) -> [[f64; 3]; 3] {
        let mut f = [[0.0; 3]; 3];
        for a in 0..8 {
            for i in 0..3 {
                for j in 0..3 {
                    f[i][j] += x[a][i] * self.b[a][j];
                }
            }
        }
        f
    }

    /// Nodal forces of the stress `p` (first Piola-Kirchhoff, Pa, at the deformation `f` of
    /// the nodes `x`, m) and the hourglass stiffness `k_hg` (N/m), into `out` (8 x 3, N);
    /// returns the hourglass energy, J.
    #[inline]
    pub fn forces(
        &self,
        p: &[[f64; 3]; 3],
        f: &[[f64; 3]; 3],
        k_hg: f64,
        x: &[[f64; 3]; 8],
        out: &mut [[f64; 3]; 8],
    ) -> f64 {
        let mut q = [[0.0; 3]; 4];
        let mut energy = 0.0;
        for m in 0..4 {
            let hm = &self.moments[m];
            for i in 0..3 {
                let mut s = 0.0;
                for a in 0..8 {
                    s += H[m][a] * x[a][i];
                }
                q[m][i] = s - (f[i][0] * hm[0] + f[i][1] * hm[1] + f[i][2] * hm[2]);
                energy += q[m][i] * q[m][i];
            }
        }
        let v = self.volume;
        let mut pk = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                let mut mij = 0.0;
                for m in 0..4 {
                    mij += q[m][i] * self.moments[m][j];
                }
                pk[i][j] = v * p[i][j] - k_hg * mij;
            }
        }
        for a in 0..8 {
            let b = &self.b[a];
            for i in 0..3 {
                let mut hq = 0.0;
                for m in 0..4 {
                    hq += H[m][a] * q[m][i];
                }
                out[a][i] = pk[i][0] * b[0] + pk[i][1] * b[1] + pk[i][2] * b[2] + k_hg * hq;
            }
        }
        0.5 * k_hg * energy
    }

    /// The element's linear stiffness at the reference state for Lame constants `lambda`,
    /// `mu` (Pa) and hourglass stiffness `k_hg`: K_ai,bj = V0 (lambda B_ai B_bj + mu (B_a.B_b
    /// delta_ij + B_aj B_bi)) + k_hg delta_ij sum_m gamma^m_a gamma^m_b, written as its row
    /// sums of absolute values per node slot and component (the Gershgorin radii the stable
    /// time step is bounded by), N/m.
    pub fn stiffness_row_sums(&self, lambda: f64, mu: f64, k_hg: f64) -> [[f64; 3]; 8] {
        let v = self.volume;
        let gamma = self.gamma();
        let mut out = [[0.0; 3]; 8];
        for a in 0..8 {
            for i in 0..3 {
                let mut sum = 0.0;
                for b in 0..8 {
                    let bab: f64 = (0..3).map(|l| self.b[a][l] * self.b[b][l]).sum();
                    let hg: f64 = (0..4).map(|m| gamma[m][a] * gamma[m][b]).sum();
                    for j in 0..3 {
                        let mut k = v
                            * (lambda * self.b[a][i] * self.b[b][j]
                                + mu * self.b[a][j] * self.b[b][i]);
                        if i == j {
                            k += v * mu * bab + k_hg * hg;
                        }
                        sum += k.abs();
                    }
                }
                out[a][i] = sum;
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Signs of the eight nodes in the reference cube (Abaqus C3D8 order).
    fn signs() -> [[f64; 3]; 8] {
        *Hex8::nodes()
    }

    fn brick() -> [[f64; 3]; 8] {
        std::array::from_fn(|a| {
            [
                0.5 * (1.0 + signs()[a][0]) * 0.02 + 0.001 * signs()[a][1] * signs()[a][2],
                0.5 * (1.0 + signs()[a][1]) * 0.01,
                0.5 * (1.0 + signs()[a][2]) * 0.005 + 0.0005 * signs()[a][0],
            ]
        })
    }

    #[test]
    fn test_mean_gradient_reproduces_linear_fields_and_volume() {
        let x0 = brick();
        let g = PointGeometry::new(&x0).unwrap();
        // sum_a B_aI X_aJ = delta_IJ
        for i in 0..3 {
            for j in 0..3 {
                let s: f64 = (0..8).map(|a| g.b[a][i] * x0[a][j]).sum();
                assert!((s - f64::from(i == j)).abs() < 1e-12, "{i}{j}: {s}");
            }
        }
        // a distorted brick of 20 x 10 x 5 mm keeps its volume (the skew is volume-neutral)
        assert!((g.volume - 1e-6).abs() < 1e-15, "{}", g.volume);
        // hourglass vectors are orthogonal to every linear field, and the base vectors are
        // the sign products of the nodes
        let a = [[0.3, -0.1, 0.2], [0.05, 0.4, -0.3], [0.1, 0.2, 0.15]];
        let gamma = g.gamma();
        for m in 0..4 {
            for i in 0..3 {
                let q: f64 = (0..8)
                    .map(|n| gamma[m][n] * (0..3).map(|j| a[i][j] * x0[n][j]).sum::<f64>())
                    .sum();
                assert!(q.abs() < 1e-15, "mode {m}: {q}");
            }
        }
        for a in 0..8 {
            let s = signs()[a];
            assert_eq!(
                [H[0][a], H[1][a], H[2][a], H[3][a]],
                [s[0] * s[1], s[1] * s[2], s[2] * s[0], s[0] * s[1] * s[2]]
            );
        }
    }

    #[test]
    fn test_uniform_stress_gives_balanced_forces_and_rigid_rotation_no_hourglass() {
        let x0 = brick();
        let g = PointGeometry::new(&x0).unwrap();
        // a rigid rotation of 60 deg about y: F = R, no hourglass energy
        let (s, c) = 60f64.to_radians().sin_cos();
        let r = [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]];
        let x: [[f64; 3]; 8] = std::array::from_fn(|a| {
            std::array::from_fn(|i| (0..3).map(|j| r[i][j] * x0[a][j]).sum())
        });
        let f = g.deformation(&x);
        for i in 0..3 {
            for j in 0..3 {
                assert!((f[i][j] - r[i][j]).abs() < 1e-12);
            }
        }
        let mut forces = [[0.0; 3]; 8];
        let p = [[1e5, 2e4, 0.0], [2e4, -3e4, 1e4], [0.0, 1e4, 5e4]];
        let e = g.forces(&p, &f, 1e6, &x, &mut forces);
        assert!(e < 1e-20, "hourglass energy of a rigid rotation: {e}");
        for i in 0..3 {
            let sum: f64 = forces.iter().map(|f| f[i]).sum();
            assert!(sum.abs() < 1e-9, "component {i}: {sum}");
        }
    }

    #[test]
    fn test_hourglass_forces_are_k_gamma_q_and_the_gradient_of_their_energy() {
        let x0 = brick();
        let g = PointGeometry::new(&x0).unwrap();
        let gamma = g.gamma();
        // a deformation with hourglass content: a linear field plus h^1 and h^4 patterns
        let x: [[f64; 3]; 8] = std::array::from_fn(|a| {
            let hm = [H[0][a], H[3][a]];
            [
                x0[a][0] * 1.01 + 2e-5 * hm[0],
                x0[a][1] + 0.02 * x0[a][2] - 1e-5 * hm[1],
                x0[a][2] * 0.99 + 3e-5 * hm[0] * hm[1],
            ]
        });
        let f = g.deformation(&x);
        let zero = [[0.0; 3]; 3];
        let k = 2.5e4;
        let mut forces = [[0.0; 3]; 8];
        let e = g.forces(&zero, &f, k, &x, &mut forces);
        // direct form with gamma and u = x - X
        let mut e_direct = 0.0;
        let mut f_direct = [[0.0; 3]; 8];
        for m in 0..4 {
            let q: [f64; 3] =
                std::array::from_fn(|i| (0..8).map(|a| gamma[m][a] * (x[a][i] - x0[a][i])).sum());
            e_direct += 0.5 * k * (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
            for a in 0..8 {
                for i in 0..3 {
                    f_direct[a][i] += k * gamma[m][a] * q[i];
                }
            }
        }
        assert!((e - e_direct).abs() < 1e-12 * e_direct, "{e} vs {e_direct}");
        for a in 0..8 {
            for i in 0..3 {
                assert!((forces[a][i] - f_direct[a][i]).abs() < 1e-9 * k * 1e-4);
            }
        }
    }
}
