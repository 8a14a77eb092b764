//! The command line of `tire-heat` (and `roadgrip tire-heat`): its arguments, parsed into the
//! stage's [`crate::stage::Config`], and the run they drive.

mod args;

pub use args::Args;

use crate::Error;
use roadgrip_state::summary::Summary;

/// Run the stage as the arguments say: solve, write every file into `args.out`, return the
/// summary.
pub fn run(args: &Args) -> Result<Summary, Error> {
    crate::stage::run(&args.config()?, &args.out)
}
