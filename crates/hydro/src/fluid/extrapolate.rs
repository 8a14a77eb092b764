//! The face velocities just beyond the water: one layer of faces next to the wet ones takes the
//! mean of its wet-sided neighbours, so the water's velocity carries over to its thin surface
//! cells.

use super::activity::{chunk_rows, face_range};
use super::{min_chunks, Fluid, WET};
use crate::grid::Side;
use rayon::prelude::*;

impl Fluid {
    /// Copy `un` into `u` on faces with a wet cell on one side; every other face next to
    /// such a face takes the mean of its wet-sided neighbours (the velocity of the water body
    /// carries over to its thin surface cells and one layer of void); faces with water but no
    /// wet neighbour anywhere (spray) keep their ballistic value; then impose the normal
    /// boundary velocities. Returns the largest face speed afterwards, m/s.
    pub(super) fn extrapolate(&mut self) -> f64 {
        let g = &self.grid;
        let dim = g.dim;
        let kind = &self.kind;
        let sc = g.strides();
        let outer = g.outer();
        let ext = &self.ext;
        {
            let plane = sc[outer];
            let near = &self.near;
            self.wet_near
                .par_chunks_mut(plane)
                .enumerate()
                .with_min_len(min_chunks(plane))
                .for_each(|(o, ch)| {
                    if !near[o] {
                        ch.iter_mut().for_each(|w| *w = false);
                        return;
                    }
                    for (start, j, k) in chunk_rows(g.n, outer, o) {
                        let (lo, hi) = ext[j + g.n[1] * k];
                        ch[start..start + lo].fill(false);
                        ch[start + hi..start + g.n[0]].fill(false);
                        for (i, w) in (lo..hi).zip(ch[start + lo..start + hi].iter_mut()) {
                            let c = o * plane + start + i;
                            let ijk = [i, j, k];
                            let mut any = kind[c] == WET;
                            for a in 0..dim {
                                if any {
                                    break;
                                }
                                any = (ijk[a] > 0 && kind[c - sc[a]] == WET)
                                    || (ijk[a] + 1 < g.n[a] && kind[c + sc[a]] == WET);
                            }
                            *w = any;
                        }
                    }
                });
        }
        let wet_near = &self.wet_near;
        let mut vmax = 0.0f64;
        for d in 0..dim {
            let nf = g.face_dims(d);
            let sf = [1, nf[0], nf[0] * nf[1]];
            let chunk = sf[g.outer()];
            let un = &self.un[d];
            let near = &self.near;
            let visit =
                |o: usize| (o < near.len() && near[o]) || (d == outer && o > 0 && near[o - 1]);
            let active = |idx: [usize; 3]| -> bool {
                if idx[d] == 0 || idx[d] == g.n[d] {
                    return false;
                }
                let cr = idx[0] * sc[0] + idx[1] * sc[1] + idx[2] * sc[2];
                kind[cr] == WET || kind[cr - sc[d]] == WET
            };
            let vd = self.u[d]
                .par_chunks_mut(chunk)
                .enumerate()
                .with_min_len(min_chunks(chunk))
                .map(|(o, out)| {
                    if !visit(o) {
                        out.iter_mut().for_each(|v| *v = 0.0);
                        return 0.0;
                    }
                    let mut vm = 0.0f64;
                    for (start, j, k) in chunk_rows(nf, outer, o) {
                        let (lo, hi) = face_range(ext, g.n, d, j, k);
                        out[start..start + lo].fill(0.0);
                        out[start + hi..start + nf[0]].fill(0.0);
                        for (i, val) in (lo..hi).zip(out[start + lo..start + hi].iter_mut()) {
                            let fi = o * chunk + start + i;
                            let idx = [i, j, k];
                            if idx[d] == 0 || idx[d] == g.n[d] {
                                continue; // set by the boundary condition below
                            }
                            let cr = idx[0] * sc[0] + idx[1] * sc[1] + idx[2] * sc[2];
                            let cl = cr - sc[d];
                            let (kl, kr) = (kind[cl], kind[cr]);
                            if kl == WET || kr == WET || !(wet_near[cl] || wet_near[cr]) {
                                *val = un[fi];
                                vm = vm.max(val.abs());
                                continue;
                            }
                            let (mut s, mut cnt) = (0.0, 0);
                            for e in 0..dim {
                                for dir in [-1i64, 1] {
                                    let q = idx[e] as i64 + dir;
                                    if q < 0 || q >= nf[e] as i64 {
                                        continue;
                                    }
                                    let mut nb = idx;
                                    nb[e] = q as usize;
                                    if active(nb) {
                                        s += un[nb[0] + nf[0] * (nb[1] + nf[1] * nb[2])];
                                        cnt += 1;
                                    }
                                }
                            }
                            *val = if cnt > 0 { s / cnt as f64 } else { un[fi] };
                            vm = vm.max(val.abs());
                        }
                    }
                    vm
                })
                .reduce(|| 0.0, f64::max);
            vmax = vmax.max(vd);
            for side in self.params.sides[d] {
                // walls set 0; outflow copies an interior face, counted above
                if let Side::Inflow { velocity, .. } = side {
                    vmax = vmax.max(velocity[d].abs());
                }
            }
        }
        self.apply_normal_bc_all();
        vmax
    }
}
