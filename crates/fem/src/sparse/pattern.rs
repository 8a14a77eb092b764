//! The sparsity pattern of a finite-element matrix (compressed sparse columns, structurally
//! symmetric), built from element connectivity.

/// Column pointers and sorted row indices of a structurally symmetric n x n matrix whose
/// unknowns are `dofs_per_node` per node, numbered `node * dofs_per_node + component`.
#[derive(Debug, Clone, PartialEq)]
pub struct SparsityPattern {
    pub n: usize,
    pub col_ptr: Vec<usize>,
    pub row_idx: Vec<usize>,
}

impl SparsityPattern {
    /// The pattern coupling every pair of nodes that share an element.
    ///
    /// `elements` yields each element's node list.
    pub fn from_elements<'a>(
        n_nodes: usize,
        dofs_per_node: usize,
        elements: impl Iterator<Item = &'a [u32]>,
    ) -> Self {
        // Node-level adjacency as sorted (col, row) pairs, then expanded to dofs.
        let mut pairs: Vec<(u32, u32)> = Vec::new();
        for nodes in elements {
            for &a in nodes {
                for &b in nodes {
                    pairs.push((a, b));
                }
            }
        }
        pairs.sort_unstable();
        pairs.dedup();
        let mut node_ptr = vec![0usize; n_nodes + 1];
        for &(c, _) in &pairs {
            node_ptr[c as usize + 1] += 1;
        }
        for i in 0..n_nodes {
            node_ptr[i + 1] += node_ptr[i];
        }
        let d = dofs_per_node;
        let n = n_nodes * d;
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx = Vec::with_capacity(pairs.len() * d * d);
        col_ptr.push(0);
        for node in 0..n_nodes {
            let rows = &pairs[node_ptr[node]..node_ptr[node + 1]];
            for _ in 0..d {
                for &(_, r) in rows {
                    for k in 0..d {
                        row_idx.push(r as usize * d + k);
                    }
                }
                col_ptr.push(row_idx.len());
            }
        }
        SparsityPattern {
            n,
            col_ptr,
            row_idx,
        }
    }

    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.row_idx.len()
    }

    /// For every stored entry k = (i, j), the index of its mirror (j, i): the pattern is
    /// structurally symmetric, so every entry has one.
    pub fn transpose_positions(&self) -> Vec<usize> {
        let mut t = vec![0; self.nnz()];
        for col in 0..self.n {
            for (k, &row) in self.row_idx[self.col_ptr[col]..self.col_ptr[col + 1]]
                .iter()
                .enumerate()
            {
                t[self.col_ptr[col] + k] = self
                    .position(col, row)
                    .expect("a structurally symmetric pattern");
            }
        }
        t
    }

    /// Index into the value array of entry (row, col), if it is in the pattern.
    pub fn position(&self, row: usize, col: usize) -> Option<usize> {
        let (a, b) = (self.col_ptr[col], self.col_ptr[col + 1]);
        self.row_idx[a..b].binary_search(&row).ok().map(|k| a + k)
    }
}

/// For every element, the value positions of its local matrix (row-major, local dof
/// `a * dofs_per_node + i`), flattened: element e's positions are
/// `positions[offsets[e]..offsets[e + 1]]`.
#[derive(Debug, Clone, PartialEq)]
pub struct ElementPositions {
    pub offsets: Vec<usize>,
    pub positions: Vec<usize>,
}

impl ElementPositions {
    /// Precompute the positions of each element's entries in `pattern`.
    ///
    /// # Panics
    /// If an element couples nodes the pattern does not (a pattern built from other elements).
    pub fn new<'a>(
        pattern: &SparsityPattern,
        dofs_per_node: usize,
        elements: impl Iterator<Item = &'a [u32]>,
    ) -> Self {
        let d = dofs_per_node;
        let mut offsets = vec![0];
        let mut positions = Vec::new();
        for nodes in elements {
            for &a in nodes {
                for i in 0..d {
                    let row = a as usize * d + i;
                    for &b in nodes {
                        for j in 0..d {
                            let col = b as usize * d + j;
                            positions.push(
                                pattern
                                    .position(row, col)
                                    .expect("element entry outside the pattern"),
                            );
                        }
                    }
                }
            }
            offsets.push(positions.len());
        }
        ElementPositions { offsets, positions }
    }

    /// The positions of element `e`.
    pub fn of(&self, e: usize) -> &[usize] {
        &self.positions[self.offsets[e]..self.offsets[e + 1]]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_bars_share_a_node() {
        let els: [[u32; 2]; 2] = [[0, 1], [1, 2]];
        let p = SparsityPattern::from_elements(3, 2, els.iter().map(|e| &e[..]));
        assert_eq!(p.n, 6);
        // nodes 0 and 2 are not coupled
        assert!(p.position(0, 4).is_none());
        assert!(p.position(2, 4).is_some());
        // each column of node 1 couples three nodes x 2 dofs
        assert_eq!(p.col_ptr[3] - p.col_ptr[2], 6);
        let pos = ElementPositions::new(&p, 2, els.iter().map(|e| &e[..]));
        assert_eq!(pos.of(1).len(), 16);
    }

    #[test]
    fn symmetric_part_of_a_matrix() {
        use crate::sparse::CscMatrix;
        let els: [[u32; 2]; 2] = [[0, 1], [1, 2]];
        let p = std::sync::Arc::new(SparsityPattern::from_elements(
            3,
            1,
            els.iter().map(|e| &e[..]),
        ));
        let mut a = CscMatrix::zeros(p.clone());
        // a_ij = 10 i + j on the pattern
        for col in 0..p.n {
            for k in p.col_ptr[col]..p.col_ptr[col + 1] {
                a.values[k] = (10 * p.row_idx[k] + col) as f64;
            }
        }
        a.symmetrize(&p.transpose_positions());
        let at = |i: usize, j: usize| a.values[p.position(i, j).unwrap()];
        assert_eq!(at(0, 1), 5.5);
        assert_eq!(at(1, 0), 5.5);
        assert_eq!(at(2, 1), 16.5);
        assert_eq!(at(1, 1), 11.0);
    }
}
