//! What every run ends with: the `hydro` state and, for a solver case, the summary rows of the
//! grid, steps, speed and conservation, written whether or not the run completed.

use crate::{runner, Error};
use roadgrip_state::hydro::{Hydro, SolverRecord};
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::summary::Summary;
use roadgrip_state::{write_document, Document, RunOutcome};
use std::path::Path;

/// How a solver run ended, by its record.
fn outcome_of(rec: &SolverRecord) -> RunOutcome {
    if rec.status == "completed" {
        RunOutcome::Completed
    } else if rec.status.starts_with("interrupted") {
        RunOutcome::Interrupted {
            at: rec.status.clone(),
        }
    } else {
        RunOutcome::Failed {
            message: rec.status.clone(),
        }
    }
}

/// Write the `hydro` state of a run.
pub(crate) fn write_state(
    out: &Path,
    hydro: Hydro,
    prov: &ProvenanceBuilder,
    outcome: RunOutcome,
) -> Result<(), Error> {
    write_document(
        &out.join("hydro.ron"),
        &Document::new(hydro, prov.finish(outcome)),
    )?;
    Ok(())
}

/// The rows every solver case reports: grid size, steps, speed and conservation.
pub(super) fn solver_summary(rec: &SolverRecord) -> Summary {
    let mut s = Summary::new();
    s.num("cells", rec.cells as f64, "-")
        .num("steps", rec.steps as f64, "-")
        .num("wall_time", runner::wall_time(rec), "s")
        .num("cell_updates_per_s", rec.cell_updates_per_s.round(), "1/s")
        .num("mass_error", rec.mass_error_rel, "-");
    s
}

/// Write the `hydro` state and `summary.csv` of a solver case, then fail if the run did not
/// complete (so the files say how it ended either way).
pub(super) fn finish_solver_run(
    out: &Path,
    rec: SolverRecord,
    prov: &ProvenanceBuilder,
    s: Summary,
) -> Result<Summary, Error> {
    let outcome = outcome_of(&rec);
    let hydro = Hydro {
        solver: vec![rec.clone()],
        ..Hydro::default()
    };
    write_state(out, hydro, prov, outcome)?;
    s.write(&out.join("summary.csv"))?;
    runner::check(&rec)?;
    Ok(s)
}
