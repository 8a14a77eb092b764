//! Tensile DMA-like data through the glass transition
//! (`data/rheology/dma_tensile_glass_transition_synthetic.csv`, made by `synth_dma`: 21
//! isotherms -50 .. +70 C, 210 points, E' over three decades, WLF above T_g and Arrhenius below,
//! temperature wander, isotherm scatter and noise). The card the stage writes (`material.inp`:
//! `*ELASTIC`, `*VISCOELASTIC` and `*TRS` WLF) is read back here and evaluated at every measured
//! point at the point's own temperature, without the fit code: it must meet the target
//! for measured data, 0.05 decades RMS in E' and 0.10 in E''.

mod common;

use common::{fit, scratch, write};
use roadgrip_prony::fit::default_max_terms;
use roadgrip_prony::synth_dma::{dma_csv, SEED};
use roadgrip_prony::wlf_fit::{C1_RANGE, C2_RANGE_K};
use roadgrip_state::table::uncommented_lines;
use std::f64::consts::TAU;

const FILE: &str =
    include_str!("../../../data/rheology/dma_tensile_glass_transition_synthetic.csv");

/// The Abaqus card as written: E_0, nu, (g_i, tau_i), (T_ref, c1, c2).
struct Card {
    e0: f64,
    terms: Vec<(f64, f64)>,
    wlf: (f64, f64, f64),
}

fn numbers(line: &str) -> Vec<f64> {
    line.split(',')
        .filter(|c| !c.trim().is_empty())
        .map(|c| c.trim().parse().expect("a number in the card"))
        .collect()
}

fn parse_card(text: &str) -> Card {
    let mut section = "";
    let (mut e0, mut terms, mut wlf) = (f64::NAN, Vec::new(), (f64::NAN, 0.0, 0.0));
    for line in text.lines().filter(|l| !l.starts_with("**")) {
        if line.starts_with('*') {
            section = line;
            continue;
        }
        let v = numbers(line);
        match section {
            "*ELASTIC, MODULI=INSTANTANEOUS" => e0 = v[0],
            "*VISCOELASTIC, TIME=PRONY" => {
                assert_eq!(v[1], 0.0, "bulk ratio k_i");
                terms.push((v[0], v[2]));
            }
            "*TRS, DEFINITION=WLF" => wlf = (v[0], v[1], v[2]),
            _ => {}
        }
    }
    Card { e0, terms, wlf }
}

impl Card {
    /// (E', E'') at frequency f (Hz) and temperature t (C), Pa.
    fn moduli(&self, f: f64, t: f64) -> (f64, f64) {
        let (t_ref, c1, c2) = self.wlf;
        let a = 10f64.powf(-c1 * (t - t_ref) / (c2 + t - t_ref));
        let w = TAU * f * a;
        let sum: f64 = self.terms.iter().map(|t| t.0).sum();
        let (mut e1, mut e2) = (1.0 - sum, 0.0);
        for &(g, tau) in &self.terms {
            let x = w * tau;
            e1 += g * x * x / (1.0 + x * x);
            e2 += g * x / (1.0 + x * x);
        }
        (self.e0 * e1, self.e0 * e2)
    }
}

/// (f Hz, E' Pa, E'' Pa, T C) of the committed file, read here without the stage's reader.
fn measured() -> Vec<[f64; 4]> {
    uncommented_lines(FILE)
        .skip(2)
        .map(|l| {
            let c: Vec<f64> = l.split(',').map(|v| v.parse().unwrap()).collect();
            [c[0], c[1] * 1e6, c[2] * 1e6, c[3]]
        })
        .collect()
}

#[test]
fn test_committed_dma_set_is_what_the_generator_makes() {
    assert_eq!(dma_csv(SEED), FILE);
    assert_eq!(measured().len(), 210);
}

#[test]
fn test_dma_through_glass_transition_card_as_written_within_0_05_and_0_10_decades() {
    let dir = scratch("dma-tg");
    let input = write(&dir, "dma.csv", FILE);
    let o = fit(&input, &dir, &[]).unwrap();
    let card = parse_card(&std::fs::read_to_string(dir.join("out/material.inp")).unwrap());
    let pts = measured();
    let (mut s1, mut s2) = (0.0, 0.0);
    for p in &pts {
        let (e1, e2) = card.moduli(p[0], p[3]);
        s1 += (e1 / p[1]).log10().powi(2);
        s2 += (e2 / p[2]).log10().powi(2);
    }
    let n = pts.len() as f64;
    let (rms1, rms2) = ((s1 / n).sqrt(), (s2 / n).sqrt());
    assert!(rms1 <= 0.05 && rms2 <= 0.10, "E' {rms1}, E'' {rms2}");
    // The report's headline is this model: the summary's first error rows are the `_wlf` ones
    // and agree with the card (the card is evaluated at each point's own temperature, the
    // report at the isotherm's mean, 0.1 C apart at most).
    let f = &o.material.fit;
    assert!(
        (f.rms_log10_storage_wlf - rms1).abs() < 0.005
            && (f.rms_log10_loss_wlf - rms2).abs() < 0.005,
        "report {} {}, card {rms1} {rms2}",
        f.rms_log10_storage_wlf,
        f.rms_log10_loss_wlf
    );
    let summary = std::fs::read_to_string(dir.join("out/summary.csv")).unwrap();
    let first_error = summary
        .lines()
        .find(|l| l.starts_with("rms_log10"))
        .unwrap();
    assert!(
        first_error.starts_with("rms_log10_storage_wlf,"),
        "{summary}"
    );
    // WLF constants inside the physical range.
    let (_, c1, c2) = card.wlf;
    assert!(
        (C1_RANGE.0..=C1_RANGE.1).contains(&c1) && (C2_RANGE_K.0..=C2_RANGE_K.1).contains(&c2),
        "c1 {c1}, c2 {c2}"
    );
    // At most one term per decade of the reduced-time window.
    assert!(
        card.terms.len() <= default_max_terms(f.tau_window_s),
        "{}",
        card.terms.len()
    );
}

#[test]
fn test_max_terms_caps_the_series_of_the_dma_set() {
    for n in [4, 8] {
        let dir = scratch(&format!("dma-cap-{n}"));
        let input = write(&dir, "dma.csv", FILE);
        let o = fit(&input, &dir, &["--max-terms", &n.to_string()]).unwrap();
        assert!(
            o.material.terms.len() <= n,
            "{n}: {}",
            o.material.terms.len()
        );
    }
}
