//! The static footprint computed by CalculiX on roadgrip's tire model, measured as roadgrip
//! measures its own (the same [`measure`] of the contact patch on the deformed tread faces).
//!
//! The road is lifted to the first touch (the lowest contact node `TOUCH_M` into the road, as
//! roadgrip's footprint run) of the inflated tire: either of a given inflated radius (e.g.
//! roadgrip's: one ccx run), or of ccx's own from an inflation-only run first (two runs). The
//! full run inflates, lifts the road and loads it to the wheel load. Deflection = ccx's
//! inflated radius (lowest contact node at the end of its inflation step, below the axle) +
//! final road height, as in [`crate::footprint`].

use crate::ccx_deck::{
    write_deck, DeckError, DeckOptions, RoadDrive, RoadLoad, CONTACT_SET, ROAD_SET,
};
use crate::ccx_results::{read_ccx, run_ccx, CcxError, DatBlock, DatFile};
use roadgrip_mechanics::patch::{measure, Patch};
use roadgrip_mechanics::tire::TireModel;
use std::path::Path;

/// Penetration of the lowest contact node at the first touch, m (as roadgrip's run).
pub const TOUCH_M: f64 = 0.5e-3;

/// A failed cross-check run.
#[derive(Debug, thiserror::Error)]
pub enum CcxFootprintError {
    #[error(transparent)]
    Deck(#[from] DeckError),
    #[error(transparent)]
    Ccx(#[from] CcxError),
    #[error("ccx output {0}: {1}")]
    Output(String, &'static str),
}

/// The footprint CalculiX predicts.
#[derive(Debug, Clone)]
pub struct CcxFootprint {
    /// Wheel load, N.
    pub load_n: f64,
    pub inflated_radius_m: f64,
    pub deflection_m: f64,
    pub patch: Patch,
    /// Reference tributary area of the contact nodes with ccx contact pressure > 0, m^2 (under
    /// displacement control: at the increment just above the load).
    pub node_area_m2: f64,
    /// Peak nodal contact pressure, Pa (the same increment).
    pub peak_pressure_pa: f64,
    /// Wall times of the inflation-only run (0 when the radius was given) and of the full
    /// run, s.
    pub inflation_wall_s: f64,
    pub wall_s: f64,
    /// ccx's error when the displacement-controlled run stopped after passing the loads.
    pub ccx_error: Option<String>,
}

/// Displacements of the contact nodes from a block into a full-length vector.
fn displacements(n_dofs: usize, b: &DatBlock) -> Vec<f64> {
    let mut u = vec![0.0; n_dofs];
    for (id, v) in &b.rows {
        let i = 3 * (*id as usize - 1);
        if v.len() >= 3 && i + 2 < n_dofs {
            u[i..i + 3].copy_from_slice(&v[..3]);
        }
    }
    u
}

fn lowest(tm: &TireModel, u: &[f64]) -> f64 {
    let m = &tm.model;
    let c = m.contact.as_ref().expect("a tire model has a road");
    c.nodes
        .iter()
        .map(|&n| m.nodes[n as usize][2] + u[3 * n as usize + 2])
        .fold(f64::INFINITY, f64::min)
}

fn block<'a>(
    dat: &'a DatFile,
    kind: &'static str,
    set: &str,
) -> Result<&'a DatBlock, CcxFootprintError> {
    dat.last(kind, set)
        .ok_or_else(|| CcxFootprintError::Output(format!("{kind} of set {set}"), "not printed"))
}

/// Inflate to `pressure_pa` and load to `load_n` in ccx, in `dir` (created by the caller);
/// `touch_radius_m` places the first touch (an inflation-only run finds it without). With
/// `through_rise_m` the load step is displacement control of the road up to that rise (from
/// z0; it must pass the load): the state at the load is interpolated linearly in the road
/// force between the two increments that bracket it (loads beyond the last converged
/// increment are left out when an earlier one was reached); otherwise load control. With `reuse`
/// the `.dat` of an earlier run of the same deck in `dir` is read instead of running ccx.
#[allow(clippy::too_many_arguments)]
pub fn ccx_footprint(
    tm: &TireModel,
    pressure_pa: f64,
    loads_n: &[f64],
    touch_radius_m: Option<f64>,
    through_rise_m: Option<f64>,
    reuse: bool,
    opts: &DeckOptions,
    dir: &Path,
    threads: usize,
    mut log: impl FnMut(&str),
) -> Result<Vec<CcxFootprint>, CcxFootprintError> {
    let m = &tm.model;
    let load_n = match (loads_n, through_rise_m) {
        ([w], _) => *w,
        (l, Some(_)) if !l.is_empty() => l[l.len() - 1],
        _ => {
            return Err(CcxFootprintError::Output(
                format!("{} loads", loads_n.len()),
                "load control takes one load, displacement control one or more",
            ))
        }
    };
    let c = m.contact.as_ref().ok_or(DeckError::NoContact)?;
    let n_dofs = 3 * m.nodes.len();
    let base = DeckOptions {
        pressure_pa,
        road: None,
        ..*opts
    };
    let (touch, inflation_wall_s) = match touch_radius_m {
        Some(r) => (r, 0.0),
        None => {
            log("ccx: inflation");
            let deck = write_deck(m, &tm.tread_faces, &base)?;
            let inflation = run_ccx(dir, "inflation", &deck.text, threads)?;
            if let Some(e) = inflation.error {
                return Err(CcxError::Failed {
                    input: dir.join("inflation.inp"),
                    message: e,
                }
                .into());
            }
            let u = displacements(n_dofs, block(&inflation.dat, "displacements", CONTACT_SET)?);
            (-lowest(tm, &u), inflation.wall_s)
        }
    };
    let rise = (-touch + TOUCH_M) - c.road.z0_m();
    log(&format!(
        "ccx: first touch at radius {:.2} mm; footprint run",
        1e3 * touch
    ));
    let full = DeckOptions {
        road: Some(RoadLoad {
            rise_m: rise,
            drive: through_rise_m.map_or(RoadDrive::Force(load_n), RoadDrive::Height),
        }),
        ..base
    };
    let deck = write_deck(m, &tm.tread_faces, &full)?;
    let run = if reuse {
        read_ccx(dir, "footprint")?
    } else {
        run_ccx(dir, "footprint", &deck.text, threads)?
    };
    let inflated = run
        .dat
        .at_time("displacements", CONTACT_SET, 1.0)
        .ok_or_else(|| {
            CcxFootprintError::Output("displacements after inflation".into(), "not printed")
        })?;
    let inflated_radius = -lowest(tm, &displacements(n_dofs, inflated));
    let road = block(&run.dat, "displacements", ROAD_SET)?;
    let last_time = road.time;
    let failed = |what: String, problem: &'static str| match &run.error {
        Some(e) => CcxFootprintError::Ccx(CcxError::Failed {
            input: dir.join("footprint.inp"),
            message: format!("{e} ({what}: {problem})"),
        }),
        None => CcxFootprintError::Output(what, problem),
    };
    let uz = |b: &DatBlock| b.rows.first().map_or(f64::NAN, |r| r.1[2]);
    // (time, road force) of every increment from the first touch on
    let forces: Vec<(f64, f64)> = run
        .dat
        .all("forces", ROAD_SET)
        .filter(|b| b.time >= 2.0 - 1e-9)
        .map(|b| (b.time, uz(b).abs()))
        .collect();
    let at = |set: &str, t: f64| {
        run.dat
            .at_time("displacements", set, t)
            .filter(|b| (b.time - t).abs() < 1e-9)
            .ok_or_else(|| {
                CcxFootprintError::Output(format!("displacements of {set} at {t}"), "missing")
            })
    };
    let mut out = Vec::with_capacity(loads_n.len());
    for &load in loads_n {
        let (u, road_uz, at_time) = match through_rise_m {
            None => {
                if (last_time - 3.0).abs() > 1e-6 {
                    return Err(failed(
                        format!("final time {last_time}"),
                        "the load step did not finish (expected total time 3)",
                    ));
                }
                (
                    displacements(n_dofs, block(&run.dat, "displacements", CONTACT_SET)?),
                    uz(road),
                    last_time,
                )
            }
            Some(_) => {
                let Some(k) = forces.iter().position(|f| f.1 >= load) else {
                    if !out.is_empty() {
                        log(&format!(
                            "ccx: stopped at {:.0} N, below {load:.0} N",
                            forces.last().map_or(0.0, |f| f.1)
                        ));
                        break;
                    }
                    return Err(failed(
                        format!(
                            "road force {:.0} N at the last converged increment, {load:.0} N wanted",
                            forces.last().map_or(0.0, |f| f.1)
                        ),
                        "the displacement-controlled step did not reach the load",
                    ));
                };
                if k == 0 {
                    return Err(CcxFootprintError::Output(
                        format!("road force {:.0} N at the first touch", forces[0].1),
                        "already above the load",
                    ));
                }
                let ((ta, fa), (tb, fb)) = (forces[k - 1], forces[k]);
                let w = (load - fa) / (fb - fa);
                let (ua, ub) = (
                    displacements(n_dofs, at(CONTACT_SET, ta)?),
                    displacements(n_dofs, at(CONTACT_SET, tb)?),
                );
                let u: Vec<f64> = ua.iter().zip(&ub).map(|(a, b)| a + w * (b - a)).collect();
                let (ra, rb) = (uz(at(ROAD_SET, ta)?), uz(at(ROAD_SET, tb)?));
                log(&format!(
                    "ccx: load {load:.0} N between {fa:.0} N and {fb:.0} N (weight {w:.3})"
                ));
                (u, ra + w * (rb - ra), tb)
            }
        };
        let z_road = c.road.z0_m() + road_uz;
        let patch = measure(tm, &u, z_road, c.penalty_pa_m);
        let mut area = std::collections::HashMap::new();
        for (n, a) in c.nodes.iter().zip(&c.areas) {
            area.insert(n + 1, *a);
        }
        let (mut node_area, mut peak) = (0.0, 0.0f64);
        if let Some(cs) = run.dat.at_time("contact stress", "", at_time) {
            for (id, v) in &cs.rows {
                if v[0] > 0.0 {
                    node_area += area.get(id).copied().unwrap_or(0.0);
                    peak = peak.max(v[0]);
                }
            }
        }
        out.push(CcxFootprint {
            load_n: load,
            inflated_radius_m: inflated_radius,
            deflection_m: inflated_radius + z_road,
            patch,
            node_area_m2: node_area,
            peak_pressure_pa: peak,
            inflation_wall_s,
            wall_s: run.wall_s,
            ccx_error: run.error.clone(),
        });
    }
    Ok(out)
}
