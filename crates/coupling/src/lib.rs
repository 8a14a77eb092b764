//! roadgrip-coupling: hydro stage II, the water film and the deforming FE tire acting on each
//! other (thesis chapter 7), as `hydroplane tire`.
//!
//! - [`scheme`]: the partitioned quasi-steady coupling of the water solver and a deforming
//!   body, with the relaxation of [`relaxation`] (Aitken);
//! - [`wetted`]: the FE tire's outer surface as the water sees it, and the water's nodal
//!   forces mirrored back onto the whole tire;
//! - [`tire`]: the FE tire as the coupling's structure (static, the wheel load held by the
//!   axle, the road carrying what the water does not);
//! - [`point`]: one water speed; [`stage`]: the run's [`stage::Config`], the speeds and the
//!   hydroplaning speed; [`output`]: its files; [`cli`]: the `hydroplane` command line with
//!   `tire` beside stage I's subcommands.

pub mod cli;
pub mod error;
pub mod output;
pub mod point;
pub mod relaxation;
pub mod scheme;
pub mod stage;
pub mod tire;
pub mod wetted;

pub use error::Error;
