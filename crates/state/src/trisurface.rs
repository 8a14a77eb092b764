//! A closed or open triangle surface with node positions and velocities: the way a solid body
//! (a rigid wheel, the deformed tire's outer surface) is handed to a fluid solver, and the way
//! the fluid solver's nodal forces come back.

use crate::StateError;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct TriSurface {
    /// Node positions, m.
    pub nodes: Vec<[f64; 3]>,
    /// Node velocities, m/s (empty means at rest).
    pub velocities: Vec<[f64; 3]>,
    /// Triangles as node indices, counter-clockwise seen from outside (outward normals).
    pub triangles: Vec<[u32; 3]>,
}

impl TriSurface {
    /// Area-weighted outward normal of triangle `t` (length = twice its area), m^2.
    pub fn area_normal(&self, t: usize) -> [f64; 3] {
        let [a, b, c] = self.triangles[t].map(|i| self.nodes[i as usize]);
        let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ]
    }

    /// Total area, m^2.
    pub fn area(&self) -> f64 {
        (0..self.triangles.len())
            .map(|t| {
                let n = self.area_normal(t);
                0.5 * (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt()
            })
            .sum()
    }

    /// Enclosed volume by the divergence theorem (meaningful for a closed surface), m^3.
    pub fn enclosed_volume(&self) -> f64 {
        (0..self.triangles.len())
            .map(|t| {
                let a = self.nodes[self.triangles[t][0] as usize];
                let n = self.area_normal(t);
                (a[0] * n[0] + a[1] * n[1] + a[2] * n[2]) / 6.0
            })
            .sum()
    }

    /// The closed surface of the axis-aligned box [lo, hi] (outward normals), m.
    pub fn cuboid(lo: [f64; 3], hi: [f64; 3]) -> Self {
        let nodes = vec![
            [lo[0], lo[1], lo[2]],
            [hi[0], lo[1], lo[2]],
            [hi[0], hi[1], lo[2]],
            [lo[0], hi[1], lo[2]],
            [lo[0], lo[1], hi[2]],
            [hi[0], lo[1], hi[2]],
            [hi[0], hi[1], hi[2]],
            [lo[0], hi[1], hi[2]],
        ];
        let q = |a: u32, b: u32, c: u32, d: u32| [[a, b, c], [a, c, d]];
        let triangles = [
            q(0, 3, 2, 1),
            q(4, 5, 6, 7),
            q(0, 1, 5, 4),
            q(2, 3, 7, 6),
            q(1, 2, 6, 5),
            q(0, 4, 7, 3),
        ]
        .concat();
        TriSurface {
            nodes,
            velocities: vec![],
            triangles,
        }
    }

    /// Check indices and array sizes; `context` names the file.
    pub fn validate(&self, context: &str) -> Result<(), StateError> {
        if !self.velocities.is_empty() && self.velocities.len() != self.nodes.len() {
            return Err(StateError::invalid(
                context,
                "velocities",
                format!(
                    "has {} entries, expected one per node ({}) or none",
                    self.velocities.len(),
                    self.nodes.len()
                ),
            ));
        }
        if let Some((t, _)) = self
            .triangles
            .iter()
            .enumerate()
            .find(|(_, tri)| tri.iter().any(|&i| i as usize >= self.nodes.len()))
        {
            return Err(StateError::invalid(
                context,
                format!("triangles[{t}]"),
                "names a node that does not exist",
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_cube_area_and_volume() {
        let s = TriSurface::cuboid([0.0; 3], [1.0; 3]);
        assert!((s.area() - 6.0).abs() < 1e-14);
        assert!((s.enclosed_volume() - 1.0).abs() < 1e-14);
        let b = TriSurface::cuboid([0.0, 0.0, 0.0], [2.0, 3.0, 0.5]);
        assert!((b.enclosed_volume() - 3.0).abs() < 1e-14, "outward normals");
        assert!(s.validate("cube").is_ok());
    }
}
