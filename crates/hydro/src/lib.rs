//! roadgrip-hydro: stage 6, the wet pavement (thesis chapters 6-7).
//!
//! - [`empirical`]: the hydroplaning-speed correlations of thesis 6.4 (NASA, Horne, Gallaway,
//!   Agarwal-Henry, Huebner, PAVDRN, Wambold) and Gallaway's water-depth equation.
//! - [`fluid`]: the Eulerian water/void solver: weakly compressible water, geometric VOF with
//!   PLIC ([`plic`]) on a MAC grid ([`grid`]), explicit under a CFL limit.
//! - [`body`]: a moving closed triangle surface (rigid wheel, later the FE tire) enforcing its
//!   velocity on the cells it cuts and receiving the water pressure as nodal forces.
//! - Cases: [`dambreak`], [`still_water`], [`rigid_tire`]: the rigid tire ([`tire_body`]) is
//!   the structure stage's loaded FE tire ([`footprint_body`], its open rim side closed by
//!   [`cap`]) or the geometric plane-cut tire ([`tire_surface`]); [`synthetic_footprint`] is
//!   a footprint state with a known answer for checks. [`cli`] holds the command line shared
//!   by `hydroplane` and `roadgrip`.

pub mod body;
pub mod cap;
pub mod cli;
pub mod dambreak;
pub mod empirical;
pub mod error;
pub mod fluid;
pub mod footprint_body;
pub mod grid;
pub mod memory;
pub mod plic;
pub mod rigid_tire;
pub mod runner;
pub mod stage;
pub mod still_water;
pub mod synthetic_footprint;
pub mod tire_body;
pub mod tire_surface;

pub use error::Error;
