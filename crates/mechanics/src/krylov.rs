//! Restarted GMRES with right preconditioning (Saad & Schultz 1986). Two users: the
//! Newton-Krylov solve of steady rolling (the Jacobian applied without being formed, a
//! directional difference of the residual, preconditioned by a sparse factorisation of the
//! local tangent) and [`crate::newton`], which solves with the current tangent preconditioned
//! by an earlier iteration's factorisation instead of factorising again.
//!
//! Solves A x = b for x, minimising |b - A M^-1 y| over the Krylov space of A M^-1, x = M^-1 y.

/// How a GMRES solve ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GmresReport {
    /// Products with A.
    pub iterations: usize,
    /// |b - A x| / |b| reached.
    pub relative_residual: f64,
    pub converged: bool,
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

/// GMRES(restart) from x = 0: `apply(v, out)` computes out = A v, `precondition(v, out)` out =
/// M^-1 v. Stops at |r| <= `tolerance` |b| or after `max_iterations` products.
pub fn gmres(
    b: &[f64],
    x: &mut [f64],
    mut apply: impl FnMut(&[f64], &mut [f64]),
    mut precondition: impl FnMut(&[f64], &mut [f64]),
    tolerance: f64,
    restart: usize,
    max_iterations: usize,
) -> GmresReport {
    let n = b.len();
    x.iter_mut().for_each(|v| *v = 0.0);
    let bnorm = norm(b);
    if bnorm == 0.0 {
        return GmresReport {
            iterations: 0,
            relative_residual: 0.0,
            converged: true,
        };
    }
    let m = restart.max(1);
    let mut basis: Vec<Vec<f64>> = (0..=m).map(|_| vec![0.0; n]).collect();
    let mut h = vec![vec![0.0; m]; m + 1];
    let (mut cs, mut sn, mut g) = (vec![0.0; m], vec![0.0; m], vec![0.0; m + 1]);
    let mut z = vec![0.0; n];
    let mut w = vec![0.0; n];
    let mut r = b.to_vec();
    let mut iterations = 0;
    let mut rel;
    loop {
        // r = b - A x (x = 0 on the first cycle)
        if iterations > 0 {
            apply(x, &mut w);
            for i in 0..n {
                r[i] = b[i] - w[i];
            }
        }
        let beta = norm(&r);
        rel = beta / bnorm;
        if rel <= tolerance || iterations >= max_iterations {
            return GmresReport {
                iterations,
                relative_residual: rel,
                converged: rel <= tolerance,
            };
        }
        for i in 0..n {
            basis[0][i] = r[i] / beta;
        }
        g.iter_mut().for_each(|v| *v = 0.0);
        g[0] = beta;
        let mut k_used = 0;
        for k in 0..m {
            precondition(&basis[k], &mut z);
            apply(&z, &mut w);
            iterations += 1;
            // modified Gram-Schmidt
            for j in 0..=k {
                h[j][k] = dot(&w, &basis[j]);
                let hjk = h[j][k];
                for i in 0..n {
                    w[i] -= hjk * basis[j][i];
                }
            }
            h[k + 1][k] = norm(&w);
            if h[k + 1][k] > 0.0 {
                let inv = 1.0 / h[k + 1][k];
                for i in 0..n {
                    basis[k + 1][i] = w[i] * inv;
                }
            }
            // apply the previous Givens rotations, then one that zeroes h[k+1][k]
            for j in 0..k {
                let t = cs[j] * h[j][k] + sn[j] * h[j + 1][k];
                h[j + 1][k] = -sn[j] * h[j][k] + cs[j] * h[j + 1][k];
                h[j][k] = t;
            }
            let d = h[k][k].hypot(h[k + 1][k]);
            (cs[k], sn[k]) = if d == 0.0 {
                (1.0, 0.0)
            } else {
                (h[k][k] / d, h[k + 1][k] / d)
            };
            h[k][k] = d;
            h[k + 1][k] = 0.0;
            g[k + 1] = -sn[k] * g[k];
            g[k] *= cs[k];
            k_used = k + 1;
            rel = g[k + 1].abs() / bnorm;
            if !rel.is_finite() {
                return GmresReport {
                    iterations,
                    relative_residual: rel,
                    converged: false,
                };
            }
            if rel <= tolerance || iterations >= max_iterations || d == 0.0 {
                break;
            }
        }
        // y = H^-1 g (upper triangular), x += M^-1 (V y)
        let mut y = vec![0.0; k_used];
        for j in (0..k_used).rev() {
            let s: f64 = ((j + 1)..k_used).map(|l| h[j][l] * y[l]).sum();
            y[j] = (g[j] - s) / h[j][j];
        }
        w.iter_mut().for_each(|v| *v = 0.0);
        for (j, yj) in y.iter().enumerate() {
            for i in 0..n {
                w[i] += yj * basis[j][i];
            }
        }
        precondition(&w, &mut z);
        for i in 0..n {
            x[i] += z[i];
        }
        if rel <= tolerance || iterations >= max_iterations {
            // the true residual decides
            apply(x, &mut w);
            for i in 0..n {
                r[i] = b[i] - w[i];
            }
            let rel_true = norm(&r) / bnorm;
            if rel_true <= tolerance || iterations >= max_iterations {
                return GmresReport {
                    iterations,
                    relative_residual: rel_true,
                    converged: rel_true <= tolerance,
                };
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An unsymmetric, non-normal tridiagonal system (convection-diffusion, cell Peclet 2).
    fn apply_cd(v: &[f64], out: &mut [f64]) {
        let n = v.len();
        for i in 0..n {
            let l = if i > 0 { v[i - 1] } else { 0.0 };
            let r = if i + 1 < n { v[i + 1] } else { 0.0 };
            out[i] = 2.0 * v[i] - 1.5 * l - 0.5 * r;
        }
    }

    #[test]
    fn test_gmres_solves_an_unsymmetric_convection_diffusion_system() {
        let n = 200;
        let xs: Vec<f64> = (0..n).map(|i| ((i as f64) * 0.37).sin()).collect();
        let mut b = vec![0.0; n];
        apply_cd(&xs, &mut b);
        let mut x = vec![0.0; n];
        // Jacobi preconditioner (diagonal 2)
        let rep = gmres(
            &b,
            &mut x,
            apply_cd,
            |v, o| {
                for i in 0..v.len() {
                    o[i] = v[i] / 2.0;
                }
            },
            1e-10,
            30,
            2000,
        );
        assert!(rep.converged, "{rep:?}");
        let err = xs
            .iter()
            .zip(&x)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(err < 1e-7, "max error {err}");
    }

    #[test]
    fn test_gmres_with_the_exact_inverse_as_preconditioner_takes_one_product() {
        let b = vec![1.0, -2.0, 3.0];
        let mut x = vec![0.0; 3];
        let rep = gmres(
            &b,
            &mut x,
            |v, o| o.iter_mut().zip(v).for_each(|(o, v)| *o = 4.0 * v),
            |v, o| o.iter_mut().zip(v).for_each(|(o, v)| *o = v / 4.0),
            1e-12,
            10,
            10,
        );
        assert_eq!(rep.iterations, 1);
        assert!((x[1] + 0.5).abs() < 1e-14);
    }
}
