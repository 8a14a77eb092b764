//! roadgrip-fem: the finite-element machinery several stages share.

pub mod axisym;
pub mod inp;
pub mod material;
pub mod section;
pub mod shape;
pub mod solid;
pub mod sparse;
pub mod vtu;
