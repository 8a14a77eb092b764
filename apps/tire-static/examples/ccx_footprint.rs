//! CalculiX cross-check of the static footprint: the PIARC preset meshed as `tire-static`
//! meshes it, run through roadgrip's solver, then written as a ccx deck (neo-Hookean rubber,
//! fibre-only orthotropic rebar membranes, rigid road, frictionless penalty contact) whose
//! road touches at roadgrip's inflated radius, run in ccx (timed), measured as roadgrip
//! measures its own footprint, and compared load by load.
//!
//! `cargo run --release -p tire-static --example ccx_footprint -- --segments 72
//!  --element-size 16mm --hex C3D8 --roadgrip-volumetric per-point
//!  --displacement-control --loads 1000,2000,3000,4000N --out target/ccx_footprint`
//! (docs/validation.md: the 4 kN cross-check, 6 min).
//!
//! Without `--displacement-control` ccx's road is load-controlled to the one load of `--loads`.
//! `--contact-arc-deg 360` (default) spaces the segments uniformly; a smaller arc grades them
//! finer under the road as the preset does. `--ccx-only` (with `--touch-radius`),
//! `--roadgrip-only` and `--reuse-ccx` (read the `.dat` of an earlier run in `--out`) run one
//! side.

use clap::Parser;
use roadgrip_fem::solid::{NeoHooke, Volumetric};
use roadgrip_mechanics::newton::{Options, Ordering, Tangent};
use roadgrip_mechanics::tire::{TireMaterials, TireModel};
use roadgrip_state::units::{parse_quantity, Dimension};
use roadgrip_structure::ccx_deck::{DeckOptions, HexElement};
use roadgrip_structure::ccx_footprint::ccx_footprint;
use roadgrip_structure::footprint::{run_static, StaticCase};
use roadgrip_structure::output::write_print;
use roadgrip_tiremesh::mesh::{build, RevolveOptions};
use std::path::PathBuf;
use std::time::Instant;

#[derive(Parser, Debug)]
struct Args {
    /// Built-in tire.
    #[arg(long, default_value = "piarc-165r15")]
    preset: String,
    /// Circumferential segments.
    #[arg(long, default_value_t = 48)]
    segments: u32,
    /// Element size of the section mesh.
    #[arg(long, default_value = "10mm")]
    element_size: String,
    /// Arc of the fine segments under the road, deg (360: uniform).
    #[arg(long, default_value_t = 360.0)]
    contact_arc_deg: f64,
    #[arg(long, default_value = "200kPa")]
    pressure: String,
    /// Wheel loads, ascending; ccx's load control takes one, displacement control several.
    #[arg(long, default_value = "4000N")]
    loads: String,
    /// Thickness of the ccx membranes that carry the rebar.
    #[arg(long, default_value = "0.5mm")]
    membrane_thickness: String,
    /// In-plane transverse and shear moduli of the ccx rebar membranes, as a fraction of the
    /// rubber's Young's modulus (roadgrip's fibre membrane has none).
    #[arg(long, default_value_t = 1.0e-4)]
    transverse_fraction: f64,
    /// ccx element of the hexahedra: C3D8I (incompatible modes) or C3D8 (fully integrated).
    #[arg(long, default_value = "C3D8I")]
    hex: String,
    /// Where roadgrip evaluates the rubber's volumetric energy: mean-dilatation (the stage's
    /// element) or per-point (fully integrated, like-for-like with ccx's C3D8).
    #[arg(long, default_value = "mean-dilatation", value_parser = ["mean-dilatation", "per-point"])]
    roadgrip_volumetric: String,
    /// Threads for ccx and roadgrip.
    #[arg(long, default_value_t = 2)]
    threads: usize,
    /// Inflated radius that places ccx's first touch in --ccx-only runs (e.g. roadgrip's from
    /// an earlier run); without it ccx inflates once alone to find its own.
    #[arg(long)]
    touch_radius: Option<String>,
    /// Drive ccx's road by displacement through the load (to this deflection below the first
    /// touch radius; with roadgrip's run, 1.15 x its deflection by default) and interpolate at
    /// the load, instead of load control.
    #[arg(long)]
    displacement_control: bool,
    #[arg(long)]
    through_deflection: Option<String>,
    /// Read the ccx results of an earlier run in --out instead of running ccx.
    #[arg(long)]
    reuse_ccx: bool,
    /// Skip roadgrip's own run (ccx only).
    #[arg(long)]
    ccx_only: bool,
    /// Skip ccx (roadgrip only).
    #[arg(long)]
    roadgrip_only: bool,
    #[arg(long, default_value = "target/ccx_footprint")]
    out: PathBuf,
}

/// CPU seconds (this process, its waited-for children) from /proc/self/stat (Linux; clock
/// ticks of 1/100 s), so that the comparison holds on a machine shared with other jobs.
fn cpu_s() -> (f64, f64) {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    let f: Vec<f64> = stat
        .rsplit_once(')')
        .map(|(_, r)| {
            r.split_whitespace()
                .filter_map(|t| t.parse().ok())
                .collect()
        })
        .unwrap_or_default();
    // after the command name: state(skipped, not a number), ppid ... utime stime cutime cstime
    if f.len() < 14 {
        return (f64::NAN, f64::NAN);
    }
    ((f[10] + f[11]) / 100.0, (f[12] + f[13]) / 100.0)
}

fn pct(a: f64, b: f64) -> f64 {
    100.0 * (b - a) / a
}

fn main() {
    let a = Args::parse();
    let q = |t: &str, d| parse_quantity(t, d).unwrap_or_else(|e| panic!("{e}"));
    let pressure = q(&a.pressure, Dimension::Pressure);
    let loads = roadgrip_state::units::parse_list(&a.loads, Dimension::Force)
        .unwrap_or_else(|e| panic!("{e}"));
    let load = *loads.last().expect("at least one load");
    let h = q(&a.element_size, Dimension::Length);
    let t_membrane = q(&a.membrane_thickness, Dimension::Length);
    let (mut spec, _) = roadgrip_tiremesh::presets::preset(&a.preset).unwrap();
    spec.mesh.segments = a.segments;
    spec.mesh.element_size_m = h;
    spec.mesh.contact_arc_deg = a.contact_arc_deg;
    let (mesh, _) = build(
        &spec,
        RevolveOptions {
            segments: a.segments,
            contact_arc_deg: a.contact_arc_deg,
            contact_segments: None,
        },
    )
    .unwrap();
    let rubber = NeoHooke::from_g_nu(spec.rubber.shear_modulus_pa, spec.rubber.poisson);
    let mats = TireMaterials::from_mesh(&mesh, rubber);
    let mut tm = TireModel::build(&mesh, &mats, &a.preset).unwrap();
    tm.model.volumetric = match a.roadgrip_volumetric.as_str() {
        "per-point" => Volumetric::PerPoint,
        _ => Volumetric::MeanDilatation,
    };
    let m = &tm.model;
    println!(
        "{} ({} segments, {} mm, contact arc {} deg, roadgrip {}, ccx {}): {} nodes, {} solids, {} rebar membranes, {} unknowns; G = {:.3} MPa, K = {:.3} MPa; {:.0} kPa, {:.0} N",
        a.preset,
        a.segments,
        1e3 * h,
        a.contact_arc_deg,
        a.roadgrip_volumetric,
        a.hex,
        m.nodes.len(),
        m.solids.len(),
        m.membranes.len(),
        m.n_dofs(),
        rubber.g / 1e6,
        rubber.k / 1e6,
        pressure / 1e3,
        load
    );
    std::fs::create_dir_all(&a.out).unwrap();
    roadgrip_fem::sparse::DirectSolver::set_threads(a.threads);
    let rg_cpu0 = cpu_s().0;
    let rg = if a.ccx_only {
        None
    } else {
        let case = StaticCase {
            inflation_pa: pressure,
            loads_n: loads.clone(),
            options: Options {
                ordering: Ordering::Amd,
                tangent: Tangent::Auto,
                initial_increment: 0.5,
                ..Options::default()
            },
            half_model: false,
        };
        eprintln!("roadgrip: inflation and load");
        let t = Instant::now();
        match run_static(&tm, &case, |s| eprintln!("roadgrip: {s}")) {
            Ok((res, _)) => Some((res, t.elapsed().as_secs_f64(), cpu_s().0 - rg_cpu0)),
            Err(f) => {
                println!(
                    "roadgrip: did NOT converge after {:.1} s: {}",
                    t.elapsed().as_secs_f64(),
                    f.error
                );
                None
            }
        }
    };
    let ccx_cpu0 = cpu_s().1;
    // the first touch of ccx's road: roadgrip's inflated radius, or --touch-radius, or ccx's own
    let touch = rg
        .as_ref()
        .map(|r| r.0.inflated_radius_m)
        .or_else(|| a.touch_radius.as_deref().map(|t| q(t, Dimension::Length)));
    let z0 = m
        .contact
        .as_ref()
        .expect("a tire model has a road")
        .road
        .z0_m();
    let through = if a.displacement_control {
        let d = a
            .through_deflection
            .as_deref()
            .map(|t| q(t, Dimension::Length))
            .or_else(|| {
                rg.as_ref()
                    .map(|r| 1.15 * r.0.points.last().expect("one load").deflection_m)
            })
            .expect("--displacement-control needs roadgrip's run or --through-deflection");
        let r = touch.expect("--displacement-control needs roadgrip's run or --touch-radius");
        Some(-r + d - z0)
    } else {
        None
    };
    let ccx = if a.roadgrip_only {
        None
    } else {
        let hex_element = match a.hex.as_str() {
            "C3D8I" => HexElement::C3D8I,
            "C3D8" => HexElement::C3D8,
            h => panic!("--hex {h}: expected C3D8I or C3D8"),
        };
        let opts = DeckOptions {
            membrane_thickness_m: t_membrane,
            transverse_fraction: a.transverse_fraction,
            hex_element,
            ..DeckOptions::default()
        };
        match ccx_footprint(
            &tm,
            pressure,
            &loads,
            touch,
            through,
            a.reuse_ccx,
            &opts,
            &a.out,
            a.threads,
            |s| eprintln!("{s}"),
        ) {
            Ok(r) => Some(r),
            Err(e) => {
                println!("ccx: FAILED: {e}");
                None
            }
        }
    };
    let ccx_cpu = cpu_s().1 - ccx_cpu0;
    let mut csv = String::from("load_n,quantity,roadgrip,ccx,difference_pct\n");
    let show = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.3}"));
    for (i, &load) in loads.iter().enumerate() {
        let rgp = rg.as_ref().map(|(r, _, _)| &r.points[i]);
        let cc = ccx
            .as_ref()
            .and_then(|c| c.iter().find(|f| f.load_n == load));
        let rows: Vec<(&str, f64, Option<f64>, Option<f64>)> = vec![
            (
                "inflated_radius_mm",
                1e3,
                rg.as_ref().map(|(r, _, _)| r.inflated_radius_m),
                cc.map(|c| c.inflated_radius_m),
            ),
            (
                "deflection_mm",
                1e3,
                rgp.map(|p| p.deflection_m),
                cc.map(|c| c.deflection_m),
            ),
            (
                "contact_area_cm2",
                1e4,
                rgp.map(|p| p.area_m2),
                cc.map(|c| c.patch.area_m2),
            ),
            (
                "length_mm",
                1e3,
                rgp.map(|p| p.length_m),
                cc.map(|c| c.patch.length_m),
            ),
            (
                "width_mm",
                1e3,
                rgp.map(|p| p.width_m),
                cc.map(|c| c.patch.width_m),
            ),
            (
                "peak_nodal_pressure_kpa",
                1e-3,
                rgp.map(|p| p.peak_pressure_pa),
                cc.map(|c| c.peak_pressure_pa),
            ),
            (
                "ccx_contact_node_area_cm2",
                1e4,
                None,
                cc.map(|c| c.node_area_m2),
            ),
            (
                "wall_time_s",
                1.0,
                rg.as_ref().map(|r| r.1),
                cc.map(|c| c.wall_s),
            ),
            (
                "cpu_time_s",
                1.0,
                rg.as_ref().map(|r| r.2),
                cc.map(|_| ccx_cpu),
            ),
            (
                "ccx_inflation_only_run_s",
                1.0,
                None,
                cc.map(|c| c.inflation_wall_s),
            ),
        ];
        println!(
            "{:<28} {:>12} {:>12} {:>10}   at {load:.0} N",
            "quantity", "roadgrip", "ccx", "diff %"
        );
        for (name, scale, r, c) in rows {
            let (r, c) = (r.map(|v| v * scale), c.map(|v| v * scale));
            let d = match (r, c) {
                (Some(r), Some(c)) if r != 0.0 => Some(pct(r, c)),
                _ => None,
            };
            println!("{name:<28} {:>12} {:>12} {:>10}", show(r), show(c), show(d));
            let cell = |v: Option<f64>| v.map_or(String::new(), |v| format!("{v}"));
            csv.push_str(&format!(
                "{load},{name},{},{},{}\n",
                cell(r),
                cell(c),
                cell(d)
            ));
        }
        // the two prints (contact pressure = penalty x penetration on the 1 mm raster)
        let what = format!(
            "{} {} segments {} mm, {:.0} kPa, {load:.0} N",
            a.preset,
            a.segments,
            1e3 * h,
            pressure / 1e3,
        );
        if let (Some((r, _, _)), Some(p)) = (&rg, rgp) {
            let title = format!(
                "roadgrip: {what}: {:.0} x {:.0} mm",
                1e3 * p.length_m,
                1e3 * p.width_m
            );
            let path = a.out.join(format!("footprint_{load:.0}N_roadgrip.png"));
            write_print(&r.images[i], &title, &path).unwrap();
        }
        if let Some(c) = cc {
            let title = format!(
                "CalculiX: {what}: {:.0} x {:.0} mm",
                1e3 * c.patch.length_m,
                1e3 * c.patch.width_m
            );
            let path = a.out.join(format!("footprint_{load:.0}N_ccx.png"));
            write_print(&c.patch.image, &title, &path).unwrap();
        }
    }
    if let Some(e) = ccx
        .as_ref()
        .and_then(|c| c.first())
        .and_then(|c| c.ccx_error.as_ref())
    {
        println!("ccx stopped after passing the loads: {e}");
    }
    let path = a.out.join("ccx_crosscheck.csv");
    std::fs::write(&path, csv).unwrap();
    println!("wrote {}", path.display());
}
