//! `tire-roll transient`: the tire rolling over a pavement texture in time (thesis 4.2.1.2),
//! by the explicit solver of `roadgrip_mechanics::explicit`, started from a steady-rolling
//! state on the smooth road.
//!
//! The run (see [`course`]): the tire from the steady state ([`start`]: positions, material
//! velocities, the rubber's history) rolls on the smooth road while the rim's spin goes to the
//! run's slip ratio, then over the texture laid in the road, until its patch has left it; the
//! wheel load is held by a servo on the road's height (`roadgrip_mechanics::explicit::
//! road_contact`). The axle frame translates with the wheel and does not turn: the road moves
//! past at -V (cos alpha, sin alpha), the rim turns at omega = (1 - kappa) V / R_e about +y
//! (R_e the steady state's free-rolling radius), and the mesh turns with the material.
//!
//! Reading order: [`course`], [`remesh`], [`start`], [`record`], [`run`] (the stage),
//! [`output`].

pub mod course;
pub mod output;
pub mod record;
pub mod remesh;
pub mod run;
pub mod start;

use crate::stage::{Error, DEFAULT_STICK_STIFFNESS_PA_M};
use std::path::PathBuf;

/// Everything a transient run needs (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    /// The steady-rolling state to start from (`rolling.ron` of `tire-roll steady`).
    pub from: PathBuf,
    /// The pavement texture (`surface.ron` of `pave-surface`); `None`: the smooth road (the
    /// cross-check of the explicit solver against the steady one).
    pub surface: Option<PathBuf>,
    /// Slip ratio kappa in [0, 1] (1: locked wheel).
    pub slip_ratio: f64,
    pub slip_angle_deg: f64,
    /// Interface friction coefficient (`None`: the steady state's).
    pub mu: Option<f64>,
    /// Length of the textured stretch, m.
    pub length_m: f64,
    /// Smooth road rolled before the texture, m.
    pub settle_m: f64,
    /// Tangential stick penalty, Pa/m.
    pub stick_stiffness_pa_m: f64,
    /// Hourglass coefficient c_hg (-).
    pub hourglass: f64,
    /// Time step over the stable bound (-).
    pub safety: f64,
    /// Time constant of the load servo, s.
    pub servo_time_s: f64,
    /// The run stops (failed) when |energy error| exceeds this.
    pub max_energy_error: f64,
    /// VTU frames written over the window on the texture.
    pub frames: usize,
    /// Roll the steady state's mesh as it is (`false`: revolve it again, fine over the arc
    /// the run turns through, [`remesh`]).
    pub steady_mesh: bool,
    pub quiet: bool,
    pub plots: bool,
}

impl Config {
    /// A run at slip ratio `slip_ratio` over `length_m` of `surface` (`None`: smooth road)
    /// from the state `from`.
    pub fn new(from: PathBuf, surface: Option<PathBuf>, slip_ratio: f64, length_m: f64) -> Self {
        Config {
            from,
            surface,
            slip_ratio,
            slip_angle_deg: 0.0,
            mu: None,
            length_m,
            settle_m: 0.05,
            stick_stiffness_pa_m: DEFAULT_STICK_STIFFNESS_PA_M,
            hourglass: 0.05,
            safety: 0.9,
            servo_time_s: 2.0e-3,
            max_energy_error: 0.05,
            frames: 6,
            steady_mesh: false,
            quiet: false,
            plots: true,
        }
    }

    /// Refuse impossible inputs before any work.
    pub fn validate(&self) -> Result<(), Error> {
        let bad = |field: &str, msg: String| Err(Error::Input(format!("{field}: {msg}")));
        if !(0.0..=1.0).contains(&self.slip_ratio) {
            return bad(
                "--slip-ratio",
                format!(
                    "{}: a slip ratio lies in [0, 1] (0 free rolling, 1 a locked wheel)",
                    self.slip_ratio
                ),
            );
        }
        if self.slip_angle_deg.is_nan() || self.slip_angle_deg.abs() > 45.0 {
            return bad(
                "--slip-angle",
                format!(
                    "{} deg: a slip angle lies within +-45 deg",
                    self.slip_angle_deg
                ),
            );
        }
        if let Some(mu) = self.mu {
            if !(mu >= 0.0 && mu.is_finite()) {
                return bad(
                    "--mu",
                    format!("{mu}: the friction coefficient must be >= 0"),
                );
            }
        }
        let positive = |v: f64| v > 0.0 && v.is_finite();
        if !positive(self.length_m) || self.length_m > 10.0 {
            return bad(
                "--length",
                format!(
                    "{} m: the textured stretch must be longer than 0 and at most 10 m",
                    self.length_m
                ),
            );
        }
        if !(self.settle_m >= 0.0 && self.settle_m.is_finite()) {
            return bad("--settle", format!("{} m: must be >= 0", self.settle_m));
        }
        if !positive(self.stick_stiffness_pa_m) {
            return bad("--stick-stiffness", "must be > 0 Pa/m".into());
        }
        if !(self.hourglass > 0.0 && self.hourglass <= 0.5) {
            return bad(
                "--hourglass",
                format!(
                    "{}: the hourglass coefficient lies in (0, 0.5]",
                    self.hourglass
                ),
            );
        }
        if !(self.safety > 0.0 && self.safety < 1.0) {
            return bad(
                "--safety",
                format!(
                    "{}: the step is a fraction in (0, 1) of the stable one",
                    self.safety
                ),
            );
        }
        if !positive(self.servo_time_s) {
            return bad("--servo-time", "must be > 0 s".into());
        }
        if !positive(self.max_energy_error) {
            return bad("--max-energy-error", "must be > 0".into());
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn refused(change: impl FnOnce(&mut Config), field: &str) {
        let mut cfg = Config::new("r.ron".into(), Some("s.ron".into()), 0.2, 0.2);
        change(&mut cfg);
        match cfg.validate() {
            Err(Error::Input(m)) => assert!(m.starts_with(field), "{m}"),
            other => panic!("{field}: expected a refusal, got {other:?}"),
        }
    }

    #[test]
    fn test_impossible_transient_runs_are_refused_before_any_work() {
        assert!(Config::new("r.ron".into(), None, 1.0, 0.2)
            .validate()
            .is_ok());
        refused(|c| c.slip_ratio = 1.2, "--slip-ratio");
        refused(|c| c.slip_ratio = -0.1, "--slip-ratio");
        refused(|c| c.slip_angle_deg = 60.0, "--slip-angle");
        refused(|c| c.mu = Some(-1.0), "--mu");
        refused(|c| c.length_m = 0.0, "--length");
        refused(|c| c.settle_m = -0.01, "--settle");
        refused(|c| c.hourglass = 0.0, "--hourglass");
        refused(|c| c.safety = 1.0, "--safety");
        refused(|c| c.servo_time_s = 0.0, "--servo-time");
        refused(|c| c.max_energy_error = 0.0, "--max-energy-error");
    }
}
