//! Output of a static run: the `footprint` state, the load-deflection table, the pressure
//! prints (PNG, like the Fuji-film prints of thesis Fig. 3.6), the load-deflection chart and
//! the VTU of the deformed tire with stresses and contact pressure.

use crate::footprint::StaticResult;
use roadgrip_fem::solid::tensor::von_mises;
use roadgrip_fem::vtu::{CellType, DataArray, UnstructuredGrid};
use roadgrip_mechanics::load_path::Solver;
use roadgrip_mechanics::model::{Face, Solid};
use roadgrip_mechanics::tire::{TireMaterials, TireModel};
use roadgrip_plot::{Chart, FieldImage, PlotError, Series};
use roadgrip_state::footprint::{Footprint, LoadPoint, NodePressure, PressureImage};
use roadgrip_state::table::Table;
use roadgrip_state::trisurface::TriSurface;
use roadgrip_state::StateError;
use std::collections::HashMap;
use std::path::Path;

/// How the reported figures are defined (written into the state file).
pub const DEFINITIONS: &str = "length = extent of the contact patch along x (rolling direction), width = extent along y (axle), \
both measured on a 1 mm raster of the road plane where the deformed tread (gap interpolated linearly over the tread faces) \
penetrates the road; area = raster area of the patch; mean pressure = contact force / tributary area of the nodes in contact; peak pressure = largest nodal \
contact pressure (penalty x penetration); deflection = inflated unloaded radius at the bottom - loaded radius; \
loaded radius = axle to road plane";

/// The columns of `footprints.csv`.
pub const FOOTPRINT_COLUMNS: [&str; 7] = [
    "load_n",
    "length_mm",
    "width_mm",
    "area_m2",
    "mean_pressure_pa",
    "peak_pressure_pa",
    "deflection_mm",
];

/// The load-deflection table.
pub fn footprint_table(points: &[LoadPoint]) -> Table {
    let mut t = Table::new(&FOOTPRINT_COLUMNS);
    for p in points {
        t.push(&[
            p.load_n,
            1e3 * p.length_m,
            1e3 * p.width_m,
            p.area_m2,
            p.mean_pressure_pa,
            p.peak_pressure_pa,
            1e3 * p.deflection_m,
        ]);
    }
    t
}

/// The outer surface (tread and sidewalls) as outward triangles on compactly numbered nodes:
/// the mesh node of each surface node, and the triangles in surface numbers.
pub fn outer_surface_ids(tm: &TireModel) -> (Vec<u32>, Vec<[u32; 3]>) {
    let mut map: HashMap<u32, u32> = HashMap::new();
    let mut ids = Vec::new();
    let mut triangles = Vec::new();
    let mut id = |n: u32, ids: &mut Vec<u32>| {
        *map.entry(n).or_insert_with(|| {
            ids.push(n);
            (ids.len() - 1) as u32
        })
    };
    for f in &tm.outer_faces {
        match f {
            Face::Quad(q) => {
                let q = q.map(|n| id(n, &mut ids));
                triangles.push([q[0], q[1], q[2]]);
                triangles.push([q[0], q[2], q[3]]);
            }
            Face::Tri(t) => triangles.push(t.map(|n| id(n, &mut ids))),
        }
    }
    (ids, triangles)
}

/// The deformed outer surface (tread and sidewalls) as outward triangles, compactly numbered
/// ([`outer_surface_ids`]).
pub fn outer_surface(tm: &TireModel, u: &[f64]) -> TriSurface {
    let (ids, triangles) = outer_surface_ids(tm);
    let nodes = ids
        .iter()
        .map(|&n| {
            let p = tm.model.nodes[n as usize];
            let i = 3 * n as usize;
            [p[0] + u[i], p[1] + u[i + 1], p[2] + u[i + 2]]
        })
        .collect();
    TriSurface {
        nodes,
        velocities: vec![],
        triangles,
    }
}

/// The footprint document of the last load, computed on the mesh `mesh_file` (relative to
/// the footprint's directory) with the materials `mats`, the tire at `temperature_c`.
#[allow(clippy::too_many_arguments)]
pub fn footprint_document(
    tm: &TireModel,
    res: &StaticResult,
    contact: Vec<NodePressure>,
    inflation_pa: f64,
    mats: &TireMaterials,
    temperature_c: f64,
    mesh_file: &str,
) -> Footprint {
    let u = &res.u;
    let deformed = tm
        .model
        .nodes
        .iter()
        .enumerate()
        .map(|(i, p)| [p[0] + u[3 * i], p[1] + u[3 * i + 1], p[2] + u[3 * i + 2]])
        .collect();
    let empty = LoadPoint {
        load_n: 0.0,
        deflection_m: 0.0,
        loaded_radius_m: res.inflated_radius_m,
        length_m: 0.0,
        width_m: 0.0,
        area_m2: 0.0,
        mean_pressure_pa: 0.0,
        peak_pressure_pa: 0.0,
    };
    Footprint {
        tire: tm.name.clone(),
        inflation_pa,
        rubber_shear_modulus_pa: mats.rubber.g,
        rubber_bulk_modulus_pa: mats.rubber.k,
        rebar_youngs_pa: mats.rebar_youngs_pa.clone(),
        contact_penalty_pa_m: mats.penalty_pa_m,
        contact_smoothing_m: mats.contact_smoothing_m,
        mesh_file: Some(mesh_file.into()),
        temperature_c,
        inflated_radius_m: res.inflated_radius_m,
        result: res.points.last().cloned().unwrap_or(empty),
        load_deflection: res.points.clone(),
        contact,
        image: res.images.last().cloned().unwrap_or_default(),
        deformed_nodes_m: deformed,
        outer_surface: outer_surface(tm, u),
        definitions: DEFINITIONS.into(),
    }
}

/// The pressure print as a PNG (kPa; white where there is no contact).
pub fn write_print(image: &PressureImage, title: &str, path: &Path) -> Result<(), PlotError> {
    if image.nx == 0 || image.ny == 0 {
        return Ok(());
    }
    let values: Vec<f64> = image
        .pressure_pa
        .iter()
        .map(|&p| if p > 0.0 { p / 1e3 } else { f64::NAN })
        .collect();
    let (x0, y0) = (1e3 * image.origin_m[0], 1e3 * image.origin_m[1]);
    let c = 1e3 * image.cell_m;
    FieldImage {
        title: title.into(),
        values: &values,
        nx: image.nx,
        ny: image.ny,
        extent: (
            (x0, x0 + c * image.nx as f64),
            (y0, y0 + c * image.ny as f64),
        ),
        x_label: "x, rolling direction (mm)".into(),
        y_label: "y, axle (mm)".into(),
        value_label: "contact pressure (kPa)".into(),
    }
    .write_png(path)
}

/// Load-deflection and footprint size against load.
pub fn write_curves(points: &[LoadPoint], stem: &Path) -> Result<(), PlotError> {
    let defl: Vec<(f64, f64)> = points
        .iter()
        .map(|p| (1e3 * p.deflection_m, p.load_n))
        .collect();
    Chart::new("Load-deflection", "deflection (mm)", "wheel load (N)")
        .with(Series::line("tire-static", defl))
        .write(stem)
}

/// VTU of the deformed tire: displacement, contact pressure (nodes), Cauchy stress, von Mises
/// stress and mean dilatation (cells).
pub fn write_vtu(tm: &TireModel, solver: &Solver, path: &Path) -> Result<(), StateError> {
    let m = &tm.model;
    let u = &solver.u;
    let mut g = UnstructuredGrid {
        points: m
            .nodes
            .iter()
            .enumerate()
            .map(|(i, p)| [p[0] + u[3 * i], p[1] + u[3 * i + 1], p[2] + u[3 * i + 2]])
            .collect(),
        ..Default::default()
    };
    for s in &m.solids {
        match s {
            Solid::Hex(h) => g.push_cell(CellType::Hexahedron, &h.map(|n| n as usize)),
            // VTK's wedge has its first triangle's normal pointing away from the second
            Solid::Wedge(w) => g.push_cell(
                CellType::Wedge,
                &[w[0], w[2], w[1], w[3], w[5], w[4]].map(|n| n as usize),
            ),
        }
    }
    g.point_data.push(DataArray::vector(
        "displacement_m",
        u[..3 * m.nodes.len()].to_vec(),
    ));
    let mut cp = vec![0.0; m.nodes.len()];
    if let Some(c) = &m.contact {
        for (&n, s) in c.nodes.iter().zip(solver.system.contact_state(u)) {
            cp[n as usize] = s.0;
        }
    }
    g.point_data
        .push(DataArray::scalar("contact_pressure_pa", cp));
    let st = solver.system.stresses(u);
    let mut sig = Vec::with_capacity(6 * st.len());
    let mut vm = Vec::with_capacity(st.len());
    let mut jb = Vec::with_capacity(st.len());
    for s in &st {
        let s = s.unwrap_or_default();
        sig.extend_from_slice(&s.cauchy);
        vm.push(von_mises(&s.cauchy));
        jb.push(s.j_bar);
    }
    g.cell_data.push(DataArray {
        name: "cauchy_stress_pa".into(),
        components: 6,
        values: sig,
    });
    g.cell_data.push(DataArray::scalar("von_mises_pa", vm));
    g.cell_data.push(DataArray::scalar("mean_dilatation", jb));
    g.write(path)
}
