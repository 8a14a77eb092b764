//! A DMA-like tensile data set through the glass transition, made to behave like a real
//! instrument export where no measured file may be committed: 21 isotherms every 6 C from
//! -50 to +70 C, 10 frequencies 0.1 .. 30 Hz each (210 points), in the pyvisco layout
//! `f,E_stor,E_loss,T,Set` with the units row `Hz,MPa,MPa,C,-`.
//!
//! The material (tensile, reference T_g = -20 C):
//! - relaxation spectrum: a skewed log-normal glass transition (E_g - E_r = 2.6 GPa; peak at
//!   tau = 0.3 s, 2.6 decades wide towards short times, 1.2 towards long times) plus a weak
//!   filler tail (7 MPa around 1e4 s, 2.5 decades wide), 0.1-decade branches over 1e-16 .. 1e9 s;
//!   rubbery E_r = 3 MPa: E' spans three decades, 3 MPa .. 2.6 GPa;
//! - shift: WLF above T_g (c1 = 13.5, c2 = 45 K at T_g), Arrhenius below (E_a = 250 kJ/mol),
//!   blended over a few kelvin (logistic weight, 3 K wide): a kink at T_g that no single WLF
//!   follows, as in measured data;
//! - what an instrument adds: each sweep up to +-0.5 C off its set point and each point a
//!   further +-0.1 C (written with one decimal, as exports do), 1.5 % isotherm-to-isotherm scatter of both moduli (clamping, thermal
//!   expansion), 1.5 % noise on E' and 3 % on E'' (SplitMix64, seed 13).
//!
//! `prony-fit synth-dma --out data/rheology/dma_tensile_glass_transition_synthetic.csv`
//! regenerates the committed file bit for bit.

use roadgrip_state::rng::SplitMix64;
use std::fmt::Write;

/// Glass-transition (shift reference) temperature, degC.
pub const T_G_C: f64 = -20.0;
/// WLF constants of the shift above T_g (at T_g).
pub const WLF_C1_AT_TG: f64 = 13.5;
pub const WLF_C2_AT_TG_K: f64 = 45.0;
/// Activation energy of the shift below T_g, J/mol.
pub const ARRHENIUS_EA_J_MOL: f64 = 250e3;
/// Width of the blend between the two shift laws, K.
const BLEND_K: f64 = 3.0;
/// Rubbery (long-term) and glassy tensile moduli, Pa.
pub const E_RUBBER_PA: f64 = 3e6;
pub const E_GLASS_PA: f64 = 2.6e9;
/// Weak long-time (filler) component, Pa.
const E_TAIL_PA: f64 = 7e6;
/// Gas constant, J/(mol K).
const R_GAS: f64 = 8.314_462_618;

/// log10 aT of the material at `t_c` (reference T_g): the blend of the WLF (above T_g) and the
/// Arrhenius (below) laws, each zero at T_g.
pub fn log10_at(t_c: f64) -> f64 {
    let d = t_c - T_G_C;
    let wlf = -WLF_C1_AT_TG * d / (WLF_C2_AT_TG_K + d);
    let t_k = t_c + 273.15;
    let tg_k = T_G_C + 273.15;
    let arrhenius =
        ARRHENIUS_EA_J_MOL / (std::f64::consts::LN_10 * R_GAS) * (1.0 / t_k - 1.0 / tg_k);
    let s = 1.0 / (1.0 + (-d / BLEND_K).exp());
    s * wlf + (1.0 - s) * arrhenius
}

/// The Maxwell branches (E_k Pa, tau_k s) of the spectrum at T_g.
pub fn spectrum() -> Vec<(f64, f64)> {
    let logs: Vec<f64> = (0..=250).map(|i| -16.0 + 0.1 * i as f64).collect();
    let peak = 0.3f64.log10();
    let glass: Vec<f64> = logs
        .iter()
        .map(|&x| {
            let s = if x < peak { 2.6 } else { 1.2 };
            (-(x - peak).powi(2) / (2.0 * s * s)).exp()
        })
        .collect();
    let tail: Vec<f64> = logs
        .iter()
        .map(|&x| (-(x - 4.0).powi(2) / (2.0 * 2.5 * 2.5)).exp())
        .collect();
    let (sg, st): (f64, f64) = (glass.iter().sum(), tail.iter().sum());
    logs.iter()
        .enumerate()
        .map(|(i, &x)| {
            (
                (E_GLASS_PA - E_RUBBER_PA - E_TAIL_PA) * glass[i] / sg + E_TAIL_PA * tail[i] / st,
                10f64.powf(x),
            )
        })
        .collect()
}

/// (E', E'') of the material, Pa, at reduced angular frequency `w` (rad/s, at T_g).
pub fn moduli(spectrum: &[(f64, f64)], w: f64) -> (f64, f64) {
    let (mut e1, mut e2) = (E_RUBBER_PA, 0.0);
    for (e, tau) in spectrum {
        let x = w * tau;
        let d = 1.0 / (1.0 + x * x);
        e1 += e * x * x * d;
        e2 += e * x * d;
    }
    (e1, e2)
}

/// The seed of the committed file.
pub const SEED: u64 = 13;

/// The CSV text of the DMA-like set for `seed`.
pub fn dma_csv(seed: u64) -> String {
    let mut rng = SplitMix64::new(seed);
    let spec = spectrum();
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# DMA-like tensile frequency sweeps through the glass transition (synthetic, roadgrip \
         crates/prony/src/synth_dma.rs, seed {seed}): skewed log-normal spectrum, E' 3 MPa .. 2.6 GPa,"
    );
    let _ = writeln!(
        s,
        "# shift WLF c1 = {WLF_C1_AT_TG}, c2 = {WLF_C2_AT_TG_K} K above T_g = {T_G_C} C, \
         Arrhenius E_a = {} kJ/mol below; T +-0.5 C per sweep, +-0.1 C per point, 1.5 % isotherm scatter, noise 1.5 % E', 3 % E''.",
        ARRHENIUS_EA_J_MOL / 1e3
    );
    let _ = writeln!(
        s,
        "# Regenerate: prony-fit synth-dma --out FILE --seed {seed}"
    );
    s.push_str("f,E_stor,E_loss,T,Set\nHz,MPa,MPa,C,-\n");
    for set in 0..21 {
        let nominal = -50.0 + 6.0 * set as f64;
        let vertical = 1.0 + 0.015 * rng.normal();
        let offset = rng.uniform() - 0.5;
        for k in 0..10 {
            let t = ((nominal + offset + 0.2 * (rng.uniform() - 0.5)) * 10.0).round() / 10.0;
            let f = 0.1 * 300f64.powf(k as f64 / 9.0);
            let w = std::f64::consts::TAU * f * 10f64.powf(log10_at(t));
            let (e1, e2) = moduli(&spec, w);
            let e1 = e1 * vertical * (1.0 + 0.015 * rng.normal());
            let e2 = e2 * vertical * (1.0 + 0.03 * rng.normal());
            let _ = writeln!(
                s,
                "{f:.6},{:.6},{:.6},{t:.1},{}",
                e1 / 1e6,
                e2 / 1e6,
                set + 1
            );
        }
    }
    s
}

/// What `prony-fit synth-dma` writes.
#[derive(Debug, Clone, clap::Args)]
pub struct SynthDmaArgs {
    /// Output CSV file.
    #[arg(long)]
    pub out: std::path::PathBuf,
    /// Seed of the SplitMix64 generator.
    #[arg(long, default_value_t = SEED)]
    pub seed: u64,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shift_is_zero_at_tg_and_the_storage_modulus_spans_three_decades() {
        assert!(log10_at(T_G_C).abs() < 1e-12);
        let spec = spectrum();
        let (lo, _) = moduli(&spec, 1e-12);
        let (hi, _) = moduli(&spec, 1e12);
        assert!((lo / E_RUBBER_PA - 1.0).abs() < 0.01, "{lo}");
        assert!((hi / E_GLASS_PA - 1.0).abs() < 0.01, "{hi}");
    }
}
