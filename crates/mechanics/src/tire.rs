//! The tire as a structural model: a `tire-mesh` document (its 3D revolved mesh) turned into a
//! [`Model`]: rubber elements, rebar membranes with their cord angles about the circumferential
//! direction, the follower inflation pressure on the cavity faces, the rim (bead nodes fixed:
//! the rim is rigid and held at the axle) and the road contact candidates on the tread.

use crate::model::{tributary_areas, Contact, Face, FibreReference, Membrane, Model, Solid};
use crate::road::Road;
use roadgrip_fem::solid::{FibreLayer, NeoHooke};
use roadgrip_state::footprint::Footprint;
use roadgrip_state::tire_mesh::{sets, Cell3d, TireMesh};
use roadgrip_state::StateError;
use std::collections::{HashMap, HashSet};

/// Contact candidates are the tread nodes within this angle of the road (either side), rad.
const CONTACT_ARC: f64 = 1.0;

/// The tire model and the sets its post-processing needs.
#[derive(Debug, Clone)]
pub struct TireModel {
    pub name: String,
    pub model: Model,
    /// Outer faces (tread and sidewall), outward.
    pub outer_faces: Vec<Face>,
    /// Tread faces that can touch the road.
    pub tread_faces: Vec<Face>,
}

/// Material choices of the tire model.
#[derive(Debug, Clone, PartialEq)]
pub struct TireMaterials {
    pub rubber: NeoHooke,
    /// Young's modulus per rebar layer (same order as `TireMesh::rebar`), Pa.
    pub rebar_youngs_pa: Vec<f64>,
    /// Contact penalty, Pa/m.
    pub penalty_pa_m: f64,
    /// Smoothing of the penalty law around first touch, m (`model::Contact::pressure`).
    pub contact_smoothing_m: f64,
}

impl TireMaterials {
    /// The rebar moduli as the mesh gives them.
    pub fn from_mesh(mesh: &TireMesh, rubber: NeoHooke) -> Self {
        TireMaterials {
            rubber,
            rebar_youngs_pa: mesh
                .rebar
                .iter()
                .map(|l| l.material.youngs_modulus_pa)
                .collect(),
            penalty_pa_m: 5.0e9,
            // 10 um: a quarter of the 40 um a 200 kPa contact penetrates at 5e9 Pa/m
            contact_smoothing_m: 1.0e-5,
        }
    }
}

/// Whether a rebar layer is a carcass ply or a belt, by its name.
pub fn layer_kind(name: &str) -> Option<&'static str> {
    let n = name.to_ascii_lowercase();
    if n.contains("belt") {
        Some("belt")
    } else if n.contains("ply") || n.contains("carcass") {
        Some("ply")
    } else {
        None
    }
}

fn face_key(f: &Face) -> [u32; 4] {
    let mut k = [u32::MAX; 4];
    for (i, &n) in f.nodes().iter().enumerate() {
        k[i] = n;
    }
    k.sort_unstable();
    k
}

/// Faces of the solids that belong to one element only, outward.
pub fn boundary_faces(solids: &[Solid]) -> Vec<Face> {
    let mut count: HashMap<[u32; 4], (usize, Face)> = HashMap::new();
    for s in solids {
        let n = if matches!(s, Solid::Hex(_)) { 6 } else { 5 };
        for k in 1..=n {
            let f = s.face(k).expect("valid face number");
            count.entry(face_key(&f)).or_insert((0, f)).0 += 1;
        }
    }
    let mut out: Vec<Face> = count
        .into_values()
        .filter(|c| c.0 == 1)
        .map(|c| c.1)
        .collect();
    out.sort_unstable_by_key(face_key);
    out
}

impl TireModel {
    /// The model of `mesh` (file `context`) as the static footprint `fp` built it: its rubber
    /// (the footprint's shear and bulk moduli), its cords' moduli and its contact penalty.
    pub fn from_footprint(
        fp: &Footprint,
        mesh: &TireMesh,
        context: &str,
    ) -> Result<Self, StateError> {
        let rubber = NeoHooke {
            g: fp.rubber_shear_modulus_pa,
            k: fp.rubber_bulk_modulus_pa,
        };
        let mut mats = TireMaterials::from_mesh(mesh, rubber);
        mats.rebar_youngs_pa = fp.rebar_youngs_pa.clone();
        mats.penalty_pa_m = fp.contact_penalty_pa_m;
        mats.contact_smoothing_m = fp.contact_smoothing_m;
        Self::build(mesh, &mats, context)
    }

    /// Build the model of `mesh` (which must carry a 3D mesh); `context` names the file.
    pub fn build(mesh: &TireMesh, mats: &TireMaterials, context: &str) -> Result<Self, StateError> {
        let m3 = mesh.mesh3d.as_ref().ok_or_else(|| {
            StateError::invalid(
                context,
                "mesh3d",
                "is missing: the tire must be revolved to 3D (tire-mesh --revolve)",
            )
        })?;
        let n = m3.nodes.len() as u32;
        let mut solids = Vec::with_capacity(m3.cells.len());
        for (i, c) in m3.cells.iter().enumerate() {
            let s = match c {
                Cell3d::Hex(h) => Solid::Hex(*h),
                Cell3d::Wedge(w) => Solid::Wedge(*w),
            };
            if s.nodes().iter().any(|&k| k >= n) {
                return Err(StateError::invalid(
                    context,
                    format!("mesh3d.cells[{i}]"),
                    "names a node that does not exist",
                ));
            }
            solids.push(s);
        }
        if mats.rebar_youngs_pa.len() != mesh.rebar.len() {
            return Err(StateError::invalid(
                context,
                "rebar",
                "one modulus per rebar layer expected",
            ));
        }
        let mut model = Model::new(m3.nodes.clone(), solids, mats.rubber);
        model.fibre_reference = FibreReference::Circumferential;
        model.layers = mesh
            .rebar
            .iter()
            .zip(&mats.rebar_youngs_pa)
            .map(|(l, &e)| FibreLayer {
                youngs_pa: e,
                area_m2: l.area_m2,
                spacing_m: l.spacing_m,
            })
            .collect();
        for (layer, quads) in &m3.rebar_membranes {
            let l = *layer as usize;
            let spec = mesh.rebar.get(l).ok_or_else(|| {
                StateError::invalid(
                    context,
                    "mesh3d.rebar_membranes",
                    format!("names rebar layer {l}, which does not exist"),
                )
            })?;
            for q in quads {
                if q.iter().any(|&k| k >= n) {
                    return Err(StateError::invalid(
                        context,
                        "mesh3d.rebar_membranes",
                        "names a node that does not exist",
                    ));
                }
                model.membranes.push(Membrane {
                    nodes: *q,
                    layer: l,
                    angle_rad: spec.angle_deg.to_radians(),
                });
            }
        }
        // inflation on the cavity faces
        if let Some(fs) = m3.face_set(sets::CAVITY) {
            for &(c, f) in &fs.faces {
                let face = model
                    .solids
                    .get(c as usize)
                    .and_then(|s| s.face(f))
                    .ok_or_else(|| {
                        StateError::invalid(
                            context,
                            "mesh3d.face_sets[CAVITY]",
                            format!("face ({c}, S{f}) does not exist"),
                        )
                    })?;
                model.pressure_faces.push(face);
            }
        }
        let boundary = boundary_faces(&model.solids);
        let node_set = |name: &str| -> Result<HashSet<u32>, StateError> {
            let s = m3.node_set(name).ok_or_else(|| {
                StateError::invalid(context, format!("mesh3d.node_sets[{name}]"), "is missing")
            })?;
            Ok(s.nodes.iter().copied().collect())
        };
        if model.pressure_faces.is_empty() {
            let cav = node_set(sets::CAVITY)?;
            model.pressure_faces = boundary
                .iter()
                .filter(|f| f.nodes().iter().all(|k| cav.contains(k)))
                .copied()
                .collect();
        }
        if model.pressure_faces.is_empty() {
            return Err(StateError::invalid(
                context,
                "mesh3d.face_sets[CAVITY]",
                "has no faces to carry the inflation pressure",
            ));
        }
        let rim = node_set(sets::RIM)?;
        if rim.is_empty() {
            return Err(StateError::invalid(
                context,
                "mesh3d.node_sets[RIM]",
                "is empty: the tire would float",
            ));
        }
        let mut rim: Vec<u32> = rim.into_iter().collect();
        rim.sort_unstable();
        for &r in &rim {
            for c in 0..3 {
                model.fixed.push((3 * r as usize + c, 0.0));
            }
        }
        let tread = node_set(sets::TREAD_SURFACE)?;
        let side = m3
            .node_set(sets::SIDEWALL_SURFACE)
            .map(|s| s.nodes.iter().copied().collect())
            .unwrap_or_else(HashSet::new);
        let outer_faces: Vec<Face> = boundary
            .iter()
            .filter(|f| {
                f.nodes()
                    .iter()
                    .all(|k| tread.contains(k) || side.contains(k))
            })
            .copied()
            .collect();
        let near_road = |k: u32| {
            let p = model.nodes[k as usize];
            let r = (p[0] * p[0] + p[2] * p[2]).sqrt();
            p[2] < 0.0 && (p[0] / r).abs() < CONTACT_ARC.sin()
        };
        let tread_faces: Vec<Face> = boundary
            .iter()
            .filter(|f| {
                f.nodes()
                    .iter()
                    .all(|&k| tread.contains(&k) && near_road(k))
            })
            .copied()
            .collect();
        let mut cand: Vec<u32> = tread_faces
            .iter()
            .flat_map(|f| f.nodes().to_vec())
            .collect();
        cand.sort_unstable();
        cand.dedup();
        if cand.is_empty() {
            return Err(StateError::invalid(
                context,
                "mesh3d.node_sets[TREAD_SURFACE]",
                "has no outer faces facing the road",
            ));
        }
        let areas = tributary_areas(&model.nodes, &tread_faces, &cand);
        let z_low = cand
            .iter()
            .map(|&k| model.nodes[k as usize][2])
            .fold(f64::INFINITY, f64::min);
        model.contact = Some(Contact {
            nodes: cand,
            areas,
            penalty_pa_m: mats.penalty_pa_m,
            smoothing_m: mats.contact_smoothing_m,
            road: Road::Plane { z0_m: z_low - 0.03 },
            friction: None,
        });
        model.dedup_fixed();
        Ok(TireModel {
            name: mesh.name.clone(),
            model,
            outer_faces,
            tread_faces,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::toy::ToyTire;

    fn mats(mesh: &TireMesh) -> TireMaterials {
        TireMaterials::from_mesh(mesh, NeoHooke::from_g_nu(1.0e6, 0.45))
    }

    #[test]
    fn test_toy_tire_model_has_rim_cavity_rebar_and_road() {
        let mesh = ToyTire {
            n_theta: 24,
            ..ToyTire::default()
        }
        .mesh();
        let tm = TireModel::build(&mesh, &mats(&mesh), "toy").unwrap();
        let m = &tm.model;
        assert_eq!(m.solids.len(), mesh.mesh3d.as_ref().unwrap().cells.len());
        assert!(!m.pressure_faces.is_empty() && !m.membranes.is_empty() && !m.fixed.is_empty());
        let c = m.contact.as_ref().unwrap();
        // the road starts below every tread node
        assert!(c
            .nodes
            .iter()
            .all(|&n| m.nodes[n as usize][2] > c.road.z0_m()));
        assert!(c.areas.iter().all(|&a| a > 0.0));
    }

    #[test]
    fn test_tire_mesh_without_3d_mesh_or_rim_is_refused_with_the_field() {
        let mut mesh = ToyTire {
            n_theta: 12,
            ..ToyTire::default()
        }
        .mesh();
        let m = mats(&mesh);
        let mut flat = mesh.clone();
        flat.mesh3d = None;
        let e = TireModel::build(&flat, &m, "t.ron")
            .unwrap_err()
            .to_string();
        assert!(e.contains("t.ron") && e.contains("mesh3d"), "{e}");
        mesh.mesh3d
            .as_mut()
            .unwrap()
            .node_sets
            .retain(|s| s.name != sets::RIM);
        let e = TireModel::build(&mesh, &m, "t.ron")
            .unwrap_err()
            .to_string();
        assert!(e.contains("RIM"), "{e}");
    }
}
