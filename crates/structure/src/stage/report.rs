//! The summary rows of a footprint run and of a calibration.

use crate::footprint::StaticResult;
use roadgrip_mechanics::tire::TireModel;
use roadgrip_state::summary::Summary;
use std::time::Instant;

/// The rows of a footprint run: the print at the last load, the case, the solver's effort.
pub(crate) fn static_summary(
    tm: &TireModel,
    res: &StaticResult,
    pressure: f64,
    rubber_g: f64,
    started: Instant,
) -> Summary {
    let t = &res.timing;
    let last = res.points.last().expect("at least one load");
    let mut s = Summary::new();
    s.num("footprint_length", 1e3 * last.length_m, "mm")
        .num("footprint_width", 1e3 * last.width_m, "mm")
        .num("contact_area", last.area_m2, "m^2")
        .num("mean_contact_pressure", last.mean_pressure_pa / 1e3, "kPa")
        .num("peak_contact_pressure", last.peak_pressure_pa / 1e3, "kPa")
        .num("deflection", 1e3 * last.deflection_m, "mm")
        .num("loaded_radius", 1e3 * last.loaded_radius_m, "mm")
        .num("inflated_radius", 1e3 * res.inflated_radius_m, "mm")
        .num("wheel_load", last.load_n, "N")
        .num("inflation_pressure", pressure / 1e3, "kPa")
        .num("rubber_shear_modulus", rubber_g / 1e6, "MPa")
        .num("unknowns", tm.model.n_dofs() as f64, "-")
        .num("solved_unknowns", res.solved_unknowns as f64, "-")
        .num(
            "newton_iterations",
            res.steps.iter().map(|s| s.1.iterations).sum::<usize>() as f64,
            "-",
        )
        .num("factorisations", t.factorisations as f64, "-")
        .num(
            "time_per_factorisation",
            if t.factorisations > 0 {
                t.factor_s / t.factorisations as f64
            } else {
                0.0
            },
            "s",
        )
        .num("reused_corrections", t.reuses as f64, "-")
        .num("reuse_failures", t.reuse_failures as f64, "-")
        .num("reuse_products", t.reuse_products as f64, "-")
        .num("time_assembly", t.assembly_s, "s")
        .num("time_solve", t.solve_s, "s")
        .num("wall_time", started.elapsed().as_secs_f64(), "s");
    s
}

/// The rows of a calibration: the winning trial's moduli [E_ply, E_belt] and running surface
/// [width, crown radius], its footprint [length, width] against the measured one, and its
/// score (the larger relative error).
pub(crate) fn calibration_summary(
    [ep, eb, tw, rc]: [f64; 4],
    [l, w]: [f64; 2],
    [length, width]: [f64; 2],
    score: f64,
    started: Instant,
) -> Summary {
    let mut s = Summary::new();
    s.num("calibrated_e_ply", ep / 1e6, "MPa")
        .num("calibrated_e_belt", eb / 1e6, "MPa")
        .num("calibrated_tread_width", 1e3 * tw, "mm")
        .num("calibrated_crown_radius", 1e3 * rc, "mm")
        .num("footprint_length", 1e3 * l, "mm")
        .num("footprint_width", 1e3 * w, "mm")
        .num("measured_length", 1e3 * length, "mm")
        .num("measured_width", 1e3 * width, "mm")
        .num("largest_error", 100.0 * score, "%")
        .num("wall_time", started.elapsed().as_secs_f64(), "s");
    s
}
