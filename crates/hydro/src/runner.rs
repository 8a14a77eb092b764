//! Time loop shared by the cases: steps a [`Fluid`] to an end time with progress on stderr
//! ([`roadgrip_state::progress`]: a live line of time step, step size, simulated time, elapsed
//! and estimated rest in a terminal, one line per run in a log), honours Ctrl-C, checks mass
//! and volume fractions, and measures the cell-update rate.

use crate::fluid::Fluid;
use crate::Error;
use roadgrip_state::hydro::SolverRecord;
use roadgrip_state::progress::{Progress, ProgressMode, TimeStatus};
use std::time::Instant;

/// Largest relative mass error a run may end with.
pub const MASS_TOLERANCE: f64 = 1e-10;
/// Largest excursion of a volume fraction outside [0, 1].
pub const FRACTION_TOLERANCE: f64 = 1e-12;

/// Step `fluid` until `t_end` (s), calling `each` after every step. Returns the run record;
/// its `status` is `completed`, `interrupted at t = ...`, or the instability message (then the
/// caller writes its state and reports the error).
///
/// The loop runs on a rayon pool thread, so the solver's parallel loops fork from there
/// (no hand-over between the caller's thread and the pool at each step, which on a loaded
/// machine waits for the scheduler).
pub fn advance(
    fluid: &mut Fluid,
    t_end: f64,
    case: &str,
    show: bool,
    each: impl FnMut(&Fluid) + Send,
) -> SolverRecord {
    rayon::scope(|_| advance_in_pool(fluid, t_end, case, show, each))
}

fn advance_in_pool(
    fluid: &mut Fluid,
    t_end: f64,
    case: &str,
    show: bool,
    mut each: impl FnMut(&Fluid) + Send,
) -> SolverRecord {
    let progress = Progress::new(case, ProgressMode::detect(!show));
    let started = Instant::now();
    let steps0 = fluid.steps;
    let mut status = "completed".to_string();
    while fluid.time < t_end * (1.0 - 1e-12) {
        if roadgrip_state::interrupt::interrupted() {
            status = format!("interrupted at t = {:.6} s", fluid.time);
            break;
        }
        let before = fluid.time;
        if let Err(e) = fluid.step(t_end) {
            status = format!("unstable: {e}");
            break;
        }
        each(fluid);
        progress.time(&TimeStatus {
            step: fluid.steps - steps0,
            time_s: fluid.time,
            end_s: t_end,
            dt_s: fluid.time - before,
        });
    }
    let wall = started.elapsed().as_secs_f64();
    let steps = fluid.steps - steps0;
    progress.finish(&format!(
        "{steps} steps to t = {:.6} s on {} cells, {status}",
        fluid.time,
        fluid.grid.cells()
    ));
    let cells = fluid.grid.cells() as u64;
    SolverRecord {
        case: case.to_string(),
        cells,
        steps,
        simulated_time_s: fluid.time,
        mass_error_rel: fluid.mass_error(),
        fraction_excursion: fluid.excursion,
        cell_updates_per_s: (cells * steps) as f64 / wall.max(1e-9),
        status,
    }
}

/// Turn a record into an error when the run was unstable, interrupted or broke a
/// conservation check.
pub fn check(rec: &SolverRecord) -> Result<(), Error> {
    if rec.status.starts_with("unstable") {
        return Err(Error::Unstable(rec.status.clone()));
    }
    if rec.status.starts_with("interrupted") {
        return Err(Error::Interrupted(rec.status.clone()));
    }
    if rec.mass_error_rel > MASS_TOLERANCE {
        return Err(Error::Unstable(format!(
            "{}: water mass drifted by {:.3e} (relative), above {MASS_TOLERANCE:e}",
            rec.case, rec.mass_error_rel
        )));
    }
    if rec.fraction_excursion > FRACTION_TOLERANCE {
        return Err(Error::Unstable(format!(
            "{}: a volume fraction left [0, 1] by {:.3e}, above {FRACTION_TOLERANCE:e}",
            rec.case, rec.fraction_excursion
        )));
    }
    Ok(())
}

/// Wall-clock seconds of a record (cells x steps / rate).
pub fn wall_time(rec: &SolverRecord) -> f64 {
    (rec.cells * rec.steps) as f64 / rec.cell_updates_per_s.max(1e-300)
}
