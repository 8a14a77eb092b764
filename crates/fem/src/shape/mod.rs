//! Reference elements: shape functions N_a(xi), their derivatives dN_a/dxi and Gauss rules, and
//! the isoparametric map to physical coordinates (Jacobian, its determinant, dN_a/dx).
//!
//! Node orderings follow Abaqus/CalculiX (C3D8, C3D6, CAX4, CAX3): the Jacobian is positive when
//! the nodes are ordered as in those element libraries.

pub mod hex8;
pub mod quad4;
pub mod tri3;
pub mod wedge6;

pub use hex8::Hex8;
pub use quad4::Quad4;
pub use tri3::Tri3;
pub use wedge6::Wedge6;

/// Shape function values and reference derivatives at one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShapeEval<const N: usize, const D: usize> {
    /// N_a(xi)
    pub n: [f64; N],
    /// dN_a / dxi_j
    pub dn: [[f64; D]; N],
}

/// A reference element with N nodes in D dimensions.
pub trait Reference<const N: usize, const D: usize> {
    /// Shape functions and their derivatives at reference point `xi`.
    fn eval(xi: &[f64; D]) -> ShapeEval<N, D>;
    /// The Gauss rule that integrates the element's stiffness exactly on an affine element:
    /// (point, weight); weights sum to the reference volume.
    fn gauss() -> &'static [([f64; D], f64)];
    /// Reference coordinates of the nodes.
    fn nodes() -> &'static [[f64; D]; N];
}

/// Jacobian J_ij = sum_a x_a,i dN_a/dxi_j of the map from reference to physical coordinates.
pub fn jacobian<const N: usize, const D: usize>(
    dn: &[[f64; D]; N],
    x: &[[f64; D]; N],
) -> [[f64; D]; D] {
    let mut j = [[0.0; D]; D];
    for a in 0..N {
        for r in 0..D {
            for c in 0..D {
                j[r][c] += x[a][r] * dn[a][c];
            }
        }
    }
    j
}

/// Determinant and inverse of a 2x2 or 3x3 matrix (`None` for a singular one).
pub fn det_inv<const D: usize>(m: &[[f64; D]; D]) -> (f64, Option<[[f64; D]; D]>) {
    let mut inv = [[0.0; D]; D];
    let det = match D {
        1 => {
            if m[0][0] != 0.0 {
                inv[0][0] = 1.0 / m[0][0];
            }
            m[0][0]
        }
        2 => {
            let d = m[0][0] * m[1][1] - m[0][1] * m[1][0];
            if d != 0.0 {
                inv[0][0] = m[1][1] / d;
                inv[0][1] = -m[0][1] / d;
                inv[1][0] = -m[1][0] / d;
                inv[1][1] = m[0][0] / d;
            }
            d
        }
        3 => {
            let c = |r: usize, s: usize| {
                let (r1, r2) = ((r + 1) % 3, (r + 2) % 3);
                let (s1, s2) = ((s + 1) % 3, (s + 2) % 3);
                m[r1][s1] * m[r2][s2] - m[r1][s2] * m[r2][s1]
            };
            let d = m[0][0] * c(0, 0) + m[0][1] * c(0, 1) + m[0][2] * c(0, 2);
            if d != 0.0 {
                for r in 0..3 {
                    for s in 0..3 {
                        inv[s][r] = c(r, s) / d; // adjugate transposed
                    }
                }
            }
            d
        }
        _ => unimplemented!("det_inv is defined for 1, 2 and 3 dimensions"),
    };
    (det, (det != 0.0).then_some(inv))
}

/// Physical gradients at a point: det J and dN_a/dx_i = sum_j dN_a/dxi_j (J^-1)_ji.
/// Returns `None` where det J <= 0 (an inverted or degenerate element).
pub fn gradients<const N: usize, const D: usize>(
    dn: &[[f64; D]; N],
    x: &[[f64; D]; N],
) -> Option<(f64, [[f64; D]; N])> {
    let j = jacobian(dn, x);
    let (det, inv) = det_inv(&j);
    if det <= 0.0 {
        return None;
    }
    let inv = inv?;
    let mut g = [[0.0; D]; N];
    for a in 0..N {
        for i in 0..D {
            g[a][i] = (0..D).map(|k| dn[a][k] * inv[k][i]).sum();
        }
    }
    Some((det, g))
}

/// The smallest det J over the element's Gauss points and nodes (corners): positive for a
/// valid element.
pub fn min_jacobian<E: Reference<N, D>, const N: usize, const D: usize>(x: &[[f64; D]; N]) -> f64 {
    E::gauss()
        .iter()
        .map(|(p, _)| p)
        .chain(E::nodes().iter())
        .map(|p| det_inv(&jacobian(&E::eval(p).dn, x)).0)
        .fold(f64::INFINITY, f64::min)
}

#[cfg(test)]
pub(crate) mod checks {
    //! Checks every reference element must pass: partition of unity, Kronecker delta at the
    //! nodes, derivatives matching finite differences, Gauss weights summing to the volume;
    //! and that a face table's normals point out of a 3D element.
    use super::*;

    /// Face `face` (local nodes) of the element with nodes `nodes` has its right-hand normal
    /// (first edge x last edge) pointing away from the element's centroid.
    pub fn outward(nodes: &[[f64; 3]], face: &[usize]) {
        let centroid = |ids: &mut dyn Iterator<Item = [f64; 3]>| {
            let (mut c, mut n) = ([0.0; 3], 0.0);
            for p in ids {
                (0..3).for_each(|k| c[k] += p[k]);
                n += 1.0;
            }
            c.map(|x| x / n)
        };
        let c = centroid(&mut nodes.iter().copied());
        let fc = centroid(&mut face.iter().map(|&a| nodes[a]));
        let p = |i: usize| nodes[face[i]];
        let e1: [f64; 3] = std::array::from_fn(|k| p(1)[k] - p(0)[k]);
        let e2: [f64; 3] = std::array::from_fn(|k| p(face.len() - 1)[k] - p(0)[k]);
        let n = [
            e1[1] * e2[2] - e1[2] * e2[1],
            e1[2] * e2[0] - e1[0] * e2[2],
            e1[0] * e2[1] - e1[1] * e2[0],
        ];
        let d: f64 = (0..3).map(|k| n[k] * (fc[k] - c[k])).sum();
        assert!(d > 0.0, "face {face:?} points into the element");
    }

    pub fn check<E: Reference<N, D>, const N: usize, const D: usize>(volume: f64) {
        let probe: [f64; D] = std::array::from_fn(|i| 0.1 + 0.07 * i as f64);
        let s = E::eval(&probe);
        assert!(
            (s.n.iter().sum::<f64>() - 1.0).abs() < 1e-14,
            "partition of unity"
        );
        for j in 0..D {
            assert!(
                s.dn.iter().map(|d| d[j]).sum::<f64>().abs() < 1e-14,
                "derivatives sum to zero"
            );
        }
        for (a, p) in E::nodes().iter().enumerate() {
            let s = E::eval(p);
            for b in 0..N {
                let expect = if a == b { 1.0 } else { 0.0 };
                assert!((s.n[b] - expect).abs() < 1e-14, "N_{b} at node {a}");
            }
        }
        let h = 1e-6;
        for j in 0..D {
            let mut p = probe;
            p[j] += h;
            let up = E::eval(&p);
            p[j] -= 2.0 * h;
            let dn = E::eval(&p);
            for a in 0..N {
                let fd = (up.n[a] - dn.n[a]) / (2.0 * h);
                assert!((fd - s.dn[a][j]).abs() < 1e-8, "dN_{a}/dxi_{j}");
            }
        }
        let w: f64 = E::gauss().iter().map(|g| g.1).sum();
        assert!(
            (w - volume).abs() < 1e-14,
            "Gauss weights sum to the reference volume"
        );
        // The isoparametric map of the reference nodes onto themselves has det J = 1.
        let x = *E::nodes();
        assert!((min_jacobian::<E, N, D>(&x) - 1.0).abs() < 1e-13);
    }
}
