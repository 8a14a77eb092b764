//! The command line of `tire-mesh` (also `roadgrip tire-mesh`):
//! `tire-mesh --preset NAME [--groove-depth MM] [--segments N] [--contact-arc DEG] --out DIR`,
//! `tire-mesh SPEC.ron --out DIR`, `tire-mesh import MODEL.inp --out DIR [--revolve]`.
//! Writes DIR/tire_mesh.ron, tire2d.vtu, tire3d.vtu, tire2d.inp, tire3d.inp, summary.csv.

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
use roadgrip_state::units::{parse_quantity, Dimension};
use roadgrip_state::{read_document, write_document, Document, InputFile, RunOutcome, StateError};
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Tire specification file (RON, a `roadgrip.tire` spec).
    pub spec: Option<PathBuf>,
    /// Built-in tire: piarc-165r15, astm-e524, astm-e501, passenger-185-60r15.
    #[arg(long)]
    pub preset: Option<String>,
    /// Groove depth of a worn grooved tire (e.g. 7mm; bare numbers are m).
    #[arg(long)]
    pub groove_depth: Option<String>,
    /// Total circumferential segments of the 3D mesh.
    #[arg(long)]
    pub segments: Option<u32>,
    /// Arc around the contact point meshed finely, degrees.
    #[arg(long)]
    pub contact_arc: Option<f64>,
    /// Rubber `material` state (prony-fit output) for the .inp files (neo-Hookean from G_0).
    #[arg(long)]
    pub material: Option<PathBuf>,
    /// Add an inflation-only step at this pressure to the .inp files (e.g. 200kPa).
    #[arg(long)]
    pub inflation: Option<String>,
    /// Output directory.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

#[derive(Debug, Clone, clap::Subcommand)]
pub enum Command {
    /// Read an Abaqus axisymmetric section (CAX4/CAX3) into a tire-mesh state.
    Import {
        /// Abaqus input file.
        model: PathBuf,
        /// Also revolve it into a 3D mesh.
        #[arg(long)]
        revolve: bool,
        #[arg(long, default_value_t = 72)]
        segments: u32,
        #[arg(long, default_value_t = 40.0)]
        contact_arc: f64,
        #[arg(long)]
        material: Option<PathBuf>,
        #[arg(long)]
        out: PathBuf,
    },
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

/// Run the stage; returns the headline results (also written to DIR/summary.csv).
pub fn run(args: &Args) -> Result<Summary, Error> {
    let mut prov = ProvenanceBuilder::new("tire-mesh", env!("CARGO_PKG_VERSION"));
    if let Some(Command::Import {
        model,
        revolve,
        segments,
        contact_arc,
        material,
        out,
    }) = &args.command
    {
        prov.input(InputFile::hash(model)?);
        let mut mesh = import::read_inp(model)?;
        let report = if *revolve {
            prov.parameter("segments", segments)
                .parameter("contact_arc_deg", contact_arc);
            revolve_section(
                &mut mesh,
                RevolveOptions {
                    segments: *segments,
                    contact_arc_deg: *contact_arc,
                    contact_segments: None,
                },
            )?
        } else {
            section_report(&mesh.mesh2d)?
        };
        // Imported sections carry no rubber data: the thesis Table 3.1 / 2.1 default rubber.
        let d = RubberDefaults {
            shear_modulus_pa: 1.17e6,
            poisson: 0.45,
            density_kg_m3: 1200.0,
        };
        let r = rubber(material.as_deref(), &mut prov, &d)?;
        return write_all(&mesh, &report, &r, None, out, &prov);
    }
    let Some(out) = &args.out else {
        return Err(Error::Usage("--out DIR is required".into()));
    };
    let (mut spec, context) = match (&args.preset, &args.spec) {
        (Some(name), None) => {
            let (s, text) = preset(name)?;
            prov.input(InputFile::from_bytes(
                &format!("data/tires/{name}.ron (embedded)"),
                text.as_bytes(),
            ));
            (s, format!("--preset {name}"))
        }
        (None, Some(p)) => {
            let text = std::fs::read_to_string(p).map_err(|source| StateError::Io {
                path: p.clone(),
                action: "read",
                source,
            })?;
            prov.input(InputFile::hash(p)?);
            (parse_spec(p, &text)?, p.display().to_string())
        }
        _ => {
            return Err(Error::Usage(
                "give either --preset NAME or a SPEC.ron file (or `import MODEL.inp`)".into(),
            ))
        }
    };
    if let Some(g) = &args.groove_depth {
        let d = parse_quantity(g, Dimension::Length)?;
        prov.parameter("groove_depth", g);
        spec = spec.worn_to(d, "--groove-depth")?;
    }
    if let Some(n) = args.segments {
        spec.mesh.segments = n;
        prov.parameter("segments", n);
    }
    if let Some(a) = args.contact_arc {
        spec.mesh.contact_arc_deg = a;
        prov.parameter("contact_arc_deg", a);
    }
    spec.validate(&context)?;
    let r = rubber(args.material.as_deref(), &mut prov, &spec.rubber)?;
    let inflation = match &args.inflation {
        Some(p) => {
            prov.parameter("inflation", p);
            let pressure_pa = parse_quantity(p, Dimension::Pressure)?;
            roadgrip_state::operating::check_inflation_pa("--inflation", pressure_pa)
                .map_err(|problem| StateError::invalid("--inflation", p, problem))?;
            Some(Inflation { pressure_pa })
        }
        None => None,
    };
    let (mesh, report) = build(&spec, RevolveOptions::from(&spec.mesh))?;
    write_all(&mesh, &report, &r, inflation, out, &prov)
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
