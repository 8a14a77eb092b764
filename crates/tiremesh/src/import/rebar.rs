//! The rebar of the section: 2-node line elements grouped by the element set of their
//! `*SURFACE SECTION` / `*MEMBRANE SECTION` with the constants of its `*REBAR LAYER`s and
//! materials, and the ordered node sets of roadgrip's own section files with the constants of
//! their [`crate::export_inp::REBAR_TAG`] comments.

use super::deck::Deck;
use super::keywords::Source;
use crate::Error;
use roadgrip_state::tire_mesh::{Mesh2d, RebarLayer, RebarMaterial};

/// A rebar layer described by a [`crate::export_inp::REBAR_TAG`] comment: its constants, the
/// node set holding its nodes in order, and the comment's line.
pub(super) struct TaggedRebar {
    pub layer: RebarLayer,
    pub nset: String,
    pub line: usize,
}

/// The [`crate::export_inp::REBAR_TAG`] comments of `text`.
pub(super) fn tagged_rebar(file: &str, text: &str) -> Result<Vec<TaggedRebar>, Error> {
    let tag = crate::export_inp::REBAR_TAG.to_ascii_uppercase();
    let mut out = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let t = raw.trim();
        if !t.to_ascii_uppercase().starts_with(&tag) {
            continue;
        }
        let err = |message: String| Error::Import {
            file: file.to_string(),
            line: i + 1,
            message,
        };
        let params: Vec<(String, &str)> = t[tag.len()..]
            .split(',')
            .filter_map(|p| p.split_once('='))
            .map(|(k, v)| (k.trim().to_ascii_uppercase(), v.trim()))
            .collect();
        let get = |key: &str| {
            params
                .iter()
                .find(|(k, _)| k == key)
                .map(|p| p.1)
                .ok_or_else(|| err(format!("the rebar layer comment needs {key}=")))
        };
        let num = |key: &str| -> Result<f64, Error> {
            let v = get(key)?;
            v.parse::<f64>()
                .map_err(|_| err(format!("{key}={v} is not a number")))
        };
        out.push(TaggedRebar {
            layer: RebarLayer {
                name: get("NAME")?.to_string(),
                material: RebarMaterial {
                    name: get("MATERIAL")?.to_string(),
                    youngs_modulus_pa: num("E")?,
                    poisson: num("NU")?,
                    density_kg_m3: num("DENSITY")?,
                },
                area_m2: num("AREA")?,
                spacing_m: num("SPACING")?,
                angle_deg: num("ANGLE")?,
            },
            nset: get("NSET")?.to_string(),
            line: i + 1,
        });
    }
    Ok(out)
}

/// The rebar layers of the file; their lines go into `mesh.rebar_lines`. Every rebar line
/// element must belong to a section, and every line must run along host element edges.
pub(super) fn layers(
    src: &Source,
    deck: &Deck,
    tagged: &[TaggedRebar],
    mesh: &mut Mesh2d,
) -> Result<Vec<RebarLayer>, Error> {
    let mut rebar: Vec<RebarLayer> = Vec::new();
    for (elset, layers, no) in &deck.rebar_sections {
        let members: Vec<i64> = deck
            .elset(elset)
            .ok_or_else(|| {
                src.err(
                    *no,
                    format!("rebar section names element set \"{elset}\", which is not defined"),
                )
            })?
            .1
            .clone();
        let mut segs = Vec::new();
        for id in &members {
            let l = deck.lines.iter().find(|l| l.0 == *id).ok_or_else(|| src.err(*no, format!("rebar element set {elset} holds element {id}, which is not a 2-node line element")))?;
            segs.push([l.1[0] as u32, l.1[1] as u32]);
        }
        for (name, area, spacing, mat, angle) in layers {
            let (elastic, density) = deck
                .materials
                .get(&mat.to_ascii_uppercase())
                .cloned()
                .ok_or_else(|| {
                    src.err(
                        *no,
                        format!("rebar layer {name} names material {mat}, which is not defined"),
                    )
                })?;
            let (e, nu) = elastic.ok_or_else(|| {
                src.err(
                    *no,
                    format!("material {mat} of rebar layer {name} has no *ELASTIC"),
                )
            })?;
            if !(*area > 0.0 && *spacing > 0.0 && e > 0.0) {
                return Err(src.err(
                    *no,
                    format!("rebar layer {name} needs area > 0, spacing > 0 and E > 0"),
                ));
            }
            mesh.rebar_lines.push((rebar.len() as u16, segs.clone()));
            rebar.push(RebarLayer {
                name: name.clone(),
                material: RebarMaterial {
                    name: mat.clone(),
                    youngs_modulus_pa: e,
                    poisson: nu,
                    density_kg_m3: density.unwrap_or(0.0),
                },
                area_m2: *area,
                spacing_m: *spacing,
                angle_deg: *angle,
            });
        }
    }
    for t in tagged {
        let ids = &deck
            .nset(&t.nset)
            .ok_or_else(|| {
                src.err(
                    t.line,
                    format!(
                        "rebar layer {} names node set {}, which is not defined",
                        t.layer.name, t.nset
                    ),
                )
            })?
            .1;
        let mut order = Vec::with_capacity(ids.len());
        for id in ids {
            order.push(*deck.node_index.get(id).ok_or_else(|| {
                src.err(
                    t.line,
                    format!(
                        "rebar layer {} names node {id}, which is not defined",
                        t.layer.name
                    ),
                )
            })?);
        }
        if order.len() < 2 {
            return Err(src.err(
                t.line,
                format!(
                    "rebar layer {} needs at least two nodes in {}",
                    t.layer.name, t.nset
                ),
            ));
        }
        mesh.rebar_lines.push((
            rebar.len() as u16,
            order.windows(2).map(|w| [w[0], w[1]]).collect(),
        ));
        rebar.push(t.layer.clone());
    }
    if let Some(l) = deck.lines.iter().find(|l| {
        !deck
            .rebar_sections
            .iter()
            .any(|(e, _, _)| deck.elset(e).is_some_and(|s| s.1.contains(&l.0)))
    }) {
        return Err(src.err(
            l.3,
            format!(
                "rebar line element {} has no *REBAR LAYER section naming area, spacing and angle",
                l.0
            ),
        ));
    }
    crate::checks::check_rebar_hosts(mesh, None).map_err(|e| src.err(0, e.to_string()))?;
    Ok(rebar)
}
