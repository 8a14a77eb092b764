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

use crate::Error;
use roadgrip_state::tire_mesh::{
    sets, Cell2d, FaceSet, Mesh2d, NodeSet, RebarLayer, RebarMaterial, TireMesh,
};
use std::collections::{BTreeMap, HashMap};
use std::path::Path;

struct Line {
    no: usize,
    text: String,
}

/// A keyword with its parameters (upper-case keys; values as written).
struct Keyword {
    no: usize,
    name: String,
    params: Vec<(String, String)>,
    data: Vec<Line>,
}

impl Keyword {
    fn param(&self, key: &str) -> Option<&str> {
        self.params
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }
    fn flag(&self, key: &str) -> bool {
        self.params.iter().any(|(k, _)| k == key)
    }
}

fn split_keywords(text: &str) -> Vec<Keyword> {
    let mut out: Vec<Keyword> = Vec::new();
    let mut pending: Option<Line> = None;
    for (i, raw) in text.lines().enumerate() {
        let t = raw.trim();
        if t.is_empty() || t.starts_with("**") {
            continue;
        }
        if let Some(kw) = t.strip_prefix('*') {
            pending = None;
            let mut parts = kw.split(',').map(str::trim);
            let name = parts.next().unwrap_or("").to_ascii_uppercase();
            let params = parts
                .filter(|p| !p.is_empty())
                .map(|p| match p.split_once('=') {
                    Some((k, v)) => (k.trim().to_ascii_uppercase(), v.trim().to_string()),
                    None => (p.to_ascii_uppercase(), String::new()),
                })
                .collect();
            out.push(Keyword {
                no: i + 1,
                name,
                params,
                data: Vec::new(),
            });
            continue;
        }
        let line = match pending.take() {
            Some(mut p) => {
                p.text.push_str(t);
                p
            }
            None => Line {
                no: i + 1,
                text: t.to_string(),
            },
        };
        if line.text.ends_with(',') {
            pending = Some(line);
        } else if let Some(k) = out.last_mut() {
            k.data.push(line);
        }
    }
    if let (Some(p), Some(k)) = (pending, out.last_mut()) {
        k.data.push(p);
    }
    out
}

/// A rebar layer described by a [`crate::export_inp::REBAR_TAG`] comment: its constants, the
/// node set holding its nodes in order, and the comment's line.
struct TaggedRebar {
    layer: RebarLayer,
    nset: String,
    line: usize,
}

/// The [`crate::export_inp::REBAR_TAG`] comments of `text`.
fn tagged_rebar(file: &str, text: &str) -> Result<Vec<TaggedRebar>, Error> {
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

/// A `*SURFACE, TYPE=ELEMENT`: name, (element or set, face) lines, keyword line.
type ElementSurface = (String, Vec<(String, u8)>, usize);
/// A rebar layer line: name, area, spacing, material, angle.
type RebarLine = (String, f64, f64, String, f64);
/// A material: (E, nu) of *ELASTIC and *DENSITY.
type MaterialData = (Option<(f64, f64)>, Option<f64>);

fn fields(l: &Line) -> Vec<&str> {
    l.text
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect()
}

enum Kind {
    Quad,
    Tri,
    Rebar,
    Rigid,
}

fn kind(ty: &str) -> Option<Kind> {
    let t = ty.to_ascii_uppercase();
    if t.starts_with("CAX4") || t.starts_with("CGAX4") {
        Some(Kind::Quad)
    } else if t.starts_with("CAX3") || t.starts_with("CGAX3") {
        Some(Kind::Tri)
    } else if ["SFMGA1", "SFMAX1", "MGAX1", "MAX1", "T2D2", "T3D2"].contains(&t.as_str()) {
        Some(Kind::Rebar)
    } else if ["R2D2", "RAX2", "RB2D2"].contains(&t.as_str()) {
        Some(Kind::Rigid)
    } else {
        None
    }
}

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
    let err = |line: usize, message: String| Error::Import {
        file: file.to_string(),
        line,
        message,
    };
    let num = |l: &Line, s: &str| -> Result<f64, Error> {
        s.parse::<f64>()
            .map_err(|_| err(l.no, format!("expected a number, found \"{s}\"")))
    };
    let int = |l: &Line, s: &str| -> Result<i64, Error> {
        s.parse::<i64>()
            .map_err(|_| err(l.no, format!("expected an integer id, found \"{s}\"")))
    };
    let kws = split_keywords(text);
    let mut node_index: HashMap<i64, u32> = HashMap::new();
    let mut nodes: Vec<[f64; 2]> = Vec::new();
    // Solid elements: (file id, cell, elset of the *ELEMENT line, line)
    let mut solids: Vec<(i64, Cell2d, Option<String>)> = Vec::new();
    let mut lines: Vec<(i64, [i64; 2], Option<String>, usize)> = Vec::new();
    let mut elsets: Vec<(String, Vec<i64>)> = Vec::new();
    let mut nsets: Vec<(String, Vec<i64>)> = Vec::new();
    let mut surfaces: Vec<ElementSurface> = Vec::new();
    let mut node_surfaces: Vec<(String, Vec<String>)> = Vec::new();
    let mut rebar_sections: Vec<(String, Vec<RebarLine>, usize)> = Vec::new();
    let mut materials: BTreeMap<String, MaterialData> = BTreeMap::new();
    let mut current_material: Option<String> = None;
    let mut pending_section: Option<(String, usize)> = None;
    fn set_members(
        kw: &Keyword,
        f: &dyn Fn(&Line, &str) -> Result<i64, Error>,
    ) -> Result<(Vec<i64>, Vec<String>), Error> {
        let mut ids = Vec::new();
        let mut refs = Vec::new();
        for l in &kw.data {
            let fs = fields(l);
            if kw.flag("GENERATE") {
                let a = f(l, fs.first().copied().unwrap_or(""))?;
                let b = f(l, fs.get(1).copied().unwrap_or(""))?;
                let s = match fs.get(2) {
                    Some(s) => f(l, s)?,
                    None => 1,
                };
                let mut i = a;
                while i <= b && s > 0 {
                    ids.push(i);
                    i += s;
                }
            } else {
                for x in fs {
                    match x.parse::<i64>() {
                        Ok(i) => ids.push(i),
                        Err(_) => refs.push(x.to_string()),
                    }
                }
            }
        }
        Ok((ids, refs))
    }
    let resolve =
        |sets: &[(String, Vec<i64>)], refs: &[String], line: usize| -> Result<Vec<i64>, Error> {
            let mut out = Vec::new();
            for r in refs {
                let s = sets
                    .iter()
                    .find(|(n, _)| n.eq_ignore_ascii_case(r))
                    .ok_or_else(|| {
                        err(
                            line,
                            format!("set \"{r}\" is not defined (before this line)"),
                        )
                    })?;
                out.extend_from_slice(&s.1);
            }
            Ok(out)
        };
    for kw in &kws {
        match kw.name.as_str() {
            "NODE" => {
                let mut ids = Vec::new();
                for l in &kw.data {
                    let f = fields(l);
                    if f.len() < 3 {
                        return Err(err(l.no, "a *NODE line needs id, r, z".into()));
                    }
                    let id = int(l, f[0])?;
                    let (r, z) = (num(l, f[1])?, num(l, f[2])?);
                    if !(r.is_finite() && z.is_finite()) {
                        return Err(err(
                            l.no,
                            format!("node {id} has the coordinates ({r}, {z}); expected finite numbers r, z"),
                        ));
                    }
                    if node_index.insert(id, nodes.len() as u32).is_some() {
                        return Err(err(l.no, format!("node {id} is defined twice")));
                    }
                    nodes.push([r, z]);
                    ids.push(id);
                }
                if let Some(n) = kw.param("NSET") {
                    nsets.push((n.to_string(), ids));
                }
            }
            "ELEMENT" => {
                let ty = kw
                    .param("TYPE")
                    .ok_or_else(|| err(kw.no, "*ELEMENT needs TYPE=".into()))?;
                let k = kind(ty).ok_or_else(|| {
                    err(
                        kw.no,
                        format!("element type {ty} is not an axisymmetric solid (CAX4, CAX3), a 2-node rebar line (SFMGA1, ...) or a rigid rim element"),
                    )
                })?;
                let elset = kw.param("ELSET").map(str::to_string);
                let mut ids = Vec::new();
                for l in &kw.data {
                    let f = fields(l);
                    let need = match k {
                        Kind::Quad => 5,
                        Kind::Tri => 4,
                        Kind::Rebar | Kind::Rigid => 3,
                    };
                    if f.len() < need {
                        return Err(err(
                            l.no,
                            format!("element of type {ty} needs {} node ids", need - 1),
                        ));
                    }
                    let id = int(l, f[0])?;
                    ids.push(id);
                    let mut n = Vec::with_capacity(4);
                    for s in &f[1..need] {
                        let g = int(l, s)?;
                        if matches!(k, Kind::Rigid) {
                            continue;
                        }
                        n.push(*node_index.get(&g).ok_or_else(|| {
                            err(
                                l.no,
                                format!("element {id} names node {g}, which is not defined"),
                            )
                        })?);
                    }
                    match k {
                        Kind::Quad => {
                            solids.push((id, Cell2d::Quad([n[0], n[1], n[2], n[3]]), elset.clone()))
                        }
                        Kind::Tri => {
                            solids.push((id, Cell2d::Tri([n[0], n[1], n[2]]), elset.clone()))
                        }
                        Kind::Rebar => {
                            lines.push((id, [n[0] as i64, n[1] as i64], elset.clone(), l.no))
                        }
                        Kind::Rigid => {}
                    }
                }
                if let Some(e) = elset {
                    elsets.push((e, ids));
                }
            }
            "ELSET" | "NSET" => {
                let key = kw.name.as_str();
                let name = kw
                    .param(key)
                    .ok_or_else(|| err(kw.no, format!("*{key} needs {key}=")))?
                    .to_string();
                let (mut ids, refs) = set_members(kw, &int)?;
                let pool = if key == "ELSET" { &elsets } else { &nsets };
                ids.extend(resolve(pool, &refs, kw.no)?);
                let target = if key == "ELSET" {
                    &mut elsets
                } else {
                    &mut nsets
                };
                match target
                    .iter_mut()
                    .find(|(n, _)| n.eq_ignore_ascii_case(&name))
                {
                    Some(s) => s.1.extend(ids),
                    None => target.push((name, ids)),
                }
            }
            "SURFACE" => {
                let name = kw
                    .param("NAME")
                    .ok_or_else(|| err(kw.no, "*SURFACE needs NAME=".into()))?
                    .to_string();
                let ty = kw.param("TYPE").unwrap_or("ELEMENT").to_ascii_uppercase();
                if ty == "NODE" {
                    let refs = kw
                        .data
                        .iter()
                        .flat_map(|l| {
                            fields(l)
                                .into_iter()
                                .take(1)
                                .map(str::to_string)
                                .collect::<Vec<_>>()
                        })
                        .collect();
                    node_surfaces.push((name, refs));
                } else if ty == "ELEMENT" {
                    let mut faces = Vec::new();
                    for l in &kw.data {
                        let f = fields(l);
                        let face = f.get(1).and_then(|s| {
                            let s = s.to_ascii_uppercase();
                            s.strip_prefix('S').and_then(|n| n.parse::<u8>().ok())
                        });
                        match (f.first(), face) {
                            (Some(set), Some(face)) if (1..=4).contains(&face) => {
                                faces.push((set.to_string(), face))
                            }
                            _ => {
                                return Err(err(
                                    l.no,
                                    "a TYPE=ELEMENT surface line needs \"element or set, S1..S4\""
                                        .into(),
                                ))
                            }
                        }
                    }
                    surfaces.push((name, faces, kw.no));
                } else {
                    return Err(err(
                        kw.no,
                        format!("*SURFACE TYPE={ty} is not supported (ELEMENT or NODE)"),
                    ));
                }
            }
            "SURFACE SECTION" | "MEMBRANE SECTION" => {
                if let Some(e) = kw.param("ELSET") {
                    pending_section = Some((e.to_string(), kw.no));
                }
            }
            "REBAR LAYER" => {
                let Some((elset, no)) = pending_section.take() else {
                    return Err(err(kw.no, "*REBAR LAYER must follow a *SURFACE SECTION or *MEMBRANE SECTION with ELSET=".into()));
                };
                let mut layers = Vec::new();
                for l in &kw.data {
                    let f = fields(l);
                    if f.len() < 6 {
                        return Err(err(l.no, "a *REBAR LAYER line needs name, area, spacing, position, material, angle".into()));
                    }
                    layers.push((
                        f[0].to_string(),
                        num(l, f[1])?,
                        num(l, f[2])?,
                        f[4].to_string(),
                        num(l, f[5])?,
                    ));
                }
                rebar_sections.push((elset, layers, no));
            }
            "MATERIAL" => {
                let n = kw
                    .param("NAME")
                    .ok_or_else(|| err(kw.no, "*MATERIAL needs NAME=".into()))?;
                current_material = Some(n.to_ascii_uppercase());
                materials
                    .entry(n.to_ascii_uppercase())
                    .or_insert((None, None));
            }
            "ELASTIC" | "DENSITY" => {
                if let (Some(m), Some(l)) = (&current_material, kw.data.first()) {
                    let f = fields(l);
                    let e = materials.get_mut(m).expect("material entered above");
                    if kw.name == "ELASTIC" && f.len() >= 2 {
                        e.0 = Some((num(l, f[0])?, num(l, f[1])?));
                    } else if kw.name == "DENSITY" && !f.is_empty() {
                        e.1 = Some(num(l, f[0])?);
                    }
                }
            }
            "INCLUDE" => {
                return Err(err(
                    kw.no,
                    "*INCLUDE is not supported: merge the included file into one input file".into(),
                ));
            }
            _ => {}
        }
    }
    if solids.is_empty() {
        return Err(err(0, "no CAX4/CAX3 elements found".into()));
    }
    let elset_of = |name: &str| elsets.iter().find(|(n, _)| n.eq_ignore_ascii_case(name));
    let mut cell_index: HashMap<i64, u32> = HashMap::new();
    for (i, (id, _, _)) in solids.iter().enumerate() {
        if cell_index.insert(*id, i as u32).is_some() {
            return Err(err(0, format!("element {id} is defined twice")));
        }
    }

    // Regions.
    let mut used_elsewhere: Vec<String> = surfaces
        .iter()
        .flat_map(|(_, f, _)| f.iter().map(|(s, _)| s.to_ascii_uppercase()))
        .collect();
    used_elsewhere.extend(
        rebar_sections
            .iter()
            .map(|(e, _, _)| e.to_ascii_uppercase()),
    );
    used_elsewhere.extend(
        lines
            .iter()
            .filter_map(|l| l.2.as_ref().map(|s| s.to_ascii_uppercase())),
    );
    let mut regions: Vec<String> = Vec::new();
    let region_id = |name: &str, regions: &mut Vec<String>| -> u16 {
        match regions.iter().position(|r| r == name) {
            Some(i) => i as u16,
            None => {
                regions.push(name.to_string());
                (regions.len() - 1) as u16
            }
        }
    };
    let mut cell_region = vec![u16::MAX; solids.len()];
    for (i, (_, _, e)) in solids.iter().enumerate() {
        if let Some(e) = e {
            cell_region[i] = region_id(e, &mut regions);
        }
    }
    for (name, ids) in &elsets {
        if used_elsewhere.contains(&name.to_ascii_uppercase()) {
            continue;
        }
        for id in ids {
            if let Some(&c) = cell_index.get(id) {
                if cell_region[c as usize] == u16::MAX {
                    cell_region[c as usize] = region_id(name, &mut regions);
                }
            }
        }
    }
    for r in &mut cell_region {
        if *r == u16::MAX {
            *r = region_id("UNASSIGNED", &mut regions);
        }
    }
    let mut mesh = Mesh2d {
        nodes,
        cells: solids.iter().map(|s| s.1).collect(),
        cell_region,
        ..Default::default()
    };
    if let Err(Error::Inverted { what, count, first }) = crate::checks::check_jacobians_2d(&mesh) {
        let ids: Vec<i64> = first.iter().map(|&i| solids[i as usize - 1].0).collect();
        return Err(err(0, format!("{what}: {count} element(s) inverted (node order clockwise in r, z, or r <= 0), Abaqus element ids {ids:?}")));
    }

    // Boundary sets.
    let mut face_sets: Vec<FaceSet> = Vec::new();
    for (name, faces, no) in &surfaces {
        let mut out = Vec::new();
        for (set, f) in faces {
            let members: Vec<i64> = match set.parse::<i64>() {
                Ok(id) => vec![id],
                Err(_) => elset_of(set)
                    .ok_or_else(|| {
                        err(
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
                    err(
                        *no,
                        format!(
                            "surface {name} names element {id}, which is not an axisymmetric solid"
                        ),
                    )
                })?;
                if *f == 4 && matches!(mesh.cells[c as usize], Cell2d::Tri(_)) {
                    return Err(err(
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
    let mut node_sets: Vec<NodeSet> = Vec::new();
    let add_nodes =
        |name: &str, ids: &[i64], line: usize, node_sets: &mut Vec<NodeSet>| -> Result<(), Error> {
            let mut n = Vec::new();
            for id in ids {
                n.push(*node_index.get(id).ok_or_else(|| {
                    err(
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
    let tagged = tagged_rebar(file, text)?;
    for (name, ids) in &nsets {
        if tagged.iter().any(|t| t.nset.eq_ignore_ascii_case(name)) {
            continue;
        }
        add_nodes(name, ids, 0, &mut node_sets)?;
    }
    for (name, refs) in &node_surfaces {
        let mut ids = Vec::new();
        for r in refs {
            match r.parse::<i64>() {
                Ok(i) => ids.push(i),
                Err(_) => ids.extend(
                    nsets
                        .iter()
                        .find(|(n, _)| n.eq_ignore_ascii_case(r))
                        .ok_or_else(|| err(0, format!("node surface {name} names node set \"{r}\", which is not defined")))?
                        .1
                        .iter(),
                ),
            }
        }
        add_nodes(name, &ids, 0, &mut node_sets)?;
    }
    // Standard sets given one way get the other.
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
                    nodes: crate::section::face_set_nodes(&mesh, &fs),
                });
            }
            _ => {}
        }
    }
    mesh.face_sets = face_sets;
    mesh.node_sets = node_sets;

    // Rebar: group 2-node lines by their element set and section.
    let mut rebar: Vec<RebarLayer> = Vec::new();
    for (elset, layers, no) in &rebar_sections {
        let members: Vec<i64> = elset_of(elset)
            .ok_or_else(|| {
                err(
                    *no,
                    format!("rebar section names element set \"{elset}\", which is not defined"),
                )
            })?
            .1
            .clone();
        let mut segs = Vec::new();
        for id in &members {
            let l = lines.iter().find(|l| l.0 == *id).ok_or_else(|| err(*no, format!("rebar element set {elset} holds element {id}, which is not a 2-node line element")))?;
            segs.push([l.1[0] as u32, l.1[1] as u32]);
        }
        for (name, area, spacing, mat, angle) in layers {
            let (elastic, density) = materials
                .get(&mat.to_ascii_uppercase())
                .cloned()
                .ok_or_else(|| {
                    err(
                        *no,
                        format!("rebar layer {name} names material {mat}, which is not defined"),
                    )
                })?;
            let (e, nu) = elastic.ok_or_else(|| {
                err(
                    *no,
                    format!("material {mat} of rebar layer {name} has no *ELASTIC"),
                )
            })?;
            if !(*area > 0.0 && *spacing > 0.0 && e > 0.0) {
                return Err(err(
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
    for t in &tagged {
        let ids = &nsets
            .iter()
            .find(|(n, _)| n.eq_ignore_ascii_case(&t.nset))
            .ok_or_else(|| {
                err(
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
            order.push(*node_index.get(id).ok_or_else(|| {
                err(
                    t.line,
                    format!(
                        "rebar layer {} names node {id}, which is not defined",
                        t.layer.name
                    ),
                )
            })?);
        }
        if order.len() < 2 {
            return Err(err(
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
    if let Some(l) = lines.iter().find(|l| {
        !rebar_sections
            .iter()
            .any(|(e, _, _)| elset_of(e).is_some_and(|s| s.1.contains(&l.0)))
    }) {
        return Err(err(
            l.3,
            format!(
                "rebar line element {} has no *REBAR LAYER section naming area, spacing and angle",
                l.0
            ),
        ));
    }
    crate::checks::check_rebar_hosts(&mesh, None).map_err(|e| err(0, e.to_string()))?;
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
