//! Operations on a fitted set of Prony terms: refinement at fixed shifts, merging equal
//! relaxation times, pruning branches without measurable effect, and folding branches far
//! slower than the data into g_inf.

use crate::joint::{Joint, Shift, Target};
use crate::lm::minimise;
use crate::model::Prony;
use crate::points::Points;
use crate::wlf_fit::WlfRange;

/// Relaxation times the staged fits may take: a decade beyond the data window each side.
pub fn tau_bounds(window: (f64, f64)) -> (f64, f64) {
    (window.0 / 10.0, window.1 * 10.0)
}

/// Levenberg-Marquardt iterations of the refinement at the measured shifts: an intermediate
/// step (the joint refinement with the WLF constants follows), so it need not converge fully.
const REFINE_ITERATIONS: usize = 20;

/// The grid terms refined at the measured shifts: g_k, tau_k (and g_inf when free) by bounded
/// Levenberg-Marquardt on the relative errors of G' and G'' together.
pub fn refine_at_shifts(
    pts: &Points,
    log_at: &[f64],
    model: Prony,
    window: (f64, f64),
    free_g_inf: bool,
) -> Prony {
    if model.is_empty() {
        return model;
    }
    let prob = Joint {
        pts,
        target: Target::Both,
        shift: Shift::Fixed(log_at.to_vec()),
        n_terms: model.len(),
        free_tau: true,
        tau: Vec::new(),
        g_inf: (!free_g_inf).then_some(model.g_inf),
    };
    let mut p = prob.pack(&model, (0.0, 0.0));
    let (lo, hi) = prob.bounds(tau_bounds(window), &WlfRange::physical(0.0, 0.0, None));
    minimise(&prob, &mut p, &lo, &hi, REFINE_ITERATIONS);
    merge_equal_times(prob.unpack(&p).0.sorted())
}

/// Terms whose relaxation times agree within 1 % act as one: merge them (moduli add, the
/// time is the modulus-weighted geometric mean).
pub fn merge_equal_times(mut m: Prony) -> Prony {
    let mut k = 1;
    while k < m.len() {
        if (m.tau[k] / m.tau[k - 1]).ln() < 0.01 {
            let (ga, gb) = (m.g[k - 1], m.g[k]);
            m.tau[k - 1] = ((ga * m.tau[k - 1].ln() + gb * m.tau[k].ln()) / (ga + gb)).exp();
            m.g[k - 1] = ga + gb;
            m.g.remove(k);
            m.tau.remove(k);
        } else {
            k += 1;
        }
    }
    m
}

/// At most `max` terms: merge the pair of neighbouring relaxation times closest in log tau
/// (moduli add, the time is the modulus-weighted geometric mean) until `max` are left. The
/// result is the start of a refinement with free relaxation times.
pub fn cap_terms(m: Prony, max: usize) -> Prony {
    let mut m = m.sorted();
    while m.len() > max.max(1) {
        let k = (1..m.len())
            .min_by(|&a, &b| (m.tau[a] / m.tau[a - 1]).total_cmp(&(m.tau[b] / m.tau[b - 1])))
            .expect("two terms or more");
        let (ga, gb) = (m.g[k - 1], m.g[k]);
        m.tau[k - 1] = ((ga * m.tau[k - 1].ln() + gb * m.tau[k].ln()) / (ga + gb)).exp();
        m.g[k - 1] = ga + gb;
        m.g.remove(k);
        m.tau.remove(k);
    }
    m
}

/// A branch whose largest loss modulus (g_k / 2, at w tau_k = 1) is below this fraction of the
/// smallest measured modulus has no measurable effect.
const DEAD_FRACTION: f64 = 1e-4;

/// Drop branches with no measurable effect on the data.
pub fn prune_dead_terms(model: &mut Prony, pts: &Points, notes: &mut Vec<String>) {
    let smallest = pts
        .storage
        .iter()
        .chain(&pts.loss)
        .copied()
        .fold(f64::INFINITY, f64::min);
    let before = model.len();
    let keep: Vec<bool> = model
        .g
        .iter()
        .map(|g| 0.5 * g >= DEAD_FRACTION * smallest)
        .collect();
    let mut k = 0;
    model.g.retain(|_| {
        k += 1;
        keep[k - 1]
    });
    let mut k = 0;
    model.tau.retain(|_| {
        k += 1;
        keep[k - 1]
    });
    if model.len() < before {
        notes.push(format!(
            "{} terms without measurable effect (g_k / 2 below {DEAD_FRACTION} x the smallest \
             measured modulus) pruned",
            before - model.len()
        ));
    }
}

/// How far above the window (factor on tau) a term must lie to be folded into g_inf: there its
/// loss modulus is below 1 % of g_k at every measured point.
const ABSORB_FACTOR: f64 = 100.0;

/// Terms relaxing much slower than the data window look elastic in the data: fold them into
/// g_inf.
pub fn absorb_slow_terms(model: &mut Prony, window: (f64, f64), notes: &mut Vec<String>) {
    let mut k = 0;
    while k < model.len() {
        if model.tau[k] > ABSORB_FACTOR * window.1 {
            notes.push(format!(
                "a fitted term g = {:.4e} Pa, tau = {:.4e} s lies far above the window \
                 (> {ABSORB_FACTOR} x {:.3e} s): not identifiable, absorbed into g_inf",
                model.g[k], model.tau[k], window.1
            ));
            model.g_inf += model.g.remove(k);
            model.tau.remove(k);
        } else {
            k += 1;
        }
    }
}
