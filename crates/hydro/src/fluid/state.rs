//! Setting up a flow (an empty box, water at rest below a level, a uniform stream) and reading
//! it (mass and its error, largest speeds, pressure at a point).

use super::{Fluid, Params, DRY, MIN_TASK_CELLS, SOLID, WET};
use crate::grid::Grid;
use crate::Error;
use rayon::prelude::*;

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
}
