//! The time history of a transient run (`history.csv`) and its averages over the window on
//! the texture.
//!
//! Forces and moments are the road's on the tire about the wheel centre (the steady state's
//! axes and signs: Fx > 0 traction, Fz > 0 the load); mu_x = Fx / Fz and mu_y = Fy / Fz, with
//! mu_x split into mu_hysteretic = (sum A p n)_x / Fz, the horizontal part of the contact
//! pressure on the inclined texture, and mu_interface = (-sum A t)_x / Fz, the tangential
//! Coulomb tractions. Window averages are ratios of the mean forces (mean Fx / mean Fz); the
//! standard deviations are those of the per-sample ratios.

use roadgrip_mechanics::explicit::Energies;
use roadgrip_state::table::Table;

/// One sample of the run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    pub t_s: f64,
    /// Road travelled under the axle, m.
    pub x_m: f64,
    pub force_n: [f64; 3],
    pub moment_nm: [f64; 3],
    /// x part of the pressure resultant and of the traction resultant, N.
    pub hysteretic_n: f64,
    pub interface_n: f64,
    /// Axle torque the rim's drive applies, N m (about +y).
    pub axle_torque_nm: f64,
    pub energy: Energies,
    pub energy_error: f64,
    /// Height of the road (the load servo's), m.
    pub road_z_m: f64,
    /// Contact nodes touching the road, and of them those sliding.
    pub touching: usize,
    pub sliding: usize,
    /// sum A |t| / sum A p over the touching nodes (mu when all slide).
    pub traction_over_pressure: f64,
}

/// The samples of a run.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Record {
    pub samples: Vec<Sample>,
}

/// Window averages.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Averages {
    pub force_n: [f64; 3],
    pub moment_nm: [f64; 3],
    pub axle_torque_nm: f64,
    /// mean and standard deviation
    pub mu_x: [f64; 2],
    pub mu_y: [f64; 2],
    pub mu_hysteretic: f64,
    pub mu_interface: f64,
    pub samples: usize,
}

impl Record {
    /// `history.csv`.
    pub fn table(&self) -> Table {
        let mut t = Table::new(&[
            "t_s",
            "x_m",
            "fx_n",
            "fy_n",
            "fz_n",
            "mx_nm",
            "my_nm",
            "mz_nm",
            "mu_x",
            "mu_y",
            "mu_hysteretic",
            "mu_interface",
            "axle_torque_nm",
            "kinetic_j",
            "internal_j",
            "viscous_j",
            "friction_j",
            "contact_j",
            "hourglass_j",
            "external_j",
            "energy_error",
            "road_z_m",
            "contact_nodes",
            "sliding_nodes",
            "traction_over_pressure",
        ]);
        for s in &self.samples {
            let fz = s.force_n[2];
            let e = &s.energy;
            t.push(&[
                s.t_s,
                s.x_m,
                s.force_n[0],
                s.force_n[1],
                s.force_n[2],
                s.moment_nm[0],
                s.moment_nm[1],
                s.moment_nm[2],
                s.force_n[0] / fz,
                s.force_n[1] / fz,
                s.hysteretic_n / fz,
                s.interface_n / fz,
                s.axle_torque_nm,
                e.kinetic,
                e.internal,
                e.viscous,
                e.friction,
                e.contact,
                e.hourglass,
                e.external,
                s.energy_error,
                s.road_z_m,
                s.touching as f64,
                s.sliding as f64,
                s.traction_over_pressure,
            ]);
        }
        t
    }

    /// Averages over samples with t in [t0, t1] (s).
    pub fn averages(&self, t0: f64, t1: f64) -> Averages {
        let w: Vec<&Sample> = self
            .samples
            .iter()
            .filter(|s| s.t_s >= t0 && s.t_s <= t1)
            .collect();
        let n = w.len();
        if n == 0 {
            // the run never reached the window: no figure, rather than a zero one
            let nan = f64::NAN;
            return Averages {
                force_n: [nan; 3],
                moment_nm: [nan; 3],
                axle_torque_nm: nan,
                mu_x: [nan; 2],
                mu_y: [nan; 2],
                mu_hysteretic: nan,
                mu_interface: nan,
                samples: 0,
            };
        }
        let mean = |f: &dyn Fn(&Sample) -> f64| w.iter().map(|s| f(s)).sum::<f64>() / n as f64;
        let std = |f: &dyn Fn(&Sample) -> f64| {
            let m = mean(f);
            (w.iter().map(|s| (f(s) - m).powi(2)).sum::<f64>() / n as f64).sqrt()
        };
        let force: [f64; 3] = std::array::from_fn(|k| mean(&|s| s.force_n[k]));
        let fz = force[2];
        Averages {
            force_n: force,
            moment_nm: std::array::from_fn(|k| mean(&|s| s.moment_nm[k])),
            axle_torque_nm: mean(&|s| s.axle_torque_nm),
            mu_x: [force[0] / fz, std(&|s| s.force_n[0] / s.force_n[2])],
            mu_y: [force[1] / fz, std(&|s| s.force_n[1] / s.force_n[2])],
            mu_hysteretic: mean(&|s| s.hysteretic_n) / fz,
            mu_interface: mean(&|s| s.interface_n) / fz,
            samples: n,
        }
    }
}
