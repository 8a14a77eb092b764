//! Gauss-point updates per second of the viscoelastic rubber with 8 and 12 Prony terms (and of
//! neo-Hooke for scale), single thread: `cargo run --release -p roadgrip-fem --example
//! material_bench`. Each update reads one point's previous history and writes its new one
//! (double-buffered), over a block of 1 000 points (history in cache) and of 200 000 points
//! (history streamed through memory, as in the assembly of a 25 000-element mesh).

use roadgrip_fem::material::{Constitutive, NeoHooke, Viscoelastic};
use roadgrip_state::material::{FitReport, Material, PronyTerm, Sourced, Wlf};
use std::hint::black_box;
use std::time::Instant;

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

/// Updates per second of `law` over passes over `points` points, 4 million updates in all.
fn rate<M: Constitutive>(law: &M, points: usize) -> f64 {
    let passes = 4_000_000 / points;
    let len = law.history_len();
    let mut prev = vec![0.0; points * len];
    let mut next = vec![0.0; points * len];
    let mut sink = 0.0;
    let t0 = Instant::now();
    for pass in 0..passes {
        for p in 0..points {
            let r = law.update(
                0,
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
    (passes * points) as f64 / secs
}

fn main() {
    let nh = NeoHooke::from_g_nu(1.0e6, 0.45);
    let sizes = [1_000, 200_000];
    let show = |name: &str, r: [f64; 2]| {
        println!(
            "{name:<26} {:.2e} updates/s (in cache), {:.2e} updates/s (streamed)",
            r[0], r[1]
        );
    };
    show("neo-Hooke (no history)", sizes.map(|n| rate(&nh, n)));
    for n in [8, 12] {
        let v = Viscoelastic::from_material(&rubber(n), 30.0).expect("a valid material");
        let step = v.step(1e-3);
        show(
            &format!("viscoelastic, {n} terms"),
            sizes.map(|p| rate(&step, p)),
        );
        // the per-step coefficients (one exp and one expm1 per term), once per element and step
        let reps = 200_000;
        let t0 = Instant::now();
        let mut g = 0.0;
        for i in 0..reps {
            g += v.step(1e-3 * (1.0 + 1e-6 * i as f64)).g_alg();
        }
        black_box(g);
        println!(
            "{:<26} {:.2e} per s ({} f64 of history per point)",
            format!("  step coefficients, {n}"),
            reps as f64 / t0.elapsed().as_secs_f64(),
            v.history_len()
        );
    }
}
