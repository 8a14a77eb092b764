//! Parallel assembly of element contributions into a residual vector and a sparse tangent.
//!
//! Items (elements, faces, contact pairs) are given by their node lists; each item's local
//! residual (3 per node) and, if asked, its local tangent (row-major, the layout of
//! [`ElementPositions`]) come from a closure evaluated in parallel over chunks of items with
//! rayon; the scatter into the global arrays is serial and in item order, so the sum is
//! deterministic (the same bits on any number of threads).

use super::{CscMatrix, ElementPositions};
use rayon::prelude::*;

/// Items per parallel chunk: large enough to amortise the scatter, small enough that the
/// chunk's local buffers stay in cache-friendly sizes.
const CHUNK: usize = 4096;

/// The node lists of the items: item e has nodes `nodes[ptr[e]..ptr[e + 1]]`.
#[derive(Debug, Clone, Copy)]
pub struct Items<'a> {
    pub ptr: &'a [usize],
    pub nodes: &'a [u32],
    pub positions: &'a ElementPositions,
}

/// One item's local buffers.
pub struct Local<'a> {
    pub item: usize,
    pub r: &'a mut [f64],
    pub k: Option<&'a mut [f64]>,
}

/// Assemble `r` (3 dofs per node; zeroed first) and, if given, `k` (zeroed first) from the
/// items' local contributions `local(Local) -> Result<(), E>`. Returns the force scale
/// sqrt(sum of squared local residual entries) (N), or the errors of the items that failed.
pub fn assemble_items<E: Send>(
    items: Items<'_>,
    local: impl Fn(Local<'_>) -> Result<(), E> + Sync,
    r: &mut [f64],
    mut k: Option<&mut CscMatrix>,
) -> Result<f64, Vec<E>> {
    r.iter_mut().for_each(|v| *v = 0.0);
    if let Some(k) = k.as_deref_mut() {
        k.fill_zero();
    }
    let want_k = k.is_some();
    let offsets = &items.positions.offsets;
    let n_items = items.ptr.len() - 1;
    let (mut failed, mut scale2) = (Vec::new(), 0.0);
    let (mut rbuf, mut kbuf) = (Vec::new(), Vec::new());
    for start in (0..n_items).step_by(CHUNK) {
        let end = (start + CHUNK).min(n_items);
        rbuf.clear();
        rbuf.resize(3 * (items.ptr[end] - items.ptr[start]), 0.0);
        kbuf.clear();
        kbuf.resize(
            if want_k {
                offsets[end] - offsets[start]
            } else {
                0
            },
            0.0,
        );
        let mut jobs = Vec::with_capacity(end - start);
        let (mut rrest, mut krest) = (rbuf.as_mut_slice(), kbuf.as_mut_slice());
        for e in start..end {
            let (rh, rt) = rrest.split_at_mut(3 * (items.ptr[e + 1] - items.ptr[e]));
            rrest = rt;
            let kh = if want_k {
                let (kh, kt) = krest.split_at_mut(offsets[e + 1] - offsets[e]);
                krest = kt;
                Some(kh)
            } else {
                None
            };
            jobs.push(Local {
                item: e,
                r: rh,
                k: kh,
            });
        }
        failed.extend(
            jobs.into_par_iter()
                .filter_map(|job| local(job).err())
                .collect::<Vec<E>>(),
        );
        scale2 += rbuf.iter().map(|v| v * v).sum::<f64>();
        let mut off = 0;
        for &n in &items.nodes[items.ptr[start]..items.ptr[end]] {
            for i in 0..3 {
                r[3 * n as usize + i] += rbuf[off];
                off += 1;
            }
        }
        if let Some(k) = k.as_deref_mut() {
            let pos = &items.positions.positions[offsets[start]..offsets[end]];
            for (&p, &v) in pos.iter().zip(&kbuf) {
                k.values[p] += v;
            }
        }
    }
    if failed.is_empty() {
        Ok(scale2.sqrt())
    } else {
        Err(failed)
    }
}
