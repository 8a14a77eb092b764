//! The operating point as the solver drives it: road velocity, spin, wheel load, pressure and
//! friction (see the crate's conventions).

/// How the tire is driven at one operating point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Drive {
    /// Speed of the axle over the road, m/s (> 0).
    pub speed_m_s: f64,
    /// Spin about +y, rad/s (> 0: rolling forward).
    pub omega_rad_s: f64,
    /// Slip angle: the road moves at -V (cos alpha, sin alpha, 0) past the axle, rad.
    pub slip_angle_rad: f64,
    /// Upward force on the road (the wheel load), N.
    pub load_n: f64,
    /// Inflation pressure, Pa.
    pub pressure_pa: f64,
    /// Interface friction coefficient.
    pub mu: f64,
    /// Tangential (stick) penalty per unit area, Pa/m.
    pub stick_stiffness_pa_m: f64,
}

impl Drive {
    /// Velocity of the road in the axle frame (x, y), m/s.
    pub fn road_velocity(&self) -> [f64; 2] {
        let (s, c) = self.slip_angle_rad.sin_cos();
        [-self.speed_m_s * c, -self.speed_m_s * s]
    }

    /// Time a material point takes to turn through `dphi` rad, s.
    pub fn time_for(&self, dphi: f64) -> f64 {
        dphi / self.omega_rad_s
    }
}
