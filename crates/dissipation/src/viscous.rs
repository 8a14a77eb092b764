//! The dashpot heat of a steady-rolling state per cross-section cell of its mesh. In steady
//! rolling every ring of elements (a section cell revolved) is a streamline, and the energy its
//! Maxwell dashpots lose as the material goes once round (thesis eq. 4.36-4.39, formed by the
//! rolling stage) becomes heat at the rate
//!     Q_ring = E_ring / t_rev,  t_rev = 2 pi / omega    (W; thesis eq. 4.40).

use crate::stage::Error;
use roadgrip_state::rolling::Rolling;

/// The dashpot heat rate of each cell of the rolling mesh's section, W (zero where no ring).
pub fn ring_heat_w(rolling: &Rolling, n_cells: usize, context: &str) -> Result<Vec<f64>, Error> {
    let t_rev = rolling.revolution_time_s();
    let mut heat = vec![0.0; n_cells];
    let mut seen = vec![false; n_cells];
    for (k, ring) in rolling.rings.iter().enumerate() {
        let c = ring.section_cell as usize;
        if c >= n_cells || seen[c] {
            return Err(Error::Input(format!(
                "{context}: rings[{k}].section_cell {c} is {} of the rolling mesh's {n_cells} section cells",
                if c >= n_cells { "none" } else { "repeated, not one ring" }
            )));
        }
        seen[c] = true;
        heat[c] = ring.energy_per_revolution_j / t_rev;
    }
    Ok(heat)
}

#[cfg(test)]
mod tests {
    use super::*;
    use roadgrip_state::rolling::RingLoss;

    #[test]
    fn a_ring_losing_one_joule_per_turn_heats_at_omega_over_two_pi() {
        let mut r = crate::stage::tests::rolling_state();
        r.result.operating.omega_rad_s = 60.0;
        r.rings = vec![RingLoss {
            section_cell: 1,
            energy_per_revolution_j: 1.0,
            strain_cycle: vec![],
        }];
        let q = ring_heat_w(&r, 3, "r.ron").unwrap();
        assert_eq!(q[0], 0.0);
        assert!((q[1] - 60.0 / std::f64::consts::TAU).abs() < 1e-12);
        r.rings.push(r.rings[0].clone());
        let e = ring_heat_w(&r, 3, "r.ron").unwrap_err().to_string();
        assert!(e.contains("r.ron") && e.contains("rings[1]"), "{e}");
    }
}
