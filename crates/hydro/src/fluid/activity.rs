//! Where the water is: the planes and per-row ranges a step visits (empty regions cost
//! nothing), and the walks over them.

use super::{min_chunks, Fluid, EMPTY};
use crate::grid::Side;
use rayon::prelude::*;

impl Fluid {
    /// Flag the planes (outer axis) that hold water or inflow, widened by one plane, and give
    /// each row the x range the step may touch (`ext`): only these are visited (empty regions
    /// cost nothing). Reads the fractions afresh, so direct edits of `f` between steps count.
    pub(super) fn mark_planes(&mut self) {
        self.scan_water();
        let g = &self.grid;
        let o = g.outer();
        let up = g.up();
        let mut level = f64::NEG_INFINITY;
        for sides in &self.params.sides {
            for s in sides {
                if let Side::Inflow { level: l, .. } = s {
                    level = level.max(*l);
                }
            }
        }
        let n = self.plane_wet.len();
        let wet = |k: usize| {
            let bottom = g.origin[up] + k as f64 * g.dx;
            self.plane_wet[k] || (o == up && bottom < level)
        };
        for k in 0..n {
            self.near[k] = wet(k) || (k > 0 && wet(k - 1)) || (k + 1 < n && wet(k + 1));
        }
        let [n0, n1, n2] = g.n;
        if self.whole_rows {
            self.ext.iter_mut().for_each(|e| *e = (0, n0));
            return;
        }
        let span = &self.span;
        let (sides, dim) = (self.params.sides, g.dim);
        // a row's water span, plus the boundary cells an inflow side fills below its level
        let reach = |j: usize, k: usize| -> (usize, usize) {
            let (mut lo, mut hi) = span[j + n1 * k];
            if level == f64::NEG_INFINITY {
                return (lo, hi);
            }
            let bottom = g.origin[up] + (if dim == 3 { k } else { j }) as f64 * g.dx;
            let mut add = |a: usize, b: usize| {
                if lo < hi {
                    (lo, hi) = (lo.min(a), hi.max(b));
                } else {
                    (lo, hi) = (a, b);
                }
            };
            for (a, pair) in sides.iter().enumerate().take(dim) {
                for (s, side) in pair.iter().enumerate() {
                    let Side::Inflow { level: l, .. } = *side else {
                        continue;
                    };
                    if bottom >= l {
                        continue;
                    }
                    if a == 0 {
                        if s == 0 {
                            add(0, 1);
                        } else {
                            add(n0 - 1, n0);
                        }
                    } else {
                        // a side normal to y or z: its boundary row in full
                        let at = if a == 1 { j } else { k };
                        if at == if s == 0 { 0 } else { g.n[a] - 1 } {
                            add(0, n0);
                        }
                    }
                }
            }
            (lo, hi)
        };
        let rows_per_task = min_chunks(9 * n0);
        self.ext
            .par_iter_mut()
            .enumerate()
            .with_min_len(rows_per_task)
            .for_each(|(r, e)| {
                let (j, k) = (r % n1, r / n1);
                let (mut lo, mut hi) = (n0, 0);
                for kk in k.saturating_sub(1)..(k + 2).min(n2) {
                    for jj in j.saturating_sub(1)..(j + 2).min(n1) {
                        let (a, b) = reach(jj, kk);
                        if a < b {
                            lo = lo.min(a);
                            hi = hi.max(b);
                        }
                    }
                }
                *e = if lo < hi {
                    (lo.saturating_sub(2), (hi + 2).min(n0))
                } else {
                    (0, 0)
                };
            });
    }

    /// One pass over the fractions at the start of a step: the compression flags of the
    /// advection (f > 1/2, frozen over the step), and per row and plane where water is.
    fn scan_water(&mut self) {
        let plane = self.grid.strides()[self.grid.outer()];
        let n0 = self.grid.n[0];
        let f = &self.f;
        self.cflag
            .par_chunks_mut(plane)
            .zip(self.plane_wet.par_iter_mut())
            .zip(self.span.par_chunks_mut(plane / n0))
            .enumerate()
            .with_min_len(min_chunks(plane))
            .for_each(|(o, ((cc, wet), sp))| {
                let mut any = false;
                for (row, span) in sp.iter_mut().enumerate() {
                    let (mut lo, mut hi) = (n0, 0);
                    for i in 0..n0 {
                        let r = row * n0 + i;
                        let fc = f[o * plane + r];
                        if fc > EMPTY {
                            lo = lo.min(i);
                            hi = i + 1;
                        }
                        cc[r] = fc > 0.5;
                    }
                    *span = (lo, hi);
                    any |= lo < hi;
                }
                *wet = any;
            });
    }
}

/// The rows (pencils along x) of chunk `o` of a field with dimensions `nf` chunked by planes
/// of the outer axis (2D: one row, j = o; 3D: the plane k = o): (offset of the row in the
/// chunk, j, k).
#[inline]
pub(super) fn chunk_rows(
    nf: [usize; 3],
    outer: usize,
    o: usize,
) -> impl Iterator<Item = (usize, usize, usize)> {
    let rows = if outer == 1 { 1 } else { nf[1] };
    (0..rows).map(move |jj| {
        if outer == 1 {
            (0, o, 0)
        } else {
            (jj * nf[0], jj, o)
        }
    })
}

/// The x range [lo, hi) of the faces of component `d` in face row (j, k) that may carry
/// anything this step: the reach of the cell rows on either side (`ext`, per cell row), one
/// face more along x.
#[inline]
pub(super) fn face_range(
    ext: &[(usize, usize)],
    n: [usize; 3],
    d: usize,
    j: usize,
    k: usize,
) -> (usize, usize) {
    let row = |j: usize, k: usize| ext[j + n[1] * k];
    let join = |a: (usize, usize), b: (usize, usize)| match (a.0 < a.1, b.0 < b.1) {
        (true, true) => (a.0.min(b.0), a.1.max(b.1)),
        (true, false) => a,
        (false, true) => b,
        _ => (0, 0),
    };
    match d {
        0 => {
            let (lo, hi) = row(j, k);
            if lo < hi {
                (lo, hi + 1)
            } else {
                (0, 0)
            }
        }
        1 => join(
            if j < n[1] { row(j, k) } else { (0, 0) },
            if j > 0 { row(j - 1, k) } else { (0, 0) },
        ),
        _ => join(
            if k < n[2] { row(j, k) } else { (0, 0) },
            if k > 0 { row(j, k - 1) } else { (0, 0) },
        ),
    }
}
