//! Files of a thermal run: nodal and element temperature CSV, the history CSV of a transient,
//! the VTU of the section, and the pictures (temperature field over the section, region
//! histories).

use crate::Error;
use roadgrip_fem::vtu::{DataArray, UnstructuredGrid};
use roadgrip_plot::section::rasterise;
use roadgrip_plot::{Chart, Series};
use roadgrip_state::atomic::write_atomic;
use roadgrip_state::temperature::{History, Temperature};
use roadgrip_state::tire_mesh::TireMesh;
use std::fmt::Write;
use std::path::Path;

/// `nodal_temperature.csv`: node,r_m,z_m,temperature_c.
pub fn nodal_csv(path: &Path, mesh: &TireMesh, t: &[f64]) -> Result<(), Error> {
    let mut s = String::from("node,r_m,z_m,temperature_c\n");
    for (i, (p, v)) in mesh.mesh2d.nodes.iter().zip(t).enumerate() {
        let _ = writeln!(s, "{i},{},{},{v}", p[0], p[1]);
    }
    Ok(write_atomic(path, s.as_bytes())?)
}

/// `element_temperature.csv`: cell,region,volume_m3,temperature_c.
pub fn element_csv(path: &Path, mesh: &TireMesh, te: &[f64], vol: &[f64]) -> Result<(), Error> {
    let mut s = String::from("cell,region,volume_m3,temperature_c\n");
    for (c, (v, t)) in vol.iter().zip(te).enumerate() {
        let region = &mesh.regions[mesh.mesh2d.cell_region[c] as usize];
        let _ = writeln!(s, "{c},{region},{v},{t}");
    }
    Ok(write_atomic(path, s.as_bytes())?)
}

/// `history.csv`: time_s and one `<part>_c` column per average.
pub fn history_csv(path: &Path, h: &History) -> Result<(), Error> {
    let mut s = String::from("time_s");
    for (name, _) in &h.columns {
        let _ = write!(s, ",{name}_c");
    }
    s.push('\n');
    for (k, t) in h.time_s.iter().enumerate() {
        let _ = write!(s, "{t}");
        for (_, col) in &h.columns {
            let _ = write!(s, ",{}", col[k]);
        }
        s.push('\n');
    }
    Ok(write_atomic(path, s.as_bytes())?)
}

/// `temperature.vtu`: the section in the (r, z) plane (x = r, y = z) with nodal and element
/// temperatures and region indices.
pub fn vtu(path: &Path, mesh: &TireMesh, doc: &Temperature) -> Result<(), Error> {
    let mut g = UnstructuredGrid::section(&mesh.mesh2d);
    g.point_data.push(DataArray::scalar(
        "temperature_c",
        doc.nodal_temperature_c.clone(),
    ));
    g.cell_data.push(DataArray::scalar(
        "element_temperature_c",
        doc.element_temperature_c.clone(),
    ));
    Ok(g.write(path)?)
}

/// `temperature_field.png/svg`: the field rasterised over the section.
pub fn field_plot(stem: &Path, mesh: &TireMesh, t: &[f64], title: &str) -> Result<(), Error> {
    rasterise(&mesh.mesh2d, t, 480)
        .image(title, "temperature (C)")
        .write(stem)?;
    Ok(())
}

/// The thesis' probes, drawn in the history chart (the CSV holds every region).
const PLOTTED: [&str; 5] = ["tread", "shoulder", "belt_edge", "sidewall", "bead"];

/// `history.png/svg`: the averages of the thesis' probes over time (all parts when the mesh
/// has none of them).
pub fn history_plot(stem: &Path, h: &History, title: &str) -> Result<(), Error> {
    let mut chart = Chart::new(title, "time (s)", "average temperature (C)");
    let any = h.columns.iter().any(|(n, _)| PLOTTED.contains(&n.as_str()));
    for (name, col) in h
        .columns
        .iter()
        .filter(|(n, _)| !any || PLOTTED.contains(&n.as_str()))
    {
        chart = chart.with(Series::line(
            name,
            h.time_s.iter().copied().zip(col.iter().copied()).collect(),
        ));
    }
    chart.write(stem)?;
    Ok(())
}
