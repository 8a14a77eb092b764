//! The boundary sets of the section: element-face surfaces and node sets as the file gives
//! them, renamed to the standard sets (RIM, CAVITY, TREAD_SURFACE, SIDEWALL_SURFACE, any
//! case) where they are one; a standard set given only by nodes gets the boundary faces whose
//! nodes all lie in it, one given by faces gets its nodes.

use super::deck::Deck;
use super::keywords::Source;
use super::rebar::TaggedRebar;
use crate::Error;
use roadgrip_state::tire_mesh::{sets, Cell2d, FaceSet, Mesh2d, NodeSet};
use std::collections::HashMap;

/// The standard name of a boundary set, if `name` is one (any case).
fn standard(name: &str) -> Option<&'static str> {
    [
        sets::RIM,
        sets::CAVITY,
        sets::TREAD_SURFACE,
        sets::SIDEWALL_SURFACE,
    ]
    .into_iter()
    .find(|s| s.eq_ignore_ascii_case(name))
}

/// The `*SURFACE, TYPE=ELEMENT`s as face sets of `mesh`'s cells.
pub(super) fn face_sets(
    src: &Source,
    deck: &Deck,
    cell_index: &HashMap<i64, u32>,
    mesh: &Mesh2d,
) -> Result<Vec<FaceSet>, Error> {
    let mut face_sets: Vec<FaceSet> = Vec::new();
    for (name, faces, no) in &deck.surfaces {
        let mut out = Vec::new();
        for (set, f) in faces {
            let members: Vec<i64> = match set.parse::<i64>() {
                Ok(id) => vec![id],
                Err(_) => deck
                    .elset(set)
                    .ok_or_else(|| {
                        src.err(
                            *no,
                            format!(
                                "surface {name} names element set \"{set}\", which is not defined"
                            ),
                        )
                    })?
                    .1
                    .clone(),
            };
            for id in members {
                let c = *cell_index.get(&id).ok_or_else(|| {
                    src.err(
                        *no,
                        format!(
                            "surface {name} names element {id}, which is not an axisymmetric solid"
                        ),
                    )
                })?;
                if *f == 4 && matches!(mesh.cells[c as usize], Cell2d::Tri(_)) {
                    return Err(src.err(
                        *no,
                        format!("surface {name}: element {id} is a triangle and has no face S4"),
                    ));
                }
                out.push((c, *f));
            }
        }
        out.sort_unstable();
        out.dedup();
        let name = standard(name)
            .map(str::to_string)
            .unwrap_or_else(|| name.clone());
        face_sets.push(FaceSet { name, faces: out });
    }
    Ok(face_sets)
}

/// The node sets (except those holding a tagged rebar line) and the `*SURFACE, TYPE=NODE`s.
pub(super) fn node_sets(
    src: &Source,
    deck: &Deck,
    tagged: &[TaggedRebar],
) -> Result<Vec<NodeSet>, Error> {
    let mut node_sets: Vec<NodeSet> = Vec::new();
    let add_nodes =
        |name: &str, ids: &[i64], line: usize, node_sets: &mut Vec<NodeSet>| -> Result<(), Error> {
            let mut n = Vec::new();
            for id in ids {
                n.push(*deck.node_index.get(id).ok_or_else(|| {
                    src.err(
                        line,
                        format!("set {name} names node {id}, which is not defined"),
                    )
                })?);
            }
            n.sort_unstable();
            n.dedup();
            let name = standard(name)
                .map(str::to_string)
                .unwrap_or_else(|| name.to_string());
            node_sets.push(NodeSet { name, nodes: n });
            Ok(())
        };
    for (name, ids) in &deck.nsets {
        if tagged.iter().any(|t| t.nset.eq_ignore_ascii_case(name)) {
            continue;
        }
        add_nodes(name, ids, 0, &mut node_sets)?;
    }
    for (name, refs) in &deck.node_surfaces {
        let mut ids = Vec::new();
        for r in refs {
            match r.parse::<i64>() {
                Ok(i) => ids.push(i),
                Err(_) => ids.extend(
                    deck.nset(r)
                        .ok_or_else(|| src.err(0, format!("node surface {name} names node set \"{r}\", which is not defined")))?
                        .1
                        .iter(),
                ),
            }
        }
        add_nodes(name, &ids, 0, &mut node_sets)?;
    }
    Ok(node_sets)
}

/// Give `mesh` its face and node sets, a standard set given one way also the other.
pub(super) fn complete_standard_sets(
    mesh: &mut Mesh2d,
    mut face_sets: Vec<FaceSet>,
    mut node_sets: Vec<NodeSet>,
) {
    let mut boundary: HashMap<(u32, u32), Vec<(u32, u8)>> = HashMap::new();
    for c in 0..mesh.cells.len() as u32 {
        let nf = if matches!(mesh.cells[c as usize], Cell2d::Quad(_)) {
            4
        } else {
            3
        };
        for f in 1..=nf {
            let [a, b] = mesh.edge_nodes(c, f);
            boundary
                .entry((a.min(b), a.max(b)))
                .or_default()
                .push((c, f));
        }
    }
    for name in [
        sets::RIM,
        sets::CAVITY,
        sets::TREAD_SURFACE,
        sets::SIDEWALL_SURFACE,
    ] {
        let has_faces = face_sets.iter().any(|s| s.name == name);
        let node_set = node_sets.iter().find(|s| s.name == name).cloned();
        match (has_faces, node_set) {
            (false, Some(ns)) => {
                let mut faces: Vec<(u32, u8)> = boundary
                    .iter()
                    .filter(|(e, owners)| {
                        owners.len() == 1
                            && ns.nodes.binary_search(&e.0).is_ok()
                            && ns.nodes.binary_search(&e.1).is_ok()
                    })
                    .map(|(_, o)| o[0])
                    .collect();
                faces.sort_unstable();
                face_sets.push(FaceSet {
                    name: name.into(),
                    faces,
                });
            }
            (true, None) => {
                mesh.face_sets = face_sets.clone();
                let fs = mesh.face_set(name).expect("present").faces.clone();
                node_sets.push(NodeSet {
                    name: name.into(),
                    nodes: crate::section::face_set_nodes(mesh, &fs),
                });
            }
            _ => {}
        }
    }
    mesh.face_sets = face_sets;
    mesh.node_sets = node_sets;
}
