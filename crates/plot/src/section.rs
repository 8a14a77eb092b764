//! Sampling a field of the tire cross-section on a regular grid for a colour map: each cell is
//! split into triangles (a quad along its 1-3 diagonal); a nodal field is interpolated linearly
//! (barycentric) at every grid point inside, a per-cell field is constant over its cell; grid
//! points outside the section are NaN. The grid has the axial coordinate z along x and the
//! radius r along y.

use crate::FieldImage;
use roadgrip_state::tire_mesh::{Cell2d, Mesh2d};

/// A sampled field: `values[j * nx + i]` at z = z0 + (i + 1/2) dz, r = r0 + (j + 1/2) dr.
#[derive(Debug, Clone)]
pub struct Raster {
    pub nx: usize,
    pub ny: usize,
    pub z_range: (f64, f64),
    pub r_range: (f64, f64),
    pub values: Vec<f64>,
}

impl Raster {
    /// The raster as a colour map with axes in mm (z across, r up).
    pub fn image<'a>(&'a self, title: &str, value_label: &str) -> FieldImage<'a> {
        FieldImage {
            title: title.to_string(),
            values: &self.values,
            nx: self.nx,
            ny: self.ny,
            extent: (
                (self.z_range.0 * 1e3, self.z_range.1 * 1e3),
                (self.r_range.0 * 1e3, self.r_range.1 * 1e3),
            ),
            x_label: "z, axial (mm)".into(),
            y_label: "r, radius (mm)".into(),
            value_label: value_label.to_string(),
        }
    }
}

/// Sample nodal `values` of `mesh` on a grid `nx` points wide (height from the aspect ratio).
pub fn rasterise(mesh: &Mesh2d, values: &[f64], nx: usize) -> Raster {
    sample(mesh, nx, |_, n, l| {
        l[0] * values[n[0]] + l[1] * values[n[1]] + l[2] * values[n[2]]
    })
}

/// Sample per-cell `values` of `mesh` (one per cell, constant over it) on a grid `nx` points
/// wide.
pub fn rasterise_cells(mesh: &Mesh2d, values: &[f64], nx: usize) -> Raster {
    sample(mesh, nx, |c, _, _| values[c])
}

/// The grid of `mesh`, `nx` points wide, with `value(cell, triangle nodes, barycentric
/// coordinates)` at every grid point inside a cell.
fn sample(mesh: &Mesh2d, nx: usize, value: impl Fn(usize, [usize; 3], [f64; 3]) -> f64) -> Raster {
    let (mut z0, mut z1, mut r0, mut r1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for p in &mesh.nodes {
        r0 = r0.min(p[0]);
        r1 = r1.max(p[0]);
        z0 = z0.min(p[1]);
        z1 = z1.max(p[1]);
    }
    let w = (z1 - z0).max(1e-12);
    let hgt = (r1 - r0).max(1e-12);
    let ny = ((nx as f64 * hgt / w).round() as usize).clamp(2, 4 * nx);
    let (dz, dr) = (w / nx as f64, hgt / ny as f64);
    let mut out = vec![f64::NAN; nx * ny];
    let mut tri = |cell: usize, a: usize, b: usize, c: usize| {
        let p = [mesh.nodes[a], mesh.nodes[b], mesh.nodes[c]];
        let det =
            (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]) - (p[2][1] - p[0][1]) * (p[1][0] - p[0][0]);
        if det == 0.0 {
            return;
        }
        let zmin = p.iter().map(|q| q[1]).fold(f64::INFINITY, f64::min);
        let zmax = p.iter().map(|q| q[1]).fold(f64::NEG_INFINITY, f64::max);
        let rmin = p.iter().map(|q| q[0]).fold(f64::INFINITY, f64::min);
        let rmax = p.iter().map(|q| q[0]).fold(f64::NEG_INFINITY, f64::max);
        let i0 = (((zmin - z0) / dz - 0.5).floor().max(0.0)) as usize;
        let i1 = ((((zmax - z0) / dz - 0.5).ceil()) as usize).min(nx - 1);
        let j0 = (((rmin - r0) / dr - 0.5).floor().max(0.0)) as usize;
        let j1 = ((((rmax - r0) / dr - 0.5).ceil()) as usize).min(ny - 1);
        for j in j0..=j1 {
            let r = r0 + (j as f64 + 0.5) * dr;
            for i in i0..=i1 {
                let z = z0 + (i as f64 + 0.5) * dz;
                // barycentric coordinates in the (z, r) plane
                let l1 = ((z - p[0][1]) * (p[2][0] - p[0][0])
                    - (p[2][1] - p[0][1]) * (r - p[0][0]))
                    / det;
                let l2 = ((p[1][1] - p[0][1]) * (r - p[0][0])
                    - (z - p[0][1]) * (p[1][0] - p[0][0]))
                    / det;
                let l0 = 1.0 - l1 - l2;
                let tol = -1e-9;
                if l0 >= tol && l1 >= tol && l2 >= tol {
                    out[j * nx + i] = value(cell, [a, b, c], [l0, l1, l2]);
                }
            }
        }
    };
    for (k, c) in mesh.cells.iter().enumerate() {
        match *c {
            Cell2d::Quad(q) => {
                tri(k, q[0] as usize, q[1] as usize, q[2] as usize);
                tri(k, q[0] as usize, q[2] as usize, q[3] as usize);
            }
            Cell2d::Tri(t) => tri(k, t[0] as usize, t[1] as usize, t[2] as usize),
        }
    }
    Raster {
        nx,
        ny,
        z_range: (z0, z1),
        r_range: (r0, r1),
        values: out,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_linear_field_is_sampled_exactly_and_outside_is_nan() {
        // one triangle (r, z): (0.2, 0), (0.3, 0), (0.2, 0.1); field = 10 r + 3 z
        let mesh = Mesh2d {
            nodes: vec![[0.2, 0.0], [0.3, 0.0], [0.2, 0.1]],
            cells: vec![Cell2d::Tri([0, 1, 2])],
            cell_region: vec![0],
            ..Default::default()
        };
        let v: Vec<f64> = mesh
            .nodes
            .iter()
            .map(|p| 10.0 * p[0] + 3.0 * p[1])
            .collect();
        let r = rasterise(&mesh, &v, 20);
        let (mut inside, mut outside) = (0, 0);
        for j in 0..r.ny {
            for i in 0..r.nx {
                let z = r.z_range.0 + (i as f64 + 0.5) * (r.z_range.1 - r.z_range.0) / r.nx as f64;
                let rr = r.r_range.0 + (j as f64 + 0.5) * (r.r_range.1 - r.r_range.0) / r.ny as f64;
                let x = r.values[j * r.nx + i];
                if x.is_nan() {
                    outside += 1;
                } else {
                    inside += 1;
                    assert!((x - (10.0 * rr + 3.0 * z)).abs() < 1e-12);
                }
            }
        }
        assert!(inside > 150 && outside > 150, "{inside} {outside}");
    }

    #[test]
    fn a_cell_field_is_constant_over_each_cell() {
        // two triangles side by side in z: values 1 and 2
        let mesh = Mesh2d {
            nodes: vec![[0.2, 0.0], [0.3, 0.0], [0.3, 0.1], [0.2, 0.1]],
            cells: vec![Cell2d::Tri([0, 1, 2]), Cell2d::Tri([0, 2, 3])],
            cell_region: vec![0, 0],
            ..Default::default()
        };
        let r = rasterise_cells(&mesh, &[1.0, 2.0], 20);
        let dz = (r.z_range.1 - r.z_range.0) / r.nx as f64;
        let dr = (r.r_range.1 - r.r_range.0) / r.ny as f64;
        for j in 0..r.ny {
            for i in 0..r.nx {
                let z = r.z_range.0 + (i as f64 + 0.5) * dz;
                let rr = r.r_range.0 + (j as f64 + 0.5) * dr;
                // cell 0 lies below the diagonal from (r, z) = (0.2, 0) to (0.3, 0.1)
                let expect = if rr - 0.2 > z + 1e-9 {
                    1.0
                } else if rr - 0.2 < z - 1e-9 {
                    2.0
                } else {
                    continue;
                };
                assert_eq!(r.values[j * r.nx + i], expect, "at r {rr}, z {z}");
            }
        }
    }
}
