//! Step 1: momentum on faces touching water (upwind advection, viscosity, gravity, the
//! ghost-fluid pressure gradient at the free surface, the immersed body's velocity).

use super::activity::{chunk_rows, face_range};
use super::boundary::{adv_velocity, neighbours};
use super::{min_chunks, Fluid, EMPTY, SOLID, WET};
use rayon::prelude::*;

/// Smallest interface distance of the ghost-fluid pressure gradient, in cells.
const THETA_MIN: f64 = 0.25;

impl Fluid {
    /// Momentum on faces touching water (step 1), into `un`.
    pub(super) fn momentum(&mut self, dt: f64) {
        let g = &self.grid;
        let dim = g.dim;
        let up = g.up();
        let prm = &self.params;
        let (f, p, kind, u) = (&self.f, &self.p, &self.kind, &self.u);
        let body = self.body.as_ref();
        let sc = g.strides();
        let near = &self.near;
        let ext = &self.ext;
        let outer = g.outer();
        for d in 0..dim {
            let nf = g.face_dims(d);
            let sf = [1, nf[0], nf[0] * nf[1]];
            let chunk = sf[outer];
            let visit =
                |o: usize| (o < near.len() && near[o]) || (d == outer && o > 0 && near[o - 1]);
            let nfe: [[usize; 3]; 3] = [g.face_dims(0), g.face_dims(1), g.face_dims(2)];
            // strides of the faces of component e along e and along d (4-point averages)
            let cross: [[usize; 2]; 3] = std::array::from_fn(|e| {
                let s = [1, nfe[e][0], nfe[e][0] * nfe[e][1]];
                [s[e], s[d]]
            });
            let dx = g.dx;
            let grav_dt = if d == up { -prm.gravity * dt } else { 0.0 };
            let (dt_dx, dt_dx_rho) = (dt / dx, dt / (dx * prm.rho0));
            let nu_dt_dx2 = prm.viscosity * dt / (dx * dx);
            self.un[d]
                .par_chunks_mut(chunk)
                .enumerate()
                .with_min_len(min_chunks(chunk))
                .for_each(|(o, out)| {
                    if !visit(o) {
                        out.iter_mut().for_each(|v| *v = 0.0);
                        return;
                    }
                    for (start, j, k) in chunk_rows(nf, outer, o) {
                        let (lo, hi) = face_range(ext, g.n, d, j, k);
                        out[start..start + lo].fill(0.0);
                        out[start + hi..start + nf[0]].fill(0.0);
                        for (i, val) in (lo..hi).zip(out[start + lo..start + hi].iter_mut()) {
                            let fi = o * chunk + start + i;
                            let idx = [i, j, k];
                            *val = 0.0;
                            if idx[d] == 0 || idx[d] == g.n[d] {
                                continue; // normal boundary face: set by the boundary condition
                            }
                            let cr = idx[0] * sc[0] + idx[1] * sc[1] + idx[2] * sc[2];
                            let cl = cr - sc[d];
                            let (fl, fr) = (f[cl], f[cr]);
                            if fl <= EMPTY && fr <= EMPTY {
                                continue;
                            }
                            let uf = u[d][fi];
                            if kind[cl] == SOLID || kind[cr] == SOLID {
                                // no penetration: the body's normal motion
                                *val = adv_velocity(&u[d], kind, body, d, fi, Some(cl), Some(cr));
                                continue;
                            }
                            // advection (first-order upwind) and viscosity
                            let mut adv = 0.0;
                            let mut lap = 0.0;
                            for e in 0..dim {
                                let ue = if e == d {
                                    uf
                                } else {
                                    let ne = nfe[e];
                                    let [sfe, sd] = cross[e];
                                    let b = idx[0] + ne[0] * (idx[1] + ne[1] * idx[2]);
                                    let a = b - sd;
                                    0.25 * (u[e][a] + u[e][a + sfe] + u[e][b] + u[e][b + sfe])
                                };
                                let (um, upl) = neighbours(g, &prm.sides, u, d, e, idx, fi, sf, uf);
                                adv += if ue > 0.0 {
                                    ue * (uf - um)
                                } else {
                                    ue * (upl - uf)
                                };
                                lap += um - 2.0 * uf + upl;
                            }
                            // pressure gradient x dx: ghost fluid at the free surface, zero at
                            // solids
                            let (kl, kr) = (kind[cl], kind[cr]);
                            let grad_dx = if kl == SOLID || kr == SOLID {
                                0.0
                            } else if kl == WET && kr == WET {
                                p[cr] - p[cl]
                            } else if kl == WET {
                                let th = ((fl - 0.5) + fr).clamp(THETA_MIN, 1.0);
                                -p[cl] / th
                            } else if kr == WET {
                                let th = ((fr - 0.5) + fl).clamp(THETA_MIN, 1.0);
                                p[cr] / th
                            } else {
                                0.0
                            };
                            let mut v = uf
                                + (grav_dt - adv * dt_dx - grad_dx * dt_dx_rho + lap * nu_dt_dx2);
                            if let Some(b) = body {
                                let (pl, pr) = (b.phi[cl], b.phi[cr]);
                                let w = 0.5 * (pl + pr);
                                if w > 0.0 {
                                    let vb = (pl * b.velocity[cl][d] + pr * b.velocity[cr][d])
                                        / (pl + pr);
                                    v = (1.0 - w) * v + w * vb;
                                }
                            }
                            *val = v;
                        }
                    }
                });
        }
    }
}
