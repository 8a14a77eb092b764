//! The load path of a static solve: steps that move the loads linearly in a load factor
//! lambda from where the previous step left them to the step's target (the inflation
//! pressure, the scale of the prescribed displacements, and the road: its height prescribed,
//! or its upward force prescribed with the height free: displacement control, then load
//! control). Each increment of lambda is one [`Newton::solve`]; an increment that does not
//! converge in `max_iterations` is retried with half the increment, down to `min_increment`;
//! then the step fails with its residual history. Increments that converge in at most 6
//! iterations let the next one grow by half.
//!
//! A step also moves a dead nodal load (the water's pressure forces of the hydro coupling),
//! linearly from the field the last step ended with to the one [`Solver::set_external`] gave:
//! f_ext(lambda) = (1 - lambda) f_from + lambda f_to, N per dof.

use crate::assembly::{LoadAt, System};
use crate::model::Model;
use crate::newton::{Failure, Newton, Options, Ordering, Problem, TangentKind, Timing};
use crate::symmetry::half_turn;
use roadgrip_fem::sparse::{CscMatrix, Reduction, SolverError};

/// How the road is driven.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RoadControl {
    /// Upward displacement of the road plane, m.
    Height(f64),
    /// Upward force on the road, N (its height free).
    Force(f64),
}

/// Where a step takes the loads.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Target {
    pub pressure: f64,
    /// Scale of the model's prescribed displacements.
    pub fixed_scale: f64,
    pub road: Option<RoadControl>,
}

/// The convergence record of one step.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct StepReport {
    pub increments: usize,
    pub iterations: usize,
    pub cutbacks: usize,
    /// |R_free| at each iteration of each accepted increment, N.
    pub residuals: Vec<Vec<f64>>,
}

#[derive(Debug, thiserror::Error)]
pub enum SolveError {
    #[error("step \"{step}\" diverged at load factor {lambda:.4} (increment {increment:.2e} below the minimum); last residual history |R| (N): {}{}", fmt_hist(.history), fmt_inv(.inverted))]
    Diverged {
        step: String,
        lambda: f64,
        increment: f64,
        history: Vec<f64>,
        inverted: Vec<usize>,
    },
    #[error("linear solver: {0}")]
    Linear(#[from] SolverError),
    #[error("interrupted in step \"{0}\"")]
    Interrupted(String),
}

fn fmt_hist(h: &[f64]) -> String {
    h.iter()
        .map(|r| format!("{r:.3e}"))
        .collect::<Vec<_>>()
        .join(", ")
}

fn fmt_inv(ids: &[usize]) -> String {
    if ids.is_empty() {
        String::new()
    } else {
        let shown: Vec<String> = ids.iter().take(20).map(|i| i.to_string()).collect();
        format!(
            "; inverted elements ({}): {}{}",
            ids.len(),
            shown.join(", "),
            if ids.len() > 20 { ", ..." } else { "" }
        )
    }
}

/// r -= f (f empty: nothing); returns |f|, the load's share of the force scale, N.
fn subtract(r: &mut [f64], f: &[f64]) -> f64 {
    for (ri, fi) in r.iter_mut().zip(f) {
        *ri -= fi;
    }
    f.iter().map(|v| v * v).sum::<f64>().sqrt()
}

/// The static solver with its state (displacements and loads reached so far).
pub struct Solver<'m> {
    pub system: System<'m>,
    pub newton: Newton,
    /// Displacements, m.
    pub u: Vec<f64>,
    pub pressure: f64,
    pub fixed_scale: f64,
    pub road: Option<RoadControl>,
    /// Energy dissipated by friction over the accepted increments, J.
    pub friction_dissipation_j: f64,
    /// Dead nodal load at the start and at the end of the next step, N per dof (empty: none).
    external: [Vec<f64>; 2],
    /// Whether the corrections are solved on the dofs of the model's half-turn symmetry.
    pub symmetry: Symmetry,
}

/// The unknowns a [`Solver`] factorises.
#[derive(Debug, Clone, PartialEq)]
pub enum Symmetry {
    /// All of them (the solver was not asked to look for a symmetry).
    Full,
    /// All of them: the model does not have the half-turn symmetry, for this reason.
    Broken(String),
    /// Half of them: the model has the half-turn symmetry ([`crate::symmetry`]).
    HalfTurn,
}

/// One increment of the load path as a [`Problem`]: the loads and prescribed dofs at its
/// load factor.
struct Increment<'s, 'm> {
    system: &'s mut System<'m>,
    load: LoadAt,
    fixed: Vec<(usize, f64)>,
    /// The road's vertical dof under load control.
    force_controlled: Option<usize>,
    /// The dead nodal load at this load factor, N per dof (empty: none).
    external: Vec<f64>,
    dissipated_j: f64,
}

impl Problem for Increment<'_, '_> {
    fn residual_and_tangent(
        &mut self,
        u: &[f64],
        kind: TangentKind,
        r: &mut [f64],
        k: Option<&mut CscMatrix>,
    ) -> Result<f64, Vec<usize>> {
        let scale = self.system.assemble(u, &self.load, kind, r, k)?;
        Ok(scale + subtract(r, &self.external))
    }

    fn prescribed(&self) -> &[(usize, f64)] {
        &self.fixed
    }

    /// Under load control the road's vertical dof is held by the active contact only, and an
    /// iterate that lifts the tire off the road would leave the tangent singular: a tiny
    /// spring in the matrix alone (not the residual) keeps it regular without moving the
    /// converged solution.
    fn regularise(&self, k: &mut CscMatrix, diagonal: &[f64], scale: f64) {
        if let Some(d) = self.force_controlled {
            if let Some(pos) = k.pattern.position(d, d) {
                k.values[pos] += 1e-6 * scale.max(diagonal[d].abs());
            }
        }
    }

    fn commit(&mut self, u: &[f64]) {
        self.dissipated_j += self.system.commit(u);
    }
}

impl<'m> Solver<'m> {
    pub fn new(model: &'m Model, options: Options) -> Result<Self, SolveError> {
        Self::build(model, options, false)
    }

    /// The solver of `model` that solves its corrections on half the unknowns where the model
    /// has the half-turn symmetry ([`crate::symmetry::half_turn`]; the static footprint on a
    /// plane road), otherwise on all of them ([`Solver::symmetry`] says which, and why). Its
    /// loads must keep the symmetry: no dead load ([`Solver::set_external`]) can be given.
    pub fn with_symmetry(model: &'m Model, options: Options) -> Result<Self, SolveError> {
        Self::build(model, options, true)
    }

    fn build(model: &'m Model, options: Options, symmetric: bool) -> Result<Self, SolveError> {
        let t = std::time::Instant::now();
        let system = System::new(model);
        // the reduction of the half-turn symmetry, or why the solver goes without it
        let reduction = if !symmetric {
            Err(None)
        } else if options.ordering != Ordering::Amd {
            Err(Some(
                "the nested-dissection ordering orders nodes, not the reduced dofs".to_string(),
            ))
        } else {
            half_turn(model)
                .and_then(|ties| Reduction::new(&system.pattern, &ties))
                .map_err(Some)
        };
        let (mut newton, symmetry) = match reduction {
            Ok(reduction) => (
                Newton::reduced(&system.pattern, reduction, options)?,
                Symmetry::HalfTurn,
            ),
            Err(why) => {
                let mut coords = model.nodes.clone();
                if model.road_node().is_some() {
                    coords.push([f64::NAN; 3]); // the road node goes last
                }
                let symmetry = why.map_or(Symmetry::Full, Symmetry::Broken);
                (Newton::new(&system.pattern, &coords, options)?, symmetry)
            }
        };
        newton.timing.analyse_s = t.elapsed().as_secs_f64();
        Ok(Solver {
            system,
            newton,
            u: vec![0.0; model.n_dofs()],
            pressure: 0.0,
            fixed_scale: 0.0,
            road: None,
            friction_dissipation_j: 0.0,
            external: [vec![], vec![]],
            symmetry,
        })
    }

    /// The dead nodal load the next step ends with (N per dof, `n_dofs` long; the road node's
    /// entries are ignored): the step moves it linearly from the one the last step ended with.
    pub fn set_external(&mut self, mut f: Vec<f64>) {
        assert_eq!(f.len(), self.u.len(), "one external force per dof");
        assert!(
            self.symmetry != Symmetry::HalfTurn,
            "a dead load on a solver of the symmetric half"
        );
        if let Some(r) = self.model().road_node() {
            f[3 * r..3 * r + 3].fill(0.0);
        }
        if self.external[1].is_empty() {
            self.external[1] = vec![0.0; f.len()];
        }
        self.external[0] = std::mem::replace(&mut self.external[1], f);
    }

    /// The dead nodal load reached (N per dof; empty when there is none).
    pub fn external(&self) -> &[f64] {
        &self.external[1]
    }

    /// The dead nodal load at load factor `lambda` of the next step.
    fn external_at(&self, lambda: f64) -> Vec<f64> {
        let [from, to] = &self.external;
        from.iter()
            .zip(to)
            .map(|(a, b)| a + lambda * (b - a))
            .collect()
    }

    fn model(&self) -> &'m Model {
        self.system.model
    }

    /// The solver's options.
    pub fn options(&self) -> &Options {
        &self.newton.options
    }

    /// Timing of the solver so far.
    pub fn timing(&self) -> Timing {
        self.newton.timing
    }

    /// Current height (upward displacement) of the road, m.
    pub fn road_height(&self) -> f64 {
        self.model().road_node().map_or(0.0, |r| self.u[3 * r + 2])
    }

    /// Total contact force on the road, N.
    pub fn contact_force(&self) -> f64 {
        self.system.contact_state(&self.u).iter().map(|c| c.1).sum()
    }

    /// The residual R = f_int - f_ext at the reached state: on prescribed dofs, the reactions
    /// (N); on free dofs, the equilibrium error.
    pub fn residual(&self) -> Vec<f64> {
        let load = LoadAt {
            pressure: self.pressure,
            road_force: match self.road {
                Some(RoadControl::Force(f)) => f,
                _ => 0.0,
            },
        };
        let mut r = vec![0.0; self.u.len()];
        // an inverted state cannot have been reached by a converged step
        let _ = self
            .system
            .assemble(&self.u, &load, TangentKind::Symmetric, &mut r, None);
        subtract(&mut r, &self.external[1]);
        r
    }

    /// The upward force the prescribed dofs (the rim, held at the axle) take from the tire,
    /// N: the wheel load as the axle carries it (the sum of the vertical reactions).
    pub fn axle_reaction_z(&self) -> f64 {
        let r = self.residual();
        let road = self.model().road_node().map(|n| 3 * n + 2);
        let mut seen = vec![false; r.len()];
        self.model()
            .fixed
            .iter()
            .filter(|&&(d, _)| {
                d % 3 == 2 && Some(d) != road && !std::mem::replace(&mut seen[d], true)
            })
            .map(|&(d, _)| -r[d])
            .sum()
    }

    /// Prescribed dofs and their values at load factor `lambda` of a step from `start`.
    fn prescribed(&self, start: &Target, target: &Target, lambda: f64) -> Vec<(usize, f64)> {
        let m = self.model();
        let s = start.fixed_scale + lambda * (target.fixed_scale - start.fixed_scale);
        let mut out: Vec<(usize, f64)> = m.fixed.iter().map(|&(d, v)| (d, s * v)).collect();
        if let Some(r) = m.road_node() {
            out.push((3 * r, 0.0));
            out.push((3 * r + 1, 0.0));
            if let Some(RoadControl::Height(h1)) = target.road {
                let h0 = match start.road {
                    Some(RoadControl::Height(h)) => h,
                    _ => self.road_height(),
                };
                out.push((3 * r + 2, h0 + lambda * (h1 - h0)));
            }
        }
        out
    }

    fn load_at(start: &Target, target: &Target, lambda: f64) -> LoadAt {
        let force = match (start.road, target.road) {
            (Some(RoadControl::Force(f0)), Some(RoadControl::Force(f1))) => f0 + lambda * (f1 - f0),
            _ => 0.0,
        };
        LoadAt {
            pressure: start.pressure + lambda * (target.pressure - start.pressure),
            road_force: force,
        }
    }

    /// Solve one step to `target`.
    pub fn step(&mut self, name: &str, target: Target) -> Result<StepReport, SolveError> {
        let mut start = Target {
            pressure: self.pressure,
            fixed_scale: self.fixed_scale,
            road: self.road,
        };
        // switching from displacement to load control: the force starts at the reaction
        if let (Some(RoadControl::Force(_)), Some(RoadControl::Height(_)) | None) =
            (target.road, self.road)
        {
            start.road = Some(RoadControl::Force(self.contact_force()));
        }
        let mut report = StepReport::default();
        let mut lambda = 0.0;
        let options = self.newton.options.clone();
        let mut dl = options.initial_increment.min(1.0);
        while lambda < 1.0 - 1e-12 {
            if roadgrip_state::interrupt::interrupted() {
                return Err(SolveError::Interrupted(name.into()));
            }
            let next = (lambda + dl).min(1.0);
            let saved = self.u.clone();
            match self.increment(&start, &target, next)? {
                Ok(hist) => {
                    if options.verbose {
                        eprintln!(
                            "  {name}: lambda {next:.4} in {} iterations, |R| {}",
                            hist.len(),
                            fmt_hist(&hist)
                        );
                    }
                    report.increments += 1;
                    report.iterations += hist.len();
                    let fast = hist.len() <= 6;
                    report.residuals.push(hist);
                    lambda = next;
                    if fast {
                        dl = (dl * 1.5).min(1.0);
                    }
                }
                Err(fail) => {
                    self.u = saved;
                    report.cutbacks += 1;
                    if options.verbose {
                        eprintln!(
                            "  {name}: lambda {next:.4} failed ({}), cutting back",
                            fmt_hist(&fail.history)
                        );
                    }
                    dl *= 0.5;
                    if dl < options.min_increment {
                        return Err(SolveError::Diverged {
                            step: name.into(),
                            lambda,
                            increment: dl,
                            history: fail.history,
                            inverted: fail.inverted,
                        });
                    }
                }
            }
        }
        self.pressure = target.pressure;
        self.fixed_scale = target.fixed_scale;
        self.road = target.road;
        self.external[0] = self.external[1].clone();
        Ok(report)
    }

    /// Newton at load factor `lambda`; the outer error is a linear-solver failure of the
    /// analysis, the inner one a failed increment.
    fn increment(
        &mut self,
        start: &Target,
        target: &Target,
        lambda: f64,
    ) -> Result<Result<Vec<f64>, Failure>, SolverError> {
        let fixed = self.prescribed(start, target, lambda);
        let force_controlled = match (self.model().road_node(), target.road) {
            (Some(r), Some(RoadControl::Force(_))) => Some(3 * r + 2),
            _ => None,
        };
        let external = self.external_at(lambda);
        let mut problem = Increment {
            system: &mut self.system,
            load: Self::load_at(start, target, lambda),
            fixed,
            force_controlled,
            external,
            dissipated_j: 0.0,
        };
        let res = self.newton.solve(&mut problem, &mut self.u);
        self.friction_dissipation_j += problem.dissipated_j;
        res
    }
}
