//! A DMA-like data set unlike the synthetic Table 2.1 one: a tensile two-header-row export
//! (`f,E_stor,E_loss,T,Set` / `Hz,MPa,MPa,C,-`) of a rubber with a broad continuous relaxation
//! spectrum (73 log-normally weighted Maxwell branches, 1e-14 .. 1e4 s), WLF shift with the
//! "universal" c1 = 17.4, c2 = 51.6 K at -10 C, isotherms every 5 C from -30 to 80 C with
//! temperatures wandering by +-0.3 C, 12 frequencies 0.1 .. 30 Hz, 3 % noise on E' and E'' and
//! 1 % isotherm-to-isotherm scatter. The target for measured DMA data: RMS log10 error
//! of G'' at most 0.10 decades and of G' at most 0.03 with the default method.

mod common;

use common::{fit, scratch, write};
use roadgrip_state::rng::SplitMix64;
use std::fmt::Write;

fn dma_csv(seed: u64) -> String {
    let mut rng = SplitMix64::new(seed);
    let taus: Vec<f64> = (0..73)
        .map(|i| 10f64.powf(-14.0 + 0.25 * i as f64))
        .collect();
    let w: Vec<f64> = taus
        .iter()
        .map(|t| (-(t.log10() + 6.0).powi(2) / (2.0 * 2.2 * 2.2)).exp())
        .collect();
    let sum: f64 = w.iter().sum();
    let g: Vec<f64> = w.iter().map(|v| 2e9 * v / sum).collect();
    let log_at = |t: f64| -17.4 * (t + 10.0) / (51.6 + t + 10.0);
    let mut s = String::from("f,E_stor,E_loss,T,Set\nHz,MPa,MPa,C,-\n");
    for (set, t0) in (-30..=80).step_by(5).enumerate() {
        let t = t0 as f64 + 0.6 * (rng.uniform() - 0.5);
        let a = 10f64.powf(log_at(t));
        let vertical = 1.0 + 0.01 * rng.normal();
        for k in 0..12 {
            let f = 0.1 * 300f64.powf(k as f64 / 11.0);
            let om = std::f64::consts::TAU * f * a;
            let (mut e1, mut e2) = (6e6, 0.0);
            for (gk, tk) in g.iter().zip(&taus) {
                let x = om * tk;
                e1 += gk * x * x / (1.0 + x * x);
                e2 += gk * x / (1.0 + x * x);
            }
            e1 *= vertical * (1.0 + 0.03 * rng.normal());
            e2 *= vertical * (1.0 + 0.03 * rng.normal());
            let _ = writeln!(s, "{f:.5e},{:.6e},{:.6e},{t:.2},{set}", e1 / 1e6, e2 / 1e6);
        }
    }
    s
}

#[test]
fn test_dma_like_broad_spectrum_meets_the_measured_data_target() {
    for seed in [1, 2, 3] {
        let dir = scratch(&format!("dma-{seed}"));
        let input = write(&dir, "dma.csv", &dma_csv(seed));
        let o = fit(&input, &dir, &[]).unwrap();
        let f = &o.material.fit;
        assert_eq!(f.n_isotherms, 23);
        // Both the master curve with the measured shifts and the model as written.
        for (what, gs, gl) in [
            ("measured shifts", f.rms_log10_storage, f.rms_log10_loss),
            ("WLF", f.rms_log10_storage_wlf, f.rms_log10_loss_wlf),
        ] {
            assert!(
                gs <= 0.03 && gl <= 0.10,
                "seed {seed}, {what}: G' {gs}, G'' {gl}"
            );
        }
        // The WLF of the card, re-referenced from -10 C to 30 C: c1 = 17.4 * 51.6 / 91.6,
        // c2 = 91.6 K, within 5 %.
        let (c1, c2) = (17.4 * 51.6 / 91.6, 91.6);
        assert!(
            (o.material.wlf.c1 / c1 - 1.0).abs() < 0.05,
            "c1 {}",
            o.material.wlf.c1
        );
        assert!(
            (o.material.wlf.c2_k / c2 - 1.0).abs() < 0.05,
            "c2 {}",
            o.material.wlf.c2_k
        );
    }
}
