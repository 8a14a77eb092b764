//! The other inputs of `pave-surface` end to end: a synthetic CT stack written with
//! `--write-ct` and read back with `--ct`, a CSV height map and an XYZ file with a known MPD.

use clap::Parser;
use roadgrip_pavement::cli::{run, Args};
use roadgrip_state::read_document;
use roadgrip_state::surface::Surface;
use std::path::PathBuf;

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("roadgrip-pave-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn args(list: &[&str]) -> Args {
    Args::parse_from(std::iter::once("pave-surface").chain(list.iter().copied()))
}

fn num(s: &roadgrip_state::summary::Summary, q: &str) -> f64 {
    s.get(q).unwrap().parse().unwrap()
}

#[test]
fn test_ct_round_trip_through_the_command_line() {
    let d = dir("ct");
    let (gen, slices, back) = (d.join("gen"), d.join("slices"), d.join("back"));
    let a = run(&args(&[
        "--mix",
        "PA",
        "--seed",
        "2",
        "--size",
        "32x32mm",
        "--dx",
        "0.25mm",
        "--write-ct",
        slices.to_str().unwrap(),
        "--out",
        gen.to_str().unwrap(),
    ]))
    .unwrap();
    let b = run(&args(&[
        "--ct",
        slices.to_str().unwrap(),
        "--voxel",
        "0.25mm",
        "--thresholds",
        "70,155",
        "--out",
        back.to_str().unwrap(),
    ]))
    .unwrap();
    // Porosity within 1 % absolute, the top surface within one voxel RMS (issue 3).
    assert!((num(&a, "porosity") - num(&b, "porosity")).abs() < 0.01);
    assert!((num(&a, "connected_porosity") - num(&b, "connected_porosity")).abs() < 0.01);
    let s0 = read_document::<Surface>(&gen.join("surface.ron"))
        .unwrap()
        .payload;
    let s1 = read_document::<Surface>(&back.join("surface.ron"))
        .unwrap()
        .payload;
    assert_eq!((s0.nx, s0.ny), (s1.nx, s1.ny));
    let rms = (s0
        .heights_m
        .iter()
        .zip(&s1.heights_m)
        .map(|(a, b)| (a - b).powi(2))
        .sum::<f64>()
        / s0.heights_m.len() as f64)
        .sqrt();
    assert!(rms < 0.25e-3, "RMS {rms} m");
    assert!(back.join("voxels.vtu").exists() && num(&b, "voxel_mesh_cells") > 0.0);
}

#[test]
fn test_ct_without_voxel_size_is_refused() {
    let d = dir("ctv");
    let e = run(&args(&[
        "--ct",
        d.to_str().unwrap(),
        "--out",
        d.join("o").to_str().unwrap(),
    ]))
    .unwrap_err()
    .to_string();
    assert!(e.contains("--voxel"), "{e}");
}

#[test]
fn test_heightmap_square_wave_mpd_csv_and_xyz() {
    // Rows of a square wave +-0.6 mm, period 10 mm, on a 0.25 mm grid, 100 mm long (400
    // samples, symmetric about the middle): MPD = 0.6 mm exactly, ETD = 0.2 + 0.8 * 0.6 mm.
    let d = dir("hm");
    let z = |i: usize| if (i + 10) % 40 < 20 { 0.6 } else { -0.6 };
    let mut csv = String::new();
    let mut xyz = String::new();
    for j in 0..5 {
        let row: Vec<String> = (0..400).map(|i| format!("{}", z(i))).collect();
        csv.push_str(&row.join(","));
        csv.push('\n');
        for i in 0..400 {
            xyz.push_str(&format!(
                "{} {} {}\n",
                i as f64 * 0.25,
                j as f64 * 0.25,
                z(i)
            ));
        }
    }
    std::fs::write(d.join("h.csv"), csv).unwrap();
    std::fs::write(d.join("h.xyz"), xyz).unwrap();
    for f in ["h.csv", "h.xyz"] {
        let s = run(&args(&[
            "--heightmap",
            d.join(f).to_str().unwrap(),
            "--dx",
            "0.25mm",
            "--out",
            d.join(format!("o-{f}")).to_str().unwrap(),
        ]))
        .unwrap();
        assert!(
            (num(&s, "mpd") / 0.6 - 1.0).abs() < 1e-9,
            "{f}: {:?}",
            s.get("mpd")
        );
        assert!((num(&s, "etd") / (0.2 + 0.8 * 0.6) - 1.0).abs() < 1e-9);
        assert!(s.get("porosity").is_none(), "a height map knows no volume");
    }
}

/// The command line only parses into the stage's `Config`: `--size 32x32mm --dx 0.5mm` gives
/// the typed call's surface with the same numbers in SI (the chain calls it so), height for
/// height.
#[test]
fn test_the_command_line_and_the_typed_config_make_the_same_surface() {
    let d = dir("typed");
    let (by_cli, by_config) = (d.join("cli"), d.join("config"));
    run(&args(&[
        "--mix",
        "SMA",
        "--seed",
        "3",
        "--size",
        "32x32mm",
        "--dx",
        "0.5mm",
        "--out",
        by_cli.to_str().unwrap(),
    ]))
    .unwrap();
    let cfg = roadgrip_pavement::stage::Config::mix("SMA", 3, (0.032, 0.032), 0.5e-3);
    roadgrip_pavement::stage::run(&cfg, &by_config).unwrap();
    let read = |p: &std::path::Path| read_document::<Surface>(&p.join("surface.ron")).unwrap();
    let (a, b) = (read(&by_cli).payload, read(&by_config).payload);
    assert_eq!((a.nx, a.ny), (b.nx, b.ny));
    assert_eq!(a.heights_m, b.heights_m);
    // a parsing mistake in the typed call is refused with the field's flag and value
    let bad = roadgrip_pavement::stage::Config::mix("SMA", 3, (0.032, 0.032), -0.5e-3);
    let e = roadgrip_pavement::stage::run(&bad, &d.join("bad"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("--dx") && e.contains("positive"), "{e}");
    // so are the checks of the other sources, before any file is read
    use roadgrip_pavement::stage::{Config, Source};
    let refused = |source: Source| {
        roadgrip_pavement::stage::run(&Config { source }, &d.join("bad"))
            .unwrap_err()
            .to_string()
    };
    let e = refused(Source::HeightMap {
        path: d.join("absent.csv"),
        dx_m: None,
    });
    assert!(e.contains("--dx"), "{e}");
    let e = refused(Source::Ct {
        dir: d.join("absent"),
        voxel_m: 0.0,
        thresholds: (70, 155),
        min_hole: 4,
        coarsen: 2,
    });
    assert!(e.contains("--voxel"), "{e}");
    let e = refused(Source::Ct {
        dir: d.join("absent"),
        voxel_m: 1e-4,
        thresholds: (155, 70),
        min_hole: 4,
        coarsen: 2,
    });
    assert!(e.contains("--thresholds"), "{e}");
    let _ = std::fs::remove_dir_all(&d);
}
