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

use crate::stage::{self, Config, Source};
use crate::Error;
use clap::{ArgGroup, Parser};
use roadgrip_state::summary::Summary;
use roadgrip_state::units::{parse_list, parse_quantity, Dimension};
use roadgrip_state::StateError;
use std::path::PathBuf;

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

impl Args {
    /// The stage's [`Config`] of these arguments: quantities parsed to SI, the source chosen.
    pub fn config(&self) -> Result<Config, Error> {
        if self.write_ct.is_some() && self.mix.is_none() {
            return Err(Error::Usage(
                "--write-ct writes the CT stack of a synthetic specimen: it needs --mix".into(),
            ));
        }
        let source = if let Some(mix) = &self.mix {
            Source::Mix {
                mix: mix.clone(),
                seed: self.seed,
                size_m: parse_size(&self.size)?,
                dx_m: parse_quantity(&self.dx, Dimension::Length)?,
                write_ct: self.write_ct.clone(),
            }
        } else if let Some(path) = &self.heightmap {
            let is_xyz = path
                .extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("xyz"));
            Source::HeightMap {
                path: path.clone(),
                dx_m: if is_xyz {
                    None
                } else {
                    Some(parse_quantity(&self.dx, Dimension::Length)?)
                },
            }
        } else if let Some(path) = &self.profile {
            Source::Profile { path: path.clone() }
        } else if let Some(dir) = &self.ct {
            let voxel = self.voxel.as_deref().ok_or_else(|| {
                Error::Usage("--ct needs --voxel, the CT voxel size (e.g. --voxel 0.1mm)".into())
            })?;
            Source::Ct {
                dir: dir.clone(),
                voxel_m: parse_quantity(voxel, Dimension::Length)?,
                thresholds: parse_thresholds(&self.thresholds)?,
                min_hole: self.min_hole,
                coarsen: self.coarsen,
            }
        } else {
            return Err(Error::Usage(
                "give one of --mix, --heightmap, --profile or --ct".into(),
            ));
        };
        Ok(Config { source })
    }
}

/// Run the stage as the arguments say; returns the summary written to `summary.csv`.
pub fn run(args: &Args) -> Result<Summary, Error> {
    stage::run(&args.config()?, &args.out)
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
