//! `roadgrip.temperature`: the tire's temperature on the 2D cross-section from the thermal
//! stage: nodal and element temperatures (degC), averages over regions, peak, the time
//! histories of a transient run with the time to 95 % of the steady rise, the heat balance and
//! the boundary conditions that were applied.

use crate::{StateError, StateKind};
use serde::{Deserialize, Serialize};

/// Which analysis produced the field.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum Analysis {
    Steady {
        newton_iterations: u32,
    },
    /// Transient from `initial_c` up to `until_s`; sources switched off after `stop_at_s`.
    Transient {
        initial_c: f64,
        until_s: f64,
        stop_at_s: Option<f64>,
        steps: u32,
        rejected_steps: u32,
    },
}

/// Volume-weighted (2 pi r dA) average temperature of a named part of the section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RegionAverage {
    /// A mesh region (TREAD, SIDEWALL, ...) or a thesis probe (tread, shoulder, belt_edge,
    /// sidewall, bead).
    pub name: String,
    /// How the part was chosen.
    pub definition: String,
    pub volume_m3: f64,
    pub temperature_c: f64,
}

/// The hottest node.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Peak {
    pub temperature_c: f64,
    pub node: u32,
    pub r_m: f64,
    pub z_m: f64,
    pub region: String,
}

/// Averages over time: `time_s` and one column per part (degC).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct History {
    pub time_s: Vec<f64>,
    pub columns: Vec<(String, Vec<f64>)>,
}

/// Time for a part to reach 95 % of its steady temperature rise (None: not reached before
/// the sources stopped or the run ended).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RiseTime {
    pub name: String,
    pub steady_c: f64,
    pub time_to_95_percent_s: Option<f64>,
}

/// Heat flowing out through one boundary set, W (a transient: at the end time).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoundaryFlow {
    pub set: String,
    pub outflow_w: f64,
}

/// Sources in = boundary out (+ storage in a transient).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HeatBalance {
    /// Heat generated, W (at the end time).
    pub sources_w: f64,
    pub boundary: Vec<BoundaryFlow>,
    pub boundary_out_w: f64,
    /// Rate of heat stored, W (zero in a steady state).
    pub stored_w: f64,
    /// |sources - boundary out - stored| / max(sources, boundary out).
    pub relative_imbalance: f64,
    /// A transient: the energies over the whole run.
    #[serde(default)]
    pub energy: Option<EnergyBalance>,
}

/// Energy over a transient run, J: generated = left through the boundary + stored.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnergyBalance {
    pub generated_j: f64,
    pub boundary_out_j: f64,
    /// Stored as the time scheme balances it: sum of h 1^T C dT/dt over the steps.
    pub stored_j: f64,
    /// Stored according to the end field: 1^T C (T_end - T_0) (differs from `stored_j` by the
    /// start-up and end terms of the multistep scheme, which vanish as the steps shrink).
    pub stored_from_field_j: f64,
    /// |generated - out - stored| / max(generated, |out|, |stored|).
    pub relative_imbalance: f64,
}

/// One applied boundary condition.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AppliedBoundary {
    pub set: String,
    /// Effective film coefficient, W/(m^2 K), and its sink temperature, degC.
    pub h_w_m2k: f64,
    pub sink_c: f64,
    /// Effective emissivity (0 = no radiation).
    pub emissivity: f64,
    pub faces: usize,
    /// How the values were chosen.
    pub note: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Temperature {
    pub mesh_name: String,
    /// The tire mesh file the cells refer to (absolute), so a stage on another mesh of the
    /// tire can carry the field over.
    pub mesh_file: String,
    pub analysis: Analysis,
    /// "prescribed" or "computed": where the heat sources came from.
    pub source: String,
    pub nodal_temperature_c: Vec<f64>,
    /// Mean of each cell's nodal temperatures, degC (thesis 4.2.3).
    pub element_temperature_c: Vec<f64>,
    pub averages: Vec<RegionAverage>,
    pub peak: Peak,
    pub history: Option<History>,
    pub rise_times: Vec<RiseTime>,
    pub heat_balance: HeatBalance,
    pub boundary: Vec<AppliedBoundary>,
    /// Material properties used per region: (region, k W/(m K), rho c J/(m^3 K), source).
    pub properties: Vec<(String, f64, f64, String)>,
    pub warnings: Vec<String>,
}

impl StateKind for Temperature {
    const SCHEMA: &'static str = "roadgrip.temperature";
    /// 2: the mesh file is named.
    const VERSION: u32 = 2;
    /// Temperatures finite and above absolute zero.
    fn check(&self, context: &str) -> Result<(), StateError> {
        for (field, values) in [
            ("nodal_temperature_c", &self.nodal_temperature_c),
            ("element_temperature_c", &self.element_temperature_c),
        ] {
            if let Some(i) = values.iter().position(|t| !(t.is_finite() && *t > -273.15)) {
                return Err(StateError::invalid(
                    context,
                    format!("{field}[{i}]"),
                    "must be a finite temperature above -273.15 C",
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

    #[test]
    fn round_trip() {
        let t = Temperature {
            mesh_name: "m".into(),
            mesh_file: "/m/tire_mesh.ron".into(),
            analysis: Analysis::Transient {
                initial_c: 20.0,
                until_s: 2500.0,
                stop_at_s: Some(250.0),
                steps: 80,
                rejected_steps: 2,
            },
            source: "prescribed".into(),
            nodal_temperature_c: vec![20.0, 31.25],
            element_temperature_c: vec![25.625],
            averages: vec![RegionAverage {
                name: "tread".into(),
                definition: "region TREAD".into(),
                volume_m3: 1e-3,
                temperature_c: 25.625,
            }],
            peak: Peak {
                temperature_c: 31.25,
                node: 1,
                r_m: 0.3,
                z_m: 0.0,
                region: "TREAD".into(),
            },
            history: Some(History {
                time_s: vec![0.0, 1.0],
                columns: vec![("tread".into(), vec![20.0, 20.5])],
            }),
            rise_times: vec![RiseTime {
                name: "tread".into(),
                steady_c: 40.0,
                time_to_95_percent_s: None,
            }],
            heat_balance: HeatBalance {
                sources_w: 10.0,
                boundary: vec![BoundaryFlow {
                    set: "CAVITY".into(),
                    outflow_w: 10.0,
                }],
                boundary_out_w: 10.0,
                stored_w: 0.0,
                relative_imbalance: 0.0,
                energy: Some(EnergyBalance {
                    generated_j: 2500.0,
                    boundary_out_j: 2000.0,
                    stored_j: 500.0,
                    stored_from_field_j: 499.0,
                    relative_imbalance: 0.0,
                }),
            },
            boundary: vec![],
            properties: vec![("TREAD".into(), 0.25, 2.2e6, "material.ron".into())],
            warnings: vec![],
        };
        let d = Document::new(
            t,
            ProvenanceBuilder::new("t", "0").finish(RunOutcome::Completed),
        );
        let back: Document<Temperature> =
            parse_document(Path::new("t.ron"), &to_ron(&d).unwrap()).unwrap();
        assert_eq!(back, d);
    }
}
