//! The [`Case`] resolved: the mesh (read, or built by the mesher from a spec or preset with the
//! case's densities), the rubber, the case numbers checked, the cord moduli and Newton's
//! options.

use super::{Case, TireSource};
use crate::cli::{Error, Mesher};
use roadgrip_fem::solid::NeoHooke;
use roadgrip_mechanics::newton::{Options, Ordering, Tangent};
use roadgrip_mechanics::tire::{layer_kind, TireMaterials};
use roadgrip_state::material::Material;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::tire::TireSpec;
use roadgrip_state::tire_mesh::TireMesh;
use roadgrip_state::{read_document, InputFile, StateError};
use std::path::Path;

/// Rubber of a bare mesh without a material file: g_inf of thesis Table 2.1, nu of Table 3.1.
pub const DEFAULT_RUBBER: (f64, f64) = (1.17e6, 0.45);

/// The inputs resolved: mesh, its spec (if any), rubber, case numbers.
pub(crate) struct Resolved {
    pub mesh: TireMesh,
    pub spec: Option<TireSpec>,
    pub rubber: NeoHooke,
    pub pressure: f64,
    pub temperature: f64,
    pub e_ply: Option<f64>,
    pub e_belt: Option<f64>,
}

/// The text of a file, an error naming it.
fn read_text(p: &Path) -> Result<String, StateError> {
    std::fs::read_to_string(p).map_err(|source| StateError::Io {
        path: p.to_path_buf(),
        action: "read",
        source,
    })
}

/// Check the case `c`, read the mesh or build it with the mesher, choose the rubber (the
/// relaxed modulus g_inf of the material file, else the spec's, which a spec states as its
/// compound's g_inf, else [`DEFAULT_RUBBER`]); the inputs go into `prov`.
pub(crate) fn resolve(
    c: &Case,
    mesher: Option<&dyn Mesher>,
    prov: &mut ProvenanceBuilder,
) -> Result<Resolved, Error> {
    c.check()?;
    let (pressure, temperature) = (c.pressure_pa, c.temperature_c);
    let (e_ply, e_belt) = (c.e_ply_pa, c.e_belt_pa);
    prov.parameter("pressure_pa", pressure)
        .parameter("temperature_c", temperature);
    let need = |what: &str| {
        Error::Mesher(format!(
            "{what} needs the mesher (tire-mesh) to build the mesh, which this entry point does not have: \
             run the tire-static binary, or mesh first (tire-mesh ... --out DIR) and pass --mesh DIR/tire_mesh.ron"
        ))
    };
    let refine = |spec: TireSpec| static_spec(spec, c);
    if let Some(n) = c.segments {
        prov.parameter("segments", n);
    }
    if let Some(h) = c.element_size_m {
        prov.parameter("element_size_m", h);
    }
    if let Some(a) = c.contact_arc_deg {
        prov.parameter("contact_arc_deg", a);
    }
    if let Some(n) = c.contact_segments {
        prov.parameter("contact_segments", n);
    }
    let (mesh, spec) = match &c.tire {
        TireSource::Mesh(p) => {
            if c.segments.is_some()
                || c.element_size_m.is_some()
                || c.contact_arc_deg.is_some()
                || c.contact_segments.is_some()
            {
                return Err(Error::Usage(format!(
                    "{}: a prebuilt mesh keeps its own densities; --segments, --element-size, \
                     --contact-arc-deg and --contact-segments mesh a --tire or --preset",
                    p.display()
                )));
            }
            let doc = read_document::<TireMesh>(p)?;
            prov.input(InputFile::hash(p)?);
            let ctx = p.display().to_string();
            doc.payload.validate(&ctx)?;
            (doc.payload, None)
        }
        TireSource::Preset(name) => {
            let m = mesher.ok_or_else(|| need("--preset"))?;
            let (spec, text) = m.preset(name).map_err(Error::Mesher)?;
            prov.input(InputFile::from_bytes(
                &format!("data/tires/{name}.ron (embedded)"),
                text.as_bytes(),
            ));
            (
                m.mesh(&refine(spec.clone())?).map_err(Error::Mesher)?,
                Some(spec),
            )
        }
        TireSource::Spec(p) => {
            let m = mesher.ok_or_else(|| need("--tire"))?;
            let text = read_text(p)?;
            prov.input(InputFile::hash(p)?);
            let spec = m.parse_spec(p, &text).map_err(Error::Mesher)?;
            (
                m.mesh(&refine(spec.clone())?).map_err(Error::Mesher)?,
                Some(spec),
            )
        }
    };
    let rubber = match (&c.material, &spec) {
        (Some(p), _) => {
            let doc = read_document::<Material>(p)?;
            doc.payload.validate(&p.display().to_string())?;
            prov.input(InputFile::hash(p)?);
            NeoHooke::relaxed(&doc.payload)
        }
        (None, Some(s)) => NeoHooke::from_g_nu(s.rubber.shear_modulus_pa, s.rubber.poisson),
        (None, None) => NeoHooke::from_g_nu(DEFAULT_RUBBER.0, DEFAULT_RUBBER.1),
    };
    Ok(Resolved {
        mesh,
        spec,
        rubber,
        pressure,
        temperature,
        e_ply,
        e_belt,
    })
}

/// The spec with the densities the stage meshes with: its static mesh, then the case's
/// (checked again: they must keep the densities valid).
pub(crate) fn static_spec(mut spec: TireSpec, c: &Case) -> Result<TireSpec, Error> {
    if let Some(m) = spec.static_mesh.take() {
        spec.mesh = m;
    }
    if let Some(n) = c.segments {
        spec.mesh.segments = n;
    }
    if let Some(h) = c.element_size_m {
        if !(h > 0.0 && h < 0.05) {
            return Err(StateError::invalid(
                "--element-size",
                format!("{} mm", (h * 1e6).round() / 1e3),
                "must lie in (0, 50 mm)",
            )
            .into());
        }
        spec.mesh.element_size_m = h;
    }
    if let Some(a) = c.contact_arc_deg {
        spec.mesh.contact_arc_deg = a;
    }
    if c.contact_segments.is_some() {
        spec.mesh.contact_segments = c.contact_segments;
    }
    spec.validate("the tire with the case's mesh densities (--segments, --element-size, --contact-arc-deg, --contact-segments) applied")?;
    Ok(spec)
}

/// The tire's materials with the case's cord moduli.
pub(crate) fn materials(
    mesh: &TireMesh,
    rubber: NeoHooke,
    e_ply: Option<f64>,
    e_belt: Option<f64>,
) -> TireMaterials {
    let mut mats = TireMaterials::from_mesh(mesh, rubber);
    for (i, l) in mesh.rebar.iter().enumerate() {
        match (layer_kind(&l.name), e_ply, e_belt) {
            (Some("ply"), Some(e), _) | (Some("belt"), _, Some(e)) => mats.rebar_youngs_pa[i] = e,
            _ => {}
        }
    }
    mats
}

/// Newton's options of the stage. Tolerance 1e-4 of the force scale: on the PIARC at 4 kN at
/// most about 11 N out of balance, 0.3 % of the wheel load, about 0.05 mm of deflection at its
/// radial stiffness of about 200 N/mm. (The residual floor that stalled the 150 kPa runs was
/// the linear convergence of the stabilised tangent where the tangent is indefinite;
/// `Tangent::Auto` factorises it by LBL^T, docs/performance.md.)
pub(crate) fn options(c: &Case) -> Options {
    Options {
        tolerance: 1e-4,
        ordering: Ordering::Amd,
        tangent: if c.lu {
            Tangent::Unsymmetric
        } else {
            Tangent::Auto
        },
        // keep a factorisation while it still converges (inflation and road contact; the
        // wheel loads by exact Newton: `footprint::run_static`; docs/performance.md)
        reuse_factor: true,
        verbose: !c.quiet,
        ..Options::default()
    }
}
