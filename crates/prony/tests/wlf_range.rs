//! WLF constants stay inside their physical range (c1 2 .. 50, c2 20 .. 400 K at T_ref), and
//! a fit whose shifts no WLF inside it can follow says so. Data: the thesis Table 2.1 terms
//! shifted by log10 aT = -0.12 (T - 30 C), a straight line (the WLF limit c2 -> infinity with
//! c1 / c2 = 0.12 per K), which an unbounded fit meets only with constants such as
//! c1 = 500, c2 = 4000 K.

mod common;

use common::{fit, scratch, write};
use roadgrip_prony::synth::{TABLE_2_1, TABLE_2_1_G_INF};
use roadgrip_prony::wlf_fit::{C1_RANGE, C2_RANGE_K};
use std::fmt::Write;

fn linear_shift_csv() -> String {
    let mut s = String::from("temperature_c,frequency_hz,storage_pa,loss_pa\n");
    for it in 0..9 {
        let t = -10.0 + 10.0 * it as f64;
        let a = 10f64.powf(-0.12 * (t - 30.0));
        for k in 0..10 {
            let f = 0.01 * 5000f64.powf(k as f64 / 9.0);
            let w = std::f64::consts::TAU * f * a;
            let (mut gs, mut gl) = (TABLE_2_1_G_INF, 0.0);
            for (g, tau) in TABLE_2_1 {
                let x = w * tau;
                gs += g * x * x / (1.0 + x * x);
                gl += g * x / (1.0 + x * x);
            }
            let _ = writeln!(s, "{t},{f:.6e},{gs:.6e},{gl:.6e}");
        }
    }
    s
}

#[test]
fn test_straight_line_shifts_keep_wlf_in_physical_range_and_say_a_wlf_cannot_follow() {
    let dir = scratch("wlf-range");
    let input = write(&dir, "lin.csv", &linear_shift_csv());
    let o = fit(&input, &dir, &[]).unwrap();
    let w = o.material.wlf;
    assert!(
        (C1_RANGE.0..=C1_RANGE.1).contains(&w.c1)
            && (C2_RANGE_K.0..=C2_RANGE_K.1).contains(&w.c2_k),
        "{w:?}"
    );
    let note = o
        .material
        .fit
        .notes
        .iter()
        .find(|n| n.contains("a WLF cannot follow the measured shifts"))
        .unwrap_or_else(|| panic!("no note: {:?}", o.material.fit.notes));
    assert!(
        note.contains("refined together") && note.contains("departs from them"),
        "{note}"
    );
    // What the card holds is still usable: the model as written within the target for
    // measured data (0.05 decades in the storage, 0.10 in the loss modulus) over -10 .. 70 C.
    let f = &o.material.fit;
    assert!(
        f.rms_log10_storage_wlf < 0.05 && f.rms_log10_loss_wlf < 0.10,
        "{f:?}"
    );
}
