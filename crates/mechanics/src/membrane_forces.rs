//! Cord forces of the rebar membranes of a [`Model`] at a displacement, for post-processing
//! and checks.
//!
//! The cord force per unit width of a membrane is N = (E A / s) E_ff, with the
//! Green-Lagrange strain E_ff = (|F a0|^2 - 1) / 2 along the reference cord direction a0,
//! averaged over the membrane's reference area (the value [`fibre_membrane`] returns), N/m.
//! Positive in tension.

use crate::model::Model;
use rayon::prelude::*;
use roadgrip_fem::solid::{fibre_direction, fibre_membrane};

/// Cord force statistics of one rebar layer, N/m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LayerCordForces {
    /// Membranes of the layer.
    pub count: usize,
    /// Mean over the layer's membranes (each counted once), N/m.
    pub mean_n_per_m: f64,
    /// Most compressed (or least stretched) membrane, N/m.
    pub min_n_per_m: f64,
    /// Most stretched membrane, N/m.
    pub max_n_per_m: f64,
}

/// The cord force per unit width (N/m) of every membrane of `model` (in the order of
/// `model.membranes`) at the nodal displacements `u` (3 per node, m).
pub fn membrane_cord_forces(model: &Model, u: &[f64]) -> Vec<f64> {
    assert!(
        u.len() >= 3 * model.nodes.len(),
        "{} displacements for {} nodes",
        u.len(),
        model.nodes.len()
    );
    let reference = model.fibre_reference;
    model
        .membranes
        .par_iter()
        .map(|mb| {
            let x0: [[f64; 3]; 4] = std::array::from_fn(|a| model.nodes[mb.nodes[a] as usize]);
            let x: [[f64; 3]; 4] = std::array::from_fn(|a| {
                let d = 3 * mb.nodes[a] as usize;
                std::array::from_fn(|i| x0[a][i] + u[d + i])
            });
            let direction = |p: &[f64; 3], g1: &[f64; 3], g2: &[f64; 3]| {
                fibre_direction(g1, g2, &reference.at(p), mb.angle_rad)
            };
            let mut f = [0.0; 12];
            fibre_membrane(
                &model.layers[mb.layer],
                &x0,
                &x,
                direction,
                &mut f,
                None,
                false,
            )
        })
        .collect()
}

/// The cord forces of `model` at `u` gathered per layer (in the order of `model.layers`); a
/// layer without membranes has `count` 0 and NaN statistics.
pub fn layer_cord_forces(model: &Model, u: &[f64]) -> Vec<LayerCordForces> {
    let mut out = vec![
        LayerCordForces {
            count: 0,
            mean_n_per_m: 0.0,
            min_n_per_m: f64::INFINITY,
            max_n_per_m: f64::NEG_INFINITY,
        };
        model.layers.len()
    ];
    for (mb, n) in model.membranes.iter().zip(membrane_cord_forces(model, u)) {
        let l = &mut out[mb.layer];
        l.count += 1;
        l.mean_n_per_m += n;
        l.min_n_per_m = l.min_n_per_m.min(n);
        l.max_n_per_m = l.max_n_per_m.max(n);
    }
    for l in &mut out {
        if l.count == 0 {
            *l = LayerCordForces {
                count: 0,
                mean_n_per_m: f64::NAN,
                min_n_per_m: f64::NAN,
                max_n_per_m: f64::NAN,
            };
        } else {
            l.mean_n_per_m /= l.count as f64;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{FibreReference, Membrane};
    use roadgrip_fem::solid::{FibreLayer, NeoHooke};

    /// Two square membranes, cords along x (layer 0) and at 90 deg to x (layer 1), stretched
    /// by lambda along x: N = E A / s (lambda^2 - 1) / 2 across x, 0 across the cords along y.
    #[test]
    fn test_uniform_stretch_along_the_cords_gives_ea_over_s_times_green_lagrange_strain() {
        let nodes = vec![
            [0.0, 0.0, 0.0],
            [0.2, 0.0, 0.0],
            [0.2, 0.1, 0.0],
            [0.0, 0.1, 0.0],
        ];
        let mut m = Model::new(nodes, vec![], NeoHooke::from_g_nu(1e6, 0.45));
        m.fibre_reference = FibreReference::Fixed([1.0, 0.0, 0.0]);
        let layer = FibreLayer {
            youngs_pa: 2.0e11,
            area_m2: 0.2e-6,
            spacing_m: 1.0e-3,
        };
        m.layers = vec![layer, layer];
        m.membranes = vec![
            Membrane {
                nodes: [0, 1, 2, 3],
                layer: 0,
                angle_rad: 0.0,
            },
            Membrane {
                nodes: [0, 1, 2, 3],
                layer: 1,
                angle_rad: std::f64::consts::FRAC_PI_2,
            },
        ];
        let lambda = 1.004;
        let u: Vec<f64> = m
            .nodes
            .iter()
            .flat_map(|p| [(lambda - 1.0) * p[0], 0.0, 0.0])
            .collect();
        let expect = layer.stiffness() * (lambda * lambda - 1.0) / 2.0;
        let n = membrane_cord_forces(&m, &u);
        assert!(
            (n[0] - expect).abs() < 1e-9 * expect,
            "{} vs {expect}",
            n[0]
        );
        assert!(
            n[1].abs() < 1e-9 * expect,
            "cords across the stretch: {}",
            n[1]
        );
        let per_layer = layer_cord_forces(&m, &u);
        assert_eq!(per_layer[0].count, 1);
        assert!((per_layer[0].mean_n_per_m - expect).abs() < 1e-9 * expect);
        assert_eq!(per_layer[0].min_n_per_m, per_layer[0].max_n_per_m);
    }
}
