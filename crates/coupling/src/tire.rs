//! The FE tire as the coupling's [`Structure`]: the static tire model of the footprint
//! (rim held at the axle, follower inflation pressure, frictionless penalty contact with the
//! plane road), started from the footprint's deformed state and carrying the water's nodal
//! forces as a dead load that the coupling updates each pass (so, over the passes, a follower
//! load on the deformed surface).
//!
//! The wheel load W is held by the axle: the road is pushed up with the contact force
//! C = W - L, L the lift of the water forces applied, so that the axle's vertical reaction
//! (lift plus contact) stays W ([`TireStructure::axle_load`] checks it from the residual).
//! When the water carries nearly all of W the contact force is held at a floor of
//! [`FLOOR`] x W (a penalty contact cannot pull, and a force-controlled road without contact
//! has no stiffness): the tire floats ([`Structure::saturated`]).
//!
//! The tread surface spins about the axle at omega = (1 - kappa) V / h (h the axle height
//! above the pavement, kappa the slip ratio: 0 free rolling, 1 locked), the spin projected onto
//! the surface so its shape stays fixed in space (as in the rigid-tire case): the structure is
//! solved quasi-statically in the axle frame, without the rolling's inertia or hysteresis.

use crate::error::Error;
use crate::scheme::Structure;
use crate::wetted::Wetted;
use roadgrip_hydro::tire_body::TireBody;
use roadgrip_mechanics::load_path::{RoadControl, Solver, Target};
use roadgrip_mechanics::newton::Options;
use roadgrip_mechanics::patch::{measure, Patch};
use roadgrip_mechanics::tire::TireModel;
use roadgrip_state::footprint::Footprint;
use roadgrip_state::trisurface::TriSurface;

/// The smallest contact force the road keeps, as a fraction of the wheel load.
pub const FLOOR: f64 = 0.02;

/// The tire in the water.
pub struct TireStructure<'m> {
    pub tm: &'m TireModel,
    pub solver: Solver<'m>,
    wet: Wetted,
    /// Wheel load, N; inflation pressure, Pa.
    pub load_n: f64,
    pub pressure_pa: f64,
    /// The speed whose spin the surface takes, (1 - kappa) V, m/s.
    spin_speed: f64,
    /// The footprint's contact area and length (the water box's margins), m^2 and m.
    footprint_area: f64,
    footprint_length: f64,
    /// Names the footprint file in messages.
    context: String,
    /// The water carries all but the floor of the wheel load.
    pub floating: bool,
}

/// The state of the structure after a solve.
#[derive(Debug, Clone, PartialEq)]
pub struct Figures {
    pub contact_force_n: f64,
    pub axle_load_n: f64,
    pub patch: Patch,
    /// Axle height above the pavement, m.
    pub axle_height_m: f64,
    /// Lowest tread point above the pavement (0 in contact), m.
    pub min_gap_m: f64,
}

impl<'m> TireStructure<'m> {
    /// The tire of `tm` in the footprint's deformed state `fp` (file `context`), brought to
    /// equilibrium under the footprint's wheel load with the model's rubber (which may differ
    /// from the footprint's), spinning as at water speed `spin_speed`.
    pub fn start(
        tm: &'m TireModel,
        fp: &Footprint,
        options: Options,
        spin_speed: f64,
        context: &str,
    ) -> Result<Self, Error> {
        let wet = Wetted::new(tm, context)?;
        let mut solver = Solver::new(&tm.model, options).map_err(|e| Error::Structure {
            case: context.into(),
            iteration: 0,
            message: e.to_string(),
        })?;
        let road = tm
            .model
            .road_node()
            .ok_or_else(|| Error::input(context, "the tire model has no road"))?;
        for (i, (p, x)) in tm.model.nodes.iter().zip(&fp.deformed_nodes_m).enumerate() {
            for c in 0..3 {
                solver.u[3 * i + c] = x[c] - p[c];
            }
        }
        let z0 = tm.model.contact.as_ref().map_or(0.0, |c| c.road.z0_m());
        solver.u[3 * road + 2] = -fp.result.loaded_radius_m - z0;
        solver.pressure = fp.inflation_pa;
        solver.fixed_scale = 1.0;
        solver.road = Some(RoadControl::Force(fp.result.load_n));
        let mut t = TireStructure {
            tm,
            solver,
            wet,
            load_n: fp.result.load_n,
            pressure_pa: fp.inflation_pa,
            spin_speed,
            footprint_area: fp.result.area_m2,
            footprint_length: fp.result.length_m,
            context: context.into(),
            floating: false,
        };
        t.step("dry tire", fp.result.load_n)
            .map_err(|message| Error::Structure {
                case: context.into(),
                iteration: 0,
                message,
            })?;
        Ok(t)
    }

    fn step(&mut self, name: &str, road_force: f64) -> Result<(), String> {
        self.solver
            .step(
                name,
                Target {
                    pressure: self.pressure_pa,
                    fixed_scale: 1.0,
                    road: Some(RoadControl::Force(road_force)),
                },
            )
            .map(|_| ())
            .map_err(|e| e.to_string())
    }

    /// The road plane's height in the axle frame, m.
    pub fn road_z(&self) -> f64 {
        let z0 = self
            .tm
            .model
            .contact
            .as_ref()
            .map_or(0.0, |c| c.road.z0_m());
        z0 + self.solver.road_height()
    }

    /// The figures of the last solve.
    pub fn figures(&self) -> Figures {
        let k = self
            .tm
            .model
            .contact
            .as_ref()
            .map_or(0.0, |c| c.penalty_pa_m);
        let z = self.road_z();
        let lowest = self
            .wet
            .deformed(self.tm, &self.solver.u)
            .nodes
            .iter()
            .map(|p| p[2])
            .fold(f64::INFINITY, f64::min);
        Figures {
            contact_force_n: self.solver.contact_force(),
            axle_load_n: self.solver.axle_reaction_z(),
            patch: measure(self.tm, &self.solver.u, z, k),
            axle_height_m: -z,
            min_gap_m: (lowest - z).max(0.0),
        }
    }

    /// The tire as a rigid body at its current shape (the water frame of
    /// [`roadgrip_hydro::tire_body`]).
    pub fn body(&self) -> Result<TireBody, Error> {
        let z = self.road_z();
        let (surface, caps) = self.wet.placed(self.tm, &self.solver.u, z, &self.context)?;
        Ok(TireBody {
            shape: "fe-coupled",
            label: format!("deforming FE tire {}", self.tm.name),
            surface,
            axle_z: -z,
            footprint_area: self.footprint_area,
            footprint_length: self.footprint_length,
            load_n: self.load_n,
            inflation_pa: self.pressure_pa,
            caps,
        })
    }

    /// Wheel spin, rad/s.
    pub fn omega(&self) -> f64 {
        self.spin_speed / -self.road_z()
    }

    /// The whole tire's nodal forces of a half-box load (N per dof).
    pub fn dofs(&self, load: &[f64]) -> Vec<f64> {
        self.wet.to_dofs(load, self.solver.u.len())
    }
}

impl Structure for TireStructure<'_> {
    fn surface(&self) -> Result<TriSurface, String> {
        let body = self.body().map_err(|e| e.to_string())?;
        Ok(body.moving_surface(self.spin_speed))
    }

    fn solve(&mut self, load: &[f64]) -> Result<(), String> {
        let lift = self.wet.resultant(load)[2];
        let floor = FLOOR * self.load_n;
        self.floating = self.load_n - lift <= floor * (1.0 + 1e-9);
        let f = self.dofs(load);
        self.solver.set_external(f);
        self.step("water load", (self.load_n - lift).max(floor))
    }

    fn resultant(&self, load: &[f64]) -> [f64; 3] {
        self.wet.resultant(load)
    }

    fn force_scale(&self) -> f64 {
        self.load_n
    }

    fn saturated(&self) -> bool {
        self.floating
    }

    fn max_lift(&self) -> Option<f64> {
        Some((1.0 - FLOOR) * self.load_n)
    }
}
