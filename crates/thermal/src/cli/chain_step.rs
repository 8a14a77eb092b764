//! The stage as `roadgrip run` calls it: its inputs from the sibling stage directories, the
//! scenario's operating condition, prescribed rolling-loss sources.

use super::{run, Args};
use crate::model::cell_volumes;
use crate::{sources, Error};
use roadgrip_state::operating::Operating;
use roadgrip_state::read_document;
use roadgrip_state::summary::Summary;
use roadgrip_state::tire_mesh::TireMesh;
use std::path::Path;

/// The chain step of `roadgrip run`: the tire-mesh (and, when present, the prony-fit material)
/// outputs from the sibling directories of `out` in the run directory, the scenario's operating
/// condition, and prescribed sources (until the dissipation stage exists): the rolling-loss
/// power C_rr F_z v split over the regions ([`sources::rolling_loss_rates`]).
pub fn chain_step(out: &Path, op: &Operating) -> Result<Summary, Error> {
    let run_dir = out.parent().unwrap_or(Path::new("."));
    let mesh_path = run_dir.join("tire-mesh").join("tire_mesh.ron");
    if !mesh_path.exists() {
        return Err(Error::Input(format!(
            "tire-heat needs the cross-section mesh {} written by the tire-mesh stage, which has not run in this chain",
            mesh_path.display()
        )));
    }
    let material = Some(run_dir.join("prony-fit").join("material.ron")).filter(|p| p.exists());
    let mesh = read_document::<TireMesh>(&mesh_path)?.payload;
    let volumes = cell_volumes(&mesh)?;
    let power = sources::ROLLING_RESISTANCE_COEFFICIENT * op.load_n * op.speed_m_s;
    let rates = sources::rolling_loss_rates(&mesh, &volumes, power);
    let list = rates
        .iter()
        .map(|(r, q)| format!("{r}={q}"))
        .collect::<Vec<_>>()
        .join(",");
    let c = |t: f64| format!("{t}C");
    let args = Args {
        mesh: mesh_path,
        region_source: Some(list),
        material,
        ambient: Some(c(op.ambient_c)),
        pavement: Some(c(op.pavement_c)),
        air: Some(c(op.contained_air())),
        speed: Some(format!("{}m/s", op.speed_m_s)),
        no_plots: false,
        out: out.to_path_buf(),
        ..Default::default()
    };
    let mut s = run(&args)?;
    s.num("prescribed_rolling_loss", power, "W");
    Ok(s)
}
