//! Prescribed motions of node sets in the explicit solver: a set is held, moved rigidly (the
//! rim: translation plus spin about an axis parallel to y) or shaken harmonically; the solver
//! places the set's prescribed components at x(t) every step and reports the force it took.
//!
//! Rigid motion about the centre c0 at time t: x(t) = c0 + v t + R_y(omega t) (x_start - c0),
//! R_y(phi) = [[cos phi, 0, sin phi], [0, 1, 0], [-sin phi, 0, cos phi]], so omega > 0 moves
//! the bottom of a wheel (z < c0_z) towards -x: the spin of a tire rolling forward along +x
//! (the rolling crate's convention).

/// How a set moves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Motion {
    /// Held where it starts.
    Fixed,
    /// Translation at `velocity` (m/s) and spin `omega_y` (rad/s) about the line through
    /// `centre` (m, at t = 0) parallel to y.
    Rigid {
        centre: [f64; 3],
        velocity: [f64; 3],
        omega_y: f64,
    },
    /// x_start + amplitude sin(omega t) (m, rad/s).
    Harmonic { amplitude: [f64; 3], omega: f64 },
}

impl Motion {
    /// Position at time `t` (s) of the point that starts at `start`.
    #[inline]
    pub fn position(&self, start: &[f64; 3], t: f64) -> [f64; 3] {
        match *self {
            Motion::Fixed => *start,
            Motion::Rigid {
                centre,
                velocity,
                omega_y,
            } => {
                let (s, c) = (omega_y * t).sin_cos();
                let d = [
                    start[0] - centre[0],
                    start[1] - centre[1],
                    start[2] - centre[2],
                ];
                [
                    centre[0] + velocity[0] * t + c * d[0] + s * d[2],
                    centre[1] + velocity[1] * t + d[1],
                    centre[2] + velocity[2] * t - s * d[0] + c * d[2],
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
    fn test_rigid_spin_moves_the_bottom_backwards() {
        let m = Motion::Rigid {
            centre: [0.0; 3],
            velocity: [0.0; 3],
            omega_y: 10.0,
        };
        let p = m.position(&[0.0, 0.0, -0.3], 1e-3);
        assert!(p[0] < 0.0 && (p[0] + 0.3 * (0.01f64).sin()).abs() < 1e-15);
        // the distance to the axis is kept
        assert!((p[0].hypot(p[2]) - 0.3).abs() < 1e-15);
    }
}
