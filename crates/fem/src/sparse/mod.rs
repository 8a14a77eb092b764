//! Sparse matrices assembled from elements and solved with faer's direct solvers.
//!
//! The pattern is built once from the element connectivity ([`SparsityPattern`]); each
//! element's local-to-global value positions are precomputed ([`ElementPositions`]), so an
//! assembly pass is a gather-free scatter of element matrices into a flat value array
//! ([`CscMatrix`]). The solver ([`DirectSolver`]) does the symbolic factorisation once per
//! pattern and reuses it for every numeric factorisation (every Newton iteration, every time
//! step).
//! Where a symmetry ties dofs together, [`Reduction`] restricts the system to the free ones.

mod assemble;
mod matrix;
mod nested_dissection;
mod pattern;
mod reduction;
mod solver;

pub use assemble::{assemble_items, Items, Local};
pub use matrix::CscMatrix;
pub use nested_dissection::nested_dissection_dofs;
pub use pattern::{ElementPositions, SparsityPattern};
pub use reduction::{Reduction, Tie};
pub use solver::{DirectSolver, Factorisation, FillOrdering, SolverError};
