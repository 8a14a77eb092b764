//! How the error of the model as written (terms + WLF of `material.inp`) grows as the number of
//! Prony terms is capped (`--max-terms N`, N = 4, 6, 8, 12 and the default of one per decade of
//! the reduced-time window), on the synthetic PIARC DSR set and the DMA-like set through the
//! glass transition. Prints the table of docs/validation.md.
//!
//! `cargo run --release -p roadgrip-prony --example term_count` (from the repository root)

use clap::Parser;
use roadgrip_prony::cli::{run_outcome, Args};
use roadgrip_prony::fit::default_max_terms;

fn main() {
    let sets = [
        (
            "PIARC DSR (synthetic)",
            "data/rheology/piarc_sbr_dsr_synthetic.csv",
        ),
        (
            "DMA through T_g (synthetic)",
            "data/rheology/dma_tensile_glass_transition_synthetic.csv",
        ),
    ];
    let dir = std::env::temp_dir().join(format!("roadgrip-prony-terms-{}", std::process::id()));
    let out = dir.display().to_string();
    println!(
        "| data | --max-terms | terms | RMS log10 storage | RMS log10 loss | max log10 storage | \
         max log10 loss | c1 | c2 (K) |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for (name, file) in sets {
        for cap in [None, Some(12), Some(8), Some(6), Some(4)] {
            let mut argv = vec!["prony-fit", file, "--out", &out, "--no-plots"];
            let n = cap.map(|c: usize| c.to_string());
            if let Some(n) = &n {
                argv.extend(["--max-terms", n]);
            }
            let o = run_outcome(&Args::try_parse_from(argv).expect("arguments"))
                .expect("the fit")
                .0;
            let f = &o.fit;
            let label = match cap {
                Some(c) => c.to_string(),
                None => format!(
                    "default (1 per decade: {} over the final window)",
                    default_max_terms(f.tau_window_s)
                ),
            };
            println!(
                "| {name} | {label} | {} | {:.4} | {:.4} | {:.4} | {:.4} | {:.3} | {:.1} |",
                o.material.terms.len(),
                f.err_wlf.rms_storage,
                f.err_wlf.rms_loss,
                f.err_wlf.max_storage,
                f.err_wlf.max_loss,
                f.wlf.c1,
                f.wlf.c2_k
            );
        }
    }
    let _ = std::fs::remove_dir_all(dir);
}
