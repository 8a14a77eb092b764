//! The tire-mesh stage as a typed call: a [`Config`] (SI numbers and paths) and
//! [`run`]`(config, out_dir)`. The command line ([`crate::cli`]) only parses into a `Config`;
//! the chain builds one directly. Writes DIR/tire_mesh.ron, tire2d.vtu, tire3d.vtu,
//! tire2d.inp, tire3d.inp, summary.csv.

use crate::export_inp::{inp_2d, inp_3d, Inflation, Rubber};
use crate::mesh::{build, revolve_section, section_report, MeshReport, RevolveOptions};
use crate::presets::{parse_spec, preset};
use crate::{export_vtu, import, Error};
use roadgrip_state::atomic::{create_dir, write_atomic};
use roadgrip_state::material::Material;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::summary::Summary;
use roadgrip_state::tire::RubberDefaults;
use roadgrip_state::tire_mesh::TireMesh;
use roadgrip_state::{read_document, write_document, Document, InputFile, RunOutcome, StateError};
use std::path::{Path, PathBuf};

/// Which tire.
#[derive(Debug, Clone, PartialEq)]
pub enum Source {
    /// A built-in tire: piarc-165r15, astm-e524, astm-e501, passenger-185-60r15.
    Preset(String),
    /// A tire specification file (RON, a `roadgrip.tire` spec).
    Spec(PathBuf),
    /// An Abaqus axisymmetric section (CAX4/CAX3), revolved into 3D when `revolve` is given.
    Import {
        model: PathBuf,
        revolve: Option<RevolveOptions>,
    },
}

/// One run of the tire-mesh stage. The groove depth, segments, contact arc and inflation step
/// apply to a preset or a specification (an imported section is revolved as its `revolve`
/// says, and refuses them).
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    pub source: Source,
    /// Groove depth of a worn grooved tire, m.
    pub groove_depth_m: Option<f64>,
    /// Total circumferential segments of the 3D mesh.
    pub segments: Option<u32>,
    /// Arc around the contact point meshed finely, degrees.
    pub contact_arc_deg: Option<f64>,
    /// Rubber `material` state for the .inp files (neo-Hookean from G_0).
    pub material: Option<PathBuf>,
    /// An inflation-only step at this pressure in the .inp files, Pa.
    pub inflation_pa: Option<f64>,
}

impl Config {
    /// The mesh of `source` as its specification says.
    pub fn new(source: Source) -> Self {
        Config {
            source,
            groove_depth_m: None,
            segments: None,
            contact_arc_deg: None,
            material: None,
            inflation_pa: None,
        }
    }
}

/// Run the stage into `out`; returns the headline results (also written to out/summary.csv).
pub fn run(cfg: &Config, out: &Path) -> Result<Summary, Error> {
    let mut prov = ProvenanceBuilder::new("tire-mesh", env!("CARGO_PKG_VERSION"));
    let (mut spec, context) = match &cfg.source {
        Source::Import { model, revolve } => {
            if cfg.groove_depth_m.is_some()
                || cfg.segments.is_some()
                || cfg.contact_arc_deg.is_some()
                || cfg.inflation_pa.is_some()
            {
                return Err(Error::Usage(
                    "an imported section has no specification to wear or re-mesh, and its .inp \
                     files get no inflation step: its segments and contact arc are those of its \
                     revolve"
                        .into(),
                ));
            }
            prov.input(InputFile::hash(model)?);
            let mut mesh = import::read_inp(model)?;
            let report = match revolve {
                Some(opts) => {
                    prov.parameter("segments", opts.segments)
                        .parameter("contact_arc_deg", opts.contact_arc_deg);
                    revolve_section(&mut mesh, *opts)?
                }
                None => section_report(&mesh.mesh2d)?,
            };
            // Imported sections carry no rubber data: the thesis Table 3.1 / 2.1 default rubber.
            let d = RubberDefaults {
                shear_modulus_pa: 1.17e6,
                poisson: 0.45,
                density_kg_m3: 1200.0,
            };
            let r = rubber(cfg.material.as_deref(), &mut prov, &d)?;
            return write_all(&mesh, &report, &r, None, out, &prov);
        }
        Source::Preset(name) => {
            let (s, text) = preset(name)?;
            prov.input(InputFile::from_bytes(
                &format!("data/tires/{name}.ron (embedded)"),
                text.as_bytes(),
            ));
            (s, format!("--preset {name}"))
        }
        Source::Spec(p) => {
            let text = std::fs::read_to_string(p).map_err(|source| StateError::Io {
                path: p.clone(),
                action: "read",
                source,
            })?;
            prov.input(InputFile::hash(p)?);
            (parse_spec(p, &text)?, p.display().to_string())
        }
    };
    if let Some(d) = cfg.groove_depth_m {
        prov.parameter("groove_depth_m", d);
        spec = spec.worn_to(d, "--groove-depth")?;
    }
    if let Some(n) = cfg.segments {
        spec.mesh.segments = n;
        prov.parameter("segments", n);
    }
    if let Some(a) = cfg.contact_arc_deg {
        spec.mesh.contact_arc_deg = a;
        prov.parameter("contact_arc_deg", a);
    }
    spec.validate(&context)?;
    let r = rubber(cfg.material.as_deref(), &mut prov, &spec.rubber)?;
    let inflation = match cfg.inflation_pa {
        Some(pressure_pa) => {
            prov.parameter("inflation_pa", pressure_pa);
            roadgrip_state::operating::check_inflation_pa("--inflation", pressure_pa).map_err(
                |problem| StateError::invalid("--inflation", format!("{pressure_pa} Pa"), problem),
            )?;
            Some(Inflation { pressure_pa })
        }
        None => None,
    };
    let (mesh, report) = build(&spec, RevolveOptions::from(&spec.mesh))?;
    write_all(&mesh, &report, &r, inflation, out, &prov)
}

fn rubber(
    material: Option<&Path>,
    prov: &mut ProvenanceBuilder,
    d: &RubberDefaults,
) -> Result<Rubber, Error> {
    match material {
        Some(p) => {
            let doc = read_document::<Material>(p)?;
            doc.payload.validate(&p.display().to_string())?;
            prov.input(InputFile::hash(p)?);
            Ok(Rubber::from_material(&doc.payload))
        }
        None => Ok(Rubber::from_defaults(d)),
    }
}

fn write_all(
    mesh: &TireMesh,
    report: &MeshReport,
    rubber: &Rubber,
    inflation: Option<Inflation>,
    out: &Path,
    prov: &ProvenanceBuilder,
) -> Result<Summary, Error> {
    let _lock = roadgrip_state::lock::OutputLock::acquire(out, "tire-mesh")?;
    create_dir(out)?;
    let doc = Document::new(mesh.clone(), prov.finish(RunOutcome::Completed));
    let ((a, b), (c, d)) = rayon::join(
        || {
            (
                write_document(&out.join("tire_mesh.ron"), &doc),
                export_vtu::write(mesh, out),
            )
        },
        || {
            (
                write_atomic(
                    &out.join("tire2d.inp"),
                    inp_2d(mesh, rubber, inflation).as_bytes(),
                ),
                match inp_3d(mesh, rubber, inflation) {
                    Some(t) => write_atomic(&out.join("tire3d.inp"), t.as_bytes()),
                    None => Ok(()),
                },
            )
        },
    );
    a?;
    b?;
    c?;
    d?;
    let m2 = &mesh.mesh2d;
    let mut s = Summary::new();
    s.text("tire", &mesh.name, "-");
    s.num("nodes_2d", m2.nodes.len() as f64, "-");
    s.num("elements_2d", m2.cells.len() as f64, "-");
    let (n3, e3, mem) = mesh.mesh3d.as_ref().map_or((0, 0, 0), |m| {
        (
            m.nodes.len(),
            m.cells.len(),
            m.rebar_membranes.iter().map(|l| l.1.len()).sum(),
        )
    });
    s.num("nodes_3d", n3 as f64, "-");
    s.num("elements_3d", e3 as f64, "-");
    s.num(
        "rebar_segments_2d",
        m2.rebar_lines.iter().map(|l| l.1.len()).sum::<usize>() as f64,
        "-",
    );
    s.num("rebar_membranes_3d", mem as f64, "-");
    let v = if e3 > 0 {
        report.volume_3d_m3
    } else {
        report.volume_smooth_m3
    };
    s.num("volume_rubber", v, "m^3");
    s.num("volume_faceted_exact", report.volume_faceted_m3, "m^3");
    s.num("volume_revolution_smooth", report.volume_smooth_m3, "m^3");
    s.num("section_area", report.section_area_m2, "m^2");
    s.num("mass_rubber", v * rubber.density_kg_m3, "kg");
    s.num("smallest_segment", report.smallest_segment_deg, "deg");
    s.num("largest_segment", report.largest_segment_deg, "deg");
    s.num(
        "lateral_groove_segments_cut",
        report.lateral_grooves_cut as f64,
        "-",
    );
    s.num("wall_time", prov.elapsed_s(), "s");
    s.write(&out.join("summary.csv"))?;
    Ok(s)
}
