//! A sparse matrix on a shared [`SparsityPattern`], assembled from element matrices.

use super::{ElementPositions, SparsityPattern};
use rayon::prelude::*;
use std::sync::Arc;

/// Values on a compressed-sparse-column pattern.
#[derive(Debug, Clone)]
pub struct CscMatrix {
    pub pattern: Arc<SparsityPattern>,
    pub values: Vec<f64>,
}

impl CscMatrix {
    pub fn zeros(pattern: Arc<SparsityPattern>) -> Self {
        let values = vec![0.0; pattern.nnz()];
        CscMatrix { pattern, values }
    }

    pub fn n(&self) -> usize {
        self.pattern.n
    }

    pub fn fill_zero(&mut self) {
        self.values.iter_mut().for_each(|v| *v = 0.0);
    }

    /// Add an element matrix `local` (row-major over the element's dofs) at `positions`.
    #[inline]
    pub fn add_local(&mut self, positions: &[usize], local: &[f64]) {
        debug_assert_eq!(positions.len(), local.len());
        for (&p, &v) in positions.iter().zip(local) {
            self.values[p] += v;
        }
    }

    /// Assemble all elements: element matrices are computed in parallel by `local(e, out)`
    /// into one flat buffer, then scattered (the scatter is memory-bound and serial, which
    /// keeps it deterministic).
    pub fn assemble<F>(&mut self, positions: &ElementPositions, local: F)
    where
        F: Fn(usize, &mut [f64]) + Sync,
    {
        let n_el = positions.offsets.len() - 1;
        let mut buffer = vec![0.0; positions.positions.len()];
        let mut slices: Vec<&mut [f64]> = Vec::with_capacity(n_el);
        let mut rest = buffer.as_mut_slice();
        for e in 0..n_el {
            let (head, tail) = rest.split_at_mut(positions.offsets[e + 1] - positions.offsets[e]);
            slices.push(head);
            rest = tail;
        }
        slices
            .into_par_iter()
            .enumerate()
            .for_each(|(e, out)| local(e, out));
        self.fill_zero();
        for (&p, &v) in positions.positions.iter().zip(&buffer) {
            self.values[p] += v;
        }
    }

    /// y = A x
    pub fn mul_vec(&self, x: &[f64], y: &mut [f64]) {
        y.iter_mut().for_each(|v| *v = 0.0);
        let p = &self.pattern;
        for (col, &xc) in x.iter().enumerate().take(p.n) {
            for k in p.col_ptr[col]..p.col_ptr[col + 1] {
                y[p.row_idx[k]] += self.values[k] * xc;
            }
        }
    }

    /// Replace A by its symmetric part (A + A^T) / 2; `transpose` is the pattern's
    /// [`SparsityPattern::transpose_positions`].
    pub fn symmetrize(&mut self, transpose: &[usize]) {
        debug_assert_eq!(transpose.len(), self.values.len());
        for k in 0..self.values.len() {
            let t = transpose[k];
            if t > k {
                let mean = 0.5 * (self.values[k] + self.values[t]);
                self.values[k] = mean;
                self.values[t] = mean;
            }
        }
    }

    /// The diagonal entries.
    pub fn diagonal(&self) -> Vec<f64> {
        (0..self.n())
            .map(|i| self.pattern.position(i, i).map_or(0.0, |k| self.values[k]))
            .collect()
    }

    /// Impose u_dof = value: the column's contribution moves to the right-hand side, the row
    /// and column are zeroed and the diagonal set to `scale` (keeping the matrix symmetric),
    /// and rhs_dof = scale * value.
    pub fn constrain(&mut self, dof: usize, value: f64, scale: f64, rhs: &mut [f64]) {
        let p = Arc::clone(&self.pattern);
        for k in p.col_ptr[dof]..p.col_ptr[dof + 1] {
            let row = p.row_idx[k];
            rhs[row] -= self.values[k] * value;
            self.values[k] = 0.0;
            // the symmetric entry (dof, row)
            if let Some(kk) = p.position(dof, row) {
                self.values[kk] = 0.0;
            }
        }
        if let Some(kd) = p.position(dof, dof) {
            self.values[kd] = scale;
        }
        rhs[dof] = scale * value;
    }
}
