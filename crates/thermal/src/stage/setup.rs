//! Everything a run needs, read and checked before any solve: the mesh, the operating
//! condition, the properties per region, the heat sources and the boundary conditions.

use super::args::{quantity, temperature};
use super::Args;
use crate::boundary::{self, Coefficients, Environment, DEFAULT_CONTACT_LENGTH_M};
use crate::model::cell_volumes;
use crate::properties::{self, parse_override, MaterialTable};
use crate::{sources, Error};
use roadgrip_state::heat_source::HeatSource;
use roadgrip_state::material::Material;
use roadgrip_state::operating::{Operating, CONTAINED_AIR_RISE_K};
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::tire_mesh::TireMesh;
use roadgrip_state::units::Dimension;
use roadgrip_state::{read_document, InputFile, StateError, StateKind};

/// Everything set up and checked, before any solve.
pub struct Setup {
    pub mesh: TireMesh,
    pub props: Vec<properties::RegionProperties>,
    pub source: HeatSource,
    pub conditions: Vec<boundary::Condition>,
    pub env: Environment,
    pub coefficients: Coefficients,
    pub warnings: Vec<String>,
}

/// Read and check every input (physically impossible values are refused here).
pub fn setup(args: &Args, prov: &mut ProvenanceBuilder) -> Result<Setup, Error> {
    let mesh = read_document::<TireMesh>(&args.mesh)?.payload;
    prov.input(InputFile::hash(&args.mesh)?);
    mesh.validate(&args.mesh.display().to_string())?;
    if mesh.mesh2d.cells.is_empty() {
        return Err(StateError::invalid(
            args.mesh.display().to_string(),
            "mesh2d.cells",
            "is empty; the thermal stage needs the 2D cross-section",
        )
        .into());
    }
    let op: Option<Operating> = match &args.operating {
        Some(p) => {
            prov.input(InputFile::hash(p)?);
            Some(read_document::<Operating>(p)?.payload)
        }
        None => None,
    };
    let ambient = temperature(
        &args.ambient,
        "--ambient",
        op.as_ref().map_or(20.0, |o| o.ambient_c),
    )?;
    let pavement = temperature(
        &args.pavement,
        "--pavement",
        op.as_ref().map_or(25.0, |o| o.pavement_c),
    )?;
    let air = temperature(
        &args.air,
        "--air",
        op.as_ref()
            .map_or(ambient + CONTAINED_AIR_RISE_K, |o| o.contained_air()),
    )?;
    let rim = temperature(&args.rim, "--rim", air)?;
    let speed = quantity(&args.speed, "--speed", Dimension::Speed)?
        .unwrap_or(op.as_ref().map_or(70.0 / 3.6, |o| o.speed_m_s));
    let env = Environment {
        ambient_c: ambient,
        pavement_c: pavement,
        air_c: air,
        rim_c: rim,
        speed_m_s: speed,
    };

    let table = match &args.materials {
        Some(p) => {
            prov.input(InputFile::hash(p)?);
            properties::read_table(p)?
        }
        None => MaterialTable::embedded(),
    };
    let material: Option<Material> = match &args.material {
        Some(p) => {
            prov.input(InputFile::hash(p)?);
            Some(read_document::<Material>(p)?.payload)
        }
        None => None,
    };
    let material_path = args.material.as_ref().map(|p| p.display().to_string());
    let k_over = args
        .k
        .iter()
        .map(|s| parse_override(s, "--k"))
        .collect::<Result<Vec<_>, _>>()?;
    let rc_over = args
        .rho_c
        .iter()
        .map(|s| parse_override(s, "--rho-c"))
        .collect::<Result<Vec<_>, _>>()?;
    let (props, mut warnings) = properties::resolve(
        &mesh,
        &table,
        material.as_ref().zip(material_path.as_deref()),
        &k_over,
        &rc_over,
    )?;

    let volumes = cell_volumes(&mesh)?;
    let source = match (&args.source, &args.region_source) {
        (Some(p), _) => {
            prov.input(InputFile::hash(p)?);
            sources::read(p, &mesh)?
        }
        (None, Some(list)) => {
            let rates = sources::parse_region_rates(list, &mesh)?;
            let s = sources::prescribed(&mesh, &rates, &volumes);
            s.check("--region-source")?;
            s
        }
        (None, None) => {
            return Err(Error::Input(
                "no heat sources: give --source SOURCE.ron (a heat-source state) or --region-source REGION=W_PER_M3,...".into(),
            ))
        }
    };

    let (fraction, note) = match args.contact_fraction {
        Some(f) => (f, "given by --contact-fraction".to_string()),
        None => {
            let len = quantity(&args.contact_length, "--contact-length", Dimension::Length)?
                .unwrap_or(DEFAULT_CONTACT_LENGTH_M);
            if len.is_nan() || len < 0.0 {
                return Err(Error::Input(format!(
                    "--contact-length {len} m must be >= 0"
                )));
            }
            match boundary::contact_fraction_from_length(&mesh, len) {
                Some(f) => (
                    f,
                    format!("contact length {} mm / tread circumference", len * 1e3),
                ),
                None => (0.0, "no tread surface".to_string()),
            }
        }
    };
    let h_over = args
        .h
        .iter()
        .map(|s| parse_override(s, "--h"))
        .collect::<Result<Vec<_>, _>>()?;
    let coefficients = Coefficients::new(
        speed,
        args.emissivity.unwrap_or(boundary::EMISSIVITY_RUBBER),
        fraction,
        note,
        &h_over,
    )?;
    let (conditions, w) = coefficients.conditions(&mesh, &env);
    warnings.extend(w);
    for (name, value) in [
        ("ambient_c", ambient),
        ("pavement_c", pavement),
        ("contained_air_c", air),
        ("rim_c", rim),
        ("speed_m_s", speed),
        ("contact_fraction", fraction),
        ("emissivity", coefficients.emissivity),
    ] {
        prov.parameter(name, value);
    }
    Ok(Setup {
        mesh,
        props,
        source,
        conditions,
        env,
        coefficients,
        warnings,
    })
}
