//! Constitutive laws of the rubber at a Gauss point, with history.
//!
//! A law is updated once per Gauss point and step: it receives the deformation gradient F
//! (3x3, reference to current) and the point's *previous* history, writes the *new* history
//! and returns a [`PointStress`], from which the continuum kernel
//! ([`crate::solid::solid_element_with`]) forms the force and the algorithmic tangent. Every law
//! here splits the energy into a volumetric part U(J) = K/2 (J - 1)^2, which the kernel
//! evaluates (at the mean dilatation or per point), and an isochoric part, which the law
//! evaluates; so the law returns only isochoric quantities.
//!
//! Tangent convention: the algorithmic isochoric spatial tangent of every law here has the
//! structured neo-Hookean form
//!
//! c_alg = 2/3 mu_alg tr(b) (I_sym - 1/3 1 x 1) - 2/3 (tau_alg x 1 + 1 x tau_alg),
//!
//! (b = F F^T, I_sym the symmetric fourth-order identity), while the geometric stiffness and the
//! force use the total isochoric Kirchhoff stress `tau`. For neo-Hooke tau_alg = tau and
//! mu_alg = G J^(-2/3); for the viscoelastic rubber both are the instantaneous values times
//! the algorithmic factor g_alg (see [`prony`]).
//!
//! - [`NeoHooke`]: the elastic (long-term or relaxed) solid, no history.
//! - [`Viscoelastic`]: the finite-strain Prony-series rubber (Simo 1987; Kaliske & Rothert
//!   1997) with the WLF shift of its relaxation times; its per-step coefficients are a
//!   [`ViscoelasticStep`], the object the kernel updates with.
//! - [`history`]: the per-point layout, and its rotation between reference frames.

pub mod history;
pub mod neo_hooke;
pub mod prony;
pub mod sym;

pub use history::{rotate_history, History};
pub use neo_hooke::NeoHooke;
pub use prony::{MaterialError, Viscoelastic, ViscoelasticStep, MAX_TERMS};

use crate::solid::tensor::M3;

/// The isochoric response of a Gauss point after its update.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointStress {
    /// Total isochoric Kirchhoff stress tau = F S_iso F^T (Pa, spatial, symmetric); the
    /// Cauchy stress is tau / J plus the volumetric pressure.
    pub tau: M3,
    /// The Kirchhoff-like stress of the material tangent, tau_alg (Pa).
    pub tau_alg: M3,
    /// The shear modulus of the material tangent, mu_alg (Pa), already carrying J^(-2/3).
    pub mu_alg: f64,
    /// tr(b) = tr(F F^T), which the tangent needs and the law has formed.
    pub tr_b: f64,
    /// Isochoric energy density per unit reference volume (J/m^3) whose gradient is the
    /// isochoric stress: the stored energy for an elastic law, the incremental potential of the
    /// step (up to a constant) for an inelastic one; the kernel sums it into
    /// [`crate::solid::ElementStress::energy`].
    pub energy: f64,
}

/// A constitutive law the continuum kernel can update at its Gauss points.
pub trait Constitutive {
    /// Bulk modulus K of the volumetric energy U(J) = K/2 (J - 1)^2, Pa.
    fn bulk_modulus(&self) -> f64;
    /// Number of history values (f64) per Gauss point; fixed for a law.
    fn history_len(&self) -> usize;
    /// Update Gauss point `q` of its element (a law whose step differs between points uses
    /// it, as the transport of steady rolling does): deformation gradient `f`, previous
    /// history `prev`, new history written to `next` (both `history_len()` long). No
    /// allocation.
    fn update(&self, q: usize, f: &M3, prev: &[f64], next: &mut [f64]) -> PointStress;
    /// Dissipation rate of a Gauss point with history `hist` (as `update` wrote it), W per m^3
    /// of reference volume; zero for an elastic law.
    fn dissipation_rate(&self, hist: &[f64]) -> f64;
}
