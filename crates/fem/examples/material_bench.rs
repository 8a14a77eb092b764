//! Gauss-point updates per second of the viscoelastic rubber with 8 and 12 Prony terms (and of
//! neo-Hooke for scale), single thread: `cargo run --release -p roadgrip-fem --example
//! material_bench`. Each update reads one point's previous history and writes its new one
//! (double-buffered over a block of points the size of a mid-size mesh's, so the history
//! streams through memory as in a real assembly).

use roadgrip_fem::material::{Constitutive, NeoHooke, Viscoelastic};
use roadgrip_state::material::{FitReport, Material, PronyTerm, Sourced, Wlf};
use std::hint::black_box;
use std::time::Instant;

/// Points per pass (80k hex8 elements' worth would be 640k; 100k keeps the run short).
const POINTS: usize = 100_000;

fn rubber(n_terms: usize) -> Material {
    let s = |value| Sourced {
        value,
        source: "benchmark".into(),
    };
    Material {
        name: format!("bench-{n_terms}"),
        g_inf_pa: 1.0e6,
        // one term per decade from 1 us
        terms: (0..n_terms)
            .map(|k| PronyTerm {
                g_pa: 5.0e5,
                tau_s: 1e-6 * 10f64.powi(k as i32),
            })
            .collect(),
        wlf: Wlf {
            c1: 8.86,
            c2_k: 101.6,
            t_ref_c: 30.0,
        },
        poisson: s(0.45),
        density_kg_m3: s(1100.0),
        conductivity_w_mk: s(0.25),
        specific_heat_j_kgk: s(1800.0),
        fit: FitReport::default(),
    }
}

/// A different finite deformation gradient for every point and pass.
fn gradient(p: usize, pass: usize) -> [[f64; 3]; 3] {
    let s = 1e-3 * ((p * 7 + pass * 13) % 101) as f64;
    [
        [1.0 + s, 0.2 * s, -0.1 * s],
        [0.05 * s, 1.0 - 0.5 * s, 0.3 * s],
        [-0.2 * s, 0.1 * s, 1.0 + 0.25 * s],
    ]
}

/// Updates per second of `law` over `passes` passes of `POINTS` points.
fn rate<M: Constitutive>(law: &M, passes: usize) -> f64 {
    let len = law.history_len();
    let mut prev = vec![0.0; POINTS * len];
    let mut next = vec![0.0; POINTS * len];
    let mut sink = 0.0;
    let t0 = Instant::now();
    for pass in 0..passes {
        for p in 0..POINTS {
            let r = law.update(
                &gradient(p, pass),
                &prev[p * len..(p + 1) * len],
                &mut next[p * len..(p + 1) * len],
            );
            sink += r.tau[0][1] + r.mu_alg;
        }
        std::mem::swap(&mut prev, &mut next);
    }
    let secs = t0.elapsed().as_secs_f64();
    black_box(sink);
    (passes * POINTS) as f64 / secs
}

fn main() {
    let passes = 20;
    let nh = NeoHooke::from_g_nu(1.0e6, 0.45);
    println!(
        "neo-Hooke (no history):   {:.2e} updates/s",
        rate(&nh, passes)
    );
    for n in [8, 12] {
        let v = Viscoelastic::from_material(&rubber(n), 30.0).expect("a valid material");
        let step = v.step(1e-3);
        let r = rate(&step, passes);
        // the per-step coefficients (one exp per term), made once per element and step
        let t0 = Instant::now();
        let reps = 100_000;
        let mut g = 0.0;
        for i in 0..reps {
            g += v.step(1e-3 * (1.0 + 1e-6 * i as f64)).g_alg();
        }
        black_box(g);
        let coeff = reps as f64 / t0.elapsed().as_secs_f64();
        println!(
            "viscoelastic, {n:2} terms:  {r:.2e} updates/s ({} f64 history per point); \
             step coefficients {coeff:.2e}/s",
            v.history_len()
        );
    }
}
