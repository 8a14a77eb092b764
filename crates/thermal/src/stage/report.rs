//! What a run writes: the temperature state (with the prescribed sources it came from), the
//! nodal and element tables, the VTU, the history, the pictures, and the summary rows.

use super::Setup;
use crate::model::Model;
use crate::probes::Probe;
use crate::{output, Error};
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::summary::Summary;
use roadgrip_state::temperature::Temperature;
use roadgrip_state::{write_document, Document, RunOutcome};
use std::path::Path;

/// What the summary reports beyond the temperature state.
pub(super) struct Figures<'a> {
    pub probes: &'a [Probe],
    /// Steady average per probe (when a steady state exists).
    pub steady_averages: Option<&'a [f64]>,
    /// Hottest node temperature over a transient and when, (C, s).
    pub run_peak: Option<(f64, f64)>,
    pub factorisations: u32,
    pub solve_s: f64,
}

/// Write the result files of `doc` into `out` (the pictures if `plots`).
pub(super) fn write_files(
    out: &Path,
    su: &Setup,
    doc: &Temperature,
    cell_volume: &[f64],
    prov: &ProvenanceBuilder,
    outcome: RunOutcome,
    plots: bool,
) -> Result<(), Error> {
    // The prescribed sources are written with the result they produced (same outcome), never
    // before the solve: a failed run leaves no heat_source.ron claiming to be complete.
    if matches!(
        su.source.origin,
        roadgrip_state::heat_source::SourceOrigin::Prescribed { .. }
    ) {
        write_document(
            &out.join("heat_source.ron"),
            &Document::new(su.source.clone(), prov.finish(outcome.clone())),
        )?;
    }
    write_document(
        &out.join("temperature.ron"),
        &Document::new(doc.clone(), prov.finish(outcome)),
    )?;
    output::nodal_csv(
        &out.join("nodal_temperature.csv"),
        &su.mesh,
        &doc.nodal_temperature_c,
    )?;
    output::element_csv(
        &out.join("element_temperature.csv"),
        &su.mesh,
        &doc.element_temperature_c,
        cell_volume,
    )?;
    output::vtu(&out.join("temperature.vtu"), &su.mesh, doc)?;
    if let Some(h) = &doc.history {
        output::history_csv(&out.join("history.csv"), h)?;
    }
    if plots {
        let title = match &doc.analysis {
            roadgrip_state::temperature::Analysis::Steady { .. } => {
                "Steady temperature (C)".to_string()
            }
            roadgrip_state::temperature::Analysis::Transient { until_s, .. } => {
                format!("Temperature at t = {until_s} s (C)")
            }
        };
        output::field_plot(
            &out.join("temperature_field"),
            &su.mesh,
            &doc.nodal_temperature_c,
            &title,
        )?;
        if let Some(h) = &doc.history {
            output::history_plot(&out.join("history"), h, "Average temperatures")?;
        }
    }

    Ok(())
}

/// The summary rows of a run.
pub(super) fn summary(doc: &Temperature, su: &Setup, model: &Model, figures: &Figures) -> Summary {
    let hb = &doc.heat_balance;
    let transient = matches!(
        doc.analysis,
        roadgrip_state::temperature::Analysis::Transient { .. }
    );
    let mut s = Summary::new();
    s.text("source", &doc.source, "-");
    s.text(
        "analysis",
        if transient { "transient" } else { "steady" },
        "-",
    );
    s.num("nodes", model.n as f64, "-");
    s.num("elements", su.mesh.mesh2d.cells.len() as f64, "-");
    s.num("heat_generated", model.source_w, "W");
    s.num("sources_at_end", hb.sources_w, "W");
    s.num("boundary_out", hb.boundary_out_w, "W");
    for b in &hb.boundary {
        s.num(&format!("boundary_out_{}", b.set), b.outflow_w, "W");
    }
    s.num("stored", hb.stored_w, "W");
    s.num("relative_imbalance", hb.relative_imbalance, "-");
    if let Some(e) = &hb.energy {
        s.num("energy_generated", e.generated_j, "J");
        s.num("energy_boundary_out", e.boundary_out_j, "J");
        s.num("energy_stored", e.stored_j, "J");
        s.num("energy_stored_from_field", e.stored_from_field_j, "J");
        s.num("energy_relative_imbalance", e.relative_imbalance, "-");
    }
    s.num("peak_temperature", doc.peak.temperature_c, "C");
    s.num("peak_r", doc.peak.r_m * 1e3, "mm");
    s.num("peak_z", doc.peak.z_m * 1e3, "mm");
    s.text("peak_region", &doc.peak.region, "-");
    for a in &doc.averages {
        s.num(&format!("avg_{}", a.name), a.temperature_c, "C");
    }
    if let Some(ss) = figures.steady_averages {
        if transient {
            for (pr, v) in figures.probes.iter().zip(ss) {
                s.num(&format!("steady_avg_{}", pr.name), *v, "C");
            }
        }
    }
    for r in &doc.rise_times {
        match r.time_to_95_percent_s {
            Some(t) => s.num(&format!("time_to_95_{}", r.name), t, "s"),
            None => s.text(&format!("time_to_95_{}", r.name), "not reached", "s"),
        };
    }
    if let Some((t, at)) = figures.run_peak {
        s.num("peak_temperature_over_run", t, "C");
        s.num("peak_temperature_over_run_time", at, "s");
    }
    if let roadgrip_state::temperature::Analysis::Transient {
        steps,
        rejected_steps,
        ..
    } = &doc.analysis
    {
        s.num("steps", *steps as f64, "-");
        s.num("rejected_steps", *rejected_steps as f64, "-");
    }
    s.num("factorisations", figures.factorisations as f64, "-");
    s.num("contact_fraction", su.coefficients.contact_fraction, "-");
    s.num("h_tread_air", su.coefficients.tread_air, "W/(m^2 K)");
    s.num("solve_time", figures.solve_s, "s");
    s
}
