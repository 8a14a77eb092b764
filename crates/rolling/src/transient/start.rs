//! The explicit tire's start from a steady-rolling state (thesis 4.2.1.2: the steady-state
//! transport solution imported into the explicit run): the deformed positions as they are, the
//! material velocities and the rubber's history at every element centre, both of the steady
//! flow through the mesh.
//!
//! Velocities: in steady rolling the material at section angle theta of a ring is at the
//! deformed position X(theta) and flows towards decreasing theta at the spin omega, so
//! v = -omega dX/dtheta, the derivative by the three-point rule on the ring's uneven spacing:
//! with the upstream node at theta + a and the downstream one at theta - b,
//! dX/dtheta = (b^2 (X_up - X) + a^2 (X - X_down)) / (a b (a + b)).
//!
//! History: along each ring of elements in flow order the centre's history follows the
//! rubber's recursion over dt_j = dphi_j / omega, carried into each element's frame by the
//! rotation about the axle (as [`crate::transport`] does for the Gauss points of the steady
//! solver); the ring is closed, so the periodic history is the first sweep's value over
//! 1 - exp(-T_rev / tau_k) per branch, and a second sweep from it gives every centre's.

use crate::points::rotate_about_axle;
use crate::streamline::{flow_angle, section_angle, Streamlines};
use roadgrip_fem::material::sym::right_gram;
use roadgrip_fem::material::Viscoelastic;
use roadgrip_mechanics::explicit::Solids;

/// v = -omega dX/dtheta at every node of the deformed positions `x` (m), m/s.
pub fn ring_velocities(x: &[[f64; 3]], rings: &Streamlines, omega: f64) -> Vec<[f64; 3]> {
    let n = x.len();
    let mut down = vec![0u32; n];
    for (i, &u) in rings.node_upstream.iter().enumerate() {
        down[u as usize] = i as u32;
    }
    (0..n)
        .map(|i| {
            let up = rings.node_upstream[i] as usize;
            let dn = down[i] as usize;
            let a = rings.node_dtheta[i];
            let b = rings.node_dtheta[dn];
            std::array::from_fn(|c| {
                let d = (b * b * (x[up][c] - x[i][c]) + a * a * (x[i][c] - x[dn][c]))
                    / (a * b * (a + b));
                -omega * d
            })
        })
        .collect()
}

/// The periodic history of every element centre of `solids` (reference `reference`, deformed
/// `x`) rolling at `omega` with the shift factor `a_t[e]` of each element: what
/// [`Solids::history_mut`] takes (the law's layout, element after element).
pub fn centre_history(
    law: &Viscoelastic,
    a_t: &[f64],
    omega: f64,
    solids: &Solids<'_>,
    reference: &[[f64; 3]],
    x: &[[f64; 3]],
    rings: &Streamlines,
) -> Vec<f64> {
    let hl = law.history_len();
    let mut out = vec![0.0; hl * solids.len()];
    let centre_angle = |e: usize| {
        let ids = &solids.slots[e];
        let mut c = [0.0; 3];
        for &n in ids {
            for k in 0..3 {
                c[k] += reference[n as usize][k] / 8.0;
            }
        }
        section_angle(&c)
    };
    let glassy = |e: usize| {
        let xe = solids.slots[e].map(|n| x[n as usize]);
        let f = solids.geometry[e].deformation(&xe);
        law.glassy_isochoric(&f, &right_gram(&f)).0
    };
    let (mut prev, mut next) = (vec![0.0; hl], vec![0.0; hl]);
    for k in 0..rings.n_element_rings() {
        let ring = rings.element_ring(k);
        let m = ring.len();
        let theta: Vec<f64> = ring.iter().map(|&e| centre_angle(e as usize)).collect();
        let s0: Vec<_> = ring.iter().map(|&e| glassy(e as usize)).collect();
        let dphi: Vec<f64> = (0..m)
            .map(|j| flow_angle(theta[(j + m - 1) % m], theta[j]))
            .collect();
        let a = a_t[ring[0] as usize];
        let sweep = |prev: &mut Vec<f64>, next: &mut Vec<f64>, out: Option<&mut [f64]>| {
            let mut out = out;
            for j in 0..m {
                rotate_about_axle(prev, dphi[j]);
                let step = law.step_shifted(dphi[j] / omega, a);
                step.advance(&s0[j], prev, next);
                if let Some(o) = out.as_deref_mut() {
                    let e = ring[j] as usize;
                    o[e * hl..(e + 1) * hl].copy_from_slice(next);
                }
                std::mem::swap(prev, next);
            }
        };
        // first sweep from unloaded branches at the last element
        prev.iter_mut().for_each(|v| *v = 0.0);
        prev[..6].copy_from_slice(&s0[m - 1]);
        sweep(&mut prev, &mut next, None);
        let t_rev = std::f64::consts::TAU / omega;
        for b in 0..law.terms() {
            let loss = -(-t_rev / (a * law.relaxation_time_s(b))).exp_m1();
            for v in &mut prev[6 * (b + 1)..6 * (b + 2)] {
                *v /= loss;
            }
        }
        sweep(&mut prev, &mut next, Some(&mut out));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn test_ring_velocities_of_a_rigidly_turning_ring_are_omega_cross_r() {
        // a ring of 24 nodes at r = 0.3 m on uneven angles (spacing 0.22-0.30 rad): the
        // three-point rule is second order, its error a b / 6 of omega r (1.5 % here)
        let angles: Vec<f64> = (0..24)
            .map(|i| std::f64::consts::TAU * i as f64 / 24.0 + 0.03 * (i as f64).sin())
            .collect();
        let r = 0.3;
        let x: Vec<[f64; 3]> = angles
            .iter()
            .map(|&t| [r * t.sin(), 0.0, -r * t.cos()])
            .collect();
        let rings = Streamlines::new(&x, std::iter::empty::<&[u32]>()).unwrap();
        let omega = 50.0;
        let v = ring_velocities(&x, &rings, omega);
        for (i, &t) in angles.iter().enumerate() {
            // the bottom moves backwards: v = -omega r (cos t, 0, sin t)
            let exact = [-omega * r * t.cos(), 0.0, -omega * r * t.sin()];
            for c in 0..3 {
                assert!(
                    (v[i][c] - exact[c]).abs() < 0.02 * omega * r,
                    "node {i}: {:?} vs {exact:?}",
                    v[i]
                );
            }
        }
    }
}
