//! Operating points of steady rolling: one point solved by Newton-Krylov, what it yields (the
//! wrench, the axle torque, the power balance), free rolling as the spin at which the axle
//! torque vanishes, and sweeps by continuation from the previous point.
//!
//! Power balance of a steady point (see the crate's conventions): the axle puts in T omega, the
//! road F . v_road = -V (Fx cos alpha + Fy sin alpha) (F the force of the road on the tire);
//! the rubber's dashpots and the interface friction dissipate it. At free rolling (T = 0) the
//! rolling resistance is F_RR = -Fx = P_viscous / V (plus the small frictional part).

use crate::newton_krylov::{self, Report, SteadyProblem};
use crate::problem::{node_x, Rolling, Rubber};
use roadgrip_fem::sparse::{CscMatrix, DirectSolver, Factorisation, FillOrdering};
use roadgrip_state::rolling::{EnergyBalance, Wrench};

/// The solver of a rolling model: its factorisation and tangent on the model's pattern.
pub struct Solver {
    pub linear: DirectSolver,
    pub k: CscMatrix,
    pub options: newton_krylov::Options,
    /// Time of the symbolic analysis, s.
    pub analyse_s: f64,
}

impl Solver {
    pub fn new(problem: &Rolling<'_>, options: newton_krylov::Options) -> Result<Self, String> {
        let t = std::time::Instant::now();
        let linear = DirectSolver::new(&problem.pattern, Factorisation::Lu, FillOrdering::Amd)
            .map_err(|e| e.to_string())?;
        Ok(Solver {
            linear,
            k: CscMatrix::zeros(problem.pattern.clone()),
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
        newton_krylov::solve(problem, u, &mut self.linear, &mut self.k, &self.options)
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
    problem.residual(u, &mut r)?;
    let m = problem.model;
    // the rim's reactions: R on the held dofs is the force the rim applies to the tire
    let mut torque = 0.0;
    for &(d, _) in &m.fixed {
        let n = d / 3;
        let x = node_x(m, u, n);
        match d % 3 {
            0 => torque += x[2] * r[d],
            2 => torque -= x[0] * r[d],
            _ => {}
        }
    }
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

/// The free-rolling spin: the omega at which the axle torque vanishes, by the secant method
/// from `omega0` (rad/s), each point continued from the last. Returns omega, the figures and
/// the reports of the solves.
pub fn free_rolling(
    problem: &mut Rolling<'_>,
    solver: &mut Solver,
    u: &mut [f64],
    omega0: f64,
    mut on_point: impl FnMut(f64, &PointFigures, &Report),
) -> Result<(f64, PointFigures, Vec<Report>), String> {
    let mut reports = Vec::new();
    let mut eval = |problem: &mut Rolling<'_>, solver: &mut Solver, u: &mut [f64], omega: f64| {
        problem.drive.omega_rad_s = omega;
        let rep = solver
            .solve(problem, u)
            .map_err(|e| format!("at omega = {omega:.4} rad/s: {e}"))?;
        let f = figures(problem, u)?;
        on_point(omega, &f, &rep);
        reports.push(rep);
        Ok::<_, String>(f)
    };
    let (mut w0, mut f0) = (omega0, eval(problem, solver, u, omega0)?);
    let (mut w1, mut f1) = (omega0 * 1.003, eval(problem, solver, u, omega0 * 1.003)?);
    for _ in 0..10 {
        let (t0, t1) = (f0.axle_torque_nm, f1.axle_torque_nm);
        if t1 == t0 {
            break;
        }
        let w2 = w1 - t1 * (w1 - w0) / (t1 - t0);
        let done = (w2 - w1).abs() <= FREE_ROLLING_TOLERANCE * w1;
        (w0, f0) = (w1, f1);
        w1 = w2;
        f1 = eval(problem, solver, u, w1)?;
        if done {
            return Ok((w1, f1, reports));
        }
    }
    Err(format!(
        "free rolling not found: the axle torque is {:.3} N m at omega = {w1:.5} rad/s after 12 solves",
        f1.axle_torque_nm
    ))
}

/// Free rolling is found when the secant step changes omega by less than this fraction
/// (a slip ratio of 1e-5).
pub const FREE_ROLLING_TOLERANCE: f64 = 1e-5;
