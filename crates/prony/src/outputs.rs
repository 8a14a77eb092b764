//! What the stage writes into its directory: the material state file, the FE cards, the
//! master curve, the model curve, the shift factors and the summary.

use crate::cards;
use crate::fit::Fit;
use crate::points::Points;
use roadgrip_state::atomic::{create_dir, write_atomic};
use roadgrip_state::material::{FitReport, Material, PronyTerm, Sourced};
use roadgrip_state::provenance::Provenance;
use roadgrip_state::summary::Summary;
use roadgrip_state::table::Table;
use roadgrip_state::{write_document, Document, StateError};
use std::f64::consts::TAU;
use std::path::Path;

/// Poisson's ratio of the tread rubber, thesis Table 3.1.
pub const POISSON_TABLE_3_1: f64 = 0.45;
/// Density of the tread rubber, thesis Table 3.1, kg/m^3.
pub const DENSITY_TABLE_3_1: f64 = 1200.0;
/// Thermal conductivity default, W/(m K).
pub const CONDUCTIVITY: f64 = 0.25;
/// Specific heat default, J/(kg K).
pub const SPECIFIC_HEAT: f64 = 1800.0;

/// The material document payload of a fit.
pub fn material(fit: &Fit, name: &str, poisson: f64, poisson_given: bool) -> Material {
    let m = &fit.model;
    let (e, w) = (&fit.err_measured, &fit.err_wlf);
    Material {
        name: name.to_string(),
        g_inf_pa: m.g_inf,
        terms: m
            .g
            .iter()
            .zip(&m.tau)
            .map(|(&g_pa, &tau_s)| PronyTerm { g_pa, tau_s })
            .collect(),
        wlf: fit.wlf,
        poisson: Sourced {
            value: poisson,
            source: if poisson_given {
                "given by --poisson".into()
            } else {
                "Srirangam (2015) thesis Table 3.1, rubber".into()
            },
        },
        density_kg_m3: Sourced {
            value: DENSITY_TABLE_3_1,
            source: "Srirangam (2015) thesis Table 3.1, rubber".into(),
        },
        conductivity_w_mk: Sourced {
            value: CONDUCTIVITY,
            source: "default: middle of the 0.2-0.3 W/(m K) usual for carbon-black filled SBR \
                     tread compounds; the thesis states no value"
                .into(),
        },
        specific_heat_j_kgk: Sourced {
            value: SPECIFIC_HEAT,
            source: "default: middle of the 1.7-1.9 kJ/(kg K) usual for carbon-black filled SBR \
                     tread compounds; the thesis states no value"
                .into(),
        },
        fit: FitReport {
            method: fit.method.name().into(),
            rms_log10_storage: e.rms_storage,
            rms_log10_loss: e.rms_loss,
            rms_log10_complex: e.rms_complex,
            max_log10_storage: e.max_storage,
            max_log10_loss: e.max_loss,
            max_log10_complex: e.max_complex,
            rms_log10_storage_wlf: w.rms_storage,
            rms_log10_loss_wlf: w.rms_loss,
            rms_log10_complex_wlf: w.rms_complex,
            tau_window_s: fit.tau_window_s,
            n_points: Points::new(&fit.isotherms).len(),
            n_isotherms: fit.isotherms.len(),
            notes: fit.notes.clone(),
        },
    }
}

/// The headline results.
pub fn summary(fit: &Fit, mat: &Material) -> Summary {
    let (e, w) = (&fit.err_measured, &fit.err_wlf);
    let mut s = Summary::new();
    s.text("method", fit.method.name(), "-")
        .num("g_inf", mat.g_inf_pa, "Pa")
        .num("g_0", mat.g0(), "Pa")
        .num("n_terms", mat.terms.len() as f64, "-")
        .num("wlf_c1", fit.wlf.c1, "-")
        .num("wlf_c2", fit.wlf.c2_k, "K")
        .num("t_ref", fit.t_ref_c, "C")
        // Headline: the model as written into the cards (terms with the WLF shift).
        .num("rms_log10_storage_wlf", w.rms_storage, "decades")
        .num("rms_log10_loss_wlf", w.rms_loss, "decades")
        .num("rms_log10_complex_wlf", w.rms_complex, "decades")
        .num("max_log10_storage_wlf", w.max_storage, "decades")
        .num("max_log10_loss_wlf", w.max_loss, "decades")
        .num("max_log10_complex_wlf", w.max_complex, "decades")
        // The same terms with each isotherm's measured shift (the master curve).
        .num("rms_log10_storage", e.rms_storage, "decades")
        .num("rms_log10_loss", e.rms_loss, "decades")
        .num("rms_log10_complex", e.rms_complex, "decades")
        .num("max_log10_storage", e.max_storage, "decades")
        .num("max_log10_loss", e.max_loss, "decades")
        .num("max_log10_complex", e.max_complex, "decades")
        .num(
            "wlf_shift_departure_rms",
            fit.shift_departure.rms,
            "decades",
        )
        .num(
            "wlf_shift_departure_max",
            fit.shift_departure.max,
            "decades",
        )
        .num("wlf_c1_through_shifts", fit.wlf_through_shifts.c1, "-")
        .num("wlf_c2_through_shifts", fit.wlf_through_shifts.c2_k, "K")
        .num("tau_window_min", fit.tau_window_s.0, "s")
        .num("tau_window_max", fit.tau_window_s.1, "s")
        .num(
            "n_terms_outside_window",
            mat.terms
                .iter()
                .filter(|t| t.tau_s < fit.tau_window_s.0 || t.tau_s > fit.tau_window_s.1)
                .count() as f64,
            "-",
        )
        .num("n_isotherms", fit.isotherms.len() as f64, "-")
        .num("n_points", mat.fit.n_points as f64, "-");
    if let Some(r) = fit.g_inf_regression {
        s.num("g_inf_regression", r.intercept_pa, "Pa")
            .num("g_inf_regression_r2", r.r2, "-");
    }
    s
}

/// Write every file but the plots into `dir`. Each file is written atomically (and flushed to
/// disk); the files are written in parallel so that their flushes overlap.
pub fn write_all(
    dir: &Path,
    fit: &Fit,
    mat: &Material,
    provenance: Provenance,
    summary: &Summary,
) -> Result<(), StateError> {
    let header = format!(
        "{} material \"{}\" by {} {}: {} Prony terms, WLF T_ref = {} C",
        mat.fit.method,
        mat.name,
        provenance.program,
        provenance.program_version,
        mat.terms.len(),
        mat.wlf.t_ref_c
    );
    let doc = Document::new(mat.clone(), provenance);
    let texts = [
        ("material.inp", cards::abaqus(mat, &header)),
        ("material_ansys.txt", cards::ansys(mat, &header)),
        ("master_curve.csv", master_curve(fit).to_csv()),
        ("model.csv", model_curve(fit).to_csv()),
        ("shift_factors.csv", shift_table(fit).to_csv()),
        ("summary.csv", summary.to_csv()),
    ];
    create_dir(dir)?;
    std::thread::scope(|scope| {
        let state = scope.spawn(|| write_document(&dir.join("material.ron"), &doc));
        let others: Vec<_> = texts
            .iter()
            .map(|(name, text)| scope.spawn(move || write_atomic(&dir.join(name), text.as_bytes())))
            .collect();
        let mut result = state.join().expect("writer thread");
        for h in others {
            let r = h.join().expect("writer thread");
            if result.is_ok() {
                result = r;
            }
        }
        result
    })
}

/// Measured points at their reduced frequencies with the model there, and the model as
/// written (WLF shift) at the same points.
pub fn master_curve(fit: &Fit) -> Table {
    let mut t = Table::new(&[
        "temperature_c",
        "frequency_hz",
        "log10_aT",
        "reduced_frequency_hz",
        "reduced_omega_rad_s",
        "storage_pa",
        "loss_pa",
        "complex_modulus_pa",
        "tan_delta",
        "model_storage_pa",
        "model_loss_pa",
        "model_complex_modulus_pa",
        "model_tan_delta",
        "log10_aT_wlf",
        "model_wlf_storage_pa",
        "model_wlf_loss_pa",
        "model_wlf_complex_modulus_pa",
    ]);
    for (k, iso) in fit.isotherms.iter().enumerate() {
        let la = fit.log_at[k];
        let lw = fit.wlf.log10_at(iso.temperature_c);
        for i in 0..iso.len() {
            let wr = iso.omega[i] * 10f64.powf(la);
            let (ms, ml) = fit.model.eval(wr);
            let (ws, wl) = fit.model.eval(iso.omega[i] * 10f64.powf(lw));
            t.push(&[
                iso.temperature_c,
                iso.omega[i] / TAU,
                la,
                wr / TAU,
                wr,
                iso.storage[i],
                iso.loss[i],
                iso.complex(i),
                iso.loss[i] / iso.storage[i],
                ms,
                ml,
                ms.hypot(ml),
                ml / ms,
                lw,
                ws,
                wl,
                ws.hypot(wl),
            ]);
        }
    }
    t
}

/// The model on a log grid two decades beyond the data window: G*(w) and G(t = 1/w).
pub fn model_curve(fit: &Fit) -> Table {
    let (lo, hi) = (
        (1.0 / fit.tau_window_s.1).log10() - 2.0,
        (1.0 / fit.tau_window_s.0).log10() + 2.0,
    );
    let n = 201;
    let mut t = Table::new(&[
        "reduced_omega_rad_s",
        "reduced_frequency_hz",
        "storage_pa",
        "loss_pa",
        "complex_modulus_pa",
        "tan_delta",
        "time_s",
        "relaxation_modulus_pa",
    ]);
    for i in 0..n {
        let w = 10f64.powf(lo + (hi - lo) * i as f64 / (n - 1) as f64);
        let (gs, gl) = fit.model.eval(w);
        let time = 1.0 / w;
        let g_t = fit.model.g_inf
            + fit
                .model
                .g
                .iter()
                .zip(&fit.model.tau)
                .map(|(g, tau)| g * (-time / tau).exp())
                .sum::<f64>();
        t.push(&[w, w / TAU, gs, gl, gs.hypot(gl), gl / gs, time, g_t]);
    }
    t
}

/// The shift factors: pairwise, final measured, and the two WLF curves.
pub fn shift_table(fit: &Fit) -> Table {
    let mut t = Table::new(&[
        "temperature_c",
        "log10_aT_pairwise",
        "log10_aT",
        "log10_aT_wlf",
        "log10_aT_wlf_through_shifts",
    ]);
    for (k, iso) in fit.isotherms.iter().enumerate() {
        let tc = iso.temperature_c;
        t.push(&[
            tc,
            fit.log_at_pairwise.get(k).copied().unwrap_or(f64::NAN),
            fit.log_at[k],
            fit.wlf.log10_at(tc),
            fit.wlf_through_shifts.log10_at(tc),
        ]);
    }
    t
}
