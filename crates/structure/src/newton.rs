//! Newton-Raphson on the load path with backtracking line search and automatic cut-back of
//! the load increment, on faer's sparse direct solver (symbolic factorisation once).
//!
//! A step moves the loads linearly in a load factor lambda from where the previous step left
//! them to the step's target: the inflation pressure, the scale of the prescribed
//! displacements, and the road (its height prescribed, or its upward force prescribed with the
//! height free: displacement control, then load control). Each increment of lambda is solved
//! by Newton: K du = -R with the prescribed dofs moved to their values; the step length is
//! halved while the trial point inverts an element or raises |R| more than fourfold. An increment that
//! does not converge in `max_iterations` is retried with half the increment, down to
//! `min_increment`; then the step fails with its residual history.

use crate::assembly::{LoadAt, System, TangentKind};
use crate::model::Model;
use roadgrip_fem::sparse::{CscMatrix, DirectSolver, Factorisation, FillOrdering, SolverError};
use std::time::Instant;

/// The line search takes the full Newton step unless it inverts an element or raises |R| by
/// more than this factor: near incompressibility |R| is a poor merit function and a full step
/// that raises it for one iteration still converges quadratically.
const GROWTH: f64 = 4.0;

/// Consecutive rises of |R| after which an increment counts as diverging.
const MAX_RISES: usize = 4;

/// Which linear solver the tangent goes to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tangent {
    /// Cholesky; the load stiffness of the follower pressure is symmetrised (its skew part is
    /// dropped, which costs Newton a little of its quadratic rate during inflation only).
    Symmetric,
    /// LU of the full consistent (unsymmetric) tangent.
    Unsymmetric,
    /// Cholesky of the symmetric tangent; where that is not positive definite (cords in
    /// compression, an overshooting iterate), Bunch-Kaufman LBL^T of the same tangent, and
    /// only where that is singular, Cholesky of the stabilised tangent without the softening of
    /// compressed cords for that iteration. Quadratic near an equilibrium whose tangent is
    /// indefinite (the PIARC preset's compressed belt edges), where the stabilised tangent
    /// creeps.
    Auto,
    /// Cholesky of the symmetric tangent; where that is not positive definite, of the
    /// stabilised tangent for that iteration. Linear where the tangent is indefinite, but on
    /// coarse hosts whose compressed cords buckle (the 78 mm toy tire) it finds the
    /// equilibrium where the consistent steps cycle between two iterates.
    AutoStabilised,
}

/// The fill-reducing ordering of the factorisation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ordering {
    Amd,
    /// Geometric nested dissection of the nodes (3D meshes).
    NestedDissection,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    pub tangent: Tangent,
    pub ordering: Ordering,
    pub max_iterations: usize,
    /// Converged when |R_free| <= tolerance x reference force.
    pub tolerance: f64,
    /// First increment of the load factor (fraction of a step).
    pub initial_increment: f64,
    pub min_increment: f64,
    pub verbose: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            tangent: Tangent::AutoStabilised,
            ordering: Ordering::Amd,
            max_iterations: 16,
            tolerance: 1e-6,
            initial_increment: 1.0,
            min_increment: 1e-3,
            verbose: false,
        }
    }
}

/// How the road is driven.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Road {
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
    pub road: Option<Road>,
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

/// Timing of the solver, s.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Timing {
    pub assemblies: usize,
    pub assembly_s: f64,
    pub factorisations: usize,
    pub factor_s: f64,
    pub solve_s: f64,
    pub analyse_s: f64,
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

/// The nonlinear solver with its state (displacements and loads reached so far).
pub struct Solver<'m> {
    pub system: System<'m>,
    pub options: Options,
    linear: DirectSolver,
    k: CscMatrix,
    /// Displacements, m.
    pub u: Vec<f64>,
    pub pressure: f64,
    pub fixed_scale: f64,
    pub road: Option<Road>,
    pub timing: Timing,
}

/// Why an increment failed.
struct IncrementFailure {
    history: Vec<f64>,
    inverted: Vec<usize>,
}

impl<'m> Solver<'m> {
    pub fn new(model: &'m Model, options: Options) -> Result<Self, SolveError> {
        let t = Instant::now();
        let system = System::new(model);
        let kind = match options.tangent {
            Tangent::Symmetric | Tangent::Auto | Tangent::AutoStabilised => Factorisation::Cholesky,
            Tangent::Unsymmetric => Factorisation::Lu,
        };
        let ordering = match options.ordering {
            Ordering::Amd => FillOrdering::Amd,
            Ordering::NestedDissection => {
                let mut coords = model.nodes.clone();
                if model.road_node().is_some() {
                    coords.push([f64::NAN; 3]); // the road node goes last
                }
                FillOrdering::Custom(roadgrip_fem::sparse::nested_dissection_dofs(
                    &system.pattern,
                    &coords,
                    3,
                ))
            }
        };
        let linear = DirectSolver::new(&system.pattern, kind, ordering)?;
        let k = CscMatrix::zeros(system.pattern.clone());
        let n = model.n_dofs();
        let timing = Timing {
            analyse_s: t.elapsed().as_secs_f64(),
            ..Default::default()
        };
        Ok(Solver {
            system,
            options,
            linear,
            k,
            u: vec![0.0; n],
            pressure: 0.0,
            fixed_scale: 0.0,
            road: None,
            timing,
        })
    }

    fn model(&self) -> &'m Model {
        self.system.model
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
                Some(Road::Force(f)) => f,
                _ => 0.0,
            },
        };
        let mut r = vec![0.0; self.u.len()];
        // an inverted state cannot have been reached by a converged step
        let _ = self
            .system
            .assemble(&self.u, &load, TangentKind::Symmetric, &mut r, None);
        r
    }

    /// Prescribed dofs and their values at load factor `lambda` of a step from `start`.
    fn prescribed(
        &self,
        start: &Target,
        target: &Target,
        lambda: f64,
        out: &mut Vec<(usize, f64)>,
    ) {
        out.clear();
        let m = self.model();
        let s = start.fixed_scale + lambda * (target.fixed_scale - start.fixed_scale);
        out.extend(m.fixed.iter().map(|&(d, v)| (d, s * v)));
        if let Some(r) = m.road_node() {
            out.push((3 * r, 0.0));
            out.push((3 * r + 1, 0.0));
            if let Some(Road::Height(h1)) = target.road {
                let h0 = match start.road {
                    Some(Road::Height(h)) => h,
                    _ => self.road_height(),
                };
                out.push((3 * r + 2, h0 + lambda * (h1 - h0)));
            }
        }
    }

    fn load_at(start: &Target, target: &Target, lambda: f64) -> LoadAt {
        let force = match (start.road, target.road) {
            (Some(Road::Force(f0)), Some(Road::Force(f1))) => f0 + lambda * (f1 - f0),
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
        if let (Some(Road::Force(_)), Some(Road::Height(_)) | None) = (target.road, self.road) {
            start.road = Some(Road::Force(self.contact_force()));
        }
        let mut report = StepReport::default();
        let mut lambda = 0.0;
        let mut dl = self.options.initial_increment.min(1.0);
        while lambda < 1.0 - 1e-12 {
            if roadgrip_state::interrupt::interrupted() {
                return Err(SolveError::Interrupted(name.into()));
            }
            let next = (lambda + dl).min(1.0);
            let saved = self.u.clone();
            match self.increment(&start, &target, next)? {
                Ok(hist) => {
                    if self.options.verbose {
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
                    if self.options.verbose {
                        eprintln!(
                            "  {name}: lambda {next:.4} failed ({}), cutting back",
                            fmt_hist(&fail.history)
                        );
                    }
                    dl *= 0.5;
                    if dl < self.options.min_increment {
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
        Ok(report)
    }

    /// Newton iterations at load factor `lambda`; the outer error is a linear-solver failure
    /// of the analysis, the inner one a failed increment.
    fn increment(
        &mut self,
        start: &Target,
        target: &Target,
        lambda: f64,
    ) -> Result<Result<Vec<f64>, IncrementFailure>, SolveError> {
        let load = Self::load_at(start, target, lambda);
        let mut fixed = Vec::new();
        self.prescribed(start, target, lambda, &mut fixed);
        let n = self.u.len();
        let mut is_fixed = vec![false; n];
        for &(d, _) in &fixed {
            is_fixed[d] = true;
        }
        let kind = match self.options.tangent {
            Tangent::Unsymmetric => TangentKind::Consistent,
            Tangent::Symmetric | Tangent::Auto | Tangent::AutoStabilised => TangentKind::Symmetric,
        };
        let mut r = vec![0.0; n];
        let mut history = Vec::new();
        let norms = |r: &[f64]| {
            let (mut free, mut react) = (0.0, 0.0);
            for (i, v) in r.iter().enumerate() {
                if is_fixed[i] {
                    react += v * v;
                } else {
                    free += v * v;
                }
            }
            (f64::sqrt(free), f64::sqrt(react))
        };
        let t = Instant::now();
        let first = self
            .system
            .assemble(&self.u, &load, kind, &mut r, Some(&mut self.k));
        self.timing.assembly_s += t.elapsed().as_secs_f64();
        self.timing.assemblies += 1;
        let mut reference = match first {
            Err(inverted) => return Ok(Err(IncrementFailure { history, inverted })),
            Ok(scale) => scale.max(1e-30),
        };
        let (mut rn, _) = norms(&r);
        let mut du = vec![0.0; n];
        // the last correction relative to the displacements (round-off floor detection)
        let mut last_du = f64::INFINITY;
        for it in 0..self.options.max_iterations {
            let constrained = fixed.iter().any(|&(d, v)| (v - self.u[d]).abs() > 0.0);
            history.push(rn);
            if !rn.is_finite() {
                return Ok(Err(IncrementFailure {
                    history,
                    inverted: vec![],
                }));
            }
            // a residual that has risen for MAX_RISES iterations in a row is diverging: give
            // the increment up early and let the cut-back retry a smaller one
            let k = history.len();
            if k > MAX_RISES + 1 && (k - MAX_RISES..k).all(|i| history[i] > history[i - 1]) {
                return Ok(Err(IncrementFailure {
                    history,
                    inverted: vec![],
                }));
            }
            let floor = last_du <= 1e-11 && rn <= 1e-4 * reference;
            if !constrained && (rn <= self.options.tolerance * reference && it > 0 || floor)
                || (!constrained && rn <= 1e-14 * reference.max(1.0))
            {
                return Ok(Ok(history));
            }
            let ok = self.direction(&load, target.road, &fixed, &r, &mut du)?;
            if !ok {
                return Ok(Err(IncrementFailure {
                    history,
                    inverted: vec![],
                }));
            }
            let base = self.u.clone();
            // line search: halve while the trial inverts elements or raises |R|
            let mut alpha = 1.0;
            loop {
                for i in 0..n {
                    self.u[i] = base[i] + alpha * du[i];
                }
                for &(d, v) in &fixed {
                    self.u[d] = v;
                }
                let t = Instant::now();
                let res = self
                    .system
                    .assemble(&self.u, &load, kind, &mut r, Some(&mut self.k));
                self.timing.assembly_s += t.elapsed().as_secs_f64();
                self.timing.assemblies += 1;
                let ok = match res {
                    Ok(scale) => {
                        let (trial, _) = norms(&r);
                        reference = reference.max(scale);
                        let accept = constrained
                            || trial < GROWTH * rn
                            || trial <= self.options.tolerance * reference;
                        if accept || alpha < 0.1 {
                            rn = trial;
                            true
                        } else {
                            false
                        }
                    }
                    Err(inv) => {
                        if alpha < 0.1 {
                            history.push(f64::NAN);
                            return Ok(Err(IncrementFailure {
                                history,
                                inverted: inv,
                            }));
                        }
                        false
                    }
                };
                if ok {
                    break;
                }
                alpha *= 0.5;
            }
            let u_max = self.u.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let du_max = du.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            last_du = alpha * du_max / u_max.max(1e-300);
        }
        history.push(rn);
        Ok(Err(IncrementFailure {
            history,
            inverted: vec![],
        }))
    }

    /// The Newton correction K du = -R at the current iterate, with the prescribed dofs moved
    /// to their values; `self.k` holds the tangent of `self.u` on entry. The tangent is
    /// factorised by Cholesky; where it is not positive definite (cords in compression), under
    /// `Tangent::Auto` by Bunch-Kaufman LBL^T, so that Newton keeps its quadratic rate on the
    /// consistent tangent, and under `Tangent::AutoStabilised` (or where the LBL^T solve is
    /// not accurate: a singular tangent) the correction comes from the stabilised tangent,
    /// which is positive definite and converges linearly. Ok(false): no correction could be
    /// computed.
    fn direction(
        &mut self,
        load: &LoadAt,
        road: Option<Road>,
        fixed: &[(usize, f64)],
        r: &[f64],
        du: &mut [f64],
    ) -> Result<bool, SolveError> {
        let n = du.len();
        for (d, v) in du.iter_mut().zip(r) {
            *d = -v;
        }
        self.constrain(road, fixed, du);
        let t = Instant::now();
        let mut factored = self.linear.factor(&self.k);
        self.timing.factor_s += t.elapsed().as_secs_f64();
        if factored.is_err() && self.options.tangent == Tangent::Auto {
            let rhs = du.to_vec();
            let t = Instant::now();
            self.linear.factor_indefinite(&self.k)?;
            self.timing.factor_s += t.elapsed().as_secs_f64();
            self.timing.factorisations += 1;
            let t = Instant::now();
            self.linear.solve(du);
            self.timing.solve_s += t.elapsed().as_secs_f64();
            // accepted if it solves the system to 1e-8 (a singular tangent does not)
            let mut kx = vec![0.0; n];
            self.k.mul_vec(du, &mut kx);
            let err = kx
                .iter()
                .zip(&rhs)
                .map(|(a, b)| (a - b).powi(2))
                .sum::<f64>();
            let size = rhs.iter().map(|b| b * b).sum::<f64>();
            if err.is_finite() && err <= 1e-16 * size {
                if self.options.verbose {
                    eprintln!("  tangent indefinite: LBL^T");
                }
                return Ok(true);
            }
        }
        let stabilise = matches!(
            self.options.tangent,
            Tangent::Auto | Tangent::AutoStabilised
        );
        if factored.is_err() && stabilise {
            if self.options.verbose {
                eprintln!("  tangent not positive definite: stabilised tangent for this iteration");
            }
            let t = Instant::now();
            let mut r2 = vec![0.0; n];
            let res = self.system.assemble(
                &self.u,
                load,
                TangentKind::Stabilised,
                &mut r2,
                Some(&mut self.k),
            );
            self.timing.assembly_s += t.elapsed().as_secs_f64();
            self.timing.assemblies += 1;
            if res.is_err() {
                return Ok(false);
            }
            for (d, v) in du.iter_mut().zip(&r2) {
                *d = -v;
            }
            self.constrain(road, fixed, du);
            let t = Instant::now();
            factored = self.linear.factor(&self.k);
            self.timing.factor_s += t.elapsed().as_secs_f64();
        }
        if let Err(e) = factored {
            if self.options.verbose {
                eprintln!("  factorisation failed: {e}");
            }
            return Ok(false);
        }
        self.timing.factorisations += 1;
        let t = Instant::now();
        self.linear.solve(du);
        self.timing.solve_s += t.elapsed().as_secs_f64();
        Ok(true)
    }

    /// Move the prescribed dofs to their values in K du = rhs (unit-scaled rows). Under load
    /// control the road's vertical dof is held by the active contact only, and an iterate that
    /// lifts the tire off the road would leave it singular: a tiny spring in the matrix alone
    /// (not the residual) keeps the system regular without moving the converged solution.
    fn constrain(&mut self, road: Option<Road>, fixed: &[(usize, f64)], du: &mut [f64]) {
        let diag = self.k.diagonal();
        let scale = diag.iter().map(|v| v.abs()).sum::<f64>() / diag.len() as f64;
        if let (Some(r), Some(Road::Force(_))) = (self.model().road_node(), road) {
            let d = 3 * r + 2;
            if let Some(pos) = self.k.pattern.position(d, d) {
                self.k.values[pos] += 1e-6 * scale.max(diag[d].abs());
            }
        }
        for &(d, v) in fixed {
            self.k.constrain(d, v - self.u[d], scale.max(1e-30), du);
        }
    }
}
