//! Benchmark of the whole `prony-fit` run on two 210-point, 21-isotherm files: the synthetic
//! Table 2.1 DSR set at -20 .. 180 C every 10 C, 10 frequencies 0.01 .. 50 Hz, and the DMA-like
//! tensile set through the glass transition (`data/rheology/dma_tensile_glass_transition_synthetic.csv`,
//! the pyvisco layout of a real export): parse, shift, fit and write every output but the plots,
//! repeated; prints the wall and CPU time per run and the peak resident memory of the process.
//!
//! `cargo run --release -p roadgrip-prony --example bench_prony`

use clap::Parser;
use roadgrip_prony::cli::{run, Args};
use roadgrip_prony::csv_input::{read_isotherms, ReadOptions};
use roadgrip_prony::fit::fit;
use roadgrip_prony::outputs::{master_curve, material, model_curve};
use roadgrip_prony::synth::{synthetic_csv, SynthArgs};
use roadgrip_state::table::uncommented_lines;
use std::time::Instant;

/// Peak resident set size of this process, kB (Linux /proc; 0 elsewhere).
fn peak_rss_kb() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|v| v.parse().ok())
        })
        .unwrap_or(0)
}

/// CPU time (user + system) of this process so far, s (Linux /proc; 0 elsewhere).
fn cpu_time_s() -> f64 {
    std::fs::read_to_string("/proc/self/stat")
        .ok()
        .and_then(|s| {
            // Fields after the parenthesised command name; utime and stime are fields 14, 15.
            let rest = s.rsplit_once(')')?.1;
            let f: Vec<&str> = rest.split_whitespace().collect();
            let ticks: f64 = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
            Some(ticks / 100.0)
        })
        .unwrap_or(0.0)
}

/// The DMA-like tensile set through the glass transition (210 points), as committed.
const DMA: &str = include_str!("../../../data/rheology/dma_tensile_glass_transition_synthetic.csv");

fn main() {
    let dir = std::env::temp_dir().join(format!("roadgrip-prony-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("bench directory");
    let dsr = synthetic_csv(&SynthArgs {
        out: dir.join("dsr210.csv"),
        t_min: -20.0,
        t_max: 180.0,
        t_step: 10.0,
        points: 10,
        ..SynthArgs::default()
    });
    bench(&dir, "dsr210.csv", &dsr, 1, "synthetic Table 2.1 DSR set");
    bench(
        &dir,
        "dma210.csv",
        DMA,
        2,
        "DMA-like tensile set through the glass transition",
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// Time `runs` fits of `text` (with `header_rows` header rows after the comments).
fn bench(dir: &std::path::Path, name: &str, text: &str, header_rows: usize, what: &str) {
    let input = dir.join(name);
    std::fs::write(&input, text).expect("write the input");
    let rows = uncommented_lines(text).count() - header_rows;
    let out = dir.join("out");
    let args = Args::try_parse_from([
        "prony-fit",
        input.to_str().expect("utf-8 path"),
        "--out",
        out.to_str().expect("utf-8 path"),
        "--no-plots",
    ])
    .expect("valid arguments");
    let runs = 50;
    // The computation alone (parse, shift, fit, build every output in memory).
    let mut compute = Vec::with_capacity(runs);
    let cpu0 = cpu_time_s();
    let mut isotherms = 0;
    for _ in 0..runs {
        let t = Instant::now();
        let reading = read_isotherms(
            name,
            text,
            &ReadOptions {
                modulus: None,
                poisson: 0.45,
                temperature_tolerance_c: 1.0,
            },
        )
        .expect("parse");
        isotherms = reading.isotherms.len();
        let opts = args.config().expect("options");
        let f = fit(name, reading.isotherms, &opts.fit).expect("fit");
        let m = material(&f, "tread", 0.45, false);
        let bytes =
            master_curve(&f).to_csv().len() + model_curve(&f).to_csv().len() + m.terms.len();
        std::hint::black_box(bytes);
        compute.push(t.elapsed().as_secs_f64() * 1e3);
    }
    let compute_cpu_ms = (cpu_time_s() - cpu0) * 1e3 / runs as f64;
    compute.sort_by(f64::total_cmp);
    let mut times = Vec::with_capacity(runs);
    let cpu1 = cpu_time_s();
    let mut summary = None;
    for _ in 0..runs {
        let t = Instant::now();
        summary = Some(run(&args).expect("the benchmark run"));
        times.push(t.elapsed().as_secs_f64() * 1e3);
    }
    let run_cpu_ms = (cpu_time_s() - cpu1) * 1e3 / runs as f64;
    times.sort_by(f64::total_cmp);
    let s = summary.expect("at least one run");
    println!(
        "prony-fit benchmark, {what}: {rows} points, {isotherms} isotherms, {runs} runs (all outputs but plots)"
    );
    println!(
        "  wall time per run: min {:.2} ms, median {:.2} ms, max {:.2} ms",
        times[0],
        times[runs / 2],
        times[runs - 1]
    );
    println!("  CPU time per run (user + system, load-independent): {run_cpu_ms:.1} ms");
    println!(
        "  of which computation (parse, shift, fit, outputs in memory): min {:.2} ms, median {:.2} ms",
        compute[0],
        compute[runs / 2]
    );
    println!("  CPU time per computation: {compute_cpu_ms:.1} ms");
    println!(
        "  peak resident memory of the process: {:.1} MB",
        peak_rss_kb() as f64 / 1024.0
    );
    for q in [
        "n_terms",
        "rms_log10_storage_wlf",
        "rms_log10_loss_wlf",
        "wlf_c1",
        "wlf_c2",
    ] {
        println!("  {q} = {}", s.get(q).unwrap_or("?"));
    }
}
