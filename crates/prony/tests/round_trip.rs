//! Round trips on the synthetic DSR set made from thesis Table 2.1 (g_inf = 1.17e6 Pa,
//! WLF c1 = 8.86, c2 = 101.6 K, T_ref = 30 C, 1 % noise): the fits must give back what the set
//! was made from.

mod common;

use common::{fit, scratch, synthetic};
use roadgrip_prony::synth::{SynthArgs, SYNTH_WLF, TABLE_2_1, TABLE_2_1_G_INF};
use roadgrip_state::material::{Material, PronyTerm, Wlf};
use roadgrip_state::table::is_comment;

/// (G', G'') of Table 2.1 at reduced angular frequency w.
fn truth(w: f64) -> (f64, f64) {
    let (mut gs, mut gl) = (TABLE_2_1_G_INF, 0.0);
    for (g, tau) in TABLE_2_1 {
        let x = w * tau;
        gs += g * x * x / (1.0 + x * x);
        gl += g * x / (1.0 + x * x);
    }
    (gs, gl)
}

/// RMS relative error of (G', G'') of `m` against Table 2.1 over the reduced window, on a
/// log grid of 400 frequencies.
fn rms_relative_vs_truth(m: &Material, window: (f64, f64)) -> (f64, f64) {
    let (lo, hi) = ((1.0 / window.1).log10(), (1.0 / window.0).log10());
    let n = 400;
    let (mut es, mut el) = (0.0, 0.0);
    for i in 0..n {
        let w = 10f64.powf(lo + (hi - lo) * i as f64 / (n - 1) as f64);
        let (ms, ml) = m.complex(w);
        let (ts, tl) = truth(w);
        es += (ms / ts - 1.0).powi(2);
        el += (ml / tl - 1.0).powi(2);
    }
    ((es / n as f64).sqrt(), (el / n as f64).sqrt())
}

#[test]
fn test_round_trip_synthetic_dsr_table_2_1_nnls() {
    let dir = scratch("round-trip");
    let o = fit(&synthetic(&dir), &dir, &[]).unwrap();
    let m = &o.material;
    let (es, el) = rms_relative_vs_truth(m, m.fit.tau_window_s);
    // Issue 2: G' and G'' reproduced over the data window with RMS relative error < 2 %.
    assert!(
        es < 0.02 && el < 0.02,
        "RMS relative error G' {es}, G'' {el}"
    );
    // ... and against the measured (noisy) points, as reported: 1 % noise is 0.0043 decades.
    assert!(
        m.fit.rms_log10_storage < 0.0086 && m.fit.rms_log10_loss < 0.0086,
        "{:?}",
        m.fit
    );
    // WLF constants within 2 %.
    assert!(
        (m.wlf.c1 / SYNTH_WLF.c1 - 1.0).abs() < 0.02,
        "c1 {}",
        m.wlf.c1
    );
    assert!(
        (m.wlf.c2_k / SYNTH_WLF.c2_k - 1.0).abs() < 0.02,
        "c2 {}",
        m.wlf.c2_k
    );
    // The model as written (WLF) is as good as against the measured shifts.
    assert!(
        m.fit.rms_log10_loss_wlf < 1.2 * m.fit.rms_log10_loss + 1e-3,
        "{:?}",
        m.fit
    );
    assert!(m.terms.iter().all(|t| t.g_pa > 0.0 && t.tau_s > 0.0));
}

/// Which Table 2.1 terms lie inside a window, and the fitted term nearest each (in log tau).
fn nearest(terms: &[PronyTerm], tau: f64) -> PronyTerm {
    *terms
        .iter()
        .min_by(|a, b| {
            (a.tau_s / tau)
                .ln()
                .abs()
                .total_cmp(&(b.tau_s / tau).ln().abs())
        })
        .expect("at least one term")
}

#[test]
fn test_staged_four_terms_recover_table_2_1_terms_inside_the_window() {
    let dir = scratch("staged");
    let o = fit(
        &synthetic(&dir),
        &dir,
        &["--method", "staged", "--terms", "4"],
    )
    .unwrap();
    let m = &o.material;
    let (lo, hi) = m.fit.tau_window_s;
    let inside: Vec<(f64, f64)> = TABLE_2_1
        .iter()
        .copied()
        .filter(|&(_, t)| t >= lo && t <= hi)
        .collect();
    // -20 .. 140 C at 0.01 .. 50 Hz reaches all four relaxation times of Table 2.1.
    assert_eq!(inside.len(), 4, "window {lo:e} .. {hi:e}");
    for (g, tau) in inside {
        let f = nearest(&m.terms, tau);
        assert!(
            (f.g_pa / g - 1.0).abs() < 0.05,
            "g {} for {g} (tau {tau})",
            f.g_pa
        );
        assert!(
            (f.tau_s / tau - 1.0).abs() < 0.05,
            "tau {} for {tau}",
            f.tau_s
        );
        // The report lists the term as inside the window.
        let listed = m
            .fit
            .notes
            .iter()
            .any(|n| n.contains(&format!("tau = {:.4e} s, inside the window", f.tau_s)));
        assert!(listed, "{:#?}", m.fit.notes);
    }
    assert!(
        (m.g_inf_pa / TABLE_2_1_G_INF - 1.0).abs() < 0.05,
        "g_inf {}",
        m.g_inf_pa
    );
}

#[test]
fn test_truncated_range_puts_longest_term_outside_and_g_inf_absorbs_it() {
    let dir = scratch("truncated");
    let o = fit(
        &synthetic(&dir),
        &dir,
        &["--method", "staged", "--terms", "4", "--max-temp", "60C"],
    )
    .unwrap();
    let m = &o.material;
    let (_, hi) = m.fit.tau_window_s;
    let longest = TABLE_2_1[3];
    // Up to 60 C the data end well before the 279605 s term relaxes ...
    assert!(hi < longest.1 / 10.0, "window ends at {hi:e} s");
    // ... and the report says that slower relaxation is absorbed in g_inf ...
    assert!(
        m.fit.notes.iter().any(|n| n.contains(&format!(
            "relaxation slower than {hi:.3e} s looks elastic in these data and is absorbed in g_inf"
        ))),
        "{:#?}",
        m.fit.notes
    );
    assert!(m.fit.notes.iter().any(|n| n.contains("dropped on request")));
    // ... which holds: g_inf carries the long term's modulus (1.17e6 + 105709 Pa, 2 %) ...
    let expected = TABLE_2_1_G_INF + longest.0;
    assert!(
        (m.g_inf_pa / expected - 1.0).abs() < 0.02,
        "g_inf {}",
        m.g_inf_pa
    );
    // ... and no term is left above the window.
    assert!(
        m.terms.iter().all(|t| t.tau_s <= 100.0 * hi),
        "{:?}",
        m.terms
    );
    // The three terms inside still come back within 5 %.
    for &(g, tau) in &TABLE_2_1[..3] {
        let f = nearest(&m.terms, tau);
        assert!(
            (f.g_pa / g - 1.0).abs() < 0.05 && (f.tau_s / tau - 1.0).abs() < 0.05,
            "{f:?}"
        );
    }
}

#[test]
fn test_unmeasured_reference_temperature_is_interpolated() {
    // T_ref = 35 C lies between the 30 and 40 C isotherms. The fitted shift must equal the
    // set's WLF re-referenced to 35 C: log aT_35(T) = log aT_30(T) - log aT_30(35).
    let dir = scratch("tref35");
    let o = fit(&synthetic(&dir), &dir, &["--tref", "35C"]).unwrap();
    let w: Wlf = o.material.wlf;
    assert_eq!(w.t_ref_c, 35.0);
    assert!(o
        .material
        .fit
        .notes
        .iter()
        .any(|n| n.contains("not a measured temperature")));
    for t in [-20.0, 0.0, 30.0, 35.0, 80.0, 140.0] {
        let expected = SYNTH_WLF.log10_at(t) - SYNTH_WLF.log10_at(35.0);
        assert!(
            (w.log10_at(t) - expected).abs() < 0.03,
            "{t} C: {} vs {expected}",
            w.log10_at(t)
        );
    }
}

#[test]
fn test_given_shift_factors_skip_shifting() {
    let dir = scratch("shift-file");
    let mut table = String::from("T,log_aT\n");
    for i in 0..17 {
        let t = -20.0 + 10.0 * i as f64;
        table.push_str(&format!("{t},{}\n", SYNTH_WLF.log10_at(t)));
    }
    let sf = common::write(&dir, "shifts.csv", &table);
    let o = fit(&synthetic(&dir), &dir, &["--shift-factors", &sf]).unwrap();
    let log_at = &o.fit.log_at;
    assert!((log_at[0] - SYNTH_WLF.log10_at(-20.0)).abs() < 1e-12);
    assert!(o.fit.log_at_pairwise.is_empty());
    assert!(
        o.material.fit.rms_log10_loss < 0.0086,
        "{:?}",
        o.material.fit
    );
}

#[test]
fn test_tensile_moduli_convert_to_shear() {
    // E = 2 G (1 + nu): the same set as tensile moduli with nu = 0.45 gives the same fit.
    let dir = scratch("tensile");
    let mut text = String::new();
    for line in roadgrip_prony::stage::DEFAULT_RHEOLOGY.lines() {
        let c: Vec<&str> = line.split(',').collect();
        match c[0].parse::<f64>() {
            Ok(_) => {
                let e = |s: &str| s.parse::<f64>().unwrap() * 2.9;
                text.push_str(&format!("{},{},{:e},{:e}\n", c[0], c[1], e(c[2]), e(c[3])));
            }
            Err(_) if is_comment(line) => {}
            Err(_) => text.push_str("temperature_c,frequency_hz,storage_pa,loss_pa\n"),
        }
    }
    let input = common::write(&dir, "dma.csv", &text);
    let shear = fit(&synthetic(&dir), &dir, &[]).unwrap();
    let tensile = fit(&input, &dir, &["--modulus", "tensile", "--poisson", "0.45"]).unwrap();
    assert!((tensile.material.g_inf_pa / shear.material.g_inf_pa - 1.0).abs() < 1e-6);
    assert!((tensile.material.g0() / shear.material.g0() - 1.0).abs() < 1e-6);
}

#[test]
fn test_grouping_by_temperature_tolerates_wandering_temperatures() {
    // Measured temperatures wander by tenths of a degree; without a Set column the points still
    // form 17 isotherms.
    let dir = scratch("wander");
    let mut text = String::new();
    let mut k = 0u32;
    for line in roadgrip_prony::stage::DEFAULT_RHEOLOGY.lines() {
        let c: Vec<&str> = line.splitn(2, ',').collect();
        match c[0].parse::<f64>() {
            Ok(t) => {
                k += 1;
                let dt = 0.3 * ((k % 5) as f64 - 2.0) / 2.0;
                text.push_str(&format!("{},{}\n", t + dt, c[1]));
            }
            Err(_) => text.push_str(&format!("{line}\n")),
        }
    }
    let o = fit(&common::write(&dir, "w.csv", &text), &dir, &[]).unwrap();
    assert_eq!(o.material.fit.n_isotherms, 17);
}

#[test]
fn test_synthetic_set_regenerates_bit_for_bit() {
    let text = roadgrip_prony::synth::synthetic_csv(&SynthArgs::default());
    assert_eq!(text, roadgrip_prony::stage::DEFAULT_RHEOLOGY);
}

#[test]
fn test_reference_temperature_outside_the_data() {
    // T_ref = -40 C lies 20 K below the coldest isotherm: the shifts' zero is placed by the WLF
    // fit. The card's shift must equal the set's WLF re-referenced to -40 C, and the model as
    // written must fit as well as at T_ref = 30 C.
    let dir = scratch("tref-40");
    let o = fit(&synthetic(&dir), &dir, &["--tref", "-40C"]).unwrap();
    let w = o.material.wlf;
    for t in [-20.0, 0.0, 30.0, 80.0, 140.0] {
        let expected = SYNTH_WLF.log10_at(t) - SYNTH_WLF.log10_at(-40.0);
        assert!(
            (w.log10_at(t) - expected).abs() < 0.03,
            "{t} C: {} vs {expected}",
            w.log10_at(t)
        );
    }
    assert!(
        o.material.fit.rms_log10_loss_wlf < 0.0086,
        "{:?}",
        o.material.fit
    );
}
