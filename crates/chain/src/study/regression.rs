//! Ordinary least squares for the study's regressions, `response ~ 1 + x1 + x2` (R's formula
//! notation: the intercept is implied unless the formula has a `0` term).
//!
//! With the design matrix X (n x p, full column rank) and its thin QR factorisation X = QR:
//!   beta = R^-1 Q^T y,
//!   s^2 = |y - X beta|^2 / (n - p),
//!   Cov(beta) = s^2 (X^T X)^-1 = s^2 R^-1 R^-T,  std_error_j = sqrt(Cov_jj),
//!   R^2 = 1 - RSS / TSS (TSS about the mean with an intercept, about 0 without),
//!   adjusted R^2 = 1 - (1 - R^2) (n - d) / (n - p), d = 1 with an intercept, 0 without.

use nalgebra::{DMatrix, DVector};

/// A parsed formula: the response and the terms (`1` is the intercept).
#[derive(Debug, Clone, PartialEq)]
pub struct Formula {
    pub response: String,
    pub terms: Vec<String>,
}

pub const INTERCEPT: &str = "1";

impl Formula {
    /// Parse `y ~ 1 + a + b`; returns what is wrong otherwise.
    pub fn parse(text: &str) -> Result<Self, String> {
        let (lhs, rhs) = text
            .split_once('~')
            .ok_or_else(|| format!("\"{text}\" has no `~` (write `response ~ 1 + term + ...`)"))?;
        let response = lhs.trim().to_string();
        if response.is_empty() || response.contains(char::is_whitespace) {
            return Err(format!(
                "\"{text}\": the response left of `~` must be one column name"
            ));
        }
        let mut terms = Vec::new();
        let mut intercept = true;
        for t in rhs.split('+').map(str::trim) {
            match t {
                "" => return Err(format!("\"{text}\" has an empty term")),
                "0" => intercept = false,
                "1" => {}
                t if t.contains(char::is_whitespace) => {
                    return Err(format!(
                        "\"{text}\": terms are joined by `+` (found \"{t}\")"
                    ))
                }
                t if terms.iter().any(|x| x == t) => {
                    return Err(format!("\"{text}\" names the term {t} twice"))
                }
                t => terms.push(t.to_string()),
            }
        }
        if intercept {
            terms.insert(0, INTERCEPT.into());
        }
        if terms.is_empty() {
            return Err(format!("\"{text}\" has no terms"));
        }
        Ok(Formula { response, terms })
    }

    pub fn has_intercept(&self) -> bool {
        self.terms.iter().any(|t| t == INTERCEPT)
    }
}

/// A fitted regression.
#[derive(Debug, Clone, PartialEq)]
pub struct Fit {
    pub coefficients: Vec<f64>,
    pub std_errors: Vec<f64>,
    pub r2: f64,
    pub adjusted_r2: f64,
    pub n: usize,
}

/// Least squares of `y` on the columns of `x` (row-major rows of length p).
pub fn ols(rows: &[Vec<f64>], y: &[f64], intercept: bool) -> Result<Fit, String> {
    let n = y.len();
    let p = rows.first().map_or(0, Vec::len);
    if n <= p {
        return Err(format!(
            "{n} cases for {p} coefficients: at least {} are needed",
            p + 1
        ));
    }
    let x = DMatrix::from_fn(n, p, |i, j| rows[i][j]);
    let yv = DVector::from_column_slice(y);
    let qr = x.clone().qr();
    let r = qr.r();
    let scale = (0..p).map(|j| r[(j, j)].abs()).fold(0.0, f64::max);
    if (0..p).any(|j| r[(j, j)].abs() <= 1e-10 * scale.max(f64::MIN_POSITIVE)) {
        return Err("the terms are linearly dependent (a term does not vary, or is a combination of others)".into());
    }
    let qty = qr.q().transpose() * &yv;
    let beta = r
        .solve_upper_triangular(&qty)
        .ok_or("singular triangular factor")?;
    let resid = &yv - &x * &beta;
    let rss = resid.norm_squared();
    let mean = if intercept { yv.mean() } else { 0.0 };
    let tss: f64 = y.iter().map(|v| (v - mean).powi(2)).sum();
    let s2 = rss / (n - p) as f64;
    let r_inv = r
        .solve_upper_triangular(&DMatrix::identity(p, p))
        .ok_or("singular triangular factor")?;
    let cov = &r_inv * r_inv.transpose() * s2;
    let r2 = 1.0 - rss / tss;
    let d = if intercept { 1.0 } else { 0.0 };
    Ok(Fit {
        coefficients: beta.iter().copied().collect(),
        std_errors: (0..p).map(|j| cov[(j, j)].sqrt()).collect(),
        r2,
        adjusted_r2: 1.0 - (1.0 - r2) * (n as f64 - d) / (n - p) as f64,
        n,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formula_with_implied_and_removed_intercept() {
        let f = Formula::parse("mu_x ~ 1 + ambient_c + pavement_c").unwrap();
        assert_eq!(f.response, "mu_x");
        assert_eq!(f.terms, vec!["1", "ambient_c", "pavement_c"]);
        assert_eq!(Formula::parse("y ~ a").unwrap().terms, vec!["1", "a"]);
        assert_eq!(Formula::parse("y ~ 0 + a").unwrap().terms, vec!["a"]);
        assert!(Formula::parse("y = a").is_err());
        assert!(Formula::parse("y ~ a b").is_err());
    }

    /// Simple linear regression has closed forms (any statistics text, e.g. Montgomery &
    /// Runger, Applied Statistics, ch. 11): slope b = Sxy / Sxx, intercept a = ybar - b xbar,
    /// se(b) = sqrt(s^2 / Sxx), se(a) = sqrt(s^2 (1/n + xbar^2 / Sxx)), R^2 = Sxy^2/(Sxx Syy).
    #[test]
    fn test_ols_simple_linear_regression_matches_the_closed_form_estimates_and_errors() {
        let x = [0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0];
        let y = [31.2, 33.9, 37.1, 38.8, 42.5, 44.1, 47.6];
        let n = x.len() as f64;
        let (xb, yb) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
        let sxx: f64 = x.iter().map(|v| (v - xb).powi(2)).sum();
        let syy: f64 = y.iter().map(|v| (v - yb).powi(2)).sum();
        let sxy: f64 = x.iter().zip(&y).map(|(a, b)| (a - xb) * (b - yb)).sum();
        let b = sxy / sxx;
        let a = yb - b * xb;
        let rss: f64 = x.iter().zip(&y).map(|(u, v)| (v - a - b * u).powi(2)).sum();
        let s2 = rss / (n - 2.0);
        let r2 = sxy * sxy / (sxx * syy);
        let rows: Vec<Vec<f64>> = x.iter().map(|v| vec![1.0, *v]).collect();
        let fit = ols(&rows, &y, true).unwrap();
        let close = |got: f64, want: f64| (got - want).abs() <= 1e-12 * want.abs().max(1.0);
        assert!(
            close(fit.coefficients[0], a) && close(fit.coefficients[1], b),
            "{fit:?}"
        );
        assert!(close(fit.std_errors[1], (s2 / sxx).sqrt()), "{fit:?}");
        assert!(close(
            fit.std_errors[0],
            (s2 * (1.0 / n + xb * xb / sxx)).sqrt()
        ));
        assert!(close(fit.r2, r2));
        assert!(close(
            fit.adjusted_r2,
            1.0 - (1.0 - r2) * (n - 1.0) / (n - 2.0)
        ));
    }

    /// Data made exactly of y = 2 + 0.5 a - 0.25 b (a 3 x 3 grid): the fit returns the plane
    /// to rounding, with zero standard errors and R^2 = 1.
    #[test]
    fn test_ols_recovers_an_exact_plane_in_two_terms() {
        let mut rows = Vec::new();
        let mut y = Vec::new();
        for a in [0.0, 20.0, 40.0] {
            for b in [0.0, 30.0, 60.0] {
                rows.push(vec![1.0, a, b]);
                y.push(2.0 + 0.5 * a - 0.25 * b);
            }
        }
        let fit = ols(&rows, &y, true).unwrap();
        for (got, want) in fit.coefficients.iter().zip([2.0, 0.5, -0.25]) {
            assert!((got - want).abs() < 1e-12, "{fit:?}");
        }
        assert!(fit.std_errors.iter().all(|s| *s < 1e-12) && (fit.r2 - 1.0).abs() < 1e-12);
    }

    #[test]
    fn a_term_that_does_not_vary_is_refused() {
        let rows: Vec<Vec<f64>> = (0..5).map(|i| vec![1.0, i as f64, 3.0]).collect();
        let e = ols(&rows, &[1.0, 2.0, 3.0, 4.0, 6.0], true).unwrap_err();
        assert!(e.contains("linearly dependent"), "{e}");
    }
}
