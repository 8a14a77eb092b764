//! Memory of a flow before it is allocated: the arrays of [`crate::fluid::Fluid`] (volume
//! fraction, mass, pressure per cell, 8 bytes each; two face velocity sets of `dim` components;
//! volume and mass fluxes per face; three flag bytes per cell) and, with a body, the rasterized
//! body field (solid fraction, velocity, normal: 7 numbers per cell) held twice (the placed
//! body and the field at one speed).

use crate::grid::Grid;
use crate::Error;

/// Bytes a flow on `grid` takes, with a body field when `with_body`.
pub fn flow_bytes(grid: &Grid, with_body: bool) -> f64 {
    let cells = grid.n.iter().map(|&n| n as f64).product::<f64>();
    let per_cell = 8.0 * (3.0 + 2.0 * grid.dim as f64 + 2.0) + 3.0;
    let body = if with_body { 2.0 * 8.0 * 7.0 } else { 0.0 };
    cells * (per_cell + body)
}

/// Refuse a grid this machine cannot hold, naming the option that sized it (`field`).
pub fn check(field: &str, grid: &Grid, with_body: bool) -> Result<(), Error> {
    let n = &grid.n[..grid.dim];
    let what = format!(
        "a grid of {} cells",
        n.iter()
            .map(|n| n.to_string())
            .collect::<Vec<_>>()
            .join(" x ")
    );
    roadgrip_state::memory::check_fits(&what, flow_bytes(grid, with_body))
        .map_err(|problem| Error::input(field, problem))
}
