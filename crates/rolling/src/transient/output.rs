//! What a transient run writes: the `rolling` state (with its transient record), `history.csv`,
//! `summary.csv`, the plots (mu and its parts against the road travelled, the energy account,
//! the contact pressure and shear prints at the middle of the texture) and the VTU time series
//! of the tire on the texture (`frames/tire_NNN.vtu` collected by `tire_roll.pvd`).
//!
//! Per element, the energy per revolution is the viscous dissipation over the averaging window
//! (the work account's total, shared among the elements by their dashpot rates, which are
//! never negative) divided by its duration, times the revolution time (2 pi / omega, or
//! 2 pi R_e / V for a locked wheel); per contact node, the friction power is its friction energy over the window
//! divided by the duration. The dissipation stage reads both as it reads a steady state's.

use super::record::Record;
use super::run::Inputs;
use super::Config;
use crate::output::{contact_prints, push_solids};
use crate::stage::Error;
use roadgrip_fem::vtu::{DataArray, UnstructuredGrid};
use roadgrip_mechanics::explicit::Explicit;
use roadgrip_mechanics::model::Model;
use roadgrip_plot::{Chart, Series};
use roadgrip_state::provenance::Provenance;
use roadgrip_state::rolling::{
    ContactNode, EnergyBalance, OperatingPoint, PointResult, RingLoss, Rolling as RollingState,
    Transient, Wrench,
};
use roadgrip_state::summary::Summary;
use roadgrip_state::{write_document, Document, StateError};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// What the averaging window gathers as the run passes through it.
pub struct Window {
    /// Planned start and end, s.
    planned_s: [f64; 2],
    /// Duration planned, s.
    pub span_s: f64,
    /// Times it was entered and left (left: `None` while in it or if never left).
    entered: Option<(f64, Vec<f64>, f64, f64)>,
    left: Option<(f64, Vec<f64>, f64, f64)>,
    /// Friction energy per contact node inside the window, J.
    node_friction_j: Vec<f64>,
    /// The contact at the middle of the window.
    middle: Option<Vec<ContactNode>>,
}

impl Window {
    /// The window `[t0, t1]` (s).
    pub fn new(planned_s: [f64; 2]) -> Self {
        Window {
            planned_s,
            span_s: planned_s[1] - planned_s[0],
            entered: None,
            left: None,
            node_friction_j: vec![],
            middle: None,
        }
    }

    /// The window's planned start, s.
    pub fn start_s(&self) -> f64 {
        self.planned_s[0]
    }

    fn snapshot(ex: &Explicit<'_>) -> (f64, Vec<f64>, f64, f64) {
        (
            ex.energy_t,
            ex.parts.solids.energy.iter().map(|e| e.dashpot_j).collect(),
            ex.energy.viscous,
            ex.energy.friction,
        )
    }

    /// Look at the model after a step.
    pub fn observe(&mut self, ex: &Explicit<'_>) {
        let t = ex.energy_t;
        let c = ex.parts.contact.as_ref().expect("the tire has a road");
        if self.entered.is_none() && t >= self.planned_s[0] {
            // the snapshot holds this step's friction: the nodes' sums start after it
            self.entered = Some(Self::snapshot(ex));
            self.node_friction_j = vec![0.0; c.nodes.len()];
        } else if self.entered.is_some() && self.left.is_none() {
            for (acc, st) in self.node_friction_j.iter_mut().zip(&c.state) {
                *acc += st.dissipated_j;
            }
            if self.middle.is_none() && t >= 0.5 * (self.planned_s[0] + self.planned_s[1]) {
                self.middle = Some(contact_nodes(ex));
            }
            if t >= self.planned_s[1] {
                self.left = Some(Self::snapshot(ex));
            }
        }
    }

    /// The window as it was run: (start, end) s, per-element viscous energy (J: the total's
    /// share by dashpot rate), viscous and friction energy (J) over it; `None` if the run did
    /// not pass through it.
    fn span(&self) -> Option<(f64, f64, Vec<f64>, f64, f64)> {
        let (t0, e0, v0, f0) = self.entered.as_ref()?;
        let (t1, e1, v1, f1) = self.left.as_ref()?;
        let rate: Vec<f64> = e1.iter().zip(e0).map(|(a, b)| a - b).collect();
        let total = v1 - v0;
        let sum: f64 = rate.iter().sum();
        let scale = if sum > 0.0 { total.max(0.0) / sum } else { 0.0 };
        let per_element = rate.iter().map(|r| r * scale).collect();
        Some((*t0, *t1, per_element, total, f1 - f0))
    }
}

/// The contact nodes touching the road now (their friction power filled in at the end from the
/// window's energies).
fn contact_nodes(ex: &Explicit<'_>) -> Vec<ContactNode> {
    let c = ex.parts.contact.as_ref().expect("the tire has a road");
    let v_road = c.velocity();
    c.nodes
        .iter()
        .enumerate()
        .filter(|(i, _)| c.state[*i].pressure_pa > 0.0)
        .map(|(i, &n)| {
            let st = &c.state[i];
            let v = ex.v[n as usize];
            ContactNode {
                node: n,
                position_m: ex.x[n as usize],
                pressure_pa: st.pressure_pa,
                shear_pa: [-st.traction_pa[0], -st.traction_pa[1]],
                slip_velocity_m_s: [v[0] - v_road[0], v[1] - v_road[1]],
                sticking: !st.sliding,
                friction_power_w: 0.0,
            }
        })
        .collect()
}

/// Give the window's mean friction power to the contact list `print` (the patch at the
/// window's middle): `friction_w[i]` (W) is that of candidate node `nodes[i]` (each node once).
/// The tire turns through the patch during the window, so nodes that dissipated friction in it
/// but were off the road at its middle are appended with pressure 0, at their position `x` at
/// the end of the run: the list then carries the whole window's friction, which the
/// dissipation stage spreads over the tread.
fn window_friction(
    print: &mut Vec<ContactNode>,
    nodes: &[u32],
    friction_w: &[f64],
    x: &[[f64; 3]],
) {
    let index: std::collections::HashMap<u32, usize> = print
        .iter()
        .enumerate()
        .map(|(k, cn)| (cn.node, k))
        .collect();
    for (&n, &w) in nodes.iter().zip(friction_w) {
        match index.get(&n) {
            Some(&k) => print[k].friction_power_w = w,
            None if w != 0.0 => print.push(ContactNode {
                node: n,
                position_m: x[n as usize],
                pressure_pa: 0.0,
                shear_pa: [0.0; 2],
                slip_velocity_m_s: [0.0; 2],
                sticking: false,
                friction_power_w: w,
            }),
            None => {}
        }
    }
}

/// The VTU frames over the window.
pub struct Frames {
    dir: PathBuf,
    times: Vec<f64>,
    written: Vec<(f64, String)>,
}

impl Frames {
    /// `count` frames spread over a window of `span_s` into `out/frames`.
    pub fn new(out: &Path, count: usize, span_s: f64) -> Self {
        let times = (0..count)
            .map(|k| {
                if count > 1 {
                    span_s * k as f64 / (count - 1) as f64
                } else {
                    0.5 * span_s
                }
            })
            .collect();
        Frames {
            dir: out.join("frames"),
            times,
            written: vec![],
        }
    }

    /// Write the next frame if its time (after the window's start `t0`) has come.
    pub fn observe(&mut self, ex: &Explicit<'_>, model: &Model, t0: f64) -> Result<(), Error> {
        let k = self.written.len();
        if k >= self.times.len() || ex.energy_t < t0 + self.times[k] {
            return Ok(());
        }
        std::fs::create_dir_all(&self.dir)
            .map_err(|e| Error::Input(format!("{}: cannot create: {e}", self.dir.display())))?;
        let name = format!("tire_{k:03}.vtu");
        frame(ex, model).write(&self.dir.join(&name))?;
        self.written.push((ex.energy_t, format!("frames/{name}")));
        Ok(())
    }

    /// The ParaView collection of the frames written.
    fn write_pvd(&self, path: &Path) -> Result<(), StateError> {
        let mut x = String::from(
            "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n",
        );
        for (t, f) in &self.written {
            x.push_str(&format!(
                "    <DataSet timestep=\"{t:.9e}\" group=\"\" part=\"0\" file=\"{f}\"/>\n"
            ));
        }
        x.push_str("  </Collection>\n</VTKFile>\n");
        roadgrip_state::atomic::write_atomic(path, x.as_bytes())
    }
}

/// One frame: the tire as it is, displacement, velocity, contact pressure and shear.
fn frame(ex: &Explicit<'_>, model: &Model) -> UnstructuredGrid {
    let n = ex.x.len();
    let mut g = UnstructuredGrid {
        points: ex.x.clone(),
        ..Default::default()
    };
    push_solids(&mut g, &model.solids);
    let disp =
        ex.x.iter()
            .zip(&ex.parts.reference)
            .flat_map(|(x, x0)| [x[0] - x0[0], x[1] - x0[1], x[2] - x0[2]])
            .collect();
    g.point_data.push(DataArray::vector("displacement_m", disp));
    let vel = ex.v.iter().flat_map(|v| *v).collect();
    g.point_data.push(DataArray::vector("velocity_m_s", vel));
    let (mut p, mut sh) = (vec![0.0; n], vec![0.0; 3 * n]);
    if let Some(c) = &ex.parts.contact {
        for (i, &k) in c.nodes.iter().enumerate() {
            let k = k as usize;
            p[k] = c.state[i].pressure_pa;
            for j in 0..3 {
                sh[3 * k + j] = -c.state[i].traction_pa[j];
            }
        }
    }
    g.point_data
        .push(DataArray::scalar("contact_pressure_pa", p));
    g.point_data.push(DataArray::vector("contact_shear_pa", sh));
    let per_volume = |f: fn(&roadgrip_mechanics::explicit::solids::ElementEnergy) -> f64| {
        ex.parts
            .solids
            .energy
            .iter()
            .zip(&ex.parts.solids.geometry)
            .map(|(en, g)| f(en) / g.volume)
            .collect::<Vec<f64>>()
    };
    g.cell_data.push(DataArray::scalar(
        "free_energy_j_m3",
        per_volume(|en| en.stored_j),
    ));
    g.cell_data.push(DataArray::scalar(
        "hourglass_energy_j_m3",
        per_volume(|en| en.hourglass_j),
    ));
    g.cell_data.push(DataArray::scalar(
        "viscous_dissipated_j_m3",
        per_volume(|en| en.dissipated_j),
    ));
    g
}

/// Everything the outputs are made from.
pub struct Run<'a> {
    pub cfg: &'a Config,
    pub inputs: &'a Inputs,
    pub model: &'a Model,
    pub explicit: &'a Explicit<'a>,
    pub record: &'a Record,
    pub window: &'a Window,
    pub frames: &'a Frames,
    /// The model's rings and each element's section cell.
    pub rings: &'a crate::streamline::Streamlines,
    pub section: &'a [u32],
    /// The run's spin (rad/s) and interface friction coefficient.
    pub omega: f64,
    pub mu: f64,
    pub worst_energy_error: f64,
    pub hourglass_fraction: f64,
    pub element_updates_per_s: f64,
    pub wall: &'a Instant,
}

/// Write everything into `out`; the state ends as `provenance` says. Returns the summary.
pub fn write_all(out: &Path, run: &Run<'_>, provenance: Provenance) -> Result<Summary, Error> {
    let ex = run.explicit;
    let inp = run.inputs;
    let st = &inp.state;
    let op = &st.result.operating;
    let speed = op.speed_m_s;
    let r_e = st.effective_rolling_radius_m.expect("checked");
    let t_rev = if run.omega > 0.0 {
        std::f64::consts::TAU / run.omega
    } else {
        std::f64::consts::TAU * r_e / speed
    };
    let span = run.window.span();
    let (t0, t1) = span.as_ref().map_or((f64::NAN, f64::NAN), |s| (s.0, s.1));
    let avg = run.record.averages(t0, t1);
    let duration = t1 - t0;
    let (element_energy, viscous_w, friction_w) = match &span {
        Some((_, _, per_element, viscous, friction)) => (
            per_element.iter().map(|e| e / duration * t_rev).collect(),
            viscous / duration,
            friction / duration,
        ),
        None => (vec![0.0; run.model.solids.len()], f64::NAN, f64::NAN),
    };
    let friction_per_node: Vec<f64> = run
        .window
        .node_friction_j
        .iter()
        .map(|e| e / duration)
        .collect();
    let mut contact = run.window.middle.clone().unwrap_or_default();
    if let (Some(c), Some(_)) = (&ex.parts.contact, &span) {
        window_friction(&mut contact, &c.nodes, &friction_per_node, &ex.x);
    }
    let (rings, section) = (run.rings, run.section);
    let ring_losses = (0..rings.n_element_rings())
        .map(|k| {
            let ring = rings.element_ring(k);
            RingLoss {
                section_cell: section[ring[0] as usize],
                energy_per_revolution_j: ring
                    .iter()
                    .map(|&e| element_energy[e as usize])
                    .sum::<f64>(),
                strain_cycle: vec![],
            }
        })
        .collect();
    let result = PointResult {
        operating: OperatingPoint {
            speed_m_s: speed,
            omega_rad_s: run.omega,
            slip_ratio: run.cfg.slip_ratio,
            slip_angle_deg: run.cfg.slip_angle_deg,
            load_n: op.load_n,
            inflation_pa: op.inflation_pa,
            mu: run.mu,
            temperature_c: op.temperature_c,
        },
        wrench: Wrench {
            fx_n: avg.force_n[0],
            fy_n: avg.force_n[1],
            fz_n: avg.force_n[2],
            mx_nm: avg.moment_nm[0],
            my_nm: avg.moment_nm[1],
            mz_nm: avg.moment_nm[2],
        },
        axle_torque_nm: avg.axle_torque_nm,
        rolling_resistance_n: (viscous_w + friction_w) / speed,
        energy: EnergyBalance {
            input_w: viscous_w + friction_w,
            viscous_w,
            friction_w,
            relative_error: ex.energy_error(),
        },
        loaded_radius_m: -(ex
            .parts
            .contact
            .as_ref()
            .map_or(0.0, |c| c.road.z0_m() + c.w[2])),
        newton_iterations: 0,
        converged: span.is_some(),
    };
    let (surface_file, surface_name) = match (&run.cfg.surface, &inp.surface) {
        (Some(p), Some(s)) => (
            std::fs::canonicalize(p)
                .unwrap_or(p.clone())
                .display()
                .to_string(),
            s.source.clone(),
        ),
        _ => (String::new(), "the smooth road".to_string()),
    };
    let transient = Transient {
        surface_file,
        surface: surface_name.clone(),
        length_m: run.cfg.length_m,
        window_s: [t0, t1],
        mu_x: avg.mu_x,
        mu_y: avg.mu_y,
        mu_hysteretic: avg.mu_hysteretic,
        mu_interface: avg.mu_interface,
        energy_error: ex.energy_error(),
        worst_energy_error: run.worst_energy_error,
        hourglass_fraction: run.hourglass_fraction,
        time_step_s: ex.dt,
        steps: ex.steps,
        elements: run.model.solids.len(),
        revolution_time_s: t_rev,
    };
    let state = RollingState {
        tire: st.tire.clone(),
        mesh_file: inp.mesh_path.display().to_string(),
        material: st.material.clone(),
        footprint_file: st.footprint_file.clone(),
        material_file: st.material_file.clone(),
        cell_temperature_c: st.cell_temperature_c.clone(),
        result: result.clone(),
        points: vec![result],
        free_rolling_omega_rad_s: st.free_rolling_omega_rad_s,
        effective_rolling_radius_m: st.effective_rolling_radius_m,
        element_energy_per_revolution_j: element_energy,
        rings: ring_losses,
        contact,
        deformed_nodes_m: ex.x.clone(),
        definitions: format!(
            "explicit transient rolling over the texture of {} (thesis 4.2.1.2), axle frame \
             translating with the wheel (x forward, y along the axle, z up), not turning: the \
             mesh turns with the material, so deformed_nodes_m are the nodes where the run left \
             them; forces and moments from the road on the tire about the wheel centre, means \
             over the window {t0:.5} to {t1:.5} s with the contact patch's centre on the \
             texture; mu_x = mean Fx / mean Fz (< 0 braking), split into the contact pressure's \
             part on the inclined texture (hysteretic) and the tangential tractions' \
             (interface); the wheel load held by a servo on the road's height (time constant \
             {} s); energy per revolution = the window's viscous dissipation rate x {t_rev:.5} s; \
             contact: the print at the middle of the window, then (pressure 0, at their \
             positions at the end of the run) the nodes that dissipated friction in the window \
             but were off the road at its middle, each with its mean friction power over the \
             window",
            surface_name, run.cfg.servo_time_s
        ),
        transient: Some(transient.clone()),
    };
    let doc = Document::new(state, provenance);
    write_document(&out.join("rolling.ron"), &doc)?;
    run.record.table().write(&out.join("history.csv"))?;
    if run.cfg.plots && !run.record.samples.is_empty() {
        plots(out, run)?;
        if let Some(m) = &run.window.middle {
            if !m.is_empty() {
                contact_prints(out, m, "transient, middle of the texture")?;
            }
        }
    }
    if !run.frames.written.is_empty() {
        run.frames.write_pvd(&out.join("tire_roll.pvd"))?;
    }
    let e = &ex.energy;
    let mut s = Summary::new();
    s.num("mu_x", transient.mu_x[0], "-")
        .num("mu_x_std", transient.mu_x[1], "-")
        .num("mu_y", transient.mu_y[0], "-")
        .num("mu_y_std", transient.mu_y[1], "-")
        .num("mu_hysteretic", transient.mu_hysteretic, "-")
        .num("mu_interface", transient.mu_interface, "-")
        .num("interface_friction_coefficient", run.mu, "-")
        .num("slip_ratio", run.cfg.slip_ratio, "-")
        .num("slip_angle", run.cfg.slip_angle_deg, "deg")
        .num("fx", avg.force_n[0], "N")
        .num("fy", avg.force_n[1], "N")
        .num("fz", avg.force_n[2], "N")
        .num("viscous_power", viscous_w, "W")
        .num("friction_power", friction_w, "W")
        .num("energy_error", transient.energy_error, "-")
        .num("worst_energy_error", transient.worst_energy_error, "-")
        .num("hourglass_fraction", transient.hourglass_fraction, "-")
        .num("time_step", ex.dt, "s")
        .num("steps", ex.steps as f64, "-")
        .num("elements", run.model.solids.len() as f64, "-")
        .num("element_updates_per_s", run.element_updates_per_s, "1/s")
        .num("window_start", t0, "s")
        .num("window_end", t1, "s")
        .num("samples_in_window", avg.samples as f64, "-")
        .num("wall_time", run.wall.elapsed().as_secs_f64(), "s");
    // where the hourglass energy sits at the end, by region of the mesh
    let mut by_region = vec![0.0; inp.mesh.regions.len()];
    if let Some(m3) = &inp.mesh.mesh3d {
        for (e, en) in ex.parts.solids.energy.iter().enumerate() {
            if let Some(&r) = m3.cell_region.get(e) {
                if let Some(b) = by_region.get_mut(r as usize) {
                    *b += en.hourglass_j;
                }
            }
        }
    }
    for (name, hg) in inp.mesh.regions.iter().zip(&by_region) {
        s.num(
            &format!("hourglass_{name}"),
            hg / e.hourglass.max(f64::MIN_POSITIVE),
            "-",
        );
    }
    s.write(&out.join("summary.csv"))?;
    Ok(s)
}

fn plots(out: &Path, run: &Run<'_>) -> Result<(), StateError> {
    let plot_err = |e: roadgrip_plot::PlotError| {
        StateError::invalid(out.display().to_string(), "plots", e.to_string())
    };
    let s = &run.record.samples;
    let mm = |f: &dyn Fn(&super::record::Sample) -> f64| -> Vec<(f64, f64)> {
        s.iter().map(|x| (x.x_m * 1e3, f(x))).collect()
    };
    Chart::new(
        "Friction over the texture",
        "road travelled under the axle (mm)",
        "mu (-)",
    )
    .with(Series::line(
        "mu_x = Fx / Fz",
        mm(&|x| x.force_n[0] / x.force_n[2]),
    ))
    .with(Series::line(
        "hysteretic part",
        mm(&|x| x.hysteretic_n / x.force_n[2]),
    ))
    .with(Series::line(
        "interface part",
        mm(&|x| x.interface_n / x.force_n[2]),
    ))
    .write(&out.join("mu_history"))
    .map_err(plot_err)?;
    let first = s[0].energy;
    Chart::new(
        "Energy account (changes since the first sample)",
        "time (ms)",
        "energy (J)",
    )
    .with(Series::line(
        "kinetic",
        s.iter()
            .map(|x| (x.t_s * 1e3, x.energy.kinetic - first.kinetic))
            .collect(),
    ))
    .with(Series::line(
        "internal",
        s.iter()
            .map(|x| (x.t_s * 1e3, x.energy.internal - first.internal))
            .collect(),
    ))
    .with(Series::line(
        "viscous",
        s.iter()
            .map(|x| (x.t_s * 1e3, x.energy.viscous - first.viscous))
            .collect(),
    ))
    .with(Series::line(
        "friction",
        s.iter()
            .map(|x| (x.t_s * 1e3, x.energy.friction - first.friction))
            .collect(),
    ))
    .with(Series::line(
        "external work",
        s.iter()
            .map(|x| (x.t_s * 1e3, x.energy.external - first.external))
            .collect(),
    ))
    .write(&out.join("energy"))
    .map_err(plot_err)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn touching(node: u32) -> ContactNode {
        ContactNode {
            node,
            position_m: [0.0, 0.0, -0.3],
            pressure_pa: 2e5,
            shear_pa: [1e5, 0.0],
            slip_velocity_m_s: [-1.0, 0.0],
            sticking: false,
            friction_power_w: 0.0,
        }
    }

    #[test]
    fn test_the_window_friction_of_nodes_off_the_road_at_the_middle_is_kept() {
        let mut print = vec![touching(1), touching(2)];
        let x: Vec<[f64; 3]> = (0..5).map(|i| [i as f64, 0.0, 0.0]).collect();
        window_friction(&mut print, &[1, 2, 3, 4], &[5.0, 6.0, 7.0, 0.0], &x);
        let nodes: Vec<u32> = print.iter().map(|c| c.node).collect();
        assert_eq!(nodes, [1, 2, 3], "node 4 dissipated nothing");
        assert_eq!(print[0].friction_power_w, 5.0);
        assert_eq!(print[1].friction_power_w, 6.0);
        let added = &print[2];
        assert_eq!(
            (added.pressure_pa, added.friction_power_w, added.position_m),
            (0.0, 7.0, [3.0, 0.0, 0.0])
        );
        let total: f64 = print.iter().map(|c| c.friction_power_w).sum();
        assert_eq!(total, 18.0, "all of the window's friction");
    }
}
