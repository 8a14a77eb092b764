//! The thesis' staged Prony fit (appendix 2.3): successive bounded fits of G', G'' and |G*|
//! with free moduli and relaxation times, repeated until the parameters are stable.

use crate::fit::{FitOptions, GInf};
use crate::grid_fit::fit_on_grid;
use crate::joint::{Joint, Shift, Target};
use crate::lm::{minimise, Residuals};
use crate::model::Prony;
use crate::points::Points;
use crate::terms::tau_bounds;
use crate::wlf_fit::WlfRange;

/// The staged fits of thesis appendix 2.3 for `opts.terms` terms at the measured shifts:
/// start from relaxation times spread over the window with NNLS moduli, then repeat bounded
/// fits of G', of G'' and of |G*| (free g_k and tau_k) until the parameters are stable; first
/// with g_inf from the regression, then (when it came from the regression) with g_inf free.
pub fn staged(
    pts: &Points,
    log_at: &[f64],
    window: (f64, f64),
    opts: &FitOptions,
    g_inf: f64,
) -> Prony {
    let n = opts.terms;
    let (a, b) = (window.0.ln(), window.1.ln());
    let tau: Vec<f64> = (0..n)
        .map(|i| (a + (b - a) * (i as f64 + 0.5) / n as f64).exp())
        .collect();
    let reduced = pts.reduced(log_at);
    let start = fit_on_grid(pts, &reduced, Some(g_inf), &tau);
    let floor = start.g.iter().copied().fold(0.0, f64::max).max(g_inf) * 1e-3;
    let mut model = Prony {
        g_inf,
        g: tau
            .iter()
            .map(|t| {
                start
                    .tau
                    .iter()
                    .position(|s| s == t)
                    .map_or(floor, |k| start.g[k].max(floor))
            })
            .collect(),
        tau,
    };
    let phases: &[bool] = if opts.g_inf == GInf::Regression {
        &[false, true]
    } else {
        &[false]
    };
    let both = Joint {
        pts,
        target: Target::Both,
        shift: Shift::Fixed(log_at.to_vec()),
        n_terms: n,
        free_tau: true,
        tau: Vec::new(),
        g_inf: None,
    };
    let combined = |m: &Prony| {
        let mut r = vec![0.0; both.n_residuals()];
        both.eval(&both.pack(m, (0.0, 0.0)), &mut r, None);
        r.iter().map(|v| v * v).sum::<f64>()
    };
    for &free_g_inf in phases {
        for _cycle in 0..30 {
            let before = model.clone();
            for target in [Target::Storage, Target::Loss, Target::Complex] {
                let prob = Joint {
                    pts,
                    target,
                    shift: Shift::Fixed(log_at.to_vec()),
                    n_terms: n,
                    free_tau: true,
                    tau: Vec::new(),
                    g_inf: (!free_g_inf).then_some(model.g_inf),
                };
                let mut p = prob.pack(&model, (0.0, 0.0));
                let (lo, hi) = prob.bounds(tau_bounds(window), &WlfRange::physical(0.0, 0.0, None));
                minimise(&prob, &mut p, &lo, &hi, 20);
                model = prob.unpack(&p).0;
            }
            let change = model
                .g
                .iter()
                .zip(&before.g)
                .chain(model.tau.iter().zip(&before.tau))
                .map(|(x, y)| (x / y).ln().abs())
                .fold(
                    (model.g_inf / before.g_inf.max(1e-300)).ln().abs()
                        * f64::from(u8::from(before.g_inf > 0.0)),
                    f64::max,
                );
            // A cycle that worsens G' and G'' together is not kept: the stages pull apart.
            if combined(&model) > combined(&before) {
                model = before;
                break;
            }
            if change < 1e-4 {
                break;
            }
        }
    }
    model
}
