//! The Prony stage from isotherms to a calibrated model, top-down:
//! select isotherms -> shift (pairwise, then against the smooth model) -> WLF through the
//! shifts -> g_inf (appendix 2.1) -> Prony terms (NNLS on a tau grid, or the staged fits of
//! appendix 2.3) -> refine terms and WLF together so that the model as written (terms + WLF)
//! fits the data -> errors and findings.

use crate::error::Error;
use crate::g_inf::{regress, GInfRegression};
use crate::grid_fit::{fit_on_grid, tau_grid, PER_DECADE};
use crate::isotherm::{point_count, Isotherm};
use crate::joint::{Joint, Shift, Target};
use crate::lm::minimise;
use crate::model::Prony;
use crate::points::Points;
use crate::report::{errors, Errors};
use crate::reshift::reshift;
use crate::shifting::{anchor_at_reference, interpolate, pairwise_shifts};
use crate::staged::staged;
use crate::terms::{
    absorb_slow_terms, cap_terms, merge_equal_times, prune_dead_terms, refine_at_shifts, tau_bounds,
};
use crate::wlf_fit::{fit_wlf, fit_wlf_with_offset, WlfRange, C1_RANGE, C2_RANGE_K};
use roadgrip_state::material::Wlf;

/// Fewest points an isotherm must have.
pub const MIN_POINTS: usize = 3;
/// Default reference temperature (thesis Table 2.1), degC.
pub const DEFAULT_T_REF_C: f64 = 30.0;

/// How the Prony terms are found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Method {
    /// NNLS on a log-spaced tau grid over the data window (default)
    Nnls,
    /// the thesis' successive bounded fits of G', G'', |G*| with free tau (appendix 2.3)
    Staged,
}

impl Method {
    pub fn name(self) -> &'static str {
        match self {
            Method::Nnls => "nnls",
            Method::Staged => "staged",
        }
    }
}

/// Where g_inf comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GInf {
    /// the low-frequency regression of appendix 2.1 as the start, then free in the fits
    /// (the thesis' second phase)
    Regression,
    /// a given value, Pa (zero allowed)
    Fixed(f64),
}

/// Options of the fit.
#[derive(Debug, Clone)]
pub struct FitOptions {
    /// Reference temperature; `None`: 30 C when inside the measured range, else the middle
    /// isotherm.
    pub t_ref_c: Option<f64>,
    pub method: Method,
    /// Number of terms of the staged method.
    pub terms: usize,
    pub g_inf: GInf,
    /// Given shift factors: the file they came from and its rows (degC, log10 aT); no
    /// shifting when present.
    pub shift_factors: Option<(String, Vec<(f64, f64)>)>,
    /// Isotherms above this temperature are dropped, degC.
    pub max_temp_c: Option<f64>,
    /// Most Prony terms of the NNLS method; `None`: one per decade of the reduced-time window
    /// the data cover ([`default_max_terms`]).
    pub max_terms: Option<usize>,
    /// c2 of the WLF fixed at this value (K) on request; `None`: fitted.
    pub wlf_c2_k: Option<f64>,
}

/// The default cap on the number of terms: one per decade of the reduced-time window
/// (rounded up). Each term is an internal variable at every integration point of the rolling
/// tire, so terms beyond what the data resolve only cost.
pub fn default_max_terms(window_s: (f64, f64)) -> usize {
    ((window_s.1 / window_s.0).log10().ceil() as usize).max(1)
}

/// Everything the fit found.
#[derive(Debug, Clone)]
pub struct Fit {
    pub isotherms: Vec<Isotherm>,
    pub t_ref_c: f64,
    /// log10 aT from pairwise shifting (empty when shift factors were given).
    pub log_at_pairwise: Vec<f64>,
    /// The measured shifts the master curve is built with.
    pub log_at: Vec<f64>,
    /// WLF least-squares fit through the measured shifts.
    pub wlf_through_shifts: Wlf,
    /// WLF refined together with the terms: the shift of the model as written.
    pub wlf: Wlf,
    pub g_inf_regression: Option<GInfRegression>,
    pub model: Prony,
    /// Errors against the master curve with the measured shifts.
    pub err_measured: Errors,
    /// Errors of the model as written (WLF shifts).
    pub err_wlf: Errors,
    /// How far the card's WLF lies from the measured shifts.
    pub shift_departure: Departure,
    pub tau_window_s: (f64, f64),
    pub method: Method,
    pub notes: Vec<String>,
}

/// Fit the isotherms of `file` (named in errors).
pub fn fit(file: &str, mut isotherms: Vec<Isotherm>, opts: &FitOptions) -> Result<Fit, Error> {
    let mut notes = Vec::new();
    if let Some(tmax) = opts.max_temp_c {
        let dropped: Vec<String> = isotherms
            .iter()
            .filter(|i| i.temperature_c > tmax)
            .map(|i| format!("{:.1}", i.temperature_c))
            .collect();
        if !dropped.is_empty() {
            notes.push(format!(
                "isotherms above {tmax} C dropped on request: {} C",
                dropped.join(", ")
            ));
        }
        isotherms.retain(|i| i.temperature_c <= tmax);
    }
    check_data(file, &isotherms, opts)?;
    let temps: Vec<f64> = isotherms.iter().map(|i| i.temperature_c).collect();
    let (t_min, t_max) = (temps[0], temps[temps.len() - 1]);
    let t_ref_c = match opts.t_ref_c {
        Some(t) => t,
        None if (t_min..=t_max).contains(&DEFAULT_T_REF_C) => DEFAULT_T_REF_C,
        None => {
            let t = temps[temps.len() / 2];
            notes.push(format!(
                "T_ref = {t} C (the middle isotherm): 30 C lies outside the measured range"
            ));
            t
        }
    };
    let outside = t_ref_c < t_min || t_ref_c > t_max;
    if outside {
        notes.push(format!(
            "T_ref = {t_ref_c} C lies outside the measured temperatures; log aT(T_ref) = 0 is \
             placed by the WLF fit"
        ));
    } else if temps.iter().all(|t| (t - t_ref_c).abs() > 0.5) {
        notes.push(format!(
            "T_ref = {t_ref_c} C is not a measured temperature; log aT(T_ref) = 0 by interpolation"
        ));
    }
    let pts = Points::new(&isotherms);
    let given = opts.shift_factors.is_some();

    // Shifts: given, or pairwise and then against the smooth model.
    let (log_at_pairwise, mut log_at) = match &opts.shift_factors {
        Some((sf_file, table)) => (Vec::new(), given_shifts(sf_file, table, &temps)?),
        None => {
            let s = pairwise_shifts(&isotherms, t_ref_c);
            (s.clone(), s)
        }
    };
    let window = |log_at: &[f64]| pts.tau_window(log_at);
    let g_inf_of = |log_at: &[f64]| -> (f64, Option<GInfRegression>) {
        match opts.g_inf {
            GInf::Fixed(v) => (v, None),
            GInf::Regression => {
                let red = pts.reduced(log_at);
                let pairs: Vec<(f64, f64)> = (0..pts.len())
                    .map(|i| (red[i], pts.storage[i].hypot(pts.loss[i])))
                    .collect();
                let r = regress(&pairs);
                (r.intercept_pa.max(0.0), Some(r))
            }
        }
    };
    let free_g_inf = opts.g_inf == GInf::Regression;
    let grid_model = |log_at: &[f64], g_inf: f64| {
        let (lo, hi) = window(log_at);
        let fixed = (!free_g_inf).then_some(g_inf);
        fit_on_grid(
            &pts,
            &pts.reduced(log_at),
            fixed,
            &tau_grid(lo, hi, PER_DECADE),
        )
    };
    let (g_inf, regression) = g_inf_of(&log_at);
    let max_terms = opts
        .max_terms
        .unwrap_or_else(|| default_max_terms(window(&log_at)));
    let mut model = grid_model(&log_at, g_inf);
    if opts.method == Method::Nnls && model.len() > max_terms {
        notes.push(format!(
            "{} grid terms merged down to {max_terms} ({}), then refined",
            model.len(),
            if opts.max_terms.is_some() {
                "--max-terms".to_string()
            } else {
                "one per decade of the reduced-time window; --max-terms N sets another cap"
                    .to_string()
            }
        ));
        model = cap_terms(model, max_terms);
    }
    if let Some(r) = regression {
        notes.push(format!(
            "g_inf regression of appendix 2.1 over the {} points of lowest reduced frequency: \
             {:.6e} Pa (R^2 = {:.4}), the start of g_inf, refined with the terms",
            r.n, g_inf, r.r2
        ));
        if r.intercept_pa < 0.0 {
            notes.push("the g_inf regression gave a negative intercept; g_inf set to 0".into());
        }
    }
    if let Some(c2) = opts.wlf_c2_k {
        if c2 <= t_ref_c - t_min {
            return Err(Error::option(
                "--wlf-c2",
                format!(
                    "c2 = {c2} K puts the WLF pole (T_ref - c2 = {:.1} C) above the coldest \
                     isotherm ({t_min:.1} C); it must exceed T_ref - T_min = {:.1} K",
                    t_ref_c - c2,
                    t_ref_c - t_min
                ),
            ));
        }
        notes.push(format!(
            "WLF c2 fixed at {c2} K on request (--wlf-c2); c1 fitted"
        ));
    }
    let range = WlfRange::physical(t_ref_c, t_min, opts.wlf_c2_k);
    // Terms at the measured shifts: the staged fits, or the grid NNLS terms refined with free
    // relaxation times; then the measured shifts refined against this smooth master curve.
    let window0 = window(&log_at);
    model = match opts.method {
        Method::Staged => staged(&pts, &log_at, window0, opts, g_inf),
        Method::Nnls => refine_at_shifts(&pts, &log_at, model, window0, free_g_inf),
    };
    if !given {
        reshift(&pts, &model, &mut log_at, None);
        anchor_at_reference(&isotherms, &mut log_at, t_ref_c);
    }
    let wlf_start =
        if let Some((_, table)) = opts.shift_factors.as_ref().filter(|(_, t)| t.len() >= 2) {
            // Given shift factors: the WLF through the table's rows.
            let (t, v): (Vec<f64>, Vec<f64>) = table.iter().copied().unzip();
            fit_wlf(&t, &v, t_ref_c, &range)
        } else if isotherms.len() >= 2 && outside && !given {
            // T_ref outside the data: its zero was extrapolated; let the WLF fit place it.
            let (w, offset) = fit_wlf_with_offset(&temps, &log_at, t_ref_c, &range);
            log_at.iter_mut().for_each(|v| *v -= offset);
            // The master curve moves with the shifts: w_r -> w_r 10^-offset, tau -> tau 10^offset.
            let scale = 10f64.powf(offset);
            model.tau.iter_mut().for_each(|t| *t *= scale);
            w
        } else if isotherms.len() >= 2 {
            fit_wlf(&temps, &log_at, t_ref_c, &range)
        } else {
            Wlf {
                c1: 0.0,
                c2_k: range.c2_k.0,
                t_ref_c,
            }
        };
    let tau_window_s = window(&log_at);
    // Refine the terms with the WLF constants: the error of the model as written.
    let joint = Joint {
        pts: &pts,
        target: Target::Both,
        shift: Shift::Wlf { t_ref_c },
        n_terms: model.len(),
        free_tau: true,
        tau: model.tau.clone(),
        g_inf: (!free_g_inf).then_some(model.g_inf),
    };
    let wlf = if isotherms.len() >= 2 && !model.is_empty() {
        let mut p = joint.pack(&model, (wlf_start.c1, wlf_start.c2_k));
        let (lo, hi) = joint.bounds(tau_bounds(tau_window_s), &range);
        minimise(&joint, &mut p, &lo, &hi, 100);
        let (m, c) = joint.unpack(&p);
        model = m;
        let (c1, c2_k) = c.expect("WLF parameters");
        Wlf { c1, c2_k, t_ref_c }
    } else {
        wlf_start
    };
    model = merge_equal_times(model.sorted());
    // The measured shifts, finally: each isotherm's best shift onto the final master curve.
    let wlf_through_shifts = if given {
        wlf_start
    } else {
        let at_wlf: Vec<f64> = temps.iter().map(|&t| wlf.log10_at(t)).collect();
        // No re-anchoring: the final curve is already referenced to T_ref by its WLF shift.
        reshift(&pts, &model, &mut log_at, Some(&at_wlf));
        fit_wlf(&temps, &log_at, t_ref_c, &range)
    };
    let departure = shift_departure(&temps, &log_at, &wlf);
    if range.at_edge(wlf.c1, wlf.c2_k) {
        notes.push(format!(
            "a WLF cannot follow the measured shifts over {t_min:.1} .. {t_max:.1} C: c1 = {:.4}, \
             c2 = {:.2} K lie on the edge of the physical range (c1 {} .. {}, c2 {} .. {} K). \
             What the card holds instead: c1, c2 and the terms refined together against the \
             moduli (the model as written), which does not honour each measured shift; the WLF \
             departs from them by {:.3} decades RMS, at most {:.3} at {:.1} C",
            wlf.c1,
            wlf.c2_k,
            C1_RANGE.0,
            C1_RANGE.1,
            range.c2_k.0.max(C2_RANGE_K.0),
            range.c2_k.1,
            departure.rms,
            departure.max,
            departure.at_c
        ));
    } else if !given {
        notes.push(format!(
            "the WLF of the card departs from the measured shifts by {:.3} decades RMS, at most \
             {:.3} at {:.1} C",
            departure.rms, departure.max, departure.at_c
        ));
    }
    let tau_window_s = window(&log_at);
    absorb_slow_terms(&mut model, tau_window_s, &mut notes);
    prune_dead_terms(&mut model, &pts, &mut notes);
    notes.push(format!(
        "reduced-time window of the data: {:.3e} .. {:.3e} s; relaxation slower than {:.3e} s \
         looks elastic in these data and is absorbed in g_inf = {:.6e} Pa",
        tau_window_s.0, tau_window_s.1, tau_window_s.1, model.g_inf
    ));
    for (k, tau) in model.tau.iter().enumerate() {
        let place = if *tau < tau_window_s.0 {
            "below the window: not identifiable from these data"
        } else if *tau > tau_window_s.1 {
            "above the window: not identifiable from these data"
        } else {
            "inside the window"
        };
        notes.push(format!("term {}: tau = {:.4e} s, {place}", k + 1, tau));
    }
    let log_at_wlf: Vec<f64> = temps.iter().map(|&t| wlf.log10_at(t)).collect();
    let err_measured = errors(&pts, &pts.reduced(&log_at), &model);
    let err_wlf = errors(&pts, &pts.reduced(&log_at_wlf), &model);
    Ok(Fit {
        isotherms,
        t_ref_c,
        log_at_pairwise,
        log_at,
        wlf_through_shifts,
        wlf,
        g_inf_regression: regression,
        model,
        err_measured,
        err_wlf,
        shift_departure: departure,
        tau_window_s,
        method: opts.method,
        notes,
    })
}

/// Refuse data that cannot be fitted before any work starts.
fn check_data(file: &str, isotherms: &[Isotherm], opts: &FitOptions) -> Result<(), Error> {
    if isotherms.is_empty() {
        return Err(Error::data(file, "no isotherm left to fit"));
    }
    for iso in isotherms {
        if iso.len() < MIN_POINTS {
            return Err(Error::data(
                file,
                format!(
                    "the isotherm at {:.1} C has {} points, at least {MIN_POINTS} are needed",
                    iso.temperature_c,
                    iso.len()
                ),
            ));
        }
    }
    if isotherms.len() == 2 && opts.shift_factors.is_none() && opts.wlf_c2_k.is_none() {
        return Err(Error::data(
            file,
            format!(
                "two isotherms ({:.1} C and {:.1} C) give one relative shift, which cannot \
                 determine the two WLF constants c1 and c2; measure a third temperature, give the \
                 shift function with --shift-factors FILE, or fix c2 with --wlf-c2 K (c1 then \
                 follows from the shift; the \"universal\" c2 is 51.6 K at the glass transition \
                 T_g and 51.6 K + T_ref - T_g above it)",
                isotherms[0].temperature_c, isotherms[1].temperature_c
            ),
        ));
    }
    if isotherms.len() < 2 && opts.shift_factors.is_none() {
        return Err(Error::data(
            file,
            format!(
                "a single isotherm ({:.1} C) cannot be shifted; measure more temperatures or \
                 give the shift factors with --shift-factors FILE",
                isotherms[0].temperature_c
            ),
        ));
    }
    if opts.method == Method::Staged && 2 * opts.terms + 1 > point_count(isotherms) {
        return Err(Error::option(
            "--terms",
            format!(
                "{} terms need more than {} points",
                opts.terms,
                point_count(isotherms)
            ),
        ));
    }
    Ok(())
}

/// How far a WLF lies from the measured shifts, decades.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Departure {
    pub rms: f64,
    pub max: f64,
    /// temperature of the largest departure, degC
    pub at_c: f64,
}

/// RMS and largest |WLF(T_i) - log_at_i| over the isotherms.
pub fn shift_departure(temps: &[f64], log_at: &[f64], wlf: &Wlf) -> Departure {
    let mut d = Departure::default();
    for (&t, &v) in temps.iter().zip(log_at) {
        let e = (wlf.log10_at(t) - v).abs();
        d.rms += e * e;
        if e > d.max {
            d.max = e;
            d.at_c = t;
        }
    }
    d.rms = (d.rms / temps.len().max(1) as f64).sqrt();
    d
}

/// Shift factors of the isotherms from a table (linear interpolation in T).
fn given_shifts(file: &str, table: &[(f64, f64)], temps: &[f64]) -> Result<Vec<f64>, Error> {
    let t: Vec<f64> = table.iter().map(|r| r.0).collect();
    let v: Vec<f64> = table.iter().map(|r| r.1).collect();
    let (lo, hi) = (t[0] - 0.5, t[t.len() - 1] + 0.5);
    temps
        .iter()
        .map(|&x| {
            if x < lo || x > hi {
                Err(Error::data(
                    file,
                    format!(
                        "the shift factors cover {:.1} .. {:.1} C, not the isotherm at {x:.1} C",
                        t[0],
                        t[t.len() - 1]
                    ),
                ))
            } else {
                Ok(interpolate(&t, &v, x))
            }
        })
        .collect()
}
