//! What `pave-surface` writes: `surface.ron` (the state), `surface.png` (height map, or the
//! profile for a single line), `surface.vtu` (the height field as a quad surface), `psd.csv` and
//! `psd.png` (height PSD along x) and `summary.csv`.

use crate::psd::row_psd;
use crate::Error;
use roadgrip_fem::vtu::{CellType, DataArray, UnstructuredGrid};
use roadgrip_plot::{Chart, FieldImage, Series};
use roadgrip_state::atomic::create_dir;
use roadgrip_state::summary::Summary;
use roadgrip_state::surface::Surface;
use roadgrip_state::table::Table;
use roadgrip_state::{write_document, Document, Provenance};
use std::path::Path;

/// Most points written to `surface.vtu`; larger fields are subsampled (every s-th node).
pub const VTU_MAX_POINTS: usize = 250_000;

/// The texture rows of `summary.csv` (mm) plus porosity where a volume is known.
pub fn summary_rows(s: &Surface, out: &mut Summary) {
    let m = &s.metrics;
    out.num("mpd", m.mpd_m * 1e3, "mm")
        .num("etd", m.etd_m * 1e3, "mm")
        .num("rms_height", m.rms_height_m * 1e3, "mm")
        .num("mpd_baseline", m.baseline_m * 1e3, "mm")
        .num("mpd_segments", m.segments as f64, "-");
    if let Some(v) = &s.voids {
        out.num("porosity", v.porosity, "-")
            .num("connected_porosity", v.connected_porosity, "-");
    }
    out.num("nx", s.nx as f64, "-")
        .num("ny", s.ny as f64, "-")
        .num("dx", s.dx_m * 1e3, "mm");
}

/// Write every output of a surface into `dir`.
pub fn write_all(
    dir: &Path,
    surface: &Surface,
    prov: Provenance,
    summary: &Summary,
) -> Result<(), Error> {
    create_dir(dir)?;
    write_document(
        &dir.join("surface.ron"),
        &Document::new(surface.clone(), prov),
    )?;
    let (lx, ly) = surface.extent_m();
    if surface.ny == 1 {
        let pts = (0..surface.nx)
            .map(|i| (i as f64 * surface.dx_m * 1e3, surface.heights_m[i] * 1e3))
            .collect();
        Chart::new(&format!("Profile: {}", surface.source), "x (mm)", "z (mm)")
            .with(Series::line("profile", pts))
            .write(&dir.join("surface"))?;
    } else {
        let mean = surface.heights_m.iter().sum::<f64>() / surface.heights_m.len() as f64;
        let mm: Vec<f64> = surface.heights_m.iter().map(|h| (h - mean) * 1e3).collect();
        FieldImage {
            title: format!(
                "{}: MPD {:.2} mm, ETD {:.2} mm",
                surface.source,
                surface.metrics.mpd_m * 1e3,
                surface.metrics.etd_m * 1e3
            ),
            values: &mm,
            nx: surface.nx,
            ny: surface.ny,
            extent: ((0.0, lx * 1e3), (0.0, ly * 1e3)),
            x_label: "x (mm)".into(),
            y_label: "y (mm)".into(),
            value_label: "height about mean (mm)".into(),
        }
        .write_png(&dir.join("surface.png"))?;
        surface_vtu(surface).write(&dir.join("surface.vtu"))?;
    }
    let psd = row_psd(&surface.heights_m, surface.nx, surface.dx_m);
    if !psd.is_empty() {
        let mut t = Table::new(&["frequency_1_per_m", "wavelength_mm", "psd_m3"]);
        for &(f, p) in &psd {
            t.push(&[f, 1e3 / f, p]);
        }
        t.write(&dir.join("psd.csv"))?;
        Chart::new("Height PSD along x", "spatial frequency (1/m)", "PSD (m^3)")
            .log_x()
            .log_y()
            .with(Series::line("PSD", psd))
            .write(&dir.join("psd"))?;
    }
    summary.write(&dir.join("summary.csv"))?;
    Ok(())
}

/// The height field as a quad surface (m), subsampled to at most [`VTU_MAX_POINTS`] points.
pub fn surface_vtu(s: &Surface) -> UnstructuredGrid {
    let mut step = 1;
    while s.nx.div_ceil(step) * s.ny.div_ceil(step) > VTU_MAX_POINTS {
        step += 1;
    }
    let is: Vec<usize> = (0..s.nx).step_by(step).collect();
    let js: Vec<usize> = (0..s.ny).step_by(step).collect();
    let mut g = UnstructuredGrid::default();
    let mut h = Vec::with_capacity(is.len() * js.len());
    for &j in &js {
        for &i in &is {
            let z = s.heights_m[j * s.nx + i];
            g.points.push([i as f64 * s.dx_m, j as f64 * s.dy_m, z]);
            h.push(z);
        }
    }
    let w = is.len();
    for b in 0..js.len().saturating_sub(1) {
        for a in 0..w.saturating_sub(1) {
            let n = b * w + a;
            g.push_cell(CellType::Quad, &[n, n + 1, n + w + 1, n + w]);
        }
    }
    g.point_data.push(DataArray::scalar("height_m", h));
    g
}
