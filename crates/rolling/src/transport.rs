//! Transport of the viscoelastic history along the streamlines (steady-state rolling).
//!
//! Along a streamline a material point goes from point j-1 to point j in dt_j = dphi_j /
//! omega, its history carried into the frame of point j by the rotation about the axle
//! ([`crate::points::flow_rotation`]); at point j the rubber's recursive update
//! (`roadgrip_fem::material::prony`) gives
//!
//! h_k,j = e_k,j R h_k,j-1 R^T + gamma_k c_k,j (S_0,j - R S_0,j-1 R^T).
//!
//! The streamline is closed, so the history is periodic. The recursion is linear in h: a sweep
//! from h = 0 ends with B_k, the exact periodic value at the last point is B_k / (1 - A_k) with
//! A_k = prod_j e_k,j = exp(-T_rev / tau_k(T)) (the rotations compose to the identity), and a
//! second sweep from it gives the periodic history at every point. What each point needs is
//! the history of its upstream point carried into its frame: the `prev` block the continuum
//! kernel updates from.

use crate::points::{flow_rotation, point_deformation, rotate_about_axle, PointStreams};
use rayon::prelude::*;
use roadgrip_fem::material::sym::{congruence, ddot, right_gram, Sym};
use roadgrip_fem::material::{Constitutive, PointStress, Viscoelastic, ViscoelasticStep};
use roadgrip_fem::solid::tensor::M3;

/// The per-point step coefficients of one operating point: a table of distinct steps and the
/// index of each point's.
pub struct PointSteps<'m> {
    pub steps: Vec<ViscoelasticStep<'m>>,
    /// Per point: index into `steps`.
    pub of_point: Vec<u32>,
    /// Per point: the shift factor a_T of its element's temperature.
    pub a_t: Vec<f64>,
    /// Per streamline: 1 - A_k, A_k = exp(-T_rev / (a_T tau_k)), for each Prony term.
    pub ring_loss: Vec<Vec<f64>>,
    /// The spin the steps are for, rad/s.
    pub omega: f64,
}

impl<'m> PointSteps<'m> {
    /// The steps of `streams` at spin `omega` (rad/s) with shift factor `a_t(element)`; a ring
    /// must have one temperature (the thermal field is axisymmetric).
    pub fn new(
        mat: &'m Viscoelastic,
        streams: &PointStreams,
        omega: f64,
        a_t: impl Fn(usize) -> f64,
    ) -> Self {
        let n = streams.n_points();
        let mut steps: Vec<ViscoelasticStep<'m>> = Vec::new();
        let mut keys: std::collections::HashMap<(u64, u64), u32> = Default::default();
        let mut of_point = Vec::with_capacity(n);
        let mut a_of = Vec::with_capacity(n);
        let mut ring_loss = Vec::with_capacity(streams.n_streams());
        for s in 0..streams.n_streams() {
            let range = streams.stream_ptr[s]..streams.stream_ptr[s + 1];
            let a_ring = a_t(streams.element[range.start] as usize);
            let mut time = 0.0;
            for p in range {
                let a = a_t(streams.element[p] as usize);
                debug_assert!(
                    (a - a_ring).abs() <= 1e-9 * a_ring,
                    "one temperature per ring"
                );
                let dt = streams.dphi[p] / omega;
                time += dt;
                let key = (dt.to_bits(), a.to_bits());
                let id = *keys.entry(key).or_insert_with(|| {
                    steps.push(mat.step_shifted(dt, a));
                    (steps.len() - 1) as u32
                });
                of_point.push(id);
                a_of.push(a);
            }
            ring_loss.push(
                (0..mat.terms())
                    .map(|k| -(-time / (a_ring * mat.relaxation_time_s(k))).exp_m1())
                    .collect(),
            );
        }
        PointSteps {
            steps,
            of_point,
            a_t: a_of,
            ring_loss,
            omega,
        }
    }
}

/// The law of one element's Gauss points: each point's own step (the time from its upstream
/// point differs between the two layers of an element).
pub struct ElementSteps<'a, 'm> {
    pub law: &'a Viscoelastic,
    /// The bulk modulus of the volumetric part, Pa (the law's, or one on the way to it).
    pub k_pa: f64,
    pub steps: &'a PointSteps<'m>,
    /// The element's points (ids in the streams), in Gauss order.
    pub points: &'a [u32],
}

impl Constitutive for ElementSteps<'_, '_> {
    fn bulk_modulus(&self) -> f64 {
        self.k_pa
    }
    fn history_len(&self) -> usize {
        self.law.history_len()
    }
    fn update(&self, q: usize, f: &M3, prev: &[f64], next: &mut [f64]) -> PointStress {
        let p = self.points[q] as usize;
        self.steps.steps[self.steps.of_point[p] as usize].update(q, f, prev, next)
    }
    fn dissipation_rate(&self, hist: &[f64]) -> f64 {
        self.law
            .dissipation_rate(self.steps.a_t[self.points[0] as usize], hist)
    }
}

/// The work per unit reference volume (J/m^3) of the viscous stress on the step from the
/// upstream point (deformation `f_up`, history `h_up` in this point's frame) to this one (`f`,
/// history `h`): 1/2 (H_up + H) : (E - R E_up R^T), R the flow rotation over `dphi`.
fn viscous_power(h_up: &[f64], h: &[f64], f_up: &M3, f: &M3, dphi: f64) -> f64 {
    let c_up = congruence(&flow_rotation(dphi), &right_gram(f_up));
    let c = right_gram(f);
    let de: Sym = std::array::from_fn(|i| 0.5 * (c[i] - c_up[i]));
    let mut mean: Sym = [0.0; 6];
    for (a, b) in h[6..].chunks_exact(6).zip(h_up[6..].chunks_exact(6)) {
        for i in 0..6 {
            mean[i] += 0.5 * (a[i] + b[i]);
        }
    }
    ddot(&mean, &de)
}

/// The periodic upstream history of every point, and each point's dashpot power.
pub struct Transported {
    /// History values per point (`history_len` each, point-major): the upstream point's history
    /// in this point's frame.
    pub prev: Vec<f64>,
    /// Dashpot power at each point (W). Around a streamline every material point runs through
    /// a closed strain cycle and the elastic parts return their work, so what the rubber
    /// dissipates per unit time on a streamline is the work rate of the viscous stress
    /// H = sum_k h_k, summed by the trapezoidal rule over the steps from each upstream point,
    /// sum_j 1/2 (H_j + H_j-1) : (E_j - E_j-1) / dt_j w0_j (E = (C - I) / 2 in point j's
    /// frame), at any strain. That total is shared among the streamline's points in proportion
    /// to the local rate sum_k |h_k|^2 / (2 g_k tau_k) w0 (`Viscoelastic::dissipation_rate`,
    /// non-negative), which is the total's small-strain limit: on the ring of
    /// `tests::test_transport_dissipates_the_harmonic_shear_power_of_the_material` with a
    /// radial prestretch of 5 % the rate sums to 9 % less than the work, at 20 % 30 % less.
    pub power_w: Vec<f64>,
}

/// Sweep every streamline twice (see the module) for the displacements `u` (3 per node):
/// `element_nodes(e)` gives an element's node ids, `nodes` the reference coordinates. The
/// dashpot power (`out.power_w`) is formed only `with_power` (the figures of a solved point);
/// a residual needs only the histories, and `out.power_w` is left empty then.
#[allow(clippy::too_many_arguments)]
pub fn transport<'a>(
    mat: &Viscoelastic,
    steps: &PointSteps<'_>,
    streams: &PointStreams,
    nodes: &[[f64; 3]],
    element_nodes: impl Fn(usize) -> &'a [u32] + Sync,
    u: &[f64],
    with_power: bool,
    out: &mut Transported,
) {
    let hl = mat.history_len();
    let n = streams.n_points();
    out.prev.resize(n * hl, 0.0);
    out.power_w.clear();
    if with_power {
        out.power_w.resize(n, 0.0);
    }
    // split the outputs into per-streamline slices (streamlines are contiguous)
    let mut prev_parts = Vec::with_capacity(streams.n_streams());
    let mut power_parts = Vec::with_capacity(streams.n_streams());
    let (mut prev_rest, mut power_rest) = (&mut out.prev[..], &mut out.power_w[..]);
    for s in 0..streams.n_streams() {
        let len = streams.stream_ptr[s + 1] - streams.stream_ptr[s];
        let (a, b) = prev_rest.split_at_mut(len * hl);
        let (c, d) = power_rest.split_at_mut(if with_power { len } else { 0 });
        prev_parts.push(a);
        power_parts.push(c);
        prev_rest = b;
        power_rest = d;
    }
    let deformation = |p: usize| -> (M3, f64) {
        let e = streams.element[p] as usize;
        let ids = element_nodes(e);
        let mut x0 = [[0.0; 3]; 8];
        let mut ue = [[0.0; 3]; 8];
        for (a, &id) in ids.iter().enumerate() {
            let id = id as usize;
            x0[a] = nodes[id];
            ue[a] = [u[3 * id], u[3 * id + 1], u[3 * id + 2]];
        }
        let m = ids.len();
        point_deformation(&x0[..m], &ue[..m], streams.gauss[p] as usize)
            .expect("reference elements were checked when the model was built")
    };
    prev_parts
        .into_par_iter()
        .zip(power_parts)
        .enumerate()
        .for_each(|(s, (prev, power))| {
            let start = streams.stream_ptr[s];
            let m = streams.stream_ptr[s + 1] - start;
            let step = |p: usize| &steps.steps[steps.of_point[p] as usize];
            let mut cur = vec![0.0; hl];
            let mut next = vec![0.0; hl];
            let fs: Vec<(M3, f64)> = (0..m).map(|j| deformation(start + j)).collect();
            // the glassy stress S_0 of every point: the recursion is linear in it
            let s0: Vec<Sym> = fs
                .iter()
                .map(|(f, _)| mat.glassy_isochoric(f, &right_gram(f)).0)
                .collect();
            // start from the last point's S_0 and no branch stress
            cur[..6].copy_from_slice(&s0[m - 1]);
            let mut work = 0.0;
            for pass in 0..2 {
                for j in 0..m {
                    let p = start + j;
                    rotate_about_axle(&mut cur, streams.dphi[p]);
                    if pass == 1 {
                        prev[j * hl..(j + 1) * hl].copy_from_slice(&cur);
                    }
                    step(p).advance(&s0[j], &cur, &mut next);
                    if pass == 1 && with_power {
                        let up = if j == 0 { m - 1 } else { j - 1 };
                        let dt = streams.dphi[p] / steps.omega;
                        work += viscous_power(&cur, &next, &fs[up].0, &fs[j].0, streams.dphi[p])
                            / dt
                            * fs[j].1;
                        power[j] = mat.dissipation_rate(steps.a_t[p], &next) * fs[j].1;
                    }
                    std::mem::swap(&mut cur, &mut next);
                }
                if pass == 1 && with_power {
                    // the streamline's dissipation is its viscous work, shared among its points
                    // as the small-strain rate shares it (see `Transported::power_w`)
                    let rates: f64 = power.iter().sum();
                    let scale = if rates > 0.0 {
                        work.max(0.0) / rates
                    } else {
                        0.0
                    };
                    power.iter_mut().for_each(|w| *w *= scale);
                }
                if pass == 0 {
                    // the periodic history at the last point: B_k / (1 - A_k)
                    for (k, loss) in steps.ring_loss[s].iter().enumerate() {
                        let scale = 1.0 / loss;
                        cur[6 * (1 + k)..6 * (2 + k)]
                            .iter_mut()
                            .for_each(|v| *v *= scale);
                    }
                }
            }
        });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::streamline::tests::hex_ring;
    use crate::streamline::{section_angle, Streamlines};
    use roadgrip_state::material::Material;
    use std::f64::consts::PI;

    fn sbr() -> Material {
        Material::table_2_1(2)
    }

    /// Dashpot power of the ring of `k` segments (section r 0.30-0.32 m, y +-0.01 m) spinning
    /// at `omega` with the steady field u_y = gamma0 cos(n theta) (r - 0.31 m): every material
    /// point is sheared harmonically at n omega.
    fn ring_power(k: usize, n: f64, omega: f64, gamma0: f64) -> f64 {
        let (nodes, cells) = hex_ring(k);
        let rings = Streamlines::new(&nodes, cells.iter().map(|c| &c[..])).unwrap();
        let streams = PointStreams::new(&nodes, |e| &cells[e][..], &rings);
        let mat = Viscoelastic::from_material(&sbr(), 30.0).unwrap();
        let steps = PointSteps::new(&mat, &streams, omega, |_| 1.0);
        let u: Vec<f64> = nodes
            .iter()
            .flat_map(|x| {
                let r = x[0].hypot(x[2]);
                [0.0, gamma0 * (n * section_angle(x)).cos() * (r - 0.31), 0.0]
            })
            .collect();
        let mut out = Transported {
            prev: vec![],
            power_w: vec![],
        };
        transport(
            &mat,
            &steps,
            &streams,
            &nodes,
            |e| &cells[e][..],
            &u,
            true,
            &mut out,
        );
        out.power_w.iter().sum()
    }

    #[test]
    fn test_transport_dissipates_the_harmonic_shear_power_of_the_material() {
        // gamma_ry = gamma0 cos(n theta) and gamma_theta_y = -gamma0 n (r - r0) / r sin(n theta):
        // harmonic at Omega = n omega, so the dashpots take 1/2 Omega G''(Omega) gamma_a^2 per
        // unit volume (the small-strain limit of the finite-strain law)
        let (n, omega, gamma0) = (2.0, 98.0, 1e-3);
        let big_omega = n * omega;
        let (_, g2) = sbr().complex(big_omega);
        let steps = 2000;
        let volume_weighted: f64 = (0..steps)
            .map(|i| {
                let r = 0.30 + 0.02 * (i as f64 + 0.5) / steps as f64;
                let a2 = 1.0 + (n * (r - 0.31) / r).powi(2);
                2.0 * PI * r * 0.02 * a2 * 0.02 / steps as f64
            })
            .sum();
        let expected = 0.5 * big_omega * g2 * gamma0 * gamma0 * volume_weighted;
        for k in [48, 96, 192] {
            let got = ring_power(k, n, omega, gamma0);
            eprintln!(
                "k {k}: {got} W against {expected} W ({:+.4})",
                got / expected - 1.0
            );
        }
        let got = ring_power(192, n, omega, gamma0);
        assert!(
            (got / expected - 1.0).abs() < 0.01,
            "{got} W against {expected} W"
        );
    }
}
