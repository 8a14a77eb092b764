//! Newton-Krylov for the steady-rolling equations R(u) = 0.
//!
//! The residual of steady rolling carries the transport of history along the rings (the
//! viscoelastic internal stresses and the tangential contact tractions): the stress at a point
//! depends on the deformation at every point upstream on its ring. Its exact Jacobian couples
//! whole rings and is not formed. Instead each Newton correction solves J du = -R by GMRES
//! ([`roadgrip_mechanics::krylov`]) with J v = (R(u + eps v) - R(u)) / eps (a directional difference of the
//! residual: exact transport, no assumption), preconditioned by a sparse LU factorisation of
//! the local tangent (every point's own algorithmic tangent, history held) — the tangent a
//! staggered scheme would use, here only the preconditioner. The factorisation is kept while
//! GMRES converges in few iterations and renewed when it does not; a backtracking line search
//! on |R| guards each correction.

use crate::preconditioner::{Kind, Preconditioner};
use roadgrip_fem::sparse::CscMatrix;
use roadgrip_mechanics::krylov::gmres;
use std::time::Instant;

/// A steady problem: residual, local tangent, the dofs held at their current values.
pub trait SteadyProblem {
    fn n_dofs(&self) -> usize;
    /// Dofs held at their current value (prescribed displacements).
    fn fixed(&self) -> &[usize];
    /// R(u) into `r`; returns the force scale (N) the convergence test is relative to, or why
    /// the state cannot be evaluated (an inverted element).
    fn residual(&mut self, u: &[f64], r: &mut [f64]) -> Result<f64, String>;
    /// The local tangent at `u` into `k` (on the problem's pattern).
    fn tangent(&mut self, u: &[f64], k: &mut CscMatrix) -> Result<(), String>;
    /// Called before each correction and at the end (progress reporting).
    fn progress(&mut self, _state: &Progress) {}
    /// A problem whose last unknown lies outside the factored pattern (a bordered system such
    /// as free rolling, where the spin is solved with the state) gives here, after each
    /// factorisation, the coupling the preconditioner needs (see [`Border`]); `None` (the
    /// default) when every unknown is on the pattern.
    fn border(&mut self, _u: &[f64], _pre: &Preconditioner) -> Result<Option<Border>, String> {
        Ok(None)
    }
}

/// The border of a system [K b; c^T d] with one unknown past the factored K: the block upper
/// triangular preconditioner [K b; 0 S]^-1, S = d - c^T K^-1 b the Schur complement of the
/// last unknown, applied as tau = t / S, y = K^-1 (r - b tau). GMRES takes at most a few
/// products more than with K alone (the preconditioned operator differs from the identity by
/// a rank-one term plus what K misses).
#[derive(Debug, Clone, PartialEq)]
pub struct Border {
    /// dR/dq of the pattern's rows (zero on the held dofs), N per unit of q.
    pub b: Vec<f64>,
    /// The Schur complement S of the last unknown.
    pub schur: f64,
}

/// Where a solve is: the correction about to be made (or the last one), |R| and the work so
/// far.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    pub iteration: usize,
    /// |R_free|, N.
    pub residual: f64,
    /// The convergence target |R_free|, N.
    pub target: f64,
    /// J-products of the last correction's GMRES.
    pub krylov: usize,
    /// Step length the line search accepted for the last correction (0: none).
    pub step: f64,
    pub factorisations: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// Converged when |R_free| <= tolerance x force scale.
    pub tolerance: f64,
    pub max_newton: usize,
    /// GMRES stops at |J du + R| <= forcing |R|.
    pub forcing: f64,
    pub restart: usize,
    pub max_krylov: usize,
    /// Renew the factorisation when a GMRES solve needed more products than this.
    pub refactor_after: usize,
    /// The factorisation that preconditions GMRES.
    pub preconditioner: Kind,
    /// Corrections made even when the start is within tolerance (a sensitivity study such as
    /// the free-rolling secant needs the state to follow a small change of the point).
    pub min_newton: usize,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            tolerance: 1e-5,
            max_newton: 40,
            forcing: 0.1,
            restart: 150,
            max_krylov: 150,
            refactor_after: 25,
            preconditioner: Kind::default(),
            min_newton: 0,
        }
    }
}

/// How a solve went.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Report {
    pub newton: usize,
    /// Products with J (residual evaluations inside GMRES).
    pub krylov: usize,
    /// |R_free| before each correction and at the end, N.
    pub residuals: Vec<f64>,
    pub factorisations: usize,
    pub factor_s: f64,
    pub residual_evaluations: usize,
    pub residual_s: f64,
    pub solve_s: f64,
    pub converged: bool,
}

/// Why a solve stopped.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum NkError {
    #[error("Newton-Krylov did not converge in {iterations} corrections; |R| (N): {}", fmt(&.report.residuals))]
    NotConverged { iterations: usize, report: Report },
    #[error("{0}")]
    Problem(String),
    #[error("linear solver: {0}")]
    Linear(String),
    #[error("interrupted")]
    Interrupted(Report),
}

fn fmt(h: &[f64]) -> String {
    h.iter()
        .map(|r| format!("{r:.3e}"))
        .collect::<Vec<_>>()
        .join(", ")
}

fn free_norm(r: &[f64], fixed: &[bool]) -> f64 {
    r.iter()
        .zip(fixed)
        .filter(|(_, f)| !**f)
        .map(|(v, _)| v * v)
        .sum::<f64>()
        .sqrt()
}

/// Assemble the local tangent at `x`, hold the fixed dofs (identity rows and columns scaled
/// to the largest diagonal entry) and factor it; the problem's border with it.
fn factor<P: SteadyProblem>(
    p: &mut P,
    x: &[f64],
    pre: &mut Preconditioner,
    is_fixed: &[bool],
    rep: &mut Report,
) -> Result<Option<Border>, NkError> {
    let t = Instant::now();
    let k: &mut CscMatrix = &mut pre.k;
    p.tangent(x, k).map_err(NkError::Problem)?;
    let diag = k
        .diagonal()
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()))
        .max(1.0);
    let mut rhs = vec![0.0; k.n()];
    for (d, f) in is_fixed.iter().enumerate().take(k.n()) {
        if *f {
            k.constrain(d, 0.0, diag, &mut rhs);
        }
    }
    pre.factor().map_err(|e| NkError::Linear(e.to_string()))?;
    let border = p.border(x, pre).map_err(NkError::Problem)?;
    rep.factorisations += 1;
    rep.factor_s += t.elapsed().as_secs_f64();
    Ok(border)
}

/// Solve R(u) = 0 from `u` (updated in place), preconditioned by `pre` (on the problem's
/// pattern). `factored` says whether `pre` holds a usable factorisation already (from the
/// previous operating point); if not, the first correction factors.
pub fn solve<P: SteadyProblem>(
    problem: &mut P,
    u: &mut [f64],
    pre: &mut Preconditioner,
    factored: bool,
    options: &Options,
) -> Result<Report, NkError> {
    let n = problem.n_dofs();
    let mut is_fixed = vec![false; n];
    for &d in problem.fixed() {
        is_fixed[d] = true;
    }
    let mut rep = Report::default();
    let mut r = vec![0.0; n];
    let mut rt = vec![0.0; n];
    let eval = |p: &mut P, x: &[f64], out: &mut [f64], rep: &mut Report| {
        let t = Instant::now();
        let s = p.residual(x, out);
        rep.residual_s += t.elapsed().as_secs_f64();
        rep.residual_evaluations += 1;
        for (o, f) in out.iter_mut().zip(&is_fixed) {
            if *f {
                *o = 0.0;
            }
        }
        s
    };
    let scale = eval(problem, u, &mut r, &mut rep).map_err(NkError::Problem)?;
    let reference = scale.max(1e-30);
    let mut rn = free_norm(&r, &is_fixed);
    let target = options.tolerance * reference;
    let mut border = if !factored && (rn > target || options.min_newton > 0) {
        factor(problem, u, pre, &is_fixed, &mut rep)?
    } else if factored {
        problem.border(u, pre).map_err(NkError::Problem)?
    } else {
        None
    };
    let mut du = vec![0.0; n];
    let mut trial = vec![0.0; n];
    let mut forcing = options.forcing.max(1e-8);
    let (mut last_krylov, mut last_step) = (0, 0.0);
    for it in 0..options.max_newton {
        rep.residuals.push(rn);
        problem.progress(&Progress {
            iteration: it,
            residual: rn,
            target,
            krylov: last_krylov,
            step: last_step,
            factorisations: rep.factorisations,
        });
        if rn <= target && it >= options.min_newton {
            rep.newton = it;
            rep.converged = true;
            return Ok(rep);
        }
        if roadgrip_state::interrupt::interrupted() {
            return Err(NkError::Interrupted(rep));
        }
        let b: Vec<f64> = r.iter().map(|v| -v).collect();
        let unorm = u.iter().map(|v| v * v).sum::<f64>().sqrt();
        let t = Instant::now();
        let mut bad = None;
        let gm = {
            let base = &r;
            let u0: &[f64] = u;
            let mut shifted = vec![0.0; n];
            let mut r_shift = vec![0.0; n];
            let problem_ref = &mut *problem;
            let rep_ref = &mut rep;
            let pre_ref = &*pre;
            let border_ref = border.as_ref();
            gmres(
                &b,
                &mut du,
                |v, out| {
                    let vn = v.iter().map(|x| x * x).sum::<f64>().sqrt();
                    if vn == 0.0 {
                        out.iter_mut().for_each(|o| *o = 0.0);
                        return;
                    }
                    let eps = DIFFERENCE_STEP * (1.0 + unorm) / vn;
                    for i in 0..n {
                        shifted[i] = u0[i] + eps * v[i];
                    }
                    match eval(problem_ref, &shifted, &mut r_shift, rep_ref) {
                        Ok(_) => {
                            for i in 0..n {
                                out[i] = if is_fixed[i] {
                                    v[i]
                                } else {
                                    (r_shift[i] - base[i]) / eps
                                };
                            }
                        }
                        Err(e) => {
                            bad = Some(e);
                            out.iter_mut().for_each(|o| *o = 0.0);
                        }
                    }
                },
                |v, out| {
                    out.copy_from_slice(v);
                    match border_ref {
                        None => pre_ref.apply(out),
                        Some(bd) => {
                            let m = bd.b.len();
                            let tau = v[m] / bd.schur;
                            for (o, b) in out[..m].iter_mut().zip(&bd.b) {
                                *o -= b * tau;
                            }
                            pre_ref.apply(&mut out[..m]);
                            out[m] = tau;
                        }
                    }
                },
                forcing,
                options.restart,
                options.max_krylov,
            )
        };
        rep.solve_s += t.elapsed().as_secs_f64();
        if let Some(e) = bad {
            return Err(NkError::Problem(e));
        }
        rep.krylov += gm.iterations;
        last_krylov = gm.iterations;
        last_step = 0.0;
        // backtracking line search on |R|
        let mut step = 1.0;
        let mut accepted = false;
        for _ in 0..8 {
            for i in 0..n {
                trial[i] = u[i] + step * du[i];
            }
            if let Ok(_s) = eval(problem, &trial, &mut rt, &mut rep) {
                let tn = free_norm(&rt, &is_fixed);
                if tn.is_finite() && tn <= (1.0 - 1e-4 * step) * rn {
                    u.copy_from_slice(&trial);
                    std::mem::swap(&mut r, &mut rt);
                    let ratio = tn / rn;
                    rn = tn;
                    accepted = true;
                    last_step = step;
                    // Eisenstat-Walker (choice 2), bounded
                    forcing = (0.9 * ratio * ratio).clamp(1e-6, options.forcing.max(1e-6));
                    break;
                }
            }
            step *= 0.5;
        }
        if !accepted || gm.iterations > options.refactor_after || !gm.converged {
            border = factor(problem, u, pre, &is_fixed, &mut rep)?;
        }
        if !accepted && step < 0.01 {
            // one more chance with the fresh factorisation; give up if it failed before
            if rep.residuals.len() >= 2 && rep.residuals[rep.residuals.len() - 2] <= rn {
                break;
            }
        }
    }
    rep.newton = rep.residuals.len();
    rep.residuals.push(rn);
    problem.progress(&Progress {
        iteration: rep.newton,
        residual: rn,
        target,
        krylov: last_krylov,
        step: last_step,
        factorisations: rep.factorisations,
    });
    let converged = rn <= target;
    rep.converged = converged;
    if converged {
        Ok(rep)
    } else {
        Err(NkError::NotConverged {
            iterations: rep.newton,
            report: rep,
        })
    }
}

/// The directional difference J v = (R(u + eps v) - R(u)) / eps steps by eps |v| = this times
/// (1 + |u|) (m). On the PIARC tire with friction the residual is a sum of forces far larger
/// than their differences (cords, pressure): at 1e-8 its rounding made J v uncertain by 5e-3,
/// at 1e-6 by about 5e-5 while the truncation stays below 4e-6 (differences at 1e-4 and 1e-6
/// agree to 3.6e-4).
pub const DIFFERENCE_STEP: f64 = 1e-6;
