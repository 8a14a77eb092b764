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
