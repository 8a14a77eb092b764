//! The stable time step of the central-difference scheme, dt <= 2 / omega_max, with omega_max^2
//! the largest eigenvalue of M^-1 K, bounded by Gershgorin's discs of M^-1 K row by row:
//!
//! omega_max^2 <= max_i sum_j |K_ij| / m_i   (i over the free components),
//!
//! K the linear stiffness of the model: the one-point rubber elements at their reference state
//! with the instantaneous (glassy) Lame constants and their hourglass stiffness
//! ([`super::point_element::PointGeometry::stiffness_row_sums`]), the cords' tangent at the
//! configuration the run starts from (their prestress from the inflation included), and the
//! contact's normal and stick penalties times each node's area. The bound is above the true
//! omega_max, so dt = safety x 2 / sqrt(bound) with safety < 1 leaves room for the stiffening
//! of the rubber under strain.

use super::solids::Solids;
use crate::model::{FibreReference, Membrane};
use roadgrip_fem::solid::{fibre_direction, fibre_membrane, FibreLayer};

/// The stable step and where it comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StableStep {
    /// The step with the safety factor applied, s.
    pub dt_s: f64,
    /// 2 / sqrt(bound) before the safety factor, s.
    pub critical_s: f64,
    /// The node whose row gives the bound.
    pub node: usize,
}

/// What the bound reads besides the rubber.
pub struct StepInputs<'a> {
    /// Current positions (the cords' tangent is taken there), m.
    pub x: &'a [[f64; 3]],
    /// Reference positions, m.
    pub reference: &'a [[f64; 3]],
    pub membranes: &'a [Membrane],
    pub layers: &'a [FibreLayer],
    pub fibre_reference: FibreReference,
    /// Contact nodes, their areas (m^2) and the normal plus stick penalty (Pa/m).
    pub contact: Option<(&'a [u32], &'a [f64], f64)>,
    pub mass: &'a [f64],
    /// Per node: bit c set if component c is prescribed.
    pub fixed_mask: &'a [u8],
}

/// A free component with no mass: the scheme cannot move it.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("node {0} has no mass but free components: an explicit step cannot move it")]
pub struct Massless(pub usize);

/// The stable step of `solids` (Lame constants `lambda`, `mu` in Pa) and `inp`, with `safety`.
pub fn stable_step(
    solids: &Solids<'_>,
    lambda: f64,
    mu: f64,
    inp: &StepInputs<'_>,
    safety: f64,
) -> Result<StableStep, Massless> {
    let n = inp.reference.len();
    let mut rows = vec![[0.0f64; 3]; n];
    for (e, ids) in solids.slots.iter().enumerate() {
        let r = solids.geometry[e].stiffness_row_sums(lambda, mu, solids.k_hg[e]);
        for (a, &id) in ids.iter().enumerate() {
            for c in 0..3 {
                rows[id as usize][c] += r[a][c];
            }
        }
    }
    let mut k = vec![0.0; 144];
    let mut f = vec![0.0; 12];
    for m in inp.membranes {
        let x0 = m.nodes.map(|i| inp.reference[i as usize]);
        let x = m.nodes.map(|i| inp.x[i as usize]);
        let refd = inp.fibre_reference;
        let dir = |p: &[f64; 3], g1: &[f64; 3], g2: &[f64; 3]| {
            fibre_direction(g1, g2, &refd.at(p), m.angle_rad)
        };
        fibre_membrane(
            &inp.layers[m.layer],
            &x0,
            &x,
            dir,
            &mut f,
            Some(&mut k),
            false,
        );
        for (a, &id) in m.nodes.iter().enumerate() {
            for c in 0..3 {
                let row = &k[(3 * a + c) * 12..(3 * a + c + 1) * 12];
                rows[id as usize][c] += row.iter().map(|v| v.abs()).sum::<f64>();
            }
        }
    }
    if let Some((nodes, areas, penalty)) = inp.contact {
        for (&i, &a) in nodes.iter().zip(areas) {
            for c in 0..3 {
                rows[i as usize][c] += penalty * a;
            }
        }
    }
    let mut worst = (0.0f64, 0usize);
    for (i, r) in rows.iter().enumerate() {
        for (c, &rc) in r.iter().enumerate() {
            if inp.fixed_mask[i] & (1 << c) != 0 || rc == 0.0 {
                continue;
            }
            if inp.mass[i] <= 0.0 {
                return Err(Massless(i));
            }
            let w2 = rc / inp.mass[i];
            if w2 > worst.0 {
                worst = (w2, i);
            }
        }
    }
    let critical_s = if worst.0 > 0.0 {
        2.0 / worst.0.sqrt()
    } else {
        f64::INFINITY
    };
    Ok(StableStep {
        dt_s: safety * critical_s,
        critical_s,
        node: worst.1,
    })
}
