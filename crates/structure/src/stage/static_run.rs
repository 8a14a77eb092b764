//! The plain run: inflate once, load through the list, write the footprint state (also of a
//! failed solve), the mesh it belongs to, the table, prints, chart, VTU and summary.

use super::case::{materials, options, resolve};
use super::report::static_summary;
use super::{Config, TireSource};
use crate::cli::{Error, Mesher};
use crate::footprint::{node_pressures, run_static, StaticCase, StaticFailure, StaticResult};
use crate::output::{footprint_document, footprint_table, write_curves, write_print, write_vtu};
use roadgrip_mechanics::tire::TireModel;
use roadgrip_state::atomic::create_dir;
use roadgrip_state::footprint::Footprint;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::summary::Summary;
use roadgrip_state::{write_document, Document, RunOutcome};
use std::path::Path;
use std::time::Instant;

/// The tire mesh a run used, written beside its footprint.
pub const MESH_FILE: &str = "tire_mesh.ron";

/// The plain run of `cfg` into `out`.
pub(crate) fn static_run(
    cfg: &Config,
    out: &Path,
    mesher: Option<&dyn Mesher>,
) -> Result<Summary, Error> {
    let started = Instant::now();
    let mut prov = ProvenanceBuilder::new("tire-static", env!("CARGO_PKG_VERSION"));
    cfg.check()?;
    let c = &cfg.case;
    let loads = cfg.loads_n.clone();
    prov.parameter(
        "loads_n",
        loads
            .iter()
            .map(|w| w.to_string())
            .collect::<Vec<_>>()
            .join(","),
    );
    let r = resolve(c, mesher, &mut prov)?;
    create_dir(out)?;
    let _lock = roadgrip_state::lock::OutputLock::acquire(out, "tire-static")?;
    let mats = materials(&r.mesh, r.rubber, r.e_ply, r.e_belt);
    for (l, e) in r.mesh.rebar.iter().zip(&mats.rebar_youngs_pa) {
        prov.parameter(&format!("rebar {} E (Pa)", l.name), e);
    }
    let ctx = match &c.tire {
        TireSource::Mesh(p) => p.display().to_string(),
        _ => "the tire mesh".to_string(),
    };
    let tm = TireModel::build(&r.mesh, &mats, &ctx)?;
    let case = StaticCase {
        inflation_pa: r.pressure,
        loads_n: loads,
        options: options(c),
        half_model: !c.full_model,
    };
    prov.parameter("half_model", case.half_model);
    let state_path = out.join("footprint.ron");
    // the mesh the footprint belongs to, beside it, so a later stage rebuilds the same model
    write_document(
        &out.join(MESH_FILE),
        &Document::new(r.mesh.clone(), prov.finish(RunOutcome::Completed)),
    )?;
    // the footprint of a result and its contact pressures, on this model and mesh
    let document = |res: &StaticResult, contact| {
        footprint_document(
            &tm,
            res,
            contact,
            r.pressure,
            &mats,
            r.temperature,
            MESH_FILE,
        )
    };
    let log = |s: &str| {
        if !c.quiet {
            eprintln!("tire-static: {s}");
        }
    };
    let (res, solver) = match run_static(&tm, &case, log) {
        Ok(x) => x,
        Err(f) => {
            let StaticFailure { error, reached } = *f;
            let message = error.to_string();
            let res = reached.map(|b| *b).unwrap_or_else(|| StaticResult {
                inflated_radius_m: 0.0,
                points: vec![],
                images: vec![],
                u: vec![0.0; tm.model.n_dofs()],
                z_road: 0.0,
                steps: vec![],
                timing: Default::default(),
                solved_unknowns: 0,
            });
            let doc = document(&res, vec![]);
            write_document(
                &state_path,
                &Document::new(
                    doc,
                    prov.finish(RunOutcome::Failed {
                        message: message.clone(),
                    }),
                ),
            )?;
            return Err(Error::Solve {
                message,
                state: state_path.display().to_string(),
            });
        }
    };
    let contact = node_pressures(&solver);
    let doc: Footprint = document(&res, contact);
    write_document(
        &state_path,
        &Document::new(doc, prov.finish(RunOutcome::Completed)),
    )?;
    footprint_table(&res.points).write(&out.join("footprints.csv"))?;
    for (p, im) in res.points.iter().zip(&res.images) {
        let title = format!(
            "{} at {:.0} kPa, {:.0} N: {:.0} x {:.0} mm",
            tm.name,
            r.pressure / 1e3,
            p.load_n,
            1e3 * p.length_m,
            1e3 * p.width_m
        );
        write_print(
            im,
            &title,
            &out.join(format!("footprint_{:.0}N.png", p.load_n)),
        )?;
    }
    write_curves(&res.points, &out.join("load_deflection"))?;
    write_vtu(&tm, &solver, &out.join("tire_static.vtu"))?;
    let s = static_summary(&tm, &res, r.pressure, r.rubber.g, started);
    s.write(&out.join("summary.csv"))?;
    Ok(s)
}
