//! `roadgrip.hydro`: the results of the hydroplaning stage: the empirical hydroplaning speeds,
//! and for a water-film simulation the lift, drag and remaining contact force against water
//! speed, the lift coefficient and the speed at which lift carries the wheel load, with how the
//! run ended and its conservation checks.

use crate::{StateError, StateKind};
use serde::{Deserialize, Serialize};

/// One empirical hydroplaning model evaluated at the run's inputs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EmpiricalSpeed {
    /// Model name (`nasa_rolling`, `gallaway_1979`, ...).
    pub model: String,
    /// Predicted hydroplaning speed, m/s (`None` when the model cannot be evaluated).
    pub speed_m_s: Option<f64>,
    /// `ok`, or why the inputs lie outside the model's range of validity.
    pub validity: String,
    /// Source of the equation (report, thesis equation number).
    pub source: String,
}

/// One water speed of a rolling-tire (or moving-body) water-film simulation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpeedPoint {
    /// Water (and pavement) speed relative to the axle, m/s.
    pub speed_m_s: f64,
    /// Vertical fluid force on the tire (upwards positive), N.
    pub lift_n: f64,
    /// Horizontal fluid force on the tire in the direction of the water flow, N.
    pub drag_n: f64,
    /// Wheel load minus lift: what the pavement must still carry, N (negative: lift-off).
    pub contact_force_n: f64,
    /// Smallest tire-pavement gap over the footprint, m (the body shape is fixed).
    pub min_gap_m: f64,
}

/// One water speed of the deforming tire in the water film (`hydroplane tire`): the converged
/// (or last) iterate of the coupling between the water solver and the FE tire.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CoupledPoint {
    /// Water (and pavement) speed relative to the axle, m/s.
    pub speed_m_s: f64,
    /// Wheel spin, rad/s ((1 - slip ratio) x speed / axle height).
    pub omega_rad_s: f64,
    pub slip_ratio: f64,
    /// Shear modulus of the tire's rubber at this speed, Pa.
    pub rubber_shear_modulus_pa: f64,
    /// Vertical water force on the tire from the water solver on the last shape, N.
    pub lift_n: f64,
    /// The vertical water force the structure carried in its last solve, N.
    pub applied_lift_n: f64,
    /// Water force on the tire along the water flow (-x), N.
    pub drag_n: f64,
    /// Longitudinal and lateral force on the tire (x forward, y along the axle), N.
    pub fx_n: f64,
    pub fy_n: f64,
    /// What the pavement carries in the structure's solve, N.
    pub contact_force_n: f64,
    /// The vertical force the axle takes from the tire in the structure's solve, N: equal to
    /// the wheel load when the force balance holds.
    pub axle_load_n: f64,
    /// Area of the tread nodes still pressed on the pavement, m^2.
    pub contact_area_m2: f64,
    /// Share of the dry contact area the water has taken (1 - contact area / dry area).
    pub wetted_fraction: f64,
    /// Lowest point of the tread above the pavement, m (0 in contact).
    pub min_gap_m: f64,
    /// Coupling iterations, and whether the lift settled within the tolerance.
    pub iterations: usize,
    pub converged: bool,
    /// |lift - applied lift| / wheel load at the last iterate.
    pub lift_residual: f64,
    /// The water carries the whole wheel load (the contact force reached its floor).
    pub hydroplaned: bool,
}

/// How a solver run ended and its conservation checks.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolverRecord {
    /// Case name (`dambreak`, `still-water`, `rigid-tire`).
    pub case: String,
    pub cells: u64,
    pub steps: u64,
    /// Simulated time, s.
    pub simulated_time_s: f64,
    /// |water mass now - initial - net inflow| / initial.
    pub mass_error_rel: f64,
    /// Largest excursion of a volume fraction outside [0, 1] before clipping.
    pub fraction_excursion: f64,
    /// Cell updates per second of wall time.
    pub cell_updates_per_s: f64,
    /// `completed`, or the message of an instability (CFL exceeded, NaN) or interruption.
    pub status: String,
}

/// The `hydro` state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Hydro {
    /// Tire inflation pressure the empirical models were evaluated at, Pa.
    pub inflation_pa: f64,
    /// Water film depth, m.
    pub water_depth_m: f64,
    pub empirical: Vec<EmpiricalSpeed>,
    /// Lift, drag and contact force vs water speed (empty for the empirical-only run).
    pub speeds: Vec<SpeedPoint>,
    /// Lift coefficient 2 F_lift / (rho V^2 A_footprint) fitted over `speeds`.
    pub lift_coefficient: Option<f64>,
    /// Speed at which lift equals the wheel load, m/s.
    pub hydroplaning_speed_m_s: Option<f64>,
    /// Footprint area used in the lift coefficient, m^2.
    pub footprint_area_m2: Option<f64>,
    /// Wheel load, N.
    pub load_n: Option<f64>,
    pub solver: Vec<SolverRecord>,
    /// The deforming tire's speed points (`hydroplane tire`; empty otherwise).
    #[serde(default)]
    pub coupled: Vec<CoupledPoint>,
}

impl StateKind for Hydro {
    const SCHEMA: &'static str = "roadgrip.hydro";
    /// 2: the coupled speed points of the deforming tire.
    const VERSION: u32 = 2;
    fn check(&self, context: &str) -> Result<(), StateError> {
        self.validate(context)
    }
}

impl Hydro {
    /// Check the physical sense of the fields; `context` names the file.
    pub fn validate(&self, context: &str) -> Result<(), StateError> {
        if !(self.inflation_pa >= 0.0 && self.inflation_pa.is_finite()) {
            return Err(StateError::invalid(
                context,
                "inflation_pa",
                "must be a pressure >= 0 Pa",
            ));
        }
        if !(self.water_depth_m >= 0.0 && self.water_depth_m.is_finite()) {
            return Err(StateError::invalid(
                context,
                "water_depth_m",
                "must be a depth >= 0 m",
            ));
        }
        for (i, s) in self.speeds.iter().enumerate() {
            if !(s.speed_m_s >= 0.0 && s.lift_n.is_finite() && s.drag_n.is_finite()) {
                return Err(StateError::invalid(
                    context,
                    format!("speeds[{i}]"),
                    "needs a speed >= 0 m/s and finite forces",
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

    fn sample() -> Hydro {
        Hydro {
            inflation_pa: 200e3,
            water_depth_m: 0.007,
            empirical: vec![EmpiricalSpeed {
                model: "nasa_rolling".into(),
                speed_m_s: Some(24.98),
                validity: "ok".into(),
                source: "thesis eq. 6.50".into(),
            }],
            speeds: vec![SpeedPoint {
                speed_m_s: 20.0,
                lift_n: 1500.0,
                drag_n: 80.0,
                contact_force_n: 2500.0,
                min_gap_m: 0.0,
            }],
            lift_coefficient: Some(0.5),
            hydroplaning_speed_m_s: Some(26.0),
            footprint_area_m2: Some(0.015),
            load_n: Some(4000.0),
            solver: vec![SolverRecord {
                case: "rigid-tire".into(),
                cells: 1000,
                steps: 10,
                simulated_time_s: 0.01,
                mass_error_rel: 1e-14,
                fraction_excursion: 0.0,
                cell_updates_per_s: 1e7,
                status: "completed".into(),
            }],
            coupled: vec![],
        }
    }

    #[test]
    fn hydro_round_trip_keeps_every_field() {
        let prov = ProvenanceBuilder::new("test", "0").finish(RunOutcome::Completed);
        let d = Document::new(sample(), prov);
        let text = to_ron(&d).unwrap();
        let back: Document<Hydro> = parse_document(Path::new("hydro.ron"), &text).unwrap();
        assert_eq!(back, d);
        assert!(back.payload.validate("hydro.ron").is_ok());
    }

    #[test]
    fn hydro_negative_depth_is_refused_with_its_field() {
        let mut h = sample();
        h.water_depth_m = -1.0;
        let e = h.validate("hydro.ron").unwrap_err().to_string();
        assert!(
            e.contains("hydro.ron") && e.contains("water_depth_m"),
            "{e}"
        );
    }
}
