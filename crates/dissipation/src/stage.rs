//! The `dissipate` stage: a typed [`Config`] and one [`run`] that reads a steady `rolling`
//! state (and the tire mesh it names) and the thermal stage's tire mesh, forms the heat sources
//! and writes the `heat-source` state, `summary.csv`, the per-cell and per-face tables, the
//! pictures and the VTU.

use crate::friction::{self, TreadHeat};
use roadgrip_fem::section::SectionMap;
use roadgrip_state::heat_source::{HeatSource, SourceOrigin};
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::rolling::Rolling;
use roadgrip_state::summary::Summary;
use roadgrip_state::tire_mesh::TireMesh;
use roadgrip_state::{read_document, Document, InputFile, RunOutcome, StateError};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Everything a dissipation run needs (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    /// The steady-rolling state (rolling.ron of tire-roll steady).
    pub rolling: PathBuf,
    /// The thermal stage's tire mesh, whose section receives the sources.
    pub mesh: PathBuf,
    /// Thermal effusivity of the tread rubber, W s^0.5 / (m^2 K).
    pub tire_effusivity: f64,
    /// Thermal effusivity of the road, W s^0.5 / (m^2 K).
    pub road_effusivity: f64,
    /// Draw the pictures (a study's cases skip them).
    pub plots: bool,
}

impl Config {
    /// Sources of `rolling` on the section of `mesh`, rubber on dense asphalt.
    pub fn new(rolling: PathBuf, mesh: PathBuf) -> Self {
        Config {
            rolling,
            mesh,
            tire_effusivity: friction::tread_rubber_effusivity(),
            road_effusivity: friction::asphalt_effusivity(),
            plots: true,
        }
    }

    /// Refuse impossible inputs before any work.
    pub fn validate(&self) -> Result<(), Error> {
        for (flag, e) in [
            ("--tire-effusivity", self.tire_effusivity),
            ("--road-effusivity", self.road_effusivity),
        ] {
            if !(e > 0.0 && e.is_finite()) {
                return Err(Error::Input(format!(
                    "{flag}: {e} W s^0.5/(m^2 K): a thermal effusivity sqrt(k rho c) is > 0"
                )));
            }
        }
        Ok(())
    }
}

#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error(transparent)]
    State(#[from] StateError),
    #[error("{0}")]
    Input(String),
}

/// The inputs, read and checked.
struct Inputs {
    rolling: Rolling,
    rolling_mesh: TireMesh,
    mesh: TireMesh,
}

fn read_inputs(cfg: &Config, prov: &mut ProvenanceBuilder) -> Result<Inputs, Error> {
    let context = cfg.rolling.display().to_string();
    let rolling: Document<Rolling> = read_document(&cfg.rolling)?;
    prov.input(InputFile::hash(&cfg.rolling)?);
    let mesh: Document<TireMesh> = read_document(&cfg.mesh)?;
    mesh.payload.validate(&cfg.mesh.display().to_string())?;
    prov.input(InputFile::hash(&cfg.mesh)?);
    let rolling = rolling.payload;
    if rolling.tire != mesh.payload.name {
        return Err(Error::Input(format!(
            "{context}: the rolling state is of tire '{}' but the mesh {} is of '{}'",
            rolling.tire,
            cfg.mesh.display(),
            mesh.payload.name
        )));
    }
    let dir = cfg.rolling.parent().unwrap_or(Path::new("."));
    let rolling_mesh_path = dir.join(&rolling.mesh_file);
    let rolling_mesh: TireMesh = if rolling_mesh_path == cfg.mesh {
        mesh.payload.clone()
    } else {
        let m: Document<TireMesh> = read_document(&rolling_mesh_path)?;
        m.payload
            .validate(&rolling_mesh_path.display().to_string())?;
        prov.input(InputFile::hash(&rolling_mesh_path)?);
        m.payload
    };
    let n3 = rolling_mesh.mesh3d.as_ref().map_or(0, |m| m.nodes.len());
    if rolling.deformed_nodes_m.len() != n3 {
        return Err(Error::Input(format!(
            "{context}: {} deformed nodes, but its mesh {} has {n3} 3D nodes: a state of another mesh",
            rolling.deformed_nodes_m.len(),
            rolling_mesh_path.display()
        )));
    }
    Ok(Inputs {
        rolling,
        rolling_mesh,
        mesh: mesh.payload,
    })
}

/// The sources and the figures that check them.
pub struct Sources {
    pub heat: HeatSource,
    /// Dashpot heat per thermal cell, W.
    pub cell_w: Vec<f64>,
    pub tread: TreadHeat,
    /// Dashpot heat of the rolling state's rings, W.
    pub viscous_w: f64,
    /// |sum over the thermal cells - sum over the rings| / sum over the rings.
    pub mapping_error: f64,
    pub outside_fraction: f64,
}

/// The heat sources of `rolling` (its mesh `rolling_mesh`) on the section of `mesh`, the tire
/// taking `share` of the frictional heat.
pub fn sources(
    rolling: &Rolling,
    rolling_mesh: &TireMesh,
    mesh: &TireMesh,
    share: f64,
    context: &str,
) -> Result<Sources, Error> {
    let ring_w = crate::viscous::ring_heat_w(rolling, rolling_mesh.mesh2d.cells.len(), context)?;
    let map = SectionMap::new(&rolling_mesh.mesh2d, &mesh.mesh2d);
    let cell_w = map.transfer(&ring_w);
    let viscous_w: f64 = ring_w.iter().sum();
    let mapped_w: f64 = cell_w.iter().sum();
    let m = &mesh.mesh2d;
    let volumetric_w_m3: Vec<f64> = cell_w
        .iter()
        .enumerate()
        .map(|(c, w)| w / m.revolved_volume(c))
        .collect();
    let tread = friction::tread_heat(
        &rolling.contact,
        rolling_mesh,
        m,
        share,
        [&rolling.mesh_file, &mesh.name],
    )?;
    let heat = HeatSource {
        mesh_name: mesh.name.clone(),
        volumetric_w_m3,
        surface_flux: tread.faces.clone(),
        total_volumetric_w: mapped_w,
        total_surface_w: tread.tire_w,
        origin: SourceOrigin::Computed {
            program: format!("dissipate {}", env!("CARGO_PKG_VERSION")),
        },
    };
    Ok(Sources {
        heat,
        cell_w,
        tread,
        viscous_w,
        mapping_error: if viscous_w > 0.0 {
            ((mapped_w - viscous_w) / viscous_w).abs()
        } else {
            0.0
        },
        outside_fraction: map.outside_fraction,
    })
}

/// Run the stage: write `heat_source.ron`, `summary.csv`, `cells.csv`, `tread_flux.csv`, the
/// pictures and `heat_source.vtu` into `out`.
pub fn run(cfg: &Config, out: &Path) -> Result<Summary, Error> {
    let start = Instant::now();
    cfg.validate()?;
    let mut prov = ProvenanceBuilder::new("dissipate", env!("CARGO_PKG_VERSION"));
    prov.parameter("tire_effusivity", cfg.tire_effusivity)
        .parameter("road_effusivity", cfg.road_effusivity);
    let inp = read_inputs(cfg, &mut prov)?;
    let share = friction::tire_share(cfg.tire_effusivity, cfg.road_effusivity);
    let context = cfg.rolling.display().to_string();
    let src = sources(&inp.rolling, &inp.rolling_mesh, &inp.mesh, share, &context)?;
    let _lock = roadgrip_state::lock::OutputLock::acquire(out, "dissipate")?;
    let doc = Document::new(src.heat.clone(), prov.finish(RunOutcome::Completed));
    let summary = crate::output::write_all(
        out,
        &inp.rolling,
        &inp.mesh,
        &src,
        share,
        &doc,
        cfg.plots,
        start,
    )?;
    Ok(summary)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn test_impossible_effusivities_are_refused_before_any_work() {
        let mut cfg = Config::new("r.ron".into(), "m.ron".into());
        assert!(cfg.validate().is_ok());
        cfg.road_effusivity = -1.0;
        let e = cfg.validate().unwrap_err().to_string();
        assert!(e.starts_with("--road-effusivity"), "{e}");
        cfg.road_effusivity = 1.0;
        cfg.tire_effusivity = f64::NAN;
        assert!(cfg
            .validate()
            .unwrap_err()
            .to_string()
            .starts_with("--tire-effusivity"));
    }
}
