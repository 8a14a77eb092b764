//! Abaqus input files that CalculiX `ccx` reads: `*NODE`, `*ELEMENT` (CAX4/CAX3 for the
//! section, C3D8/C3D6 for the 3D tire), `*ELSET` per region, `*NSET` and element-face
//! `*SURFACE` per named set, sections and materials, and optionally an inflation step.
//!
//! Rubber: neo-Hookean `*HYPERELASTIC, NEO HOOKE` with C10 = G/2 and D1 = 2/K, K = 2 G (1 + nu)
//! / (3 (1 - 2 nu)), G being G_0 = g_inf + sum g_k of a `material` state (instantaneous
//! response) or the spec's default rubber. Rebar (3D): 4-node membranes M3D4 on the nodes
//! shared with the host hexahedra, one element set per layer, `*MEMBRANE SECTION` of the
//! smeared cord thickness t = A / spacing (cord area per unit width). CalculiX has no rebar
//! elements: the membrane is isotropic with the cord modulus, so it is as stiff across the
//! cords as along them (an over-estimate, stated in the file); area, spacing and angle are
//! written as comments for a conversion to Abaqus `*REBAR LAYER`. The section file gives the
//! rebar lines as ordered node sets (CalculiX has no axisymmetric membrane), each with a
//! [`REBAR_TAG`] comment line holding the layer's constants, which `tire-mesh import` reads
//! back, so the section file round-trips with its cords.

use roadgrip_fem::inp;
use roadgrip_state::material::Material;
use roadgrip_state::tire::RubberDefaults;
use roadgrip_state::tire_mesh::{Cell2d, Cell3d, FaceSet, NodeSet, RebarLayer, TireMesh};
use std::fmt::Write;

/// The rubber written to the file.
#[derive(Debug, Clone, PartialEq)]
pub struct Rubber {
    pub source: String,
    pub shear_modulus_pa: f64,
    pub bulk_modulus_pa: f64,
    pub density_kg_m3: f64,
}

impl Rubber {
    pub fn from_defaults(d: &RubberDefaults) -> Self {
        let nu = d.poisson;
        Rubber {
            source: "specification default rubber".into(),
            shear_modulus_pa: d.shear_modulus_pa,
            bulk_modulus_pa: 2.0 * d.shear_modulus_pa * (1.0 + nu) / (3.0 * (1.0 - 2.0 * nu)),
            density_kg_m3: d.density_kg_m3,
        }
    }

    /// Instantaneous response G_0 of a Prony material.
    pub fn from_material(m: &Material) -> Self {
        Rubber {
            source: format!("material \"{}\" (G_0 = g_inf + sum g_k)", m.name),
            shear_modulus_pa: m.g0(),
            bulk_modulus_pa: m.bulk_modulus(),
            density_kg_m3: m.density_kg_m3.value,
        }
    }
}

/// An inflation-only step: the rim nodes fixed, `pressure_pa` on the cavity faces.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inflation {
    pub pressure_pa: f64,
}

fn head(s: &mut String, m: &TireMesh, what: &str) {
    let _ = writeln!(
        s,
        "*HEADING\nroadgrip tire-mesh: {} ({what}); units m, N, Pa, kg\n** written by roadgrip-tiremesh {}",
        m.name,
        env!("CARGO_PKG_VERSION")
    );
}

fn node_sets(s: &mut String, sets: &[NodeSet]) {
    for n in sets {
        inp::node_set(s, &n.name, n.nodes.iter().copied());
    }
}

fn surfaces(s: &mut String, sets: &[FaceSet]) {
    for f in sets {
        inp::element_surface(s, &f.name, f.faces.iter().copied());
    }
}

fn region_sets(s: &mut String, m: &TireMesh, region: &[u16]) {
    for (r, name) in m.regions.iter().enumerate() {
        inp::element_set(
            s,
            name,
            region
                .iter()
                .enumerate()
                .filter(|(_, &x)| x as usize == r)
                .map(|(i, _)| i as u32),
        );
    }
}

fn rubber_sections(s: &mut String, m: &TireMesh, region: &[u16], rubber: &Rubber) {
    for (r, name) in m.regions.iter().enumerate() {
        if region.iter().any(|&x| x as usize == r) {
            let _ = writeln!(s, "*SOLID SECTION, ELSET={name}, MATERIAL=RUBBER");
        }
    }
    let _ = writeln!(
        s,
        "** rubber: {}; G = {} Pa, K = {} Pa\n*MATERIAL, NAME=RUBBER\n*HYPERELASTIC, NEO HOOKE\n{:.10e}, {:.10e}\n*DENSITY\n{}",
        rubber.source,
        rubber.shear_modulus_pa,
        rubber.bulk_modulus_pa,
        rubber.shear_modulus_pa / 2.0,
        2.0 / rubber.bulk_modulus_pa,
        rubber.density_kg_m3
    );
}

/// Start of the comment line that describes a rebar layer of the section file:
/// `** ROADGRIP REBAR LAYER, NAME=, NSET=, MATERIAL=, E=, NU=, DENSITY=, AREA=, SPACING=, ANGLE=`
/// (SI; the node set lists the line's nodes in order). A comment to CalculiX and Abaqus.
pub const REBAR_TAG: &str = "** ROADGRIP REBAR LAYER";

fn rebar_tag(s: &mut String, l: &RebarLayer) {
    let r = &l.material;
    let _ = writeln!(
        s,
        "{REBAR_TAG}, NAME={0}, NSET=REBAR_{0}, MATERIAL={1}, E={2}, NU={3}, DENSITY={4}, AREA={5}, SPACING={6}, ANGLE={7}",
        l.name,
        r.name,
        r.youngs_modulus_pa,
        r.poisson,
        r.density_kg_m3,
        l.area_m2,
        l.spacing_m,
        l.angle_deg
    );
}

fn rebar_comment(s: &mut String, l: &RebarLayer) {
    let _ = writeln!(
        s,
        "** rebar {}: {} E = {} Pa, area per bar {} m2, spacing {} m, angle {} deg to the circumference",
        l.name, l.material.name, l.material.youngs_modulus_pa, l.area_m2, l.spacing_m, l.angle_deg
    );
}

fn step(s: &mut String, fixed_dofs: &str, cavity: Option<&FaceSet>, inf: Inflation) {
    let _ = writeln!(
        s,
        "*STEP, NLGEOM, INC=100\n*STATIC\n0.25, 1.0\n*BOUNDARY\nRIM, {fixed_dofs}\n*DLOAD"
    );
    if let Some(c) = cavity {
        for &(e, f) in &c.faces {
            let _ = writeln!(s, "{}, P{}, {}", e + 1, f, inf.pressure_pa);
        }
    }
    let _ = writeln!(
        s,
        "*NODE PRINT, NSET=TREAD_SURFACE\nU\n*NODE FILE\nU\n*END STEP"
    );
}

/// The axisymmetric section (CAX4/CAX3; node coordinates r, z).
pub fn inp_2d(m: &TireMesh, rubber: &Rubber, inflation: Option<Inflation>) -> String {
    let s2 = &m.mesh2d;
    let mut s = String::with_capacity(64 * (s2.nodes.len() + s2.cells.len()));
    head(&mut s, m, "axisymmetric section");
    inp::nodes(&mut s, "NALL", 0, &s2.nodes);
    for (ty, want_quad) in [("CAX4", true), ("CAX3", false)] {
        let cells = s2
            .cells
            .iter()
            .enumerate()
            .filter_map(|(i, c)| match (c, want_quad) {
                (Cell2d::Quad(q), true) => Some((i, &q[..])),
                (Cell2d::Tri(t), false) => Some((i, &t[..])),
                _ => None,
            });
        inp::elements(&mut s, &format!("TYPE={ty}"), cells);
    }
    region_sets(&mut s, m, &s2.cell_region);
    node_sets(&mut s, &s2.node_sets);
    surfaces(&mut s, &s2.face_sets);
    for (layer, segs) in &s2.rebar_lines {
        let l = &m.rebar[*layer as usize];
        rebar_comment(&mut s, l);
        let _ = writeln!(
            s,
            "** rebar line {} as ordered nodes (segments {})",
            l.name,
            segs.len()
        );
        rebar_tag(&mut s, l);
        let mut nodes: Vec<u32> = segs.iter().map(|g| g[0]).collect();
        if let Some(g) = segs.last() {
            nodes.push(g[1]);
        }
        inp::node_set(&mut s, &format!("REBAR_{}", l.name), nodes);
    }
    rubber_sections(&mut s, m, &s2.cell_region, rubber);
    if let Some(inf) = inflation {
        step(&mut s, "1, 2", s2.face_set("CAVITY"), inf);
    }
    s
}

/// The 3D tire (C3D8/C3D6, rebar as M3D4 membranes); `None` without a 3D mesh.
pub fn inp_3d(m: &TireMesh, rubber: &Rubber, inflation: Option<Inflation>) -> Option<String> {
    let s3 = m.mesh3d.as_ref()?;
    let mut s = String::with_capacity(80 * (s3.nodes.len() + s3.cells.len()));
    head(&mut s, m, "3D revolved tire");
    inp::nodes(&mut s, "NALL", 0, &s3.nodes);
    for (ty, want_hex) in [("C3D8", true), ("C3D6", false)] {
        let cells = s3
            .cells
            .iter()
            .enumerate()
            .filter_map(|(i, c)| match (c, want_hex) {
                (Cell3d::Hex(h), true) => Some((i, &h[..])),
                (Cell3d::Wedge(w), false) => Some((i, &w[..])),
                _ => None,
            });
        inp::elements(&mut s, &format!("TYPE={ty}"), cells);
    }
    region_sets(&mut s, m, &s3.cell_region);
    node_sets(&mut s, &s3.node_sets);
    surfaces(&mut s, &s3.face_sets);
    rubber_sections(&mut s, m, &s3.cell_region, rubber);
    let mut next = s3.cells.len();
    s.push_str("** CalculiX has no rebar: each layer is an isotropic membrane of the smeared cord thickness A/spacing with the cord modulus (over-stiff across the cords)\n");
    for (layer, quads) in &s3.rebar_membranes {
        let l = &m.rebar[*layer as usize];
        rebar_comment(&mut s, l);
        let _ = writeln!(s, "*ELEMENT, TYPE=M3D4, ELSET=REBAR_{}", l.name);
        inp::element_lines(
            &mut s,
            quads.iter().enumerate().map(|(k, q)| (next + k, &q[..])),
        );
        next += quads.len();
        let _ = writeln!(
            s,
            "*MEMBRANE SECTION, ELSET=REBAR_{0}, MATERIAL=REBAR_{0}\n{1:.10e}\n*MATERIAL, NAME=REBAR_{0}\n*ELASTIC\n{2:.10e}, {3}\n*DENSITY\n{4}",
            l.name,
            l.area_m2 / l.spacing_m,
            l.material.youngs_modulus_pa,
            l.material.poisson,
            l.material.density_kg_m3
        );
    }
    if let Some(inf) = inflation {
        step(&mut s, "1, 3", s3.face_set("CAVITY"), inf);
    }
    Some(s)
}
