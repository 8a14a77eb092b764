//! Step 3: pressure from the equation of state p = c^2 (m / f - rho_0), bounded below by
//! cavitation, and the cell classes (dry, wet, solid) the next step reads.

use super::{min_chunks, Fluid, DRY, SOLID, WET};
use rayon::prelude::*;

impl Fluid {
    /// Pressure from the equation of state and the cell classes (step 3). Returns whether
    /// every pressure is finite.
    pub(super) fn update_pressure(&mut self) -> bool {
        let (rho0, c2, pcav) = (
            self.params.rho0,
            self.params.sound_speed.powi(2),
            self.params.cavitation_pa,
        );
        let phi = self.body.as_ref().map(|b| &b.phi);
        let plane = self.grid.strides()[self.grid.outer()];
        let (f, m) = (&self.f, &self.m);
        self.p
            .par_chunks_mut(plane)
            .zip(self.kind.par_chunks_mut(plane))
            .enumerate()
            .with_min_len(min_chunks(plane))
            .map(|(o, (pc, kc))| {
                let mut finite = true;
                for r in 0..pc.len() {
                    let c = o * plane + r;
                    let ph = phi.map_or(0.0, |v| v[c]);
                    let fc = f[c];
                    if ph >= 0.5 {
                        kc[r] = SOLID;
                        pc[r] = 0.0;
                    } else if fc >= 0.5 {
                        kc[r] = WET;
                        let pr = c2 * (m[c] / fc - rho0);
                        finite &= pr.is_finite();
                        pc[r] = pr.max(-pcav);
                    } else {
                        kc[r] = DRY;
                        pc[r] = 0.0;
                    }
                }
                finite
            })
            .reduce(|| true, |a, b| a && b)
    }
}
