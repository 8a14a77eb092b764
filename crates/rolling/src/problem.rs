//! The steady-rolling equations of a tire model at one operating point: the residual
//! R(u) = f_int + f_inertia - f_ext over the rubber (viscoelastic history transported along
//! the rings), the rebar, the follower pressure and the frictional road contact (tractions
//! transported along the tread rings), its local tangent, and what the solution yields: the
//! wrench on the tire, the axle torque, the dissipation and the contact fields.
//!
//! Unknowns: the nodal displacements (3 per node), the road's reference node (its height
//! free, the wheel load prescribed as its upward force: load control; the rim is held) and,
//! per contact node, its tangential traction in length units s = t / k_T (3, after the road
//! node: see [`crate::friction`]).

use crate::drive::Drive;
use crate::friction::{mapped_traction, steady_contact, ContactPoint, NodeState};
use crate::inertia::inertia_element;
use crate::newton_krylov::{Progress, SteadyProblem};
use crate::points::PointStreams;
use crate::streamline::Streamlines;
use crate::transport::{transport, ElementSteps, PointSteps, Transported};
use roadgrip_fem::material::{Constitutive, History, NeoHooke, Viscoelastic, MAX_TERMS};
use roadgrip_fem::shape::{Hex8, Quad4, Tri3, Wedge6};
use roadgrip_fem::solid::{fibre_direction, fibre_membrane, pressure_face, solid_element_with};
use roadgrip_fem::sparse::{
    assemble_items, CscMatrix, ElementPositions, Items, Local, SparsityPattern,
};
use roadgrip_mechanics::model::{Face, Model, Solid};
use std::sync::Arc;

/// The rubber of the rolling tire.
#[derive(Debug, Clone, PartialEq)]
pub enum Rubber<'m> {
    /// Elastic (no dashpots): a check of the transport and the inertia.
    Elastic(NeoHooke),
    /// The Prony-series rubber; `a_t` per element (the WLF shift of its temperature, one value
    /// per ring: the temperature field is axisymmetric).
    Viscoelastic {
        law: &'m Viscoelastic,
        a_t: Vec<f64>,
    },
}

#[derive(Debug, Clone, Copy)]
enum Item {
    Solid(usize),
    Membrane(usize),
    Pressure(usize),
    /// A contact node (index into the model's contact set), with its upstream node.
    Contact(usize),
}

/// The rolling tire model at an operating point, and the work buffers of its residual.
pub struct Rolling<'m> {
    pub model: &'m Model,
    pub rubber: Rubber<'m>,
    /// Density of the rubber, kg/m^3.
    pub density: f64,
    pub drive: Drive,
    pub rings: Streamlines,
    pub streams: PointStreams,
    /// Contact rings: indices into the contact set, in flow order from the ring's upstream end.
    pub contact_rings: Vec<Vec<usize>>,
    /// Per contact node: the contact node upstream of it on its ring (None: the ring's first).
    contact_up: Vec<Option<usize>>,
    /// Nodes of the model (its road node included): the traction unknowns follow them.
    n_model_nodes: usize,
    items: Vec<Item>,
    item_ptr: Vec<usize>,
    item_nodes: Vec<u32>,
    pub pattern: Arc<SparsityPattern>,
    positions: ElementPositions,
    fixed: Vec<usize>,
    /// The step coefficients of every Gauss point at the spin they were made for.
    steps: Option<(f64, PointSteps<'m>)>,
    /// The transported history at the last residual (viscoelastic rubber only).
    pub transported: Transported,
    /// The contact state at the last residual, per contact node.
    pub contact: Vec<ContactPoint>,
    /// The viscoelastic rubber's bulk modulus when it is not yet the law's, Pa: the
    /// continuation from a static footprint computed with another one
    /// ([`crate::steady::roll_up`]); `None`: the law's.
    pub bulk_modulus_pa: Option<f64>,
    /// Told where each solve is (progress lines); none by default.
    pub on_progress: Option<ProgressSink<'m>>,
}

/// Where the solver's progress goes.
pub type ProgressSink<'m> = Box<dyn FnMut(&Progress) + Send + Sync + 'm>;

/// What goes wrong building the rolling model.
#[derive(Debug, thiserror::Error)]
pub enum ModelError {
    #[error("the tire mesh is not a revolved ring structure: {0}")]
    Streamlines(#[from] crate::streamline::StreamlineError),
}

impl<'m> Rolling<'m> {
    pub fn new(
        model: &'m Model,
        rubber: Rubber<'m>,
        density: f64,
        drive: Drive,
    ) -> Result<Self, ModelError> {
        let rings = Streamlines::new(&model.nodes, model.solids.iter().map(Solid::nodes))?;
        let streams = PointStreams::new(&model.nodes, |e| model.solids[e].nodes(), &rings);
        // contact rings: along each node ring, the contact nodes from the upstream end
        let mut in_contact = vec![usize::MAX; model.nodes.len()];
        if let Some(c) = &model.contact {
            for (i, &n) in c.nodes.iter().enumerate() {
                in_contact[n as usize] = i;
            }
        }
        let mut contact_rings = Vec::new();
        for k in 0..rings.n_node_rings() {
            let ring = rings.node_ring(k);
            let m = ring.len();
            let Some(start) = (0..m).find(|&j| {
                in_contact[ring[j] as usize] != usize::MAX
                    && in_contact[ring[(j + m - 1) % m] as usize] == usize::MAX
            }) else {
                continue;
            };
            let mut list = Vec::new();
            for j in 0..m {
                let i = in_contact[ring[(start + j) % m] as usize];
                if i == usize::MAX {
                    break;
                }
                list.push(i);
            }
            contact_rings.push(list);
        }
        let mut items = Vec::new();
        let mut item_ptr = vec![0];
        let mut item_nodes = Vec::new();
        let mut push = |it: Item, nodes: &[u32]| {
            items.push(it);
            item_nodes.extend_from_slice(nodes);
            item_ptr.push(item_nodes.len());
        };
        for (i, s) in model.solids.iter().enumerate() {
            push(Item::Solid(i), s.nodes());
        }
        for (i, m) in model.membranes.iter().enumerate() {
            push(Item::Membrane(i), &m.nodes);
        }
        for (i, f) in model.pressure_faces.iter().enumerate() {
            push(Item::Pressure(i), f.nodes());
        }
        let n_model_nodes = model.n_dofs() / 3;
        let n_contact = match (&model.contact, model.road_node()) {
            (Some(c), Some(_)) => c.nodes.len(),
            _ => 0,
        };
        let mut contact_up = vec![None; n_contact];
        for list in &contact_rings {
            for k in 1..list.len() {
                contact_up[list[k]] = Some(list[k - 1]);
            }
        }
        if let (Some(c), Some(road)) = (&model.contact, model.road_node()) {
            for (i, &n) in c.nodes.iter().enumerate() {
                let own = (n_model_nodes + i) as u32;
                let up = rings.node_upstream[n as usize];
                let mut nodes = vec![road as u32, up, n, own];
                if let Some(j) = contact_up[i] {
                    nodes.push((n_model_nodes + j) as u32);
                }
                push(Item::Contact(i), &nodes);
            }
        }
        let n_nodes = n_model_nodes + n_contact;
        let slices = || (0..items.len()).map(|e| &item_nodes[item_ptr[e]..item_ptr[e + 1]]);
        let pattern = Arc::new(SparsityPattern::from_elements(n_nodes, 3, slices()));
        let positions = ElementPositions::new(&pattern, 3, slices());
        let mut fixed: Vec<usize> = model.fixed.iter().map(|f| f.0).collect();
        if let Some(road) = model.road_node() {
            fixed.extend([3 * road, 3 * road + 1]);
        }
        fixed.sort_unstable();
        fixed.dedup();
        Ok(Rolling {
            model,
            rubber,
            density,
            drive,
            rings,
            streams,
            contact_rings,
            contact_up,
            n_model_nodes,
            items,
            item_ptr,
            item_nodes,
            pattern,
            positions,
            fixed,
            steps: None,
            transported: Transported {
                prev: vec![],
                power_w: vec![],
            },
            contact: vec![ContactPoint::default(); n_contact],
            bulk_modulus_pa: None,
            on_progress: None,
        })
    }

    /// The road's height dof, if the model has a road.
    pub fn road_dof(&self) -> Option<usize> {
        self.model.road_node().map(|r| 3 * r + 2)
    }

    /// Number of unknowns: the model's and the contact tractions.
    pub fn n_unknowns(&self) -> usize {
        3 * (self.n_model_nodes + self.contact.len())
    }

    /// Position of every node of the pattern for the fill-reducing ordering: the model's
    /// nodes, NaN for the road's reference node, a traction unknown at its contact node.
    pub fn node_coordinates(&self) -> Vec<[f64; 3]> {
        let m = self.model;
        let mut coords = m.nodes.clone();
        coords.resize(self.n_model_nodes, [f64::NAN; 3]);
        if let Some(c) = &m.contact {
            coords.extend(
                c.nodes
                    .iter()
                    .take(self.contact.len())
                    .map(|&n| m.nodes[n as usize]),
            );
        }
        coords
    }

    /// The traction unknowns as a chain for the preconditioner: (first dof, first dof of the
    /// upstream node's), each ring in flow order.
    pub fn traction_chain(&self) -> crate::preconditioner::Chain {
        self.flow_order()
            .into_iter()
            .map(|i| crate::preconditioner::ChainBlock {
                dof: self.traction_dof(i),
                upstream: self.contact_up[i].map(|j| self.traction_dof(j)),
            })
            .collect()
    }

    /// The first unknown of contact node `i`'s traction.
    fn traction_dof(&self, i: usize) -> usize {
        3 * (self.n_model_nodes + i)
    }

    /// The full unknown vector from model displacements `u_model` (road node included): the
    /// tractions the recursion gives along each ring from that displacement field.
    pub fn initial_state(&self, u_model: &[f64]) -> Vec<f64> {
        let mut u = u_model.to_vec();
        u.resize(self.n_unknowns(), 0.0);
        self.reset_tractions(&mut u);
        u
    }

    /// The residual at `u` with the dashpot power of every point (`transported.power_w`),
    /// which the Newton-Krylov residuals skip: what the figures of a solved point read.
    pub fn residual_with_power(&mut self, u: &[f64], r: &mut [f64]) -> Result<f64, String> {
        self.assemble(u, r, None, true)
    }

    /// Set the traction unknowns of `u` to what the recursion gives along each ring from its
    /// displacements (downstream, node by node).
    pub fn reset_tractions(&self, u: &mut [f64]) {
        let Some(c) = &self.model.contact else {
            return;
        };
        let law = c.law();
        let kt = self.drive.stick_stiffness_pa_m;
        for i in self.flow_order() {
            // the node's own unknowns are not read by the mapping
            let t =
                self.with_node_state(i, u, |st| mapped_traction(&c.road, &law, &self.drive, st));
            let d = self.traction_dof(i);
            for k in 0..3 {
                u[d + k] = t[k] / kt;
            }
        }
    }

    /// The contact nodes, each ring's in flow order (every node after its upstream one), then
    /// those on no contact ring.
    fn flow_order(&self) -> Vec<usize> {
        let mut done = vec![false; self.contact.len()];
        self.contact_rings
            .iter()
            .flatten()
            .copied()
            .chain(0..self.contact.len())
            .filter(|&i| !std::mem::replace(&mut done[i], true))
            .collect()
    }

    /// Contact node `i`'s equations' inputs from `u`, passed to `f`.
    fn with_node_state<R>(&self, i: usize, u: &[f64], f: impl FnOnce(&NodeState<'_>) -> R) -> R {
        let m = self.model;
        let c = m
            .contact
            .as_ref()
            .expect("contact nodes exist only with a road");
        let road = m.road_node().expect("contact nodes exist only with a road");
        let w = [u[3 * road], u[3 * road + 1], u[3 * road + 2]];
        let n = c.nodes[i] as usize;
        let up = self.rings.node_upstream[n] as usize;
        let d = self.traction_dof(i);
        let s = [u[d], u[d + 1], u[d + 2]];
        let s_up = self.contact_up[i].map(|j| {
            let d = self.traction_dof(j);
            [u[d], u[d + 1], u[d + 2]]
        });
        f(&NodeState {
            area: c.areas[i],
            dphi: self.rings.node_dtheta[n],
            x_up: &node_x(m, u, up),
            x: &node_x(m, u, n),
            w: &w,
            s: &s,
            s_up: s_up.as_ref(),
        })
    }

    /// Sweep the transported quantities (viscoelastic history, contact state) for `u`; the
    /// dashpot power too `with_power`.
    fn sweep(&mut self, u: &[f64], with_power: bool) {
        let m = self.model;
        if let Rubber::Viscoelastic { law, a_t } = &self.rubber {
            let omega = self.drive.omega_rad_s;
            if self.steps.as_ref().is_none_or(|s| s.0 != omega) {
                let steps = PointSteps::new(law, &self.streams, omega, |e| a_t[e]);
                self.steps = Some((omega, steps));
            }
            let steps = &self.steps.as_ref().expect("made above").1;
            transport(
                law,
                steps,
                &self.streams,
                &m.nodes,
                |e| m.solids[e].nodes(),
                u,
                with_power,
                &mut self.transported,
            );
        }
        let Some(c) = &m.contact else {
            return;
        };
        let law = c.law();
        for i in 0..self.contact.len() {
            let cp = self.with_node_state(i, u, |st| {
                steady_contact(&c.road, &law, &self.drive, st, None)
            });
            self.contact[i] = cp;
        }
    }

    /// One item's local residual and tangent.
    fn local(&self, job: Local<'_>, u: &[f64]) -> Result<(), usize> {
        let m = self.model;
        let ids = &self.item_nodes[self.item_ptr[job.item]..self.item_ptr[job.item + 1]];
        match self.items[job.item] {
            Item::Solid(s) => self.solid(s, ids, u, job.r, job.k).map_err(|_| s),
            Item::Membrane(i) => {
                let mb = &m.membranes[i];
                let (x0, x) = gather::<4>(m, u, ids);
                let refd = m.fibre_reference;
                let dir = |p: &[f64; 3], g1: &[f64; 3], g2: &[f64; 3]| {
                    fibre_direction(g1, g2, &refd.at(p), mb.angle_rad)
                };
                fibre_membrane(&m.layers[mb.layer], &x0, &x, dir, job.r, job.k, false);
                Ok(())
            }
            Item::Pressure(i) => {
                let p = self.drive.pressure_pa;
                match m.pressure_faces[i] {
                    Face::Quad(_) => {
                        let (_, x) = gather::<4>(m, u, ids);
                        pressure_face::<Quad4, 4>(p, &x, job.r, job.k);
                    }
                    Face::Tri(_) => {
                        let (_, x) = gather::<3>(m, u, ids);
                        pressure_face::<Tri3, 3>(p, &x, job.r, job.k);
                    }
                }
                Ok(())
            }
            Item::Contact(i) => {
                let c = m
                    .contact
                    .as_ref()
                    .expect("contact items exist only with a road");
                self.with_node_state(i, u, |st| {
                    steady_contact(&c.road, &c.law(), &self.drive, st, Some((job.r, job.k)))
                });
                Ok(())
            }
        }
    }

    /// Rubber element `s`: the continuum kernel with the transported history and the inertia.
    fn solid(
        &self,
        s: usize,
        ids: &[u32],
        u: &[f64],
        r: &mut [f64],
        k: Option<&mut [f64]>,
    ) -> Result<(), roadgrip_fem::solid::Inverted> {
        let m = self.model;
        let omega = self.drive.omega_rad_s;
        let mut k = k;
        let mut rin = [0.0; 24];
        let mut kin = [0.0; 576];
        let n = ids.len();
        let want = k.is_some();
        match &self.rubber {
            Rubber::Elastic(law) => {
                self.kernel(law, s, ids, u, History::none(), r, k.as_deref_mut())?;
            }
            Rubber::Viscoelastic { law, .. } => {
                let hl = law.history_len();
                let mut prev = [0.0; 8 * 6 * (1 + MAX_TERMS)];
                let mut next = [0.0; 8 * 6 * (1 + MAX_TERMS)];
                let points = self.streams.element_points_of(s);
                for (q, &p) in points.iter().enumerate() {
                    let p = p as usize;
                    prev[q * hl..(q + 1) * hl]
                        .copy_from_slice(&self.transported.prev[p * hl..(p + 1) * hl]);
                }
                let steps = ElementSteps {
                    law,
                    k_pa: self.bulk_modulus_pa.unwrap_or(law.k),
                    steps: &self.steps.as_ref().expect("swept before assembly").1,
                    points,
                };
                let hist = History {
                    prev: &prev[..n * hl],
                    next: &mut next[..n * hl],
                };
                self.kernel(&steps, s, ids, u, hist, r, k.as_deref_mut())?;
            }
        }
        let kin_opt = if want {
            Some(&mut kin[..9 * n * n])
        } else {
            None
        };
        match m.solids[s] {
            Solid::Hex(_) => {
                let (x0, d) = gather_u::<8>(m, u, ids);
                inertia_element::<Hex8, 8>(self.density, omega, &x0, &d, &mut rin[..24], kin_opt);
            }
            Solid::Wedge(_) => {
                let (x0, d) = gather_u::<6>(m, u, ids);
                inertia_element::<Wedge6, 6>(self.density, omega, &x0, &d, &mut rin[..18], kin_opt);
            }
        }
        for (a, b) in r.iter_mut().zip(&rin) {
            *a += b;
        }
        if let Some(k) = k {
            for (a, b) in k.iter_mut().zip(&kin) {
                *a += b;
            }
        }
        Ok(())
    }

    #[allow(clippy::too_many_arguments)]
    fn kernel<M: Constitutive>(
        &self,
        law: &M,
        s: usize,
        ids: &[u32],
        u: &[f64],
        hist: History<'_>,
        r: &mut [f64],
        k: Option<&mut [f64]>,
    ) -> Result<(), roadgrip_fem::solid::Inverted> {
        let m = self.model;
        match m.solids[s] {
            Solid::Hex(_) => {
                let (x0, d) = gather_u::<8>(m, u, ids);
                solid_element_with::<Hex8, 8, M>(law, m.volumetric, &x0, &d, hist, r, k)?;
            }
            Solid::Wedge(_) => {
                let (x0, d) = gather_u::<6>(m, u, ids);
                solid_element_with::<Wedge6, 6, M>(law, m.volumetric, &x0, &d, hist, r, k)?;
            }
        }
        Ok(())
    }

    fn assemble(
        &mut self,
        u: &[f64],
        r: &mut [f64],
        k: Option<&mut CscMatrix>,
        with_power: bool,
    ) -> Result<f64, String> {
        self.sweep(u, with_power);
        let this = &*self;
        let items = Items {
            ptr: &this.item_ptr,
            nodes: &this.item_nodes,
            positions: &this.positions,
        };
        let scale = assemble_items(items, |job| this.local(job, u), r, k).map_err(|bad| {
            format!(
                "{} inverted element(s) (first: {})",
                bad.len(),
                bad.iter().min().copied().unwrap_or(0)
            )
        })?;
        if let Some(road) = self.road_dof() {
            r[road] -= self.drive.load_n;
        }
        Ok(scale + self.drive.load_n)
    }
}

impl SteadyProblem for Rolling<'_> {
    fn n_dofs(&self) -> usize {
        self.n_unknowns()
    }
    fn fixed(&self) -> &[usize] {
        &self.fixed
    }
    fn residual(&mut self, u: &[f64], r: &mut [f64]) -> Result<f64, String> {
        self.assemble(u, r, None, false)
    }
    fn tangent(&mut self, u: &[f64], k: &mut CscMatrix) -> Result<(), String> {
        let mut r = vec![0.0; u.len()];
        self.assemble(u, &mut r, Some(k), false).map(|_| ())
    }
    fn progress(&mut self, state: &Progress) {
        if let Some(sink) = self.on_progress.as_mut() {
            sink(state);
        }
    }
}

/// Current position of node `n` (m).
#[inline]
pub fn node_x(m: &Model, u: &[f64], n: usize) -> [f64; 3] {
    let x0 = m.nodes[n];
    [x0[0] + u[3 * n], x0[1] + u[3 * n + 1], x0[2] + u[3 * n + 2]]
}

fn gather_u<const N: usize>(m: &Model, u: &[f64], ids: &[u32]) -> ([[f64; 3]; N], [[f64; 3]; N]) {
    let x0 = std::array::from_fn(|a| m.nodes[ids[a] as usize]);
    let d = std::array::from_fn(|a| {
        let n = ids[a] as usize;
        [u[3 * n], u[3 * n + 1], u[3 * n + 2]]
    });
    (x0, d)
}

fn gather<const N: usize>(m: &Model, u: &[f64], ids: &[u32]) -> ([[f64; 3]; N], [[f64; 3]; N]) {
    let x0 = std::array::from_fn(|a| m.nodes[ids[a] as usize]);
    let x = std::array::from_fn(|a| node_x(m, u, ids[a] as usize));
    (x0, x)
}
