//! What the keywords of the file define, read keyword by keyword: nodes, elements, element and
//! node sets, surfaces, rebar sections and materials, with the file's ids as written.

use super::keywords::{fields, Keyword, Source};
use crate::Error;
use roadgrip_state::tire_mesh::Cell2d;
use std::collections::{BTreeMap, HashMap};

/// A `*SURFACE, TYPE=ELEMENT`: name, (element or set, face) lines, keyword line.
pub(super) type ElementSurface = (String, Vec<(String, u8)>, usize);
/// A rebar layer line: name, area, spacing, material, angle.
pub(super) type RebarLine = (String, f64, f64, String, f64);
/// A material: (E, nu) of *ELASTIC and *DENSITY.
pub(super) type MaterialData = (Option<(f64, f64)>, Option<f64>);
/// A named set of ids.
pub(super) type IdSet = (String, Vec<i64>);

/// The definitions of an input file.
#[derive(Default)]
pub(super) struct Deck {
    /// Node index of each file id.
    pub node_index: HashMap<i64, u32>,
    /// (r, z) per node.
    pub nodes: Vec<[f64; 2]>,
    /// Solid elements: (file id, cell, elset of the *ELEMENT line).
    pub solids: Vec<(i64, Cell2d, Option<String>)>,
    /// 2-node rebar lines: (file id, node indices, elset of the *ELEMENT line, line).
    pub lines: Vec<(i64, [i64; 2], Option<String>, usize)>,
    pub elsets: Vec<IdSet>,
    pub nsets: Vec<IdSet>,
    pub surfaces: Vec<ElementSurface>,
    /// `*SURFACE, TYPE=NODE`: name, node ids or node set names.
    pub node_surfaces: Vec<(String, Vec<String>)>,
    /// `*REBAR LAYER`s: element set of their section, layers, line of the section.
    pub rebar_sections: Vec<(String, Vec<RebarLine>, usize)>,
    /// Materials by upper-case name.
    pub materials: BTreeMap<String, MaterialData>,
    /// The `*MATERIAL` that `*ELASTIC` and `*DENSITY` belong to.
    current_material: Option<String>,
    /// The section (element set, line) that the next `*REBAR LAYER` belongs to.
    pending_section: Option<(String, usize)>,
}

/// Solid, rebar line or rigid element.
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

impl Deck {
    /// Read the keywords in order (a set may only name sets defined before it).
    pub fn read(src: &Source, kws: &[Keyword]) -> Result<Deck, Error> {
        let mut d = Deck::default();
        for kw in kws {
            match kw.name.as_str() {
                "NODE" => d.node(src, kw)?,
                "ELEMENT" => d.element(src, kw)?,
                "ELSET" | "NSET" => d.set(src, kw)?,
                "SURFACE" => d.surface(src, kw)?,
                "SURFACE SECTION" | "MEMBRANE SECTION" => {
                    if let Some(e) = kw.param("ELSET") {
                        d.pending_section = Some((e.to_string(), kw.no));
                    }
                }
                "REBAR LAYER" => d.rebar_layer(src, kw)?,
                "MATERIAL" => d.material(src, kw)?,
                "ELASTIC" | "DENSITY" => d.material_data(src, kw)?,
                "INCLUDE" => {
                    return Err(src.err(
                        kw.no,
                        "*INCLUDE is not supported: merge the included file into one input file"
                            .into(),
                    ));
                }
                _ => {}
            }
        }
        Ok(d)
    }

    /// The element set `name` (any case).
    pub fn elset(&self, name: &str) -> Option<&IdSet> {
        self.elsets
            .iter()
            .find(|(n, _)| n.eq_ignore_ascii_case(name))
    }

    /// The node set `name` (any case).
    pub fn nset(&self, name: &str) -> Option<&IdSet> {
        self.nsets
            .iter()
            .find(|(n, _)| n.eq_ignore_ascii_case(name))
    }

    /// Cell index of each solid's file id; an id defined twice is refused.
    pub fn cell_index(&self, src: &Source) -> Result<HashMap<i64, u32>, Error> {
        let mut cell_index: HashMap<i64, u32> = HashMap::new();
        for (i, (id, _, _)) in self.solids.iter().enumerate() {
            if cell_index.insert(*id, i as u32).is_some() {
                return Err(src.err(0, format!("element {id} is defined twice")));
            }
        }
        Ok(cell_index)
    }

    /// `*NODE`: id, r, z per line (and the NSET= of the keyword).
    fn node(&mut self, src: &Source, kw: &Keyword) -> Result<(), Error> {
        let mut ids = Vec::new();
        for l in &kw.data {
            let f = fields(l);
            if f.len() < 3 {
                return Err(src.err(l.no, "a *NODE line needs id, r, z".into()));
            }
            let id = src.int(l, f[0])?;
            let (r, z) = (src.num(l, f[1])?, src.num(l, f[2])?);
            if !(r.is_finite() && z.is_finite()) {
                return Err(src.err(
                    l.no,
                    format!(
                        "node {id} has the coordinates ({r}, {z}); expected finite numbers r, z"
                    ),
                ));
            }
            if self
                .node_index
                .insert(id, self.nodes.len() as u32)
                .is_some()
            {
                return Err(src.err(l.no, format!("node {id} is defined twice")));
            }
            self.nodes.push([r, z]);
            ids.push(id);
        }
        if let Some(n) = kw.param("NSET") {
            self.nsets.push((n.to_string(), ids));
        }
        Ok(())
    }

    /// `*ELEMENT`: solids, rebar lines and rigid elements (skipped), and the ELSET= of the
    /// keyword.
    fn element(&mut self, src: &Source, kw: &Keyword) -> Result<(), Error> {
        let ty = kw
            .param("TYPE")
            .ok_or_else(|| src.err(kw.no, "*ELEMENT needs TYPE=".into()))?;
        let k = kind(ty).ok_or_else(|| {
            src.err(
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
                return Err(src.err(
                    l.no,
                    format!("element of type {ty} needs {} node ids", need - 1),
                ));
            }
            let id = src.int(l, f[0])?;
            ids.push(id);
            let mut n = Vec::with_capacity(4);
            for s in &f[1..need] {
                let g = src.int(l, s)?;
                if matches!(k, Kind::Rigid) {
                    continue;
                }
                n.push(*self.node_index.get(&g).ok_or_else(|| {
                    src.err(
                        l.no,
                        format!("element {id} names node {g}, which is not defined"),
                    )
                })?);
            }
            match k {
                Kind::Quad => {
                    self.solids
                        .push((id, Cell2d::Quad([n[0], n[1], n[2], n[3]]), elset.clone()))
                }
                Kind::Tri => self
                    .solids
                    .push((id, Cell2d::Tri([n[0], n[1], n[2]]), elset.clone())),
                Kind::Rebar => {
                    self.lines
                        .push((id, [n[0] as i64, n[1] as i64], elset.clone(), l.no))
                }
                Kind::Rigid => {}
            }
        }
        if let Some(e) = elset {
            self.elsets.push((e, ids));
        }
        Ok(())
    }

    /// `*ELSET` or `*NSET`: ids (also GENERATE) and sets defined before; a set named again
    /// grows.
    fn set(&mut self, src: &Source, kw: &Keyword) -> Result<(), Error> {
        let key = kw.name.as_str();
        let name = kw
            .param(key)
            .ok_or_else(|| src.err(kw.no, format!("*{key} needs {key}=")))?
            .to_string();
        let (mut ids, refs) = set_members(src, kw)?;
        let pool = if key == "ELSET" {
            &self.elsets
        } else {
            &self.nsets
        };
        ids.extend(resolve(src, pool, &refs, kw.no)?);
        let target = if key == "ELSET" {
            &mut self.elsets
        } else {
            &mut self.nsets
        };
        match target
            .iter_mut()
            .find(|(n, _)| n.eq_ignore_ascii_case(&name))
        {
            Some(s) => s.1.extend(ids),
            None => target.push((name, ids)),
        }
        Ok(())
    }

    /// `*SURFACE`: TYPE=ELEMENT (`element or set, Sn` lines) or TYPE=NODE (nodes or node
    /// sets).
    fn surface(&mut self, src: &Source, kw: &Keyword) -> Result<(), Error> {
        let name = kw
            .param("NAME")
            .ok_or_else(|| src.err(kw.no, "*SURFACE needs NAME=".into()))?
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
            self.node_surfaces.push((name, refs));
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
                        return Err(src.err(
                            l.no,
                            "a TYPE=ELEMENT surface line needs \"element or set, S1..S4\"".into(),
                        ))
                    }
                }
            }
            self.surfaces.push((name, faces, kw.no));
        } else {
            return Err(src.err(
                kw.no,
                format!("*SURFACE TYPE={ty} is not supported (ELEMENT or NODE)"),
            ));
        }
        Ok(())
    }

    /// `*REBAR LAYER`: name, area, spacing, position, material, angle per line, for the
    /// section before it.
    fn rebar_layer(&mut self, src: &Source, kw: &Keyword) -> Result<(), Error> {
        let Some((elset, no)) = self.pending_section.take() else {
            return Err(src.err(
                kw.no,
                "*REBAR LAYER must follow a *SURFACE SECTION or *MEMBRANE SECTION with ELSET="
                    .into(),
            ));
        };
        let mut layers = Vec::new();
        for l in &kw.data {
            let f = fields(l);
            if f.len() < 6 {
                return Err(src.err(
                    l.no,
                    "a *REBAR LAYER line needs name, area, spacing, position, material, angle"
                        .into(),
                ));
            }
            layers.push((
                f[0].to_string(),
                src.num(l, f[1])?,
                src.num(l, f[2])?,
                f[4].to_string(),
                src.num(l, f[5])?,
            ));
        }
        self.rebar_sections.push((elset, layers, no));
        Ok(())
    }

    /// `*MATERIAL, NAME=`: the material the following data keywords describe.
    fn material(&mut self, src: &Source, kw: &Keyword) -> Result<(), Error> {
        let n = kw
            .param("NAME")
            .ok_or_else(|| src.err(kw.no, "*MATERIAL needs NAME=".into()))?;
        self.current_material = Some(n.to_ascii_uppercase());
        self.materials
            .entry(n.to_ascii_uppercase())
            .or_insert((None, None));
        Ok(())
    }

    /// `*ELASTIC` (E, nu) or `*DENSITY` of the current material.
    fn material_data(&mut self, src: &Source, kw: &Keyword) -> Result<(), Error> {
        if let (Some(m), Some(l)) = (&self.current_material, kw.data.first()) {
            let f = fields(l);
            let e = self.materials.get_mut(m).expect("material entered above");
            if kw.name == "ELASTIC" && f.len() >= 2 {
                e.0 = Some((src.num(l, f[0])?, src.num(l, f[1])?));
            } else if kw.name == "DENSITY" && !f.is_empty() {
                e.1 = Some(src.num(l, f[0])?);
            }
        }
        Ok(())
    }
}

/// The members of a set keyword: ids (GENERATE: first, last, step) and names of other sets.
fn set_members(src: &Source, kw: &Keyword) -> Result<(Vec<i64>, Vec<String>), Error> {
    let mut ids = Vec::new();
    let mut refs = Vec::new();
    for l in &kw.data {
        let fs = fields(l);
        if kw.flag("GENERATE") {
            let a = src.int(l, fs.first().copied().unwrap_or(""))?;
            let b = src.int(l, fs.get(1).copied().unwrap_or(""))?;
            let s = match fs.get(2) {
                Some(s) => src.int(l, s)?,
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

/// The ids of the sets `refs` names, from `sets` (those defined before `line`).
fn resolve(src: &Source, sets: &[IdSet], refs: &[String], line: usize) -> Result<Vec<i64>, Error> {
    let mut out = Vec::new();
    for r in refs {
        let s = sets
            .iter()
            .find(|(n, _)| n.eq_ignore_ascii_case(r))
            .ok_or_else(|| {
                src.err(
                    line,
                    format!("set \"{r}\" is not defined (before this line)"),
                )
            })?;
        out.extend_from_slice(&s.1);
    }
    Ok(out)
}
