//! `roadgrip.rolling`: the tire rolling steadily at an operating point (steady-state transport,
//! thesis 4.2.1.1), what the dissipation, transient-rolling and coupling stages start from.
//!
//! Frame: the axle frame of the tire mesh (x forward, y along the axle, z up, axle at the
//! origin, road below). Conventions (SAE J670 axes with the thesis' slip ratio): forces and
//! moments act on the tire from the road, about the wheel centre; Fx > 0 forward (traction),
//! Fy along +y, Fz > 0 upward (the wheel load); My is the moment about the axle (rolling
//! resistance moment < 0 for a tire rolling forward); the slip ratio is kappa = (V - omega R_e)
//! / V (thesis eq. 7.89: > 0 braking, < 0 traction) with R_e the free-rolling radius; the slip
//! angle alpha turns the road velocity about z (the road moves at -V (cos alpha, sin alpha, 0)
//! past the axle). Energy per revolution is the work lost in the Maxwell dashpots of the rubber
//! during one turn of the material through the mesh (thesis eq. 4.36-4.39).

use crate::{StateError, StateKind};
use serde::{Deserialize, Serialize};

/// Where the tire is driven.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OperatingPoint {
    pub speed_m_s: f64,
    pub omega_rad_s: f64,
    pub slip_ratio: f64,
    pub slip_angle_deg: f64,
    /// Vertical wheel load held by the solver, N.
    pub load_n: f64,
    pub inflation_pa: f64,
    /// Interface (Coulomb) friction coefficient of the road contact.
    pub mu: f64,
    /// Mean temperature of the rubber, degC (uniform, or the mean of per-element values).
    pub temperature_c: f64,
}

/// Forces (N) and moments (N m) on the tire from the road, about the wheel centre.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Wrench {
    pub fx_n: f64,
    pub fy_n: f64,
    pub fz_n: f64,
    pub mx_nm: f64,
    pub my_nm: f64,
    pub mz_nm: f64,
}

/// The power balance of a steady-rolling point, W.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct EnergyBalance {
    /// Power the road and the axle put into the tire: T omega + F . v_road terms, W.
    pub input_w: f64,
    /// Dashpot dissipation summed over the elements, W.
    pub viscous_w: f64,
    /// Frictional power at the contact, mu p |v_slip| summed, W.
    pub friction_w: f64,
    /// (input - viscous - friction) / max(input, viscous + friction).
    pub relative_error: f64,
}

/// One operating point of a sweep (a row of `operating_points.csv`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointResult {
    pub operating: OperatingPoint,
    pub wrench: Wrench,
    /// Torque the axle applies to the tire about +y, N m.
    pub axle_torque_nm: f64,
    /// Rolling resistance F_RR = dissipated power / V, N.
    pub rolling_resistance_n: f64,
    pub energy: EnergyBalance,
    /// Loaded radius: axle to road, m.
    pub loaded_radius_m: f64,
    pub newton_iterations: usize,
    pub converged: bool,
}

/// The state of one contact node at the solution.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactNode {
    pub node: u32,
    /// Deformed position, m.
    pub position_m: [f64; 3],
    pub pressure_pa: f64,
    /// Tangential traction on the tire (x, y), Pa.
    pub shear_pa: [f64; 2],
    /// Slip velocity of the tread against the road (x, y), m/s.
    pub slip_velocity_m_s: [f64; 2],
    pub sticking: bool,
    /// Frictional power the node's contact area dissipates, W: the tangential traction times
    /// the slip velocity over the area (thesis eq. 4.23's work rate).
    pub friction_power_w: f64,
}

/// The energy one ring of elements (a cross-section cell revolved) loses per revolution.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RingLoss {
    /// The cross-section cell (index into `mesh2d.cells`).
    pub section_cell: u32,
    /// Dashpot energy lost per revolution over the whole ring, J.
    pub energy_per_revolution_j: f64,
    /// The strain cycle the ring sees: the von Mises equivalent of the Green-Lagrange strain
    /// at the ring's elements in flow order, one value per element.
    pub strain_cycle: Vec<f64>,
}

/// What a transient run over a texture adds to the rolling document (`tire-roll transient`):
/// the same kind as the steady state, so the dissipation stage reads either (per-element energy
/// per revolution, contact nodes with their friction power) without knowing which solver made
/// it. Averages are over the part of the run with the contact patch's centre on the texture.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Transient {
    /// The `surface` document the texture came from, and its name.
    pub surface_file: String,
    pub surface: String,
    /// Length of the textured stretch, m.
    pub length_m: f64,
    /// Time of the averaging window, s (start, end).
    pub window_s: [f64; 2],
    /// mu_x = Fx / Fz, mu_y = Fy / Fz over the window: mean and standard deviation.
    pub mu_x: [f64; 2],
    pub mu_y: [f64; 2],
    /// The mean of mu_x's part from the contact pressure on the inclined texture (hysteresis)
    /// and from the tangential tractions (interface friction).
    pub mu_hysteretic: f64,
    pub mu_interface: f64,
    /// The relative energy error at the end and its largest magnitude over the run.
    pub energy_error: f64,
    pub worst_energy_error: f64,
    /// Hourglass energy over the rubber's internal energy change, largest over the run.
    pub hourglass_fraction: f64,
    /// Time step (s), steps taken, rubber elements.
    pub time_step_s: f64,
    pub steps: usize,
    pub elements: usize,
    /// The time the per-revolution energies are per, s: one revolution at the run's spin, or
    /// at the free-rolling spin V / R_e for a locked wheel (slip ratio 1).
    pub revolution_time_s: f64,
}

/// The steady-rolling document (the last point of a sweep; `points` holds all).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rolling {
    pub tire: String,
    /// The tire mesh the element numbers refer to, relative to this file's directory (or
    /// absolute).
    pub mesh_file: String,
    /// Name of the rubber's `material` document.
    pub material: String,
    /// The footprint the rolling started from and the rubber's material document (absolute
    /// paths): what a transient run from this state rebuilds the model from.
    pub footprint_file: String,
    pub material_file: String,
    /// Temperature of each cross-section cell of the mesh, degC (its WLF shift of the rubber).
    pub cell_temperature_c: Vec<f64>,
    pub result: PointResult,
    pub points: Vec<PointResult>,
    /// Free-rolling angular velocity at the speed of the sweep, rad/s (if it was found).
    pub free_rolling_omega_rad_s: Option<f64>,
    /// Effective rolling radius V / omega_free, m.
    pub effective_rolling_radius_m: Option<f64>,
    /// Dashpot energy lost per revolution by each 3D element of the mesh, J (the viscous work
    /// around each streamline, shared among its elements by the local dashpot rate: exact per
    /// ring of elements).
    pub element_energy_per_revolution_j: Vec<f64>,
    /// Per ring of elements (cross-section cell), the loss and the strain cycle.
    pub rings: Vec<RingLoss>,
    /// The contact print (a transient state's at the middle of its window, followed, with
    /// pressure 0 and at their positions at the end of the run, by the nodes that dissipated
    /// friction during the window but were off the road at its middle): each node with its
    /// friction power, which sum to the point's friction power.
    pub contact: Vec<ContactNode>,
    /// Deformed node positions in the axle frame (same numbering as the mesh), m. The material
    /// velocity follows as omega dx/dphi along the rings; the viscoelastic history is a
    /// function of this field (the transport along the rings rebuilds it).
    pub deformed_nodes_m: Vec<[f64; 3]>,
    /// Definitions of the reported quantities, stated with the numbers.
    pub definitions: String,
    /// The transient run's record, for a state made by `tire-roll transient`.
    pub transient: Option<Transient>,
}

impl StateKind for Rolling {
    const SCHEMA: &'static str = "roadgrip.rolling";
    /// 2: contact nodes carry their frictional power; 3: the footprint and material files, the
    /// cell temperatures and the transient record.
    const VERSION: u32 = 3;
    fn check(&self, context: &str) -> Result<(), StateError> {
        self.validate(context)
    }
}

impl Rolling {
    /// Rolling-resistance coefficient F_RR / Fz of the last point.
    pub fn rolling_resistance_coefficient(&self) -> f64 {
        self.result.rolling_resistance_n / self.result.wrench.fz_n
    }

    /// Time of one revolution of the material through the mesh, s (for a transient run, the
    /// time its per-revolution energies are per).
    pub fn revolution_time_s(&self) -> f64 {
        match &self.transient {
            Some(t) => t.revolution_time_s,
            None => std::f64::consts::TAU / self.result.operating.omega_rad_s,
        }
    }

    /// Check sizes and physical sense; `context` names the file.
    pub fn validate(&self, context: &str) -> Result<(), StateError> {
        let op = &self.result.operating;
        // a transient run may lock the wheel (slip ratio 1, no spin)
        let spin_ok = op.omega_rad_s > 0.0 || (self.transient.is_some() && op.omega_rad_s == 0.0);
        if !(op.speed_m_s > 0.0 && spin_ok) {
            return Err(StateError::invalid(
                context,
                "result.operating",
                "speed_m_s and omega_rad_s must be > 0 (a tire rolling forward)",
            ));
        }
        if let Some(t) = &self.transient {
            if !(t.revolution_time_s > 0.0 && t.revolution_time_s.is_finite()) {
                return Err(StateError::invalid(
                    context,
                    "transient.revolution_time_s",
                    "must be a time > 0 s",
                ));
            }
        }
        if !(-1.0..=1.0).contains(&op.slip_ratio) || op.mu.is_nan() || op.mu < 0.0 {
            return Err(StateError::invalid(
                context,
                "result.operating",
                "slip_ratio must lie in [-1, 1] and mu must be >= 0",
            ));
        }
        if let Some(i) = self
            .element_energy_per_revolution_j
            .iter()
            .position(|e| !(e.is_finite() && *e >= -1e-12))
        {
            return Err(StateError::invalid(
                context,
                format!("element_energy_per_revolution_j[{i}]"),
                "energies lost must be finite and >= 0",
            ));
        }
        if self.points.is_empty() {
            return Err(StateError::invalid(
                context,
                "points",
                "holds no operating point",
            ));
        }
        Ok(())
    }
}
