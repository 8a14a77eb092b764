//! What the box sides and a body impose on the velocities: the normal velocities on the boundary
//! faces, the ghost values beyond them, and the advecting velocity of faces touching a solid.

use super::{BodyField, Fluid, SOLID};
use crate::grid::{Grid, Side};

impl Fluid {
    pub(super) fn apply_normal_bc_all(&mut self) {
        for d in 0..self.grid.dim {
            apply_normal_bc(&self.grid, &self.params.sides, &mut self.u[d], d);
        }
    }
}

/// Advecting velocity of face `fi` of component `d` between cells `cl` and `cr` (either may
/// be missing at the boundary): the flow velocity, except where a face touches a solid cell:
/// there only the body's normal motion moves water (no penetration), and none when the body's
/// shape is fixed in space (the staircase normal -grad(phi) would otherwise turn a tangential
/// surface velocity into a spurious flux through the solid faces, which destabilised the
/// rigid-tire runs).
#[inline]
pub(super) fn adv_velocity(
    ud: &[f64],
    kind: &[u8],
    body: Option<&BodyField>,
    d: usize,
    fi: usize,
    cl: Option<usize>,
    cr: Option<usize>,
) -> f64 {
    let u = ud[fi];
    let Some(b) = body else { return u };
    let sl = cl.is_some_and(|c| kind[c] == SOLID);
    let sr = cr.is_some_and(|c| kind[c] == SOLID);
    if !(sl || sr) {
        return u;
    }
    if !(b.moves_normally || (sl && sr)) {
        return 0.0;
    }
    let (mut v, mut n) = (0.0, 0.0);
    for c in [cl, cr].into_iter().flatten() {
        if kind[c] == SOLID {
            let vb = b.velocity[c];
            let ns = b.normal[c];
            let vn = vb[0] * ns[0] + vb[1] * ns[1] + vb[2] * ns[2];
            v += if sl && sr { vb[d] } else { vn * ns[d] };
            n += 1.0;
        }
    }
    v / n
}

/// Velocity of component `d` at the neighbour faces of face `fi` along axis `e` (minus,
/// plus), with the ghost values of the boundary conditions outside the box.
#[allow(clippy::too_many_arguments)]
#[inline]
pub(super) fn neighbours(
    g: &Grid,
    sides: &[[Side; 2]; 3],
    u: &[Vec<f64>; 3],
    d: usize,
    e: usize,
    idx: [usize; 3],
    fi: usize,
    sf: [usize; 3],
    uf: f64,
) -> (f64, f64) {
    let nfe = if e == d { g.n[e] + 1 } else { g.n[e] };
    let ghost = |side: Side| -> f64 {
        if e == d {
            return uf;
        }
        match side {
            Side::SlipWall | Side::Outflow => uf,
            Side::NoSlipWall => -uf,
            Side::MovingWall(v) => 2.0 * v[d] - uf,
            Side::Inflow { velocity, .. } => 2.0 * velocity[d] - uf,
        }
    };
    let um = if idx[e] > 0 {
        u[d][fi - sf[e]]
    } else {
        ghost(sides[e][0])
    };
    let up = if idx[e] + 1 < nfe {
        u[d][fi + sf[e]]
    } else {
        ghost(sides[e][1])
    };
    (um, up)
}

/// Normal velocities on the boundary faces of component `d`.
fn apply_normal_bc(g: &Grid, sides: &[[Side; 2]; 3], u: &mut [f64], d: usize) {
    let nf = g.face_dims(d);
    let sf = [1, nf[0], nf[0] * nf[1]];
    let (a, b) = match d {
        0 => (1, 2),
        1 => (0, 2),
        _ => (0, 1),
    };
    for q in 0..nf[b] {
        for r in 0..nf[a] {
            let mut idx = [0; 3];
            idx[a] = r;
            idx[b] = q;
            for (s, pos) in [(0usize, 0usize), (1, g.n[d])] {
                idx[d] = pos;
                let fi = idx[0] * sf[0] + idx[1] * sf[1] + idx[2] * sf[2];
                u[fi] = match sides[d][s] {
                    Side::SlipWall | Side::NoSlipWall | Side::MovingWall(_) => 0.0,
                    Side::Inflow { velocity, .. } => velocity[d],
                    Side::Outflow => {
                        if s == 0 {
                            u[fi + sf[d]]
                        } else {
                            u[fi - sf[d]]
                        }
                    }
                };
            }
        }
    }
}
