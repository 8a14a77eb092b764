//! The partitioned quasi-steady coupling of the water film and a deforming body.
//!
//! In the axle frame the flow under a tire rolling at constant speed is steady, so the coupled
//! state is a fixed point f = G(f) of the water's nodal forces f on the body: the structure
//! takes its shape under f (a static solve, no inertia), the water solver computes the flow
//! around that shape and returns its time-averaged forces G(f) (over the last third of
//! `flow_throughs` box lengths / speed, as the rigid-tire case averages), and f moves towards
//! G(f) with the relaxation of [`crate::relaxation`], by at most `max_step` of the force scale
//! per pass and never beyond what the body can carry ([`Structure::max_lift`]).
//!
//! Each pass starts a fresh flow on its shape (water at rest on the pavement, the film at its
//! depth; hydro I's set-up): carrying one flow on from shape to shape would move the body
//! through the water between passes, and the water solver does not survive the tread lifting
//! off the pavement under a loaded wedge in one go (measured: CFL 0.8-37 blow-ups on the
//! ASTM E524 tire at 80-90 km/h, with the shape moved at once or over a fifth of a pass). A
//! fresh flow per pass costs a full flow time per pass and makes each pass the flow of its
//! shape alone, so the rigid limit is hydro I exactly.
//!
//! Why this scheme: with no structural inertia in the iteration there is no added-mass
//! instability (the rubber/water density ratio near 1 that makes implicit partitioned
//! transient schemes diverge); what can make the plain iteration diverge is a water force that
//! reacts to the shape more strongly than the structure resists it, which Aitken's relaxation
//! handles.
//!
//! Converged when the change of the vertical resultant (the lift) between the forces applied
//! and those computed on the resulting shape is below `tolerance` x the force scale (the wheel
//! load). The structure can also saturate (the tire floats: its road contact force has reached
//! its floor), which ends the iteration too.

use crate::error::Error;
use crate::relaxation::{Relaxation, Relaxer};
use roadgrip_hydro::body::pressure_load;
use roadgrip_hydro::fluid::Fluid;
use roadgrip_hydro::runner;
use roadgrip_state::hydro::SolverRecord;
use roadgrip_state::trisurface::TriSurface;

/// A deforming body in the water (the FE tire; a rigid body in the limit).
pub trait Structure {
    /// The wetted surface: closed, outward triangles in the water frame with the node
    /// velocities; the same nodes and triangles at every call.
    fn surface(&self) -> Result<TriSurface, String>;
    /// Solve the structure under the water's forces `load` on the surface's nodes (3 per
    /// node, N; what the water box holds of the body).
    fn solve(&mut self, load: &[f64]) -> Result<(), String>;
    /// The whole body's resultant of such a load, N (a half box's load mirrored).
    fn resultant(&self, load: &[f64]) -> [f64; 3];
    /// The force the convergence is measured against, N.
    fn force_scale(&self) -> f64;
    /// The body can carry no more of the water's load (the tire floats).
    fn saturated(&self) -> bool {
        false
    }
    /// The largest lift the body can be given, N (the tire: its wheel load less the floor of
    /// its road contact); `None`: no limit.
    fn max_lift(&self) -> Option<f64> {
        None
    }
}

/// How the coupling iterates.
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// Length of a pass, in box lengths / speed.
    pub flow_throughs: f64,
    /// Load evaluations averaged per pass (over its last third).
    pub samples: usize,
    pub max_iterations: usize,
    /// Converged when |lift applied - lift computed| <= tolerance x force scale.
    pub tolerance: f64,
    pub relaxation: Relaxation,
    /// A residual this many times the first one (after the third pass) is divergence.
    pub divergence: f64,
    /// A computed force larger than this many times the force scale is not a water force (a
    /// spike of the water solver that its CFL and mass checks let through: 30.7 kN of lift on
    /// the 4.8 kN ASTM E524 once): the run stops as unstable.
    pub implausible: f64,
    /// Largest change of the applied lift from one pass to the next, as a fraction of the
    /// force scale: the body's shape jumps between passes, and a large jump (the tire rising
    /// off the road by a good part of its deflection) releases the water held under it at
    /// once, which the water solver does not survive.
    pub max_step: f64,
    pub progress: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            flow_throughs: 1.0,
            samples: 40,
            max_iterations: 8,
            tolerance: 0.02,
            // the tire's lift grows with the load it takes off the road (the tread rises, the
            // wedge deepens): slopes of 0.2-0.5 on the PIARC tire want omega 1.25-2
            relaxation: Relaxation::Aitken {
                start: 0.5,
                max: 2.5,
            },
            divergence: 10.0,
            implausible: 3.0,
            max_step: 0.25,
            progress: false,
        }
    }
}

/// One pass.
#[derive(Debug, Clone, PartialEq)]
pub struct Pass {
    /// Vertical resultant computed by the water solver on this pass's shape, N.
    pub lift_n: f64,
    /// Vertical resultant of the forces the structure carried, N.
    pub applied_lift_n: f64,
    /// |lift - applied| / force scale.
    pub residual: f64,
    /// Relaxation factor of the update after this pass (NaN when none followed).
    pub omega: f64,
    pub steps: u64,
}

/// The end of a coupled iteration.
pub struct Outcome {
    pub passes: Vec<Pass>,
    pub converged: bool,
    /// The body floated (the structure saturated).
    pub saturated: bool,
    /// The water's forces on the last shape (surface nodes, N) and those the structure carries.
    pub computed: Vec<f64>,
    pub applied: Vec<f64>,
    /// The water solver's record over all passes (the largest mass error of any).
    pub record: SolverRecord,
    /// The surface and the flow of the last pass.
    pub surface: TriSurface,
    pub fluid: Fluid,
}

/// Couple the water at `speed` m/s through a box `box_length` m long, a fresh flow of
/// `flow_for` around each shape, and `body`; `case` names the point in messages.
pub fn couple(
    flow_for: impl Fn(&TriSurface) -> Result<Fluid, Error>,
    speed: f64,
    box_length: f64,
    body: &mut impl Structure,
    opts: &Options,
    case: &str,
) -> Result<Outcome, Error> {
    let scale = body.force_scale();
    let mut relax = Relaxer::new(opts.relaxation);
    let mut applied: Vec<f64> = Vec::new();
    let mut passes: Vec<Pass> = Vec::new();
    let (mut steps, mut simulated, mut wall, mut mass) = (0u64, 0.0, 0.0, 0.0f64);
    loop {
        let k = passes.len();
        let surface = body.surface().map_err(|message| Error::Structure {
            case: case.into(),
            iteration: k + 1,
            message,
        })?;
        if applied.is_empty() {
            applied = vec![0.0; 3 * surface.nodes.len()];
        }
        let mut fluid = flow_for(&surface)?;
        let t_end = opts.flow_throughs * box_length / speed;
        let window = t_end * 2.0 / 3.0;
        let every = (t_end - window) / opts.samples.max(1) as f64;
        let (mut sum, mut count) = (vec![0.0; applied.len()], 0usize);
        let mut next = window;
        let label = format!("{case}, pass {}", k + 1);
        let rec = runner::advance(&mut fluid, t_end, &label, opts.progress, |fl| {
            if fl.time >= next {
                let load = pressure_load(fl, &surface);
                for (s, f) in sum.chunks_exact_mut(3).zip(&load.nodal) {
                    for c in 0..3 {
                        s[c] += f[c];
                    }
                }
                count += 1;
                next += every;
            }
        });
        if let Err(e) = runner::check(&rec) {
            return Err(match e {
                roadgrip_hydro::Error::Interrupted(m) => {
                    Error::Interrupted(format!("{label}: {m}"))
                }
                other => Error::Unstable {
                    case: case.into(),
                    iteration: k + 1,
                    message: other.to_string(),
                    residuals: passes.iter().map(|p| p.residual).collect(),
                },
            });
        }
        steps += rec.steps;
        simulated += rec.simulated_time_s;
        wall += runner::wall_time(&rec);
        mass = mass.max(rec.mass_error_rel);
        let computed: Vec<f64> = sum.iter().map(|s| s / count.max(1) as f64).collect();
        let (lift, held) = (body.resultant(&computed)[2], body.resultant(&applied)[2]);
        if lift.abs() > opts.implausible * scale {
            return Err(Error::Unstable {
                case: case.into(),
                iteration: k + 1,
                message: format!(
                    "the water solver returned a lift of {lift:.0} N, over {} times the force \
                     scale of {scale:.0} N: not a water force on this body",
                    opts.implausible
                ),
                residuals: passes.iter().map(|p| p.residual).collect(),
            });
        }
        let residual = (lift - held).abs() / scale;
        let mut pass = Pass {
            lift_n: lift,
            applied_lift_n: held,
            residual,
            omega: f64::NAN,
            steps: rec.steps,
        };
        let first = passes.first().map_or(residual, |p| p.residual);
        let diverged = !residual.is_finite()
            || (k >= 3 && residual > opts.divergence * first.max(opts.tolerance));
        let converged = k > 0 && residual <= opts.tolerance;
        let floating = body.saturated() && lift >= held;
        let last = k + 1 >= opts.max_iterations;
        if diverged {
            passes.push(pass);
            return Err(Error::Diverged {
                case: case.into(),
                iteration: k + 1,
                residuals: passes.iter().map(|p| p.residual).collect(),
            });
        }
        if converged || floating || last {
            passes.push(pass);
            let record = SolverRecord {
                case: case.into(),
                cells: rec.cells,
                steps,
                simulated_time_s: simulated,
                mass_error_rel: mass,
                fraction_excursion: fluid.excursion,
                cell_updates_per_s: (rec.cells * steps) as f64 / wall.max(1e-9),
                status: "completed".into(),
            };
            return Ok(Outcome {
                passes,
                converged,
                saturated: floating,
                computed,
                applied,
                record,
                surface,
                fluid,
            });
        }
        let before = applied.clone();
        pass.omega = relax.update(&mut applied, &computed, |r| body.resultant(r)[2]);
        limit_step(
            &mut applied,
            &before,
            body,
            opts.max_step * scale,
            &mut relax,
        );
        if opts.progress {
            eprintln!(
                "{label}: lift {lift:.0} N on the shape of {held:.0} N, residual {:.3} of the load, \
                 relaxation {:.2}",
                residual, pass.omega
            );
        }
        passes.push(pass);
        body.solve(&applied).map_err(|message| {
            if message.contains("interrupted") {
                Error::Interrupted(format!("{case}, iteration {}: {message}", k + 1))
            } else {
                Error::Structure {
                    case: case.into(),
                    iteration: k + 1,
                    message,
                }
            }
        })?;
    }
}

/// Shorten the update from `before` to `applied` so that the applied lift moves by at most
/// `max` (N) and stays within the body's [`Structure::max_lift`]; the relaxation factor is
/// shortened with it, so Aitken's next secant knows the step taken.
fn limit_step(
    applied: &mut [f64],
    before: &[f64],
    body: &impl Structure,
    max: f64,
    relax: &mut Relaxer,
) {
    let (l0, l1) = (body.resultant(before)[2], body.resultant(applied)[2]);
    let mut target = l1.clamp(l0 - max, l0 + max);
    if let Some(cap) = body.max_lift() {
        target = target.min(cap.max(l0));
    }
    if l1 != l0 && target != l1 {
        let s = (target - l0) / (l1 - l0);
        for (a, b) in applied.iter_mut().zip(before) {
            *a = b + s * (*a - b);
        }
        relax.shorten(s);
    }
}
