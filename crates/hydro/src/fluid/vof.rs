//! Step 2: geometric VOF advection of the fraction and the mass (direction split, PLIC fluxes
//! with Youngs normals, the dilatation term, boundary inflow).

use super::activity::{chunk_rows, face_range};
use super::boundary::adv_velocity;
use super::{min_chunks, Fluid, EMPTY, FULL, SOLID};
use crate::grid::{Grid, Side};
use crate::plic::{box_volume, cell_alpha};
use rayon::prelude::*;

impl Fluid {
    /// Geometric VOF advection of f and m over dt (step 2).
    pub(super) fn advect(&mut self, dt: f64) {
        let dim = self.grid.dim;
        for a in 0..dim {
            self.sweep((a + self.steps as usize) % dim, dt);
        }
    }

    /// One direction of the split advection: pass 1 gives every face the water volume and mass
    /// crossing it, cut from its upwind cell (PLIC slab; the whole slab for full cells), pass 2
    /// sums each cell's two faces and adds the dilatation term and boundary inflow. Each face
    /// flux is computed once and used with opposite signs by its two cells, so water mass is
    /// conserved to round-off.
    fn sweep(&mut self, d: usize, dt: f64) {
        let g = &self.grid;
        let n = g.n;
        let sc = g.strides();
        let nf = g.face_dims(d);
        let sf = [1, nf[0], nf[0] * nf[1]];
        let outer = g.outer();
        let lam = dt / g.dx;
        let (f, m, ud, kind, body) = (&self.f, &self.m, &self.u[d], &self.kind, self.body.as_ref());
        let near = &self.near;
        let ext = &self.ext;
        // away from a body the advecting velocity is the face velocity (checked here, so the
        // common case does not go through the out-of-line body-aware call)
        let solid = |c: Option<usize>| c.is_some_and(|c| kind[c] == SOLID);
        let adv_u = |fi: usize, cl: Option<usize>, cr: Option<usize>| {
            if body.is_none() || !(solid(cl) || solid(cr)) {
                ud[fi]
            } else {
                adv_velocity(ud, kind, body, d, fi, cl, cr)
            }
        };
        let visit = |o: usize| (o < near.len() && near[o]) || (d == outer && o > 0 && near[o - 1]);
        // pass 1: signed volume and mass through each face (positive along +d)
        let fchunk = sf[outer];
        let nfaces = g.faces(d);
        self.vflux[..nfaces]
            .par_chunks_mut(fchunk)
            .zip(self.mflux[..nfaces].par_chunks_mut(fchunk))
            .enumerate()
            .with_min_len(min_chunks(fchunk))
            .for_each(|(o, (vch, mch))| {
                vch.iter_mut().for_each(|v| *v = 0.0);
                mch.iter_mut().for_each(|v| *v = 0.0);
                if !visit(o) {
                    return;
                }
                for (start, j, k) in chunk_rows(nf, outer, o) {
                    let (lo, hi) = face_range(ext, n, d, j, k);
                    for i in lo..hi {
                        let r = start + i;
                        let idx = [i, j, k];
                        let (has_l, has_r) = (idx[d] > 0, idx[d] < n[d]);
                        let cr = idx[0] + n[0] * (idx[1] + n[1] * idx[2]);
                        let cl = cr.wrapping_sub(sc[d]);
                        let fl = if has_l { f[cl] } else { 0.0 };
                        let fr = if has_r { f[cr] } else { 0.0 };
                        if fl <= EMPTY && fr <= EMPTY {
                            continue;
                        }
                        let s =
                            adv_u(o * fchunk + r, has_l.then_some(cl), has_r.then_some(cr)) * lam;
                        let (donor, fc, mut dijk) = if s > 0.0 {
                            (cl, fl, idx)
                        } else if s < 0.0 && has_r {
                            (cr, fr, idx)
                        } else {
                            continue;
                        };
                        if fc <= EMPTY {
                            continue;
                        }
                        let w = s.abs();
                        let v = if fc >= FULL {
                            // full to round-off: the slab carries the content uniformly
                            w * fc
                        } else {
                            if s > 0.0 {
                                dijk[d] -= 1;
                            }
                            let nrm = youngs(g, f, dijk);
                            let a = cell_alpha(nrm, fc);
                            let (mut lo, mut hi) = ([0.0; 3], [1.0; 3]);
                            if s > 0.0 {
                                lo[d] = 1.0 - w;
                            } else {
                                hi[d] = w;
                            }
                            box_volume(nrm, a, lo, hi)
                        };
                        let v = v.copysign(s);
                        vch[r] = v;
                        mch[r] = m[donor] / fc * v;
                    }
                }
            });
        // pass 2: gather, the dilatation term, boundary inflow; bound the fractions
        let sides = self.params.sides[d];
        let rho0 = self.params.rho0;
        let up = g.up();
        let (vf, mf, cflag) = (&self.vflux, &self.mflux, &self.cflag);
        let chunk = sc[outer];
        let (exc, inflow) = self
            .f
            .par_chunks_mut(chunk)
            .zip(self.m.par_chunks_mut(chunk))
            .enumerate()
            .with_min_len(min_chunks(chunk))
            .map(|(o, (fch, mch))| {
                let mut exc = 0.0f64;
                let mut net = 0.0;
                if !near[o] {
                    return (exc, net);
                }
                for (start, j, k) in chunk_rows(n, outer, o) {
                    let (lo, hi) = ext[j + n[1] * k];
                    for i in lo..hi {
                        let r = start + i;
                        let c = o * chunk + r;
                        let ijk = [i, j, k];
                        let lo = ijk[0] + nf[0] * (ijk[1] + nf[1] * ijk[2]);
                        let hi = lo + sf[d];
                        let has_lo = ijk[d] > 0;
                        let has_hi = ijk[d] + 1 < n[d];
                        let mut fin = vf[lo] - vf[hi];
                        let mut min = mf[lo] - mf[hi];
                        if fin == 0.0 && fch[r] <= EMPTY && has_lo && has_hi {
                            continue;
                        }
                        let cl = has_lo.then(|| c - sc[d]);
                        let cr = has_hi.then(|| c + sc[d]);
                        // boundary: what crosses a boundary face, and inflow
                        if !has_lo {
                            net += mf[lo];
                            if let Side::Inflow { level, .. } = sides[0] {
                                let ulo = adv_u(lo, cl, Some(c));
                                if ulo > 0.0 {
                                    let v = ulo * lam * level_fraction(g, ijk, up, level);
                                    fin += v;
                                    min += rho0 * v;
                                    net += rho0 * v;
                                }
                            }
                        }
                        if !has_hi {
                            net -= mf[hi];
                            if let Side::Inflow { level, .. } = sides[1] {
                                let uhi = adv_u(hi, Some(c), cr);
                                if uhi < 0.0 {
                                    let v = -uhi * lam * level_fraction(g, ijk, up, level);
                                    fin += v;
                                    min += rho0 * v;
                                    net += rho0 * v;
                                }
                            }
                        }
                        if fin == 0.0 && fch[r] <= EMPTY {
                            continue;
                        }
                        let div = if cflag[c] {
                            (adv_u(hi, Some(c), cr) - adv_u(lo, cl, Some(c))) * lam
                        } else {
                            0.0
                        };
                        let fnew = fch[r] + fin + div;
                        if !(0.0..=1.0).contains(&fnew) {
                            exc = exc.max(fnew - 1.0).max(-fnew);
                        }
                        fch[r] = fnew.clamp(0.0, 1.0);
                        mch[r] += min;
                    }
                }
                (exc, net)
            })
            .reduce(|| (0.0, 0.0), |a, b| (a.0.max(b.0), a.1 + b.1));
        let vol = g.cell_volume();
        self.excursion = self.excursion.max(exc);
        self.mass_in += inflow * vol;
    }
}

/// Fraction of cell `ijk` below the inflow water level.
fn level_fraction(g: &Grid, ijk: [usize; 3], up: usize, level: f64) -> f64 {
    let bottom = g.origin[up] + ijk[up] as f64 * g.dx;
    ((level - bottom) / g.dx).clamp(0.0, 1.0)
}

/// Youngs' normal (pointing from water to void) of cell `ijk` from the 3x3(x3) neighbourhood,
/// with zero-gradient extension at the box sides.
fn youngs(g: &Grid, f: &[f64], ijk: [usize; 3]) -> [f64; 3] {
    let at = |di: i64, dj: i64, dk: i64| -> f64 {
        let c = |v: usize, dv: i64, n: usize| (v as i64 + dv).clamp(0, n as i64 - 1) as usize;
        f[g.idx(
            c(ijk[0], di, g.n[0]),
            c(ijk[1], dj, g.n[1]),
            c(ijk[2], dk, g.n[2]),
        )]
    };
    let w = [1.0, 2.0, 1.0];
    let mut n = [0.0; 3];
    if g.dim == 2 {
        for (a, wa) in w.iter().enumerate() {
            let o = a as i64 - 1;
            n[0] -= wa * (at(1, o, 0) - at(-1, o, 0));
            n[1] -= wa * (at(o, 1, 0) - at(o, -1, 0));
        }
    } else {
        for (a, wa) in w.iter().enumerate() {
            for (b, wb) in w.iter().enumerate() {
                let (oa, ob) = (a as i64 - 1, b as i64 - 1);
                let ww = wa * wb;
                n[0] -= ww * (at(1, oa, ob) - at(-1, oa, ob));
                n[1] -= ww * (at(oa, 1, ob) - at(oa, -1, ob));
                n[2] -= ww * (at(oa, ob, 1) - at(oa, ob, -1));
            }
        }
    }
    if n[0] == 0.0 && n[1] == 0.0 && n[2] == 0.0 {
        n[g.up()] = 1.0;
    }
    n
}
