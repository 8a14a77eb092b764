//! What a steady-rolling run writes: the `rolling` state, `operating_points.csv`,
//! `summary.csv`, the plots (Fx/Fz against the slip ratio, Fy and Mz against the slip angle,
//! the contact pressure and shear prints) and the VTU of the rolling tire.

use crate::newton_krylov::Report;
use crate::points::point_deformation;
use crate::problem::{node_x, Rolling};
use roadgrip_fem::vtu::{CellType, DataArray, UnstructuredGrid};
use roadgrip_mechanics::model::Solid;
use roadgrip_plot::{Chart, FieldImage, Series};
use roadgrip_state::footprint::Footprint;
use roadgrip_state::material::Material;
use roadgrip_state::rolling::{ContactNode, PointResult, RingLoss, Rolling as RollingState};
use roadgrip_state::summary::Summary;
use roadgrip_state::table::Table;
use roadgrip_state::{write_document, Document, StateError};
use std::path::Path;
use std::time::Instant;

/// Cornering stiffness -dFy/dalpha at alpha -> 0 (N/deg) from the points at kappa = 0 with the
/// smallest nonzero slip angle and the free-rolling point.
pub fn cornering_stiffness(points: &[PointResult]) -> Option<f64> {
    let free = points.first()?;
    let p = points
        .iter()
        .filter(|p| p.operating.slip_ratio == 0.0 && p.operating.slip_angle_deg != 0.0)
        .min_by(|a, b| {
            a.operating
                .slip_angle_deg
                .abs()
                .total_cmp(&b.operating.slip_angle_deg.abs())
        })?;
    Some(-(p.wrench.fy_n - free.wrench.fy_n) / p.operating.slip_angle_deg)
}

/// Von Mises equivalent of the element's mean Green-Lagrange strain.
fn element_strain(problem: &Rolling<'_>, u: &[f64], s: usize) -> f64 {
    let m = problem.model;
    let ids = m.solids[s].nodes();
    let x0: Vec<[f64; 3]> = ids.iter().map(|&n| m.nodes[n as usize]).collect();
    let ue: Vec<[f64; 3]> = ids
        .iter()
        .map(|&n| {
            let n = n as usize;
            [u[3 * n], u[3 * n + 1], u[3 * n + 2]]
        })
        .collect();
    let mut e = [[0.0f64; 3]; 3];
    for q in 0..ids.len() {
        let (f, _) = point_deformation(&x0, &ue, q)
            .unwrap_or(([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], 0.0));
        for i in 0..3 {
            for j in 0..3 {
                let c: f64 = (0..3).map(|k| f[k][i] * f[k][j]).sum();
                e[i][j] += 0.5 * (c - if i == j { 1.0 } else { 0.0 }) / ids.len() as f64;
            }
        }
    }
    let tr = (e[0][0] + e[1][1] + e[2][2]) / 3.0;
    let mut dd = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            let d = e[i][j] - if i == j { tr } else { 0.0 };
            dd += d * d;
        }
    }
    (2.0 / 3.0 * dd).sqrt()
}

/// The files a rolling state names and the rubber's temperatures.
pub struct RunFiles<'a> {
    /// The tire mesh, the footprint and the material document (absolute paths).
    pub mesh: &'a str,
    pub footprint: &'a str,
    pub material: &'a str,
    /// Per cross-section cell, degC.
    pub cell_temperature_c: &'a [f64],
}

/// The rolling state of the solution `u` of `problem` (the last point of `points`).
#[allow(clippy::too_many_arguments)]
pub fn state(
    footprint: &Footprint,
    files: &RunFiles<'_>,
    material: &Material,
    section: &[u32],
    problem: &Rolling<'_>,
    u: &[f64],
    points: &[PointResult],
    omega_free: f64,
) -> RollingState {
    let m = problem.model;
    let result = points
        .last()
        .cloned()
        .expect("a run has at least the free-rolling point");
    let t_rev = std::f64::consts::TAU / problem.drive.omega_rad_s;
    let mut element_energy = vec![0.0; m.solids.len()];
    debug_assert!(
        matches!(problem.rubber, crate::problem::Rubber::Elastic(_))
            || problem.transported.power_w.len() == problem.streams.n_points(),
        "the state is written after the figures of the last point, which form the dashpot power"
    );
    if !problem.transported.power_w.is_empty() {
        for (p, w) in problem.transported.power_w.iter().enumerate() {
            element_energy[problem.streams.element[p] as usize] += w * t_rev;
        }
    }
    let rings = (0..problem.rings.n_element_rings())
        .map(|k| {
            let ring = problem.rings.element_ring(k);
            RingLoss {
                section_cell: section[ring[0] as usize],
                energy_per_revolution_j: ring.iter().map(|&e| element_energy[e as usize]).sum(),
                strain_cycle: ring
                    .iter()
                    .map(|&e| element_strain(problem, u, e as usize))
                    .collect(),
            }
        })
        .collect();
    let c = m.contact.as_ref().expect("a rolling model has a road");
    let contact = problem
        .contact
        .iter()
        .enumerate()
        .filter(|(_, cp)| cp.pressure > 0.0)
        .map(|(i, cp)| {
            let n = c.nodes[i] as usize;
            let up = problem.rings.node_upstream[n] as usize;
            let dt = problem.drive.time_for(problem.rings.node_dtheta[n]);
            let (x, xu) = (node_x(m, u, n), node_x(m, u, up));
            ContactNode {
                node: n as u32,
                position_m: x,
                pressure_pa: cp.pressure,
                shear_pa: [-cp.traction[0], -cp.traction[1]],
                slip_velocity_m_s: {
                    let v = problem.drive.road_velocity();
                    [(x[0] - xu[0]) / dt - v[0], (x[1] - xu[1]) / dt - v[1]]
                },
                sticking: cp.sticking,
                friction_power_w: cp.friction_w,
            }
        })
        .collect();
    RollingState {
        tire: footprint.tire.clone(),
        mesh_file: files.mesh.into(),
        material: material.name.clone(),
        footprint_file: files.footprint.into(),
        material_file: files.material.into(),
        cell_temperature_c: files.cell_temperature_c.to_vec(),
        result,
        points: points.to_vec(),
        free_rolling_omega_rad_s: Some(omega_free),
        effective_rolling_radius_m: Some(problem.drive.speed_m_s / omega_free),
        element_energy_per_revolution_j: element_energy,
        rings,
        contact,
        deformed_nodes_m: (0..m.nodes.len()).map(|n| node_x(m, u, n)).collect(),
        definitions: "axle frame: x forward, y along the axle, z up; forces and moments on the tire \
            from the road about the wheel centre (SAE J670 axes, Fx > 0 traction); slip ratio kappa = \
            (V - omega R_e) / V (thesis eq. 7.89, > 0 braking) with R_e = V / omega_free; slip angle \
            alpha turns the road velocity to -V (cos alpha, sin alpha, 0); rolling resistance = \
            (dashpot + friction power) / V; energy per revolution = dashpot dissipation rate x \
            2 pi / omega (thesis eq. 4.36-4.40)"
            .into(),
        transient: None,
    }
}

fn points_table(points: &[PointResult]) -> Table {
    let mut t = Table::new(&[
        "slip_ratio",
        "slip_angle_deg",
        "omega_rad_s",
        "fx_n",
        "fy_n",
        "fz_n",
        "mx_nm",
        "my_nm",
        "mz_nm",
        "rolling_resistance_n",
        "dissipation_w",
        "axle_torque_nm",
        "friction_w",
        "input_w",
        "energy_error",
        "loaded_radius_m",
        "newton_iterations",
    ]);
    for p in points {
        let w = &p.wrench;
        t.push(&[
            p.operating.slip_ratio,
            p.operating.slip_angle_deg,
            p.operating.omega_rad_s,
            w.fx_n,
            w.fy_n,
            w.fz_n,
            w.mx_nm,
            w.my_nm,
            w.mz_nm,
            p.rolling_resistance_n,
            p.energy.viscous_w,
            p.axle_torque_nm,
            p.energy.friction_w,
            p.energy.input_w,
            p.energy.relative_error,
            p.loaded_radius_m,
            p.newton_iterations as f64,
        ]);
    }
    t
}

fn plots(out: &Path, problem: &Rolling<'_>, state: &RollingState) -> Result<(), StateError> {
    let pts = &state.points;
    let plot_err = |e: roadgrip_plot::PlotError| {
        StateError::invalid(out.display().to_string(), "plots", e.to_string())
    };
    let slip: Vec<(f64, f64)> = pts
        .iter()
        .filter(|p| p.operating.slip_angle_deg == 0.0)
        .map(|p| (p.operating.slip_ratio, p.wrench.fx_n / p.wrench.fz_n))
        .collect();
    if slip.len() > 1 {
        Chart::new(
            "Longitudinal force against slip ratio",
            "slip ratio kappa (-)",
            "Fx / Fz (-)",
        )
        .with(Series::line("steady rolling", slip))
        .write(&out.join("fx_over_fz_vs_slip"))
        .map_err(plot_err)?;
    }
    let corner: Vec<&PointResult> = pts
        .iter()
        .filter(|p| p.operating.slip_ratio == 0.0)
        .collect();
    if corner.iter().any(|p| p.operating.slip_angle_deg != 0.0) {
        Chart::new(
            "Lateral force against slip angle",
            "slip angle (deg)",
            "Fy (N)",
        )
        .with(Series::line(
            "Fy",
            corner
                .iter()
                .map(|p| (p.operating.slip_angle_deg, p.wrench.fy_n))
                .collect(),
        ))
        .write(&out.join("fy_vs_slip_angle"))
        .map_err(plot_err)?;
        Chart::new(
            "Aligning moment against slip angle",
            "slip angle (deg)",
            "Mz (N m)",
        )
        .with(Series::line(
            "Mz",
            corner
                .iter()
                .map(|p| (p.operating.slip_angle_deg, p.wrench.mz_nm))
                .collect(),
        ))
        .write(&out.join("mz_vs_slip_angle"))
        .map_err(plot_err)?;
    }
    if !state.contact.is_empty() {
        contact_prints(out, &state.contact, "rolling")?;
    }
    let _ = problem;
    Ok(())
}

/// The contact pressure and shear prints of `contact` (`contact_pressure`, `contact_shear`, PNG
/// and SVG) on a 2 mm raster, each cell the nearest contact node's within 6 mm; `what` names
/// the run in the titles.
pub fn contact_prints(out: &Path, contact: &[ContactNode], what: &str) -> Result<(), StateError> {
    let plot_err = |e: roadgrip_plot::PlotError| {
        StateError::invalid(out.display().to_string(), "plots", e.to_string())
    };
    let cell = 2.0e-3;
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for c in contact {
        x0 = x0.min(c.position_m[0]);
        x1 = x1.max(c.position_m[0]);
        y0 = y0.min(c.position_m[1]);
        y1 = y1.max(c.position_m[1]);
    }
    let (x0, y0) = (x0 - 5.0 * cell, y0 - 5.0 * cell);
    let nx = ((x1 + 5.0 * cell - x0) / cell).ceil() as usize;
    let ny = ((y1 + 5.0 * cell - y0) / cell).ceil() as usize;
    let mut pressure = vec![f64::NAN; nx * ny];
    let mut shear = vec![f64::NAN; nx * ny];
    let mut dist = vec![f64::MAX; nx * ny];
    let reach = 3.0 * cell;
    for c in contact {
        let (cx, cy) = (c.position_m[0], c.position_m[1]);
        let (i0, j0) = (
            ((cx - reach - x0) / cell).floor().max(0.0) as usize,
            ((cy - reach - y0) / cell).floor().max(0.0) as usize,
        );
        for j in j0..ny.min(j0 + 7) {
            for i in i0..nx.min(i0 + 7) {
                let (px, py) = (x0 + (i as f64 + 0.5) * cell, y0 + (j as f64 + 0.5) * cell);
                let d = (px - cx).hypot(py - cy);
                if d < reach && d < dist[j * nx + i] {
                    dist[j * nx + i] = d;
                    pressure[j * nx + i] = c.pressure_pa * 1e-3;
                    shear[j * nx + i] = c.shear_pa[0].hypot(c.shear_pa[1]) * 1e-3;
                }
            }
        }
    }
    let extent = (
        (x0 * 1e3, (x0 + nx as f64 * cell) * 1e3),
        (y0 * 1e3, (y0 + ny as f64 * cell) * 1e3),
    );
    for (stem, title, values, label) in [
        (
            "contact_pressure",
            format!("Contact pressure ({what})"),
            &pressure,
            "pressure (kPa)",
        ),
        (
            "contact_shear",
            format!("Contact shear ({what})"),
            &shear,
            "|shear| (kPa)",
        ),
    ] {
        FieldImage {
            title,
            values,
            nx,
            ny,
            extent,
            x_label: "x (mm, forward)".into(),
            y_label: "y (mm, axle)".into(),
            value_label: label.into(),
        }
        .write(&out.join(stem))
        .map_err(plot_err)?;
    }
    Ok(())
}

fn vtu(path: &Path, problem: &Rolling<'_>, state: &RollingState) -> Result<(), StateError> {
    let m = problem.model;
    let mut g = UnstructuredGrid {
        points: state.deformed_nodes_m.clone(),
        ..Default::default()
    };
    push_solids(&mut g, &m.solids);
    let mut disp = Vec::with_capacity(3 * m.nodes.len());
    for (x, x0) in state.deformed_nodes_m.iter().zip(&m.nodes) {
        disp.extend((0..3).map(|i| x[i] - x0[i]));
    }
    g.point_data.push(DataArray::vector("displacement_m", disp));
    let (mut p, mut sh, mut stick) = (
        vec![0.0; m.nodes.len()],
        vec![0.0; 3 * m.nodes.len()],
        vec![0.0; m.nodes.len()],
    );
    for c in &state.contact {
        let n = c.node as usize;
        p[n] = c.pressure_pa;
        sh[3 * n] = c.shear_pa[0];
        sh[3 * n + 1] = c.shear_pa[1];
        stick[n] = if c.sticking { 1.0 } else { -1.0 };
    }
    g.point_data
        .push(DataArray::scalar("contact_pressure_pa", p));
    g.point_data.push(DataArray::vector("contact_shear_pa", sh));
    g.point_data
        .push(DataArray::scalar("stick_1_slip_minus1", stick));
    let vol_rate: Vec<f64> = state
        .element_energy_per_revolution_j
        .iter()
        .map(|e| e / (std::f64::consts::TAU / problem.drive.omega_rad_s))
        .collect();
    g.cell_data
        .push(DataArray::scalar("dissipation_w", vol_rate));
    g.write(path)
}

/// The rubber elements as VTK cells (the wedge's nodes in VTK's order).
pub fn push_solids(g: &mut UnstructuredGrid, solids: &[Solid]) {
    for s in solids {
        match s {
            Solid::Hex(h) => g.push_cell(CellType::Hexahedron, &h.map(|n| n as usize)),
            Solid::Wedge(w) => g.push_cell(
                CellType::Wedge,
                &[w[0], w[2], w[1], w[3], w[5], w[4]].map(|n| n as usize),
            ),
        }
    }
}

/// Write the state, the tables, the summary, the plots (when `draw`) and the VTU; returns the
/// summary.
#[allow(clippy::too_many_arguments)]
pub fn write_all(
    out: &Path,
    problem: &Rolling<'_>,
    doc: &Document<RollingState>,
    reports: &[Report],
    slip_stiffness: f64,
    analyse_s: f64,
    start: Instant,
    draw: bool,
) -> Result<Summary, StateError> {
    let st = &doc.payload;
    write_document(&out.join("rolling.ron"), doc)?;
    points_table(&st.points).write(&out.join("operating_points.csv"))?;
    if draw {
        plots(out, problem, st)?;
    }
    vtu(&out.join("tire_roll.vtu"), problem, st)?;
    let free = &st.points[0];
    let last = &st.result;
    let mut s = Summary::new();
    s.num(
        "effective_rolling_radius",
        st.effective_rolling_radius_m.unwrap_or(f64::NAN),
        "m",
    )
    .num(
        "free_rolling_omega",
        st.free_rolling_omega_rad_s.unwrap_or(f64::NAN),
        "rad/s",
    )
    .num("loaded_radius", free.loaded_radius_m, "m")
    .num(
        "rolling_resistance_coefficient",
        free.rolling_resistance_n / free.wrench.fz_n,
        "-",
    )
    .num("rolling_resistance", free.rolling_resistance_n, "N")
    .num("free_rolling_fx", free.wrench.fx_n, "N")
    .num("free_rolling_energy_error", free.energy.relative_error, "-")
    .num("longitudinal_slip_stiffness", slip_stiffness, "N");
    if let Some(c) = cornering_stiffness(&st.points) {
        s.num("cornering_stiffness", c, "N/deg");
    }
    let total = |f: fn(&Report) -> f64| reports.iter().map(f).sum::<f64>();
    let newton = total(|r| r.newton as f64);
    let krylov = total(|r| r.krylov as f64);
    let factors = total(|r| r.factorisations as f64);
    s.num("fx_over_fz", last.wrench.fx_n / last.wrench.fz_n, "-")
        .num("fy_over_fz", last.wrench.fy_n / last.wrench.fz_n, "-")
        .num("fz", last.wrench.fz_n, "N")
        .num("dissipation", last.energy.viscous_w, "W")
        .num("operating_points", st.points.len() as f64, "-")
        .num("newton_iterations", newton, "-")
        .num("jacobian_products", krylov, "-")
        .num("factorisations", factors, "-")
        .num("factorisation_time", total(|r| r.factor_s), "s")
        .num(
            "residual_evaluations",
            total(|r| r.residual_evaluations as f64),
            "-",
        )
        .num("residual_time", total(|r| r.residual_s), "s")
        .num("krylov_time", total(|r| r.solve_s), "s")
        .num("analysis_time", analyse_s, "s")
        .num("wall_time", start.elapsed().as_secs_f64(), "s");
    s.write(&out.join("summary.csv"))?;
    Ok(s)
}
