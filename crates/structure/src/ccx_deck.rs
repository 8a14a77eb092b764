//! A CalculiX (`ccx` 2.20) input deck of a structural [`Model`]: the same nodes, rubber
//! elements, rebar, pressure faces, prescribed displacements and road, for a cross-check of
//! the static footprint against an independent finite-element program.
//!
//! - Rubber: C3D8I (or C3D8, [`HexElement`]) and C3D6 with `*HYPERELASTIC, NEO HOOKE`, C10 = G/2, D1 = 2/K: the decoupled
//!   W = C10 (I1_bar - 3) + (J - 1)^2 / D1 of [`roadgrip_fem::solid::NeoHooke`].
//! - Rebar: CalculiX has no rebar elements, so each cord membrane is an M3D4 membrane of a
//!   chosen thickness t (ccx expands it to a thin solid) with an orthotropic
//!   `*ELASTIC, TYPE=ENGINEERING CONSTANTS` material in a per-element `*ORIENTATION` whose
//!   direction 1 is the cord a0 (the circumferential or fixed reference rotated by the cord
//!   angle about the normal, at the element centre), 2 = n x a0 in the surface, 3 = n:
//!   E1 = E A / (s t), so that E1 t = E A / s (N/m) as in roadgrip's fibre membrane; the
//!   in-plane transverse and shear moduli E2 = G12 are `transverse_fraction` of the rubber's
//!   Young's modulus (fibre stress only, up to that fraction), Poisson's ratios 0. With NLGEOM
//!   ccx evaluates the anisotropic law as S = C : E (second Piola-Kirchhoff stress of the
//!   Green-Lagrange strain in the reference axes), so along the cord S11 t = E A / s E_ff,
//!   roadgrip's fibre law. Through the thickness (E3, G13, G23) the layer has the rubber's
//!   Young's modulus: those modes are internal to the expanded element.
//! - Inflation: `*DLOAD` Pn on the element faces of the pressure faces (ccx's pressure is a
//!   follower load under NLGEOM, pushing into the element: from the cavity into the rubber).
//! - Road: a rigid plate (one C3D8 under `*RIGID BODY` with a reference node) whose top face
//!   z = z0 is the master of a frictionless node-to-surface `*CONTACT PAIR` with the contact
//!   faces as slave, `PRESSURE-OVERCLOSURE=LINEAR` with the model's penalty (Pa/m): contact
//!   pressure = penalty x penetration, as roadgrip's penalty contact. Step 2 lifts the plate by
//!   a prescribed displacement (first touch), step 3 either frees its height and applies the
//!   wheel load as a force on the reference node (load control) or lifts it further through
//!   the load (displacement control, [`RoadDrive`]).
//!
//! Node `i` of the model is ccx node `i + 1`, solid `e` is element `e + 1`, membranes follow
//! the solids.

use roadgrip_fem::inp;
use roadgrip_fem::shape::{Quad4, Reference};
use roadgrip_fem::solid::tensor::{cross, norm};
use roadgrip_fem::solid::{fibre_direction, surface_basis};
use roadgrip_mechanics::model::{Face, FibreReference, Model, Solid};
use std::collections::HashMap;
use std::fmt::Write;

/// Node set of the contact candidates (printed every increment).
pub const CONTACT_SET: &str = "CONTACT";
/// Node set of the road's reference node (displacement and reaction printed).
pub const ROAD_SET: &str = "ROADREF";

/// The road steps after the inflation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoadLoad {
    /// Upward displacement of the road plane to the first touch (step 2), m.
    pub rise_m: f64,
    /// How step 3 drives the road.
    pub drive: RoadDrive,
}

/// Step 3: load control, or displacement control through the load (the reaction of the
/// road's reference node printed at every increment, to be interpolated at the load).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RoadDrive {
    /// The wheel load, N, as a force on the road's reference node.
    Force(f64),
    /// The final upward displacement of the road plane (from z0), m.
    Height(f64),
}

/// What the deck computes and how the rebar is represented.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeckOptions {
    /// Inflation pressure on the model's pressure faces (step 1), Pa.
    pub pressure_pa: f64,
    /// Road contact and wheel load (steps 2 and 3); inflation only without it.
    pub road: Option<RoadLoad>,
    /// Thickness of the membranes that carry the rebar, m.
    pub membrane_thickness_m: f64,
    /// In-plane transverse and shear moduli of the rebar membranes as a fraction of the
    /// rubber's Young's modulus.
    pub transverse_fraction: f64,
    /// The ccx element of the hexahedra.
    pub hex_element: HexElement,
}

/// The ccx 8-node brick for roadgrip's mean-dilatation hex8. The wedges are C3D6 in both.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HexElement {
    /// Fully integrated (2 x 2 x 2), no volumetric treatment: stiffer than roadgrip's hex8
    /// in bending of nearly incompressible rubber on coarse meshes; the partner of roadgrip's
    /// hex8 with `Volumetric::PerPoint`.
    C3D8,
    /// Incompatible modes (Wilson-Taylor): free of shear locking, softer than roadgrip's
    /// hex8 in bending on coarse meshes.
    C3D8I,
}

impl HexElement {
    pub fn name(self) -> &'static str {
        match self {
            HexElement::C3D8 => "C3D8",
            HexElement::C3D8I => "C3D8I",
        }
    }
}

impl Default for DeckOptions {
    fn default() -> Self {
        DeckOptions {
            pressure_pa: 0.0,
            road: None,
            membrane_thickness_m: 0.5e-3,
            transverse_fraction: 1.0e-4,
            hex_element: HexElement::C3D8I,
        }
    }
}

/// A model that the deck cannot represent.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum DeckError {
    #[error("face {0:?} of the {1} is not a face of any element")]
    UnknownFace(Vec<u32>, &'static str),
    #[error("the model has road steps but no contact definition")]
    NoContact,
    #[error("{0} must be > 0, got {1}")]
    NonPositive(&'static str, f64),
}

/// The deck and the ccx ids the reader needs.
#[derive(Debug, Clone, PartialEq)]
pub struct Deck {
    pub text: String,
    /// ccx id of the road's reference node (when the deck has a road).
    pub road_node: Option<u32>,
}

fn face_key(nodes: &[u32]) -> [u32; 4] {
    let mut k = [u32::MAX; 4];
    k[..nodes.len()].copy_from_slice(nodes);
    k.sort_unstable();
    k
}

/// The (element, Abaqus face number) of each face, matched by its nodes.
pub fn element_faces(
    solids: &[Solid],
    faces: &[Face],
    what: &'static str,
) -> Result<Vec<(u32, u8)>, DeckError> {
    let mut index: HashMap<[u32; 4], (u32, u8)> = HashMap::with_capacity(6 * solids.len());
    for (e, s) in solids.iter().enumerate() {
        let n = if matches!(s, Solid::Hex(_)) { 6 } else { 5 };
        for k in 1..=n {
            let f = s.face(k).expect("valid face number");
            index.insert(face_key(f.nodes()), (e as u32, k));
        }
    }
    faces
        .iter()
        .map(|f| {
            index
                .get(&face_key(f.nodes()))
                .copied()
                .ok_or_else(|| DeckError::UnknownFace(f.nodes().to_vec(), what))
        })
        .collect()
}

/// Cord direction a0 and surface normal n at the centre of a membrane.
fn cord_axes(x0: &[[f64; 3]; 4], reference: &FibreReference, angle: f64) -> ([f64; 3], [f64; 3]) {
    let (g1, g2, p) = surface_basis(x0, &Quad4::eval(&[0.0, 0.0]));
    let a0 = fibre_direction(&g1, &g2, &reference.at(&p), angle);
    let n = cross(&g1, &g2);
    let l = norm(&n);
    (a0, n.map(|c| c / l))
}

/// Newton controls of the load step: ccx's default cut-back after two rising residuals from
/// the 4th iteration stalls the contact step when a few contact nodes switch (the residual
/// hovers at the tolerance, 0.005 of the mean nodal force); here the check starts at the 12th
/// iteration, so that from the 9th ccx's second tolerance (0.02 of the mean nodal force, a
/// few tenths of a newton per node against a 4 kN wheel load) applies, and an increment may
/// take 40 iterations (I0, IR, IP, IC, IL, IG, IS, IA of ccx's TIME INCREMENTATION).
const CONTACT_CONTROLS: &str =
    "*CONTROLS, PARAMETERS=TIME INCREMENTATION\n12, 16, 9, 40, 15, 4, 0, 8\n";

fn boundary(s: &mut String, model: &Model, op_new: bool) {
    s.push_str(if op_new {
        "*BOUNDARY, OP=NEW\n"
    } else {
        "*BOUNDARY\n"
    });
    for &(d, v) in &model.fixed {
        let (n, c) = (d / 3 + 1, d % 3 + 1);
        let _ = writeln!(s, "{n}, {c}, {c}, {v:.12e}");
    }
}

/// Write the deck of `model`; `contact_faces` are the faces that may touch the road (the
/// slave surface), each a face of one of the model's solids.
pub fn write_deck(
    model: &Model,
    contact_faces: &[Face],
    opts: &DeckOptions,
) -> Result<Deck, DeckError> {
    if !(opts.membrane_thickness_m > 0.0 && opts.membrane_thickness_m.is_finite()) {
        return Err(DeckError::NonPositive(
            "membrane_thickness_m",
            opts.membrane_thickness_m,
        ));
    }
    if !(opts.transverse_fraction > 0.0 && opts.transverse_fraction.is_finite()) {
        return Err(DeckError::NonPositive(
            "transverse_fraction",
            opts.transverse_fraction,
        ));
    }
    let pressure = element_faces(&model.solids, &model.pressure_faces, "pressure faces")?;
    let contact = match (opts.road, &model.contact) {
        (Some(_), None) => return Err(DeckError::NoContact),
        (_, c) => c.as_ref(),
    };
    let slave = match contact {
        Some(_) => element_faces(&model.solids, contact_faces, "contact faces")?,
        None => vec![],
    };
    let nn = model.nodes.len() as u32;
    let ns = model.solids.len() as u32;
    let mut s = String::with_capacity(100 * (model.nodes.len() + model.solids.len()));
    let _ = writeln!(
        s,
        "*HEADING\nroadgrip structure: static footprint cross-check; units m, N, Pa\n** written by roadgrip-structure {}",
        env!("CARGO_PKG_VERSION")
    );
    inp::nodes(&mut s, "NALL", 0, &model.nodes);
    for (ty, hex) in [(opts.hex_element.name(), true), ("C3D6", false)] {
        let solids = model.solids.iter().enumerate();
        inp::elements(
            &mut s,
            &format!("TYPE={ty}, ELSET=SOLIDS"),
            solids
                .filter(|(_, sol)| matches!(sol, Solid::Hex(_)) == hex)
                .map(|(e, sol)| (e, sol.nodes())),
        );
    }
    // rubber
    for (m, mat) in model.materials.iter().enumerate() {
        let ids: Vec<u32> = (0..ns)
            .filter(|&e| model.solid_material[e as usize] as usize == m)
            .collect();
        if ids.is_empty() {
            continue;
        }
        inp::element_set(&mut s, &format!("RUBBER{m}"), ids);
        let _ = writeln!(
            s,
            "*SOLID SECTION, ELSET=RUBBER{m}, MATERIAL=RUBBER{m}\n** G = {} Pa, K = {} Pa\n*MATERIAL, NAME=RUBBER{m}\n*HYPERELASTIC, NEO HOOKE\n{:.10e}, {:.10e}",
            mat.g,
            mat.k,
            mat.g / 2.0,
            2.0 / mat.k
        );
    }
    // rebar: one orientation per membrane
    let e_rubber = model
        .materials
        .iter()
        .map(|m| m.youngs())
        .fold(0.0, f64::max);
    let t = opts.membrane_thickness_m;
    for (l, layer) in model.layers.iter().enumerate() {
        if !model.membranes.iter().any(|m| m.layer == l) {
            continue;
        }
        let weak = opts.transverse_fraction * e_rubber;
        let _ = writeln!(
            s,
            "** rebar layer {l}: E A / s = {} N/m carried along the cord only, membrane thickness {t} m\n*MATERIAL, NAME=CORD{l}\n*ELASTIC, TYPE=ENGINEERING CONSTANTS\n{:.10e}, {weak:.10e}, {e_rubber:.10e}, 0, 0, 0, {weak:.10e}, {e_rubber:.10e}\n{e_rubber:.10e}, 0",
            layer.stiffness(),
            layer.stiffness() / t,
        );
    }
    for (k, mb) in model.membranes.iter().enumerate() {
        let e = ns + 1 + k as u32;
        let x0 = mb.nodes.map(|n| model.nodes[n as usize]);
        let (a0, n) = cord_axes(&x0, &model.fibre_reference, mb.angle_rad);
        let b = cross(&n, &a0);
        inp::elements(
            &mut s,
            &format!("TYPE=M3D4, ELSET=M{e}"),
            [(e as usize - 1, &mb.nodes[..])],
        );
        let _ = writeln!(
            s,
            "*ORIENTATION, NAME=O{e}, SYSTEM=RECTANGULAR\n{:.12e}, {:.12e}, {:.12e}, {:.12e}, {:.12e}, {:.12e}\n*MEMBRANE SECTION, ELSET=M{e}, MATERIAL=CORD{}, ORIENTATION=O{e}\n{t:.10e}",
            a0[0],
            a0[1],
            a0[2],
            b[0],
            b[1],
            b[2],
            mb.layer
        );
    }
    // road: a rigid plate below the contact candidates, its top face at z0
    let mut road_node = None;
    if let Some(c) = contact {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for &n in &c.nodes {
            let p = model.nodes[n as usize];
            for i in 0..2 {
                lo[i] = lo[i].min(p[i]);
                hi[i] = hi[i].max(p[i]);
            }
        }
        let pad = 0.25 * (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1e-3);
        let (x0, x1, y0, y1) = (lo[0] - pad, hi[0] + pad, lo[1] - pad, hi[1] + pad);
        let (zt, zb) = (c.road.z0_m(), c.road.z0_m() - pad);
        let corners = [
            [x0, y0, zb],
            [x1, y0, zb],
            [x1, y1, zb],
            [x0, y1, zb],
            [x0, y0, zt],
            [x1, y0, zt],
            [x1, y1, zt],
            [x0, y1, zt],
        ];
        inp::nodes(&mut s, "PLATE", nn as usize, &corners);
        let (rf, rot) = (nn + 9, nn + 10);
        let cx = 0.5 * (x0 + x1);
        let cy = 0.5 * (y0 + y1);
        let _ = writeln!(
            s,
            "*NODE, NSET={ROAD_SET}\n{rf}, {cx:.12e}, {cy:.12e}, {zt:.12e}\n*NODE, NSET=ROADROT\n{rot}, {cx:.12e}, {cy:.12e}, {zt:.12e}"
        );
        let pe = ns + model.membranes.len() as u32 + 1;
        let plate: [u32; 8] = std::array::from_fn(|i| nn + i as u32);
        inp::elements(
            &mut s,
            "TYPE=C3D8, ELSET=PLATE",
            [(pe as usize - 1, &plate[..])],
        );
        let _ = writeln!(
            s,
            "*SOLID SECTION, ELSET=PLATE, MATERIAL=PLATE\n*MATERIAL, NAME=PLATE\n*ELASTIC\n2.0e11, 0.3\n*RIGID BODY, NSET=PLATE, REF NODE={rf}, ROT NODE={rot}"
        );
        inp::node_set(&mut s, CONTACT_SET, c.nodes.iter().copied());
        inp::element_surface(&mut s, "TREAD", slave.iter().copied());
        let _ = writeln!(
            s,
            "*SURFACE, NAME=ROAD, TYPE=ELEMENT\n{pe}, S2\n** frictionless penalty contact: p = {0} Pa/m x penetration\n*SURFACE INTERACTION, NAME=ROADCONTACT\n*SURFACE BEHAVIOR, PRESSURE-OVERCLOSURE=LINEAR\n{0:.10e}\n*CONTACT PAIR, INTERACTION=ROADCONTACT, TYPE=NODE TO SURFACE\nTREAD, ROAD",
            c.penalty_pa_m
        );
        road_node = Some(rf);
    }
    let road_fixed = |s: &mut String, free_height: bool| {
        if let Some(rf) = road_node {
            let c = if free_height { 2 } else { 3 };
            let _ = writeln!(s, "{rf}, 1, {c}\n{}, 1, 3", rf + 1);
        }
    };
    let prints = |s: &mut String| {
        if road_node.is_some() {
            let _ = writeln!(
                s,
                "*NODE PRINT, NSET={CONTACT_SET}\nU\n*NODE PRINT, NSET={ROAD_SET}\nU, RF"
            );
        }
    };
    // step 1: inflation
    s.push_str("*STEP, NLGEOM, INC=1000\n*STATIC\n0.1, 1.0, 1.0e-5, 0.5\n");
    boundary(&mut s, model, false);
    road_fixed(&mut s, false);
    if !pressure.is_empty() && opts.pressure_pa != 0.0 {
        s.push_str("*DLOAD\n");
        for &(e, k) in &pressure {
            let _ = writeln!(s, "{}, P{k}, {:.10e}", e + 1, opts.pressure_pa);
        }
    }
    prints(&mut s);
    s.push_str("*END STEP\n");
    if let (Some(road), Some(rf)) = (opts.road, road_node) {
        // step 2: lift the road to the first touch
        let _ = writeln!(
            s,
            "*STEP, NLGEOM, INC=1000\n*STATIC\n0.5, 1.0, 1.0e-5, 0.5\n*BOUNDARY\n{rf}, 3, 3, {:.12e}",
            road.rise_m
        );
        prints(&mut s);
        s.push_str("*END STEP\n");
        // step 3: load or displacement control
        s.push_str("*STEP, NLGEOM, INC=1000\n*STATIC\n0.05, 1.0, 1.0e-6, 0.2\n");
        s.push_str(CONTACT_CONTROLS);
        match road.drive {
            RoadDrive::Force(f) => {
                boundary(&mut s, model, true);
                road_fixed(&mut s, true);
                let _ = writeln!(s, "*CLOAD\n{rf}, 3, {f:.10e}");
            }
            RoadDrive::Height(h) => {
                let _ = writeln!(s, "*BOUNDARY\n{rf}, 3, 3, {h:.12e}");
            }
        }
        prints(&mut s);
        s.push_str("*CONTACT PRINT\nCSTR\n*END STEP\n");
    }
    Ok(Deck { text: s, road_node })
}

#[cfg(test)]
mod tests {
    use super::*;
    use roadgrip_fem::solid::NeoHooke;
    use roadgrip_mechanics::meshgen::{Grid, Side};

    fn block() -> (Model, Vec<Face>) {
        let g = Grid::block([1, 1, 1], [1.0, 1.0, 1.0]);
        let m = Model::new(
            g.nodes.clone(),
            g.hexes.iter().map(|h| Solid::Hex(*h)).collect(),
            NeoHooke::from_g_nu(1e6, 0.45),
        );
        (m, g.faces(Side::KMin))
    }

    #[test]
    fn test_deck_faces_are_found_by_their_nodes_and_unknown_ones_refused() {
        let (m, faces) = block();
        assert_eq!(
            element_faces(&m.solids, &faces, "contact faces").unwrap(),
            vec![(0, 1)]
        );
        let bad = [Face::Quad([0, 1, 2, 7])];
        let e = element_faces(&m.solids, &bad, "pressure faces").unwrap_err();
        assert!(e.to_string().contains("pressure faces"), "{e}");
    }

    #[test]
    fn test_deck_refuses_road_without_contact_and_bad_membrane_options() {
        let (m, faces) = block();
        let road = DeckOptions {
            road: Some(RoadLoad {
                rise_m: 1e-3,
                drive: RoadDrive::Force(1.0),
            }),
            ..DeckOptions::default()
        };
        assert_eq!(write_deck(&m, &faces, &road), Err(DeckError::NoContact));
        for (t, f) in [(0.0, 1e-4), (1e-3, -1.0), (f64::NAN, 1e-4)] {
            let o = DeckOptions {
                membrane_thickness_m: t,
                transverse_fraction: f,
                ..DeckOptions::default()
            };
            let e = write_deck(&m, &faces, &o).unwrap_err().to_string();
            assert!(e.contains("must be > 0"), "{e}");
        }
        // inflation-only deck of a rubber block: one element, one step
        let d = write_deck(&m, &faces, &DeckOptions::default()).unwrap();
        assert_eq!(d.road_node, None);
        assert_eq!(d.text.matches("*STEP").count(), 1);
        assert!(d.text.contains("*HYPERELASTIC, NEO HOOKE\n5.0000000000e5"));
    }
}
