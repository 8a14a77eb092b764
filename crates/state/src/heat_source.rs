//! `roadgrip.heat-source`: the heat the rolling tire generates, on the 2D cross-section mesh:
//! a volumetric rate per cross-section cell (viscoelastic dissipation averaged over a
//! revolution, W/m^3) and a heat flux into the tread on tread faces (frictional heating,
//! W/m^2), with the totals over the full revolution (W) and where the numbers came from.

use crate::{StateError, StateKind};
use serde::{Deserialize, Serialize};

/// Where the source values came from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum SourceOrigin {
    /// Prescribed per-region rates (W/m^3), for studies before the dissipation stage exists.
    Prescribed {
        region_rates_w_m3: Vec<(String, f64)>,
    },
    /// Computed by a dissipation run (`program` names it).
    Computed { program: String },
}

impl SourceOrigin {
    /// `"prescribed"` or `"computed"`.
    pub fn label(&self) -> &'static str {
        match self {
            SourceOrigin::Prescribed { .. } => "prescribed",
            SourceOrigin::Computed { .. } => "computed",
        }
    }
}

/// A heat flux into the body on one element face (cell index, Abaqus face number 1-based).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FaceFlux {
    pub cell: u32,
    pub face: u8,
    pub flux_w_m2: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HeatSource {
    /// Name of the tire mesh the cells refer to.
    pub mesh_name: String,
    /// Volumetric heat rate per cross-section cell, W/m^3 (one entry per `mesh2d.cells`).
    pub volumetric_w_m3: Vec<f64>,
    /// Frictional heat flux into the tread, W/m^2.
    pub surface_flux: Vec<FaceFlux>,
    /// int q dV over the full revolution, W.
    pub total_volumetric_w: f64,
    /// int q_s dS over the full revolution, W.
    pub total_surface_w: f64,
    pub origin: SourceOrigin,
}

impl StateKind for HeatSource {
    const SCHEMA: &'static str = "roadgrip.heat-source";
    const VERSION: u32 = 1;
    /// Finite rates and totals (the fit to a mesh is [`HeatSource::validate`], which needs it).
    fn check(&self, context: &str) -> Result<(), StateError> {
        for (field, v) in [
            ("total_volumetric_w", self.total_volumetric_w),
            ("total_surface_w", self.total_surface_w),
        ] {
            if !v.is_finite() {
                return Err(StateError::invalid(
                    context,
                    field,
                    "must be a finite power in W",
                ));
            }
        }
        if let Some(i) = self.volumetric_w_m3.iter().position(|q| !q.is_finite()) {
            return Err(StateError::invalid(
                context,
                format!("volumetric_w_m3[{i}]"),
                "must be a finite rate in W/m^3",
            ));
        }
        Ok(())
    }
}

impl HeatSource {
    /// Check that the source fits a mesh of `n_cells` cells with `faces_of(cell)` faces each
    /// and that every value is finite; `context` names the file.
    pub fn validate(
        &self,
        context: &str,
        n_cells: usize,
        faces_of: impl Fn(usize) -> u8,
    ) -> Result<(), StateError> {
        if self.volumetric_w_m3.len() != n_cells {
            return Err(StateError::invalid(
                context,
                "volumetric_w_m3",
                format!(
                    "has {} entries but the mesh has {n_cells} cells (a source made for another mesh)",
                    self.volumetric_w_m3.len()
                ),
            ));
        }
        if let Some(i) = self.volumetric_w_m3.iter().position(|q| !q.is_finite()) {
            return Err(StateError::invalid(
                context,
                format!("volumetric_w_m3[{i}]"),
                "must be a finite rate in W/m^3",
            ));
        }
        for (i, f) in self.surface_flux.iter().enumerate() {
            if f.cell as usize >= n_cells || f.face == 0 || f.face > faces_of(f.cell as usize) {
                return Err(StateError::invalid(
                    context,
                    format!("surface_flux[{i}]"),
                    format!("face ({}, S{}) is not a face of the mesh", f.cell, f.face),
                ));
            }
            if !f.flux_w_m2.is_finite() {
                return Err(StateError::invalid(
                    context,
                    format!("surface_flux[{i}].flux_w_m2"),
                    "must be a finite flux in W/m^2",
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::document::{parse_document, to_ron};
    use crate::provenance::ProvenanceBuilder;
    use crate::{Document, RunOutcome};
    use std::path::Path;

    fn source() -> HeatSource {
        HeatSource {
            mesh_name: "annulus".into(),
            volumetric_w_m3: vec![5e4, 0.0, 1.25e3],
            surface_flux: vec![FaceFlux {
                cell: 2,
                face: 2,
                flux_w_m2: 300.0,
            }],
            total_volumetric_w: 12.5,
            total_surface_w: 3.0,
            origin: SourceOrigin::Prescribed {
                region_rates_w_m3: vec![("TREAD".into(), 5e4)],
            },
        }
    }

    #[test]
    fn round_trip() {
        let d = Document::new(
            source(),
            ProvenanceBuilder::new("t", "0").finish(RunOutcome::Completed),
        );
        let back: Document<HeatSource> =
            parse_document(Path::new("s.ron"), &to_ron(&d).unwrap()).unwrap();
        assert_eq!(back, d);
        assert_eq!(back.payload.origin.label(), "prescribed");
    }

    #[test]
    fn a_source_for_another_mesh_is_refused() {
        let e = source()
            .validate("s.ron", 4, |_| 4)
            .unwrap_err()
            .to_string();
        assert!(e.contains("s.ron") && e.contains("4 cells"), "{e}");
        let e = source()
            .validate("s.ron", 3, |_| 1)
            .unwrap_err()
            .to_string();
        assert!(e.contains("surface_flux[0]"), "{e}");
        assert!(source().validate("s.ron", 3, |_| 4).is_ok());
    }
}
