//! The `pave-surface` command line (also `roadgrip pave-surface`):
//!
//!   pave-surface --mix SMA|UTS|PA|AC-10|SPEC.ron [--seed N] [--size 200x150mm] [--dx 0.25mm]
//!                [--write-ct DIR] --out DIR
//!   pave-surface --heightmap FILE.csv|FILE.xyz [--dx 0.25mm] --out DIR
//!   pave-surface --profile FILE --out DIR
//!   pave-surface --ct DIR_OF_SLICES --voxel 0.1mm [--thresholds 70,155] [--coarsen 2] --out DIR
//!
//! Every run writes `surface.ron`, `surface.png`, `summary.csv` (and `surface.vtu`, `psd.csv`,
//! `psd.png`); a CT run also writes the voxel hex mesh `voxels.vtu`.

use crate::ct;
use crate::deposit::Patch;
use crate::generate::generate;
use crate::mix::MixSpec;
use crate::output::{summary_rows, write_all};
use crate::readers::{self, Grid};
use crate::texture;
use crate::voxelmesh::voxel_mesh;
use crate::Error;
use clap::{ArgGroup, Parser};
use roadgrip_state::atomic::create_dir;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::summary::Summary;
use roadgrip_state::surface::Surface;
use roadgrip_state::units::{parse_list, parse_quantity, Dimension};
use roadgrip_state::{InputFile, RunOutcome, StateError};
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(Parser, Debug, Clone)]
#[command(
    name = "pave-surface",
    version,
    about = "Pavement surface from a synthetic mix, a height map, a laser profile or a CT stack; texture metrics (MPD, ETD, PSD)"
)]
#[command(group(ArgGroup::new("source").required(true).args(["mix", "heightmap", "profile", "ct"])))]
pub struct Args {
    /// Synthetic surface of a mix: a preset (SMA, UTS, PA, AC-10) or a mix specification (.ron).
    #[arg(long, value_name = "MIX")]
    pub mix: Option<String>,
    /// Height map: CSV grid of heights in mm (spacing --dx) or ASCII XYZ (.xyz, x y z in mm).
    #[arg(long, value_name = "FILE")]
    pub heightmap: Option<PathBuf>,
    /// 2D laser profile: two columns x, z in mm, optional header row.
    #[arg(long, value_name = "FILE")]
    pub profile: Option<PathBuf>,
    /// CT stack: a directory of 8-bit grey slices (PGM or PNG), bottom first by file name.
    #[arg(long, value_name = "DIR_OF_SLICES")]
    pub ct: Option<PathBuf>,
    /// Seed of the synthetic mix.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Patch size of the synthetic mix, LXxLY with a unit.
    #[arg(long, default_value = "200x150mm")]
    pub size: String,
    /// Grid spacing of the synthetic mix (and of a CSV height map).
    #[arg(long, default_value = "0.25mm")]
    pub dx: String,
    /// CT voxel size (required with --ct).
    #[arg(long)]
    pub voxel: Option<String>,
    /// CT grey thresholds void/mastic and mastic/aggregate (0-255).
    #[arg(long, default_value = "70,155")]
    pub thresholds: String,
    /// CT: closed void pockets smaller than this many voxels are noise and filled.
    #[arg(long, default_value_t = 4)]
    pub min_hole: usize,
    /// CT: voxel mesh coarsening factor (blocks of N x N x N voxels per hex).
    #[arg(long, default_value_t = 2)]
    pub coarsen: usize,
    /// With --mix: also write the synthetic CT stack of the specimen into this directory.
    #[arg(long, value_name = "DIR")]
    pub write_ct: Option<PathBuf>,
    /// Output directory.
    #[arg(long, default_value = "pave-surface-out")]
    pub out: PathBuf,
}

/// Most voxels a synthetic specimen may have (one byte each, plus 1/8 for the mastic bit sets).
pub const MAX_VOXELS: f64 = 1.5e9;

/// Parse `200x150mm` into (lx, ly) in m.
pub fn parse_size(text: &str) -> Result<(f64, f64), StateError> {
    let v = parse_list(&text.replace(['x', 'X'], ","), Dimension::Length)?;
    match v[..] {
        [lx, ly] if lx > 0.0 && ly > 0.0 => Ok((lx, ly)),
        _ => Err(StateError::Quantity {
            text: text.into(),
            problem: "expected two positive lengths LXxLY, e.g. 200x150mm".into(),
        }),
    }
}

fn positive_length(text: &str, what: &str) -> Result<f64, StateError> {
    let v = parse_quantity(text, Dimension::Length)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(StateError::Quantity {
            text: text.into(),
            problem: format!("{what} must be a positive length"),
        })
    }
}

fn parse_thresholds(text: &str) -> Result<(u8, u8), StateError> {
    let v: Vec<Option<u8>> = text.split(',').map(|t| t.trim().parse().ok()).collect();
    match v[..] {
        [Some(a), Some(b)] if a < b => Ok((a, b)),
        _ => Err(StateError::Quantity {
            text: text.into(),
            problem: "expected two grey levels t1,t2 with 0 <= t1 < t2 <= 255 (void < t1 <= mastic < t2 <= aggregate)".into(),
        }),
    }
}

fn surface_from_grid(g: Grid, source: String) -> Surface {
    let metrics = texture::metrics(&g.heights_m, g.nx, g.ny, g.dx_m);
    Surface {
        source,
        nx: g.nx,
        ny: g.ny,
        dx_m: g.dx_m,
        dy_m: g.dy_m,
        periodic: false,
        heights_m: g.heights_m,
        metrics,
        voids: None,
    }
}

/// Run the stage; returns the summary written to `summary.csv`.
pub fn run(args: &Args) -> Result<Summary, Error> {
    let mut prov = ProvenanceBuilder::new("pave-surface", env!("CARGO_PKG_VERSION"));
    let mut summary = Summary::new();
    if args.write_ct.is_some() && args.mix.is_none() {
        return Err(Error::Usage(
            "--write-ct writes the CT stack of a synthetic specimen: it needs --mix".into(),
        ));
    }
    let _lock = roadgrip_state::lock::OutputLock::acquire(&args.out, "pave-surface")?;
    let started = Instant::now();
    let surface = if let Some(name) = &args.mix {
        let (mix, context, bytes) = MixSpec::load(name)?;
        let (lx, ly) = parse_size(&args.size)?;
        let dx = positive_length(&args.dx, "--dx")?;
        let dmax = mix.sieves_mm[0] * 1e-3;
        if lx < 2.0 * dmax || ly < 2.0 * dmax {
            return Err(Error::Usage(format!(
                "--size {}: the patch must be at least twice the largest aggregate ({} mm) in each direction",
                args.size, mix.sieves_mm[0]
            )));
        }
        if dx > 0.1 * dmax || lx / dx > 20_000.0 || ly / dx > 20_000.0 {
            return Err(Error::Usage(format!(
                "--dx {}: expected at most a tenth of the largest aggregate ({} mm) and at most 20000 cells per side",
                args.dx, mix.sieves_mm[0]
            )));
        }
        let voxels = (lx / dx).round()
            * (ly / dx).round()
            * ((mix.generator.layer_thickness_mm * 1e-3 / dx).ceil() + 2.0);
        if voxels > MAX_VOXELS {
            return Err(Error::Usage(format!(
                "--size {} at --dx {}: the specimen would have {voxels:.3e} voxels (one byte each), more than the {MAX_VOXELS:.1e} allowed; use a coarser --dx or a smaller --size",
                args.size, args.dx
            )));
        }
        prov.input(InputFile::from_bytes(&context, &bytes))
            .parameter("mix", &mix.name)
            .parameter("seed", args.seed)
            .parameter("size", &args.size)
            .parameter("dx", &args.dx);
        let patch = Patch {
            lx_m: lx,
            ly_m: ly,
            dx_m: dx,
        };
        let g = generate(&mix, &patch, args.seed);
        let gen_s = started.elapsed().as_secs_f64();
        if let Some(dir) = &args.write_ct {
            let n = ct::write_stack(&g.specimen, dir, args.seed)?;
            summary.num("ct_slices", n as f64, "-");
        }
        summary
            .text("mix", &mix.name, "-")
            .num("particles", g.deposit.particles as f64, "-")
            .num("air_voids_target", mix.air_voids_pct / 100.0, "-");
        if let Some(t) = mix.measured_texture_depth_mm {
            summary.num("measured_texture_depth", t, "mm");
        }
        summary.num("generation_time", gen_s, "s");
        g.surface
    } else if let Some(path) = &args.heightmap {
        prov.input(InputFile::hash(path)?);
        let is_xyz = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("xyz"));
        let grid = if is_xyz {
            readers::read_xyz(path)?
        } else {
            let dx = positive_length(&args.dx, "--dx")?;
            prov.parameter("dx", &args.dx);
            readers::read_csv_grid(path, dx)?
        };
        surface_from_grid(grid, format!("heightmap {}", path.display()))
    } else if let Some(path) = &args.profile {
        prov.input(InputFile::hash(path)?);
        surface_from_grid(
            readers::read_profile(path)?,
            format!("profile {}", path.display()),
        )
    } else if let Some(dir) = &args.ct {
        let voxel = args.voxel.as_deref().ok_or_else(|| {
            Error::Usage("--ct needs --voxel, the CT voxel size (e.g. --voxel 0.1mm)".into())
        })?;
        let voxel = positive_length(voxel, "--voxel")?;
        let thresholds = parse_thresholds(&args.thresholds)?;
        prov.parameter("voxel", args.voxel.as_deref().unwrap_or(""))
            .parameter("thresholds", &args.thresholds);
        for f in ct::slice_files(dir)? {
            prov.input(InputFile::hash(&f)?);
        }
        ct_surface(dir, voxel, thresholds, args, &mut summary)?
    } else {
        return Err(Error::Usage(
            "give one of --mix, --heightmap, --profile or --ct".into(),
        ));
    };
    let mut rows = Summary::new();
    summary_rows(&surface, &mut rows);
    rows.rows.extend(summary.rows);
    write_all(
        &args.out,
        &surface,
        prov.finish(RunOutcome::Completed),
        &rows,
    )?;
    Ok(rows)
}

fn ct_surface(
    dir: &Path,
    voxel: f64,
    thresholds: (u8, u8),
    args: &Args,
    summary: &mut Summary,
) -> Result<Surface, Error> {
    let mut s = ct::read_stack(dir, voxel, thresholds, args.min_hole)?;
    let (_, mask) = s.void_analysis();
    let heights = s.heights();
    let metrics = texture::metrics(&heights, s.nx, s.ny, voxel);
    let mesh = voxel_mesh(&s, args.coarsen);
    create_dir(&args.out)?;
    mesh.write(&args.out.join("voxels.vtu"))?;
    summary.num("ct_slices", s.nz as f64, "-").num(
        "voxel_mesh_cells",
        mesh.types.len() as f64,
        "-",
    );
    Ok(Surface {
        source: format!("ct {}", dir.display()),
        nx: s.nx,
        ny: s.ny,
        dx_m: voxel,
        dy_m: voxel,
        periodic: false,
        heights_m: heights,
        metrics,
        voids: Some(mask),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn write_ct_needs_a_mix() {
        let a = Args::parse_from(["pave-surface", "--profile", "p.csv", "--write-ct", "d"]);
        let e = run(&a).unwrap_err().to_string();
        assert!(e.contains("--write-ct") && e.contains("--mix"), "{e}");
    }

    #[test]
    fn size_with_units() {
        assert_eq!(parse_size("200x150mm").unwrap(), (0.2, 0.15));
        assert!(parse_size("-200x150mm").is_err());
        assert!(parse_size("200mm").is_err());
    }

    #[test]
    fn thresholds_must_be_ordered_grey_levels() {
        assert_eq!(parse_thresholds("60,160").unwrap(), (60, 160));
        assert!(parse_thresholds("160,60").is_err());
        assert!(parse_thresholds("60,300").is_err());
    }

    #[test]
    fn unknown_mix_and_negative_dx_are_refused() {
        let out = std::env::temp_dir().join(format!("roadgrip-cli-{}", std::process::id()));
        let mut a = Args::parse_from([
            "pave-surface",
            "--mix",
            "XYZ",
            "--out",
            out.to_str().unwrap(),
        ]);
        let e = run(&a).unwrap_err().to_string();
        assert!(e.contains("XYZ") && e.contains("known"), "{e}");
        a.mix = Some("SMA".into());
        a.dx = "-0.25mm".into();
        let e = run(&a).unwrap_err().to_string();
        assert!(e.contains("positive"), "{e}");
        a.dx = "0.5mm".into();
        a.size = "20x15mm".into();
        let e = run(&a).unwrap_err().to_string();
        assert!(e.contains("twice the largest aggregate"), "{e}");
        a.size = "800x600mm".into();
        a.dx = "0.05mm".into();
        let e = run(&a).unwrap_err().to_string();
        assert!(e.contains("voxels") && e.contains("coarser"), "{e}");
    }
}
