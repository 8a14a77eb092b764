//! The Prony model against the measured points as one nonlinear least-squares problem, for the
//! staged fits (thesis appendix 2.3) and for the joint refinement of the terms with the WLF
//! constants.
//!
//! Parameters, in order: ln g_k (k = 1..n), then ln tau_k when relaxation times are free, then
//! ln g_inf when it is free, then (c1, c2) when the WLF shift is refined. Residuals are the
//! relative errors model/measured - 1 of G', of G'', of |G*|, or of G' and G'' together.

use crate::lm::Residuals;
use crate::model::{kernel_slopes, kernels, Prony};
use crate::points::Points;
use crate::wlf_fit::WlfRange;
use std::f64::consts::LN_10;

/// Which relative errors are the residuals.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    Storage,
    Loss,
    Complex,
    Both,
}

/// How the reduced frequency of each point is obtained.
#[derive(Debug, Clone)]
pub enum Shift {
    /// Fixed per-isotherm log10 aT (the measured shifts).
    Fixed(Vec<f64>),
    /// WLF with (c1, c2) as the last two parameters, at this T_ref.
    Wlf { t_ref_c: f64 },
}

/// The problem; `tau` holds the fixed relaxation times when they are not free.
pub struct Joint<'a> {
    pub pts: &'a Points,
    pub target: Target,
    pub shift: Shift,
    pub n_terms: usize,
    pub free_tau: bool,
    pub tau: Vec<f64>,
    /// `None`: g_inf is a parameter; `Some(v)`: fixed at v.
    pub g_inf: Option<f64>,
}

impl Joint<'_> {
    /// Number of parameters.
    pub fn size(&self) -> usize {
        self.n_terms
            + if self.free_tau { self.n_terms } else { 0 }
            + usize::from(self.g_inf.is_none())
            + if matches!(self.shift, Shift::Wlf { .. }) {
                2
            } else {
                0
            }
    }

    /// Parameter vector for a model (and WLF constants when refined).
    pub fn pack(&self, m: &Prony, wlf: (f64, f64)) -> Vec<f64> {
        let mut p: Vec<f64> = m.g.iter().map(|g| g.ln()).collect();
        if self.free_tau {
            p.extend(m.tau.iter().map(|t| t.ln()));
        }
        if self.g_inf.is_none() {
            p.push(m.g_inf.max(1e-3).ln());
        }
        if matches!(self.shift, Shift::Wlf { .. }) {
            p.push(wlf.0);
            p.push(wlf.1);
        }
        p
    }

    /// Model (and WLF constants, if refined) of a parameter vector.
    pub fn unpack(&self, p: &[f64]) -> (Prony, Option<(f64, f64)>) {
        let n = self.n_terms;
        let g = p[..n].iter().map(|v| v.exp()).collect();
        let mut at = n;
        let tau = if self.free_tau {
            at += n;
            p[n..2 * n].iter().map(|v| v.exp()).collect()
        } else {
            self.tau.clone()
        };
        let g_inf = match self.g_inf {
            Some(v) => v,
            None => {
                at += 1;
                p[at - 1].exp()
            }
        };
        let wlf = matches!(self.shift, Shift::Wlf { .. }).then(|| (p[at], p[at + 1]));
        (Prony { g_inf, g, tau }, wlf)
    }

    /// Bounds: moduli from 1e-6 x the smallest to 10 x the largest measured modulus (a branch
    /// below that bound has no measurable effect), relaxation times within
    /// `tau_bounds`, c1 and c2 within `wlf`.
    pub fn bounds(&self, tau_bounds: (f64, f64), wlf: &WlfRange) -> (Vec<f64>, Vec<f64>) {
        let moduli = || self.pts.storage.iter().chain(&self.pts.loss).copied();
        let gmax = moduli().fold(0.0, f64::max);
        let gmin = moduli().fold(f64::INFINITY, f64::min);
        let (glo, ghi) = ((gmin * 1e-6).ln(), (gmax * 10.0).ln());
        let mut lo = vec![glo; self.n_terms];
        let mut hi = vec![ghi; self.n_terms];
        if self.free_tau {
            lo.extend(std::iter::repeat_n(tau_bounds.0.ln(), self.n_terms));
            hi.extend(std::iter::repeat_n(tau_bounds.1.ln(), self.n_terms));
        }
        if self.g_inf.is_none() {
            lo.push(glo);
            hi.push(ghi);
        }
        if matches!(self.shift, Shift::Wlf { .. }) {
            lo.extend([wlf.c1.0, wlf.c2_k.0]);
            hi.extend([wlf.c1.1, wlf.c2_k.1]);
        }
        (lo, hi)
    }
}

impl Residuals for Joint<'_> {
    fn n_params(&self) -> usize {
        self.size()
    }

    fn n_residuals(&self) -> usize {
        self.pts.len() * if self.target == Target::Both { 2 } else { 1 }
    }

    fn eval(&self, p: &[f64], r: &mut [f64], mut jac: Option<&mut [f64]>) {
        let np = self.size();
        let n = self.n_terms;
        let (model, wlf) = self.unpack(p);
        let tau_col = if self.free_tau { n } else { usize::MAX };
        let ginf_col = if self.g_inf.is_none() {
            n + if self.free_tau { n } else { 0 }
        } else {
            usize::MAX
        };
        let c_col = np.wrapping_sub(2);
        let m = self.pts.len();
        let mut ds = vec![0.0; np];
        let mut dl = vec![0.0; np];
        // Per isotherm: shift factor aT and d ln(aT) / d(c1, c2).
        let shifts: Vec<(f64, f64, f64)> = (0..self.pts.iso_temperature_c.len())
            .map(|k| match (&self.shift, wlf) {
                (Shift::Fixed(log_at), _) => ((LN_10 * log_at[k]).exp(), 0.0, 0.0),
                (Shift::Wlf { t_ref_c }, Some((c1, c2))) => {
                    let d = self.pts.iso_temperature_c[k] - t_ref_c;
                    let den = c2 + d;
                    (
                        (-LN_10 * c1 * d / den).exp(),
                        -LN_10 * d / den,
                        LN_10 * c1 * d / (den * den),
                    )
                }
                (Shift::Wlf { .. }, None) => unreachable!("WLF parameters are packed"),
            })
            .collect();
        for i in 0..m {
            let (a, dc1, dc2) = shifts[self.pts.iso[i]];
            let w = self.pts.omega[i] * a;
            let (mut gs, mut gl) = (model.g_inf, 0.0);
            let want_jac = jac.is_some();
            if want_jac {
                ds.iter_mut().for_each(|v| *v = 0.0);
                dl.iter_mut().for_each(|v| *v = 0.0);
            }
            let (mut sws, mut swl) = (0.0, 0.0);
            for k in 0..n {
                let x = w * model.tau[k];
                let (ks, kl) = kernels(x);
                let g = model.g[k];
                gs += g * ks;
                gl += g * kl;
                if want_jac {
                    let (ss, sl) = kernel_slopes(x);
                    ds[k] = g * ks;
                    dl[k] = g * kl;
                    if tau_col != usize::MAX {
                        ds[tau_col + k] = g * ss;
                        dl[tau_col + k] = g * sl;
                    }
                    sws += g * ss;
                    swl += g * sl;
                }
            }
            if want_jac {
                if ginf_col != usize::MAX {
                    ds[ginf_col] = model.g_inf;
                }
                if wlf.is_some() {
                    ds[c_col] = sws * dc1;
                    dl[c_col] = swl * dc1;
                    ds[c_col + 1] = sws * dc2;
                    dl[c_col + 1] = swl * dc2;
                }
            }
            let (ms, ml) = (self.pts.storage[i], self.pts.loss[i]);
            match self.target {
                Target::Storage | Target::Loss => {
                    let (v, meas, d) = if self.target == Target::Storage {
                        (gs, ms, &ds)
                    } else {
                        (gl, ml, &dl)
                    };
                    r[i] = v / meas - 1.0;
                    if let Some(j) = jac.as_deref_mut() {
                        for c in 0..np {
                            j[i * np + c] = d[c] / meas;
                        }
                    }
                }
                Target::Complex => {
                    let gc = gs.hypot(gl);
                    let meas = ms.hypot(ml);
                    r[i] = gc / meas - 1.0;
                    if let Some(j) = jac.as_deref_mut() {
                        for c in 0..np {
                            j[i * np + c] = (gs * ds[c] + gl * dl[c]) / (gc * meas);
                        }
                    }
                }
                Target::Both => {
                    r[2 * i] = gs / ms - 1.0;
                    r[2 * i + 1] = gl / ml - 1.0;
                    if let Some(j) = jac.as_deref_mut() {
                        for c in 0..np {
                            j[2 * i * np + c] = ds[c] / ms;
                            j[(2 * i + 1) * np + c] = dl[c] / ml;
                        }
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::isotherm::Isotherm;

    /// The analytic Jacobian agrees with central differences.
    #[test]
    fn jacobian_matches_finite_differences() {
        let iso = |t: f64| Isotherm {
            temperature_c: t,
            omega: vec![0.1, 1.0, 10.0],
            storage: vec![1e6, 2e6, 4e6],
            loss: vec![3e5, 6e5, 9e5],
        };
        let pts = Points::new(&[iso(10.0), iso(50.0)]);
        for target in [Target::Storage, Target::Loss, Target::Complex, Target::Both] {
            let prob = Joint {
                pts: &pts,
                target,
                shift: Shift::Wlf { t_ref_c: 30.0 },
                n_terms: 2,
                free_tau: true,
                tau: vec![],
                g_inf: None,
            };
            let m = Prony {
                g_inf: 5e5,
                g: vec![1e6, 3e6],
                tau: vec![0.05, 3.0],
            };
            let p = prob.pack(&m, (8.0, 100.0));
            let (nr, np) = (prob.n_residuals(), prob.size());
            let mut r = vec![0.0; nr];
            let mut j = vec![0.0; nr * np];
            prob.eval(&p, &mut r, Some(&mut j));
            for c in 0..np {
                let h = 1e-6 * p[c].abs().max(1.0);
                let (mut a, mut b) = (p.clone(), p.clone());
                a[c] += h;
                b[c] -= h;
                let (mut ra, mut rb) = (vec![0.0; nr], vec![0.0; nr]);
                prob.eval(&a, &mut ra, None);
                prob.eval(&b, &mut rb, None);
                for k in 0..nr {
                    let fd = (ra[k] - rb[k]) / (2.0 * h);
                    assert!(
                        (fd - j[k * np + c]).abs() < 1e-6 * (1.0 + fd.abs()),
                        "{target:?} {k} {c}"
                    );
                }
            }
        }
    }
}
