//! Frictional road contact of a tread node in steady rolling.
//!
//! A tread node sees the road pass under it. Between the node upstream on its ring and itself
//! (time dt = dphi / omega) the material point moves from x_up to x while the road moves by
//! v_road dt, so the tangential slip increment is
//!
//! Delta s = theta ((x - x_up)_xy - v_road dt)    (m; the road is the plane z = z_road),
//!
//! theta the part of the segment on the road ([`entry_fraction`]: 1 inside the patch, the
//! fraction beyond the contact edge at the first node, which the gaps of the two nodes give).
//!
//! The tangential traction is transported along the ring like any history: the trial traction
//! t_trial = t_up + k_T Delta s sticks while |t_trial| <= mu p and is returned to the Coulomb
//! cone otherwise, t = mu p t_trial / |t_trial| (thesis eq. 4.20-4.23: elastic stick with the
//! tangential penalty k_T, slip rule normal to the cone). The normal pressure p is the road's
//! penalty law of the penetration g = z_road - x_z. The first candidate node of a ring starts
//! from t_up = 0. The frictional power of the node is mu p A |slip| / dt, the slip being the
//! part of Delta s not taken up elastically, (|t_trial| - mu p) / k_T.
//!
//! The recursion makes the traction at a node a function of every node upstream of it (in
//! stick it telescopes to k_T times the node's displacement since it entered the contact), so
//! its Jacobian would couple whole rings. Instead each contact node carries its traction as
//! unknowns, in length units s = t / k_T (m, the elastic stick displacement, so that they scale
//! like the displacements), with the equation of the recursion
//!
//! g = A (k_T s - t_map(s_up, x_up, x, w)) = 0    (N),
//!
//! t_map the return mapping above from the upstream node's unknowns s_up. Every equation is
//! then local and the tangent exact. The force of the road on the tire node is
//! F = A (p n - k_T s).
//!
//! Local dofs: [road (3), upstream node (3), node (3), s (3), s_up (3, when the node has an
//! upstream contact node)]; R gets +F on the road's dofs, -F on the node's and g on s.

use crate::drive::Drive;
use roadgrip_mechanics::contact::{frictional_point, Friction, PenaltyLaw, PointResponse};
use roadgrip_mechanics::road::{Road, RoadPoint};

/// The contact state of one node.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactPoint {
    /// Normal pressure, Pa.
    pub pressure: f64,
    /// Tangential traction the tire puts on the road (x, y, z; the history), Pa.
    pub traction: [f64; 3],
    pub sticking: bool,
    /// Frictional power, W.
    pub friction_w: f64,
    /// Force of the road on the tire node, N.
    pub force: [f64; 3],
}

/// The positions and unknowns one contact node's equations read.
#[derive(Debug, Clone, Copy)]
pub struct NodeState<'a> {
    /// Reference area, m^2.
    pub area: f64,
    /// Angle from the upstream node, rad.
    pub dphi: f64,
    /// Upstream and own position, m.
    pub x_up: &'a [f64; 3],
    pub x: &'a [f64; 3],
    /// Road displacement, m.
    pub w: &'a [f64; 3],
    /// Own traction unknowns s = t / k_T and the upstream node's (None: the ring's first), m.
    pub s: &'a [f64; 3],
    pub s_up: Option<&'a [f64; 3]>,
}

/// Evaluate a contact node; writes the local residual and tangent (12 or 15 local dofs, see
/// the module documentation; 15 when `st.s_up` is given; the residual's length is the local
/// size, further dofs left zero) into `out` when given.
pub fn steady_contact(
    road: &Road,
    law: &PenaltyLaw,
    drive: &Drive,
    st: &NodeState<'_>,
    out: Option<(&mut [f64], Option<&mut [f64]>)>,
) -> ContactPoint {
    let kt = drive.stick_stiffness_pa_m;
    let dt = drive.time_for(st.dphi);
    let Mapped {
        q,
        r,
        dt_dx,
        dt_dx_up,
        dt_dw,
    } = map_traction(road, law, drive, st);
    let n = q.normal;
    let p = r.pressure_pa;
    let t = st.s.map(|c| kt * c);
    let area = st.area;
    // force of the road on the tire: A (p n - k_T s)
    let force: [f64; 3] = std::array::from_fn(|i| area * (p * n[i] - t[i]));
    if let Some((res, k)) = out {
        // local dofs: 12 or 15, or more when the item holds further nodes (left zero)
        let nd = res.len();
        res.iter_mut().for_each(|v| *v = 0.0);
        for i in 0..3 {
            res[i] = force[i];
            res[6 + i] = -force[i];
            res[9 + i] = area * (t[i] - r.traction_pa[i]);
        }
        if let Some(k) = k {
            k.iter_mut().for_each(|v| *v = 0.0);
            for i in 0..3 {
                // F = A (p n - k_T s): by w_z, x and s
                let df_w = area * n[i] * r.dp_dw;
                k[i * nd + 2] = df_w;
                k[(6 + i) * nd + 2] = -df_w;
                for j in 0..3 {
                    let df_x = area * n[i] * r.dp_dx[j];
                    k[i * nd + 6 + j] = df_x;
                    k[(6 + i) * nd + 6 + j] = -df_x;
                }
                k[i * nd + 9 + i] = -area * kt;
                k[(6 + i) * nd + 9 + i] = area * kt;
                // g = A (k_T s - t_map)
                let row = (9 + i) * nd;
                k[row + 2] = -area * dt_dw[i];
                for j in 0..3 {
                    k[row + 3 + j] = -area * dt_dx_up[i][j];
                    k[row + 6 + j] = -area * dt_dx[i][j];
                    if st.s_up.is_some() {
                        k[row + 12 + j] = -area * kt * r.dt_dprev[i][j];
                    }
                }
                k[row + 9 + i] += area * kt;
            }
        }
    }
    ContactPoint {
        pressure: p,
        traction: t,
        sticking: p > 0.0 && !r.sliding,
        friction_w: area * r.dissipation_j_m2 / dt,
        force,
    }
}

/// The traction the recursion gives a node (its own unknowns ignored), Pa: to start the
/// unknowns of a ring from a displacement field, node by node downstream.
pub fn mapped_traction(
    road: &Road,
    law: &PenaltyLaw,
    drive: &Drive,
    st: &NodeState<'_>,
) -> [f64; 3] {
    map_traction(road, law, drive, st).r.traction_pa
}

/// The return mapping at a node with its derivatives by the node's position, the upstream
/// node's and the road's.
struct Mapped {
    q: RoadPoint,
    /// Pressure, traction, slip state, dissipation, dp/dx, dp/dw, dt/dt_up.
    r: PointResponse,
    /// dt_i/dx_j, dt_i/dx_up,j (Pa/m) and dt_i/dw_z (Pa/m).
    dt_dx: [[f64; 3]; 3],
    dt_dx_up: [[f64; 3]; 3],
    dt_dw: [f64; 3],
}

/// The part of the segment from the upstream node that lies on the road, theta, and its
/// derivatives by the two gaps: the material point slides against the road only from where
/// it touches. With the gaps measured from the edge of the penalty's smoothing band (where the
/// pressure starts), g = gap - delta: theta = 1 when the upstream node touches (g_up <= 0),
/// theta = -g / (g_up - g) when only this node does (the contact edge where the gap,
/// linear along the segment, crosses zero), 0 when neither does (no pressure, no traction).
/// Continuous in both gaps; without it the first node of the patch would carry the traction
/// of a whole segment's slip, most of it in the air (on the coarse PIARC tire 51 kPa at an
/// edge pressure of 82 kPa, an error of the order of the segment length).
fn entry_fraction(gap: f64, gap_up: f64, smoothing: f64) -> (f64, f64, f64) {
    let (g, gu) = (gap - smoothing, gap_up - smoothing);
    if gu <= 0.0 {
        (1.0, 0.0, 0.0)
    } else if g < 0.0 {
        let d = gu - g;
        (-g / d, -gu / (d * d), g / (d * d))
    } else {
        (0.0, 0.0, 0.0)
    }
}

/// The road below the node and the return mapping from the upstream traction k_T s_up over
/// the part of the node's slip increment on the road ([`entry_fraction`]), with the
/// derivatives.
fn map_traction(road: &Road, law: &PenaltyLaw, drive: &Drive, st: &NodeState<'_>) -> Mapped {
    let dt = drive.time_for(st.dphi);
    let v = drive.road_velocity();
    let (x, x_up) = (st.x, st.x_up);
    let q = road.gap_and_normal(x, st.w);
    let q_up = road.gap_and_normal(x_up, st.w);
    let (theta, dth_dg, dth_dg_up) = entry_fraction(q.gap_m, q_up.gap_m, law.smoothing_m);
    let d0 = [
        x[0] - x_up[0] - v[0] * dt,
        x[1] - x_up[1] - v[1] * dt,
        x[2] - x_up[2],
    ];
    let dx_rel = d0.map(|c| theta * c);
    let kt = drive.stick_stiffness_pa_m;
    let friction = Friction {
        mu: drive.mu,
        stick_penalty_pa_m: kt,
    };
    let t_up = st.s_up.map_or([0.0; 3], |s| s.map(|c| kt * c));
    let r = frictional_point(&q, &dx_rel, &t_up, law, Some(&friction));
    // dt/d(dx_rel) (the kinematic part): dt/dx less the pressure's part mu t^ (x) dp/dx when
    // sliding, and the same split of dt/dw
    let tm = r.traction_pa;
    let size = (tm[0] * tm[0] + tm[1] * tm[1] + tm[2] * tm[2]).sqrt();
    let slide = if r.sliding && size > 0.0 {
        tm.map(|c| drive.mu * c / size)
    } else {
        [0.0; 3]
    };
    let kin: [[f64; 3]; 3] =
        std::array::from_fn(|i| std::array::from_fn(|j| r.dt_dx[i][j] - slide[i] * r.dp_dx[j]));
    // dt/dtheta = kin d0; dx_rel = theta d0 with d0 = x - x_up - v dt, theta of both gaps
    let dt_dth: [f64; 3] = std::array::from_fn(|i| (0..3).map(|j| kin[i][j] * d0[j]).sum());
    let n = q.normal;
    let n_up = q_up.normal;
    let dt_dx = std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            theta * kin[i][j] + slide[i] * r.dp_dx[j] + dt_dth[i] * dth_dg * n[j]
        })
    });
    let dt_dx_up = std::array::from_fn(|i| {
        std::array::from_fn(|j| -theta * kin[i][j] + dt_dth[i] * dth_dg_up * n_up[j])
    });
    let dt_dw = std::array::from_fn(|i| {
        let pressure = slide[i] * r.dp_dw;
        theta * (r.dt_dw[i] - pressure)
            + pressure
            + dt_dth[i] * (dth_dg * q.dgap_dw + dth_dg_up * q_up.dgap_dw)
    });
    Mapped {
        q,
        r,
        dt_dx,
        dt_dx_up,
        dt_dw,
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
    /// the upstream traction: stick (small), slip (large), inside the smoothing band; with
    /// and without an upstream contact node.
    fn fd_check(t_up: [f64; 2], gap_offset: f64) {
        // the upstream node off the road (the patch's edge, 0 < theta < 1) and on it
        for up_z in [-0.2899, -0.29 - 3.0e-5] {
            fd_check_at(t_up, gap_offset, up_z);
        }
    }

    fn fd_check_at(t_up: [f64; 2], gap_offset: f64, up_z: f64) {
        let d = drive(0.8);
        let kt = d.stick_stiffness_pa_m;
        for with_up in [true, false] {
            let nd = if with_up { 15 } else { 12 };
            let x_up = [0.003, 0.01, up_z];
            let x = [0.0, 0.0101, -0.29 - gap_offset];
            let s_up0 = [t_up[0] / kt, t_up[1] / kt, 0.0];
            let s0 = [1.1e-4, -2.0e-5, 0.0];
            let eval = |y: &[f64; 15], r: &mut [f64], k: Option<&mut [f64]>| {
                let a = [x_up[0] + y[3], x_up[1] + y[4], x_up[2] + y[5]];
                let b = [x[0] + y[6], x[1] + y[7], x[2] + y[8]];
                let s = [s0[0] + y[9], s0[1] + y[10], s0[2] + y[11]];
                let su = [s_up0[0] + y[12], s_up0[1] + y[13], s_up0[2] + y[14]];
                let w = [0.0, 0.0, 1.0e-6 + y[2]];
                let st = NodeState {
                    area: 4.0e-5,
                    dphi: 0.01,
                    x_up: &a,
                    x: &b,
                    w: &w,
                    s: &s,
                    s_up: with_up.then_some(&su),
                };
                steady_contact(&ROAD, &LAW, &d, &st, Some((r, k)))
            };
            let mut r = [0.0; 15];
            let mut k = [0.0; 225];
            let cp = eval(&[0.0; 15], &mut r[..nd], Some(&mut k[..nd * nd]));
            assert!(cp.pressure > 0.0);
            let scale = k.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let h = 1e-10;
            for col in 0..nd {
                let (mut yp, mut ym) = ([0.0; 15], [0.0; 15]);
                yp[col] = h;
                ym[col] = -h;
                let (mut rp, mut rm) = ([0.0; 15], [0.0; 15]);
                eval(&yp, &mut rp[..nd], None);
                eval(&ym, &mut rm[..nd], None);
                for row in 0..nd {
                    let fd = (rp[row] - rm[row]) / (2.0 * h);
                    assert!(
                        (fd - k[row * nd + col]).abs() <= 1e-5 * scale,
                        "K[{row}][{col}]: {} vs FD {fd} (t_up {t_up:?}, upstream {with_up}, at z {up_z})",
                        k[row * nd + col]
                    );
                }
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
    fn test_the_first_node_on_the_road_slides_only_over_the_part_of_its_segment_in_contact() {
        // the upstream node 1 mm above the road, this one 10 um into it (beyond the 10 um
        // smoothing band: 20 um past the pressure's edge): 20 / 1020 of the segment is on the
        // road, so the stick traction is k_T times that part of the slip
        let d = drive(0.8);
        let kt = d.stick_stiffness_pa_m;
        let dphi = 0.01;
        let dt = d.time_for(dphi);
        let v = d.road_velocity();
        let x = [0.0, 0.0, -0.29 - 1.0e-5];
        // upstream where the road point under this node was a step ago, plus 0.1 mm of slip
        let x_up = [-v[0] * dt - 1.0e-4, -v[1] * dt, -0.29 + 1.0e-3];
        let st = NodeState {
            area: 1e-4,
            dphi,
            x_up: &x_up,
            x: &x,
            w: &[0.0; 3],
            s: &[0.0; 3],
            s_up: None,
        };
        let t = mapped_traction(&ROAD, &LAW, &d, &st);
        let theta = 2.0e-5 / (1.0e-3 - 1.0e-5 + 2.0e-5);
        let slip = [x[0] - x_up[0] - v[0] * dt, x[1] - x_up[1] - v[1] * dt];
        for i in 0..2 {
            let expect = kt * theta * slip[i];
            assert!(
                (t[i] - expect).abs() <= 1e-9 * kt * 1e-4,
                "{t:?} vs {expect}"
            );
        }
        assert!(t[0].hypot(t[1]) < 0.8 * LAW.penalty_pa_m * 1.0e-5, "sticks");
    }

    #[test]
    fn test_sliding_node_carries_mu_p_against_the_slip_and_dissipates_mu_p_v() {
        // a node that does not move while the road passes at 20 m/s: full sliding
        let d = drive(0.8);
        let dphi = 0.01;
        let x = [0.0, 0.0, -0.29 - 4.0e-5];
        let mut st = NodeState {
            area: 1e-4,
            dphi,
            x_up: &x,
            x: &x,
            w: &[0.0; 3],
            s: &[0.0; 3],
            s_up: None,
        };
        // the unknowns at their solution: the mapped traction
        let t = mapped_traction(&ROAD, &LAW, &d, &st);
        let s = t.map(|c| c / d.stick_stiffness_pa_m);
        st.s = &s;
        let mut r = [0.0; 12];
        let cp = steady_contact(&ROAD, &LAW, &d, &st, Some((&mut r, None)));
        assert!(r[9..].iter().all(|g| g.abs() < 1e-12), "{r:?}");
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
