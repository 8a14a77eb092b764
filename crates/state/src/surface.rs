//! `roadgrip.surface`: a pavement surface as a height field on a regular grid, with its texture
//! metrics, where it came from and, when a volume is known (a synthetic mix, a CT stack), the
//! 3D void mask under it (porous asphalt drains through it).
//!
//! Grid: node (i, j) sits at x = i dx, y = j dy (m); `heights_m[j * nx + i]` is the height there
//! (m), x fastest. Between nodes the surface is the bilinear interpolant
//!   h(x, y) = (1-s)(1-t) h00 + s(1-t) h10 + (1-s) t h01 + s t h11,  s, t in [0, 1),
//! and its unit normal is n = (-dh/dx, -dh/dy, 1) / |(-dh/dx, -dh/dy, 1)|. A periodic surface
//! (synthetic patches are) wraps at x = nx dx and y = ny dy; any other is clamped at its edges.

use crate::{StateError, StateKind};
use serde::{Deserialize, Serialize};

/// Texture metrics of the surface (ISO 13473-1 for MPD; ETD = 0.2 + 0.8 MPD in mm).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct TextureMetrics {
    /// Mean profile depth, m.
    pub mpd_m: f64,
    /// Estimated texture depth, m (ETD [mm] = 0.2 + 0.8 MPD [mm]).
    pub etd_m: f64,
    /// RMS of the height about its mean plane, m.
    pub rms_height_m: f64,
    /// Baseline of the MPD segments actually used, m (100 mm, or the profile length if shorter).
    pub baseline_m: f64,
    /// Number of baseline segments averaged.
    pub segments: usize,
}

/// The voids of the volume under the surface, as runs of void voxels per column.
///
/// Voxel k of a column spans z in [z0 + k dz, z0 + (k + 1) dz]; the columns are the nodes of the
/// height grid. `runs[2 r]..runs[2 r + 1]` (voxel indices, end exclusive) is run r; the runs of
/// column c are r in `column_start[c]..column_start[c + 1]`. Voids above a column's top are air
/// and not stored.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct VoidMask {
    pub nz: usize,
    pub dz_m: f64,
    pub z0_m: f64,
    /// Void volume / volume under the top surface.
    pub porosity: f64,
    /// Volume of the voids connected to the open air above (6-connected) / volume under the top.
    pub connected_porosity: f64,
    pub column_start: Vec<u32>,
    pub runs: Vec<u16>,
    /// Indices of the runs closed to the air (not reached through 6-connected voids from the
    /// open air above), ascending; every other run drains.
    #[serde(default)]
    pub closed_runs: Vec<u32>,
}

impl VoidMask {
    /// The run of column `c` holding voxel `k`, if that voxel is void (below the top).
    pub fn run_at(&self, c: usize, k: usize) -> Option<usize> {
        let (a, b) = (
            self.column_start[c] as usize,
            self.column_start[c + 1] as usize,
        );
        (a..b).find(|&r| (self.runs[2 * r] as usize..self.runs[2 * r + 1] as usize).contains(&k))
    }

    /// Whether voxel `k` of column `c` is void (below the top).
    pub fn is_void(&self, c: usize, k: usize) -> bool {
        self.run_at(c, k).is_some()
    }

    /// Whether voxel `k` of column `c` is a void connected to the open air (water drains
    /// through it).
    pub fn is_connected_void(&self, c: usize, k: usize) -> bool {
        self.run_at(c, k)
            .is_some_and(|r| self.closed_runs.binary_search(&(r as u32)).is_err())
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Surface {
    /// Where the surface came from: `synthetic SMA seed 1`, `heightmap scan.csv`, `ct slices/`.
    pub source: String,
    pub nx: usize,
    pub ny: usize,
    pub dx_m: f64,
    pub dy_m: f64,
    /// Whether the field wraps around at its edges (synthetic patches do).
    pub periodic: bool,
    /// Heights, m, row-major with x fastest.
    pub heights_m: Vec<f64>,
    pub metrics: TextureMetrics,
    /// Void mask of the volume under the surface, where a volume is known.
    pub voids: Option<VoidMask>,
}

/// Largest height magnitude of a surface, m: texture is millimetres deep, and the offset of a
/// scan from its datum stays well under a metre.
pub const MAX_HEIGHT_M: f64 = 1.0;

impl StateKind for Surface {
    const SCHEMA: &'static str = "roadgrip.surface";
    const VERSION: u32 = 1;
    fn check(&self, context: &str) -> Result<(), StateError> {
        self.validate(context)
    }
}

impl Surface {
    /// Extent of the grid, m (periodic: nx dx, else (nx - 1) dx).
    pub fn extent_m(&self) -> (f64, f64) {
        if self.periodic {
            (self.nx as f64 * self.dx_m, self.ny as f64 * self.dy_m)
        } else {
            (
                (self.nx.max(2) - 1) as f64 * self.dx_m,
                (self.ny.max(2) - 1) as f64 * self.dy_m,
            )
        }
    }

    /// Cell index and local coordinate along one axis: (i0, i1, s) with the point between nodes
    /// i0 and i1 at fraction s.
    fn locate(&self, x: f64, d: f64, n: usize) -> (usize, usize, f64) {
        let u = x / d;
        if n == 1 {
            return (0, 0, 0.0);
        }
        if self.periodic {
            let u = u.rem_euclid(n as f64);
            let i0 = (u.floor() as usize).min(n - 1);
            (i0, (i0 + 1) % n, u - i0 as f64)
        } else {
            let u = u.clamp(0.0, (n - 1) as f64);
            let i0 = (u.floor() as usize).min(n - 2);
            (i0, i0 + 1, u - i0 as f64)
        }
    }

    /// Height at (x, y), m, bilinear between grid nodes.
    pub fn height(&self, x: f64, y: f64) -> f64 {
        let (h, _, _) = self.height_and_slope(x, y);
        h
    }

    /// Height (m) and slopes dh/dx, dh/dy of the bilinear interpolant at (x, y).
    pub fn height_and_slope(&self, x: f64, y: f64) -> (f64, f64, f64) {
        let (i0, i1, s) = self.locate(x, self.dx_m, self.nx);
        let (j0, j1, t) = self.locate(y, self.dy_m, self.ny);
        let h = |i: usize, j: usize| self.heights_m[j * self.nx + i];
        let (h00, h10, h01, h11) = (h(i0, j0), h(i1, j0), h(i0, j1), h(i1, j1));
        let height =
            (1.0 - s) * (1.0 - t) * h00 + s * (1.0 - t) * h10 + (1.0 - s) * t * h01 + s * t * h11;
        let dhdx = if self.nx > 1 {
            ((1.0 - t) * (h10 - h00) + t * (h11 - h01)) / self.dx_m
        } else {
            0.0
        };
        let dhdy = if self.ny > 1 {
            ((1.0 - s) * (h01 - h00) + s * (h11 - h10)) / self.dy_m
        } else {
            0.0
        };
        (height, dhdx, dhdy)
    }

    /// Unit upward normal at (x, y).
    pub fn normal(&self, x: f64, y: f64) -> [f64; 3] {
        let (_, gx, gy) = self.height_and_slope(x, y);
        let n = (gx * gx + gy * gy + 1.0).sqrt();
        [-gx / n, -gy / n, 1.0 / n]
    }

    /// Check sizes and values; `context` names the file.
    pub fn validate(&self, context: &str) -> Result<(), StateError> {
        let bad = |field: &str, problem: String| StateError::invalid(context, field, problem);
        if self.nx == 0 || self.ny == 0 {
            return Err(bad("nx", "and ny must be at least 1".into()));
        }
        if !(self.dx_m > 0.0 && self.dy_m > 0.0) {
            return Err(bad("dx_m", "and dy_m must be positive lengths in m".into()));
        }
        if self.heights_m.len() != self.nx * self.ny {
            return Err(bad(
                "heights_m",
                format!(
                    "has {} values, expected nx * ny = {}",
                    self.heights_m.len(),
                    self.nx * self.ny
                ),
            ));
        }
        if let Some(k) = self
            .heights_m
            .iter()
            .position(|h| !(h.is_finite() && h.abs() <= MAX_HEIGHT_M))
        {
            return Err(bad(
                &format!("heights_m[{k}]"),
                format!(
                    "is {} m; a pavement height must be finite and within +-{MAX_HEIGHT_M} m",
                    self.heights_m[k]
                ),
            ));
        }
        if let Some(v) = &self.voids {
            if v.column_start.len() != self.nx * self.ny + 1 {
                return Err(bad(
                    "voids.column_start",
                    format!("needs nx * ny + 1 = {} entries", self.nx * self.ny + 1),
                ));
            }
            let n_runs = *v.column_start.last().unwrap_or(&0);
            if v.closed_runs.windows(2).any(|w| w[0] >= w[1])
                || v.closed_runs.last().is_some_and(|&r| r >= n_runs)
            {
                return Err(bad(
                    "voids.closed_runs",
                    "must be ascending run indices below the number of runs".into(),
                ));
            }
            if v.runs.len() != 2 * *v.column_start.last().unwrap_or(&0) as usize {
                return Err(bad(
                    "voids.runs",
                    "must hold two voxel indices per run".into(),
                ));
            }
            if !(0.0..=1.0).contains(&v.porosity)
                || !(0.0..=v.porosity).contains(&v.connected_porosity)
            {
                return Err(bad(
                    "voids.porosity",
                    "must lie in [0, 1] with connected_porosity <= porosity".into(),
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::document::{parse_document, to_ron};
    use crate::provenance::ProvenanceBuilder;
    use crate::{Document, RunOutcome};
    use std::path::Path;

    /// A plane h = a x + b y + c on a clamped grid: bilinear interpolation is exact for it.
    fn plane(periodic: bool) -> Surface {
        let (nx, ny, dx, dy) = (5, 4, 0.001, 0.002);
        let heights_m = (0..ny)
            .flat_map(|j| (0..nx).map(move |i| 0.1 * i as f64 * dx - 0.2 * j as f64 * dy + 0.003))
            .collect();
        Surface {
            source: "plane".into(),
            nx,
            ny,
            dx_m: dx,
            dy_m: dy,
            periodic,
            heights_m,
            metrics: TextureMetrics::default(),
            voids: None,
        }
    }

    #[test]
    fn bilinear_height_and_normal_of_a_plane_are_exact() {
        let s = plane(false);
        let (x, y) = (0.00237, 0.00411);
        assert!((s.height(x, y) - (0.1 * x - 0.2 * y + 0.003)).abs() < 1e-15);
        let n = s.normal(x, y);
        let m = (0.1f64 * 0.1 + 0.2 * 0.2 + 1.0).sqrt();
        for (a, b) in n.iter().zip([-0.1 / m, 0.2 / m, 1.0 / m]) {
            assert!((a - b).abs() < 1e-12, "{n:?}");
        }
        // Clamped outside the grid.
        assert!((s.height(-1.0, 0.0) - s.heights_m[0]).abs() < 1e-15);
    }

    #[test]
    fn periodic_surface_wraps() {
        let s = plane(true);
        let (lx, ly) = s.extent_m();
        let (x, y) = (0.0013, 0.0021);
        assert!((s.height(x + lx, y - 2.0 * ly) - s.height(x, y)).abs() < 1e-15);
    }

    #[test]
    fn round_trip_with_void_mask() {
        let mut s = plane(false);
        s.voids = Some(VoidMask {
            nz: 10,
            dz_m: 0.001,
            z0_m: 0.0,
            porosity: 0.1,
            connected_porosity: 0.05,
            column_start: (0..=s.nx * s.ny).map(|c| c.min(1) as u32).collect(),
            runs: vec![2, 4],
            closed_runs: vec![0],
        });
        s.validate("plane").unwrap();
        let v = s.voids.as_ref().unwrap();
        assert!(v.is_void(0, 3) && !v.is_void(0, 4) && !v.is_void(1, 3));
        assert!(!v.is_connected_void(0, 3));
        let prov = ProvenanceBuilder::new("test", "0").finish(RunOutcome::Completed);
        let doc = Document::new(s, prov);
        let back: Document<Surface> =
            parse_document(Path::new("surface.ron"), &to_ron(&doc).unwrap()).unwrap();
        assert_eq!(back, doc);
    }

    #[test]
    fn wrong_number_of_heights_is_refused() {
        let mut s = plane(false);
        s.heights_m.pop();
        let e = s.validate("s.ron").unwrap_err().to_string();
        assert!(e.contains("s.ron") && e.contains("heights_m"), "{e}");
    }

    #[test]
    fn test_surface_with_height_1e300_is_refused() {
        let s = Surface {
            nx: 2,
            ny: 1,
            dx_m: 1e-3,
            dy_m: 1e-3,
            heights_m: vec![0.0, 1e300],
            ..Default::default()
        };
        let e = s.validate("s.ron").unwrap_err().to_string();
        assert!(e.contains("heights_m[1]") && e.contains("1 m"), "{e}");
    }
}
