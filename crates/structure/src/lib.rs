//! roadgrip-structure: the tire's structural mechanics, stage 3 (thesis chapter 3.3, 4.2.1).
//!
//! Implicit finite-strain statics: a [`model::Model`] of rubber elements (neo-Hookean, mean
//! dilatation), rebar membranes, follower pressure and penalty contact with a rigid road,
//! assembled in parallel ([`assembly`]) and solved by Newton-Raphson with line search and
//! load-step cut-back ([`newton`]).

pub mod assembly;
pub mod ccx_deck;
pub mod ccx_footprint;
pub mod ccx_results;
pub mod cli;
pub mod contact_edge;
pub mod footprint;
pub mod membrane_forces;
pub mod meshgen;
pub mod model;
pub mod newton;
pub mod output;
pub mod tire;
pub mod toy;
