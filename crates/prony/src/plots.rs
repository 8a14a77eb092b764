//! The stage's pictures (PNG and SVG): isotherms, the master curve with the fitted G', G'',
//! |G*|, tan(delta), and the shift factors with the WLF line.

use crate::fit::Fit;
use roadgrip_plot::{Chart, PlotError, Series};
use std::f64::consts::TAU;
use std::path::Path;

/// Write `isotherms`, `master_curve`, `tan_delta` and `shift_factors` (.png, .svg) into `dir`,
/// the four charts drawn at once.
pub fn write_plots(dir: &Path, fit: &Fit) -> Result<(), PlotError> {
    let mut iso = Chart::new("Measured isotherms", "frequency (Hz)", "|G*| (Pa)")
        .log_x()
        .log_y();
    for i in &fit.isotherms {
        let pts = (0..i.len())
            .map(|k| (i.omega[k] / TAU, i.complex(k)))
            .collect();
        iso = iso.with(Series {
            label: format!("{:.0} C", i.temperature_c),
            points: pts,
            mark: roadgrip_plot::Mark::LineAndPoints,
        });
    }

    let (mut s, mut l, mut c, mut td) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (k, i) in fit.isotherms.iter().enumerate() {
        let a = 10f64.powf(fit.log_at[k]);
        for j in 0..i.len() {
            let f = i.omega[j] * a / TAU;
            s.push((f, i.storage[j]));
            l.push((f, i.loss[j]));
            c.push((f, i.complex(j)));
            td.push((f, i.loss[j] / i.storage[j]));
        }
    }
    let (lo, hi) = (
        (1.0 / fit.tau_window_s.1).log10() - 1.0,
        (1.0 / fit.tau_window_s.0).log10() + 1.0,
    );
    let grid: Vec<f64> = (0..301)
        .map(|i| 10f64.powf(lo + (hi - lo) * i as f64 / 300.0))
        .collect();
    let model: Vec<(f64, f64, f64)> = grid
        .iter()
        .map(|&w| {
            let (gs, gl) = fit.model.eval(w);
            (w / TAU, gs, gl)
        })
        .collect();
    let line = |f: &dyn Fn(f64, f64) -> f64| model.iter().map(|&(x, a, b)| (x, f(a, b))).collect();
    let t_ref = fit.t_ref_c;
    let master = Chart::new(
        &format!("Master curve at T_ref = {t_ref} C: measured (points) and Prony model (lines)"),
        "reduced frequency (Hz)",
        "modulus (Pa)",
    )
    .log_x()
    .log_y()
    .with(Series::points("G' measured", s))
    .with(Series::points("G'' measured", l))
    .with(Series::points("|G*| measured", c))
    .with(Series::line("G' model", line(&|a, _| a)))
    .with(Series::line("G'' model", line(&|_, b| b)))
    .with(Series::line("|G*| model", line(&|a, b| a.hypot(b))));
    let tan_delta = Chart::new(
        &format!("Loss factor at T_ref = {t_ref} C"),
        "reduced frequency (Hz)",
        "tan delta (-)",
    )
    .log_x()
    .log_y()
    .with(Series::points("measured", td))
    .with(Series::line("Prony model", line(&|a, b| b / a)));

    let temps: Vec<f64> = fit.isotherms.iter().map(|i| i.temperature_c).collect();
    let (t0, t1) = (temps[0], temps[temps.len() - 1]);
    let wlf_line: Vec<(f64, f64)> = (0..101)
        .map(|i| t0 + (t1 - t0) * i as f64 / 100.0)
        .filter(|&t| fit.wlf.valid_at(t))
        .map(|t| (t, fit.wlf.log10_at(t)))
        .collect();
    let mut chart = Chart::new(
        &format!(
            "Shift factors: WLF c1 = {:.3}, c2 = {:.2} K, T_ref = {t_ref} C",
            fit.wlf.c1, fit.wlf.c2_k
        ),
        "temperature (C)",
        "log10 aT (-)",
    )
    .with(Series::points(
        "measured",
        temps
            .iter()
            .copied()
            .zip(fit.log_at.iter().copied())
            .collect(),
    ));
    if !fit.log_at_pairwise.is_empty() {
        chart = chart.with(Series::points(
            "pairwise (first pass)",
            temps
                .iter()
                .copied()
                .zip(fit.log_at_pairwise.iter().copied())
                .collect(),
        ));
    }
    let shifts = chart.with(Series::line("WLF of the model", wlf_line));
    let charts = [
        (iso, "isotherms"),
        (master, "master_curve"),
        (tan_delta, "tan_delta"),
        (shifts, "shift_factors"),
    ];
    std::thread::scope(|scope| {
        let drawn: Vec<_> = charts
            .iter()
            .map(|(chart, name)| scope.spawn(move || chart.write(&dir.join(name))))
            .collect();
        drawn
            .into_iter()
            .map(|h| h.join().unwrap_or_else(|e| std::panic::resume_unwind(e)))
            .collect::<Result<Vec<()>, PlotError>>()
    })?;
    Ok(())
}
