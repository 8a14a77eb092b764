//! CalculiX reads the exported Abaqus input and inflates the tire: the test runs `ccx` on an
//! inflation-only model (rim fixed, 200 kPa on the cavity) when `ccx` is on PATH and checks
//! from its .dat output that the displacements are finite and the tread grows radially.
//! Ignored by default (needs `ccx`); `-- --ignored` runs it,
//! and `roadgrip_state::reference_program` says what happens when `ccx` is missing.

use roadgrip_state::reference_program::ccx_or_skip;
use roadgrip_tiremesh::export_inp::{inp_2d, inp_3d, Inflation, Rubber};
use roadgrip_tiremesh::mesh::{build, RevolveOptions};
use roadgrip_tiremesh::presets::preset;
use std::path::Path;
use std::process::Command;

/// Displacements (node, u) of the last block of `.dat`.
fn last_displacements(dat: &str) -> Vec<(u32, [f64; 3])> {
    let mut out = Vec::new();
    let mut inside = false;
    for line in dat.lines() {
        if line.contains("displacements") {
            out.clear();
            inside = true;
            continue;
        }
        let f: Vec<&str> = line.split_whitespace().collect();
        if inside && f.len() == 4 {
            if let (Ok(n), Ok(a), Ok(b), Ok(c)) = (
                f[0].parse::<u32>(),
                f[1].parse::<f64>(),
                f[2].parse::<f64>(),
                f[3].parse::<f64>(),
            ) {
                out.push((n, [a, b, c]));
            }
        }
    }
    out
}

fn run_ccx(dir: &Path, stem: &str) -> String {
    let out = Command::new("ccx")
        .arg("-i")
        .arg(stem)
        .current_dir(dir)
        .output()
        .expect("ccx runs");
    let log = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(out.status.success(), "ccx failed:\n{log}");
    assert!(!log.contains("*ERROR"), "ccx reported an error:\n{log}");
    std::fs::read_to_string(dir.join(format!("{stem}.dat"))).expect("ccx wrote a .dat file")
}

#[test]
#[ignore = "needs CalculiX (ccx): run with -- --ignored (CI does)"]
fn test_ccx_inflates_the_exported_piarc_section_and_tire() {
    if !ccx_or_skip("test_ccx_inflates_the_exported_piarc_section_and_tire") {
        return;
    }
    let (mut spec, _) = preset("piarc-165r15").unwrap();
    spec.mesh.element_size_m = 0.02;
    spec.mesh.tread_layers = 1;
    let (m, _) = build(
        &spec,
        RevolveOptions {
            segments: 6,
            contact_arc_deg: 360.0,
            contact_segments: None,
        },
    )
    .unwrap();
    let rubber = Rubber::from_defaults(&spec.rubber);
    // The section file has no rebar elements (rubber only), so it is inflated gently; the 3D
    // file carries the membranes and takes the full 200 kPa.
    let inf = Some(Inflation { pressure_pa: 20e3 });
    let dir = std::env::temp_dir().join(format!("roadgrip-ccx-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();

    // Axisymmetric: u1 is radial; the crown node on the centre line must move outwards.
    std::fs::write(dir.join("tire2d.inp"), inp_2d(&m, &rubber, inf)).unwrap();
    let u = last_displacements(&run_ccx(&dir, "tire2d"));
    assert!(!u.is_empty(), "displacements of TREAD_SURFACE printed");
    assert!(u.iter().all(|(_, d)| d.iter().all(|x| x.is_finite())));
    let crown = m
        .mesh2d
        .nodes
        .iter()
        .enumerate()
        .max_by(|a, b| a.1[0].total_cmp(&b.1[0]))
        .map(|(i, _)| i as u32 + 1)
        .unwrap();
    let ur = u
        .iter()
        .find(|(n, _)| *n == crown)
        .expect("crown node printed")
        .1[0];
    println!(
        "2D: crown radial growth {:.3} mm at 20 kPa (rubber only)",
        ur * 1e3
    );
    assert!(
        ur > 0.0 && ur < 0.05,
        "crown grows outwards by a plausible amount: {ur} m"
    );

    // 3D: the node at the bottom of the crown moves down (-z, away from the axle).
    let inf = Some(Inflation { pressure_pa: 200e3 });
    std::fs::write(dir.join("tire3d.inp"), inp_3d(&m, &rubber, inf).unwrap()).unwrap();
    let u = last_displacements(&run_ccx(&dir, "tire3d"));
    let m3 = m.mesh3d.as_ref().unwrap();
    let bottom = m3
        .nodes
        .iter()
        .enumerate()
        .min_by(|a, b| a.1[2].total_cmp(&b.1[2]))
        .map(|(i, _)| i as u32 + 1)
        .unwrap();
    let uz = u
        .iter()
        .find(|(n, _)| *n == bottom)
        .expect("bottom node printed")
        .1[2];
    println!(
        "3D: bottom crown radial growth {:.3} mm at 200 kPa",
        -uz * 1e3
    );
    assert!(u.iter().all(|(_, d)| d.iter().all(|x| x.is_finite())));
    assert!(-uz > 0.0 && -uz < 0.05, "crown grows outwards: {uz} m");
    let _ = std::fs::remove_dir_all(&dir);
}
