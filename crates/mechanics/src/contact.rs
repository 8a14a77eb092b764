//! Frictional contact of one tire point against the road: penalty normal contact and Coulomb
//! friction with elastic stick, integrated over a step by return mapping (thesis eq.
//! 4.20-4.23; Wriggers, Computational Contact Mechanics, 2006, ch. 5 and 10).
//!
//! A pure function of one contact point ([`frictional_point`]): the caller owns the history
//! (the tangential traction at the end of the previous step) and decides how it moves — per
//! node per step in the implicit and explicit drivers, along a ring in steady rolling.
//!
//! Normal: p(d) of [`PenaltyLaw::pressure`] with the penetration d = -g (m, the gap g of
//! [`crate::road::RoadPoint`]). Tangential: the stick spring t_T = k_T u_T^e (eq. 4.20, k_T
//! in Pa/m, the shear stress the tire puts on the road along its elastic slip), the slip
//! criterion f = |t_T| - mu p <= 0 (eq. 4.21) and plastic slip along t_T / |t_T| (eq.
//! 4.22-4.23). Over a step with tangential slip increment Delta g_T = P Delta x_rel (P = I -
//! n n, Delta x_rel the displacement of the point relative to the road's material point
//! under it):
//!
//!   trial t* = P t_n + k_T Delta g_T;
//!   stick if |t*| <= mu p: t = t*;
//!   slip otherwise: t = mu p t* / |t*|, plastic slip |Delta s| = (|t*| - mu p) / k_T,
//!   dissipated energy per area mu p |Delta s| (J/m^2).
//!
//! The road's force per unit area on the tire is p n - t. Its derivatives by the point's
//! position x and by the road's vertical dof w are exact for a given normal (the plane;
//! on a texture the normal's variation is left out, see [`crate::road`]):
//!
//!   dp/dx = -p'(d) n,  dp/dw = -p'(d) dg/dw;
//!   stick: dt/dx = k_T P;  slip: dt/dx = mu t^ (x) dp/dx + (mu p / |t*|)(I - t^ t^) k_T P,
//!
//! and dt/dw the same with P replaced by -P e_z (the road's material point moves up with w)
//! and dp/dx by dp/dw. The slip tangent is unsymmetric (it couples the normal gap into the
//! tangential force), so a frictional Newton solve needs LU.

use crate::road::RoadPoint;

/// The normal penalty law (Pa as a function of penetration, m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PenaltyLaw {
    /// Penalty stiffness per unit area, Pa/m.
    pub penalty_pa_m: f64,
    /// Half-width delta of the band around first touch where the law is smoothed, m (0: the
    /// plain law).
    pub smoothing_m: f64,
}

impl PenaltyLaw {
    /// Contact pressure (Pa) and its slope dp/dd (Pa/m) at penetration d (m): p = k d for
    /// d >= delta, p = k (d + delta)^2 / (4 delta) for |d| < delta, 0 below -delta. The
    /// smoothed law is C1, so a node at the edge of the patch does not switch the tangent on
    /// and off from one Newton iteration to the next; for d >= delta it is the plain penalty.
    #[inline]
    pub fn pressure(&self, d: f64) -> (f64, f64) {
        let (k, s) = (self.penalty_pa_m, self.smoothing_m);
        if d >= s {
            (k * d, k)
        } else if d > -s {
            (k * (d + s) * (d + s) / (4.0 * s), k * (d + s) / (2.0 * s))
        } else {
            (0.0, 0.0)
        }
    }

    /// Energy stored per unit area at penetration d (m), the integral of [`Self::pressure`]
    /// from first touch, J/m^2: k (d + delta)^3 / (12 delta) in the band, 2/3 k delta^2 + k
    /// (d^2 - delta^2) / 2 beyond it.
    #[inline]
    pub fn energy(&self, d: f64) -> f64 {
        let (k, s) = (self.penalty_pa_m, self.smoothing_m);
        if d >= s {
            2.0 / 3.0 * k * s * s + 0.5 * k * (d * d - s * s)
        } else if d > -s {
            k * (d + s).powi(3) / (12.0 * s)
        } else {
            0.0
        }
    }
}

/// Coulomb friction with elastic stick.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Friction {
    /// Interface friction coefficient mu (-).
    pub mu: f64,
    /// Tangential (stick) penalty k_T, Pa/m.
    pub stick_penalty_pa_m: f64,
}

impl Friction {
    /// Refuse impossible parameters (mu < 0, k_T <= 0, non-finite), naming `context`.
    pub fn check(&self, context: &str) -> Result<(), String> {
        if !(self.mu.is_finite() && self.mu >= 0.0) {
            return Err(format!(
                "{context}: friction coefficient mu = {} must be a finite number >= 0",
                self.mu
            ));
        }
        if !(self.stick_penalty_pa_m.is_finite() && self.stick_penalty_pa_m > 0.0) {
            return Err(format!(
                "{context}: tangential penalty k_T = {} Pa/m must be positive",
                self.stick_penalty_pa_m
            ));
        }
        Ok(())
    }
}

/// What one contact point gives back for a step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointResponse {
    /// Contact pressure p, Pa.
    pub pressure_pa: f64,
    /// Tangential traction t (Pa) the tire puts on the road at the end of the step, in the
    /// tangent plane: the new history. The road's force per area on the tire is p n - t.
    pub traction_pa: [f64; 3],
    /// Whether the point slides (the return mapping was active).
    pub sliding: bool,
    /// Energy dissipated by friction over the step per unit area, mu p |Delta s|, J/m^2.
    pub dissipation_j_m2: f64,
    /// |t*| of the trial traction, Pa (0 without friction).
    pub trial_pa: f64,
    /// dp/dx (Pa/m) and dp/dw (Pa/m).
    pub dp_dx: [f64; 3],
    pub dp_dw: f64,
    /// dt_i/dx_j (Pa/m), row i.
    pub dt_dx: [[f64; 3]; 3],
    /// dt_i/dw (Pa/m).
    pub dt_dw: [f64; 3],
    /// dt_i/dt_prev_j (-): P in stick, (mu p / |t_trial|) (I - e e) P in slip (P the
    /// projection on the tangent plane, e the slip direction), zero without friction.
    pub dt_dprev: [[f64; 3]; 3],
}

#[inline]
fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// One contact point over one step: the road below it (`road`, from
/// [`crate::road::Road::gap_and_normal`] at the point's current position), the point's
/// displacement relative to the road over the step `dx_rel_m` (m, not yet projected), the
/// traction of the previous step `traction_prev_pa` (Pa, the history), the normal law and the
/// friction (`None`: frictionless, t = 0). See the module documentation for the equations.
#[inline]
pub fn frictional_point(
    road: &RoadPoint,
    dx_rel_m: &[f64; 3],
    traction_prev_pa: &[f64; 3],
    law: &PenaltyLaw,
    friction: Option<&Friction>,
) -> PointResponse {
    let n = road.normal;
    let (p, dp) = law.pressure(-road.gap_m);
    let dp_dx = [-dp * n[0], -dp * n[1], -dp * n[2]];
    let dp_dw = -dp * road.dgap_dw;
    let mut out = PointResponse {
        pressure_pa: p,
        traction_pa: [0.0; 3],
        sliding: false,
        dissipation_j_m2: 0.0,
        trial_pa: 0.0,
        dp_dx,
        dp_dw,
        dt_dx: [[0.0; 3]; 3],
        dt_dw: [0.0; 3],
        dt_dprev: [[0.0; 3]; 3],
    };
    let Some(f) = friction else {
        return out;
    };
    let kt = f.stick_penalty_pa_m;
    // P = I - n n; the road's material point moves by e_z dw, so d(dx_rel)/dw = -e_z
    let proj = |v: &[f64; 3]| {
        let s = dot(&n, v);
        [v[0] - s * n[0], v[1] - s * n[1], v[2] - s * n[2]]
    };
    let p_mat: [[f64; 3]; 3] =
        std::array::from_fn(|i| std::array::from_fn(|j| f64::from(i == j) - n[i] * n[j]));
    let pz = proj(&[0.0, 0.0, -1.0]);
    let tn = proj(traction_prev_pa);
    let dg = proj(dx_rel_m);
    let trial = [tn[0] + kt * dg[0], tn[1] + kt * dg[1], tn[2] + kt * dg[2]];
    let size = dot(&trial, &trial).sqrt();
    out.trial_pa = size;
    let limit = f.mu * p;
    if size <= limit {
        out.traction_pa = trial;
        for i in 0..3 {
            for j in 0..3 {
                out.dt_dx[i][j] = kt * p_mat[i][j];
            }
            out.dt_dw[i] = kt * pz[i];
        }
        out.dt_dprev = p_mat;
        return out;
    }
    // slip: return to the Coulomb cone (size > limit >= 0, so size > 0)
    let e = [trial[0] / size, trial[1] / size, trial[2] / size];
    let ratio = limit / size;
    out.sliding = true;
    out.traction_pa = [limit * e[0], limit * e[1], limit * e[2]];
    out.dissipation_j_m2 = limit * (size - limit) / kt;
    // (I - e e) k_T P, then the pressure's dependence along e
    let mut q = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            q[i][j] = f64::from(i == j) - e[i] * e[j];
        }
    }
    for i in 0..3 {
        for j in 0..3 {
            let qp: f64 = (0..3).map(|m| q[i][m] * p_mat[m][j]).sum();
            out.dt_dx[i][j] = f.mu * e[i] * dp_dx[j] + ratio * kt * qp;
            out.dt_dprev[i][j] = ratio * qp;
        }
        let qz: f64 = (0..3).map(|m| q[i][m] * pz[m]).sum();
        out.dt_dw[i] = f.mu * e[i] * dp_dw + ratio * kt * qz;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::Road;

    const LAW: PenaltyLaw = PenaltyLaw {
        penalty_pa_m: 5.0e9,
        smoothing_m: 1.0e-5,
    };

    #[test]
    fn test_penalty_energy_is_the_integral_of_the_pressure() {
        // Simpson over [-2 delta, d] against the closed form, across the band and beyond it
        for d in [-1.5e-5, -0.5e-5, 0.0, 0.7e-5, 1.0e-5, 4.0e-5] {
            let (a, n) = (-2.0e-5, 2000);
            let h = (d - a) / n as f64;
            let mut sum = LAW.pressure(a).0 + LAW.pressure(d).0;
            for i in 1..n {
                sum += LAW.pressure(a + i as f64 * h).0 * if i % 2 == 1 { 4.0 } else { 2.0 };
            }
            let quad = sum * h / 3.0;
            let e = LAW.energy(d);
            assert!((e - quad).abs() <= 1e-6 * e.max(1e-3), "{d}: {e} vs {quad}");
        }
    }

    #[test]
    fn test_smoothed_penalty_is_c1_and_plain_beyond_the_band() {
        let (c, d) = (LAW, 1.0e-5);
        let k = c.penalty_pa_m;
        // plain penalty from +delta on, nothing below -delta
        assert_eq!(c.pressure(3.0e-5), (k * 3.0e-5, k));
        assert_eq!(c.pressure(-2.0e-5), (0.0, 0.0));
        // value and slope continuous at both ends of the band: across 2e-12 m the value moves
        // by the slope x 2e-12 (0.01 Pa), where a jump would be of order k delta = 5e4 Pa
        for g in [d, -d] {
            let (lo, hi) = (c.pressure(g - 1e-12), c.pressure(g + 1e-12));
            assert!((lo.0 - hi.0).abs() <= 4e-12 * k, "{g}: {lo:?} {hi:?}");
            assert!((lo.1 - hi.1).abs() <= 1e-6 * k, "{g}: {lo:?} {hi:?}");
        }
        // the slope is the derivative of the pressure inside the band (central difference)
        for g in [-0.5e-5, 0.0, 0.7e-5] {
            let h = 1e-9;
            let fd = (c.pressure(g + h).0 - c.pressure(g - h).0) / (2.0 * h);
            assert!((fd - c.pressure(g).1).abs() <= 1e-6 * k, "{g}");
        }
        // without smoothing: the plain law
        let p = PenaltyLaw {
            smoothing_m: 0.0,
            ..LAW
        };
        assert_eq!(p.pressure(-1.0e-9), (0.0, 0.0));
        assert_eq!(p.pressure(2.0e-5), (k * 2.0e-5, k));
    }

    /// Response at a point whose current position is `x0 + dx` on a plane road at height w.
    fn respond(
        x0: &[f64; 3],
        dx: &[f64; 3],
        w: f64,
        t_prev: &[f64; 3],
        f: &Friction,
    ) -> PointResponse {
        let road = Road::Plane { z0_m: 0.0 };
        let x = [x0[0] + dx[0], x0[1] + dx[1], x0[2] + dx[2]];
        let q = road.gap_and_normal(&x, &[0.0, 0.0, w]);
        frictional_point(&q, dx, t_prev, &LAW, Some(f))
    }

    /// Central differences of p and t by x_j and w against the returned tangent.
    fn check_tangent(dx: [f64; 3], w: f64, t_prev: [f64; 3], f: &Friction, expect_slide: bool) {
        let x0 = [0.01, 0.02, 0.0];
        let r = respond(&x0, &dx, w, &t_prev, f);
        assert_eq!(r.sliding, expect_slide, "{r:?}");
        // h small against the smoothing band (1e-5) and the stick range mu p / k_T
        let h = 1e-10;
        // a derivative scale: the larger of the two penalties, Pa/m
        let scale = LAW.penalty_pa_m;
        for j in 0..4 {
            let (mut a, mut b) = (dx, dx);
            let (mut wa, mut wb) = (w, w);
            if j < 3 {
                a[j] += h;
                b[j] -= h;
            } else {
                wa += h;
                wb -= h;
            }
            let (ra, rb) = (
                respond(&x0, &a, wa, &t_prev, f),
                respond(&x0, &b, wb, &t_prev, f),
            );
            let fd_p = (ra.pressure_pa - rb.pressure_pa) / (2.0 * h);
            let an_p = if j < 3 { r.dp_dx[j] } else { r.dp_dw };
            assert!(
                (fd_p - an_p).abs() <= 1e-6 * scale,
                "dp/d{j}: {fd_p} vs {an_p}"
            );
            for i in 0..3 {
                let fd = (ra.traction_pa[i] - rb.traction_pa[i]) / (2.0 * h);
                let an = if j < 3 { r.dt_dx[i][j] } else { r.dt_dw[i] };
                assert!((fd - an).abs() <= 1e-6 * scale, "dt{i}/d{j}: {fd} vs {an}");
            }
        }
        // by the previous traction (dimensionless; steps of 1e-3 Pa)
        let ht = 1e-3;
        for j in 0..3 {
            let (mut a, mut b) = (t_prev, t_prev);
            a[j] += ht;
            b[j] -= ht;
            let (ra, rb) = (respond(&x0, &dx, w, &a, f), respond(&x0, &dx, w, &b, f));
            for i in 0..3 {
                let fd = (ra.traction_pa[i] - rb.traction_pa[i]) / (2.0 * ht);
                let an = r.dt_dprev[i][j];
                assert!((fd - an).abs() <= 1e-6, "dt{i}/dt_prev{j}: {fd} vs {an}");
            }
        }
    }

    const F: Friction = Friction {
        mu: 0.8,
        stick_penalty_pa_m: 2.0e9,
    };

    #[test]
    fn test_frictional_point_tangent_equals_central_differences_in_stick() {
        // 40 um penetration: p = 2e5 Pa, mu p = 1.6e5 Pa; a 20 um slip loads the spring to
        // 4e4 + the history, inside the cone
        check_tangent(
            [2.0e-5, -1.0e-5, 0.0],
            4.0e-5,
            [3.0e4, 1.0e4, 0.0],
            &F,
            false,
        );
    }

    #[test]
    fn test_frictional_point_tangent_equals_central_differences_in_slip() {
        // 200 um slip: trial 4e5 Pa, beyond mu p = 1.6e5 Pa
        check_tangent(
            [2.0e-4, -1.0e-4, 0.0],
            4.0e-5,
            [3.0e4, 1.0e4, 0.0],
            &F,
            true,
        );
    }

    #[test]
    fn test_frictional_point_tangent_equals_central_differences_in_the_smoothing_band() {
        // penetration 3 um < delta = 10 um: p = k (d + delta)^2 / (4 delta) = 2.1e4 Pa and
        // its slope below k; the slip limit mu p = 1.7e4 Pa follows the smoothed law
        check_tangent([2.0e-5, 1.0e-5, 0.0], 3.0e-6, [0.0; 3], &F, true);
        check_tangent([1.0e-6, 1.0e-6, 0.0], 3.0e-6, [0.0; 3], &F, false);
    }

    #[test]
    fn test_return_mapping_is_coulomb_with_elastic_stick() {
        // stick: t = k_T slip; slip: |t| = mu p along the trial, dissipation mu p |slip|
        let w = 4.0e-5;
        let p = LAW.penalty_pa_m * w;
        let small = respond(&[0.0; 3], &[1.0e-5, 0.0, 0.0], w, &[0.0; 3], &F);
        assert!(!small.sliding);
        assert!((small.traction_pa[0] - F.stick_penalty_pa_m * 1.0e-5).abs() < 1e-6);
        let big = respond(&[0.0; 3], &[0.0, 3.0e-4, 0.0], w, &[0.0; 3], &F);
        assert!(big.sliding);
        assert!((big.traction_pa[1] - F.mu * p).abs() < 1e-6 && big.traction_pa[0] == 0.0);
        // elastic part mu p / k_T, the rest plastic
        let slip = 3.0e-4 - F.mu * p / F.stick_penalty_pa_m;
        assert!((big.dissipation_j_m2 - F.mu * p * slip).abs() < 1e-9 * F.mu * p * slip);
        // off the road: no traction, and the history is forgotten
        let off = respond(
            &[0.0, 0.0, 1.0e-3],
            &[1.0e-5, 0.0, 0.0],
            0.0,
            &[1.0e4, 0.0, 0.0],
            &F,
        );
        assert_eq!((off.pressure_pa, off.traction_pa), (0.0, [0.0; 3]));
    }
}
