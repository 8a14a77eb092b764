//! `roadgrip.footprint`: the inflated tire pressed on a flat road (static footprint), as the
//! wheel-load tests of thesis section 3.2 measure it.
//!
//! Frame: the axle frame of the tire mesh (x forward, y along the axle, z up, axle at the
//! origin, road below). Footprint length is the extent of the contact patch along x, width
//! its extent along y; the patch is where the gap between the deformed tread (interpolated
//! linearly over the tread faces) and the road plane is closed, sampled on a 1 mm raster
//! (`image`). Deflection = free inflated radius at the bottom - loaded radius (axle to road).

use crate::trisurface::TriSurface;
use crate::{StateError, StateKind};
use serde::{Deserialize, Serialize};

/// Footprint figures at one wheel load.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadPoint {
    pub load_n: f64,
    pub deflection_m: f64,
    pub loaded_radius_m: f64,
    pub length_m: f64,
    pub width_m: f64,
    pub area_m2: f64,
    /// Contact force over the tributary area of the nodes in contact, Pa.
    pub mean_pressure_pa: f64,
    /// Largest nodal contact pressure, Pa.
    pub peak_pressure_pa: f64,
}

/// Contact pressure at one tread node.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NodePressure {
    pub node: u32,
    /// Deformed position, m.
    pub position_m: [f64; 3],
    pub pressure_pa: f64,
}

/// The contact pressure print on a raster of the road plane (x fastest), Pa; 0 outside the
/// contact patch.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct PressureImage {
    pub nx: usize,
    pub ny: usize,
    /// Lower-left corner of the raster (x, y), m.
    pub origin_m: [f64; 2],
    pub cell_m: f64,
    pub pressure_pa: Vec<f64>,
}

/// The static footprint document (last load of the list; `load_deflection` holds all).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Footprint {
    pub tire: String,
    pub inflation_pa: f64,
    /// The rubber as loaded: the relaxed shear modulus g_inf of its compound (a static print
    /// is an equilibrium), Pa.
    pub rubber_shear_modulus_pa: f64,
    pub rubber_bulk_modulus_pa: f64,
    /// Young's modulus of each rebar layer as the model used it (the mesh's layer order), Pa.
    pub rebar_youngs_pa: Vec<f64>,
    /// Penalty stiffness of the road contact, Pa/m, and the half-width of the band around
    /// first touch where its law is smoothed, m.
    pub contact_penalty_pa_m: f64,
    pub contact_smoothing_m: f64,
    /// The `roadgrip.tire-mesh` document this footprint was computed on, relative to the
    /// footprint's directory (`tire_mesh.ron`): with the moduli and the contact above, what a
    /// later stage needs to rebuild the same model. `None` for a footprint not computed on a
    /// mesh (a synthetic one).
    pub mesh_file: Option<String>,
    /// Tire temperature, C: where the rolling stage's rubber starts from.
    pub temperature_c: f64,
    /// Radius of the inflated, unloaded tire at the bottom, m.
    pub inflated_radius_m: f64,
    /// Figures at the last load.
    pub result: LoadPoint,
    /// Figures at every load, ascending.
    pub load_deflection: Vec<LoadPoint>,
    /// Contact pressure at each tread node that can touch the road.
    pub contact: Vec<NodePressure>,
    pub image: PressureImage,
    /// Deformed node positions of the whole mesh (same numbering as the tire mesh), m.
    pub deformed_nodes_m: Vec<[f64; 3]>,
    /// Deformed outer surface (tread and sidewalls), outward triangles, in the axle frame.
    pub outer_surface: TriSurface,
    /// Definitions of the reported lengths, stated with the numbers.
    pub definitions: String,
}

impl StateKind for Footprint {
    const SCHEMA: &'static str = "roadgrip.footprint";
    /// 2: the mesh file, rebar moduli and contact law of the model. 3: no loading time (the
    /// rubber is the relaxed g_inf).
    const VERSION: u32 = 3;
    fn check(&self, context: &str) -> Result<(), StateError> {
        self.validate(context)
    }
}

impl Footprint {
    /// Check sizes and physical sense; `context` names the file.
    pub fn validate(&self, context: &str) -> Result<(), StateError> {
        let im = &self.image;
        if im.pressure_pa.len() != im.nx * im.ny {
            return Err(StateError::invalid(
                context,
                "image.pressure_pa",
                format!(
                    "has {} values, expected nx*ny = {}",
                    im.pressure_pa.len(),
                    im.nx * im.ny
                ),
            ));
        }
        if !(self.contact_penalty_pa_m >= 0.0 && self.contact_smoothing_m >= 0.0) {
            return Err(StateError::invalid(
                context,
                "contact_penalty_pa_m",
                "and contact_smoothing_m must be >= 0 (Pa/m, m)",
            ));
        }
        if let Some(i) = self
            .rebar_youngs_pa
            .iter()
            .position(|&e| !(e > 0.0 && e.is_finite()))
        {
            return Err(StateError::invalid(
                context,
                format!("rebar_youngs_pa[{i}]"),
                "must be a positive modulus in Pa",
            ));
        }
        if self.mesh_file.as_deref() == Some("") {
            return Err(StateError::invalid(
                context,
                "mesh_file",
                "is empty: name the tire mesh file (relative to the footprint's directory)",
            ));
        }
        for (i, p) in self.load_deflection.iter().enumerate() {
            if !(p.load_n >= 0.0 && p.area_m2 >= 0.0 && p.length_m >= 0.0 && p.width_m >= 0.0) {
                return Err(StateError::invalid(
                    context,
                    format!("load_deflection[{i}]"),
                    "loads, lengths and areas must be >= 0",
                ));
            }
        }
        self.outer_surface.validate(context)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::provenance::ProvenanceBuilder;
    use crate::{document::parse_document, document::to_ron, Document, RunOutcome};

    fn sample() -> Footprint {
        let p = LoadPoint {
            load_n: 4000.0,
            deflection_m: 0.02,
            loaded_radius_m: 0.3,
            length_m: 0.16,
            width_m: 0.106,
            area_m2: 0.013,
            mean_pressure_pa: 3.0e5,
            peak_pressure_pa: 5.0e5,
        };
        Footprint {
            tire: "toy".into(),
            inflation_pa: 2.0e5,
            rubber_shear_modulus_pa: 1.9e6,
            rubber_bulk_modulus_pa: 1.8e7,
            rebar_youngs_pa: vec![2.0e11, 4.0e9],
            contact_penalty_pa_m: 5.0e9,
            contact_smoothing_m: 1.0e-5,
            mesh_file: Some("tire_mesh.ron".into()),
            temperature_c: 20.0,
            inflated_radius_m: 0.32,
            result: p.clone(),
            load_deflection: vec![p],
            contact: vec![NodePressure {
                node: 3,
                position_m: [0.0, 0.0, -0.3],
                pressure_pa: 1.0e5,
            }],
            image: PressureImage {
                nx: 2,
                ny: 1,
                origin_m: [0.0, 0.0],
                cell_m: 1e-3,
                pressure_pa: vec![0.0, 1.0],
            },
            deformed_nodes_m: vec![[0.0; 3]; 4],
            outer_surface: TriSurface::default(),
            definitions: "test".into(),
        }
    }

    #[test]
    fn footprint_round_trips_through_ron() {
        let prov = ProvenanceBuilder::new("test", "0").finish(RunOutcome::Completed);
        let doc = Document::new(sample(), prov);
        let text = to_ron(&doc).unwrap();
        let back: Document<Footprint> =
            parse_document(std::path::Path::new("f.ron"), &text).unwrap();
        assert_eq!(back.payload, doc.payload);
        assert!(back.payload.validate("f.ron").is_ok());
    }

    #[test]
    fn footprint_with_a_negative_rebar_modulus_or_empty_mesh_file_is_refused() {
        let mut f = sample();
        f.rebar_youngs_pa[1] = -1.0;
        let e = f.validate("f.ron").unwrap_err().to_string();
        assert!(e.contains("rebar_youngs_pa[1]"), "{e}");
        let mut f = sample();
        f.mesh_file = Some(String::new());
        let e = f.validate("f.ron").unwrap_err().to_string();
        assert!(e.contains("mesh_file"), "{e}");
    }

    #[test]
    fn footprint_with_a_wrong_image_size_is_refused() {
        let mut f = sample();
        f.image.nx = 3;
        let e = f.validate("f.ron").unwrap_err().to_string();
        assert!(e.contains("image.pressure_pa"), "{e}");
    }
}
