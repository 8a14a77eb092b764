//! Operating points of steady rolling: one point solved by Newton-Krylov, what it yields (the
//! wrench, the axle torque, the power balance), free rolling as the spin at which the axle
//! torque vanishes, and sweeps by continuation from the previous point.
//!
//! Power balance of a steady point (see the crate's conventions): the axle puts in T omega, the
//! road F . v_road = -V (Fx cos alpha + Fy sin alpha) (F the force of the road on the tire);
//! the rubber's dashpots and the interface friction dissipate it. At free rolling (T = 0) the
//! rolling resistance is F_RR = -Fx = P_viscous / V (plus the small frictional part).

use crate::newton_krylov::{self, Border, Progress, Report, SteadyProblem};
use crate::preconditioner::Preconditioner;
use crate::problem::{node_x, Rolling, Rubber};
use roadgrip_fem::sparse::CscMatrix;
use roadgrip_state::rolling::{EnergyBalance, Wrench};

/// The solver of a rolling model: the preconditioner's factorisation on the model's pattern,
/// kept from one operating point to the next.
pub struct Solver {
    pub preconditioner: Preconditioner,
    /// Whether `preconditioner` holds a factorisation.
    factored: bool,
    pub options: newton_krylov::Options,
    /// Time of the symbolic analysis (ordering included), s.
    pub analyse_s: f64,
}

impl Solver {
    pub fn new(problem: &Rolling<'_>, options: newton_krylov::Options) -> Result<Self, String> {
        let t = std::time::Instant::now();
        let coords = problem.node_coordinates();
        let preconditioner = Preconditioner::new(
            &problem.pattern,
            &coords,
            options.preconditioner,
            problem.traction_chain(),
        )
        .map_err(|e| e.to_string())?;
        Ok(Solver {
            preconditioner,
            factored: false,
            options,
            analyse_s: t.elapsed().as_secs_f64(),
        })
    }

    /// Solve the current operating point of `problem` from `u` (updated).
    pub fn solve(
        &mut self,
        problem: &mut Rolling<'_>,
        u: &mut [f64],
    ) -> Result<Report, newton_krylov::NkError> {
        self.solve_problem(problem, u)
    }

    /// Solve a problem on the rolling model's pattern (the model itself, or free rolling
    /// bordered by the spin) from `u` (updated).
    fn solve_problem<P: SteadyProblem>(
        &mut self,
        problem: &mut P,
        u: &mut [f64],
    ) -> Result<Report, newton_krylov::NkError> {
        let rep = newton_krylov::solve(
            problem,
            u,
            &mut self.preconditioner,
            self.factored,
            &self.options,
        );
        self.factored = match &rep {
            Ok(r) => self.factored || r.factorisations > 0,
            Err(_) => false,
        };
        rep
    }
}

/// What a solved point yields.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PointFigures {
    pub wrench: Wrench,
    /// Torque the axle applies to the tire about +y, N m.
    pub axle_torque_nm: f64,
    pub energy: EnergyBalance,
    /// Axle to road, m.
    pub loaded_radius_m: f64,
}

/// Evaluate the figures of `problem` at its solution `u`.
pub fn figures(problem: &mut Rolling<'_>, u: &[f64]) -> Result<PointFigures, String> {
    let mut r = vec![0.0; u.len()];
    problem.residual_with_power(u, &mut r)?;
    let m = problem.model;
    let torque = axle_torque(problem, u, &r);
    let c = m.contact.as_ref().expect("a rolling model has a road");
    let mut w = Wrench::default();
    let mut friction_w = 0.0;
    for (i, cp) in problem.contact.iter().enumerate() {
        let x = node_x(m, u, c.nodes[i] as usize);
        let f = cp.force;
        w.fx_n += f[0];
        w.fy_n += f[1];
        w.fz_n += f[2];
        w.mx_nm += x[1] * f[2] - x[2] * f[1];
        w.my_nm += x[2] * f[0] - x[0] * f[2];
        w.mz_nm += x[0] * f[1] - x[1] * f[0];
        friction_w += cp.friction_w;
    }
    let viscous_w = match &problem.rubber {
        Rubber::Elastic(_) => 0.0,
        Rubber::Viscoelastic { .. } => problem.transported.power_w.iter().sum(),
    };
    let d = &problem.drive;
    let v = d.road_velocity();
    let input_w = torque * d.omega_rad_s + w.fx_n * v[0] + w.fy_n * v[1];
    let lost = viscous_w + friction_w;
    let scale = input_w.abs().max(lost.abs()).max(1e-30);
    Ok(PointFigures {
        wrench: w,
        axle_torque_nm: torque,
        energy: EnergyBalance {
            input_w,
            viscous_w,
            friction_w,
            relative_error: (input_w - lost) / scale,
        },
        loaded_radius_m: -(c.road.z0_m() + problem.road_dof().map_or(0.0, |d| u[d])),
    })
}

/// The torque about +y (N m) the rim applies to the tire at `u`, from the residual `r` there:
/// on the held dofs R is the force of the rim on the tire.
fn axle_torque(problem: &Rolling<'_>, u: &[f64], r: &[f64]) -> f64 {
    let m = problem.model;
    let mut torque = 0.0;
    for &(d, _) in &m.fixed {
        let x = node_x(m, u, d / 3);
        match d % 3 {
            0 => torque += x[2] * r[d],
            2 => torque -= x[0] * r[d],
            _ => {}
        }
    }
    torque
}

/// Free rolling: the spin at which the axle torque vanishes, solved with the state as one
/// bordered system ([`FreeSpin`]) from `omega0` (rad/s) and the state `u` solved there, and
/// the longitudinal slip stiffness -dFx/dkappa at it (N) from one more solve SLIP_PROBE below
/// (braking); `u` and the problem are left at free rolling. Returns omega, the figures, the
/// reports of the solves and the slip stiffness.
pub fn free_rolling(
    problem: &mut Rolling<'_>,
    solver: &mut Solver,
    u: &mut [f64],
    omega0: f64,
) -> Result<(f64, PointFigures, Vec<Report>, f64), String> {
    let n = u.len();
    let mut y = u.to_vec();
    y.push(0.0);
    let radius = problem.drive.speed_m_s / omega0;
    let mut spin = FreeSpin {
        problem: &mut *problem,
        omega_ref: omega0,
        radius,
    };
    let rep = solver
        .solve_problem(&mut spin, &mut y)
        .map_err(|e| format!("from omega = {omega0:.4} rad/s: {e}"))?;
    let omega = spin.omega(y[n]);
    u.copy_from_slice(&y[..n]);
    let mut reports = vec![rep];
    // the slip stiffness: a braking probe, continued from free rolling
    let u_free = u.to_vec();
    let probe = omega * (1.0 - SLIP_PROBE);
    problem.drive.omega_rad_s = probe;
    let min_newton = std::mem::replace(&mut solver.options.min_newton, 1);
    let probed = solver.solve(problem, u);
    solver.options.min_newton = min_newton;
    let rep = probed.map_err(|e| format!("the slip probe at omega = {probe:.4} rad/s: {e}"))?;
    reports.push(rep);
    let braked = figures(problem, u)?;
    // back to free rolling (its figures refresh the transported fields there)
    u.copy_from_slice(&u_free);
    problem.drive.omega_rad_s = omega;
    let free = figures(problem, u)?;
    let stiffness = -(braked.wrench.fx_n - free.wrench.fx_n) / SLIP_PROBE;
    Ok((omega, free, reports, stiffness))
}

/// The slip ratio of the braking probe that gives the longitudinal slip stiffness at free
/// rolling (well inside the linear range: on the PIARC tire Fx saturates near 5 %).
pub const SLIP_PROBE: f64 = 1e-3;

/// Free rolling as one system: the model's unknowns and the spin, omega = omega_ref (1 + q /
/// radius) with q (m) the change of the circumferential travel of a point at `radius` per
/// radian, closed by the axle torque T(u, omega) / radius = 0 (N). The torque's row is not on
/// the factored pattern; the preconditioner takes it through the Schur complement of q
/// ([`Border`]).
struct FreeSpin<'p, 'm> {
    problem: &'p mut Rolling<'m>,
    omega_ref: f64,
    radius: f64,
}

impl FreeSpin<'_, '_> {
    fn omega(&self, q: f64) -> f64 {
        self.omega_ref * (1.0 + q / self.radius)
    }

    /// The residual with the torque's row, the rim's reactions left in (the solver holds
    /// them); returns the force scale.
    fn full_residual(&mut self, y: &[f64], r: &mut [f64]) -> Result<f64, String> {
        let n = y.len() - 1;
        self.problem.drive.omega_rad_s = self.omega(y[n]);
        let scale = self.problem.residual(&y[..n], &mut r[..n])?;
        r[n] = axle_torque(self.problem, &y[..n], &r[..n]) / self.radius;
        Ok(scale)
    }
}

impl SteadyProblem for FreeSpin<'_, '_> {
    fn n_dofs(&self) -> usize {
        self.problem.n_dofs() + 1
    }
    fn fixed(&self) -> &[usize] {
        self.problem.fixed()
    }
    fn residual(&mut self, y: &[f64], r: &mut [f64]) -> Result<f64, String> {
        self.full_residual(y, r)
    }
    fn tangent(&mut self, y: &[f64], k: &mut CscMatrix) -> Result<(), String> {
        let n = y.len() - 1;
        self.problem.drive.omega_rad_s = self.omega(y[n]);
        self.problem.tangent(&y[..n], k)
    }
    fn progress(&mut self, state: &Progress) {
        self.problem.progress(state);
    }
    /// b = dR/dq and d = dT/dq / radius by differences in q, c^T K^-1 b by a directional
    /// difference of the torque along K^-1 b. The model's cached fields are left at the last
    /// evaluation; every residual sets the spin and sweeps them afresh.
    fn border(&mut self, y: &[f64], pre: &Preconditioner) -> Result<Option<Border>, String> {
        let n = y.len() - 1;
        let mut held = vec![false; n];
        for &d in self.problem.fixed() {
            held[d] = true;
        }
        let mut r0 = vec![0.0; n + 1];
        let mut r1 = vec![0.0; n + 1];
        self.full_residual(y, &mut r0)?;
        let dq = 1e-6 * self.radius;
        let mut yq = y.to_vec();
        yq[n] += dq;
        self.full_residual(&yq, &mut r1)?;
        let b: Vec<f64> = (0..n)
            .map(|i| if held[i] { 0.0 } else { (r1[i] - r0[i]) / dq })
            .collect();
        let d = (r1[n] - r0[n]) / dq;
        let mut z = b.clone();
        pre.apply(&mut z);
        let zn = z.iter().map(|v| v * v).sum::<f64>().sqrt();
        let cz = if zn > 0.0 {
            let un = y[..n].iter().map(|v| v * v).sum::<f64>().sqrt();
            let eps = newton_krylov::DIFFERENCE_STEP * (1.0 + un) / zn;
            let mut yz = y.to_vec();
            for (a, v) in yz[..n].iter_mut().zip(&z) {
                *a += eps * v;
            }
            self.full_residual(&yz, &mut r1)?;
            (r1[n] - r0[n]) / eps
        } else {
            0.0
        };
        let schur = d - cz;
        if !schur.is_finite() || schur == 0.0 {
            return Err(format!(
                "free rolling: the axle torque does not respond to the spin (Schur complement {schur:e})"
            ));
        }
        Ok(Some(Border { b, schur }))
    }
}

/// Move the operating point from the solved one to another, the spin and slip angle going
/// linearly from (omega_from, alpha_from) to (omega_to, alpha_to) rad/s, rad, halving a step
/// that fails (see [`roll_up`]).
pub fn move_point(
    problem: &mut Rolling<'_>,
    solver: &mut Solver,
    u: &mut [f64],
    from: (f64, f64),
    to: (f64, f64),
    reports: &mut Vec<Report>,
) -> Result<(), String> {
    continuation(
        problem,
        solver,
        u,
        1.0,
        |p, s| {
            p.drive.omega_rad_s = from.0 + s * (to.0 - from.0);
            p.drive.slip_angle_rad = from.1 + s * (to.1 - from.1);
        },
        |_, _| {},
        reports,
    )
}

/// Roll the tire up to `speed_m_s` from its static state (computed with the elastic rubber
/// of bulk modulus `static_bulk_pa`) by continuation, each step solved to `tolerance` and
/// spinning at V / `radius_m` (near free rolling):
/// 1. at a creeping speed (RAMP_START of the target: the rubber relaxed, the static
///    footprint's long-term modulus) the bulk modulus goes from the footprint's to the
///    material's, geometrically in BULK_STEPS steps (the material's may be several times
///    stiffer: its Poisson ratio refers to the glassy modulus);
/// 2. the speed rises by RAMP_FACTOR per step to the target: the rubber stiffens towards its
///    rolling-frequency modulus and the centrifugal load grows, a change too large for one
///    Newton-Krylov solve;
/// 3. the interface friction rises from 0 to the drive's mu in FRICTION_STEPS steps. Steps 1
///    and 2 roll on a frictionless road: solved from the static state with friction at once,
///    Newton can end on a spurious steady state that slides over much of the patch (on the toy
///    tire a braking force of 0.2 Fz at the spin where the state reached through friction
///    continuation is free rolling, with twice the dashpot power).
///
/// A step that fails is halved (from the last solved parameter), at most MAX_RAMP_HALVINGS
/// times in a row. `on_step(what, report)` is told each solved step.
#[allow(clippy::too_many_arguments)]
pub fn roll_up(
    problem: &mut Rolling<'_>,
    solver: &mut Solver,
    u: &mut [f64],
    speed_m_s: f64,
    radius_m: f64,
    static_bulk_pa: f64,
    tolerance: f64,
    mut on_step: impl FnMut(&str, &Report),
) -> Result<Vec<Report>, String> {
    let final_options = solver.options.clone();
    solver.options.tolerance = tolerance;
    let mut reports = Vec::new();
    let mu = problem.drive.mu;
    problem.drive.mu = 0.0;
    let creep = speed_m_s * RAMP_START;
    problem.drive.speed_m_s = creep;
    problem.drive.omega_rad_s = creep / radius_m;
    let law_k = match &problem.rubber {
        Rubber::Viscoelastic { law, .. } => Some(law.k),
        Rubber::Elastic(_) => None,
    };
    let result = if let Some(k_law) = law_k.filter(|k| (k / static_bulk_pa - 1.0).abs() > 1e-6) {
        let ratio = k_law / static_bulk_pa;
        let r = continuation(
            problem,
            solver,
            u,
            1.0 / BULK_STEPS as f64,
            |p, s| p.bulk_modulus_pa = Some(static_bulk_pa * ratio.powf(s)),
            |p, rep| {
                on_step(
                    &format!(
                        "bulk modulus {:.2} MPa",
                        p.bulk_modulus_pa.unwrap_or(k_law) * 1e-6
                    ),
                    rep,
                )
            },
            &mut reports,
        );
        problem.bulk_modulus_pa = None;
        r
    } else {
        // creeping from the static state
        solver
            .solve(problem, u)
            .map(|rep| {
                on_step("creeping", &rep);
                reports.push(rep);
            })
            .map_err(|e| e.to_string())
    };
    let decades = -RAMP_START.log10();
    let steps = (decades / RAMP_FACTOR.log10()).ceil();
    let result = result
        .map_err(|e| {
            format!(
                "at {:.2e} m/s, the bulk modulus from the footprint's to the material's: {e}",
                creep
            )
        })
        .and_then(|_| {
            continuation(
                problem,
                solver,
                u,
                1.0 / steps,
                |p, s| {
                    let v = speed_m_s * 10f64.powf(decades * (s - 1.0));
                    p.drive.speed_m_s = v;
                    p.drive.omega_rad_s = v / radius_m;
                },
                |p, rep| on_step(&format!("{:.3} km/h", p.drive.speed_m_s * 3.6), rep),
                &mut reports,
            )
            .map_err(|e| format!("rolling up to speed: {e}"))
        });
    // engage friction near free rolling: spin at V / R_e with R_e estimated from the tire
    // rolling at speed (its free radius grown by the centrifugal load), not the static one
    if result.is_ok() {
        problem.drive.omega_rad_s = speed_m_s / rolling_radius_estimate(problem, u);
    }
    let result = result.and_then(|_| {
        if mu == 0.0 {
            return Ok(());
        }
        continuation(
            problem,
            solver,
            u,
            1.0 / FRICTION_STEPS as f64,
            |p, s| p.drive.mu = mu * s,
            |p, rep| on_step(&format!("friction mu = {:.3}", p.drive.mu), rep),
            &mut reports,
        )
        .map_err(|e| format!("engaging friction: {e}"))
    });
    problem.drive.mu = mu;
    solver.options = final_options;
    result.map(|_| reports)
}

/// R_e ~ R_l + 2/3 (R_u - R_l) of the state `u` (m): R_l the axle-to-road height, R_u the
/// largest radius of the tread rings (the free tread, away from the patch); the rule of thumb
/// R_e = R_u - delta/3 of radial tires.
pub fn rolling_radius_estimate(problem: &Rolling<'_>, u: &[f64]) -> f64 {
    let m = problem.model;
    let Some(c) = &m.contact else {
        return f64::NAN;
    };
    let loaded = -(c.road.z0_m() + problem.road_dof().map_or(0.0, |d| u[d]));
    let mut tread = vec![false; m.nodes.len()];
    for &n in &c.nodes {
        tread[n as usize] = true;
    }
    let mut free = loaded;
    for k in 0..problem.rings.n_node_rings() {
        let ring = problem.rings.node_ring(k);
        if !ring.iter().any(|&n| tread[n as usize]) {
            continue;
        }
        for &n in ring {
            let x = node_x(m, u, n as usize);
            free = free.max(x[0].hypot(x[2]));
        }
    }
    loaded + 2.0 / 3.0 * (free - loaded)
}

/// Continuation of `problem` in a parameter s from 0 (the state `u` solves) to 1 in steps of
/// `ds`: `set(problem, s)` configures it, each step is solved from the last, a failed step is
/// halved. `on_step` is told each solved step; its reports go to `reports`.
fn continuation(
    problem: &mut Rolling<'_>,
    solver: &mut Solver,
    u: &mut [f64],
    ds: f64,
    mut set: impl FnMut(&mut Rolling<'_>, f64),
    mut on_step: impl FnMut(&Rolling<'_>, &Report),
    reports: &mut Vec<Report>,
) -> Result<(), String> {
    let mut solved = u.to_vec();
    let (mut from, mut to) = (0.0, ds.min(1.0));
    let mut halvings = 0;
    loop {
        set(problem, to);
        match solver.solve(problem, u) {
            Ok(rep) => {
                on_step(problem, &rep);
                reports.push(rep);
                solved.copy_from_slice(u);
                halvings = 0;
                if to >= 1.0 {
                    return Ok(());
                }
                from = to;
                to = (to + ds).min(1.0);
            }
            Err(e @ newton_krylov::NkError::Interrupted(_)) => return Err(e.to_string()),
            Err(_) if halvings < MAX_RAMP_HALVINGS => {
                u.copy_from_slice(&solved);
                halvings += 1;
                to = 0.5 * (from + to);
            }
            Err(e) => {
                set(problem, from);
                return Err(format!(
                    "the step from s = {from:.3} to {to:.3} failed: {e}"
                ));
            }
        }
    }
}

/// The continuation starts at this fraction of the target speed (a creeping roll: the
/// rubber relaxed, contact times of hours) ...
pub const RAMP_START: f64 = 1e-6;
/// ... and multiplies the speed by about this factor per step (less after a failed step).
pub const RAMP_FACTOR: f64 = 100.0;
/// Steps of the friction coefficient from 0 to the drive's.
pub const FRICTION_STEPS: usize = 2;
/// Steps of the bulk modulus from the footprint's to the material's.
pub const BULK_STEPS: usize = 3;
/// A step is halved at most this many times in a row before the continuation gives up.
pub const MAX_RAMP_HALVINGS: usize = 4;
