//! One explicit step: its size from the CFL limits, its phases in order (momentum,
//! extrapolation, advection, pressure) with their wall times, and the checks that it stayed
//! stable.

use super::Fluid;
use crate::Error;

impl Fluid {
    /// The time step the CFL limits allow now, s.
    pub fn stable_dt(&self) -> f64 {
        self.dt_for_speed(self.max_speed())
    }

    /// The CFL step for the largest face speed `vmax` (m/s), s.
    fn dt_for_speed(&self, vmax: f64) -> f64 {
        let dx = self.grid.dx;
        let mut dt = self.params.cfl * dx / (self.params.sound_speed + vmax);
        if self.params.viscosity > 0.0 {
            dt = dt.min(dx * dx / (2.0 * self.grid.dim as f64 * self.params.viscosity));
        }
        dt
    }

    /// Advance by one stable step (or less, to land on `t_max`); returns dt.
    ///
    /// The whole step runs inside one rayon task, so its dozen parallel loops are forked from a
    /// pool thread (work stealing) instead of each being injected from the caller's thread
    /// (a futex wake and wait per loop, which cost a fifth of a small 2D run).
    pub fn step(&mut self, t_max: f64) -> Result<f64, Error> {
        rayon::scope(|_| self.step_in_pool(t_max))
    }

    fn step_in_pool(&mut self, t_max: f64) -> Result<f64, Error> {
        // the largest speed the previous step's extrapolation found (no pass over all faces)
        let vmax = self.speed.take().unwrap_or_else(|| self.max_speed());
        let mut dt = self.dt_for_speed(vmax);
        if self.time + dt > t_max {
            dt = (t_max - self.time).max(1e-300);
        }
        self.mark_planes();
        let t0 = std::time::Instant::now();
        self.momentum(dt);
        let t1 = std::time::Instant::now();
        let vmax = self.extrapolate();
        self.speed = Some(vmax);
        let t2 = std::time::Instant::now();
        let adv = vmax * dt / self.grid.dx;
        if !adv.is_finite() {
            return Err(Error::Unstable(format!(
                "non-finite velocity at t = {:.6} s (step {})",
                self.time, self.steps
            )));
        }
        if adv > 0.5 {
            return Err(Error::Unstable(format!(
                "advective CFL number {adv:.3} exceeds 0.5 at t = {:.6} s (step {}): the water sped up faster than the step allows; a higher sound speed shortens the step (dambreak: --sound-speed)",
                self.time, self.steps
            )));
        }
        self.advect(dt);
        let t3 = std::time::Instant::now();
        let finite = self.update_pressure();
        let t4 = std::time::Instant::now();
        for (acc, (a, b)) in self
            .phase_s
            .iter_mut()
            .zip([(t0, t1), (t1, t2), (t2, t3), (t3, t4)])
        {
            *acc += (b - a).as_secs_f64();
        }
        self.time += dt;
        self.steps += 1;
        if !finite {
            return Err(Error::Unstable(format!(
                "non-finite pressure at t = {:.6} s (step {})",
                self.time, self.steps
            )));
        }
        Ok(dt)
    }
}
