//! Newton-Raphson with backtracking line search on faer's sparse direct solvers (symbolic
//! factorisation once), generic over the problem: anything that gives a residual R(u), its
//! tangent dR/du, prescribed dofs and a state update at convergence ([`Problem`]). The static
//! load path ([`crate::load_path`]) is one user; the steady-rolling and hydro-coupled solves
//! are others.
//!
//! One [`Newton::solve`]: K du = -R with the prescribed dofs moved to their values (the first
//! iteration moves them, later ones keep them); the step length is halved while the trial point
//! inverts an element or raises |R_free| more than fourfold. Converged when |R_free| <=
//! tolerance x the force scale of the assembly (the largest seen in the solve), or at the
//! round-off floor. The tangent goes to Cholesky where it is symmetric (with Bunch-Kaufman
//! LBL^T or the stabilised tangent where that is not positive definite, [`Tangent`]) and to
//! LU where it is not (follower pressure, friction in slip). Before it factorises, the last
//! factorisation is tried as the preconditioner of GMRES on the new tangent
//! ([`Options::reuse_factor`]): a factorisation is kept while it still converges. Where the
//! problem has a symmetry, the corrections are solved on the dofs it leaves free
//! ([`Newton::reduced`]; the static footprint's half-turn, [`crate::symmetry`]).

use crate::krylov::gmres;
use roadgrip_fem::sparse::{
    CscMatrix, DirectSolver, Factorisation, FillOrdering, Reduction, SolverError, SparsityPattern,
};
use std::sync::Arc;
use std::time::Instant;

/// The line search takes the full Newton step unless it inverts an element or raises |R| by
/// more than this factor: near incompressibility |R| is a poor merit function and a full step
/// that raises it for one iteration still converges quadratically.
const GROWTH: f64 = 4.0;

/// Consecutive rises of |R| after which a solve counts as diverging.
const MAX_RISES: usize = 4;

/// A correction from an earlier factorisation ([`Options::reuse_factor`]): GMRES on the
/// current tangent, preconditioned by the factor, must reach |K du + R| <= this x |R| (an
/// inexact Newton step: where R is near-linear the residual still falls some 30 times per
/// iteration; the convergence test stays on R itself). On the PIARC footprint 3e-2 in 20
/// products took 7 factorisations, 1e-2 and 1e-4 in 16 products 11 and 14 (of 24 without
/// reuse); 5e-2 was too loose, its load step diverged and was cut back
/// (docs/performance.md) ...
const REUSE_TOLERANCE: f64 = 3e-2;
/// ... within this many products with the tangent (each costs one triangular solve, about a
/// fiftieth of a factorisation of the PIARC tire); otherwise the tangent is factorised anew.
const REUSE_PRODUCTS: usize = 20;
/// ... and only while |R| is above this many times the convergence target: the last
/// corrections are exact Newton steps.
const REUSE_ABOVE: f64 = 10.0;

/// Which tangent a problem assembles.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TangentKind {
    /// The consistent tangent, unsymmetric where the problem is (LU).
    Consistent,
    /// Symmetric: the symmetric part of the unsymmetric terms (Cholesky).
    Symmetric,
    /// Symmetric and positive: without the load stiffness and without the softening of cords
    /// in compression.
    Stabilised,
}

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

impl Tangent {
    /// The tangent a problem assembles for this solver.
    pub fn kind(self) -> TangentKind {
        match self {
            Tangent::Unsymmetric => TangentKind::Consistent,
            Tangent::Symmetric | Tangent::Auto | Tangent::AutoStabilised => TangentKind::Symmetric,
        }
    }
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
    /// First increment of the load factor (fraction of a step; [`crate::load_path`]).
    pub initial_increment: f64,
    pub min_increment: f64,
    /// Before factorising a tangent, try the last factorisation as the preconditioner of
    /// GMRES on it (a Newton correction to [`REUSE_TOLERANCE`] at a fraction of the cost
    /// while the tangent has changed little); factorise only where that does not converge in
    /// [`REUSE_PRODUCTS`] products, and only while |R| is above [`REUSE_ABOVE`] times the
    /// target. Off by default: the inexact corrections give up Newton's
    /// quadratic rate, which the verification tests and the rolling stage's continuation
    /// rely on; the static stage turns it on. A reused correction skips the checks of a new
    /// factorisation (the LBL^T accuracy test, the stabilised fallback; not tried under
    /// [`Tangent::AutoStabilised`]): only the line search guards it.
    pub reuse_factor: bool,
    /// Report each iteration's |R| and the tangent's fallbacks on stderr.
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
            reuse_factor: false,
            verbose: false,
        }
    }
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
    /// Corrections from an earlier factorisation ([`Options::reuse_factor`]), their products
    /// with the tangent, and the attempts that did not converge (a factorisation followed).
    pub reuses: usize,
    pub reuse_products: usize,
    pub reuse_failures: usize,
}

/// A nonlinear problem R(u) = 0 for [`Newton::solve`].
pub trait Problem {
    /// Assemble the residual R(u) (length n, N) and, if `k` is given, the tangent of `kind`
    /// into it (on the pattern the solver was built with). Returns the force scale (N) the
    /// convergence test is relative to, or the ids of inverted elements.
    fn residual_and_tangent(
        &mut self,
        u: &[f64],
        kind: TangentKind,
        r: &mut [f64],
        k: Option<&mut CscMatrix>,
    ) -> Result<f64, Vec<usize>>;

    /// Prescribed dofs and their values (m).
    fn prescribed(&self) -> &[(usize, f64)];

    /// Change the tangent before the prescribed dofs are moved into it, given its diagonal
    /// and the mean absolute diagonal (a spring that keeps a free rigid mode regular).
    fn regularise(&self, _k: &mut CscMatrix, _diagonal: &[f64], _scale: f64) {}

    /// Accept the converged `u`: move the history (friction, viscoelasticity) to it.
    fn commit(&mut self, _u: &[f64]) {}
}

/// Why a solve did not converge.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    /// |R_free| at each iteration, N (NaN where the last trial inverted elements).
    pub history: Vec<f64>,
    pub inverted: Vec<usize>,
}

/// Newton-Raphson on one sparsity pattern: the analysed solver and the tangent's storage.
pub struct Newton {
    pub options: Options,
    linear: DirectSolver,
    k: CscMatrix,
    /// Where a symmetry ties the dofs ([`Newton::reduced`]): the corrections are solved on the
    /// free dofs, with the reduced tangent's storage.
    reduced: Option<(Reduction, CscMatrix)>,
    pub timing: Timing,
}

/// The factorisation of a tangent.
fn factorisation(tangent: Tangent) -> Factorisation {
    match tangent {
        Tangent::Symmetric | Tangent::Auto | Tangent::AutoStabilised => Factorisation::Cholesky,
        Tangent::Unsymmetric => Factorisation::Lu,
    }
}

/// The matrix the factorisation sees: the tangent, or its reduction to the symmetric dofs.
fn operator<'a>(k: &'a CscMatrix, reduced: &'a Option<(Reduction, CscMatrix)>) -> &'a CscMatrix {
    reduced.as_ref().map_or(k, |(_, kr)| kr)
}

/// |R| over the free and over the prescribed dofs.
fn norms(r: &[f64], is_fixed: &[bool]) -> (f64, f64) {
    let (mut free, mut react) = (0.0, 0.0);
    for (i, v) in r.iter().enumerate() {
        if is_fixed[i] {
            react += v * v;
        } else {
            free += v * v;
        }
    }
    (f64::sqrt(free), f64::sqrt(react))
}

impl Newton {
    /// Analyse `pattern` (3 dofs per node; `coords` per node for the nested-dissection
    /// ordering, NaN for nodes without a position) for the options' tangent.
    pub fn new(
        pattern: &Arc<SparsityPattern>,
        coords: &[[f64; 3]],
        options: Options,
    ) -> Result<Self, SolverError> {
        let t = Instant::now();
        let kind = factorisation(options.tangent);
        let ordering = match options.ordering {
            Ordering::Amd => FillOrdering::Amd,
            Ordering::NestedDissection => FillOrdering::Custom(
                roadgrip_fem::sparse::nested_dissection_dofs(pattern, coords, 3),
            ),
        };
        let linear = DirectSolver::new(pattern, kind, ordering)?;
        let k = CscMatrix::zeros(pattern.clone());
        Ok(Newton {
            options,
            linear,
            k,
            reduced: None,
            timing: Timing {
                analyse_s: t.elapsed().as_secs_f64(),
                ..Default::default()
            },
        })
    }

    /// Newton on `pattern` whose corrections are solved on the dofs `reduction` leaves free
    /// (a symmetry of the problem, [`crate::symmetry`]): the tangent and the residual are
    /// assembled in full, the correction is T x with (T^T K T) x = -T^T R. Exact where the
    /// problem has the symmetry and the iterate is symmetric (then so is the correction).
    /// AMD ordering only (the nested dissection orders nodes, not reduced dofs).
    pub fn reduced(
        pattern: &Arc<SparsityPattern>,
        reduction: Reduction,
        options: Options,
    ) -> Result<Self, SolverError> {
        if options.ordering != Ordering::Amd {
            return Err(SolverError::Symbolic(
                "a reduced system is ordered by AMD (the nested dissection orders nodes)".into(),
            ));
        }
        let t = Instant::now();
        let linear = DirectSolver::new(
            &reduction.pattern,
            factorisation(options.tangent),
            FillOrdering::Amd,
        )?;
        let kr = CscMatrix::zeros(reduction.pattern.clone());
        Ok(Newton {
            options,
            linear,
            k: CscMatrix::zeros(pattern.clone()),
            reduced: Some((reduction, kr)),
            timing: Timing {
                analyse_s: t.elapsed().as_secs_f64(),
                ..Default::default()
            },
        })
    }

    /// Number of unknowns the factorisation sees.
    pub fn solved_dofs(&self) -> usize {
        operator(&self.k, &self.reduced).n()
    }

    /// The right-hand side `b` (full dofs) of the constrained tangent held in `self.k`, in the
    /// solver's dofs; reduces the tangent where there is a reduction.
    fn restrict_system(&mut self, b: &[f64]) -> Vec<f64> {
        match &mut self.reduced {
            None => b.to_vec(),
            Some((map, kr)) => {
                map.reduce(&self.k, kr);
                let mut x = vec![0.0; map.n()];
                map.restrict(b, &mut x);
                x
            }
        }
    }

    /// The solver's solution `x` as the full correction `du`.
    fn extend_correction(&self, x: &[f64], du: &mut [f64]) {
        match &self.reduced {
            None => du.copy_from_slice(x),
            Some((map, _)) => map.extend(x, du),
        }
    }

    fn assemble(
        &mut self,
        p: &mut impl Problem,
        u: &[f64],
        kind: TangentKind,
        r: &mut [f64],
    ) -> Result<f64, Vec<usize>> {
        let t = Instant::now();
        let res = p.residual_and_tangent(u, kind, r, Some(&mut self.k));
        self.timing.assembly_s += t.elapsed().as_secs_f64();
        self.timing.assemblies += 1;
        res
    }

    /// Solve R(u) = 0 from `u`; on success `u` is the solution (committed to the problem) and
    /// the |R_free| history is returned; on failure `u` is the last iterate. The outer error
    /// is a failure of the linear solver's analysis.
    pub fn solve(
        &mut self,
        p: &mut impl Problem,
        u: &mut [f64],
    ) -> Result<Result<Vec<f64>, Failure>, SolverError> {
        let fixed = p.prescribed().to_vec();
        let n = u.len();
        let mut is_fixed = vec![false; n];
        for &(d, _) in &fixed {
            is_fixed[d] = true;
        }
        let kind = self.options.tangent.kind();
        let mut r = vec![0.0; n];
        let mut history = Vec::new();
        let mut reference = match self.assemble(p, u, kind, &mut r) {
            Err(inverted) => return Ok(Err(Failure { history, inverted })),
            Ok(scale) => scale.max(1e-30),
        };
        let (mut rn, _) = norms(&r, &is_fixed);
        let mut du = vec![0.0; n];
        let mut base = vec![0.0; n];
        // the last correction relative to the displacements (round-off floor detection)
        let mut last_du = f64::INFINITY;
        let not_converged = |history: Vec<f64>| {
            Ok(Err(Failure {
                history,
                inverted: vec![],
            }))
        };
        for it in 0..self.options.max_iterations {
            let constrained = fixed.iter().any(|&(d, v)| (v - u[d]).abs() > 0.0);
            history.push(rn);
            if self.options.verbose {
                eprintln!(
                    "  iteration {it:>2}: |R| {rn:.3e} N (target {:.1e} N)",
                    self.options.tolerance * reference
                );
            }
            if !rn.is_finite() {
                return not_converged(history);
            }
            // a residual that has risen for MAX_RISES iterations in a row is diverging: give
            // the solve up early and let the caller retry a smaller step
            let k = history.len();
            if k > MAX_RISES + 1 && (k - MAX_RISES..k).all(|i| history[i] > history[i - 1]) {
                return not_converged(history);
            }
            let floor = last_du <= 1e-11 && rn <= 1e-4 * reference;
            if !constrained && (rn <= self.options.tolerance * reference && it > 0 || floor)
                || (!constrained && rn <= 1e-14 * reference.max(1.0))
            {
                p.commit(u);
                return Ok(Ok(history));
            }
            // exact corrections near the target
            let near = rn <= REUSE_ABOVE * self.options.tolerance * reference;
            if !self.direction(p, u, &fixed, &r, &mut du, !near)? {
                return not_converged(history);
            }
            base.copy_from_slice(u);
            // line search: halve while the trial inverts elements or raises |R|
            let mut alpha = 1.0;
            loop {
                for i in 0..n {
                    u[i] = base[i] + alpha * du[i];
                }
                for &(d, v) in &fixed {
                    u[d] = v;
                }
                let ok = match self.assemble(p, u, kind, &mut r) {
                    Ok(scale) => {
                        let (trial, _) = norms(&r, &is_fixed);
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
                            return Ok(Err(Failure {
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
            let u_max = u.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let du_max = du.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            last_du = alpha * du_max / u_max.max(1e-300);
        }
        history.push(rn);
        not_converged(history)
    }

    /// The Newton correction K du = -R at the current iterate, with the prescribed dofs moved
    /// to their values; `self.k` holds the tangent of `u` on entry. Under
    /// [`Options::reuse_factor`] GMRES preconditioned by the factorisation held is tried first
    /// ([`Newton::reuse`]); otherwise, or where it does not converge, the tangent is factorised
    /// by Cholesky (LU under `Tangent::Unsymmetric`); where it is not positive definite (cords
    /// in compression), under `Tangent::Auto` by Bunch-Kaufman LBL^T, so that Newton keeps
    /// its quadratic rate on the consistent tangent, and under `Tangent::AutoStabilised` (or
    /// where the LBL^T solve is not accurate: a singular tangent) the correction comes from
    /// the stabilised tangent, which is positive definite and converges linearly. Under a
    /// reduction ([`Newton::reduced`]) all of this works on the reduced system. Ok(false): no
    /// correction could be computed.
    fn direction(
        &mut self,
        p: &mut impl Problem,
        u: &[f64],
        fixed: &[(usize, f64)],
        r: &[f64],
        du: &mut [f64],
        may_reuse: bool,
    ) -> Result<bool, SolverError> {
        for (d, v) in du.iter_mut().zip(r) {
            *d = -v;
        }
        self.constrain(p, u, fixed, du);
        let mut x = self.restrict_system(du);
        // (not under AutoStabilised, whose fallback GMRES on the consistent tangent would skip)
        let reuse = may_reuse
            && self.options.reuse_factor
            && self.options.tangent != Tangent::AutoStabilised;
        if reuse && self.linear.is_factored() && self.reuse(&mut x) {
            self.extend_correction(&x, du);
            return Ok(true);
        }
        let t = Instant::now();
        let mut factored = self.linear.factor(operator(&self.k, &self.reduced));
        self.timing.factor_s += t.elapsed().as_secs_f64();
        if factored.is_err() && self.options.tangent == Tangent::Auto {
            let rhs = x.clone();
            let a = operator(&self.k, &self.reduced);
            let t = Instant::now();
            self.linear.factor_indefinite(a)?;
            self.timing.factor_s += t.elapsed().as_secs_f64();
            self.timing.factorisations += 1;
            let t = Instant::now();
            self.linear.solve(&mut x);
            self.timing.solve_s += t.elapsed().as_secs_f64();
            // accepted if it solves the system to 1e-8 (a singular tangent does not)
            let mut kx = vec![0.0; x.len()];
            a.mul_vec(&x, &mut kx);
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
                self.extend_correction(&x, du);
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
            let mut r2 = vec![0.0; du.len()];
            if self
                .assemble(p, u, TangentKind::Stabilised, &mut r2)
                .is_err()
            {
                // the rejected LBL^T factor must not precondition a later correction
                self.linear.clear();
                return Ok(false);
            }
            for (d, v) in du.iter_mut().zip(&r2) {
                *d = -v;
            }
            self.constrain(p, u, fixed, du);
            x = self.restrict_system(du);
            let t = Instant::now();
            factored = self.linear.factor(operator(&self.k, &self.reduced));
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
        self.linear.solve(&mut x);
        self.timing.solve_s += t.elapsed().as_secs_f64();
        self.extend_correction(&x, du);
        Ok(true)
    }

    /// A x = rhs (`x` holds rhs on entry; A the tangent, or its reduction under
    /// [`Newton::reduced`]) by GMRES preconditioned with the last factorisation; true if it
    /// converged (then `x` is the solution), otherwise `x` holds rhs again.
    fn reuse(&mut self, x: &mut [f64]) -> bool {
        let rhs = x.to_vec();
        let t = Instant::now();
        let (k, linear) = (operator(&self.k, &self.reduced), &self.linear);
        let report = gmres(
            &rhs,
            x,
            |v, out| k.mul_vec(v, out),
            |v, out| {
                out.copy_from_slice(v);
                linear.solve(out);
            },
            REUSE_TOLERANCE,
            REUSE_PRODUCTS,
            REUSE_PRODUCTS,
        );
        self.timing.solve_s += t.elapsed().as_secs_f64();
        self.timing.reuse_products += report.iterations;
        let usable = report.converged && x.iter().all(|v| v.is_finite());
        if self.options.verbose {
            eprintln!(
                "  {} factorisation: GMRES {} products to {:.1e}{}",
                if usable { "earlier" } else { "stale" },
                report.iterations,
                report.relative_residual,
                if usable { "" } else { ", factorising" }
            );
        }
        if usable {
            self.timing.reuses += 1;
        } else {
            self.timing.reuse_failures += 1;
            x.copy_from_slice(&rhs);
        }
        usable
    }

    /// Move the prescribed dofs to their values in K du = rhs (unit-scaled rows), after the
    /// problem's regularisation.
    fn constrain(&mut self, p: &impl Problem, u: &[f64], fixed: &[(usize, f64)], du: &mut [f64]) {
        let diag = self.k.diagonal();
        let scale = diag.iter().map(|v| v.abs()).sum::<f64>() / diag.len() as f64;
        p.regularise(&mut self.k, &diag, scale);
        for &(d, v) in fixed {
            self.k.constrain(d, v - u[d], scale.max(1e-30), du);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two springs in series with a cubic hardening, the free end loaded by F:
    /// R_0 = k u_0 + c u_0^3 - k (u_1 - u_0) - c (u_1 - u_0)^3,
    /// R_1 = k (u_1 - u_0) + c (u_1 - u_0)^3 - F; the exact solution has both springs at
    /// the force F: k s + c s^3 = F for each stretch s, so u_1 = 2 s.
    struct Springs {
        pattern: Arc<SparsityPattern>,
        k: f64,
        c: f64,
        f: f64,
        fixed: Vec<(usize, f64)>,
        commits: usize,
    }

    impl Problem for Springs {
        fn residual_and_tangent(
            &mut self,
            u: &[f64],
            _kind: TangentKind,
            r: &mut [f64],
            k: Option<&mut CscMatrix>,
        ) -> Result<f64, Vec<usize>> {
            // one node, 3 dofs: u_0, u_1 and an unused third held at 0
            let s0 = u[0];
            let s1 = u[1] - u[0];
            let f0 = self.k * s0 + self.c * s0.powi(3);
            let f1 = self.k * s1 + self.c * s1.powi(3);
            let (k0, k1) = (
                self.k + 3.0 * self.c * s0 * s0,
                self.k + 3.0 * self.c * s1 * s1,
            );
            r[0] = f0 - f1;
            r[1] = f1 - self.f;
            r[2] = u[2];
            if let Some(k) = k {
                k.fill_zero();
                let mut set = |i: usize, j: usize, v: f64| {
                    let p = k.pattern.position(i, j).unwrap();
                    k.values[p] = v;
                };
                set(0, 0, k0 + k1);
                set(0, 1, -k1);
                set(1, 0, -k1);
                set(1, 1, k1);
                set(2, 2, 1.0);
            }
            Ok(self.f.abs() + f0.abs() + f1.abs())
        }

        fn prescribed(&self) -> &[(usize, f64)] {
            &self.fixed
        }

        fn commit(&mut self, _u: &[f64]) {
            self.commits += 1;
        }
    }

    fn springs(f: f64) -> Springs {
        Springs {
            pattern: Arc::new(SparsityPattern::from_elements(
                1,
                3,
                [&[0u32][..]].into_iter(),
            )),
            k: 1.0e3,
            c: 1.0e7,
            f,
            fixed: vec![(2, 0.0)],
            commits: 0,
        }
    }

    #[test]
    fn test_newton_on_hardening_springs_in_series_converges_quadratically_to_the_closed_form() {
        // F = 50 N: k s + c s^3 = F has the root s = 0.0163 m (the cubic term 4/5 of F)
        let f = 50.0;
        for tangent in [Tangent::Symmetric, Tangent::Unsymmetric] {
            let mut p = springs(f);
            let options = Options {
                tangent,
                tolerance: 1e-12,
                ..Options::default()
            };
            let mut newton = Newton::new(&p.pattern.clone(), &[[0.0; 3]], options).unwrap();
            let mut u = vec![0.0; 3];
            let hist = newton.solve(&mut p, &mut u).unwrap().unwrap();
            // the exact stretch by bisection (monotone cubic)
            let (mut lo, mut hi) = (0.0, 1.0);
            for _ in 0..200 {
                let s = 0.5 * (lo + hi);
                if p.k * s + p.c * s.powi(3) > f {
                    hi = s;
                } else {
                    lo = s;
                }
            }
            let s = 0.5 * (lo + hi);
            assert!((u[0] - s).abs() < 1e-9 * s && (u[1] - 2.0 * s).abs() < 1e-9 * s);
            assert_eq!(p.commits, 1);
            // quadratic: once the error is small, each residual is below ~ the square of the
            // previous one relative to the force (here: the last three ratios shrink)
            let rel: Vec<f64> = hist.iter().map(|r| r / f).collect();
            let n = rel.len();
            assert!(n <= 14, "{rel:?}");
            assert!(
                rel[n - 1] <= 10.0 * rel[n - 2] * rel[n - 2] + 1e-14,
                "{tangent:?}: {rel:?}"
            );
        }
    }

    /// A chain of m hardening springs k_i s + c s^3 from a wall, the free end loaded by F:
    /// each spring carries F, so each stretch solves k_i s + c s^3 = F.
    struct Chain {
        pattern: Arc<SparsityPattern>,
        k: Vec<f64>,
        c: f64,
        f: f64,
        fixed: Vec<(usize, f64)>,
    }

    impl Chain {
        fn new(m: usize, f: f64) -> Self {
            let pairs: Vec<[u32; 2]> = (0..m as u32 - 1).map(|i| [i, i + 1]).collect();
            Chain {
                pattern: Arc::new(SparsityPattern::from_elements(
                    m,
                    3,
                    pairs.iter().map(|p| &p[..]),
                )),
                k: (0..m)
                    .map(|i| 1.0e3 * (1.0 + i as f64 / m as f64))
                    .collect(),
                c: 1.0e7,
                f,
                // node i moves along its first dof only
                fixed: (0..m)
                    .flat_map(|i| [(3 * i + 1, 0.0), (3 * i + 2, 0.0)])
                    .collect(),
            }
        }
    }

    impl Problem for Chain {
        fn residual_and_tangent(
            &mut self,
            u: &[f64],
            _kind: TangentKind,
            r: &mut [f64],
            mut k: Option<&mut CscMatrix>,
        ) -> Result<f64, Vec<usize>> {
            let m = self.k.len();
            r.iter_mut().for_each(|v| *v = 0.0);
            if let Some(k) = k.as_deref_mut() {
                k.fill_zero();
            }
            let mut scale = self.f.abs();
            for i in 0..m {
                let (a, b) = (if i > 0 { Some(3 * (i - 1)) } else { None }, 3 * i);
                let s = u[b] - a.map_or(0.0, |a| u[a]);
                let force = self.k[i] * s + self.c * s.powi(3);
                let stiff = self.k[i] + 3.0 * self.c * s * s;
                scale += force.abs();
                r[b] += force;
                if let Some(a) = a {
                    r[a] -= force;
                }
                if let Some(k) = k.as_deref_mut() {
                    let mut add = |i: usize, j: usize, v: f64| {
                        let p = k.pattern.position(i, j).unwrap();
                        k.values[p] += v;
                    };
                    add(b, b, stiff);
                    if let Some(a) = a {
                        add(a, a, stiff);
                        add(a, b, -stiff);
                        add(b, a, -stiff);
                    }
                }
            }
            r[3 * (m - 1)] -= self.f;
            for &(d, _) in &self.fixed {
                r[d] = u[d];
                if let Some(k) = k.as_deref_mut() {
                    let p = k.pattern.position(d, d).unwrap();
                    k.values[p] = 1.0;
                }
            }
            Ok(scale)
        }

        fn prescribed(&self) -> &[(usize, f64)] {
            &self.fixed
        }
    }

    #[test]
    fn test_newton_reusing_an_earlier_factorisation_reaches_the_closed_form_with_fewer_factorisations(
    ) {
        let (m, f) = (40, 50.0);
        let mut runs = Vec::new();
        for reuse_factor in [false, true] {
            let mut p = Chain::new(m, f);
            let options = Options {
                tangent: Tangent::Symmetric,
                tolerance: 1e-10,
                max_iterations: 40,
                reuse_factor,
                ..Options::default()
            };
            let coords = vec![[0.0; 3]; m];
            let mut newton = Newton::new(&p.pattern.clone(), &coords, options).unwrap();
            let mut u = vec![0.0; 3 * m];
            let hist = newton.solve(&mut p, &mut u).unwrap().unwrap();
            // each stretch against k_i s + c s^3 = F solved by bisection
            let mut x = 0.0;
            for i in 0..m {
                let (mut lo, mut hi) = (0.0, 1.0);
                for _ in 0..200 {
                    let s = 0.5 * (lo + hi);
                    if p.k[i] * s + p.c * s.powi(3) > f {
                        hi = s;
                    } else {
                        lo = s;
                    }
                }
                x += 0.5 * (lo + hi);
                let err = (u[3 * i] - x).abs() / x;
                assert!(err < 1e-8, "reuse {reuse_factor}: node {i} off by {err:e}");
            }
            runs.push((hist.len(), newton.timing));
        }
        let (iterations, plain) = runs[0];
        let (_, reused) = runs[1];
        // without reuse: one factorisation per correction
        assert_eq!(plain.factorisations, iterations - 1);
        assert_eq!(plain.reuses, 0);
        // with reuse: some corrections come from GMRES on an earlier factorisation
        assert!(reused.reuses > 0, "{reused:?}");
        assert!(
            reused.factorisations < plain.factorisations,
            "{reused:?} against {plain:?}"
        );
    }
}
