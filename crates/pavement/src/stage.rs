//! The pavement stage as a typed call: a [`Config`] (SI numbers and paths) and
//! [`run`]`(config, out_dir)`. The command line ([`crate::cli`]) only parses into a `Config`;
//! the chain builds one directly.

use crate::ct;
use crate::deposit::Patch;
use crate::generate::generate;
use crate::mix::MixSpec;
use crate::output::{summary_rows, write_all};
use crate::readers::{self, Grid};
use crate::texture;
use crate::voxelmesh::voxel_mesh;
use crate::Error;
use roadgrip_state::atomic::create_dir;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::summary::Summary;
use roadgrip_state::surface::Surface;
use roadgrip_state::{InputFile, RunOutcome};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Where the surface comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum Source {
    /// A synthetic specimen of a mix: a preset name (SMA, UTS, PA, AC-10) or a mix
    /// specification file (.ron), on a patch of `size_m` (LX, LY, m) at grid spacing `dx_m`
    /// (m); `write_ct` also writes the specimen's synthetic CT stack into that directory.
    Mix {
        mix: String,
        seed: u64,
        size_m: (f64, f64),
        dx_m: f64,
        write_ct: Option<PathBuf>,
    },
    /// A height map: a CSV grid of heights in mm at spacing `dx_m` (m, required), or ASCII
    /// XYZ (.xyz, x y z in mm; its spacing is its own and `dx_m` is not used).
    HeightMap { path: PathBuf, dx_m: Option<f64> },
    /// A 2D laser profile: two columns x, z in mm.
    Profile { path: PathBuf },
    /// A CT stack: a directory of 8-bit grey slices at `voxel_m` (m), the grey thresholds
    /// void/mastic and mastic/aggregate, closed void pockets below `min_hole` voxels filled,
    /// the voxel mesh coarsened `coarsen` times.
    Ct {
        dir: PathBuf,
        voxel_m: f64,
        thresholds: (u8, u8),
        min_hole: usize,
        coarsen: usize,
    },
}

/// One run of the pavement stage.
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    pub source: Source,
}

impl Config {
    /// A synthetic specimen of `mix` with `seed` on a patch of `size_m` (m) at `dx_m` (m).
    pub fn mix(mix: &str, seed: u64, size_m: (f64, f64), dx_m: f64) -> Self {
        Config {
            source: Source::Mix {
                mix: mix.to_string(),
                seed,
                size_m,
                dx_m,
                write_ct: None,
            },
        }
    }
}

/// Most voxels a synthetic specimen may have (one byte each, plus 1/8 for the mastic bit sets).
pub const MAX_VOXELS: f64 = 1.5e9;

/// Run the stage into `out`; returns the summary written to `summary.csv`.
pub fn run(cfg: &Config, out: &Path) -> Result<Summary, Error> {
    let mut prov = ProvenanceBuilder::new("pave-surface", env!("CARGO_PKG_VERSION"));
    let mut summary = Summary::new();
    let _lock = roadgrip_state::lock::OutputLock::acquire(out, "pave-surface")?;
    let surface = match &cfg.source {
        Source::Mix {
            mix,
            seed,
            size_m,
            dx_m,
            write_ct,
        } => {
            let started = Instant::now();
            let (mix, context, bytes) = MixSpec::load(mix)?;
            let patch = checked_patch(&mix, *size_m, *dx_m)?;
            prov.input(InputFile::from_bytes(&context, &bytes))
                .parameter("mix", &mix.name)
                .parameter("seed", seed)
                .parameter("size_x_m", patch.lx_m)
                .parameter("size_y_m", patch.ly_m)
                .parameter("dx_m", patch.dx_m);
            let g = generate(&mix, &patch, *seed);
            let gen_s = started.elapsed().as_secs_f64();
            if let Some(dir) = write_ct {
                let n = ct::write_stack(&g.specimen, dir, *seed)?;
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
        }
        Source::HeightMap { path, dx_m } => {
            let is_xyz = path
                .extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("xyz"));
            let dx = dx_m.filter(|d| *d > 0.0 && d.is_finite());
            if !is_xyz && dx.is_none() {
                return Err(Error::Usage(format!(
                    "{}: a CSV height map needs its grid spacing (--dx), a positive length",
                    path.display()
                )));
            }
            prov.input(InputFile::hash(path)?);
            let grid = match dx.filter(|_| !is_xyz) {
                None => readers::read_xyz(path)?,
                Some(dx) => {
                    prov.parameter("dx_m", dx);
                    readers::read_csv_grid(path, dx)?
                }
            };
            surface_from_grid(grid, format!("heightmap {}", path.display()))
        }
        Source::Profile { path } => {
            prov.input(InputFile::hash(path)?);
            surface_from_grid(
                readers::read_profile(path)?,
                format!("profile {}", path.display()),
            )
        }
        Source::Ct {
            dir,
            voxel_m,
            thresholds,
            min_hole,
            coarsen,
        } => {
            if !(*voxel_m > 0.0 && voxel_m.is_finite()) {
                return Err(Error::Usage(format!(
                    "CT voxel size {} mm (--voxel): expected a positive length",
                    mm(*voxel_m)
                )));
            }
            if thresholds.0 >= thresholds.1 {
                return Err(Error::Usage(format!(
                    "CT thresholds {},{} (--thresholds): expected t1 < t2 (void < t1 <= mastic < \
                     t2 <= aggregate)",
                    thresholds.0, thresholds.1
                )));
            }
            prov.parameter("voxel_m", voxel_m)
                .parameter("thresholds", format!("{},{}", thresholds.0, thresholds.1));
            for f in ct::slice_files(dir)? {
                prov.input(InputFile::hash(&f)?);
            }
            ct_surface(
                dir,
                *voxel_m,
                *thresholds,
                *min_hole,
                *coarsen,
                out,
                &mut summary,
            )?
        }
    };
    let mut rows = Summary::new();
    summary_rows(&surface, &mut rows);
    rows.rows.extend(summary.rows);
    write_all(out, &surface, prov.finish(RunOutcome::Completed), &rows)?;
    Ok(rows)
}

/// The patch of a synthetic specimen of `mix`, refused when it is smaller than twice the
/// largest aggregate, its spacing coarser than a tenth of it or finer than 20 000 cells a
/// side, or its specimen larger than [`MAX_VOXELS`].
fn checked_patch(mix: &MixSpec, (lx, ly): (f64, f64), dx: f64) -> Result<Patch, Error> {
    let dmax = mix.sieves_mm[0] * 1e-3;
    if !(dx > 0.0 && lx > 0.0 && ly > 0.0) {
        return Err(Error::Usage(format!(
            "patch {} x {} mm at spacing {} mm: the sizes and the spacing (--size, --dx) must \
             be positive lengths",
            mm(lx),
            mm(ly),
            mm(dx)
        )));
    }
    if lx < 2.0 * dmax || ly < 2.0 * dmax {
        return Err(Error::Usage(format!(
            "patch {} x {} mm (--size): the patch must be at least twice the largest aggregate \
             ({} mm) in each direction",
            mm(lx),
            mm(ly),
            mix.sieves_mm[0]
        )));
    }
    if dx > 0.1 * dmax || lx / dx > 20_000.0 || ly / dx > 20_000.0 {
        return Err(Error::Usage(format!(
            "grid spacing {} mm (--dx): expected at most a tenth of the largest aggregate ({} mm) \
             and at most 20000 cells per side",
            mm(dx),
            mix.sieves_mm[0]
        )));
    }
    let voxels = (lx / dx).round()
        * (ly / dx).round()
        * ((mix.generator.layer_thickness_mm * 1e-3 / dx).ceil() + 2.0);
    if voxels > MAX_VOXELS {
        return Err(Error::Usage(format!(
            "patch {} x {} mm at spacing {} mm: the specimen would have {voxels:.3e} voxels (one \
             byte each), more than the {MAX_VOXELS:.1e} allowed; use a coarser spacing (--dx) or \
             a smaller patch (--size)",
            mm(lx),
            mm(ly),
            mm(dx)
        )));
    }
    Ok(Patch {
        lx_m: lx,
        ly_m: ly,
        dx_m: dx,
    })
}

/// A length in mm for a message, without the round-off of the conversion (m to um, then mm).
fn mm(v_m: f64) -> f64 {
    (v_m * 1e6).round() / 1e3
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

fn ct_surface(
    dir: &Path,
    voxel: f64,
    thresholds: (u8, u8),
    min_hole: usize,
    coarsen: usize,
    out: &Path,
    summary: &mut Summary,
) -> Result<Surface, Error> {
    let mut s = ct::read_stack(dir, voxel, thresholds, min_hole)?;
    let (_, mask) = s.void_analysis();
    let heights = s.heights();
    let metrics = texture::metrics(&heights, s.nx, s.ny, voxel);
    let mesh = voxel_mesh(&s, coarsen);
    create_dir(out)?;
    mesh.write(&out.join("voxels.vtu"))?;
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
