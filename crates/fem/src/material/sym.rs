//! Symmetric second-order tensors in Voigt storage [11, 22, 33, 12, 23, 13] (stress-like: the
//! shear entries are the tensor components, not doubled), the form the Gauss-point history
//! holds, and the few operations the material updates need on them.

use crate::solid::tensor::M3;

/// A symmetric tensor [11, 22, 33, 12, 23, 13].
pub type Sym = [f64; 6];

/// Row and column of each Voigt entry.
pub const VOIGT_INDEX: [(usize, usize); 6] = [(0, 0), (1, 1), (2, 2), (0, 1), (1, 2), (0, 2)];

/// The full 3x3 matrix of a Voigt tensor.
pub fn full(s: &Sym) -> M3 {
    [[s[0], s[3], s[5]], [s[3], s[1], s[4]], [s[5], s[4], s[2]]]
}

/// The double contraction a : b = a_ij b_ij.
pub fn ddot(a: &Sym, b: &Sym) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + 2.0 * (a[3] * b[3] + a[4] * b[4] + a[5] * b[5])
}

/// The congruence F S F^T of a symmetric S by any 3x3 F, as Voigt: the push-forward when F is
/// the deformation gradient, the change of frame when F is a rotation.
pub fn congruence(f: &M3, s: &Sym) -> Sym {
    let sm = full(s);
    // fs = F S
    let mut fs = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            fs[i][j] = f[i][0] * sm[0][j] + f[i][1] * sm[1][j] + f[i][2] * sm[2][j];
        }
    }
    VOIGT_INDEX.map(|(i, j)| fs[i][0] * f[j][0] + fs[i][1] * f[j][1] + fs[i][2] * f[j][2])
}

/// F^T F (the right Cauchy-Green tensor C when F is the deformation gradient).
pub fn right_gram(f: &M3) -> Sym {
    VOIGT_INDEX.map(|(i, j)| f[0][i] * f[0][j] + f[1][i] * f[1][j] + f[2][i] * f[2][j])
}

/// The inverse of a symmetric tensor with determinant `det` (non-zero).
pub fn inverse(c: &Sym, det: f64) -> Sym {
    let d = 1.0 / det;
    let [a, b, e, ab, be, ae] = *c;
    [
        (b * e - be * be) * d,
        (a * e - ae * ae) * d,
        (a * b - ab * ab) * d,
        (ae * be - ab * e) * d,
        (ab * ae - a * be) * d,
        (ab * be - ae * b) * d,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solid::tensor::det3;

    #[test]
    fn test_inverse_and_congruence_agree_with_the_full_matrix_products() {
        let f: M3 = [[1.1, 0.2, -0.1], [0.05, 0.9, 0.3], [-0.2, 0.1, 1.2]];
        let c = right_gram(&f);
        let ci = inverse(&c, det3(&full(&c)));
        // C C^-1 = I
        let (cm, cim) = (full(&c), full(&ci));
        for i in 0..3 {
            for j in 0..3 {
                let p: f64 = (0..3).map(|k| cm[i][k] * cim[k][j]).sum();
                assert!((p - if i == j { 1.0 } else { 0.0 }).abs() < 1e-14);
            }
        }
        // F^-T C F^-1 = I through the congruence with F^-T
        let fi = crate::solid::tensor::inv3(&f, det3(&f));
        let fit: M3 = std::array::from_fn(|i| std::array::from_fn(|j| fi[j][i]));
        let id = congruence(&fit, &c);
        for (v, e) in id.iter().zip([1.0, 1.0, 1.0, 0.0, 0.0, 0.0]) {
            assert!((v - e).abs() < 1e-14, "{id:?}");
        }
        assert!((ddot(&c, &ci) - 3.0).abs() < 1e-14);
    }
}
