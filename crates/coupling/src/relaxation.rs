//! Relaxation of the coupling's fixed-point iteration f = G(f) (f: the water's nodal forces on
//! the tire, G: the water solver's forces on the shape the structure takes under f).
//!
//! f_{k+1} = f_k + omega_k r_k, r_k = G(f_k) - f_k. With omega = 1 (the plain, "naive"
//! partitioned iteration) the error is multiplied by the slope of G each pass and the
//! iteration diverges, oscillating, wherever the water's force reacts to the shape more
//! strongly than the structure resists it (|dG/df| > 1: a soft tread over a thin water wedge).
//! Aitken's dynamic relaxation (Irons & Tuck 1969; Kuettler & Wall, Comput. Mech. 43 (2008),
//! eq. 44) estimates that slope from the last two residuals:
//!
//!   omega_k = -omega_{k-1} (r_{k-1} . (r_k - r_{k-1})) / |r_k - r_{k-1}|^2,
//!
//! which is the secant step of the scalar problem along r and makes the oscillating iteration
//! converge. The water solver's forces are time averages of an unsteady flow, and each node's
//! force carries that flow's noise: in the vector form the noise dominates r_k - r_{k-1} and
//! drives omega to its floor (on the PIARC tire at 80 km/h: 0.5, 0.42, 0.36, 0.29 while the
//! lift's own slope asked for 1.25). So the secant is taken on a scalar measure m(r) of the
//! residual, the one the iteration is judged by (the lift: the vertical resultant),
//!
//!   omega_k = -omega_{k-1} m_{k-1} (m_k - m_{k-1}) / (m_k - m_{k-1})^2,
//!
//! exact for a linear response along that measure, and omega is kept within
//! [`AITKEN_MIN`, `max`].

/// How the coupling relaxes its iterates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Relaxation {
    /// A constant factor (1: the plain iteration).
    Fixed(f64),
    /// Aitken's dynamic factor, starting at `start`, at most `max`.
    Aitken { start: f64, max: f64 },
}

/// The relaxation's state between iterations.
#[derive(Debug, Clone)]
pub struct Relaxer {
    rule: Relaxation,
    omega: f64,
    /// The measure of the last residual.
    last: Option<f64>,
}

/// The smallest factor Aitken's rule may take.
pub const AITKEN_MIN: f64 = 0.05;

impl Relaxer {
    pub fn new(rule: Relaxation) -> Self {
        let omega = match rule {
            Relaxation::Fixed(w) => w,
            Relaxation::Aitken { start, .. } => start,
        };
        Relaxer {
            rule,
            omega,
            last: None,
        }
    }

    /// Move `f` towards `g` = G(f): f += omega r with r = g - f; `measure` is the scalar of a
    /// residual that Aitken's secant follows. Returns the omega used.
    pub fn update(&mut self, f: &mut [f64], g: &[f64], measure: impl Fn(&[f64]) -> f64) -> f64 {
        let r: Vec<f64> = g.iter().zip(f.iter()).map(|(a, b)| a - b).collect();
        let m = measure(&r);
        if let (Relaxation::Aitken { max, .. }, Some(last)) = (self.rule, self.last) {
            let d = m - last;
            if d != 0.0 {
                self.omega = (-self.omega * last * d / (d * d)).clamp(AITKEN_MIN, max);
            }
        }
        for (fi, ri) in f.iter_mut().zip(&r) {
            *fi += self.omega * ri;
        }
        self.last = Some(m);
        self.omega
    }

    /// The last update was cut to `s` of its length (a step limit): the factor taken is
    /// omega s.
    pub fn shorten(&mut self, s: f64) {
        self.omega *= s;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A linear fixed point f = a f + b per component, |a| > 1: the solution is b / (1 - a).
    fn iterate(rule: Relaxation, a: [f64; 2], n: usize) -> f64 {
        let b = [1.0, -2.0];
        let exact = [b[0] / (1.0 - a[0]), b[1] / (1.0 - a[1])];
        let mut f = vec![0.0; 2];
        let mut relax = Relaxer::new(rule);
        for _ in 0..n {
            let g = [a[0] * f[0] + b[0], a[1] * f[1] + b[1]];
            relax.update(&mut f, &g, |r| r[0] + r[1]);
        }
        ((f[0] - exact[0]).powi(2) + (f[1] - exact[1]).powi(2)).sqrt()
    }

    #[test]
    fn test_plain_iteration_diverges_where_the_slope_exceeds_one_and_aitken_converges() {
        // a = -3: the water pushes the tread up harder than the tread resists
        let plain = iterate(Relaxation::Fixed(1.0), [-3.0, -3.0], 12);
        assert!(plain > 1e4, "plain iteration error {plain}");
        let aitken = iterate(
            Relaxation::Aitken {
                start: 0.5,
                max: 1.0,
            },
            [-3.0, -3.0],
            12,
        );
        assert!(aitken < 1e-10, "Aitken error {aitken}");
    }

    #[test]
    fn test_aitken_converges_on_a_mildly_coupled_pair_of_slopes() {
        // two different slopes: Aitken's scalar secant does not solve this in one step, but
        // it still contracts
        let e = iterate(
            Relaxation::Aitken {
                start: 0.5,
                max: 1.0,
            },
            [-0.8, -0.3],
            30,
        );
        assert!(e < 1e-6, "error {e}");
    }
}
