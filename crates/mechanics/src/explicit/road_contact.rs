//! Nodal contact with the moving road in the explicit solver: every candidate node against the
//! road's height function (a lookup, no search), the normal penalty and Coulomb friction with
//! elastic stick of [`crate::contact::frictional_point`] (thesis eq. 4.20-4.23), the road moved
//! rigidly at its velocity and, where asked, held at the wheel load by a servo on its height.
//!
//! Per node and step, with x the node's position now and x_prev the step before, w the road's
//! displacement: Delta x_rel = (x - x_prev) - (w - w_prev), the road's force on the tire
//! f = A (p n - t) (A the node's tributary reference area).
//!
//! Energies (J): the penalty holds A int p dd ([`crate::contact::PenaltyLaw::energy`]), the
//! stick spring A |t|^2 / (2 k_T). Friction dissipates, per step, the work of the traction on
//! the tangential slip Delta g_T = P Delta x_rel by the midpoint rule less what the spring
//! gained:
//!
//! D = A [ 1/2 (P t_n + t_(n+1)) . Delta g_T - (|t_(n+1)|^2 - |t_n|^2) / (2 k_T) ],
//!
//! zero in stick (t_(n+1) = P t_n + k_T Delta g_T), mu p |Delta s| in steady sliding, and the
//! spring's energy where the cone shrinks or the node leaves the road (the normal part
//! (n . t_n)^2 / (2 k_T) the projection drops where the texture turns the normal included).
//! The road's motion does work A (p n - t) . v_road dt on the tire: the external work of the
//! road.
//!
//! Load servo: the road's vertical velocity is dw_z/dt = (W - F_z) / c (F_z the road's upward
//! force on the tire, W the wheel load, c in N s/m), a first-order lag of time constant c / k_z
//! against the tire's vertical stiffness k_z: the load is held on average over a texture
//! without a vertical axle mass to set ringing.

use crate::contact::{frictional_point, Friction, PenaltyLaw};
use crate::road::Road;
use rayon::prelude::*;

/// The wheel load held by moving the road (see the module).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadServo {
    /// Wheel load W, N.
    pub load_n: f64,
    /// Damping c, N s/m.
    pub damping_n_s_m: f64,
}

/// One node's contact after a step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct NodeContact {
    /// The road's force on the tire, N.
    pub force: [f64; 3],
    /// Contact pressure, Pa.
    pub pressure_pa: f64,
    /// Tangential traction the tire puts on the road, Pa (the history).
    pub traction_pa: [f64; 3],
    pub sliding: bool,
    /// Penalty and stick energy held, J.
    pub stored_j: f64,
    /// Friction energy dissipated over the step, J.
    pub dissipated_j: f64,
    /// Upward unit normal of the road under the node.
    pub normal: [f64; 3],
}

/// Resultants of one step, N.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Resultants {
    /// The road's total force on the tire.
    pub force: [f64; 3],
    /// Its part from the contact pressure, sum A p n: the horizontal part of it is the force of
    /// the texture's inclined faces (hysteresis).
    pub normal: [f64; 3],
    /// Its part from the tangential tractions, -sum A t (the interface friction).
    pub tangential: [f64; 3],
    /// Moment of the force about the point the caller names, N m.
    pub moment: [f64; 3],
    /// Nodes touching the road, and of them those sliding.
    pub touching: usize,
    pub sliding: usize,
    /// sum A |t| over sum A p of the touching nodes: the friction used, over mu the friction
    /// available (1 when every node slides).
    pub traction_over_pressure: f64,
}

/// The contact of a node set with the moving road.
pub struct RoadContact {
    pub nodes: Vec<u32>,
    /// Tributary reference area per node, m^2.
    pub areas: Vec<f64>,
    pub law: PenaltyLaw,
    pub friction: Option<Friction>,
    pub road: Road,
    /// The road's displacement now, m.
    pub w: [f64; 3],
    /// Horizontal velocity of the road (x, y), m/s; its vertical one is the servo's.
    pub road_velocity: [f64; 2],
    pub servo: Option<LoadServo>,
    /// Vertical velocity of the road over the last step, m/s.
    pub road_vz: f64,
    /// The point moments are taken about, m.
    pub moment_centre: [f64; 3],
    pub state: Vec<NodeContact>,
    /// Friction energy dissipated since the start, J.
    pub friction_dissipated_j: f64,
    /// Resultants of the last step.
    pub last: Resultants,
}

impl RoadContact {
    /// Contact of `nodes` (areas `areas`, m^2) with `road` under `law` and `friction`, the
    /// road still.
    pub fn new(
        nodes: Vec<u32>,
        areas: Vec<f64>,
        law: PenaltyLaw,
        friction: Option<Friction>,
        road: Road,
    ) -> Self {
        let n = nodes.len();
        RoadContact {
            nodes,
            areas,
            law,
            friction,
            road,
            w: [0.0; 3],
            road_velocity: [0.0; 2],
            servo: None,
            road_vz: 0.0,
            moment_centre: [0.0; 3],
            state: vec![NodeContact::default(); n],
            friction_dissipated_j: 0.0,
            last: Resultants::default(),
        }
    }

    /// The road's velocity over the last step, m/s.
    pub fn velocity(&self) -> [f64; 3] {
        [self.road_velocity[0], self.road_velocity[1], self.road_vz]
    }

    /// Contact at positions `x` after the step from `x_prev` over which the road moved by
    /// `dw` (m): every node's force, pressure, traction and energies, the resultants.
    pub fn update(&mut self, x: &[[f64; 3]], x_prev: &[[f64; 3]], dw: &[f64; 3]) {
        let (road, law, friction, w) = (&self.road, self.law, self.friction, self.w);
        let kt = friction.map_or(1.0, |f| f.stick_penalty_pa_m);
        let (nodes, areas) = (&self.nodes, &self.areas);
        self.state
            .par_iter_mut()
            .enumerate()
            .with_min_len(256)
            .for_each(|(i, st)| {
                let n = nodes[i] as usize;
                let area = areas[i];
                let rp = road.gap_and_normal(&x[n], &w);
                let dx: [f64; 3] = std::array::from_fn(|c| x[n][c] - x_prev[n][c] - dw[c]);
                let before = st.traction_pa;
                let r = frictional_point(&rp, &dx, &before, &law, friction.as_ref());
                let nn = rp.normal;
                let t = r.traction_pa;
                let kept = dot(&t, &t);
                // friction's dissipation: the traction's work on the slip of the step by the
                // midpoint rule less what the stick spring gained (see the module)
                st.dissipated_j = if friction.is_some() {
                    let sn = dot(&before, &nn);
                    let projected: [f64; 3] = std::array::from_fn(|c| before[c] - sn * nn[c]);
                    let sd = dot(&dx, &nn);
                    let slip: [f64; 3] = std::array::from_fn(|c| dx[c] - sd * nn[c]);
                    let work = 0.5 * (0..3).map(|c| (projected[c] + t[c]) * slip[c]).sum::<f64>();
                    area * (work + (dot(&before, &before) - kept) / (2.0 * kt))
                } else {
                    0.0
                };
                st.pressure_pa = r.pressure_pa;
                st.traction_pa = t;
                st.sliding = r.sliding;
                st.normal = nn;
                st.force = std::array::from_fn(|c| area * (r.pressure_pa * nn[c] - t[c]));
                st.stored_j = area * (law.energy(-rp.gap_m) + kept / (2.0 * kt));
            });
        let mut res = Resultants::default();
        let (mut traction, mut pressure) = (0.0, 0.0);
        let c = self.moment_centre;
        for (i, st) in self.state.iter().enumerate() {
            let p = &x[self.nodes[i] as usize];
            let a = self.areas[i];
            for k in 0..3 {
                res.force[k] += st.force[k];
                res.normal[k] += a * st.pressure_pa * st.normal[k];
                res.tangential[k] -= a * st.traction_pa[k];
            }
            let r = [p[0] - c[0], p[1] - c[1], p[2] - c[2]];
            let f = st.force;
            res.moment[0] += r[1] * f[2] - r[2] * f[1];
            res.moment[1] += r[2] * f[0] - r[0] * f[2];
            res.moment[2] += r[0] * f[1] - r[1] * f[0];
            if st.pressure_pa > 0.0 {
                res.touching += 1;
                res.sliding += usize::from(st.sliding);
                let t = &st.traction_pa;
                traction += a * (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt();
                pressure += a * st.pressure_pa;
            }
            self.friction_dissipated_j += st.dissipated_j;
        }
        if pressure > 0.0 {
            res.traction_over_pressure = traction / pressure;
        }
        self.last = res;
    }

    /// Move the road over a step of `dt` (s): its horizontal velocity, and the servo's
    /// vertical one from the last step's load. Returns the displacement increment, m.
    pub fn advance(&mut self, dt: f64) -> [f64; 3] {
        self.road_vz = match self.servo {
            Some(s) => (s.load_n - self.last.force[2]) / s.damping_n_s_m,
            None => 0.0,
        };
        let dw = [
            self.road_velocity[0] * dt,
            self.road_velocity[1] * dt,
            self.road_vz * dt,
        ];
        for k in 0..3 {
            self.w[k] += dw[k];
        }
        dw
    }

    /// Penalty and stick energy held now, J.
    pub fn stored_j(&self) -> f64 {
        self.state.iter().map(|s| s.stored_j).sum()
    }
}

#[inline]
fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
