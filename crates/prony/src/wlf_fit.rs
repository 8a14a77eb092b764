//! Least-squares fit of the WLF equation (thesis eq. 2.6) to measured shift factors:
//!   log10 aT = -c1 (T - T_ref) / (c2 + T - T_ref).
//! For a fixed c2 the model is linear in c1, so c1 has a closed form and only c2 is searched
//! (scan + golden section on ln c2), both within their physical range ([`WlfRange`]) and with
//! c2 > T_ref - T_min so that no measured temperature lies at or below the WLF pole. When T_ref lies outside the measured temperatures the shifts'
//! zero is itself uncertain (it was extrapolated), so [`fit_wlf_with_offset`] also fits a
//! constant offset of the shifts (then linear in (c1, offset) for fixed c2).

use crate::search::scan_golden;
use roadgrip_state::material::Wlf;

/// Physical range of c1 at T_ref. With the free-volume reading of WLF (Ferry), c1 = B / (2.303
/// f_ref) and c2 = f_ref / alpha_f; at the glass transition the "universal" values are c1 = 17.4,
/// c2 = 51.6 K, and further above T_g c1 falls (c1 c2 stays near 900 K) while c2 grows by
/// T_ref - T_g. For rubbers measured from their glass transition up to 200 K above it that
/// spans c1 = 2 .. 50 and c2 = 20 .. 400 K; constants beyond say that a WLF is not what the
/// shifts follow.
pub const C1_RANGE: (f64, f64) = (2.0, 50.0);
/// Physical range of c2 at T_ref, K (see [`C1_RANGE`]).
pub const C2_RANGE_K: (f64, f64) = (20.0, 400.0);

/// Where the WLF constants may lie for one data set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WlfRange {
    pub c1: (f64, f64),
    pub c2_k: (f64, f64),
}

impl WlfRange {
    /// The physical range ([`C1_RANGE`], [`C2_RANGE_K`]) for measured temperatures down to
    /// `t_min_c`, with c2 above T_ref - T_min so that no measured temperature lies at or below
    /// the WLF pole; or c2 fixed at `fixed_c2`.
    pub fn physical(t_ref_c: f64, t_min_c: f64, fixed_c2: Option<f64>) -> Self {
        let pole = (t_ref_c - t_min_c).max(0.0) + 1.0;
        let lo = C2_RANGE_K.0.max(pole);
        let c2_k = match fixed_c2 {
            Some(c2) => (c2, c2),
            None => (lo, C2_RANGE_K.1.max(lo * 1.01)),
        };
        WlfRange { c1: C1_RANGE, c2_k }
    }

    /// Whether (c1, c2) sits on an edge of the range (within 0.5 %) that the data pushed it to;
    /// a fixed c2 does not count.
    pub fn at_edge(&self, c1: f64, c2: f64) -> bool {
        let near = |v: f64, b: f64| (v / b - 1.0).abs() < 5e-3;
        let c2_free = self.c2_k.0 < self.c2_k.1;
        near(c1, self.c1.0)
            || near(c1, self.c1.1)
            || (c2_free && (near(c2, self.c2_k.0) || near(c2, self.c2_k.1)))
    }
}

/// Optimal c1 within `c1_range` for a given c2 and the residual sum of squares (the cost is
/// quadratic in c1, so the clamped optimum is the bounded one).
fn c1_for(c2: f64, t: &[f64], log_at: &[f64], t_ref_c: f64, c1_range: (f64, f64)) -> (f64, f64) {
    let (mut fy, mut ff) = (0.0, 0.0);
    for (&ti, &yi) in t.iter().zip(log_at) {
        let d = ti - t_ref_c;
        let f = -d / (c2 + d);
        fy += f * yi;
        ff += f * f;
    }
    let c1 = if ff > 0.0 { fy / ff } else { 0.0 }.clamp(c1_range.0, c1_range.1);
    let sse = t
        .iter()
        .zip(log_at)
        .map(|(&ti, &yi)| {
            let d = ti - t_ref_c;
            (yi + c1 * d / (c2 + d)).powi(2)
        })
        .sum();
    (c1, sse)
}

/// Fit (c1, c2) within `range` to shift factors `log_at` at temperatures `t` (degC).
pub fn fit_wlf(t: &[f64], log_at: &[f64], t_ref_c: f64, range: &WlfRange) -> Wlf {
    let (lo, hi) = (range.c2_k.0.ln(), range.c2_k.1.ln());
    let cost = |s: f64| c1_for(s.exp(), t, log_at, t_ref_c, range.c1).1;
    let ln_c2 = if hi > lo {
        scan_golden(cost, lo, hi, 200, 1e-9).0
    } else {
        lo
    };
    let c2 = ln_c2.exp();
    Wlf {
        c1: c1_for(c2, t, log_at, t_ref_c, range.c1).0,
        c2_k: c2,
        t_ref_c,
    }
}

/// Optimal (c1 within `c1_range`, offset) for a given c2, with the residual sum of squares of
/// y_i = c1 f_i + o, f_i = -d_i / (c2 + d_i).
fn c1_offset_for(
    c2: f64,
    t: &[f64],
    log_at: &[f64],
    t_ref_c: f64,
    c1_range: (f64, f64),
) -> (f64, f64, f64) {
    let n = t.len() as f64;
    let (mut sf, mut sy, mut sff, mut sfy) = (0.0, 0.0, 0.0, 0.0);
    for (&ti, &yi) in t.iter().zip(log_at) {
        let d = ti - t_ref_c;
        let f = -d / (c2 + d);
        sf += f;
        sy += yi;
        sff += f * f;
        sfy += f * yi;
    }
    let det = n * sff - sf * sf;
    let (c1, o) = if det.abs() > 1e-300 {
        ((n * sfy - sf * sy) / det, (sff * sy - sf * sfy) / det)
    } else {
        (0.0, sy / n)
    };
    // Clamped c1: the best offset for it is the mean remainder.
    let (c1, o) = if (c1_range.0..=c1_range.1).contains(&c1) {
        (c1, o)
    } else {
        let c1 = c1.clamp(c1_range.0, c1_range.1);
        (c1, (sy - c1 * sf) / n)
    };
    let sse = t
        .iter()
        .zip(log_at)
        .map(|(&ti, &yi)| {
            let d = ti - t_ref_c;
            (yi + c1 * d / (c2 + d) - o).powi(2)
        })
        .sum();
    (c1, o, sse)
}

/// Fit (c1, c2) within `range` and an offset o of the shifts: log_at_i = WLF(T_i) + o.
/// Returns the WLF and o.
pub fn fit_wlf_with_offset(
    t: &[f64],
    log_at: &[f64],
    t_ref_c: f64,
    range: &WlfRange,
) -> (Wlf, f64) {
    let (lo, hi) = (range.c2_k.0.ln(), range.c2_k.1.ln());
    let cost = |s: f64| c1_offset_for(s.exp(), t, log_at, t_ref_c, range.c1).2;
    let ln_c2 = if hi > lo {
        scan_golden(cost, lo, hi, 200, 1e-9).0
    } else {
        lo
    };
    let c2 = ln_c2.exp();
    let (c1, o, _) = c1_offset_for(c2, t, log_at, t_ref_c, range.c1);
    (
        Wlf {
            c1,
            c2_k: c2,
            t_ref_c,
        },
        o,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wlf_fit_recovers_the_constants_of_exact_shifts_with_unmeasured_reference() {
        let w = Wlf {
            c1: 8.86,
            c2_k: 101.6,
            t_ref_c: 30.0,
        };
        let t: Vec<f64> = (0..9).map(|i| -15.0 + 20.0 * i as f64).collect();
        let y: Vec<f64> = t.iter().map(|&ti| w.log10_at(ti)).collect();
        let f = fit_wlf(&t, &y, 30.0, &WlfRange::physical(30.0, -15.0, None));
        assert!(
            (f.c1 - 8.86).abs() < 1e-6 && (f.c2_k - 101.6).abs() < 1e-4,
            "{f:?}"
        );
    }

    #[test]
    fn wlf_fit_with_offset_recovers_constants_and_offset_outside_the_data() {
        // T_ref = -40 C lies below the data; the shifts carry an offset of 0.7 decades.
        let w = Wlf {
            c1: 28.5,
            c2_k: 31.6,
            t_ref_c: -40.0,
        };
        let t: Vec<f64> = (0..9).map(|i| -20.0 + 20.0 * i as f64).collect();
        let y: Vec<f64> = t.iter().map(|&ti| w.log10_at(ti) + 0.7).collect();
        let (f, o) = fit_wlf_with_offset(&t, &y, -40.0, &WlfRange::physical(-40.0, -20.0, None));
        assert!(
            (f.c1 - 28.5).abs() < 1e-4 && (f.c2_k - 31.6).abs() < 1e-4,
            "{f:?}"
        );
        assert!((o - 0.7).abs() < 1e-6, "{o}");
    }
}
