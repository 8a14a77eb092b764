//! Reading a user's 2D axisymmetric tire section from an Abaqus input file into a tire mesh.
//!
//! Understood: `*NODE` (r, z), `*ELEMENT` of types CAX4* / CGAX4* (quads), CAX3* / CGAX3*
//! (triangles), 2-node rebar lines (SFMGA1, SFMAX1, MGAX1, MAX1, T2D2, T3D2) and rigid
//! elements (R2D2, RAX2, RB2D2; skipped: the rim is rigid), `*ELSET` and `*NSET` (also
//! GENERATE and references to other sets), `*SURFACE` of TYPE=ELEMENT (`set or element,
//! Sn` lines) or TYPE=NODE, `*SURFACE SECTION` / `*MEMBRANE SECTION` followed by `*REBAR
//! LAYER` (`name, area, spacing, position, material, angle`), `*MATERIAL` with `*ELASTIC` and
//! `*DENSITY` for the rebar. Keywords and set names are case-insensitive, a data line ending
//! in a comma continues on the next line, `**` lines are comments, other keywords are skipped.
//! The rebar of roadgrip's own section files (`tire2d.inp`: an ordered node set per layer and a
//! [`crate::export_inp::REBAR_TAG`] comment with its constants) is read back as rebar lines.
//!
//! Regions: the ELSET of an element's `*ELEMENT` line, else the first `*ELSET` holding it
//! that no `*SURFACE` or rebar section uses. Boundary sets named RIM, CAVITY, TREAD_SURFACE or
//! SIDEWALL_SURFACE (any case) become the standard sets; a set given only by nodes gets the
//! boundary faces whose nodes all lie in it, a set given by faces gets its nodes.

mod boundary;
mod deck;
mod keywords;
mod rebar;
mod regions;

use crate::Error;
use deck::Deck;
use keywords::{split_keywords, Source};
use roadgrip_state::tire_mesh::{Mesh2d, TireMesh};
use std::path::Path;

/// Read an Abaqus axisymmetric section into a tire mesh (2D only).
pub fn read_inp(path: &Path) -> Result<TireMesh, Error> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::Import {
        file: path.display().to_string(),
        line: 0,
        message: format!("cannot read: {e}"),
    })?;
    parse_inp(&path.display().to_string(), &text)
}

/// Parse the text of an Abaqus input file; `file` names it in errors.
pub fn parse_inp(file: &str, text: &str) -> Result<TireMesh, Error> {
    let src = Source { file };
    let mut deck = Deck::read(&src, &split_keywords(text))?;
    if deck.solids.is_empty() {
        return Err(src.err(0, "no CAX4/CAX3 elements found".into()));
    }
    let cell_index = deck.cell_index(&src)?;
    let (regions, cell_region) = regions::assign(&deck, &cell_index);
    let mut mesh = Mesh2d {
        nodes: std::mem::take(&mut deck.nodes),
        cells: deck.solids.iter().map(|s| s.1).collect(),
        cell_region,
        ..Default::default()
    };
    if let Err(Error::Inverted { what, count, first }) = crate::checks::check_jacobians_2d(&mesh) {
        let ids: Vec<i64> = first
            .iter()
            .map(|&i| deck.solids[i as usize - 1].0)
            .collect();
        return Err(src.err(0, format!("{what}: {count} element(s) inverted (node order clockwise in r, z, or r <= 0), Abaqus element ids {ids:?}")));
    }
    let face_sets = boundary::face_sets(&src, &deck, &cell_index, &mesh)?;
    let tagged = rebar::tagged_rebar(file, text)?;
    let node_sets = boundary::node_sets(&src, &deck, &tagged)?;
    boundary::complete_standard_sets(&mut mesh, face_sets, node_sets);
    let rebar = rebar::layers(&src, &deck, &tagged, &mut mesh)?;
    let name = Path::new(file)
        .file_stem()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_else(|| "imported".into());
    let tm = TireMesh {
        name,
        regions,
        rebar,
        mesh2d: mesh,
        mesh3d: None,
    };
    tm.validate(file)?;
    Ok(tm)
}
