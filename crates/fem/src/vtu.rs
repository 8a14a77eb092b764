//! VTK XML unstructured-grid files (`.vtu`) that ParaView opens: points, cells of any linear
//! type, and named point and cell data arrays. Written as ASCII with full f64 precision and
//! atomically, so a viewer never sees half a file.

use roadgrip_state::atomic::write_atomic;
use roadgrip_state::StateError;
use std::fmt::Write;
use std::path::Path;

/// VTK cell type codes of the linear cells roadgrip writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
pub enum CellType {
    Line = 3,
    Triangle = 5,
    Quad = 9,
    Tetra = 10,
    Hexahedron = 12,
    Wedge = 13,
}

impl CellType {
    pub fn nodes(self) -> usize {
        match self {
            CellType::Line => 2,
            CellType::Triangle => 3,
            CellType::Quad => 4,
            CellType::Tetra => 4,
            CellType::Hexahedron => 8,
            CellType::Wedge => 6,
        }
    }
}

/// A named data array with `components` values per point or per cell.
#[derive(Debug, Clone)]
pub struct DataArray {
    pub name: String,
    pub components: usize,
    pub values: Vec<f64>,
}

impl DataArray {
    pub fn scalar(name: &str, values: Vec<f64>) -> Self {
        DataArray {
            name: name.to_string(),
            components: 1,
            values,
        }
    }
    pub fn vector(name: &str, values: Vec<f64>) -> Self {
        DataArray {
            name: name.to_string(),
            components: 3,
            values,
        }
    }
}

/// An unstructured grid: points (x, y, z), cells as flat connectivity with their types.
#[derive(Debug, Clone, Default)]
pub struct UnstructuredGrid {
    pub points: Vec<[f64; 3]>,
    pub connectivity: Vec<usize>,
    pub types: Vec<CellType>,
    pub point_data: Vec<DataArray>,
    pub cell_data: Vec<DataArray>,
}

impl UnstructuredGrid {
    /// The cells of a tire cross-section in the (r, z) plane (x = r, y = z), with its region
    /// index as cell data.
    pub fn section(m: &roadgrip_state::tire_mesh::Mesh2d) -> Self {
        use roadgrip_state::tire_mesh::Cell2d;
        let mut g = UnstructuredGrid {
            points: m.nodes.iter().map(|p| [p[0], p[1], 0.0]).collect(),
            ..Default::default()
        };
        for c in &m.cells {
            match c {
                Cell2d::Quad(q) => g.push_cell(CellType::Quad, &q.map(|i| i as usize)),
                Cell2d::Tri(t) => g.push_cell(CellType::Triangle, &t.map(|i| i as usize)),
            }
        }
        g.cell_data.push(DataArray::scalar(
            "region",
            m.cell_region.iter().map(|&r| r as f64).collect(),
        ));
        g
    }

    /// Append a cell; `nodes` must have as many entries as the type needs.
    pub fn push_cell(&mut self, ty: CellType, nodes: &[usize]) {
        assert_eq!(
            nodes.len(),
            ty.nodes(),
            "cell {ty:?} needs {} nodes",
            ty.nodes()
        );
        self.connectivity.extend_from_slice(nodes);
        self.types.push(ty);
    }

    /// The VTU text.
    pub fn to_xml(&self) -> String {
        let n_cells = self.types.len();
        let mut s = String::with_capacity(64 * (self.points.len() + self.connectivity.len()));
        s.push_str("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<UnstructuredGrid>\n");
        let _ = writeln!(
            s,
            "<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">",
            self.points.len(),
            n_cells
        );
        s.push_str(
            "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n",
        );
        for p in &self.points {
            let _ = writeln!(s, "{} {} {}", p[0], p[1], p[2]);
        }
        s.push_str("</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
        push_ints(&mut s, self.connectivity.iter().copied());
        s.push_str("</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
        let mut off = 0;
        push_ints(
            &mut s,
            self.types.iter().map(|t| {
                off += t.nodes();
                off
            }),
        );
        s.push_str("</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
        push_ints(&mut s, self.types.iter().map(|&t| t as usize));
        s.push_str("</DataArray>\n</Cells>\n");
        write_data(&mut s, "PointData", &self.point_data);
        write_data(&mut s, "CellData", &self.cell_data);
        s.push_str("</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
        s
    }

    /// Check array lengths and write the file.
    pub fn write(&self, path: &Path) -> Result<(), StateError> {
        let bad = |field: &str, problem: String| {
            StateError::invalid(path.display().to_string(), field, problem)
        };
        let n_conn: usize = self.types.iter().map(|t| t.nodes()).sum();
        if n_conn != self.connectivity.len() {
            return Err(bad(
                "connectivity",
                format!(
                    "has {} entries, the cell types need {n_conn}",
                    self.connectivity.len()
                ),
            ));
        }
        if let Some(&i) = self.connectivity.iter().find(|&&i| i >= self.points.len()) {
            return Err(bad(
                "connectivity",
                format!("names point {i} of {}", self.points.len()),
            ));
        }
        for (arrays, n, kind) in [
            (&self.point_data, self.points.len(), "point"),
            (&self.cell_data, self.types.len(), "cell"),
        ] {
            for a in arrays {
                if a.values.len() != n * a.components {
                    return Err(bad(
                        &a.name,
                        format!(
                            "has {} values, expected {} for {n} {kind}s",
                            a.values.len(),
                            n * a.components
                        ),
                    ));
                }
            }
        }
        write_atomic(path, self.to_xml().as_bytes())
    }
}

fn push_ints(s: &mut String, it: impl Iterator<Item = usize>) {
    for (i, v) in it.enumerate() {
        let _ = write!(s, "{v}");
        s.push(if i % 16 == 15 { '\n' } else { ' ' });
    }
    s.push('\n');
}

fn write_data(s: &mut String, tag: &str, arrays: &[DataArray]) {
    if arrays.is_empty() {
        return;
    }
    let _ = writeln!(s, "<{tag}>");
    for a in arrays {
        let _ = writeln!(
            s,
            "<DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"ascii\">",
            a.name, a.components
        );
        for chunk in a.values.chunks(a.components.max(1)) {
            let line: Vec<String> = chunk.iter().map(|v| format!("{v}")).collect();
            let _ = writeln!(s, "{}", line.join(" "));
        }
        s.push_str("</DataArray>\n");
    }
    let _ = writeln!(s, "</{tag}>");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_hexahedron_with_data() {
        let mut g = UnstructuredGrid::default();
        for k in 0..2 {
            for &(x, y) in &[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
                g.points.push([x, y, k as f64]);
            }
        }
        g.push_cell(CellType::Hexahedron, &[0, 1, 2, 3, 4, 5, 6, 7]);
        g.cell_data.push(DataArray::scalar("region", vec![2.0]));
        g.point_data
            .push(DataArray::scalar("t", (0..8).map(f64::from).collect()));
        let xml = g.to_xml();
        assert!(xml.contains("NumberOfPoints=\"8\" NumberOfCells=\"1\""));
        assert!(xml.contains("\n12 \n"), "type code of a hexahedron");
        assert!(xml.contains("\n8 \n"), "offset after eight nodes");
        let dir = std::env::temp_dir().join(format!("roadgrip-vtu-{}", std::process::id()));
        g.write(&dir.join("h.vtu")).unwrap();
        g.cell_data[0].values.push(1.0);
        assert!(g
            .write(&dir.join("bad.vtu"))
            .unwrap_err()
            .to_string()
            .contains("region"));
        std::fs::remove_dir_all(dir).unwrap();
    }
}
