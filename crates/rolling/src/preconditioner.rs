//! The preconditioner of the Newton-Krylov corrections: a sparse direct factorisation of the
//! local tangent (every point's own algorithmic tangent, the transported history held).
//!
//! Two kinds, chosen in the solver's options:
//! - [`Kind::SymmetricPart`] (the default): Bunch-Kaufman LBL^T of the symmetric part
//!   (K + K^T) / 2 on a nested-dissection ordering of the mesh, the analysis the static
//!   stage uses. The unsymmetric parts of the rolling tangent away from the contact (the
//!   follower pressure, the convective inertia) are small beside the rubber's stiffness and are
//!   left to GMRES, which multiplies with the exact Jacobian. About the cost and memory of one
//!   Cholesky factorisation.
//! - [`Kind::Lu`]: LU with partial pivoting of the whole local tangent (faer's column AMD
//!   ordering): a better preconditioner per correction, but on the PIARC model its fill is
//!   several times that of the symmetric factor (over 5 GB).
//!
//! Unknowns carried along streamlines ([`Chain`]: the contact tractions, whose equation reads
//! the upstream node's) are eliminated by block Gaussian elimination, so that what is factored
//! is the displacements' Schur complement. With K = [A B; C D] (x the displacements, s the
//! chain unknowns, D block lower bidiagonal along the rings) and D_0 its block diagonal, the
//! factored matrix is S_f = A - B D_0^-1 C (symmetrized for the LBL^T kind). On the contact
//! nodes, where S_f misses the transport along the rings and the unsymmetric part of sliding
//! friction, the exact complement A - B D^-1 C is restored as a low-rank correction
//! ([`crate::contact_schur`]), so that M^-1 (r_x, r_s) is
//!
//! y = D^-1 r_s,  x = S^-1 (r_x - B y),  s = D^-1 (r_s - C x)
//!
//! (D^-1 a forward substitution along each ring), exact for the local tangent but for the
//! symmetrization of S away from the contact (the follower pressure, the convective inertia).

use crate::contact_schur::{mul3, Correction, Parts};
use roadgrip_fem::sparse::{
    nested_dissection_dofs, CscMatrix, DirectSolver, Factorisation, FillOrdering, SolverError,
};
use std::sync::Arc;

/// Which factorisation preconditions GMRES.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Kind {
    /// LU below [`LU_MAX_UNKNOWNS`] unknowns (its fill is small there and it is the better
    /// preconditioner), the symmetric part above.
    #[default]
    Auto,
    SymmetricPart,
    Lu,
}

/// [`Kind::Auto`] factors by LU up to this many unknowns.
pub const LU_MAX_UNKNOWNS: usize = 30_000;

impl Kind {
    /// The kind used for `n` unknowns.
    pub fn for_unknowns(self, n: usize) -> Kind {
        match self {
            Kind::Auto if n <= LU_MAX_UNKNOWNS => Kind::Lu,
            Kind::Auto => Kind::SymmetricPart,
            k => k,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Kind::Auto => "LU or LBL^T of the symmetric part, by size",
            Kind::SymmetricPart => "LBL^T of the symmetric part (nested dissection)",
            Kind::Lu => "LU (column AMD)",
        }
    }
}

/// Unknowns carried along streamlines, in blocks of 3 dofs, in flow order (every block after
/// its upstream one).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ChainBlock {
    /// First dof of the block.
    pub dof: usize,
    /// First dof of the block upstream of it.
    pub upstream: Option<usize>,
}

pub type Chain = Vec<ChainBlock>;

/// A factorisation of the local tangent on the problem's pattern.
pub struct Preconditioner {
    pub kind: Kind,
    linear: DirectSolver,
    /// The local tangent (assembled in place, then kept for the chain's elimination).
    pub k: CscMatrix,
    /// The matrix factored: the Schur complement of the chain unknowns.
    schur: CscMatrix,
    /// Mirror positions of the pattern.
    transpose: Vec<usize>,
    chain: Chain,
    in_chain: Vec<bool>,
    /// Per dof: the chain block starting there (usize::MAX elsewhere).
    block_at: Vec<usize>,
    /// Per chain block: D_0^-1 (3 x 3, row-major).
    d_inv: Vec<[f64; 9]>,
    /// The exact Schur complement on the contact nodes, as a correction of the factored one.
    correction: Option<Correction>,
}

impl Preconditioner {
    /// Analyse `pattern` (3 dofs per node; `coords` per node, NaN for a node without a
    /// position such as the road's reference node).
    pub fn new(
        pattern: &Arc<roadgrip_fem::sparse::SparsityPattern>,
        coords: &[[f64; 3]],
        kind: Kind,
        chain: Chain,
    ) -> Result<Self, SolverError> {
        let kind = kind.for_unknowns(pattern.n);
        let linear = match kind {
            Kind::SymmetricPart => DirectSolver::new(
                pattern,
                Factorisation::Cholesky,
                FillOrdering::Custom(nested_dissection_dofs(pattern, coords, 3)),
            )?,
            Kind::Lu | Kind::Auto => {
                DirectSolver::new(pattern, Factorisation::Lu, FillOrdering::Amd)?
            }
        };
        let mut in_chain = vec![false; pattern.n];
        let mut block_at = vec![usize::MAX; pattern.n];
        for (i, c) in chain.iter().enumerate() {
            block_at[c.dof] = i;
        }
        for c in &chain {
            in_chain[c.dof..c.dof + 3]
                .iter_mut()
                .for_each(|f| *f = true);
        }
        Ok(Preconditioner {
            kind,
            linear,
            k: CscMatrix::zeros(pattern.clone()),
            schur: CscMatrix::zeros(pattern.clone()),
            transpose: pattern.transpose_positions(),
            d_inv: vec![[0.0; 9]; chain.len()],
            chain,
            in_chain,
            block_at,
            correction: None,
        })
    }

    /// Eliminate the chain unknowns of `k` into `schur` (S = A - B D_0^-1 C, the chain's
    /// rows and columns replaced by D_0), factor it, and compute the exact complement on the
    /// contact nodes as its correction ([`Correction`]).
    pub fn factor(&mut self) -> Result<(), SolverError> {
        self.schur.values.copy_from_slice(&self.k.values);
        let p = Arc::clone(&self.k.pattern);
        let at = |i: usize, j: usize| p.position(i, j).expect("a structurally symmetric pattern");
        for (c, block) in self.chain.iter().enumerate() {
            let b = block.dof;
            let d: [f64; 9] = std::array::from_fn(|e| self.k.values[at(b + e / 3, b + e % 3)]);
            let d_inv = inverse3(&d);
            self.d_inv[c] = d_inv;
            // the displacement dofs coupled with the block (its column's rows)
            let rows: Vec<usize> = p.row_idx[p.col_ptr[b]..p.col_ptr[b + 1]]
                .iter()
                .copied()
                .filter(|&i| !self.in_chain[i])
                .collect();
            for &i in &rows {
                // (B D_0^-1)_i
                let bi: [f64; 3] = std::array::from_fn(|e| self.k.values[at(i, b + e)]);
                let bd: [f64; 3] =
                    std::array::from_fn(|e| (0..3).map(|f| bi[f] * d_inv[3 * f + e]).sum());
                if bd.iter().all(|v| *v == 0.0) {
                    continue;
                }
                for &j in &rows {
                    let cj: f64 = (0..3).map(|e| bd[e] * self.k.values[at(b + e, j)]).sum();
                    self.schur.values[at(i, j)] -= cj;
                }
            }
            // decouple the block: its rows and columns hold D_0 only
            for e in 0..3 {
                let col = b + e;
                for q in p.col_ptr[col]..p.col_ptr[col + 1] {
                    let row = p.row_idx[q];
                    if !(row >= b && row < b + 3) {
                        self.schur.values[q] = 0.0;
                        self.schur.values[self.transpose[q]] = 0.0;
                    }
                }
            }
        }
        self.correction = None;
        match self.kind {
            Kind::SymmetricPart => {
                self.schur.symmetrize(&self.transpose);
                self.linear.factor_indefinite(&self.schur)?
            }
            Kind::Lu | Kind::Auto => self.linear.factor(&self.schur)?,
        }
        self.correction = Correction::new(&Parts {
            k: &self.k,
            schur: &self.schur,
            solver: &self.linear,
            chain: &self.chain,
            d_inv: &self.d_inv,
            in_chain: &self.in_chain,
            block_at: &self.block_at,
        });
        Ok(())
    }

    /// Apply the preconditioner to `v` in place (see the module documentation).
    pub fn apply(&self, v: &mut [f64]) {
        if self.chain.is_empty() {
            self.linear.solve(v);
            return;
        }
        let p = &self.k.pattern;
        let k = &self.k.values;
        let at = |i: usize, j: usize| p.position(i, j).expect("a structurally symmetric pattern");
        let r_s: Vec<[f64; 3]> = self
            .chain
            .iter()
            .map(|c| [v[c.dof], v[c.dof + 1], v[c.dof + 2]])
            .collect();
        // y = D^-1 r_s (downstream along each ring), x = S^-1 (r_x - B y)
        let mut ys: Vec<[f64; 3]> = Vec::with_capacity(self.chain.len());
        for (c, block) in self.chain.iter().enumerate() {
            let b = block.dof;
            let mut rhs = r_s[c];
            if let Some(u) = block.upstream {
                let yu = ys[self.block_at[u]];
                for (e, r) in rhs.iter_mut().enumerate() {
                    *r -= (0..3).map(|f| k[at(b + e, u + f)] * yu[f]).sum::<f64>();
                }
            }
            let y = mul3(&self.d_inv[c], &rhs);
            ys.push(y);
            for q in p.col_ptr[b]..p.col_ptr[b + 1] {
                let i = p.row_idx[q];
                if !self.in_chain[i] {
                    v[i] -= (0..3).map(|e| k[at(i, b + e)] * y[e]).sum::<f64>();
                }
            }
            v[b..b + 3].iter_mut().for_each(|x| *x = 0.0);
        }
        self.linear.solve(v);
        if let Some(c) = &self.correction {
            c.apply(v);
        }
        // s = D^-1 (r_s - C x), downstream along each ring
        for (c, block) in self.chain.iter().enumerate() {
            let (b, up) = (block.dof, block.upstream);
            let mut rhs = r_s[c];
            for q in p.col_ptr[b]..p.col_ptr[b + 1] {
                let j = p.row_idx[q];
                if !self.in_chain[j] {
                    let xj = v[j];
                    for (e, r) in rhs.iter_mut().enumerate() {
                        *r -= k[at(b + e, j)] * xj;
                    }
                }
            }
            if let Some(u) = up {
                let su = [v[u], v[u + 1], v[u + 2]];
                for (e, r) in rhs.iter_mut().enumerate() {
                    *r -= (0..3).map(|f| k[at(b + e, u + f)] * su[f]).sum::<f64>();
                }
            }
            let s = mul3(&self.d_inv[c], &rhs);
            v[b..b + 3].copy_from_slice(&s);
        }
    }

    /// Stored entries of the factor, where known before factoring.
    pub fn factor_entries(&self) -> Option<usize> {
        self.linear.factor_entries()
    }
}

/// Inverse of a 3 x 3 matrix (row-major) by its adjugate.
fn inverse3(m: &[f64; 9]) -> [f64; 9] {
    let c = |i: usize, j: usize| m[3 * i + j];
    let cof = [
        c(1, 1) * c(2, 2) - c(1, 2) * c(2, 1),
        c(1, 2) * c(2, 0) - c(1, 0) * c(2, 2),
        c(1, 0) * c(2, 1) - c(1, 1) * c(2, 0),
        c(0, 2) * c(2, 1) - c(0, 1) * c(2, 2),
        c(0, 0) * c(2, 2) - c(0, 2) * c(2, 0),
        c(0, 1) * c(2, 0) - c(0, 0) * c(2, 1),
        c(0, 1) * c(1, 2) - c(0, 2) * c(1, 1),
        c(0, 2) * c(1, 0) - c(0, 0) * c(1, 2),
        c(0, 0) * c(1, 1) - c(0, 1) * c(1, 0),
    ];
    let det = c(0, 0) * cof[0] + c(0, 1) * cof[1] + c(0, 2) * cof[2];
    // the adjugate is the transposed cofactor matrix
    std::array::from_fn(|e| cof[3 * (e % 3) + e / 3] / det)
}

#[cfg(test)]
mod tests {
    use super::*;
    use roadgrip_fem::sparse::SparsityPattern;

    /// Two displacement nodes (0, 1) and two chain blocks (nodes 2, 3: each coupled with node
    /// 0 and node 1, block 3 downstream of block 2), unsymmetric values, diagonally dominant.
    fn system() -> CscMatrix {
        let els: [[u32; 4]; 1] = [[0, 1, 2, 3]];
        let p = Arc::new(SparsityPattern::from_elements(
            4,
            3,
            els.iter().map(|e| &e[..]),
        ));
        let mut k = CscMatrix::zeros(p.clone());
        for col in 0..p.n {
            for q in p.col_ptr[col]..p.col_ptr[col + 1] {
                let row = p.row_idx[q];
                let (bi, bj) = (row / 3, col / 3);
                k.values[q] = if row == col {
                    20.0 + row as f64
                } else if bi >= 2 && bj >= 2 && bi < bj {
                    0.0 // block 2 does not read block 3 (the chain runs downstream)
                } else {
                    ((3 * row + 7 * col) % 11) as f64 / 11.0 - 0.4
                };
            }
        }
        k
    }

    /// Blocks 2 and 3, block 3's upstream block as given.
    fn chain(upstream: Option<usize>) -> Chain {
        [(6, None), (9, upstream)]
            .into_iter()
            .map(|(dof, upstream)| ChainBlock { dof, upstream })
            .collect()
    }

    fn solves(k: &CscMatrix, chain: Chain) -> f64 {
        solves_with(k, chain, Kind::Lu)
    }

    fn solves_with(k: &CscMatrix, chain: Chain, kind: Kind) -> f64 {
        let coords = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [1.0, 1.0, 0.0],
        ];
        let mut pre = Preconditioner::new(&k.pattern, &coords, kind, chain).unwrap();
        pre.k.values.copy_from_slice(&k.values);
        pre.factor().unwrap();
        let b: Vec<f64> = (0..12).map(|i| (i as f64 * 0.7).sin()).collect();
        let mut x = b.clone();
        pre.apply(&mut x);
        let mut kx = vec![0.0; 12];
        k.mul_vec(&x, &mut kx);
        kx.iter()
            .zip(&b)
            .map(|(a, c)| (a - c).abs())
            .fold(0.0, f64::max)
    }

    #[test]
    fn test_chain_elimination_is_exact_without_upstream_coupling() {
        // blocks 2 and 3 decoupled from each other: D = D_0, the Schur complement is exact
        let mut k = system();
        let p = k.pattern.clone();
        for i in 9..12 {
            for j in 6..9 {
                k.values[p.position(i, j).unwrap()] = 0.0;
            }
        }
        let err = solves(&k, chain(None));
        assert!(err < 1e-12, "|K M^-1 b - b| = {err}");
    }

    #[test]
    fn test_chain_back_substitution_carries_the_upstream_block() {
        // block 3 reads block 2: the Schur complement then misses B D^-1 C's chain part, but
        // with B = 0 (the displacements do not read the chain) the solve is still exact
        let mut k = system();
        let p = k.pattern.clone();
        for i in 0..6 {
            for j in 6..12 {
                k.values[p.position(i, j).unwrap()] = 0.0;
            }
        }
        let err = solves(&k, chain(Some(6)));
        assert!(err < 1e-12, "|K M^-1 b - b| = {err}");
    }

    #[test]
    fn test_contact_correction_makes_the_elimination_exact() {
        // block 3 reads block 2 and the displacements read both: S_f misses the chain and,
        // symmetrized, the unsymmetric part; the correction on J restores both
        let k = system();
        for kind in [Kind::Lu, Kind::SymmetricPart] {
            let err = solves_with(&k, chain(Some(6)), kind);
            assert!(err < 1e-12, "{kind:?}: |K M^-1 b - b| = {err}");
        }
    }
}
