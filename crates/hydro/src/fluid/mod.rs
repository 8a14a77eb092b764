//! The weakly compressible water/void solver on the MAC grid of [`Grid`].
//!
//! Unknowns: water volume fraction `f` and water mass per cell volume `m` (kg/m^3) at cell
//! centres, face velocities `u[d]`. Water obeys the linear equation of state
//! p = c^2 (rho_w - rho_0), rho_w = m / f (weakly compressible; the sound speed `c` is a
//! parameter, by default ten times the case's largest flow speed so that the Mach number stays
//! below 0.1 and density varies by under 1 %); the void carries p = 0. One explicit step:
//!
//! 1. momentum on faces touching water: du/dt = -(u.grad)u - grad p / rho_0 + g + nu lap u
//!    (first-order upwind advection); across the free surface the pressure gradient uses the
//!    interface distance (ghost fluid, p = 0 at the PLIC interface), which makes a flat
//!    hydrostatic surface an exact discrete equilibrium; one layer of faces beyond the water
//!    is filled by extrapolation; faces cut by a body blend to the body velocity by the solid
//!    fraction (immersed boundary);
//! 2. geometric VOF advection of `f` and `m` (Weymouth & Yue 2010): direction split, PLIC
//!    fluxes with Youngs normals, the dilatation term `c_i (du/dx) dt` with c_i = [f_i > 1/2]
//!    frozen over the step; water mass moves with the water volume it belongs to, so the total
//!    mass changes only by what crosses the boundary (to round-off);
//! 3. pressure from the equation of state.
//!
//! The step size follows the acoustic-advective CFL limit dt = CFL dx / (c + |u|max) and the
//! viscous limit; a step that ends above the advective limit 1/2 or with a non-finite value is
//! an [`Error::Unstable`](crate::Error::Unstable).
//!
//! The modules: `params` (parameters and the body field), `state` (setting up and reading
//! the flow), `step` (one step: its size and phases), `activity` (where the water is, so
//! empty regions cost nothing), `momentum` (step 1), `extrapolate` (the velocities beyond
//! the water), `boundary` (what box sides and bodies impose), `vof` (step 2) and `eos`
//! (step 3).

mod activity;
mod boundary;
mod eos;
mod extrapolate;
mod momentum;
mod params;
mod state;
mod step;
#[cfg(test)]
mod tests;
mod vof;

pub use params::{BodyField, Params};

use crate::grid::Grid;

/// Fractions below this count as empty.
const EMPTY: f64 = 1e-12;
/// Fractions above this count as full in the fluxes (the bulk of the water sits at 1 minus
/// a few round-off units after each sweep; a plane reconstruction there is wasted work).
const FULL: f64 = 1.0 - 1e-12;
/// Fewest cells a parallel task gets: smaller grids run each loop on one thread, since a
/// fork-join there costs about as much as it saves, and on a busy machine every join waits for
/// a descheduled thread (the 2D dam break at N = 48 took twice as long on two threads as on one
/// at load 11).
const MIN_TASK_CELLS: usize = 32_768;

/// Chunks of `chunk_len` cells per parallel task.
#[inline]
fn min_chunks(chunk_len: usize) -> usize {
    (MIN_TASK_CELLS / chunk_len.max(1)).max(1)
}

/// Cell classes.
const DRY: u8 = 0;
const WET: u8 = 1;
const SOLID: u8 = 2;

/// The flow state and its scratch space.
pub struct Fluid {
    pub grid: Grid,
    pub params: Params,
    /// Water volume fraction per cell.
    pub f: Vec<f64>,
    /// Water mass per cell volume, kg/m^3.
    pub m: Vec<f64>,
    /// Pressure (gauge), Pa.
    pub p: Vec<f64>,
    /// Face velocities per component, m/s. A step sizes itself by the largest of them as the
    /// previous step left them; after writing them directly (other than through
    /// [`Fluid::set_uniform_velocity`]) call [`Fluid::velocities_changed`].
    pub u: [Vec<f64>; 3],
    pub body: Option<BodyField>,
    pub time: f64,
    pub steps: u64,
    /// Initial water mass (2D: per metre of depth), kg.
    pub mass0: f64,
    /// Net mass that entered through the boundary, kg.
    pub mass_in: f64,
    /// Largest excursion of f outside [0, 1] before clipping.
    pub excursion: f64,
    /// Largest face speed after the last step (m/s), while `u` is unchanged since.
    speed: Option<f64>,
    /// Wall time spent in momentum, extrapolation, advection and pressure, s.
    pub phase_s: [f64; 4],
    kind: Vec<u8>,
    un: [Vec<f64>; 3],
    /// Volume (fraction of a cell) and mass (kg/m^3 x cell) through each face in a sweep.
    vflux: Vec<f64>,
    mflux: Vec<f64>,
    cflag: Vec<bool>,
    /// Per plane of the outer (vertical) axis: water there or within one plane.
    near: Vec<bool>,
    /// Per plane of the outer axis: it holds water (at the start of the step).
    plane_wet: Vec<bool>,
    /// Per row of cells (pencil along x, index j + n_y k): the x range [lo, hi) of its cells
    /// holding water (at the start of the step).
    span: Vec<(usize, usize)>,
    /// Per row: the x range the step may touch: the spans of the row and its 8 (2D: 2)
    /// neighbour rows (with the cells an inflow side fills), widened by 2 cells (each sweep
    /// moves water by at most one cell).
    ext: Vec<(usize, usize)>,
    /// Visit every row in full (the reference the row ranges are checked against).
    whole_rows: bool,
    /// Per cell: it or a face neighbour is wet (fast rejection in the extrapolation).
    wet_near: Vec<bool>,
}
