//! A linear system restricted to the dofs a symmetry leaves free: every full dof a is a
//! signed copy of one reduced dof, u_a = c_a x_g(a) with c_a = +-1, or is held at zero by the
//! symmetry (c_a = 0). With T the n x m matrix of those coefficients, the reduced system of
//! K u = b is (T^T K T) x = T^T b and u = T x: the Galerkin projection onto the symmetric
//! fields, exact where K commutes with the symmetry and b is symmetric (then the full solution
//! is symmetric and lies in the range of T).

use super::{CscMatrix, SparsityPattern};
use std::sync::Arc;

/// Where a full dof goes in the reduced system.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Tie {
    /// u_a = sign x_g (sign +1 or -1).
    To { reduced: usize, sign: f64 },
    /// u_a = 0 (a dof the symmetry holds, such as the horizontal motion of a node on the axis).
    Zero,
}

/// The restriction T of a full pattern to its reduced dofs, with the reduced pattern.
#[derive(Debug, Clone)]
pub struct Reduction {
    /// Per full dof: its reduced dof (`u32::MAX` where tied to zero) and its coefficient.
    target: Vec<u32>,
    sign: Vec<f64>,
    /// The pattern of T^T K T.
    pub pattern: Arc<SparsityPattern>,
    /// Per stored entry of the full pattern: where its value goes in the reduced values (its
    /// coefficient is c_row c_col, 0 where either dof is tied to zero).
    scatter: Vec<u32>,
    /// The full pattern's column pointers and row indices, for the coefficients.
    full: Arc<SparsityPattern>,
}

impl Reduction {
    /// The reduction of `full` by `ties` (one per full dof; the reduced dofs `0..m` each tied
    /// to at least one full dof). Errors name the first bad tie.
    pub fn new(full: &Arc<SparsityPattern>, ties: &[Tie]) -> Result<Self, String> {
        if ties.len() != full.n {
            return Err(format!(
                "{} ties for a pattern of {} dofs",
                ties.len(),
                full.n
            ));
        }
        let m = ties
            .iter()
            .filter_map(|t| match t {
                Tie::To { reduced, .. } => Some(reduced + 1),
                Tie::Zero => None,
            })
            .max()
            .unwrap_or(0);
        if m > u32::MAX as usize {
            return Err(format!("{m} reduced dofs: more than 2^32"));
        }
        let mut used = vec![false; m];
        let mut target = Vec::with_capacity(full.n);
        let mut sign = Vec::with_capacity(full.n);
        for (a, t) in ties.iter().enumerate() {
            match *t {
                Tie::To { reduced, sign: s } => {
                    if s != 1.0 && s != -1.0 {
                        return Err(format!("dof {a}: coefficient {s}, expected +1 or -1"));
                    }
                    used[reduced] = true;
                    target.push(reduced as u32);
                    sign.push(s);
                }
                Tie::Zero => {
                    target.push(u32::MAX);
                    sign.push(0.0);
                }
            }
        }
        if let Some(g) = used.iter().position(|u| !u) {
            return Err(format!("reduced dof {g} is tied to no dof"));
        }
        // the reduced pattern: the images of the full entries, column by column
        let mut columns: Vec<Vec<u32>> = vec![Vec::new(); m];
        for col in 0..full.n {
            let gc = target[col];
            if gc == u32::MAX {
                continue;
            }
            for &row in &full.row_idx[full.col_ptr[col]..full.col_ptr[col + 1]] {
                let gr = target[row];
                if gr != u32::MAX {
                    columns[gc as usize].push(gr);
                }
            }
        }
        let mut col_ptr = Vec::with_capacity(m + 1);
        let mut row_idx = Vec::new();
        col_ptr.push(0);
        for c in &mut columns {
            c.sort_unstable();
            c.dedup();
            row_idx.extend(c.iter().map(|&r| r as usize));
            col_ptr.push(row_idx.len());
        }
        drop(columns);
        if row_idx.len() > u32::MAX as usize {
            return Err("the reduced pattern has more than 2^32 entries".into());
        }
        let pattern = SparsityPattern {
            n: m,
            col_ptr,
            row_idx,
        };
        let mut scatter = Vec::with_capacity(full.nnz());
        for col in 0..full.n {
            for &row in &full.row_idx[full.col_ptr[col]..full.col_ptr[col + 1]] {
                let (gr, gc) = (target[row], target[col]);
                scatter.push(if gr == u32::MAX || gc == u32::MAX {
                    0 // its coefficient is 0
                } else {
                    pattern
                        .position(gr as usize, gc as usize)
                        .expect("the image of a stored entry") as u32
                });
            }
        }
        Ok(Reduction {
            target,
            sign,
            pattern: Arc::new(pattern),
            scatter,
            full: full.clone(),
        })
    }

    /// Number of reduced dofs.
    pub fn n(&self) -> usize {
        self.pattern.n
    }

    /// K_r = T^T K T, (K_r)_gh = sum over a -> g, b -> h of c_a c_b K_ab (`k` on the full
    /// pattern, `out` on [`Reduction::pattern`]).
    pub fn reduce(&self, k: &CscMatrix, out: &mut CscMatrix) {
        let f = &self.full;
        debug_assert_eq!(k.values.len(), self.scatter.len());
        out.fill_zero();
        for col in 0..f.n {
            let c = self.sign[col];
            if c == 0.0 {
                continue;
            }
            for e in f.col_ptr[col]..f.col_ptr[col + 1] {
                out.values[self.scatter[e] as usize] += c * self.sign[f.row_idx[e]] * k.values[e];
            }
        }
    }

    /// b_r = T^T b.
    pub fn restrict(&self, b: &[f64], out: &mut [f64]) {
        out.iter_mut().for_each(|v| *v = 0.0);
        for ((&g, &c), &v) in self.target.iter().zip(&self.sign).zip(b) {
            if g != u32::MAX {
                out[g as usize] += c * v;
            }
        }
    }

    /// u = T x.
    pub fn extend(&self, x: &[f64], out: &mut [f64]) {
        for ((o, &g), &c) in out.iter_mut().zip(&self.target).zip(&self.sign) {
            *o = if g == u32::MAX {
                0.0
            } else {
                c * x[g as usize]
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sparse::{DirectSolver, Factorisation, FillOrdering};

    /// A chain of 6 springs of 1-dof nodes 0..6, fixed to ground at both ends by springs, with
    /// the stiffnesses mirror-symmetric about its middle: node i mirrors node 5 - i, so the
    /// symmetric fields tie u_5-i = u_i (and the antisymmetric ones u_5-i = -u_i).
    fn chain() -> CscMatrix {
        let els: Vec<[u32; 2]> = (0..5).map(|i| [i, i + 1]).collect();
        let p = Arc::new(SparsityPattern::from_elements(
            6,
            1,
            els.iter().map(|e| &e[..]),
        ));
        let mut k = CscMatrix::zeros(p.clone());
        let springs = [3.0, 1.0, 2.0, 1.0, 3.0];
        let mut add = |i: usize, j: usize, v: f64| {
            let pos = p.position(i, j).unwrap();
            k.values[pos] += v;
        };
        for (e, &s) in springs.iter().enumerate() {
            add(e, e, s);
            add(e + 1, e + 1, s);
            add(e, e + 1, -s);
            add(e + 1, e, -s);
        }
        add(0, 0, 5.0);
        add(5, 5, 5.0);
        k
    }

    fn solve_full(k: &CscMatrix, b: &[f64]) -> Vec<f64> {
        let mut s =
            DirectSolver::new(&k.pattern, Factorisation::Cholesky, FillOrdering::Amd).unwrap();
        s.factor(k).unwrap();
        let mut x = b.to_vec();
        s.solve(&mut x);
        x
    }

    fn solve_reduced(k: &CscMatrix, b: &[f64], ties: &[Tie]) -> Vec<f64> {
        let r = Reduction::new(&k.pattern, ties).unwrap();
        let mut kr = CscMatrix::zeros(r.pattern.clone());
        r.reduce(k, &mut kr);
        let mut br = vec![0.0; r.n()];
        r.restrict(b, &mut br);
        let x = solve_full(&kr, &br);
        let mut u = vec![0.0; b.len()];
        r.extend(&x, &mut u);
        u
    }

    /// The full and the reduced solution agree to round-off.
    fn same(full: &[f64], half: &[f64]) {
        for (a, h) in full.iter().zip(half) {
            assert!(
                (a - h).abs() <= 1e-12 * a.abs().max(1.0),
                "{full:?} vs {half:?}"
            );
        }
    }

    #[test]
    fn test_the_reduced_solve_of_a_symmetric_load_is_the_full_solve() {
        let k = chain();
        let even: Vec<Tie> = (0..6)
            .map(|i: usize| Tie::To {
                reduced: i.min(5 - i),
                sign: 1.0,
            })
            .collect();
        let b = [1.0, -2.0, 0.5, 0.5, -2.0, 1.0];
        same(&solve_full(&k, &b), &solve_reduced(&k, &b, &even));
        // an antisymmetric load under antisymmetric ties, the middle spring's nodes opposite
        let odd: Vec<Tie> = (0..6)
            .map(|i: usize| Tie::To {
                reduced: i.min(5 - i),
                sign: if i < 3 { 1.0 } else { -1.0 },
            })
            .collect();
        let b = [1.0, -2.0, 0.5, -0.5, 2.0, -1.0];
        same(&solve_full(&k, &b), &solve_reduced(&k, &b, &odd));
    }

    #[test]
    fn test_the_reduced_matrix_is_t_transpose_k_t_and_a_dof_tied_to_zero_drops_out() {
        let k = chain();
        // nodes 2 and 3 tied to zero, 0 = 5 and 1 = -4
        let ties = [
            Tie::To {
                reduced: 0,
                sign: 1.0,
            },
            Tie::To {
                reduced: 1,
                sign: 1.0,
            },
            Tie::Zero,
            Tie::Zero,
            Tie::To {
                reduced: 1,
                sign: -1.0,
            },
            Tie::To {
                reduced: 0,
                sign: 1.0,
            },
        ];
        let r = Reduction::new(&k.pattern, &ties).unwrap();
        let mut kr = CscMatrix::zeros(r.pattern.clone());
        r.reduce(&k, &mut kr);
        // dense T^T K T
        let t = |a: usize, g: usize| match ties[a] {
            Tie::To { reduced, sign } if reduced == g => sign,
            _ => 0.0,
        };
        let kf = |i: usize, j: usize| k.pattern.position(i, j).map_or(0.0, |p| k.values[p]);
        for g in 0..2 {
            for h in 0..2 {
                let mut want = 0.0;
                for a in 0..6 {
                    for b in 0..6 {
                        want += t(a, g) * kf(a, b) * t(b, h);
                    }
                }
                let got = r.pattern.position(g, h).map_or(0.0, |p| kr.values[p]);
                assert!((got - want).abs() < 1e-12, "({g},{h}): {got} vs {want}");
            }
        }
        let mut u = [9.0; 6];
        r.extend(&[1.0, 2.0], &mut u);
        assert_eq!(u, [1.0, 2.0, 0.0, 0.0, -2.0, 1.0]);
        assert!(Reduction::new(
            &k.pattern,
            &[Tie::To {
                reduced: 1,
                sign: 1.0
            }; 6]
        )
        .unwrap_err()
        .contains("reduced dof 0"));
    }
}
