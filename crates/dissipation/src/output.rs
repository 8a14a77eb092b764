//! What a dissipation run writes: the `heat-source` state, `summary.csv`, `cells.csv` (heat per
//! cross-section cell), `tread_flux.csv` (frictional flux per tread face), the heat-rate field
//! and the tread's flux profile as pictures, and `heat_source.vtu`.

use crate::stage::{Error, Sources};
use roadgrip_fem::vtu::{DataArray, UnstructuredGrid};
use roadgrip_plot::section::rasterise_cells;
use roadgrip_plot::{Chart, Series};
use roadgrip_state::heat_source::HeatSource;
use roadgrip_state::rolling::Rolling;
use roadgrip_state::summary::Summary;
use roadgrip_state::table::Table;
use roadgrip_state::tire_mesh::TireMesh;
use roadgrip_state::{write_document, Document};
use std::path::Path;
use std::time::Instant;

/// Write every output of `src` into `out` and return the summary.
#[allow(clippy::too_many_arguments)]
pub fn write_all(
    out: &Path,
    rolling: &Rolling,
    mesh: &TireMesh,
    src: &Sources,
    share: f64,
    doc: &Document<HeatSource>,
    plots: bool,
    start: Instant,
) -> Result<Summary, Error> {
    cells_table(mesh, src).write(&out.join("cells.csv"))?;
    tread_table(mesh, src).write(&out.join("tread_flux.csv"))?;
    vtu(&out.join("heat_source.vtu"), mesh, &src.heat)?;
    if plots {
        pictures(out, mesh, src)?;
    }
    write_document(&out.join("heat_source.ron"), doc)?;
    let s = summary(rolling, mesh, src, share, start);
    s.write(&out.join("summary.csv"))?;
    Ok(s)
}

fn summary(
    rolling: &Rolling,
    mesh: &TireMesh,
    src: &Sources,
    share: f64,
    start: Instant,
) -> Summary {
    let p = &rolling.result;
    let v = p.operating.speed_m_s;
    let mut s = Summary::new();
    s.num(
        "heat_total",
        src.heat.total_volumetric_w + src.tread.tire_w,
        "W",
    )
    .num("heat_viscous", src.heat.total_volumetric_w, "W")
    .num("heat_friction", src.tread.tire_w, "W")
    .num("friction_power", src.tread.patch_w, "W")
    .num("friction_share_tire", share, "-")
    .num(
        "rolling_resistance_from_dissipation",
        (src.viscous_w + src.tread.patch_w) / v,
        "N",
    )
    .num("rolling_resistance_from_axle", p.energy.input_w / v, "N")
    .num("energy_balance_error", p.energy.relative_error, "-")
    .num("revolution_time", rolling.revolution_time_s(), "s")
    .num("mapping_error", src.mapping_error, "-")
    .num("mapping_outside_fraction", src.outside_fraction, "-")
    .num(
        "peak_heat_rate",
        src.heat
            .volumetric_w_m3
            .iter()
            .fold(0.0, |a: f64, &b| a.max(b)),
        "W/m^3",
    );
    for (r, name) in mesh.regions.iter().enumerate() {
        let w: f64 = src
            .cell_w
            .iter()
            .zip(&mesh.mesh2d.cell_region)
            .filter(|(_, &cr)| cr as usize == r)
            .map(|(w, _)| w)
            .sum();
        s.num(&format!("heat_{name}"), w, "W");
    }
    s.num("wall_time", start.elapsed().as_secs_f64(), "s");
    s
}

fn centroid(mesh: &TireMesh, c: usize) -> [f64; 2] {
    let p = mesh.mesh2d.corners(c);
    let n = p.len() as f64;
    [
        p.iter().map(|q| q[0]).sum::<f64>() / n,
        p.iter().map(|q| q[1]).sum::<f64>() / n,
    ]
}

fn cells_table(mesh: &TireMesh, src: &Sources) -> Table {
    let mut t = Table::new(&[
        "cell",
        "region",
        "r_m",
        "z_m",
        "volume_m3",
        "heat_w",
        "heat_rate_w_m3",
    ]);
    for (c, w) in src.cell_w.iter().enumerate() {
        let x = centroid(mesh, c);
        t.push_cells(vec![
            c.to_string(),
            mesh.regions[mesh.mesh2d.cell_region[c] as usize].clone(),
            x[0].to_string(),
            x[1].to_string(),
            mesh.mesh2d.revolved_volume(c).to_string(),
            w.to_string(),
            src.heat.volumetric_w_m3[c].to_string(),
        ]);
    }
    t
}

fn tread_table(mesh: &TireMesh, src: &Sources) -> Table {
    let mut t = Table::new(&["cell", "face", "z_m", "flux_w_m2", "heat_w"]);
    for (f, z) in src.tread.faces.iter().zip(&src.tread.face_z_m) {
        let [a, b] = mesh
            .mesh2d
            .edge_nodes(f.cell, f.face)
            .map(|n| mesh.mesh2d.nodes[n as usize]);
        let area = std::f64::consts::PI * (b[0] - a[0]).hypot(b[1] - a[1]) * (a[0] + b[0]);
        t.push(&[
            f.cell as f64,
            f.face as f64,
            *z,
            f.flux_w_m2,
            f.flux_w_m2 * area,
        ]);
    }
    t
}

/// `heat_source.vtu`: the section in the (r, z) plane (x = r, y = z) with the heat rate and
/// heat per cell and the region index.
fn vtu(path: &Path, mesh: &TireMesh, heat: &HeatSource) -> Result<(), Error> {
    let mut g = UnstructuredGrid::section(&mesh.mesh2d);
    g.cell_data.push(DataArray::scalar(
        "heat_rate_w_m3",
        heat.volumetric_w_m3.clone(),
    ));
    Ok(g.write(path)?)
}

/// `heat_rate_field.png/svg` (the dashpot heat rate over the section) and
/// `tread_flux.png/svg` (the frictional flux into the tread across its width).
fn pictures(out: &Path, mesh: &TireMesh, src: &Sources) -> Result<(), Error> {
    let kw: Vec<f64> = src.heat.volumetric_w_m3.iter().map(|q| q * 1e-3).collect();
    rasterise_cells(&mesh.mesh2d, &kw, 480)
        .image(
            &format!(
                "dashpot heat rate, {:.1} W in all (thesis eq. 4.40)",
                src.heat.total_volumetric_w
            ),
            "heat rate (kW/m^3)",
        )
        .write(&out.join("heat_rate_field"))
        .map_err(|e| Error::Input(e.to_string()))?;
    let mut profile: Vec<(f64, f64)> = src
        .tread
        .face_z_m
        .iter()
        .zip(&src.tread.faces)
        .map(|(z, f)| (z * 1e3, f.flux_w_m2 * 1e-3))
        .collect();
    profile.sort_by(|a, b| a.0.total_cmp(&b.0));
    Chart::new(
        &format!(
            "frictional heat into the tread, {:.1} W of {:.1} W",
            src.tread.tire_w, src.tread.patch_w
        ),
        "z, axial (mm)",
        "flux averaged over a revolution (kW/m^2)",
    )
    .with(Series::line("tread faces", profile))
    .write(&out.join("tread_flux"))
    .map_err(|e| Error::Input(e.to_string()))?;
    Ok(())
}
