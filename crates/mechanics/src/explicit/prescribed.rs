//! Prescribed motions of node sets in the explicit solver: a set is held, spun about an axis
//! parallel to y (the rim) or shaken harmonically; the solver places the set's prescribed
//! components at x(t) every step and reports the force it took.
//!
//! Spin about the centre c at time t: x(t) = c + R_y(phi(t)) (x_start - c),
//! R_y(phi) = [[cos phi, 0, sin phi], [0, 1, 0], [-sin phi, 0, cos phi]], so a spin > 0 moves
//! the bottom of a wheel (z < c_z) towards -x: a tire rolling forward along +x (the rolling
//! crate's convention). The spin goes linearly from omega_0 to omega_1 over the ramp T and
//! stays there: phi = omega_0 t + (omega_1 - omega_0) t^2 / (2 T) for t <= T, and
//! omega_0 t + (omega_1 - omega_0) (t - T/2) after.

/// How a set moves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Motion {
    /// Held where it starts.
    Fixed,
    /// Spin about the line through `centre` (m) parallel to y, from `omega_start` to
    /// `omega_end` (rad/s) over `ramp_s` (s; 0: at once).
    Spin {
        centre: [f64; 3],
        omega_start: f64,
        omega_end: f64,
        ramp_s: f64,
    },
    /// x_start + amplitude sin(omega t) (m, rad/s).
    Harmonic { amplitude: [f64; 3], omega: f64 },
}

impl Motion {
    /// The angle turned by a spin at time `t`, rad (0 for the other motions).
    pub fn spin_angle(&self, t: f64) -> f64 {
        match *self {
            Motion::Spin {
                omega_start,
                omega_end,
                ramp_s,
                ..
            } => {
                let dw = omega_end - omega_start;
                if t <= 0.0 || ramp_s <= 0.0 {
                    omega_end * t.max(0.0) + omega_start * t.min(0.0)
                } else if t < ramp_s {
                    omega_start * t + dw * t * t / (2.0 * ramp_s)
                } else {
                    omega_start * t + dw * (t - 0.5 * ramp_s)
                }
            }
            _ => 0.0,
        }
    }

    /// Position at time `t` (s) of the point that starts at `start`.
    #[inline]
    pub fn position(&self, start: &[f64; 3], t: f64) -> [f64; 3] {
        match *self {
            Motion::Fixed => *start,
            Motion::Spin { centre, .. } => {
                let (s, c) = self.spin_angle(t).sin_cos();
                let d = [
                    start[0] - centre[0],
                    start[1] - centre[1],
                    start[2] - centre[2],
                ];
                [
                    centre[0] + c * d[0] + s * d[2],
                    start[1],
                    centre[2] - s * d[0] + c * d[2],
                ]
            }
            Motion::Harmonic { amplitude, omega } => {
                let s = (omega * t).sin();
                std::array::from_fn(|i| start[i] + amplitude[i] * s)
            }
        }
    }
}

/// A node set whose `components` follow `motion`.
#[derive(Debug, Clone, PartialEq)]
pub struct Prescribed {
    pub nodes: Vec<u32>,
    /// Which of x, y, z are prescribed (the others are free).
    pub components: [bool; 3],
    pub motion: Motion,
}

impl Prescribed {
    /// Every component of `nodes` follows `motion`.
    pub fn all(nodes: Vec<u32>, motion: Motion) -> Self {
        Prescribed {
            nodes,
            components: [true; 3],
            motion,
        }
    }
}

/// Per node of `n`: bit c set if component c is prescribed by one of `sets`, and the index of
/// the (last) set that prescribes it.
pub fn fixed_components(n: usize, sets: &[Prescribed]) -> (Vec<u8>, Vec<u16>) {
    let mut mask = vec![0u8; n];
    let mut set = vec![0u16; n];
    for (k, p) in sets.iter().enumerate() {
        for &i in &p.nodes {
            for c in 0..3 {
                if p.components[c] {
                    mask[i as usize] |= 1 << c;
                }
            }
            set[i as usize] = k as u16;
        }
    }
    (mask, set)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn test_spin_moves_the_bottom_backwards_and_ramps_its_rate() {
        let m = Motion::Spin {
            centre: [0.0; 3],
            omega_start: 10.0,
            omega_end: 10.0,
            ramp_s: 0.0,
        };
        let p = m.position(&[0.0, 0.0, -0.3], 1e-3);
        assert!(p[0] < 0.0 && (p[0] + 0.3 * (0.01f64).sin()).abs() < 1e-15);
        // the distance to the axis is kept
        assert!((p[0].hypot(p[2]) - 0.3).abs() < 1e-15);
        // from 10 to 20 rad/s over 1 s: 15 rad turned at 1 s, 35 at 2 s, rate continuous
        let r = Motion::Spin {
            centre: [0.0; 3],
            omega_start: 10.0,
            omega_end: 20.0,
            ramp_s: 1.0,
        };
        assert!((r.spin_angle(1.0) - 15.0).abs() < 1e-12);
        assert!((r.spin_angle(2.0) - 35.0).abs() < 1e-12);
        let h = 1e-6;
        let rate = |t: f64| (r.spin_angle(t + h) - r.spin_angle(t - h)) / (2.0 * h);
        assert!((rate(0.5) - 15.0).abs() < 1e-6 && (rate(1.5) - 20.0).abs() < 1e-6);
    }
}
