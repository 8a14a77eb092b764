//! Frictional road contact of a tread node in steady rolling.
//!
//! A tread node sees the road pass under it. Between the node upstream on its ring and itself
//! (time dt = dphi / omega) the material point moves from x_up to x while the road moves by
//! v_road dt, so the tangential slip increment is
//!
//! Delta s = (x - x_up)_xy - v_road dt    (m; the road is the plane z = z_road).
//!
//! The tangential traction is transported along the ring like any history: the trial traction
//! t_trial = t_up + k_T Delta s sticks while |t_trial| <= mu p and is returned to the Coulomb
//! cone otherwise, t = mu p t_trial / |t_trial| (thesis eq. 4.20-4.23: elastic stick with the
//! tangential penalty k_T, slip rule normal to the cone). The normal pressure p is the road's
//! penalty law of the penetration g = z_road - x_z. A node whose upstream node is not in
//! contact starts from t_up = 0. The frictional power of the node is mu p A |slip| / dt, the
//! slip being the part of Delta s not taken up elastically, (|t_trial| - mu p) / k_T.
//!
//! Local dofs: [road (3), upstream node (3), node (3)]; the force on the tire node is
//! F = A (t_x, t_y, p) and R gets +F on the road's dofs and -F on the node's.

use crate::drive::Drive;
use roadgrip_mechanics::contact::{frictional_point, Friction, PenaltyLaw};
use roadgrip_mechanics::road::Road;

/// The contact state of one node.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactPoint {
    /// Normal pressure, Pa.
    pub pressure: f64,
    /// Tangential traction the tire puts on the road (x, y, z; the history), Pa.
    pub traction: [f64; 3],
    /// The upstream traction it came from, Pa.
    pub traction_up: [f64; 3],
    pub sticking: bool,
    /// Frictional power, W.
    pub friction_w: f64,
    /// Force of the road on the tire node, N.
    pub force: [f64; 3],
}

/// Evaluate a contact node with reference area `area` (m^2), `dphi` (rad) from its upstream
/// node, positions `x_up` and `x` (m), road displacement `w` (m) and upstream traction `t_up`
/// (Pa); writes the local residual and tangent (9 and 81 entries, dofs [road, upstream, node])
/// into `out` when given.
#[allow(clippy::too_many_arguments)]
pub fn steady_contact(
    road: &Road,
    law: &PenaltyLaw,
    drive: &Drive,
    area: f64,
    dphi: f64,
    x_up: &[f64; 3],
    x: &[f64; 3],
    w: &[f64; 3],
    t_up: &[f64; 3],
    out: Option<(&mut [f64], Option<&mut [f64]>)>,
) -> ContactPoint {
    let dt = drive.time_for(dphi);
    let v = drive.road_velocity();
    let q = road.gap_and_normal(x, w);
    let dx_rel = [
        x[0] - x_up[0] - v[0] * dt,
        x[1] - x_up[1] - v[1] * dt,
        x[2] - x_up[2],
    ];
    let friction = Friction {
        mu: drive.mu,
        stick_penalty_pa_m: drive.stick_stiffness_pa_m,
    };
    let r = frictional_point(&q, &dx_rel, t_up, law, Some(&friction));
    let n = q.normal;
    let p = r.pressure_pa;
    let t = r.traction_pa;
    // force of the road on the tire: A (p n - t)
    let force: [f64; 3] = std::array::from_fn(|i| area * (p * n[i] - t[i]));
    if let Some((res, k)) = out {
        res.iter_mut().for_each(|v| *v = 0.0);
        for i in 0..3 {
            res[i] = force[i];
            res[6 + i] = -force[i];
        }
        if let Some(k) = k {
            k.iter_mut().for_each(|v| *v = 0.0);
            // the kinematic part of dt/dx (through dx_rel, which x_up enters with a minus):
            // dt/dx less the pressure's part mu t^ (x) dp/dx when sliding
            let size = (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt();
            let mut dt_kin = r.dt_dx;
            if r.sliding && size > 0.0 {
                for i in 0..3 {
                    for j in 0..3 {
                        dt_kin[i][j] -= drive.mu * t[i] / size * r.dp_dx[j];
                    }
                }
            }
            // dF/d(local dof): road (0..3, only w_z moves the plane), upstream (3..6), node
            let mut df = [[0.0f64; 9]; 3];
            for i in 0..3 {
                df[i][2] = area * (n[i] * r.dp_dw - r.dt_dw[i]);
                for j in 0..3 {
                    df[i][3 + j] = area * dt_kin[i][j];
                    df[i][6 + j] = area * (n[i] * r.dp_dx[j] - r.dt_dx[i][j]);
                }
            }
            for i in 0..3 {
                for col in 0..9 {
                    k[i * 9 + col] = df[i][col];
                    k[(6 + i) * 9 + col] = -df[i][col];
                }
            }
        }
    }
    ContactPoint {
        pressure: p,
        traction: t,
        traction_up: *t_up,
        sticking: p > 0.0 && !r.sliding,
        friction_w: area * r.dissipation_j_m2 / dt,
        force,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const LAW: PenaltyLaw = PenaltyLaw {
        penalty_pa_m: 5.0e9,
        smoothing_m: 1.0e-5,
    };
    const ROAD: Road = Road::Plane { z0_m: -0.29 };

    fn drive(mu: f64) -> Drive {
        Drive {
            speed_m_s: 20.0,
            omega_rad_s: 66.0,
            slip_angle_rad: 0.05,
            load_n: 4000.0,
            pressure_pa: 2.0e5,
            mu,
            stick_stiffness_pa_m: 1.0e9,
        }
    }

    /// Central differences of the local residual against the tangent, at a state chosen by
    /// the upstream traction: stick (small), slip (large), inside the smoothing band.
    fn fd_check(t_up: [f64; 2], gap_offset: f64) {
        let d = drive(0.8);
        let t_up = [t_up[0], t_up[1], 0.0];
        let area = 4.0e-5;
        let dphi = 0.01;
        let x_up = [0.003, 0.01, -0.2899];
        let x = [0.0, 0.0101, -0.29 - gap_offset];
        let w = 1.0e-6;
        // local dofs: road (3), up (3), node (3)
        let pack = |y: &[f64; 9]| -> ([f64; 3], [f64; 3], f64) {
            (
                [x_up[0] + y[3], x_up[1] + y[4], x_up[2] + y[5]],
                [x[0] + y[6], x[1] + y[7], x[2] + y[8]],
                w + y[2],
            )
        };
        let eval = |y: &[f64; 9], r: &mut [f64], k: Option<&mut [f64]>| {
            let (a, b, ww) = pack(y);
            let wv = [0.0, 0.0, ww];
            steady_contact(
                &ROAD,
                &LAW,
                &d,
                area,
                dphi,
                &a,
                &b,
                &wv,
                &t_up,
                Some((r, k)),
            )
        };
        let mut r = [0.0; 9];
        let mut k = [0.0; 81];
        let cp = eval(&[0.0; 9], &mut r, Some(&mut k));
        assert!(cp.pressure > 0.0);
        let scale = k.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let h = 1e-10;
        for col in 0..9 {
            let (mut yp, mut ym) = ([0.0; 9], [0.0; 9]);
            yp[col] = h;
            ym[col] = -h;
            let (mut rp, mut rm) = ([0.0; 9], [0.0; 9]);
            eval(&yp, &mut rp, None);
            eval(&ym, &mut rm, None);
            for row in 0..9 {
                let fd = (rp[row] - rm[row]) / (2.0 * h);
                assert!(
                    (fd - k[row * 9 + col]).abs() <= 1e-5 * scale,
                    "K[{row}][{col}]: {} vs FD {fd} (t_up {t_up:?})",
                    k[row * 9 + col]
                );
            }
        }
    }

    #[test]
    fn test_steady_contact_tangent_matches_finite_differences_in_stick() {
        fd_check([0.0, 0.0], 4.0e-5);
    }

    #[test]
    fn test_steady_contact_tangent_matches_finite_differences_in_slip() {
        fd_check([3.0e5, -1.0e5], 4.0e-5);
    }

    #[test]
    fn test_steady_contact_tangent_matches_finite_differences_in_the_smoothing_band() {
        fd_check([2.0e5, 1.0e5], 2.0e-6);
    }

    #[test]
    fn test_sliding_node_carries_mu_p_against_the_slip_and_dissipates_mu_p_v() {
        // a node that does not move while the road passes at 20 m/s: full sliding
        let d = drive(0.8);
        let dphi = 0.01;
        let x = [0.0, 0.0, -0.29 - 4.0e-5];
        let cp = steady_contact(
            &ROAD, &LAW, &d, 1e-4, dphi, &x, &x, &[0.0; 3], &[0.0; 3], None,
        );
        assert!(!cp.sticking);
        let v = d.road_velocity();
        let vn = v[0].hypot(v[1]);
        let p = cp.pressure;
        // the road drags the tread along its own direction of motion (the force on the tire
        // is -A t: the traction the tire puts on the road opposes the road's motion)
        for i in 0..2 {
            assert!((cp.force[i] - 1e-4 * 0.8 * p * v[i] / vn).abs() < 1e-9 * p);
        }
        // friction power = mu p A |v_slip| minus what the elastic stick takes up on entry
        let dt = d.time_for(dphi);
        let expect = 0.8 * p * 1e-4 * (vn * dt - 0.8 * p / d.stick_stiffness_pa_m) / dt;
        assert!(
            (cp.friction_w - expect).abs() < 1e-9 * expect,
            "{} {expect}",
            cp.friction_w
        );
    }
}
