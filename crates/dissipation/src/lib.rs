//! roadgrip-dissipation: stage 4 of the chain (thesis 4.2.2, eq. 4.36-4.40). From a steady
//! `rolling` state it forms the heat the rolling tire generates and puts it on the thermal
//! stage's cross-section as a `heat-source` state:
//! - the energy the rubber's Maxwell dashpots lose per revolution in each ring of elements,
//!   over the time of one revolution (eq. 4.40), carried from the rolling mesh's section onto
//!   the thermal mesh's cells without losing any (`roadgrip_fem::section`, [`viscous`]);
//! - the frictional power mu p |v_slip| of the contact patch, averaged over the revolution onto
//!   the tread faces and shared between tire and road by their thermal effusivities
//!   ([`friction`]).
//!
//! One entry point, [`stage::run`] with a typed [`stage::Config`]; `dissipate` and `roadgrip`
//! call it the same way ([`cli`] only parses into the config).

pub mod cli;
pub mod friction;
mod output;
pub mod stage;
pub mod viscous;

pub use stage::{run, Config, Error};
