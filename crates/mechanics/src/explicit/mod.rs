//! The explicit solver (thesis 4.2.1.2): central differences with a lumped mass over one-point
//! hexahedra with hourglass control, the rubber's Prony history at every element centre, the
//! rebar cords, the follower inflation pressure, prescribed drives (the rim) and nodal contact
//! with the moving road (plane or texture) with Coulomb friction; the energy balance every step.
//!
//! Reading order: [`point_element`] (the element), [`rubber`] (the law at its centre),
//! [`solids`] and [`rebar`] (the sets of elements and cords), [`mass`], [`prescribed`],
//! [`road_contact`], [`stable_step`], [`gather`] and [`central`] (the driver and its energy
//! account).

pub mod central;
pub mod gather;
pub mod mass;
pub mod point_element;
pub mod prescribed;
pub mod rebar;
pub mod road_contact;
pub mod rubber;
pub mod solids;
pub mod stable_step;

pub use central::{Energies, Explicit, Parts, Reaction, Unstable};
pub use prescribed::{Motion, Prescribed};
pub use road_contact::{LoadServo, RoadContact};
pub use rubber::Rubber;
pub use solids::Solids;
pub use stable_step::{stable_step, StableStep, StepInputs};
