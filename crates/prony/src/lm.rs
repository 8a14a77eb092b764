//! Bounded Levenberg-Marquardt for small nonlinear least-squares problems,
//! min 1/2 ||r(p)||^2 with lo <= p <= hi (thesis appendix 2.2 poses the same bounded problem;
//! here each trial step solves (J^T J + lambda diag(J^T J)) dp = -J^T r over the variables not
//! held by a bound, and is projected onto the bounds).

/// Relative decrease of the cost below which a step counts as stalling; two stalling steps in
/// a row end the minimisation (the cost is then within about 1e-5 of its floor).
const MIN_GAIN: f64 = 1e-5;

/// A least-squares problem: residuals and their Jacobian.
pub trait Residuals {
    fn n_params(&self) -> usize;
    fn n_residuals(&self) -> usize;
    /// Fill `r` (length m) and, when given, `jac` (m x n, row-major).
    fn eval(&self, p: &[f64], r: &mut [f64], jac: Option<&mut [f64]>);
}

/// Minimise from `p` (updated in place) within [lo, hi]; returns the final cost 1/2 ||r||^2.
/// Never returns a point worse than the start.
pub fn minimise<R: Residuals>(
    prob: &R,
    p: &mut [f64],
    lo: &[f64],
    hi: &[f64],
    max_iter: usize,
) -> f64 {
    let n = prob.n_params();
    let m = prob.n_residuals();
    let mut r = vec![0.0; m];
    // The start as given: kept if moving it into the bounds costs more than the search gains.
    let start = p.to_vec();
    prob.eval(p, &mut r, None);
    let start_cost = half_norm2(&r);
    for i in 0..n {
        p[i] = p[i].clamp(lo[i], hi[i]);
    }
    let mut jac = vec![0.0; m * n];
    let mut cols = vec![0.0; m * n];
    let mut trial = vec![0.0; n];
    let mut r_trial = vec![0.0; m];
    let mut jtj = vec![0.0; n * n];
    let mut jtr = vec![0.0; n];
    let mut a = vec![0.0; n * n];
    let mut dp = vec![0.0; n];
    prob.eval(p, &mut r, Some(&mut jac));
    let mut cost = half_norm2(&r);
    let mut lambda = 1e-3;
    // consecutive accepted steps that gained less than MIN_GAIN
    let mut small = 0;
    for _ in 0..max_iter {
        // J^T J and J^T r as dot products of the Jacobian's columns (contiguous after one
        // transpose, so the inner loops vectorise).
        for k in 0..m {
            for c in 0..n {
                cols[c * m + k] = jac[k * n + c];
            }
        }
        normal_equations(&cols, &r, m, n, &mut jtj, &mut jtr);
        // Variables on a bound that the gradient pushes outward stay there this step.
        let fixed: Vec<bool> = (0..n)
            .map(|i| (p[i] <= lo[i] && jtr[i] > 0.0) || (p[i] >= hi[i] && jtr[i] < 0.0))
            .collect();
        for i in 0..n {
            if fixed[i] {
                jtr[i] = 0.0;
            }
        }
        let mut improved = false;
        for _ in 0..30 {
            a.copy_from_slice(&jtj);
            for i in 0..n {
                a[i * n + i] += lambda * jtj[i * n + i].max(1e-12);
                if fixed[i] {
                    for j in 0..n {
                        a[i * n + j] = 0.0;
                        a[j * n + i] = 0.0;
                    }
                    a[i * n + i] = 1.0;
                }
            }
            if !cholesky_solve(&mut a, &jtr, &mut dp, n) {
                lambda *= 10.0;
                continue;
            }
            for i in 0..n {
                trial[i] = (p[i] - dp[i]).clamp(lo[i], hi[i]);
            }
            prob.eval(&trial, &mut r_trial, None);
            let c = half_norm2(&r_trial);
            if c.is_finite() && c < cost {
                let gain = (cost - c) / cost.max(1e-300);
                p.copy_from_slice(&trial);
                cost = c;
                lambda = (lambda * 0.3).max(1e-12);
                small = if gain < MIN_GAIN { small + 1 } else { 0 };
                improved = small < 2;
                break;
            }
            lambda *= 10.0;
            if lambda > 1e12 {
                break;
            }
        }
        if !improved {
            break;
        }
        prob.eval(p, &mut r, Some(&mut jac));
    }
    if start_cost.is_finite() && start_cost < cost {
        p.copy_from_slice(&start);
        return start_cost;
    }
    cost
}

/// J^T J (both triangles) and J^T r from the Jacobian's `n` columns of length `m`
/// (contiguous in `cols`): J^T J by faer's matrix product, which picks the processor's vector
/// width at run time (AVX2/FMA or AVX-512 where there is one).
fn normal_equations(cols: &[f64], r: &[f64], m: usize, n: usize, jtj: &mut [f64], jtr: &mut [f64]) {
    use faer::linalg::matmul::matmul;
    use faer::{Accum, MatMut, MatRef, Par};
    let j = MatRef::from_column_major_slice(cols, m, n);
    let out = MatMut::from_column_major_slice_mut(jtj, n, n);
    matmul(out, Accum::Replace, j.transpose(), j, 1.0, Par::Seq);
    for (i, v) in jtr.iter_mut().enumerate() {
        *v = dot(&cols[i * m..(i + 1) * m], r);
    }
}

/// Dot product in four independent lanes (so the compiler can vectorise it).
#[inline]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let tail: f64 = ca
        .remainder()
        .iter()
        .zip(cb.remainder())
        .map(|(x, y)| x * y)
        .sum();
    for (x, y) in ca.zip(cb) {
        for l in 0..4 {
            acc[l] += x[l] * y[l];
        }
    }
    acc[0] + acc[1] + acc[2] + acc[3] + tail
}

fn half_norm2(r: &[f64]) -> f64 {
    0.5 * r.iter().map(|v| v * v).sum::<f64>()
}

/// Solve A x = b for symmetric positive definite A (overwritten by its Cholesky factor).
fn cholesky_solve(a: &mut [f64], b: &[f64], x: &mut [f64], n: usize) -> bool {
    for i in 0..n {
        for j in 0..=i {
            let v = a[i * n + j] - dot(&a[i * n..i * n + j], &a[j * n..j * n + j]);
            if i == j {
                if v <= 0.0 || !v.is_finite() {
                    return false;
                }
                a[i * n + i] = v.sqrt();
            } else {
                a[i * n + j] = v / a[j * n + j];
            }
        }
    }
    x.copy_from_slice(b);
    for i in 0..n {
        for k in 0..i {
            x[i] -= a[i * n + k] * x[k];
        }
        x[i] /= a[i * n + i];
    }
    for i in (0..n).rev() {
        for k in i + 1..n {
            x[i] -= a[k * n + i] * x[k];
        }
        x[i] /= a[i * n + i];
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The Rosenbrock function as residuals (10 (y - x^2), 1 - x): minimum 0 at (1, 1).
    struct Rosenbrock;
    impl Residuals for Rosenbrock {
        fn n_params(&self) -> usize {
            2
        }
        fn n_residuals(&self) -> usize {
            2
        }
        fn eval(&self, p: &[f64], r: &mut [f64], jac: Option<&mut [f64]>) {
            r[0] = 10.0 * (p[1] - p[0] * p[0]);
            r[1] = 1.0 - p[0];
            if let Some(j) = jac {
                j.copy_from_slice(&[-20.0 * p[0], 10.0, -1.0, 0.0]);
            }
        }
    }

    #[test]
    fn lm_finds_the_rosenbrock_minimum_and_respects_bounds() {
        let mut p = [-1.2, 1.0];
        let c = minimise(&Rosenbrock, &mut p, &[-5.0, -5.0], &[5.0, 5.0], 200);
        assert!(c < 1e-20 && (p[0] - 1.0).abs() < 1e-8, "{p:?} {c}");
        // With x <= 0.5 the constrained minimum lies on the bound x = 0.5, y = 0.25.
        let mut p = [-1.2, 1.0];
        minimise(&Rosenbrock, &mut p, &[-5.0, -5.0], &[0.5, 5.0], 200);
        assert!(
            (p[0] - 0.5).abs() < 1e-9 && (p[1] - 0.25).abs() < 1e-6,
            "{p:?}"
        );
    }
}
