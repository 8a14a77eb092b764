//! The synthetic DSR data set: isotherms computed from a known Prony series and WLF shift
//! (thesis Table 2.1: PIARC 165R15 tread, SBR 1712, T_ref = 30 C; WLF c1 = 8.86,
//! c2 = 101.6 K), with seeded multiplicative Gaussian noise on G' and G''. The file it writes
//! is `data/rheology/piarc_sbr_dsr_synthetic.csv`, regenerated bit for bit by
//! `prony-fit synth --out data/rheology/piarc_sbr_dsr_synthetic.csv`.

use roadgrip_state::material::Wlf;
use roadgrip_state::rng::SplitMix64;
use std::fmt::Write;

/// Thesis Table 2.1 (g_k in Pa, tau_k in s) and g_inf.
pub use roadgrip_state::material::{TABLE_2_1, TABLE_2_1_G_INF_PA as TABLE_2_1_G_INF};
/// The WLF shift stated for the synthetic set.
pub const SYNTH_WLF: Wlf = roadgrip_state::material::TABLE_2_1_WLF;

/// What to generate.
#[derive(Debug, Clone, clap::Args)]
pub struct SynthArgs {
    /// Output CSV file.
    #[arg(long)]
    pub out: std::path::PathBuf,
    /// Lowest temperature, degC.
    #[arg(long, default_value_t = -20.0, allow_negative_numbers = true)]
    pub t_min: f64,
    /// Highest temperature, degC.
    #[arg(long, default_value_t = 140.0)]
    pub t_max: f64,
    /// Temperature step, K.
    #[arg(long, default_value_t = 10.0)]
    pub t_step: f64,
    /// Frequencies per isotherm, log-spaced over 0.01 .. 50 Hz.
    #[arg(long, default_value_t = 12)]
    pub points: usize,
    /// Relative standard deviation of the multiplicative noise on G' and G''.
    #[arg(long, default_value_t = 0.01)]
    pub noise: f64,
    /// Seed of the SplitMix64 generator.
    #[arg(long, default_value_t = 2015)]
    pub seed: u64,
}

impl Default for SynthArgs {
    fn default() -> Self {
        SynthArgs {
            out: "piarc_sbr_dsr_synthetic.csv".into(),
            t_min: -20.0,
            t_max: 140.0,
            t_step: 10.0,
            points: 12,
            noise: 0.01,
            seed: 2015,
        }
    }
}

/// Lowest and highest frequency of the sweeps, Hz (thesis: DSR range 0.01-50 Hz).
pub const F_MIN_HZ: f64 = 0.01;
pub const F_MAX_HZ: f64 = 50.0;

/// The CSV text of the synthetic set.
pub fn synthetic_csv(a: &SynthArgs) -> String {
    let mut rng = SplitMix64::new(a.seed);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Synthetic DSR frequency sweeps of the PIARC 165R15 tread rubber (SBR 1712): thesis Table 2.1 \
         Prony terms, g_inf = 1.17e6 Pa, WLF c1 = 8.86, c2 = 101.6 K, T_ref = 30 C."
    );
    let _ = writeln!(
        s,
        "# {} .. {} C every {} K, {} frequencies {} .. {} Hz, multiplicative Gaussian noise {} \
         (SplitMix64 seed {}).",
        a.t_min, a.t_max, a.t_step, a.points, F_MIN_HZ, F_MAX_HZ, a.noise, a.seed
    );
    let _ = writeln!(
        s,
        "# Regenerate: prony-fit synth --out FILE --t-min {} --t-max {} --t-step {} --points {} --noise {} --seed {}",
        a.t_min, a.t_max, a.t_step, a.points, a.noise, a.seed
    );
    s.push_str("temperature_c,frequency_hz,storage_pa,loss_pa\n");
    let n_t = ((a.t_max - a.t_min) / a.t_step).round() as usize + 1;
    for it in 0..n_t {
        let t = a.t_min + a.t_step * it as f64;
        let at = 10f64.powf(SYNTH_WLF.log10_at(t));
        for k in 0..a.points {
            let f = F_MIN_HZ * (F_MAX_HZ / F_MIN_HZ).powf(k as f64 / (a.points.max(2) - 1) as f64);
            let w = std::f64::consts::TAU * f * at;
            let (mut gs, mut gl) = (TABLE_2_1_G_INF, 0.0);
            for (g, tau) in TABLE_2_1 {
                let x = w * tau;
                gs += g * x * x / (1.0 + x * x);
                gl += g * x / (1.0 + x * x);
            }
            gs *= 1.0 + a.noise * rng.normal();
            gl *= 1.0 + a.noise * rng.normal();
            let _ = writeln!(s, "{t},{f:.6e},{gs:.6e},{gl:.6e}");
        }
    }
    s
}
