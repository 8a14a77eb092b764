//! The exact Schur complement on the contact nodes, added to the factored matrix as a
//! low-rank correction (Sherman-Morrison-Woodbury).
//!
//! The factored matrix S_f of [`crate::preconditioner`] misses, on the displacement dofs J
//! that the contact tractions couple (the nodes in contact, their upstream neighbours, the
//! road), two things: the transport of the tractions along the rings (S_f eliminates with the
//! block diagonal D_0 of the chain, not with D) and, for the symmetric kind, the unsymmetric
//! part of sliding friction (the tangential force follows the pressure, mu dp/dx, while the
//! pressure does not follow the slip). Both are confined to J x J, a few hundred dofs, so the
//! exact complement there,
//!
//! S_JJ = A_JJ - (B D^-1 C)_JJ    (D^-1 by forward substitution along each ring),
//!
//! differs from the factored one by a dense m x m matrix E = S_JJ - (S_f)_JJ, and with P_J the
//! columns of the identity on J,
//!
//! (S_f + P_J E P_J^T)^-1 y = S_f^-1 y - Z (I + E Z_J)^-1 E (S_f^-1 y)_J,   Z = S_f^-1 P_J
//!
//! (Z_J its rows on J). Z costs m solves with S_f per factorisation (blocked) and n m numbers
//! of memory; an application costs one n x m product.

use crate::preconditioner::ChainBlock;
use faer::linalg::solvers::{PartialPivLu, Solve};
use faer::Mat;
use roadgrip_fem::sparse::{CscMatrix, DirectSolver};

/// The correction of one factorisation.
pub struct Correction {
    /// The dofs J.
    dofs: Vec<usize>,
    /// E (m x m).
    e: Mat<f64>,
    /// Z = S_f^-1 P_J (n x m, column-major).
    z: Vec<f64>,
    /// LU of I + E Z_J.
    capacitance: PartialPivLu<f64>,
}

/// What the correction needs of the preconditioner: the local tangent `k` (its displacement
/// block A, its chain blocks B, C, D), the factored matrix `schur` and its solver, and the
/// chain (blocks in flow order) with each block's D_0^-1.
pub struct Parts<'a> {
    pub k: &'a CscMatrix,
    pub schur: &'a CscMatrix,
    pub solver: &'a DirectSolver,
    pub chain: &'a [ChainBlock],
    pub d_inv: &'a [[f64; 9]],
    pub in_chain: &'a [bool],
    /// Per dof: the chain block starting there.
    pub block_at: &'a [usize],
}

impl Correction {
    /// The correction for the factorisation in `parts`, or `None` when no chain block
    /// couples with a displacement (no node in contact).
    pub fn new(parts: &Parts<'_>) -> Option<Correction> {
        let k = parts.k;
        let p = &k.pattern;
        let n = p.n;
        let at = |i: usize, j: usize| p.position(i, j);
        let value = |i: usize, j: usize| at(i, j).map_or(0.0, |q| k.values[q]);
        // the active blocks (some C entry nonzero) and the dofs J their B and C reach
        let mut index = vec![usize::MAX; n];
        let mut dofs = Vec::new();
        // (chain block, its displacement rows), in flow order
        let mut active: Vec<(usize, Vec<usize>)> = Vec::new();
        for (c, block) in parts.chain.iter().enumerate() {
            let b = block.dof;
            let rows = displacement_rows(k, b, parts.in_chain);
            let coupled = rows.iter().any(|&j| (0..3).any(|e| value(b + e, j) != 0.0));
            if !coupled {
                continue;
            }
            for &i in &rows {
                if index[i] == usize::MAX {
                    index[i] = dofs.len();
                    dofs.push(i);
                }
            }
            active.push((c, rows));
        }
        let m = dofs.len();
        if m == 0 {
            return None;
        }
        // (B D^-1 C)_JJ, one column j of J at a time: z = D^-1 C e_j along the rings (zero on
        // the blocks out of contact, whose equations read neither displacements nor upstream)
        let mut bdc = Mat::<f64>::zeros(m, m);
        let mut z = vec![[0.0; 3]; parts.chain.len()];
        for (col, &j) in dofs.iter().enumerate() {
            for (c, rows) in &active {
                let (c, b, up) = (*c, parts.chain[*c].dof, parts.chain[*c].upstream);
                let mut rhs: [f64; 3] = std::array::from_fn(|e| value(b + e, j));
                if let Some(u) = up {
                    let zu = z[parts.block_at[u]];
                    for (e, r) in rhs.iter_mut().enumerate() {
                        *r -= (0..3).map(|f| value(b + e, u + f) * zu[f]).sum::<f64>();
                    }
                }
                z[c] = mul3(&parts.d_inv[c], &rhs);
                if z[c].iter().all(|v| *v == 0.0) {
                    continue;
                }
                for &i in rows {
                    let bz: f64 = (0..3).map(|e| value(i, b + e) * z[c][e]).sum();
                    bdc[(index[i], col)] += bz;
                }
            }
        }
        // E = A_JJ - (B D^-1 C)_JJ - (S_f)_JJ
        let schur = |i: usize, j: usize| at(i, j).map_or(0.0, |q| parts.schur.values[q]);
        let e = Mat::<f64>::from_fn(m, m, |a, b| {
            let (i, j) = (dofs[a], dofs[b]);
            value(i, j) - bdc[(a, b)] - schur(i, j)
        });
        // Z = S_f^-1 P_J and the capacitance I + E Z_J
        let mut zm = vec![0.0; n * m];
        for (col, &j) in dofs.iter().enumerate() {
            zm[col * n + j] = 1.0;
        }
        parts.solver.solve_columns(&mut zm, m);
        let zj = Mat::<f64>::from_fn(m, m, |a, b| zm[b * n + dofs[a]]);
        let mut cap = &e * &zj;
        for a in 0..m {
            cap[(a, a)] += 1.0;
        }
        Some(Correction {
            dofs,
            e,
            z: zm,
            capacitance: cap.partial_piv_lu(),
        })
    }

    /// y := y - Z (I + E Z_J)^-1 E y_J, for y = S_f^-1 r (see the module documentation).
    pub fn apply(&self, y: &mut [f64]) {
        let m = self.dofs.len();
        let n = y.len();
        let yj = Mat::<f64>::from_fn(m, 1, |a, _| y[self.dofs[a]]);
        let mut c = &self.e * &yj;
        self.capacitance.solve_in_place(c.as_mut());
        for (col, zc) in self.z.chunks_exact(n).enumerate() {
            let w = c[(col, 0)];
            if w != 0.0 {
                y.iter_mut().zip(zc).for_each(|(v, z)| *v -= z * w);
            }
        }
    }
}

/// The displacement dofs of chain block `b`'s column (its B rows; the pattern is structurally
/// symmetric, so also its C columns).
fn displacement_rows(k: &CscMatrix, b: usize, in_chain: &[bool]) -> Vec<usize> {
    let p = &k.pattern;
    let mut rows: Vec<usize> = (b..b + 3)
        .flat_map(|col| {
            p.row_idx[p.col_ptr[col]..p.col_ptr[col + 1]]
                .iter()
                .copied()
        })
        .filter(|&i| !in_chain[i])
        .collect();
    rows.sort_unstable();
    rows.dedup();
    rows
}

pub fn mul3(m: &[f64; 9], v: &[f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| m[3 * i] * v[0] + m[3 * i + 1] * v[1] + m[3 * i + 2] * v[2])
}
