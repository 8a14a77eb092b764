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
//! an [`Error::Unstable`].

use crate::grid::{Grid, Side};
use crate::plic::{box_volume, cell_alpha};
use crate::Error;
use rayon::prelude::*;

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

/// Smallest interface distance of the ghost-fluid pressure gradient, in cells.
const THETA_MIN: f64 = 0.25;

/// Physical and numerical parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct Params {
    /// Water density at zero pressure, kg/m^3.
    pub rho0: f64,
    /// Sound speed of the weakly compressible water, m/s.
    pub sound_speed: f64,
    /// Kinematic viscosity, m^2/s (0: inviscid).
    pub viscosity: f64,
    /// Gravity, m/s^2 (acts along minus the vertical axis).
    pub gravity: f64,
    /// Courant number of dt = CFL dx / (c + |u|max), at most 80 % of the acoustic limit
    /// 1/sqrt(2 dim) (see [`Fluid::new`]): 0.4 in 2D, 0.33 in 3D.
    pub cfl: f64,
    /// Lowest (gauge) pressure water can carry before it cavitates, Pa (positive number).
    pub cavitation_pa: f64,
    /// Boundary of each side: `sides[axis][0]` low, `[1]` high.
    pub sides: [[Side; 2]; 3],
}

impl Params {
    pub fn water(sound_speed: f64, sides: [[Side; 2]; 3]) -> Self {
        Params {
            rho0: 1000.0,
            sound_speed,
            viscosity: 0.0,
            gravity: 9.81,
            cfl: 0.4,
            cavitation_pa: 1.0e5,
            sides,
        }
    }

    pub fn validate(&self) -> Result<(), Error> {
        let pos = |name: &str, v: f64| {
            if v > 0.0 && v.is_finite() {
                Ok(())
            } else {
                Err(Error::input(name, format!("must be > 0, got {v}")))
            }
        };
        pos("density", self.rho0)?;
        pos("--sound-speed", self.sound_speed)?;
        pos("cavitation pressure", self.cavitation_pa)?;
        if !(self.viscosity >= 0.0 && self.viscosity.is_finite()) {
            return Err(Error::input("--viscosity", "must be >= 0"));
        }
        if !(self.cfl > 0.0 && self.cfl <= 0.5) {
            return Err(Error::input(
                "Courant number (Params::cfl)",
                "must lie in (0, 0.5]",
            ));
        }
        Ok(())
    }
}

/// A body as the grid sees it: solid fraction, velocity and outward surface normal per cell
/// (filled by [`crate::body::rasterize`]).
#[derive(Debug, Clone, Default)]
pub struct BodyField {
    pub phi: Vec<f64>,
    pub velocity: Vec<[f64; 3]>,
    pub normal: Vec<[f64; 3]>,
    /// Whether the surface moves along its normal (a translating or deforming body); when it
    /// only slides within itself (a tire spinning about a fixed axle, a body at rest) its shape
    /// is fixed in space and no water crosses its faces.
    pub moves_normally: bool,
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

impl Fluid {
    /// An empty (all void, at rest) flow on `grid`.
    pub fn new(grid: Grid, params: Params) -> Result<Self, Error> {
        params.validate()?;
        // A surface cell (f >= 1/2) responds to a volume change with 1/f times the stiffness
        // of a full cell (p = c^2 (m/f - rho_0)), so the acoustic limit 1/sqrt(dim) of the
        // explicit scheme shrinks by sqrt(2) to 1/sqrt(2 dim); the step keeps 80 % of it.
        let limit = 1.0 / (2.0 * grid.dim as f64).sqrt();
        let mut params = params;
        params.cfl = params.cfl.min(0.8 * limit);
        let nc = grid.cells();
        let faces = |d: usize| vec![0.0; grid.faces(d)];
        let nmax = (0..3).map(|d| grid.faces(d)).max().unwrap_or(0);
        Ok(Fluid {
            u: [faces(0), faces(1), faces(2)],
            un: [faces(0), faces(1), faces(2)],
            f: vec![0.0; nc],
            m: vec![0.0; nc],
            p: vec![0.0; nc],
            kind: vec![DRY; nc],
            vflux: vec![0.0; nmax],
            mflux: vec![0.0; nmax],
            cflag: vec![false; nc],
            near: vec![true; grid.n[grid.outer()]],
            plane_wet: vec![true; grid.n[grid.outer()]],
            span: vec![(0, grid.n[0]); grid.n[1] * grid.n[2]],
            ext: vec![(0, grid.n[0]); grid.n[1] * grid.n[2]],
            whole_rows: false,
            wet_near: vec![false; nc],
            body: None,
            grid,
            params,
            time: 0.0,
            steps: 0,
            mass0: 0.0,
            mass_in: 0.0,
            excursion: 0.0,
            phase_s: [0.0; 4],
            speed: None,
        })
    }

    /// Fill water below the free surface `level(x)` (vertical coordinate, m) in hydrostatic
    /// equilibrium with p = 0 at the surface, by sub-sampling each cut cell (`sub` samples per
    /// axis); cells a body occupies stay empty.
    pub fn fill_hydrostatic(&mut self, level: impl Fn([f64; 3]) -> f64 + Sync, sub: usize) {
        let g = self.grid.clone();
        let (rho0, grav, c2) = (
            self.params.rho0,
            self.params.gravity,
            self.params.sound_speed.powi(2),
        );
        let up = g.up();
        let phi = self.body.as_ref().map(|b| b.phi.clone());
        let sub = sub.max(1);
        self.f
            .par_iter_mut()
            .zip(self.m.par_iter_mut())
            .enumerate()
            .for_each(|(c, (f, m))| {
                let x0 = g.center(g.ijk(c));
                let mut filled = 0.0;
                let mut depth = 0.0;
                let na = if g.dim == 3 { sub } else { 1 };
                for a in 0..sub {
                    for b in 0..na {
                        let mut x = x0;
                        let h = (a as f64 + 0.5) / sub as f64 - 0.5;
                        x[0] += h * g.dx;
                        if g.dim == 3 {
                            x[1] += ((b as f64 + 0.5) / sub as f64 - 0.5) * g.dx;
                        }
                        let top = level(x);
                        let bottom = x0[up] - 0.5 * g.dx;
                        let frac = ((top - bottom) / g.dx).clamp(0.0, 1.0);
                        filled += frac;
                        depth += (top - x0[up]).max(0.0);
                    }
                }
                let s = (sub * na) as f64;
                let mut fc = filled / s;
                if let Some(phi) = &phi {
                    if phi[c] >= 0.5 {
                        fc = 0.0;
                    } else {
                        fc *= 1.0 - phi[c];
                    }
                }
                *f = fc;
                let ph = rho0 * grav * depth / s;
                *m = fc * (rho0 + ph / c2);
            });
        self.update_pressure();
        self.mass0 = self.mass();
        self.mass_in = 0.0;
    }

    /// Set every face velocity to `v` (m/s) where water is, e.g. a uniform stream.
    pub fn set_uniform_velocity(&mut self, v: [f64; 3]) {
        for (ud, vd) in self.u.iter_mut().zip(v).take(self.grid.dim) {
            ud.iter_mut().for_each(|x| *x = vd);
        }
        self.apply_normal_bc_all();
        self.speed = None;
    }

    /// Tell the solver that `u` was written directly since the last step.
    pub fn velocities_changed(&mut self) {
        self.speed = None;
    }

    /// Total water mass (2D: per metre of depth), kg.
    pub fn mass(&self) -> f64 {
        self.m.par_iter().sum::<f64>() * self.grid.cell_volume()
    }

    /// |mass - initial - inflow| / initial.
    pub fn mass_error(&self) -> f64 {
        ((self.mass() - self.mass0 - self.mass_in) / self.mass0.max(1e-300)).abs()
    }

    /// Largest face speed, m/s.
    pub fn max_speed(&self) -> f64 {
        (0..self.grid.dim)
            .map(|d| {
                self.u[d]
                    .par_iter()
                    .with_min_len(MIN_TASK_CELLS)
                    .map(|v| v.abs())
                    .reduce(|| 0.0, f64::max)
            })
            .fold(0.0, f64::max)
    }

    /// Largest speed over faces touching water, m/s (the spurious velocity of a tank at rest).
    pub fn max_water_speed(&self) -> f64 {
        let g = &self.grid;
        let mut vmax = 0.0f64;
        for d in 0..g.dim {
            let nf = g.face_dims(d);
            let s = g.strides();
            for k in 0..nf[2] {
                for j in 0..nf[1] {
                    for i in 0..nf[0] {
                        let idx = [i, j, k];
                        if idx[d] == 0 || idx[d] == g.n[d] {
                            continue;
                        }
                        let r = g.idx(i, j, k);
                        let l = r - s[d];
                        if self.kind[l] == WET && self.kind[r] == WET {
                            let fi = i + nf[0] * (j + nf[1] * k);
                            vmax = vmax.max(self.u[d][fi].abs());
                        }
                    }
                }
            }
        }
        vmax
    }

    /// Pressure at a point by trilinear interpolation over the surrounding cell centres that
    /// are not solid (void cells count as p = 0); `None` when none of them holds water.
    pub fn pressure_at(&self, x: [f64; 3]) -> Option<f64> {
        let g = &self.grid;
        for (a, xa) in x.iter().enumerate().take(g.dim) {
            let rel = xa - g.origin[a];
            if rel < 0.0 || rel > g.n[a] as f64 * g.dx {
                return None;
            }
        }
        let mut base = [0usize; 3];
        let mut t = [0.0; 3];
        for a in 0..g.dim {
            let s = ((x[a] - g.origin[a]) / g.dx - 0.5).clamp(0.0, (g.n[a] - 1) as f64);
            let i = (s.floor() as usize).min(g.n[a].saturating_sub(2));
            base[a] = i;
            t[a] = if g.n[a] > 1 {
                (s - i as f64).clamp(0.0, 1.0)
            } else {
                0.0
            };
        }
        let (mut sum, mut wsum, mut wet) = (0.0, 0.0, false);
        let corners = if g.dim == 3 { 8 } else { 4 };
        for q in 0..corners {
            let mut ijk = base;
            let mut w = 1.0;
            for a in 0..g.dim {
                let hi = (q >> a) & 1 == 1;
                if hi {
                    ijk[a] = (ijk[a] + 1).min(g.n[a] - 1);
                }
                w *= if hi { t[a] } else { 1.0 - t[a] };
            }
            let c = g.idx(ijk[0], ijk[1], ijk[2]);
            match self.kind[c] {
                SOLID => {}
                WET => {
                    sum += w * self.p[c];
                    wsum += w;
                    wet |= w > 0.0;
                }
                _ => wsum += w,
            }
        }
        (wet && wsum > 0.0).then(|| sum / wsum)
    }

    /// The time step the CFL limits allow now, s.
    pub fn stable_dt(&self) -> f64 {
        self.dt_for_speed(self.max_speed())
    }

    /// The CFL step for the largest face speed `vmax` (m/s), s.
    fn dt_for_speed(&self, vmax: f64) -> f64 {
        let dx = self.grid.dx;
        let mut dt = self.params.cfl * dx / (self.params.sound_speed + vmax);
        if self.params.viscosity > 0.0 {
            dt = dt.min(dx * dx / (2.0 * self.grid.dim as f64 * self.params.viscosity));
        }
        dt
    }

    /// Advance by one stable step (or less, to land on `t_max`); returns dt.
    ///
    /// The whole step runs inside one rayon task, so its dozen parallel loops are forked from a
    /// pool thread (work stealing) instead of each being injected from the caller's thread
    /// (a futex wake and wait per loop, which cost a fifth of a small 2D run).
    pub fn step(&mut self, t_max: f64) -> Result<f64, Error> {
        rayon::scope(|_| self.step_in_pool(t_max))
    }

    fn step_in_pool(&mut self, t_max: f64) -> Result<f64, Error> {
        // the largest speed the previous step's extrapolation found (no pass over all faces)
        let vmax = self.speed.take().unwrap_or_else(|| self.max_speed());
        let mut dt = self.dt_for_speed(vmax);
        if self.time + dt > t_max {
            dt = (t_max - self.time).max(1e-300);
        }
        self.mark_planes();
        let t0 = std::time::Instant::now();
        self.momentum(dt);
        let t1 = std::time::Instant::now();
        let vmax = self.extrapolate();
        self.speed = Some(vmax);
        let t2 = std::time::Instant::now();
        let adv = vmax * dt / self.grid.dx;
        if !adv.is_finite() {
            return Err(Error::Unstable(format!(
                "non-finite velocity at t = {:.6} s (step {})",
                self.time, self.steps
            )));
        }
        if adv > 0.5 {
            return Err(Error::Unstable(format!(
                "advective CFL number {adv:.3} exceeds 0.5 at t = {:.6} s (step {}): the water sped up faster than the step allows; a higher sound speed shortens the step (dambreak: --sound-speed)",
                self.time, self.steps
            )));
        }
        self.advect(dt);
        let t3 = std::time::Instant::now();
        let finite = self.update_pressure();
        let t4 = std::time::Instant::now();
        for (acc, (a, b)) in self
            .phase_s
            .iter_mut()
            .zip([(t0, t1), (t1, t2), (t2, t3), (t3, t4)])
        {
            *acc += (b - a).as_secs_f64();
        }
        self.time += dt;
        self.steps += 1;
        if !finite {
            return Err(Error::Unstable(format!(
                "non-finite pressure at t = {:.6} s (step {})",
                self.time, self.steps
            )));
        }
        Ok(dt)
    }

    /// Flag the planes (outer axis) that hold water or inflow, widened by one plane, and give
    /// each row the x range the step may touch (`ext`): only these are visited (empty regions
    /// cost nothing). Reads the fractions afresh, so direct edits of `f` between steps count.
    fn mark_planes(&mut self) {
        self.scan_water();
        let g = &self.grid;
        let o = g.outer();
        let up = g.up();
        let mut level = f64::NEG_INFINITY;
        for sides in &self.params.sides {
            for s in sides {
                if let Side::Inflow { level: l, .. } = s {
                    level = level.max(*l);
                }
            }
        }
        let n = self.plane_wet.len();
        let wet = |k: usize| {
            let bottom = g.origin[up] + k as f64 * g.dx;
            self.plane_wet[k] || (o == up && bottom < level)
        };
        for k in 0..n {
            self.near[k] = wet(k) || (k > 0 && wet(k - 1)) || (k + 1 < n && wet(k + 1));
        }
        let [n0, n1, n2] = g.n;
        if self.whole_rows {
            self.ext.iter_mut().for_each(|e| *e = (0, n0));
            return;
        }
        let span = &self.span;
        let (sides, dim) = (self.params.sides, g.dim);
        // a row's water span, plus the boundary cells an inflow side fills below its level
        let reach = |j: usize, k: usize| -> (usize, usize) {
            let (mut lo, mut hi) = span[j + n1 * k];
            if level == f64::NEG_INFINITY {
                return (lo, hi);
            }
            let bottom = g.origin[up] + (if dim == 3 { k } else { j }) as f64 * g.dx;
            let mut add = |a: usize, b: usize| {
                if lo < hi {
                    (lo, hi) = (lo.min(a), hi.max(b));
                } else {
                    (lo, hi) = (a, b);
                }
            };
            for (a, pair) in sides.iter().enumerate().take(dim) {
                for (s, side) in pair.iter().enumerate() {
                    let Side::Inflow { level: l, .. } = *side else {
                        continue;
                    };
                    if bottom >= l {
                        continue;
                    }
                    if a == 0 {
                        if s == 0 {
                            add(0, 1);
                        } else {
                            add(n0 - 1, n0);
                        }
                    } else {
                        // a side normal to y or z: its boundary row in full
                        let at = if a == 1 { j } else { k };
                        if at == if s == 0 { 0 } else { g.n[a] - 1 } {
                            add(0, n0);
                        }
                    }
                }
            }
            (lo, hi)
        };
        let rows_per_task = min_chunks(9 * n0);
        self.ext
            .par_iter_mut()
            .enumerate()
            .with_min_len(rows_per_task)
            .for_each(|(r, e)| {
                let (j, k) = (r % n1, r / n1);
                let (mut lo, mut hi) = (n0, 0);
                for kk in k.saturating_sub(1)..(k + 2).min(n2) {
                    for jj in j.saturating_sub(1)..(j + 2).min(n1) {
                        let (a, b) = reach(jj, kk);
                        if a < b {
                            lo = lo.min(a);
                            hi = hi.max(b);
                        }
                    }
                }
                *e = if lo < hi {
                    (lo.saturating_sub(2), (hi + 2).min(n0))
                } else {
                    (0, 0)
                };
            });
    }

    /// Pressure from the equation of state and the cell classes (step 3). Returns whether
    /// every pressure is finite.
    fn update_pressure(&mut self) -> bool {
        let (rho0, c2, pcav) = (
            self.params.rho0,
            self.params.sound_speed.powi(2),
            self.params.cavitation_pa,
        );
        let phi = self.body.as_ref().map(|b| &b.phi);
        let plane = self.grid.strides()[self.grid.outer()];
        let (f, m) = (&self.f, &self.m);
        self.p
            .par_chunks_mut(plane)
            .zip(self.kind.par_chunks_mut(plane))
            .enumerate()
            .with_min_len(min_chunks(plane))
            .map(|(o, (pc, kc))| {
                let mut finite = true;
                for r in 0..pc.len() {
                    let c = o * plane + r;
                    let ph = phi.map_or(0.0, |v| v[c]);
                    let fc = f[c];
                    if ph >= 0.5 {
                        kc[r] = SOLID;
                        pc[r] = 0.0;
                    } else if fc >= 0.5 {
                        kc[r] = WET;
                        let pr = c2 * (m[c] / fc - rho0);
                        finite &= pr.is_finite();
                        pc[r] = pr.max(-pcav);
                    } else {
                        kc[r] = DRY;
                        pc[r] = 0.0;
                    }
                }
                finite
            })
            .reduce(|| true, |a, b| a && b)
    }

    /// One pass over the fractions at the start of a step: the compression flags of the
    /// advection (f > 1/2, frozen over the step), and per row and plane where water is.
    fn scan_water(&mut self) {
        let plane = self.grid.strides()[self.grid.outer()];
        let n0 = self.grid.n[0];
        let f = &self.f;
        self.cflag
            .par_chunks_mut(plane)
            .zip(self.plane_wet.par_iter_mut())
            .zip(self.span.par_chunks_mut(plane / n0))
            .enumerate()
            .with_min_len(min_chunks(plane))
            .for_each(|(o, ((cc, wet), sp))| {
                let mut any = false;
                for (row, span) in sp.iter_mut().enumerate() {
                    let (mut lo, mut hi) = (n0, 0);
                    for i in 0..n0 {
                        let r = row * n0 + i;
                        let fc = f[o * plane + r];
                        if fc > EMPTY {
                            lo = lo.min(i);
                            hi = i + 1;
                        }
                        cc[r] = fc > 0.5;
                    }
                    *span = (lo, hi);
                    any |= lo < hi;
                }
                *wet = any;
            });
    }

    /// Momentum on faces touching water (step 1), into `un`.
    fn momentum(&mut self, dt: f64) {
        let g = &self.grid;
        let dim = g.dim;
        let up = g.up();
        let prm = &self.params;
        let (f, p, kind, u) = (&self.f, &self.p, &self.kind, &self.u);
        let body = self.body.as_ref();
        let sc = g.strides();
        let near = &self.near;
        let ext = &self.ext;
        let outer = g.outer();
        for d in 0..dim {
            let nf = g.face_dims(d);
            let sf = [1, nf[0], nf[0] * nf[1]];
            let chunk = sf[outer];
            let visit =
                |o: usize| (o < near.len() && near[o]) || (d == outer && o > 0 && near[o - 1]);
            let nfe: [[usize; 3]; 3] = [g.face_dims(0), g.face_dims(1), g.face_dims(2)];
            // strides of the faces of component e along e and along d (4-point averages)
            let cross: [[usize; 2]; 3] = std::array::from_fn(|e| {
                let s = [1, nfe[e][0], nfe[e][0] * nfe[e][1]];
                [s[e], s[d]]
            });
            let dx = g.dx;
            let grav_dt = if d == up { -prm.gravity * dt } else { 0.0 };
            let (dt_dx, dt_dx_rho) = (dt / dx, dt / (dx * prm.rho0));
            let nu_dt_dx2 = prm.viscosity * dt / (dx * dx);
            self.un[d]
                .par_chunks_mut(chunk)
                .enumerate()
                .with_min_len(min_chunks(chunk))
                .for_each(|(o, out)| {
                    if !visit(o) {
                        out.iter_mut().for_each(|v| *v = 0.0);
                        return;
                    }
                    for (start, j, k) in chunk_rows(nf, outer, o) {
                        let (lo, hi) = face_range(ext, g.n, d, j, k);
                        out[start..start + lo].fill(0.0);
                        out[start + hi..start + nf[0]].fill(0.0);
                        for (i, val) in (lo..hi).zip(out[start + lo..start + hi].iter_mut()) {
                            let fi = o * chunk + start + i;
                            let idx = [i, j, k];
                            *val = 0.0;
                            if idx[d] == 0 || idx[d] == g.n[d] {
                                continue; // normal boundary face: set by the boundary condition
                            }
                            let cr = idx[0] * sc[0] + idx[1] * sc[1] + idx[2] * sc[2];
                            let cl = cr - sc[d];
                            let (fl, fr) = (f[cl], f[cr]);
                            if fl <= EMPTY && fr <= EMPTY {
                                continue;
                            }
                            let uf = u[d][fi];
                            if kind[cl] == SOLID || kind[cr] == SOLID {
                                // no penetration: the body's normal motion
                                *val = adv_velocity(&u[d], kind, body, d, fi, Some(cl), Some(cr));
                                continue;
                            }
                            // advection (first-order upwind) and viscosity
                            let mut adv = 0.0;
                            let mut lap = 0.0;
                            for e in 0..dim {
                                let ue = if e == d {
                                    uf
                                } else {
                                    let ne = nfe[e];
                                    let [sfe, sd] = cross[e];
                                    let b = idx[0] + ne[0] * (idx[1] + ne[1] * idx[2]);
                                    let a = b - sd;
                                    0.25 * (u[e][a] + u[e][a + sfe] + u[e][b] + u[e][b + sfe])
                                };
                                let (um, upl) = neighbours(g, &prm.sides, u, d, e, idx, fi, sf, uf);
                                adv += if ue > 0.0 {
                                    ue * (uf - um)
                                } else {
                                    ue * (upl - uf)
                                };
                                lap += um - 2.0 * uf + upl;
                            }
                            // pressure gradient x dx: ghost fluid at the free surface, zero at
                            // solids
                            let (kl, kr) = (kind[cl], kind[cr]);
                            let grad_dx = if kl == SOLID || kr == SOLID {
                                0.0
                            } else if kl == WET && kr == WET {
                                p[cr] - p[cl]
                            } else if kl == WET {
                                let th = ((fl - 0.5) + fr).clamp(THETA_MIN, 1.0);
                                -p[cl] / th
                            } else if kr == WET {
                                let th = ((fr - 0.5) + fl).clamp(THETA_MIN, 1.0);
                                p[cr] / th
                            } else {
                                0.0
                            };
                            let mut v = uf
                                + (grav_dt - adv * dt_dx - grad_dx * dt_dx_rho + lap * nu_dt_dx2);
                            if let Some(b) = body {
                                let (pl, pr) = (b.phi[cl], b.phi[cr]);
                                let w = 0.5 * (pl + pr);
                                if w > 0.0 {
                                    let vb = (pl * b.velocity[cl][d] + pr * b.velocity[cr][d])
                                        / (pl + pr);
                                    v = (1.0 - w) * v + w * vb;
                                }
                            }
                            *val = v;
                        }
                    }
                });
        }
    }

    /// Copy `un` into `u` on faces with a wet cell on one side; every other face next to
    /// such a face takes the mean of its wet-sided neighbours (the velocity of the water body
    /// carries over to its thin surface cells and one layer of void); faces with water but no
    /// wet neighbour anywhere (spray) keep their ballistic value; then impose the normal
    /// boundary velocities. Returns the largest face speed afterwards, m/s.
    fn extrapolate(&mut self) -> f64 {
        let g = &self.grid;
        let dim = g.dim;
        let kind = &self.kind;
        let sc = g.strides();
        let outer = g.outer();
        let ext = &self.ext;
        {
            let plane = sc[outer];
            let near = &self.near;
            self.wet_near
                .par_chunks_mut(plane)
                .enumerate()
                .with_min_len(min_chunks(plane))
                .for_each(|(o, ch)| {
                    if !near[o] {
                        ch.iter_mut().for_each(|w| *w = false);
                        return;
                    }
                    for (start, j, k) in chunk_rows(g.n, outer, o) {
                        let (lo, hi) = ext[j + g.n[1] * k];
                        ch[start..start + lo].fill(false);
                        ch[start + hi..start + g.n[0]].fill(false);
                        for (i, w) in (lo..hi).zip(ch[start + lo..start + hi].iter_mut()) {
                            let c = o * plane + start + i;
                            let ijk = [i, j, k];
                            let mut any = kind[c] == WET;
                            for a in 0..dim {
                                if any {
                                    break;
                                }
                                any = (ijk[a] > 0 && kind[c - sc[a]] == WET)
                                    || (ijk[a] + 1 < g.n[a] && kind[c + sc[a]] == WET);
                            }
                            *w = any;
                        }
                    }
                });
        }
        let wet_near = &self.wet_near;
        let mut vmax = 0.0f64;
        for d in 0..dim {
            let nf = g.face_dims(d);
            let sf = [1, nf[0], nf[0] * nf[1]];
            let chunk = sf[g.outer()];
            let un = &self.un[d];
            let near = &self.near;
            let visit =
                |o: usize| (o < near.len() && near[o]) || (d == outer && o > 0 && near[o - 1]);
            let active = |idx: [usize; 3]| -> bool {
                if idx[d] == 0 || idx[d] == g.n[d] {
                    return false;
                }
                let cr = idx[0] * sc[0] + idx[1] * sc[1] + idx[2] * sc[2];
                kind[cr] == WET || kind[cr - sc[d]] == WET
            };
            let vd = self.u[d]
                .par_chunks_mut(chunk)
                .enumerate()
                .with_min_len(min_chunks(chunk))
                .map(|(o, out)| {
                    if !visit(o) {
                        out.iter_mut().for_each(|v| *v = 0.0);
                        return 0.0;
                    }
                    let mut vm = 0.0f64;
                    for (start, j, k) in chunk_rows(nf, outer, o) {
                        let (lo, hi) = face_range(ext, g.n, d, j, k);
                        out[start..start + lo].fill(0.0);
                        out[start + hi..start + nf[0]].fill(0.0);
                        for (i, val) in (lo..hi).zip(out[start + lo..start + hi].iter_mut()) {
                            let fi = o * chunk + start + i;
                            let idx = [i, j, k];
                            if idx[d] == 0 || idx[d] == g.n[d] {
                                continue; // set by the boundary condition below
                            }
                            let cr = idx[0] * sc[0] + idx[1] * sc[1] + idx[2] * sc[2];
                            let cl = cr - sc[d];
                            let (kl, kr) = (kind[cl], kind[cr]);
                            if kl == WET || kr == WET || !(wet_near[cl] || wet_near[cr]) {
                                *val = un[fi];
                                vm = vm.max(val.abs());
                                continue;
                            }
                            let (mut s, mut cnt) = (0.0, 0);
                            for e in 0..dim {
                                for dir in [-1i64, 1] {
                                    let q = idx[e] as i64 + dir;
                                    if q < 0 || q >= nf[e] as i64 {
                                        continue;
                                    }
                                    let mut nb = idx;
                                    nb[e] = q as usize;
                                    if active(nb) {
                                        s += un[nb[0] + nf[0] * (nb[1] + nf[1] * nb[2])];
                                        cnt += 1;
                                    }
                                }
                            }
                            *val = if cnt > 0 { s / cnt as f64 } else { un[fi] };
                            vm = vm.max(val.abs());
                        }
                    }
                    vm
                })
                .reduce(|| 0.0, f64::max);
            vmax = vmax.max(vd);
            for side in self.params.sides[d] {
                // walls set 0; outflow copies an interior face, counted above
                if let Side::Inflow { velocity, .. } = side {
                    vmax = vmax.max(velocity[d].abs());
                }
            }
        }
        self.apply_normal_bc_all();
        vmax
    }

    fn apply_normal_bc_all(&mut self) {
        for d in 0..self.grid.dim {
            apply_normal_bc(&self.grid, &self.params.sides, &mut self.u[d], d);
        }
    }

    /// Geometric VOF advection of f and m over dt (step 2).
    fn advect(&mut self, dt: f64) {
        let dim = self.grid.dim;
        for a in 0..dim {
            self.sweep((a + self.steps as usize) % dim, dt);
        }
    }

    /// One direction of the split advection: pass 1 gives every face the water volume and mass
    /// crossing it, cut from its upwind cell (PLIC slab; the whole slab for full cells), pass 2
    /// sums each cell's two faces and adds the dilatation term and boundary inflow. Each face
    /// flux is computed once and used with opposite signs by its two cells, so water mass is
    /// conserved to round-off.
    fn sweep(&mut self, d: usize, dt: f64) {
        let g = &self.grid;
        let n = g.n;
        let sc = g.strides();
        let nf = g.face_dims(d);
        let sf = [1, nf[0], nf[0] * nf[1]];
        let outer = g.outer();
        let lam = dt / g.dx;
        let (f, m, ud, kind, body) = (&self.f, &self.m, &self.u[d], &self.kind, self.body.as_ref());
        let near = &self.near;
        let ext = &self.ext;
        // away from a body the advecting velocity is the face velocity (checked here, so the
        // common case does not go through the out-of-line body-aware call)
        let solid = |c: Option<usize>| c.is_some_and(|c| kind[c] == SOLID);
        let adv_u = |fi: usize, cl: Option<usize>, cr: Option<usize>| {
            if body.is_none() || !(solid(cl) || solid(cr)) {
                ud[fi]
            } else {
                adv_velocity(ud, kind, body, d, fi, cl, cr)
            }
        };
        let visit = |o: usize| (o < near.len() && near[o]) || (d == outer && o > 0 && near[o - 1]);
        // pass 1: signed volume and mass through each face (positive along +d)
        let fchunk = sf[outer];
        let nfaces = g.faces(d);
        self.vflux[..nfaces]
            .par_chunks_mut(fchunk)
            .zip(self.mflux[..nfaces].par_chunks_mut(fchunk))
            .enumerate()
            .with_min_len(min_chunks(fchunk))
            .for_each(|(o, (vch, mch))| {
                vch.iter_mut().for_each(|v| *v = 0.0);
                mch.iter_mut().for_each(|v| *v = 0.0);
                if !visit(o) {
                    return;
                }
                for (start, j, k) in chunk_rows(nf, outer, o) {
                    let (lo, hi) = face_range(ext, n, d, j, k);
                    for i in lo..hi {
                        let r = start + i;
                        let idx = [i, j, k];
                        let (has_l, has_r) = (idx[d] > 0, idx[d] < n[d]);
                        let cr = idx[0] + n[0] * (idx[1] + n[1] * idx[2]);
                        let cl = cr.wrapping_sub(sc[d]);
                        let fl = if has_l { f[cl] } else { 0.0 };
                        let fr = if has_r { f[cr] } else { 0.0 };
                        if fl <= EMPTY && fr <= EMPTY {
                            continue;
                        }
                        let s =
                            adv_u(o * fchunk + r, has_l.then_some(cl), has_r.then_some(cr)) * lam;
                        let (donor, fc, mut dijk) = if s > 0.0 {
                            (cl, fl, idx)
                        } else if s < 0.0 && has_r {
                            (cr, fr, idx)
                        } else {
                            continue;
                        };
                        if fc <= EMPTY {
                            continue;
                        }
                        let w = s.abs();
                        let v = if fc >= FULL {
                            // full to round-off: the slab carries the content uniformly
                            w * fc
                        } else {
                            if s > 0.0 {
                                dijk[d] -= 1;
                            }
                            let nrm = youngs(g, f, dijk);
                            let a = cell_alpha(nrm, fc);
                            let (mut lo, mut hi) = ([0.0; 3], [1.0; 3]);
                            if s > 0.0 {
                                lo[d] = 1.0 - w;
                            } else {
                                hi[d] = w;
                            }
                            box_volume(nrm, a, lo, hi)
                        };
                        let v = v.copysign(s);
                        vch[r] = v;
                        mch[r] = m[donor] / fc * v;
                    }
                }
            });
        // pass 2: gather, the dilatation term, boundary inflow; bound the fractions
        let sides = self.params.sides[d];
        let rho0 = self.params.rho0;
        let up = g.up();
        let (vf, mf, cflag) = (&self.vflux, &self.mflux, &self.cflag);
        let chunk = sc[outer];
        let (exc, inflow) = self
            .f
            .par_chunks_mut(chunk)
            .zip(self.m.par_chunks_mut(chunk))
            .enumerate()
            .with_min_len(min_chunks(chunk))
            .map(|(o, (fch, mch))| {
                let mut exc = 0.0f64;
                let mut net = 0.0;
                if !near[o] {
                    return (exc, net);
                }
                for (start, j, k) in chunk_rows(n, outer, o) {
                    let (lo, hi) = ext[j + n[1] * k];
                    for i in lo..hi {
                        let r = start + i;
                        let c = o * chunk + r;
                        let ijk = [i, j, k];
                        let lo = ijk[0] + nf[0] * (ijk[1] + nf[1] * ijk[2]);
                        let hi = lo + sf[d];
                        let has_lo = ijk[d] > 0;
                        let has_hi = ijk[d] + 1 < n[d];
                        let mut fin = vf[lo] - vf[hi];
                        let mut min = mf[lo] - mf[hi];
                        if fin == 0.0 && fch[r] <= EMPTY && has_lo && has_hi {
                            continue;
                        }
                        let cl = has_lo.then(|| c - sc[d]);
                        let cr = has_hi.then(|| c + sc[d]);
                        // boundary: what crosses a boundary face, and inflow
                        if !has_lo {
                            net += mf[lo];
                            if let Side::Inflow { level, .. } = sides[0] {
                                let ulo = adv_u(lo, cl, Some(c));
                                if ulo > 0.0 {
                                    let v = ulo * lam * level_fraction(g, ijk, up, level);
                                    fin += v;
                                    min += rho0 * v;
                                    net += rho0 * v;
                                }
                            }
                        }
                        if !has_hi {
                            net -= mf[hi];
                            if let Side::Inflow { level, .. } = sides[1] {
                                let uhi = adv_u(hi, Some(c), cr);
                                if uhi < 0.0 {
                                    let v = -uhi * lam * level_fraction(g, ijk, up, level);
                                    fin += v;
                                    min += rho0 * v;
                                    net += rho0 * v;
                                }
                            }
                        }
                        if fin == 0.0 && fch[r] <= EMPTY {
                            continue;
                        }
                        let div = if cflag[c] {
                            (adv_u(hi, Some(c), cr) - adv_u(lo, cl, Some(c))) * lam
                        } else {
                            0.0
                        };
                        let fnew = fch[r] + fin + div;
                        if !(0.0..=1.0).contains(&fnew) {
                            exc = exc.max(fnew - 1.0).max(-fnew);
                        }
                        fch[r] = fnew.clamp(0.0, 1.0);
                        mch[r] += min;
                    }
                }
                (exc, net)
            })
            .reduce(|| (0.0, 0.0), |a, b| (a.0.max(b.0), a.1 + b.1));
        let vol = g.cell_volume();
        self.excursion = self.excursion.max(exc);
        self.mass_in += inflow * vol;
    }
}

/// Advecting velocity of face `fi` of component `d` between cells `cl` and `cr` (either may
/// be missing at the boundary): the flow velocity, except where a face touches a solid cell:
/// there only the body's normal motion moves water (no penetration), and none when the body's
/// shape is fixed in space (the staircase normal -grad(phi) would otherwise turn a tangential
/// surface velocity into a spurious flux through the solid faces, which destabilised the
/// rigid-tire runs).
#[inline]
fn adv_velocity(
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

/// The rows (pencils along x) of chunk `o` of a field with dimensions `nf` chunked by planes
/// of the outer axis (2D: one row, j = o; 3D: the plane k = o): (offset of the row in the
/// chunk, j, k).
#[inline]
fn chunk_rows(
    nf: [usize; 3],
    outer: usize,
    o: usize,
) -> impl Iterator<Item = (usize, usize, usize)> {
    let rows = if outer == 1 { 1 } else { nf[1] };
    (0..rows).map(move |jj| {
        if outer == 1 {
            (0, o, 0)
        } else {
            (jj * nf[0], jj, o)
        }
    })
}

/// The x range [lo, hi) of the faces of component `d` in face row (j, k) that may carry
/// anything this step: the reach of the cell rows on either side (`ext`, per cell row), one
/// face more along x.
#[inline]
fn face_range(
    ext: &[(usize, usize)],
    n: [usize; 3],
    d: usize,
    j: usize,
    k: usize,
) -> (usize, usize) {
    let row = |j: usize, k: usize| ext[j + n[1] * k];
    let join = |a: (usize, usize), b: (usize, usize)| match (a.0 < a.1, b.0 < b.1) {
        (true, true) => (a.0.min(b.0), a.1.max(b.1)),
        (true, false) => a,
        (false, true) => b,
        _ => (0, 0),
    };
    match d {
        0 => {
            let (lo, hi) = row(j, k);
            if lo < hi {
                (lo, hi + 1)
            } else {
                (0, 0)
            }
        }
        1 => join(
            if j < n[1] { row(j, k) } else { (0, 0) },
            if j > 0 { row(j - 1, k) } else { (0, 0) },
        ),
        _ => join(
            if k < n[2] { row(j, k) } else { (0, 0) },
            if k > 0 { row(j, k - 1) } else { (0, 0) },
        ),
    }
}

/// Fraction of cell `ijk` below the inflow water level.
fn level_fraction(g: &Grid, ijk: [usize; 3], up: usize, level: f64) -> f64 {
    let bottom = g.origin[up] + ijk[up] as f64 * g.dx;
    ((level - bottom) / g.dx).clamp(0.0, 1.0)
}

/// Youngs' normal (pointing from water to void) of cell `ijk` from the 3x3(x3) neighbourhood,
/// with zero-gradient extension at the box sides.
fn youngs(g: &Grid, f: &[f64], ijk: [usize; 3]) -> [f64; 3] {
    let at = |di: i64, dj: i64, dk: i64| -> f64 {
        let c = |v: usize, dv: i64, n: usize| (v as i64 + dv).clamp(0, n as i64 - 1) as usize;
        f[g.idx(
            c(ijk[0], di, g.n[0]),
            c(ijk[1], dj, g.n[1]),
            c(ijk[2], dk, g.n[2]),
        )]
    };
    let w = [1.0, 2.0, 1.0];
    let mut n = [0.0; 3];
    if g.dim == 2 {
        for (a, wa) in w.iter().enumerate() {
            let o = a as i64 - 1;
            n[0] -= wa * (at(1, o, 0) - at(-1, o, 0));
            n[1] -= wa * (at(o, 1, 0) - at(o, -1, 0));
        }
    } else {
        for (a, wa) in w.iter().enumerate() {
            for (b, wb) in w.iter().enumerate() {
                let (oa, ob) = (a as i64 - 1, b as i64 - 1);
                let ww = wa * wb;
                n[0] -= ww * (at(1, oa, ob) - at(-1, oa, ob));
                n[1] -= ww * (at(oa, 1, ob) - at(oa, -1, ob));
                n[2] -= ww * (at(oa, ob, 1) - at(oa, ob, -1));
            }
        }
    }
    if n[0] == 0.0 && n[1] == 0.0 && n[2] == 0.0 {
        n[g.up()] = 1.0;
    }
    n
}

/// Velocity of component `d` at the neighbour faces of face `fi` along axis `e` (minus,
/// plus), with the ghost values of the boundary conditions outside the box.
#[allow(clippy::too_many_arguments)]
#[inline]
fn neighbours(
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::runner;

    /// Fill a disc (2D) or ball (3D) by sub-sampling.
    fn ball(fl: &mut Fluid, c: [f64; 3], r: f64) {
        let g = fl.grid.clone();
        let s = 8;
        for cell in 0..g.cells() {
            let x0 = g.center(g.ijk(cell));
            let mut inside = 0;
            let nk = if g.dim == 3 { s } else { 1 };
            for a in 0..s {
                for b in 0..s {
                    for k in 0..nk {
                        let q = |i: usize| (i as f64 + 0.5) / s as f64 - 0.5;
                        let x = [
                            x0[0] + q(a) * g.dx,
                            x0[1] + q(b) * g.dx,
                            x0[2] + if g.dim == 3 { q(k) * g.dx } else { 0.0 },
                        ];
                        let d2: f64 = (0..g.dim).map(|i| (x[i] - c[i]).powi(2)).sum();
                        inside += (d2 < r * r) as usize;
                    }
                }
            }
            let f = inside as f64 / (s * s * nk) as f64;
            fl.f[cell] = f;
            fl.m[cell] = f * fl.params.rho0;
        }
        fl.update_pressure();
        fl.mass0 = fl.mass();
    }

    fn centroid(fl: &Fluid) -> [f64; 3] {
        let g = &fl.grid;
        let mut c = [0.0; 3];
        let mut v = 0.0;
        for cell in 0..g.cells() {
            let x = g.center(g.ijk(cell));
            for a in 0..3 {
                c[a] += fl.f[cell] * x[a];
            }
            v += fl.f[cell];
        }
        c.map(|x| x / v)
    }

    #[test]
    fn test_vof_translates_a_drop_to_within_005_cells_2d_and_3d() {
        // a drop in void moving at a uniform velocity stays a drop: its centroid moves by u t
        for dim in [2, 3] {
            let n = if dim == 2 { [40, 30, 1] } else { [24, 20, 20] };
            let wall = [Side::SlipWall, Side::SlipWall];
            let mut p = Params::water(20.0, [wall, wall, wall]);
            p.gravity = 0.0;
            let mut fl = Fluid::new(Grid::new(dim, n, 0.01, [0.0; 3]), p).unwrap();
            let c0 = [0.08, 0.08, 0.08];
            ball(&mut fl, c0, 0.045);
            let u = [1.0, 0.5, 0.25];
            fl.set_uniform_velocity(u);
            let t = 0.08;
            let rec = runner::advance(&mut fl, t, "translation", false, |_| {});
            runner::check(&rec).unwrap();
            let c = centroid(&fl);
            for a in 0..dim {
                let err = (c[a] - (c0[a] + u[a] * t)).abs();
                assert!(
                    err < 0.05 * 0.01,
                    "dim {dim} axis {a}: centroid off by {err} m"
                );
            }
            assert!(fl.mass_error() < 1e-12, "{}", fl.mass_error());
            assert!(fl.excursion <= 1e-12);
        }
    }

    #[test]
    fn test_row_ranges_change_nothing_against_whole_rows_3d() {
        // Each case twice, with the row ranges and with every row visited in full; both runs
        // must agree exactly. A falling, drifting drop in a closed box, and a film entering
        // through an inflow side (below 0.03 m at 1 m/s) and leaving through an outflow side,
        // with the drop above it.
        let run = |inflow: bool, whole: bool| {
            let wall = [Side::SlipWall, Side::SlipWall];
            let x = if inflow {
                [
                    Side::Inflow {
                        velocity: [1.0, 0.0, 0.0],
                        level: 0.03,
                    },
                    Side::Outflow,
                ]
            } else {
                wall
            };
            let p = Params::water(20.0, [x, wall, wall]);
            let mut fl = Fluid::new(Grid::new(3, [24, 16, 16], 0.01, [0.0; 3]), p).unwrap();
            fl.whole_rows = whole;
            ball(&mut fl, [0.07, 0.06, 0.09], 0.035);
            fl.set_uniform_velocity([0.6, 0.4, -0.3]);
            for _ in 0..80 {
                fl.step(f64::INFINITY).unwrap();
            }
            fl
        };
        for inflow in [false, true] {
            let (ranged, full) = (run(inflow, false), run(inflow, true));
            assert!(ranged.ext.iter().any(|&(lo, hi)| hi - lo < 24));
            let worst = ranged
                .f
                .iter()
                .zip(&full.f)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0f64, f64::max);
            assert!(worst == 0.0, "inflow {inflow}: fractions differ by {worst}");
            assert_eq!(ranged.m, full.m, "inflow {inflow}");
            assert_eq!(ranged.mass_in, full.mass_in);
            assert!(ranged.mass_error() < 1e-12 && ranged.excursion <= 1e-12);
            if inflow {
                assert!(ranged.mass_in > 0.0);
            }
        }
    }
}
