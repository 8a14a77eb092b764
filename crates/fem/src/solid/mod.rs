//! Finite-strain solid mechanics kernels (total Lagrangian): the rubber continuum (hex8 and
//! wedge6 with mean dilatation), embedded rebar as fibre membranes, follower pressure on faces.
//!
//! Every kernel returns the internal-force vector of its element (local dof `3 a + i`) and,
//! on request, its consistent tangent (row-major 3N x 3N), ready for
//! [`crate::sparse::ElementPositions`]. The residual convention is R = f_int - f_ext.

pub mod continuum;
pub mod follower;
pub mod membrane;
pub mod tensor;

pub use crate::material::NeoHooke;
pub use continuum::{solid_element, solid_element_with, ElementStress, Inverted, Volumetric};
pub use follower::pressure_face;
pub use membrane::{fibre_direction, fibre_membrane, surface_basis, FibreLayer};
