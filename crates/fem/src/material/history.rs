//! Gauss-point history: storage of an element's points and the change of reference frame.
//!
//! Every law keeps a fixed number of f64 per Gauss point ([`super::Constitutive::history_len`]);
//! an element with n_gp points holds n_gp blocks, point q at `q * len .. (q + 1) * len`, in the
//! order of the element's Gauss rule. Every value of every law here belongs to a symmetric
//! tensor of the *reference* configuration stored as a Voigt block of 6
//! ([`super::sym`], [11, 22, 33, 12, 23, 13], Pa); the layout of the viscoelastic rubber is
//! [S0 (6), h_1 (6), ..., h_n (6)] (see [`super::prony`]); neo-Hooke holds none.
//!
//! All entries are zero in the undeformed, unloaded state: a fresh history is `vec![0.0; len]`.

use super::sym::{congruence, Sym};
use crate::solid::tensor::M3;

/// The previous (read) and the new (written) history of the Gauss points of one element.
#[derive(Debug)]
pub struct History<'a> {
    /// History at the start of the step, n_gp x history_len values.
    pub prev: &'a [f64],
    /// History at the end of the step, written by the update, same length.
    pub next: &'a mut [f64],
}

impl History<'static> {
    /// The empty history of a law without state (neo-Hooke).
    pub fn none() -> Self {
        History {
            prev: &[],
            next: &mut [],
        }
    }
}

/// Carry a history to a reference frame rotated by `r` (an orthogonal 3x3): every symmetric
/// tensor block X becomes R X R^T. If material points of one frame sit at X' = R X in the
/// other (the circumferential rings of a revolved tire), then F' = R F R^T for the same
/// deformation, and the rotated history with F' reproduces the rotated stress. `hist` is any
/// number of whole Voigt blocks (one Gauss point or a whole element).
pub fn rotate_history(hist: &mut [f64], r: &M3) {
    assert!(
        hist.len().is_multiple_of(6),
        "a history is whole Voigt blocks of 6, got {} values",
        hist.len()
    );
    for block in hist.chunks_exact_mut(6) {
        let x: Sym = block.try_into().expect("chunks of 6");
        block.copy_from_slice(&congruence(r, &x));
    }
}
