//! `roadgrip.tire-mesh`: the tire as finite elements. A 2D axisymmetric cross-section in
//! (r, z) with region tags, rebar lines and named boundary sets, and optionally the 3D mesh
//! revolved from it with rebar membranes.
//!
//! Coordinates, m. 2D: r = distance from the axle, z = axial (lateral) position, tire centre
//! plane at z = 0. 3D: x forward (rolling direction), y along the axle (y = z of the section),
//! z up; the axle is the y axis and the section at angle theta about it sits at
//! x = r sin(theta), z = -r cos(theta), so theta = 0 is the bottom of the tire, where it meets
//! the road. Element node orderings and local face numbers follow Abaqus (CAX4/CAX3,
//! C3D8/C3D6): quad edges S1 = (1,2), S2 = (2,3), S3 = (3,4), S4 = (4,1); triangle edges
//! S1 = (1,2), S2 = (2,3), S3 = (3,1); hexahedron faces S1 = (1,2,3,4), S2 = (5,8,7,6),
//! S3 = (1,5,6,2), S4 = (2,6,7,3), S5 = (3,7,8,4), S6 = (4,8,5,1); wedge faces S1 = (1,2,3),
//! S2 = (4,6,5), S3 = (1,4,5,2), S4 = (2,5,6,3), S5 = (3,6,4,1). Indices are 0-based.

use crate::{StateError, StateKind};
use serde::{Deserialize, Serialize};

/// Names of the boundary sets every stage relies on.
pub mod sets {
    /// Bead faces mounted on the rim.
    pub const RIM: &str = "RIM";
    /// Inner surface loaded by the inflation pressure (contained air).
    pub const CAVITY: &str = "CAVITY";
    /// Outer tread surface (meets the road).
    pub const TREAD_SURFACE: &str = "TREAD_SURFACE";
    /// Outer sidewall surfaces (to ambient air).
    pub const SIDEWALL_SURFACE: &str = "SIDEWALL_SURFACE";
}

/// A 2D cell of the cross-section.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum Cell2d {
    Quad([u32; 4]),
    Tri([u32; 3]),
}

/// A 3D cell of the revolved tire.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum Cell3d {
    Hex([u32; 8]),
    Wedge([u32; 6]),
}

/// Elastic fibre material of a rebar layer (steel cord, polyester, nylon).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RebarMaterial {
    pub name: String,
    pub youngs_modulus_pa: f64,
    pub poisson: f64,
    pub density_kg_m3: f64,
}

/// A rebar layer: cords of cross-section `area_m2` every `spacing_m`, at `angle_deg` to the
/// circumferential direction (0 = along the circumference, 90 = radial/meridional as in a
/// radial carcass ply); thesis Table 3.1.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RebarLayer {
    pub name: String,
    pub material: RebarMaterial,
    pub area_m2: f64,
    pub spacing_m: f64,
    pub angle_deg: f64,
}

/// A named set of nodes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NodeSet {
    pub name: String,
    pub nodes: Vec<u32>,
}

/// A named set of element faces (element index, local face number 1-based as Abaqus S1..S6).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FaceSet {
    pub name: String,
    pub faces: Vec<(u32, u8)>,
}

/// The 2D axisymmetric cross-section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Mesh2d {
    /// (r, z), m
    pub nodes: Vec<[f64; 2]>,
    pub cells: Vec<Cell2d>,
    /// Region index of each cell into `TireMesh::regions`.
    pub cell_region: Vec<u16>,
    /// Rebar lines: per layer (index into `TireMesh::rebar`), the 2-node segments on the section.
    pub rebar_lines: Vec<(u16, Vec<[u32; 2]>)>,
    pub node_sets: Vec<NodeSet>,
    pub face_sets: Vec<FaceSet>,
}

/// The revolved 3D tire.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Mesh3d {
    /// (x, y, z), m
    pub nodes: Vec<[f64; 3]>,
    pub cells: Vec<Cell3d>,
    pub cell_region: Vec<u16>,
    /// Rebar membranes: per layer, 4-node quads on nodes shared with the host cells.
    pub rebar_membranes: Vec<(u16, Vec<[u32; 4]>)>,
    /// Angles theta of the section planes, rad, ascending over [0, 2 pi).
    pub section_angles_rad: Vec<f64>,
    pub node_sets: Vec<NodeSet>,
    pub face_sets: Vec<FaceSet>,
}

/// The tire mesh document.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TireMesh {
    pub name: String,
    /// Region names (TREAD, SIDEWALL, LINER, BEAD, APEX, ...), indexed by `cell_region`.
    pub regions: Vec<String>,
    pub rebar: Vec<RebarLayer>,
    pub mesh2d: Mesh2d,
    pub mesh3d: Option<Mesh3d>,
}

impl StateKind for TireMesh {
    const SCHEMA: &'static str = "roadgrip.tire-mesh";
    const VERSION: u32 = 1;
    fn check(&self, context: &str) -> Result<(), StateError> {
        self.validate(context)
    }
}

impl Mesh2d {
    /// The face set of that name, if the mesh has one.
    pub fn face_set(&self, name: &str) -> Option<&FaceSet> {
        self.face_sets.iter().find(|s| s.name == name)
    }

    /// The node set of that name, if the mesh has one.
    pub fn node_set(&self, name: &str) -> Option<&NodeSet> {
        self.node_sets.iter().find(|s| s.name == name)
    }

    /// The corners of cell `cell` in (r, z), m, in the cell's node order.
    pub fn corners(&self, cell: usize) -> Vec<[f64; 2]> {
        let ids: &[u32] = match &self.cells[cell] {
            Cell2d::Quad(n) => n,
            Cell2d::Tri(n) => n,
        };
        ids.iter().map(|&n| self.nodes[n as usize]).collect()
    }

    /// The volume of cell `cell` revolved about the axle, m^3: V = 2 pi int r dA (Pappus),
    /// with the polygon integral int r dA = 1/6 sum (r_i + r_j)(r_i z_j - r_j z_i) over the
    /// edges i -> j (Green's theorem; exact for the straight-edged cells of a section).
    pub fn revolved_volume(&self, cell: usize) -> f64 {
        let p = self.corners(cell);
        let mut int_r = 0.0;
        for i in 0..p.len() {
            let (a, b) = (p[i], p[(i + 1) % p.len()]);
            int_r += (a[0] + b[0]) * (a[0] * b[1] - b[0] * a[1]);
        }
        std::f64::consts::TAU * (int_r / 6.0).abs()
    }

    /// The two nodes of local edge `face` (1-based) of cell `cell`.
    pub fn edge_nodes(&self, cell: u32, face: u8) -> [u32; 2] {
        match self.cells[cell as usize] {
            Cell2d::Quad(n) => [n[(face as usize - 1) % 4], n[face as usize % 4]],
            Cell2d::Tri(n) => [n[(face as usize - 1) % 3], n[face as usize % 3]],
        }
    }
}

impl Mesh3d {
    pub fn face_set(&self, name: &str) -> Option<&FaceSet> {
        self.face_sets.iter().find(|s| s.name == name)
    }

    pub fn node_set(&self, name: &str) -> Option<&NodeSet> {
        self.node_sets.iter().find(|s| s.name == name)
    }
}

impl TireMesh {
    /// Index of a region by name.
    pub fn region(&self, name: &str) -> Option<u16> {
        self.regions
            .iter()
            .position(|r| r == name)
            .map(|i| i as u16)
    }

    /// Check node coordinates (finite), rebar constants (positive, Poisson's ratio in
    /// (-1, 0.5)), indices and sizes; `context` names the file.
    pub fn validate(&self, context: &str) -> Result<(), StateError> {
        let m = &self.mesh2d;
        let n = m.nodes.len() as u32;
        if let Some(i) = m
            .nodes
            .iter()
            .position(|p| !p.iter().all(|x| x.is_finite()))
        {
            return Err(StateError::invalid(
                context,
                format!("mesh2d.nodes[{i}]"),
                format!(
                    "is {:?}; coordinates must be finite lengths in m",
                    m.nodes[i]
                ),
            ));
        }
        if let Some(m3) = &self.mesh3d {
            if let Some(i) = m3
                .nodes
                .iter()
                .position(|p| !p.iter().all(|x| x.is_finite()))
            {
                return Err(StateError::invalid(
                    context,
                    format!("mesh3d.nodes[{i}]"),
                    format!(
                        "is {:?}; coordinates must be finite lengths in m",
                        m3.nodes[i]
                    ),
                ));
            }
        }
        for l in &self.rebar {
            let r = &l.material;
            for (field, v) in [
                ("area_m2", l.area_m2),
                ("spacing_m", l.spacing_m),
                ("material.youngs_modulus_pa", r.youngs_modulus_pa),
                ("material.density_kg_m3", r.density_kg_m3),
            ] {
                if !(v > 0.0 && v.is_finite()) {
                    return Err(StateError::invalid(
                        context,
                        format!("rebar[{}].{field}", l.name),
                        format!("is {v}; must be finite and > 0"),
                    ));
                }
            }
            if !(r.poisson > -1.0 && r.poisson < 0.5 && l.angle_deg.is_finite()) {
                return Err(StateError::invalid(
                    context,
                    format!("rebar[{}]", l.name),
                    "needs a Poisson's ratio in (-1, 0.5) and a finite angle",
                ));
            }
        }
        if m.cell_region.len() != m.cells.len() {
            return Err(StateError::invalid(
                context,
                "mesh2d.cell_region",
                "must have one entry per cell",
            ));
        }
        for (i, c) in m.cells.iter().enumerate() {
            let ids: &[u32] = match c {
                Cell2d::Quad(q) => q,
                Cell2d::Tri(t) => t,
            };
            if ids.iter().any(|&k| k >= n) {
                return Err(StateError::invalid(
                    context,
                    format!("mesh2d.cells[{i}]"),
                    "names a node that does not exist",
                ));
            }
        }
        if let Some(i) = m
            .cell_region
            .iter()
            .position(|&r| r as usize >= self.regions.len())
        {
            return Err(StateError::invalid(
                context,
                format!("mesh2d.cell_region[{i}]"),
                "names a region that does not exist",
            ));
        }
        for s in &m.face_sets {
            if let Some(&(c, f)) = s.faces.iter().find(|&&(c, f)| {
                c as usize >= m.cells.len()
                    || f == 0
                    || f as usize
                        > if matches!(m.cells[c as usize], Cell2d::Quad(_)) {
                            4
                        } else {
                            3
                        }
            }) {
                return Err(StateError::invalid(
                    context,
                    format!("mesh2d.face_sets[{}]", s.name),
                    format!("face ({c}, S{f}) does not exist"),
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> TireMesh {
        TireMesh {
            name: "square".into(),
            regions: vec!["TREAD".into()],
            rebar: vec![],
            mesh2d: Mesh2d {
                nodes: vec![[0.3, 0.0], [0.31, 0.0], [0.31, 0.01], [0.3, 0.01]],
                cells: vec![Cell2d::Quad([0, 1, 2, 3])],
                cell_region: vec![0],
                ..Default::default()
            },
            mesh3d: None,
        }
    }

    #[test]
    fn test_mesh_with_a_nan_node_is_refused_naming_it() {
        assert!(square().validate("m.ron").is_ok());
        let mut m = square();
        m.mesh2d.nodes[2][1] = f64::NAN;
        let e = m.validate("m.ron").unwrap_err().to_string();
        assert!(e.contains("m.ron") && e.contains("mesh2d.nodes[2]"), "{e}");
    }

    #[test]
    fn the_revolved_volume_of_a_square_ring_is_its_closed_form() {
        // r from 0.30 to 0.31, z over 0.01: V = pi (r1^2 - r0^2) dz
        let m = square();
        let exact = std::f64::consts::PI * (0.31f64.powi(2) - 0.3f64.powi(2)) * 0.01;
        let v = m.mesh2d.revolved_volume(0);
        assert!((v - exact).abs() < 1e-15, "{v} vs {exact}");
        // a triangle: the half below the diagonal, Pappus with the centroid's radius
        let mut t = m.mesh2d.clone();
        t.cells = vec![Cell2d::Tri([0, 1, 2])];
        let tri = std::f64::consts::TAU * 0.5e-4 * (0.3 + 0.31 + 0.31) / 3.0;
        assert!((t.revolved_volume(0) - tri).abs() < 1e-15);
    }
}
