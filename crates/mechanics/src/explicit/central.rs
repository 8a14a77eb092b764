//! The central-difference driver (Belytschko, Liu & Moran, Nonlinear Finite Elements, 2000,
//! ch. 6): lumped mass, velocities at half steps,
//!
//! a^n = M^-1 (f_ext^n - f_int^n),  v^(n+1/2) = v^(n-1/2) + dt a^n,  x^(n+1) = x^n + dt v^(n+1/2),
//!
//! prescribed components placed at x(t^(n+1)) with the force the drive takes,
//! R^n = f_int^n - f_ext^n + M (v^(n+1/2) - v^(n-1/2)) / dt. The start takes
//! v^(-1/2) = v^0 - dt/2 a^0 from the forces at x^0, so v^0 is the mean of the first two
//! half-step velocities.
//!
//! Energy balance (every step): with v^n = (v^(n-1/2) + v^(n+1/2)) / 2 every force's work over
//! step n is dt f^n . v^n, and the scheme keeps exactly
//! K^(n+1/2) - K^(-1/2) = sum_k dt (f_ext^k - f_int^k + R^k) . v^k. The internal work is then
//! checked against what the materials say they hold and lose: the rubber's free energy and
//! hourglass energy at x^n, the dashpots' dissipation, the cords' energy, the penalty and stick
//! energy and the friction dissipation of the contact; the external work is that of the
//! inflation pressure, of the drives and of the road's motion. The relative error
//!
//! (K + E_int + E_hg + D_visc + E_contact + D_fric - W_ext) - (the same at the start),
//! divided by the largest of K, |E_int - E_int,0|, |W_ext| and D_visc + D_fric,
//!
//! is reported with every step.

use super::gather::Incidence;
use super::prescribed::{fixed_components, Motion, Prescribed};
use super::rebar::Rebar;
use super::road_contact::RoadContact;
use super::solids::{Inverted, Solids};
use crate::model::Face;
use rayon::prelude::*;
use roadgrip_fem::shape::{Quad4, Tri3};
use roadgrip_fem::solid::pressure_face;

/// Why a run cannot go on.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Unstable {
    #[error("{0}")]
    Inverted(#[from] Inverted),
    #[error("node {node} left the finite numbers (position or velocity NaN or infinite)")]
    NonFinite { node: usize },
}

/// The energy account after a step, J.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Energies {
    /// Kinetic energy at the last half step.
    pub kinetic: f64,
    /// Free energy of the rubber plus the cords' energy.
    pub internal: f64,
    pub hourglass: f64,
    /// Viscous dissipation since the start (the work account of [`super::rubber`]).
    pub viscous: f64,
    /// Friction dissipation since the start.
    pub friction: f64,
    /// Penalty and stick energy of the contact.
    pub contact: f64,
    /// Work of the loads (pressure, body force), the drives and the road since the start.
    pub external: f64,
    /// Of it, the loads', the drives' and the road's.
    pub load_work: f64,
    pub drive_work: f64,
    pub road_work: f64,
    /// Work of the internal forces since the start (sum dt f_int . v).
    pub internal_work: f64,
}

impl Energies {
    /// K + E_int + E_hg + D_visc + E_contact + D_fric - W_ext.
    pub fn total(&self) -> f64 {
        self.kinetic + self.internal + self.hourglass + self.viscous + self.contact + self.friction
            - self.external
    }
}

/// A drive's reaction after a step: the force the set takes from its drive (N) and its moment
/// about the motion's centre (N m; about the origin for other motions).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Reaction {
    pub force: [f64; 3],
    pub moment: [f64; 3],
}

/// The explicit model and its state.
pub struct Explicit<'m> {
    /// What the model is made of.
    pub parts: Parts<'m>,
    /// Positions now (x^n), at the step before, and at the start, m.
    pub x: Vec<[f64; 3]>,
    x_prev: Vec<[f64; 3]>,
    x_start: Vec<[f64; 3]>,
    /// Velocities at the last half step, m/s.
    pub v: Vec<[f64; 3]>,
    /// Time of `x`, s, and the step, s.
    pub t: f64,
    pub dt: f64,
    pub steps: usize,
    /// The energy account at the time of the last step's forces (t^n), and that time, s.
    pub energy: Energies,
    pub energy_t: f64,
    /// The powers of the last step's forces at t^n (internal, loads, drives, road), W.
    powers: [f64; 4],
    start_total: f64,
    start_internal: f64,
    /// Drive reactions of the last step, per prescribed set.
    pub reactions: Vec<Reaction>,
    /// Per node: bit c set if component c is prescribed, and the set's index.
    fixed_mask: Vec<u8>,
    fixed_set: Vec<u16>,
    solid_nodes: Incidence,
    rebar_nodes: Incidence,
    face_nodes: Incidence,
    face_force: Vec<[[f64; 3]; 4]>,
    f_int: Vec<[f64; 3]>,
    f_ext: Vec<[f64; 3]>,
    f_contact: Vec<[f64; 3]>,
    reaction: Vec<[f64; 3]>,
}

/// What the nodes sum over one step: kinetic energy and powers at t^n, W.
#[derive(Clone, Copy, Default)]
struct StepSums {
    kinetic: f64,
    internal: f64,
    load: f64,
    drive: f64,
    bad: Option<usize>,
}

/// What an explicit model is made of.
pub struct Parts<'m> {
    /// Reference node positions, m.
    pub reference: Vec<[f64; 3]>,
    /// Lumped mass per node, kg.
    pub mass: Vec<f64>,
    pub solids: Solids<'m>,
    pub rebar: Rebar,
    /// Faces under the follower pressure, outward.
    pub faces: Vec<Face>,
    pub pressure_pa: f64,
    /// Body acceleration on every node (gravity), m/s^2.
    pub body_acceleration: [f64; 3],
    pub contact: Option<RoadContact>,
    pub prescribed: Vec<Prescribed>,
}

impl<'m> Explicit<'m> {
    /// The model `parts` at positions `x0_current` (m) with velocities `v0` (m/s) at t = 0,
    /// step `dt` (s). The forces of the start are formed here (the rubber's history as it is
    /// set in the solids; set it before calling).
    pub fn new(
        parts: Parts<'m>,
        x0_current: Vec<[f64; 3]>,
        v0: Vec<[f64; 3]>,
        dt: f64,
    ) -> Result<Self, Unstable> {
        let n = parts.reference.len();
        let (fixed_mask, fixed_set) = fixed_components(n, &parts.prescribed);
        let solid_nodes = Incidence::new(n, parts.solids.slots.iter().flatten().copied());
        let rebar_nodes = Incidence::new(n, parts.rebar.nodes.iter().flatten().copied());
        let face_nodes = Incidence::new(
            n,
            parts.faces.iter().flat_map(|f| {
                let ids = f.nodes();
                (0..4).map(move |a| ids.get(a).copied().unwrap_or(ids[0]))
            }),
        );
        let n_faces = parts.faces.len();
        let n_sets = parts.prescribed.len();
        let mut ex = Explicit {
            parts,
            x_prev: x0_current.clone(),
            x_start: x0_current.clone(),
            x: x0_current,
            v: v0,
            t: 0.0,
            dt,
            steps: 0,
            energy: Energies::default(),
            energy_t: 0.0,
            powers: [0.0; 4],
            start_total: 0.0,
            start_internal: 0.0,
            reactions: vec![Reaction::default(); n_sets],
            fixed_mask,
            fixed_set,
            solid_nodes,
            rebar_nodes,
            face_nodes,
            face_force: vec![[[0.0; 3]; 4]; n_faces],
            f_int: vec![[0.0; 3]; n],
            f_ext: vec![[0.0; 3]; n],
            f_contact: vec![[0.0; 3]; n],
            reaction: vec![[0.0; 3]; n],
        };
        // the forces at x^0 and v^(-1/2) = v^0 - dt/2 a^0 (prescribed: from the motion)
        ex.forces(false, [0.0; 3])?;
        for i in 0..n {
            for c in 0..3 {
                if ex.fixed_mask[i] & (1 << c) != 0 {
                    let m = &ex.parts.prescribed[ex.fixed_set[i] as usize].motion;
                    let before = m.position(&ex.x_start[i], -dt)[c];
                    ex.v[i][c] = (ex.x[i][c] - before) / dt;
                } else if ex.parts.mass[i] > 0.0 {
                    let f = ex.f_ext[i][c]
                        + ex.parts.mass[i] * ex.parts.body_acceleration[c]
                        + ex.f_contact[i][c]
                        - ex.f_int[i][c];
                    ex.v[i][c] -= 0.5 * dt * f / ex.parts.mass[i];
                }
            }
        }
        ex.energy.kinetic =
            ex.v.iter()
                .zip(&ex.parts.mass)
                .map(|(v, m)| 0.5 * m * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]))
                .sum();
        ex.account();
        ex.start_total = ex.energy.total();
        ex.start_internal = ex.energy.internal;
        Ok(ex)
    }

    /// Every force at x^n: the rubber (history committed or not), the cords, the pressure and
    /// the contact (after the road moved by `dw` over the step before).
    fn forces(&mut self, commit: bool, dw: [f64; 3]) -> Result<(), Unstable> {
        self.parts.solids.update(&self.x, commit)?;
        self.parts.rebar.update(&self.x);
        let (x, p) = (&self.x, self.parts.pressure_pa);
        self.face_force
            .par_iter_mut()
            .zip(&self.parts.faces)
            .with_min_len(512)
            .for_each(|(out, face)| {
                let mut r = [0.0; 12];
                match face {
                    Face::Quad(q) => {
                        pressure_face::<Quad4, 4>(p, &q.map(|n| x[n as usize]), &mut r, None);
                    }
                    Face::Tri(t) => {
                        pressure_face::<Tri3, 3>(p, &t.map(|n| x[n as usize]), &mut r[..9], None);
                    }
                }
                // pressure_face gives the residual -f_ext (a triangle leaves its fourth zero)
                *out = std::array::from_fn(|a| std::array::from_fn(|c| -r[3 * a + c]));
            });
        if let Some(c) = &mut self.parts.contact {
            c.update(&self.x, &self.x_prev, &dw);
            for (i, &n) in c.nodes.iter().enumerate() {
                self.f_contact[n as usize] = c.state[i].force;
            }
        }
        let sf = self.parts.solids.force.as_flattened();
        let rf = self.parts.rebar.force.as_flattened();
        let ff = self.face_force.as_flattened();
        let (sn, rn, fnn) = (&self.solid_nodes, &self.rebar_nodes, &self.face_nodes);
        self.f_int
            .par_iter_mut()
            .zip(self.f_ext.par_iter_mut())
            .enumerate()
            .with_min_len(1024)
            .for_each(|(i, (fi, fe))| {
                let a = sn.sum(i, sf);
                let b = rn.sum(i, rf);
                *fi = [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
                *fe = fnn.sum(i, ff);
            });
        Ok(())
    }

    /// The material side of the account at x^n.
    fn account(&mut self) {
        let e = self.parts.solids.energies();
        self.energy.internal = e.stored_j + self.parts.rebar.total_energy();
        self.energy.hourglass = e.hourglass_j;
        self.energy.viscous = e.dissipated_j;
        if let Some(c) = &self.parts.contact {
            self.energy.contact = c.stored_j();
            self.energy.friction = c.friction_dissipated_j;
        }
        self.energy.external =
            self.energy.load_work + self.energy.drive_work + self.energy.road_work;
    }

    /// The relative energy error now (see the module).
    pub fn energy_error(&self) -> f64 {
        let e = &self.energy;
        let scale = e
            .kinetic
            .max((e.internal - self.start_internal).abs())
            .max(e.external.abs())
            .max(e.viscous + e.friction)
            .max(f64::MIN_POSITIVE);
        (e.total() - self.start_total) / scale
    }

    /// One step of `dt`.
    pub fn step(&mut self) -> Result<(), Unstable> {
        let dt = self.dt;
        let t1 = self.t + dt;
        // the road moves over the step before the contact is evaluated at x^n
        let dw = if self.steps == 0 {
            [0.0; 3]
        } else {
            self.parts
                .contact
                .as_mut()
                .map_or([0.0; 3], |c| c.advance(dt))
        };
        let road_v = self.parts.contact.as_ref().map(|c| c.velocity());
        if self.steps > 0 {
            self.forces(true, dw)?;
        } else {
            // the forces at x^0 are those of `new`, but the history must advance once
            self.forces(true, [0.0; 3])?;
        }
        let (f_int, f_ext, f_c) = (&self.f_int, &self.f_ext, &self.f_contact);
        let (mass, fixed_mask, fixed_set) = (&self.parts.mass, &self.fixed_mask, &self.fixed_set);
        let (prescribed, x_start) = (&self.parts.prescribed, &self.x_start);
        let g = self.parts.body_acceleration;
        let sums = self
            .x
            .par_iter_mut()
            .zip(self.x_prev.par_iter_mut())
            .zip(self.v.par_iter_mut())
            .zip(self.reaction.par_iter_mut())
            .enumerate()
            .with_min_len(1024)
            .fold(StepSums::default, |mut acc, (i, (((x, xp), v), r))| {
                let m = mass[i];
                let mut v_new = *v;
                let mut react = [0.0; 3];
                let target = if fixed_mask[i] != 0 {
                    let motion: &Motion = &prescribed[fixed_set[i] as usize].motion;
                    Some(motion.position(&x_start[i], t1))
                } else {
                    None
                };
                for c in 0..3 {
                    let f = f_ext[i][c] + m * g[c] + f_c[i][c] - f_int[i][c];
                    if fixed_mask[i] & (1 << c) != 0 {
                        v_new[c] = (target.expect("a prescribed node")[c] - x[c]) / dt;
                        react[c] = m * (v_new[c] - v[c]) / dt - f;
                    } else if m > 0.0 {
                        v_new[c] = v[c] + dt * f / m;
                    }
                }
                // v^n, the mean of the half steps around t^n
                let vm: [f64; 3] = std::array::from_fn(|c| 0.5 * (v[c] + v_new[c]));
                for c in 0..3 {
                    acc.internal += f_int[i][c] * vm[c];
                    acc.load += (f_ext[i][c] + m * g[c]) * vm[c];
                    acc.drive += react[c] * vm[c];
                    acc.kinetic += 0.5 * m * vm[c] * vm[c];
                }
                *xp = *x;
                for c in 0..3 {
                    x[c] += dt * v_new[c];
                }
                *v = v_new;
                *r = react;
                if !(x.iter().chain(v.iter()).all(|q| q.is_finite())) && acc.bad.is_none() {
                    acc.bad = Some(i);
                }
                acc
            })
            .reduce(StepSums::default, |a, b| StepSums {
                kinetic: a.kinetic + b.kinetic,
                internal: a.internal + b.internal,
                load: a.load + b.load,
                drive: a.drive + b.drive,
                bad: match (a.bad, b.bad) {
                    (Some(p), Some(q)) => Some(p.min(q)),
                    (p, q) => p.or(q),
                },
            });
        if let Some(node) = sums.bad {
            return Err(Unstable::NonFinite { node });
        }
        let road = match (&self.parts.contact, road_v) {
            (Some(c), Some(vr)) => {
                let f = c.last.force;
                f[0] * vr[0] + f[1] * vr[1] + f[2] * vr[2]
            }
            _ => 0.0,
        };
        // the works to t^n by the trapezoidal rule over the powers at t^(n-1) and t^n
        let powers = [sums.internal, sums.load, sums.drive, road];
        if self.steps > 0 {
            let w: [f64; 4] = std::array::from_fn(|k| 0.5 * dt * (self.powers[k] + powers[k]));
            self.energy.internal_work += w[0];
            self.energy.load_work += w[1];
            self.energy.drive_work += w[2];
            self.energy.road_work += w[3];
        }
        self.powers = powers;
        self.energy.kinetic = sums.kinetic;
        self.account();
        self.energy_t = self.t;
        if self.steps == 0 {
            self.start_total = self.energy.total();
            self.start_internal = self.energy.internal;
        }
        self.reactions_of_sets();
        self.t = t1;
        self.steps += 1;
        Ok(())
    }

    /// Sum the drive reactions per prescribed set.
    fn reactions_of_sets(&mut self) {
        for (k, p) in self.parts.prescribed.iter().enumerate() {
            let centre = match p.motion {
                Motion::Spin { centre, .. } => centre,
                _ => [0.0; 3],
            };
            let mut r = Reaction::default();
            for &i in &p.nodes {
                let f = self.reaction[i as usize];
                let x = &self.x_prev[i as usize];
                let d = [x[0] - centre[0], x[1] - centre[1], x[2] - centre[2]];
                for c in 0..3 {
                    r.force[c] += f[c];
                }
                r.moment[0] += d[1] * f[2] - d[2] * f[1];
                r.moment[1] += d[2] * f[0] - d[0] * f[2];
                r.moment[2] += d[0] * f[1] - d[1] * f[0];
            }
            self.reactions[k] = r;
        }
    }
}
