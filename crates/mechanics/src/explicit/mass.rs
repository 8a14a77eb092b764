//! The lumped (row-sum) mass of the rubber: m_a = sum_e int_Ve rho N_a dV, each element's
//! integral by its own Gauss rule (2x2x2 for the hexahedron, the six-point rule for the wedge),
//! kg. The row sum of the consistent mass matrix keeps the total mass and the first moments of
//! every element exactly.

use crate::model::Solid;
use roadgrip_fem::shape::{det_inv, jacobian, Hex8, Reference, Wedge6};

fn lump<E: Reference<N, 3>, const N: usize>(x0: &[[f64; 3]; N], rho: f64, out: &mut [f64; N]) {
    for (xi, w) in E::gauss() {
        let s = E::eval(xi);
        let (det, _) = det_inv(&jacobian(&s.dn, x0));
        for a in 0..N {
            out[a] += rho * s.n[a] * det * w;
        }
    }
}

/// Lumped nodal masses of `solids` with reference nodes `nodes` and density `rho` (kg/m^3).
pub fn lumped_mass(nodes: &[[f64; 3]], solids: &[Solid], rho: f64) -> Vec<f64> {
    let mut m = vec![0.0; nodes.len()];
    for s in solids {
        match s {
            Solid::Hex(h) => {
                let mut out = [0.0; 8];
                lump::<Hex8, 8>(&h.map(|n| nodes[n as usize]), rho, &mut out);
                for (a, &n) in h.iter().enumerate() {
                    m[n as usize] += out[a];
                }
            }
            Solid::Wedge(w) => {
                let mut out = [0.0; 6];
                lump::<Wedge6, 6>(&w.map(|n| nodes[n as usize]), rho, &mut out);
                for (a, &n) in w.iter().enumerate() {
                    m[n as usize] += out[a];
                }
            }
        }
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::meshgen::Grid;

    #[test]
    fn test_lumped_mass_sums_to_rho_v() {
        let g = Grid::block([4, 2, 3], [0.02, 0.01, 0.005]);
        let solids: Vec<Solid> = g.hexes.iter().map(|h| Solid::Hex(*h)).collect();
        let m = lumped_mass(&g.nodes, &solids, 1200.0);
        let total: f64 = m.iter().sum();
        assert!((total - 1200.0 * 1e-6).abs() < 1e-15, "{total}");
        // a corner node of a uniform grid carries 1/8 of its element
        let corner = 1200.0 * 1e-6 / 24.0 / 8.0;
        assert!((m[0] - corner).abs() < 1e-16, "{} vs {corner}", m[0]);
    }
}
