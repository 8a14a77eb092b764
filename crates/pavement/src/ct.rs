//! X-ray CT image stacks (thesis chapter 3.4.2: 2D scans every 0.1 mm, 256 grey levels, void
//! darkest, mastic and aggregate lighter by density).
//!
//! Writing: a specimen becomes one 8-bit binary PGM per horizontal slice (`slice_0000.pgm` at
//! the bottom), grey 30 for void, 110 for mastic, 200 for aggregate, blurred in-plane by the
//! separable kernel [1 6 1] / 8 (the scanner's point spread) and with seeded Gaussian noise of
//! standard deviation 8 grey levels.
//!
//! Reading: the slices (PGM or PNG, 8-bit grey, sorted by file name, bottom first) are
//! smoothed by a 3D median of each voxel and its six face neighbours, segmented by two grey
//! thresholds (void < t1 <= mastic < t2 <= aggregate), and the holes are filled: void pockets
//! under the top smaller than `min_hole` voxels and closed to the air are noise and become
//! mastic. The result is a [`Specimen`] whose top surface, porosity and connected porosity are
//! then measured as for a synthetic one.

use crate::rng::Rng;
use crate::specimen::{Phase, Specimen};
use crate::Error;
use rayon::prelude::*;
use roadgrip_state::atomic::{create_dir, write_atomic};
use roadgrip_state::StateError;
use std::path::{Path, PathBuf};

/// Grey levels of the synthetic scanner.
pub const GREY: [u8; 3] = [30, 110, 200];
/// Noise of the synthetic scanner, grey levels (standard deviation).
pub const NOISE: f64 = 8.0;

/// Write the CT stack of `s` into `dir`; returns the number of slices.
pub fn write_stack(s: &Specimen, dir: &Path, seed: u64) -> Result<usize, Error> {
    create_dir(dir)?;
    let (nx, ny, nz) = (s.nx, s.ny, s.nz);
    let w = [1.0 / 16.0, 14.0 / 16.0, 1.0 / 16.0];
    (0..nz)
        .into_par_iter()
        .try_for_each(|k| -> Result<(), Error> {
            let mut rng = Rng::new(seed ^ (k as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
            let grey = |i: usize, j: usize| GREY[s.phase[(j * nx + i) * nz + k] as usize] as f64;
            let mut pgm = format!("P5\n{nx} {ny}\n255\n").into_bytes();
            for j in 0..ny {
                for i in 0..nx {
                    let mut v = 0.0;
                    for (b, wb) in w.iter().enumerate() {
                        let jj = (j + b).saturating_sub(1).min(ny - 1);
                        for (a, wa) in w.iter().enumerate() {
                            let ii = (i + a).saturating_sub(1).min(nx - 1);
                            v += wa * wb * grey(ii, jj);
                        }
                    }
                    v += NOISE * rng.normal();
                    pgm.push(v.round().clamp(0.0, 255.0) as u8);
                }
            }
            write_atomic(&dir.join(format!("slice_{k:04}.pgm")), &pgm)?;
            Ok(())
        })?;
    Ok(nz)
}

/// The slice files of a stack directory, sorted by name.
pub fn slice_files(dir: &Path) -> Result<Vec<PathBuf>, StateError> {
    let rd = std::fs::read_dir(dir).map_err(|source| StateError::Io {
        path: dir.to_path_buf(),
        action: "read directory",
        source,
    })?;
    let mut files: Vec<PathBuf> = rd
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.extension()
                .and_then(|e| e.to_str())
                .is_some_and(|e| e.eq_ignore_ascii_case("pgm") || e.eq_ignore_ascii_case("png"))
        })
        .collect();
    files.sort();
    if files.is_empty() {
        return Err(StateError::invalid(
            dir.display().to_string(),
            "slices",
            "holds no .pgm or .png slice images",
        ));
    }
    Ok(files)
}

/// Decode one 8-bit grey slice: (width, height, pixels row by row).
pub fn read_slice(path: &Path) -> Result<(usize, usize, Vec<u8>), StateError> {
    let bytes = std::fs::read(path).map_err(|source| StateError::Io {
        path: path.to_path_buf(),
        action: "read",
        source,
    })?;
    let bad = |problem: String| StateError::invalid(path.display().to_string(), "image", problem);
    if bytes.starts_with(b"P5") {
        // Header: magic, width, height, maxval, separated by whitespace (comments after '#').
        let mut tokens = Vec::new();
        let mut pos = 2;
        while tokens.len() < 3 {
            while pos < bytes.len() && bytes[pos].is_ascii_whitespace() {
                pos += 1;
            }
            if pos < bytes.len() && bytes[pos] == b'#' {
                while pos < bytes.len() && bytes[pos] != b'\n' {
                    pos += 1;
                }
                continue;
            }
            let start = pos;
            while pos < bytes.len() && !bytes[pos].is_ascii_whitespace() {
                pos += 1;
            }
            let t = std::str::from_utf8(&bytes[start..pos])
                .ok()
                .and_then(|t| t.parse::<usize>().ok())
                .ok_or_else(|| bad("malformed PGM header".into()))?;
            tokens.push(t);
        }
        pos += 1;
        let (w, h, max) = (tokens[0], tokens[1], tokens[2]);
        if max != 255 {
            return Err(bad(format!("PGM maxval {max}, expected 255 (8-bit grey)")));
        }
        if bytes.len() < pos + w * h {
            return Err(bad(format!("PGM holds fewer than {w} x {h} pixels")));
        }
        return Ok((w, h, bytes[pos..pos + w * h].to_vec()));
    }
    let img = image::load_from_memory(&bytes).map_err(|e| {
        bad(format!(
            "cannot decode ({e}); expected 8-bit grey PGM or PNG"
        ))
    })?;
    let g = img.to_luma8();
    Ok((g.width() as usize, g.height() as usize, g.into_raw()))
}

/// Read, smooth, segment and clean a CT stack with voxel size `voxel_m`.
pub fn read_stack(
    dir: &Path,
    voxel_m: f64,
    thresholds: (u8, u8),
    min_hole: usize,
) -> Result<Specimen, Error> {
    let files = slice_files(dir)?;
    let (nx, ny, _) = read_slice(&files[0])?;
    let nz = files.len();
    let mut grey = vec![0u8; nx * ny * nz];
    let slices: Vec<Vec<u8>> = files
        .par_iter()
        .map(|f| {
            let (w, h, px) = read_slice(f)?;
            if (w, h) != (nx, ny) {
                return Err(StateError::invalid(
                    f.display().to_string(),
                    "image",
                    format!(
                        "is {w} x {h}, expected {nx} x {ny} like {}",
                        files[0].display()
                    ),
                ));
            }
            Ok(px)
        })
        .collect::<Result<_, StateError>>()?;
    for (k, px) in slices.iter().enumerate() {
        for c in 0..nx * ny {
            grey[c * nz + k] = px[c];
        }
    }
    drop(slices);
    let mut s = Specimen::new(nx, ny, nz, voxel_m, voxel_m);
    s.periodic = false;
    let (t1, t2) = thresholds;
    let label = |g: u8| {
        if g < t1 {
            Phase::Void as u8
        } else if g < t2 {
            Phase::Mastic as u8
        } else {
            Phase::Aggregate as u8
        }
    };
    let labels: Vec<u8> = grey.par_iter().map(|&g| label(g)).collect();
    drop(grey);
    // Speckle removal: a voxel unlike all its face neighbours (six inside, fewer at the
    // borders of the scan) takes their majority phase.
    s.phase.par_chunks_mut(nz).enumerate().for_each(|(c, out)| {
        let (i, j) = (c % nx, c / nx);
        let col = |ii: usize, jj: usize| &labels[(jj * nx + ii) * nz..(jj * nx + ii + 1) * nz];
        let own = col(i, j);
        let mut lateral: [Option<&[u8]>; 4] = [None; 4];
        if i > 0 {
            lateral[0] = Some(col(i - 1, j));
        }
        if i + 1 < nx {
            lateral[1] = Some(col(i + 1, j));
        }
        if j > 0 {
            lateral[2] = Some(col(i, j - 1));
        }
        if j + 1 < ny {
            lateral[3] = Some(col(i, j + 1));
        }
        for k in 0..nz {
            let mut n = [0u8; 3];
            let mut same = false;
            let mut count = |p: u8| {
                n[p as usize] += 1;
                same |= p == own[k];
            };
            if k > 0 {
                count(own[k - 1]);
            }
            if k + 1 < nz {
                count(own[k + 1]);
            }
            for l in lateral.iter().flatten() {
                count(l[k]);
            }
            out[k] = if same {
                own[k]
            } else {
                (0..3u8).max_by_key(|&p| n[p as usize]).unwrap_or(0)
            };
        }
    });
    fill_small_holes(&mut s, min_hole);
    if s.phase.iter().all(|&p| p == Phase::Void as u8) {
        return Err(StateError::invalid(
            dir.display().to_string(),
            "slices",
            format!(
                "every voxel is void at the thresholds {t1},{t2} (grey below {t1}): there is no pavement in this stack; check --thresholds against the grey levels of the scan"
            ),
        )
        .into());
    }
    Ok(s)
}

/// Closed void pockets (not reaching the open air) of fewer than `min_hole` voxels become
/// mastic. Not periodic: a scan ends at its borders.
pub fn fill_small_holes(s: &mut Specimen, min_hole: usize) {
    if min_hole == 0 {
        return;
    }
    let (nx, ny, nz) = (s.nx, s.ny, s.nz);
    let tops: Vec<usize> = (0..nx * ny)
        .map(|c| s.top_index(c).map_or(0, |k| k + 1))
        .collect();
    let mut seen = vec![false; s.phase.len()];
    let mut comp: Vec<usize> = Vec::new();
    for start in 0..s.phase.len() {
        let (c0, k0) = (start / nz, start % nz);
        if seen[start] || s.phase[start] != 0 || k0 >= tops[c0] {
            continue;
        }
        comp.clear();
        comp.push(start);
        seen[start] = true;
        let mut open = false;
        let mut head = 0;
        while head < comp.len() {
            let v = comp[head];
            head += 1;
            let (c, k) = (v / nz, v % nz);
            let (i, j) = (c % nx, c / nx);
            let mut nbs = [usize::MAX; 6];
            if k > 0 {
                nbs[0] = v - 1;
            }
            nbs[1] = v + 1;
            if i > 0 {
                nbs[2] = v - nz;
            }
            if i + 1 < nx {
                nbs[3] = v + nz;
            }
            if j > 0 {
                nbs[4] = v - nx * nz;
            }
            if j + 1 < ny {
                nbs[5] = v + nx * nz;
            }
            for (n, &w) in nbs.iter().enumerate() {
                if w == usize::MAX {
                    continue;
                }
                let (cw, kw) = if n == 1 { (c, k + 1) } else { (w / nz, w % nz) };
                if kw >= tops[cw] || kw >= nz {
                    open = true;
                    continue;
                }
                let w = cw * nz + kw;
                if !seen[w] && s.phase[w] == 0 {
                    seen[w] = true;
                    comp.push(w);
                }
            }
        }
        if !open && comp.len() < min_hole {
            for &v in &comp {
                s.phase[v] = Phase::Mastic as u8;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::deposit::Patch;
    use crate::generate::generate;
    use crate::mix::MixSpec;

    #[test]
    fn ct_round_trip_recovers_surface_and_porosity() {
        // Generate a PA specimen, scan it with the synthetic scanner (blur + noise), read it back:
        // the top surface within one voxel RMS, porosity within 1 % absolute (issue 3).
        let (mix, _, _) = MixSpec::load("PA").unwrap();
        let patch = Patch {
            lx_m: 0.03,
            ly_m: 0.025,
            dx_m: 0.25e-3,
        };
        let mut g = generate(&mix, &patch, 4);
        let dir = std::env::temp_dir().join(format!("roadgrip-ct-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let n = write_stack(&g.specimen, &dir, 9).unwrap();
        assert_eq!(n, g.specimen.nz);
        let mut back = read_stack(&dir, patch.dx_m, (70, 155), 4).unwrap();
        let (h0, h1) = (g.specimen.heights(), back.heights());
        let rms = (h0
            .iter()
            .zip(&h1)
            .map(|(a, b)| (a - b).powi(2))
            .sum::<f64>()
            / h0.len() as f64)
            .sqrt();
        assert!(rms < patch.dx_m, "top surface RMS difference {rms} m");
        let (p0, p1) = (g.specimen.void_statistics(), back.void_statistics());
        eprintln!(
            "CT round trip: top RMS {rms:e} m, porosity {} -> {}, connected {} -> {}",
            p0.porosity, p1.porosity, p0.connected_porosity, p1.connected_porosity
        );
        assert!((p0.porosity - p1.porosity).abs() < 0.01, "{p0:?} vs {p1:?}");
        assert!((p0.connected_porosity - p1.connected_porosity).abs() < 0.01);
        let _ = std::fs::remove_dir_all(&dir);
        let _ = &mut g;
    }

    #[test]
    fn png_slices_are_read_and_mismatched_sizes_refused() {
        let dir = std::env::temp_dir().join(format!("roadgrip-ct-png-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        // Two 3 x 2 slices: void in the first two pixels of slice 0, aggregate elsewhere.
        for k in 0..2 {
            let mut px = vec![200u8; 6];
            if k == 0 {
                px[0] = 20;
                px[1] = 20;
            }
            image::GrayImage::from_raw(3, 2, px)
                .unwrap()
                .save(dir.join(format!("s{k}.png")))
                .unwrap();
        }
        let s = read_stack(&dir, 1e-4, (60, 160), 0).unwrap();
        assert_eq!((s.nx, s.ny, s.nz), (3, 2, 2));
        // Column-major voxels: column c = j nx + i holds nz = 2 voxels.
        assert_eq!(s.phase[0], Phase::Void as u8);
        assert_eq!(s.phase[2], Phase::Void as u8);
        assert_eq!(s.phase[1], Phase::Aggregate as u8);
        assert_eq!(s.phase[4], Phase::Aggregate as u8);
        image::GrayImage::from_raw(2, 2, vec![0u8; 4])
            .unwrap()
            .save(dir.join("s2.png"))
            .unwrap();
        let e = read_stack(&dir, 1e-4, (60, 160), 0)
            .unwrap_err()
            .to_string();
        assert!(e.contains("s2.png") && e.contains("expected 3 x 2"), "{e}");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn small_closed_holes_are_filled_open_pores_kept() {
        let mut s = Specimen::new(5, 5, 6, 1e-3, 1e-3);
        for c in 0..25 {
            s.fill_interval(c, 0.0, 4.9e-3, Phase::Aggregate);
        }
        s.phase[12 * 6 + 2] = 0; // one closed voxel in the middle
        s.phase[0] = 0; // a corner voxel at the bottom, closed as well
                        // A one-voxel pocket in column 6 at k = 3 opening sideways into column 7, whose top is
                        // lowered to k = 2: open to the air, so kept although it is small.
        s.phase[6 * 6 + 3] = 0;
        s.phase[7 * 6 + 3] = 0;
        s.phase[7 * 6 + 4] = 0;
        fill_small_holes(&mut s, 2);
        assert_eq!(s.phase[12 * 6 + 2], Phase::Mastic as u8);
        assert_eq!(s.phase[0], Phase::Mastic as u8);
        assert_eq!(s.phase[6 * 6 + 3], Phase::Void as u8);
    }

    #[test]
    fn test_all_void_ct_stack_is_refused() {
        let dir = std::env::temp_dir().join(format!("roadgrip-ct-void-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        for k in 0..3 {
            let mut pgm = b"P5\n4 4\n255\n".to_vec();
            pgm.extend([10u8; 16]);
            std::fs::write(dir.join(format!("slice_{k:04}.pgm")), pgm).unwrap();
        }
        let Err(e) = read_stack(&dir, 1e-4, (70, 155), 4) else {
            panic!("an all-void stack must be refused");
        };
        let e = e.to_string();
        assert!(e.contains("void") && e.contains("--thresholds"), "{e}");
        std::fs::remove_dir_all(dir).unwrap();
    }
}
