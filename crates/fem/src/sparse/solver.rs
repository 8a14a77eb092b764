//! Sparse direct solvers from faer: Cholesky (LL^T) for symmetric positive definite systems,
//! Bunch-Kaufman LBL^T (pivoting inside each supernode) on the same analysis for symmetric
//! indefinite ones, LU with partial pivoting for unsymmetric ones (a follower pressure,
//! convection). The symbolic factorisation (fill-reducing ordering, elimination tree,
//! supernodes) is done once per pattern; each `factor` call reuses it.

use super::{CscMatrix, SparsityPattern};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::linalg::solvers::Solve;
use faer::perm::PermRef;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, IntranodeLbltRef, LltRef, SymbolicCholesky, SymmetricOrdering,
};
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par, Side};

/// Which factorisation to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Factorisation {
    /// LL^T of a symmetric positive definite matrix (only the upper triangle is read).
    Cholesky,
    /// LU with partial pivoting of a general square matrix.
    Lu,
}

/// The fill-reducing ordering of the Cholesky factorisation.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum FillOrdering {
    /// Approximate minimum degree (faer's default).
    Amd,
    /// A given permutation (for example a nested dissection of the mesh): `perm[new] = old`.
    Custom(Vec<usize>),
}

/// What can go wrong in a factorisation.
#[derive(Debug, thiserror::Error)]
pub enum SolverError {
    #[error("symbolic factorisation failed: {0}")]
    Symbolic(String),
    #[error("the matrix is not positive definite (Cholesky failed: {0}); an unconstrained rigid-body mode, an inverted element or a negative coefficient")]
    NotPositiveDefinite(String),
    #[error("LU factorisation failed: {0} (singular matrix)")]
    Singular(String),
    #[error("the ordering is not a permutation of 0..{0}")]
    BadOrdering(usize),
}

enum Numeric {
    None,
    Cholesky(Vec<f64>),
    /// L values, the subdiagonal of the block-diagonal B, the pivoting permutation.
    Lblt {
        values: Vec<f64>,
        subdiag: Vec<f64>,
        forward: Vec<usize>,
        inverse: Vec<usize>,
    },
    Lu(Box<Lu<usize, f64>>),
}

enum Symbolic {
    Cholesky(Box<SymbolicCholesky<usize>>),
    Lu(SymbolicLu<usize>),
}

/// faer's view of `a` on the analysed pattern (`n`, `col_ptr`, `row_idx`).
fn view<'a>(
    n: usize,
    col_ptr: &'a [usize],
    row_idx: &'a [usize],
    a: &'a CscMatrix,
) -> SparseColMatRef<'a, usize, f64> {
    assert_eq!(
        a.pattern.n, n,
        "matrix of another size than the analysed pattern"
    );
    SparseColMatRef::new(
        SymbolicSparseColMatRef::new_checked(n, n, col_ptr, None, row_idx),
        &a.values,
    )
}

/// A direct solver bound to one sparsity pattern.
pub struct DirectSolver {
    n: usize,
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    symbolic: Symbolic,
    numeric: Numeric,
}

impl DirectSolver {
    /// Analyse the pattern: fill-reducing ordering and symbolic factorisation.
    pub fn new(
        pattern: &SparsityPattern,
        kind: Factorisation,
        ordering: FillOrdering,
    ) -> Result<Self, SolverError> {
        let sym = SymbolicSparseColMatRef::new_checked(
            pattern.n,
            pattern.n,
            &pattern.col_ptr,
            None,
            &pattern.row_idx,
        );
        let symbolic = match kind {
            Factorisation::Cholesky => {
                let inverse: Vec<usize>;
                let perm = match &ordering {
                    FillOrdering::Amd => None,
                    FillOrdering::Custom(fwd) => {
                        let mut inv = vec![usize::MAX; pattern.n];
                        if fwd.len() != pattern.n {
                            return Err(SolverError::BadOrdering(pattern.n));
                        }
                        for (new, &old) in fwd.iter().enumerate() {
                            if old >= pattern.n || inv[old] != usize::MAX {
                                return Err(SolverError::BadOrdering(pattern.n));
                            }
                            inv[old] = new;
                        }
                        inverse = inv;
                        Some(PermRef::new_checked(fwd, &inverse, pattern.n))
                    }
                };
                let ord = perm.map_or(SymmetricOrdering::Amd, SymmetricOrdering::Custom);
                let s = factorize_symbolic_cholesky(sym, Side::Upper, ord, Default::default())
                    .map_err(|e| SolverError::Symbolic(format!("{e:?}")))?;
                Symbolic::Cholesky(Box::new(s))
            }
            Factorisation::Lu => Symbolic::Lu(
                SymbolicLu::try_new(sym).map_err(|e| SolverError::Symbolic(format!("{e:?}")))?,
            ),
        };
        Ok(DirectSolver {
            n: pattern.n,
            col_ptr: pattern.col_ptr.clone(),
            row_idx: pattern.row_idx.clone(),
            symbolic,
            numeric: Numeric::None,
        })
    }

    /// Numeric factorisation of `a` (which must be on the pattern given to `new`).
    pub fn factor(&mut self, a: &CscMatrix) -> Result<(), SolverError> {
        let mut values = self.take_values();
        let mat = view(self.n, &self.col_ptr, &self.row_idx, a);
        self.numeric = match &self.symbolic {
            Symbolic::Cholesky(s) => {
                values.resize(s.len_val(), 0.0);
                let par = faer::get_global_parallelism();
                let mut mem =
                    MemBuffer::new(s.factorize_numeric_llt_scratch::<f64>(par, Default::default()));
                s.factorize_numeric_llt::<f64>(
                    &mut values,
                    mat,
                    Side::Upper,
                    LltRegularization::default(),
                    par,
                    MemStack::new(&mut mem),
                    Default::default(),
                )
                .map_err(|e| SolverError::NotPositiveDefinite(format!("{e:?}")))?;
                Numeric::Cholesky(values)
            }
            Symbolic::Lu(s) => {
                let lu = Lu::try_new_with_symbolic(s.clone(), mat)
                    .map_err(|e| SolverError::Singular(format!("{e:?}")))?;
                Numeric::Lu(Box::new(lu))
            }
        };
        Ok(())
    }

    /// The storage of the last factor, emptied for the next one (so that two factors of a
    /// large 3D system are never held at once).
    fn take_values(&mut self) -> Vec<f64> {
        let mut v = match std::mem::replace(&mut self.numeric, Numeric::None) {
            Numeric::Cholesky(v) | Numeric::Lblt { values: v, .. } => v,
            Numeric::None | Numeric::Lu(_) => Vec::new(),
        };
        v.clear();
        v
    }

    /// Numeric factorisation of a symmetric, possibly indefinite `a` (upper triangle read):
    /// Bunch-Kaufman LBL^T with 1x1 and 2x2 pivots chosen inside each supernode, on the
    /// Cholesky analysis of `new` (same fill, about the cost of a Cholesky). It does not fail on
    /// an indefinite matrix; a singular one shows as a non-finite or huge solution. With the
    /// LU analysis this is the LU factorisation.
    pub fn factor_indefinite(&mut self, a: &CscMatrix) -> Result<(), SolverError> {
        if matches!(self.symbolic, Symbolic::Lu(_)) {
            return self.factor(a);
        }
        let mut values = self.take_values();
        let mat = view(self.n, &self.col_ptr, &self.row_idx, a);
        let Symbolic::Cholesky(s) = &self.symbolic else {
            unreachable!("LU analyses go to `factor` above")
        };
        values.resize(s.len_val(), 0.0);
        let mut subdiag = vec![0.0; self.n];
        let mut forward = vec![0usize; self.n];
        let mut inverse = vec![0usize; self.n];
        let par = faer::get_global_parallelism();
        let mut mem = MemBuffer::new(
            s.factorize_numeric_intranode_lblt_scratch::<f64>(par, Default::default()),
        );
        s.factorize_numeric_intranode_lblt::<f64>(
            &mut values,
            &mut subdiag,
            &mut forward,
            &mut inverse,
            mat,
            Side::Upper,
            par,
            MemStack::new(&mut mem),
            Default::default(),
        );
        self.numeric = Numeric::Lblt {
            values,
            subdiag,
            forward,
            inverse,
        };
        Ok(())
    }

    /// Stored entries of the Cholesky factor L (the fill), or `None` for LU (its fill is known
    /// only after the numeric factorisation).
    pub fn factor_entries(&self) -> Option<usize> {
        match &self.symbolic {
            Symbolic::Cholesky(s) => Some(s.len_val()),
            Symbolic::Lu(_) => None,
        }
    }

    /// Drop the factorisation held (its storage too).
    pub fn clear(&mut self) {
        self.numeric = Numeric::None;
    }

    /// Whether a factorisation is held (the last `factor` or `factor_indefinite` succeeded).
    pub fn is_factored(&self) -> bool {
        !matches!(self.numeric, Numeric::None)
    }

    /// Solve A x = b in place (b becomes x) with the last factorisation.
    ///
    /// # Panics
    /// If `factor` has not succeeded yet.
    pub fn solve(&self, b: &mut [f64]) {
        self.solve_columns(b, 1);
    }

    /// Solve A X = B in place for `columns` right-hand sides stored one after the other in `b`
    /// (column-major, n x columns; blocked, so faster than one solve per column).
    ///
    /// # Panics
    /// If `factor` has not succeeded yet.
    pub fn solve_columns(&self, b: &mut [f64], columns: usize) {
        assert_eq!(b.len(), self.n * columns);
        let rhs = MatMut::from_column_major_slice_mut(b, self.n, columns);
        match (&self.symbolic, &self.numeric) {
            (Symbolic::Cholesky(s), Numeric::Cholesky(values)) => {
                let par = faer::get_global_parallelism();
                let mut mem = MemBuffer::new(s.solve_in_place_scratch::<f64>(columns, par));
                LltRef::new(s, values).solve_in_place_with_conj(
                    Conj::No,
                    rhs,
                    par,
                    MemStack::new(&mut mem),
                );
            }
            (
                Symbolic::Cholesky(s),
                Numeric::Lblt {
                    values,
                    subdiag,
                    forward,
                    inverse,
                },
            ) => {
                let par = faer::get_global_parallelism();
                let mut mem = MemBuffer::new(s.solve_in_place_scratch::<f64>(columns, par));
                let perm = PermRef::new_checked(forward, inverse, self.n);
                IntranodeLbltRef::new(s, values, subdiag, perm).solve_in_place_with_conj(
                    Conj::No,
                    rhs,
                    par,
                    MemStack::new(&mut mem),
                );
            }
            (Symbolic::Lu(_), Numeric::Lu(lu)) => lu.solve_in_place(rhs),
            _ => panic!("DirectSolver::solve called before a successful factor"),
        }
    }

    /// Run single-threaded or with all cores (faer's global setting).
    pub fn set_threads(threads: usize) {
        faer::set_global_parallelism(if threads <= 1 {
            Par::Seq
        } else {
            Par::rayon(threads)
        });
    }
}

#[cfg(test)]
mod tests {
    use super::super::{ElementPositions, SparsityPattern};
    use super::*;
    use std::sync::Arc;

    /// 1D bar elements of a chain of n nodes, stiffness [[1, -1], [-1, 1]] (+ a convection
    /// term c [[-1, 1], [-1, 1]] / 2 for an unsymmetric matrix).
    fn chain(n: usize, c: f64) -> (CscMatrix, Vec<[u32; 2]>) {
        let els: Vec<[u32; 2]> = (0..n as u32 - 1).map(|i| [i, i + 1]).collect();
        let p = Arc::new(SparsityPattern::from_elements(
            n,
            1,
            els.iter().map(|e| &e[..]),
        ));
        let pos = ElementPositions::new(&p, 1, els.iter().map(|e| &e[..]));
        let mut a = CscMatrix::zeros(p);
        a.assemble(&pos, |_, out| {
            out.copy_from_slice(&[1.0 - 0.5 * c, -1.0 + 0.5 * c, -1.0 - 0.5 * c, 1.0 + 0.5 * c]);
        });
        (a, els)
    }

    /// max |A x - b|.
    fn max_residual(a: &CscMatrix, x: &[f64], b: &[f64]) -> f64 {
        let mut r = vec![0.0; b.len()];
        a.mul_vec(x, &mut r);
        r.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    }

    /// Check that Cholesky refuses `a`, solve A x = b by LBL^T and return max |A x - b|.
    fn indefinite_solve(s: &mut DirectSolver, a: &CscMatrix, b: &[f64]) -> f64 {
        assert!(s.factor(a).is_err(), "Cholesky of an indefinite matrix");
        s.factor_indefinite(a).unwrap();
        let mut x = b.to_vec();
        s.solve(&mut x);
        max_residual(a, &x, b)
    }

    #[test]
    fn test_poisson_1d_linear_solution_is_exact() {
        // -u'' = 0 on a chain with u(0) = 0, u(L) = 1: u is linear in the node index.
        for ordering in [
            FillOrdering::Amd,
            FillOrdering::Custom((0..50).rev().collect()),
        ] {
            let (mut a, _) = chain(50, 0.0);
            let mut b = vec![0.0; 50];
            a.constrain(0, 0.0, 1.0, &mut b);
            a.constrain(49, 1.0, 1.0, &mut b);
            let mut s = DirectSolver::new(&a.pattern, Factorisation::Cholesky, ordering).unwrap();
            s.factor(&a).unwrap();
            s.solve(&mut b);
            for (i, u) in b.iter().enumerate() {
                assert!((u - i as f64 / 49.0).abs() < 1e-12, "node {i}: {u}");
            }
        }
    }

    #[test]
    fn test_lu_solves_an_unsymmetric_system_to_round_off() {
        let (mut a, _) = chain(40, 0.8);
        let mut b: Vec<f64> = (0..40).map(|i| (i as f64 * 0.3).sin()).collect();
        a.constrain(0, 0.5, 1.0, &mut b);
        let rhs = b.clone();
        let mut s = DirectSolver::new(&a.pattern, Factorisation::Lu, FillOrdering::Amd).unwrap();
        s.factor(&a).unwrap();
        s.solve(&mut b);
        let err = max_residual(&a, &b, &rhs);
        assert!(err < 1e-10, "residual {err}");
    }

    #[test]
    fn test_lblt_solves_a_symmetric_indefinite_system_that_cholesky_refuses() {
        // the chain's Laplacian shifted by -0.5 I has negative eigenvalues (its spectrum is in
        // [0, 4]); with the ends held it is symmetric indefinite and nonsingular
        let n = 60;
        let (mut a, _) = chain(n, 0.0);
        let p = a.pattern.clone();
        for i in 0..n {
            let pos = p.position(i, i).unwrap();
            a.values[pos] -= 0.5;
        }
        let mut b: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).cos()).collect();
        a.constrain(0, 0.0, 1.0, &mut b);
        a.constrain(n - 1, 0.0, 1.0, &mut b);
        let rhs = b;
        let mut s = DirectSolver::new(&p, Factorisation::Cholesky, FillOrdering::Amd).unwrap();
        let err = indefinite_solve(&mut s, &a, &rhs);
        assert!(err < 1e-10, "residual {err}");
    }

    #[test]
    fn test_lblt_solves_an_indefinite_3d_grid_laplacian() {
        // the graph Laplacian of a 14^3 grid (spectrum in [0, 12]) shifted by -0.7 I: large
        // enough for faer's supernodal factorisation, where the pivoting is inside supernodes
        let m = 14;
        let id = |i: usize, j: usize, k: usize| (i * m + j) * m + k;
        let mut edges = Vec::new();
        for i in 0..m {
            for j in 0..m {
                for k in 0..m {
                    if i + 1 < m {
                        edges.push([id(i, j, k) as u32, id(i + 1, j, k) as u32]);
                    }
                    if j + 1 < m {
                        edges.push([id(i, j, k) as u32, id(i, j + 1, k) as u32]);
                    }
                    if k + 1 < m {
                        edges.push([id(i, j, k) as u32, id(i, j, k + 1) as u32]);
                    }
                }
            }
        }
        let n = m * m * m;
        let p = Arc::new(SparsityPattern::from_elements(
            n,
            1,
            edges.iter().map(|e| &e[..]),
        ));
        let pos = ElementPositions::new(&p, 1, edges.iter().map(|e| &e[..]));
        let mut a = CscMatrix::zeros(p.clone());
        a.assemble(&pos, |_, out| out.copy_from_slice(&[1.0, -1.0, -1.0, 1.0]));
        for i in 0..n {
            a.values[p.position(i, i).unwrap()] -= 0.7;
        }
        let rhs: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
        let mut s = DirectSolver::new(&p, Factorisation::Cholesky, FillOrdering::Amd).unwrap();
        assert!(
            matches!(&s.symbolic, Symbolic::Cholesky(c)
                if matches!(c.raw(), faer::sparse::linalg::cholesky::SymbolicCholeskyRaw::Supernodal(_))),
            "the analysis is supernodal"
        );
        let err = indefinite_solve(&mut s, &a, &rhs);
        assert!(err < 1e-9, "residual {err}");
    }

    #[test]
    fn test_cholesky_refuses_a_singular_floating_system() {
        let (a, _) = chain(10, 0.0); // no constraint: rigid translation is a null vector
        let mut s =
            DirectSolver::new(&a.pattern, Factorisation::Cholesky, FillOrdering::Amd).unwrap();
        assert!(
            s.factor(&a).is_err() || {
                // round-off may let the factorisation pass with a tiny pivot; then the solve blows up
                let mut b = vec![1.0; 10];
                s.solve(&mut b);
                b.iter().any(|v| !v.is_finite() || v.abs() > 1e8)
            }
        );
    }
}
