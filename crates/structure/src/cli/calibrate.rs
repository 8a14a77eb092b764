//! `tire-static calibrate`: the carcass-ply and belt moduli (and optionally the running
//! surface's width and crown radius) over a grid of trials, the best match to a measured
//! footprint, written as a calibrated spec.

use super::{CalibrateArgs, Error, Mesher};
use crate::footprint::{run_static, StaticCase};
use crate::stage::{calibration_summary, materials, options, resolve, static_spec};
use roadgrip_mechanics::tire::{layer_kind, TireModel};
use roadgrip_state::atomic::create_dir;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::summary::Summary;
use roadgrip_state::table::Table;
use roadgrip_state::units::{parse_list, parse_quantity, Dimension};
use roadgrip_state::{write_document, Document, RunOutcome, StateError};
use std::time::Instant;

/// Relative errors (length, width) of a footprint against the measurement.
fn errors(p: &roadgrip_state::footprint::LoadPoint, length: f64, width: f64) -> (f64, f64) {
    ((p.length_m - length) / length, (p.width_m - width) / width)
}

/// Score of a calibration trial from its relative footprint errors (length, width): the
/// larger magnitude, so the match is judged in both dimensions. The trial of least score wins.
pub fn calibration_score(length_err: f64, width_err: f64) -> f64 {
    length_err.abs().max(width_err.abs())
}

pub(super) fn calibrate(a: &CalibrateArgs, mesher: Option<&dyn Mesher>) -> Result<Summary, Error> {
    let started = Instant::now();
    let mut prov = ProvenanceBuilder::new("tire-static calibrate", env!("CARGO_PKG_VERSION"));
    let (case, out) = a.case.case()?;
    let c = &case;
    let load = parse_quantity(&a.load, Dimension::Force)?;
    let length = parse_quantity(&a.length, Dimension::Length)?;
    let width = parse_quantity(&a.width, Dimension::Length)?;
    for (v, flag, text) in [
        (load, "--load", &a.load),
        (length, "--length", &a.length),
        (width, "--width", &a.width),
    ] {
        if !(v > 0.0 && v.is_finite()) {
            return Err(StateError::invalid(flag, text, "must be > 0").into());
        }
    }
    let plies = parse_list(&a.ply_grid, Dimension::Pressure)?;
    let belts = parse_list(&a.belt_grid, Dimension::Pressure)?;
    if plies.is_empty()
        || belts.is_empty()
        || plies
            .iter()
            .chain(&belts)
            .any(|&e| e.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater))
    {
        return Err(StateError::invalid(
            "--ply-grid/--belt-grid",
            format!("{} / {}", a.ply_grid, a.belt_grid),
            "expected lists of moduli > 0",
        )
        .into());
    }
    let grid = |text: &Option<String>, flag: &str| -> Result<Option<Vec<f64>>, Error> {
        let Some(t) = text else { return Ok(None) };
        let v = parse_list(t, Dimension::Length)?;
        if v.is_empty() || v.iter().any(|&x| !(x > 0.0 && x.is_finite())) {
            return Err(StateError::invalid(flag, t, "expected a list of lengths > 0").into());
        }
        Ok(Some(v))
    };
    let tread_widths = grid(&a.tread_width_grid, "--tread-width-grid")?;
    let crown_radii = grid(&a.crown_radius_grid, "--crown-radius-grid")?;
    let r = resolve(c, mesher, &mut prov)?;
    let Some(spec) = r.spec.clone() else {
        return Err(Error::Usage(
            "calibrate writes a calibrated tire spec, so it needs --tire or --preset (not --mesh)"
                .into(),
        ));
    };
    let out = out.as_path();
    create_dir(out)?;
    let _lock = roadgrip_state::lock::OutputLock::acquire(out, "tire-static")?;
    let mut table = Table::new(&[
        "tread_width_mm",
        "crown_radius_mm",
        "e_ply_mpa",
        "e_belt_mpa",
        "length_mm",
        "length_err_pct",
        "width_mm",
        "width_err_pct",
    ]);
    let geometry = &spec.geometry;
    let tread_widths = tread_widths.unwrap_or_else(|| vec![geometry.tread_width_m]);
    let crown_radii = crown_radii.unwrap_or_else(|| vec![geometry.tread_crown_radius_m]);
    let remesh = tread_widths.len() > 1
        || crown_radii.len() > 1
        || tread_widths[0] != geometry.tread_width_m
        || crown_radii[0] != geometry.tread_crown_radius_m;
    // the best trial, the smallest larger error of length and width:
    // (score, tread width, crown radius, E_ply, E_belt, length, width)
    let mut best: Option<(f64, f64, f64, f64, f64, f64, f64)> = None;
    for &tw in &tread_widths {
        for &rc in &crown_radii {
            let mut trial = spec.clone();
            trial.geometry.tread_width_m = tw;
            trial.geometry.tread_crown_radius_m = rc;
            let built;
            let mesh = if remesh {
                let m = mesher.expect("resolve meshed the spec, so there is a mesher");
                let m_built = static_spec(trial, c).and_then(|t| m.mesh(&t).map_err(Error::Mesher));
                built = match m_built {
                    Ok(mesh) => mesh,
                    Err(e) => {
                        eprintln!(
                            "tire-static calibrate: tread width {:.1} mm, crown radius {:.1} mm cannot be meshed: {e}",
                            1e3 * tw,
                            1e3 * rc
                        );
                        continue;
                    }
                };
                &built
            } else {
                &r.mesh
            };
            for &ep in &plies {
                for &eb in &belts {
                    let mats = materials(mesh, r.rubber, Some(ep), Some(eb));
                    let tm = TireModel::build(mesh, &mats, "the tire mesh")?;
                    let case = StaticCase {
                        inflation_pa: r.pressure,
                        loads_n: vec![load],
                        options: options(c),
                        half_model: !c.full_model,
                    };
                    let trial = format!(
                        "tread width {:.1} mm, crown radius {:.1} mm, E_ply {:.0} MPa, E_belt {:.0} MPa",
                        1e3 * tw,
                        1e3 * rc,
                        ep / 1e6,
                        eb / 1e6
                    );
                    let res = match run_static(&tm, &case, |_| ()) {
                        Ok((res, _)) => res,
                        Err(f) => {
                            eprintln!(
                                "tire-static calibrate: {trial} did not converge: {}",
                                f.error
                            );
                            continue;
                        }
                    };
                    let p = &res.points[0];
                    let (el, ew) = errors(p, length, width);
                    table.push(&[
                        1e3 * tw,
                        1e3 * rc,
                        ep / 1e6,
                        eb / 1e6,
                        1e3 * p.length_m,
                        100.0 * el,
                        1e3 * p.width_m,
                        100.0 * ew,
                    ]);
                    let score = calibration_score(el, ew);
                    if !c.quiet {
                        eprintln!(
                            "tire-static calibrate: {trial} -> {:.1} x {:.1} mm",
                            1e3 * p.length_m,
                            1e3 * p.width_m
                        );
                    }
                    if best.is_none_or(|b| score < b.0) {
                        best = Some((score, tw, rc, ep, eb, p.length_m, p.width_m));
                    }
                }
            }
        }
    }
    table.write(&out.join("calibration.csv"))?;
    let Some((score, tw, rc, ep, eb, l, w)) = best else {
        return Err(Error::Usage(
            "no trial of the calibration grid converged".into(),
        ));
    };
    let mut cal = spec.clone();
    cal.geometry.tread_width_m = tw;
    cal.geometry.tread_crown_radius_m = rc;
    for s in &mut cal.rebar {
        match layer_kind(&s.layer.name) {
            Some("ply") => s.layer.material.youngs_modulus_pa = ep,
            Some("belt") => s.layer.material.youngs_modulus_pa = eb,
            _ => {}
        }
    }
    prov.parameter("calibrated_e_ply_pa", ep)
        .parameter("calibrated_e_belt_pa", eb)
        .parameter("calibrated_tread_width_m", tw)
        .parameter("calibrated_tread_crown_radius_m", rc);
    write_document(
        &out.join("calibrated_tire.ron"),
        &Document::new(cal, prov.finish(RunOutcome::Completed)),
    )?;
    let s = calibration_summary([ep, eb, tw, rc], [l, w], [length, width], score, started);
    s.write(&out.join("summary.csv"))?;
    Ok(s)
}
