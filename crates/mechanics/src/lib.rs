//! roadgrip-mechanics: the tire's solid mechanics core, shared by the static footprint, the
//! steady and transient rolling and the hydro coupling (thesis chapter 3.3, 4.2.1).
//!
//! Total-Lagrangian finite strain: a [`model::Model`] of rubber elements, rebar membranes,
//! follower pressure and penalty contact with a road ([`road`]: plane or height field) with
//! Coulomb friction ([`contact`]), assembled in parallel ([`assembly`]) and
//! solved by Newton-Raphson with line search, generic over the problem ([`newton`]), the static
//! load path with its cut-back one user of it ([`load_path`]); the tire as
//! such a model ([`tire`]); the contact patch as a print would show it ([`patch`]); the half-turn symmetry of a tire
//! on a plane road, which halves the unknowns of the static footprint ([`symmetry`]); the
//! explicit central-difference solver of the transient rolling ([`explicit`]).

pub mod assembly;
pub mod contact;
pub mod contact_edge;
pub mod explicit;
pub mod krylov;
pub mod load_path;
pub mod membrane_forces;
pub mod meshgen;
pub mod model;
pub mod newton;
pub mod patch;
pub mod road;
pub mod symmetry;
pub mod tire;
pub mod toy;
