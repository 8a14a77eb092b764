//! The rubber elements of the explicit solver: one-point hexahedra (wedges collapsed, see
//! [`super::point_element`]) with their reference data, the rubber's history at every
//! centre (advanced in place) and what each step leaves per element: its nodal forces, its free
//! and hourglass energy and the dashpot energy it has dissipated since the start.
//!
//! The element loop runs in parallel (rayon) and writes only the element's own slots; the
//! nodes gather their forces afterwards ([`super::gather`]), so a step is deterministic.

use super::point_element::{Degenerate, PointGeometry, WEDGE_SLOTS};
use super::rubber::{Rubber, StrainState};
use crate::model::Solid;
use rayon::prelude::*;

/// Elements per rayon task: enough work to pay for the task, few enough to balance two cores.
const CHUNK: usize = 256;

/// An element that turned inside out during a step.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("element {element} inverted (J <= 0)")]
pub struct Inverted {
    pub element: usize,
}

/// The energies of one element after a step, J.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ElementEnergy {
    /// Free energy at the step's configuration.
    pub stored_j: f64,
    /// Hourglass energy.
    pub hourglass_j: f64,
    /// Energy dissipated since the start, by the work account (see [`super::rubber`]).
    pub dissipated_j: f64,
    /// The same by the dashpot rate (never negative: the share of an element).
    pub dashpot_j: f64,
}

/// The rubber elements.
pub struct Solids<'m> {
    /// Node ids per element in hexahedron slots (a wedge's third and sixth repeated).
    pub slots: Vec<[u32; 8]>,
    pub geometry: Vec<PointGeometry>,
    /// Hourglass stiffness per element, N/m.
    pub k_hg: Vec<f64>,
    pub rubber: Rubber<'m>,
    /// Centre history, element after element.
    history: Vec<f64>,
    /// C and the branch energy of the last committed step per element.
    strain: Vec<StrainState>,
    /// Internal force on each node slot after the last step, N.
    pub force: Vec<[[f64; 3]; 8]>,
    pub energy: Vec<ElementEnergy>,
}

impl<'m> Solids<'m> {
    /// The elements `solids` of reference nodes `nodes` with `rubber` and hourglass
    /// coefficient `c_hg`; refuses a degenerate element.
    pub fn new(
        nodes: &[[f64; 3]],
        solids: &[Solid],
        rubber: Rubber<'m>,
        c_hg: f64,
    ) -> Result<Self, (usize, Degenerate)> {
        let (g, _) = rubber.moduli();
        let mut slots = Vec::with_capacity(solids.len());
        let mut geometry = Vec::with_capacity(solids.len());
        let mut k_hg = Vec::with_capacity(solids.len());
        for (e, s) in solids.iter().enumerate() {
            let ids: [u32; 8] = match s {
                Solid::Hex(h) => *h,
                Solid::Wedge(w) => WEDGE_SLOTS.map(|k| w[k]),
            };
            let x0 = ids.map(|n| nodes[n as usize]);
            let geo = PointGeometry::new(&x0).map_err(|d| (e, d))?;
            k_hg.push(geo.hourglass_stiffness(c_hg, g));
            geometry.push(geo);
            slots.push(ids);
        }
        let len = rubber.history_len().max(1) * solids.len();
        Ok(Solids {
            strain: vec![[1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0]; solids.len()],
            force: vec![[[0.0; 3]; 8]; solids.len()],
            energy: vec![ElementEnergy::default(); solids.len()],
            slots,
            geometry,
            k_hg,
            rubber,
            history: vec![0.0; len],
        })
    }

    /// Change the rubber (its step coefficients are made for the time step, which the
    /// elements' geometry sets): the history starts from zero (undeformed) again.
    pub fn set_rubber(&mut self, rubber: Rubber<'m>) {
        let len = rubber.history_len().max(1) * self.slots.len();
        self.rubber = rubber;
        self.history = vec![0.0; len];
        self.strain = vec![[1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0]; self.slots.len()];
    }

    /// Number of elements.
    pub fn len(&self) -> usize {
        self.slots.len()
    }

    /// Whether there are no elements.
    pub fn is_empty(&self) -> bool {
        self.slots.is_empty()
    }

    /// History values per element.
    fn stride(&self) -> usize {
        self.rubber.history_len().max(1)
    }

    /// The history every element starts from (read by the next step), mutable: the transient
    /// rolling sets it from the steady state.
    pub fn history_mut(&mut self) -> &mut [f64] {
        &mut self.history
    }

    /// One step: every element's forces and energies at the current positions `x`, the
    /// history advanced; with `commit` the history and the dissipation of the step are kept;
    /// without it (the forces of the start) neither, but the strain state is taken as the one
    /// the first step starts from.
    pub fn update(&mut self, x: &[[f64; 3]], commit: bool) -> Result<(), Inverted> {
        let stride = self.stride();
        let mut scratch;
        let history = if commit {
            &mut self.history
        } else {
            scratch = self.history.clone();
            &mut scratch
        };
        let rubber = &self.rubber;
        let (slots, geometry, k_hg) = (&self.slots, &self.geometry, &self.k_hg);
        let inverted = self
            .force
            .par_iter_mut()
            .zip(self.energy.par_iter_mut())
            .zip(self.strain.par_iter_mut())
            .zip(history.par_chunks_mut(stride))
            .enumerate()
            .with_min_len(CHUNK)
            .map(|(e, (((force, energy), strain), hist))| {
                let xe: [[f64; 3]; 8] = slots[e].map(|n| x[n as usize]);
                let geo = &geometry[e];
                let f = geo.deformation(&xe);
                match rubber.stress(e, &f, hist, strain) {
                    Some(s) => {
                        energy.hourglass_j = geo.forces(&s.p, &f, k_hg[e], &xe, force);
                        energy.stored_j = s.stored * geo.volume;
                        if commit {
                            energy.dissipated_j += s.dissipated * geo.volume;
                            energy.dashpot_j += s.dashpot * geo.volume;
                        }
                        *strain = s.strain;
                        usize::MAX
                    }
                    None => e,
                }
            })
            .min()
            .unwrap_or(usize::MAX);
        if inverted != usize::MAX {
            return Err(Inverted { element: inverted });
        }
        Ok(())
    }

    /// Totals over the elements, J.
    pub fn energies(&self) -> ElementEnergy {
        self.energy
            .iter()
            .fold(ElementEnergy::default(), |acc, s| ElementEnergy {
                stored_j: acc.stored_j + s.stored_j,
                hourglass_j: acc.hourglass_j + s.hourglass_j,
                dissipated_j: acc.dissipated_j + s.dissipated_j,
                dashpot_j: acc.dashpot_j + s.dashpot_j,
            })
    }
}
