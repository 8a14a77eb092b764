//! Everything a run needs, read and checked before any solve: the mesh, the operating
//! condition, the properties per region, the heat sources and the boundary conditions.

use super::{Config, Sources};
use crate::boundary::{self, Coefficients, Environment, DEFAULT_CONTACT_LENGTH_M};
use crate::model::cell_volumes;
use crate::properties::{self, MaterialTable};
use crate::{sources, Error, ABSOLUTE_ZERO_C};
use roadgrip_state::heat_source::HeatSource;
use roadgrip_state::material::Material;
use roadgrip_state::operating::{Operating, CONTAINED_AIR_RISE_K};
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::tire_mesh::TireMesh;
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
pub fn setup(cfg: &Config, prov: &mut ProvenanceBuilder) -> Result<Setup, Error> {
    let mesh = read_document::<TireMesh>(&cfg.mesh)?.payload;
    prov.input(InputFile::hash(&cfg.mesh)?);
    mesh.validate(&cfg.mesh.display().to_string())?;
    if mesh.mesh2d.cells.is_empty() {
        return Err(StateError::invalid(
            cfg.mesh.display().to_string(),
            "mesh2d.cells",
            "is empty; the thermal stage needs the 2D cross-section",
        )
        .into());
    }
    let op: Option<Operating> = match &cfg.operating {
        Some(p) => {
            prov.input(InputFile::hash(p)?);
            Some(read_document::<Operating>(p)?.payload)
        }
        None => None,
    };
    let given = |v: Option<f64>, what: &str, default: f64| match v {
        Some(t) => checked_temperature(t, what),
        None => Ok(default),
    };
    let ambient = given(
        cfg.ambient_c,
        "ambient temperature",
        op.as_ref().map_or(20.0, |o| o.ambient_c),
    )?;
    let pavement = given(
        cfg.pavement_c,
        "pavement temperature",
        op.as_ref().map_or(25.0, |o| o.pavement_c),
    )?;
    let air = given(
        cfg.air_c,
        "contained-air temperature",
        op.as_ref()
            .map_or(ambient + CONTAINED_AIR_RISE_K, |o| o.contained_air()),
    )?;
    let rim = given(cfg.rim_c, "rim temperature", air)?;
    let speed = cfg
        .speed_m_s
        .unwrap_or(op.as_ref().map_or(70.0 / 3.6, |o| o.speed_m_s));
    let env = Environment {
        ambient_c: ambient,
        pavement_c: pavement,
        air_c: air,
        rim_c: rim,
        speed_m_s: speed,
    };

    let table = match &cfg.materials {
        Some(p) => {
            prov.input(InputFile::hash(p)?);
            properties::read_table(p)?
        }
        None => MaterialTable::embedded(),
    };
    let material: Option<Material> = match &cfg.material {
        Some(p) => {
            prov.input(InputFile::hash(p)?);
            Some(read_document::<Material>(p)?.payload)
        }
        None => None,
    };
    let material_path = cfg.material.as_ref().map(|p| p.display().to_string());
    for (list, what) in [(&cfg.k, "--k"), (&cfg.rho_c, "--rho-c"), (&cfg.h, "--h")] {
        if let Some(o) = list.iter().find(|o| !o.value.is_finite()) {
            return Err(Error::Input(format!(
                "{what} {}={}: the value is not finite",
                o.region, o.value
            )));
        }
    }
    let (props, mut warnings) = properties::resolve(
        &mesh,
        &table,
        material.as_ref().zip(material_path.as_deref()),
        &cfg.k,
        &cfg.rho_c,
    )?;

    let volumes = cell_volumes(&mesh)?;
    let source = match &cfg.sources {
        Sources::File(p) => {
            prov.input(InputFile::hash(p)?);
            sources::read(p, &mesh)?
        }
        Sources::Regions(rates) => {
            sources::check_region_rates(rates, &mesh)?;
            let s = sources::prescribed(&mesh, rates, &volumes);
            s.check("--region-source")?;
            s
        }
    };

    let (fraction, note) = match cfg.contact_fraction {
        Some(f) => (f, "given by --contact-fraction".to_string()),
        None => {
            let len = cfg.contact_length_m.unwrap_or(DEFAULT_CONTACT_LENGTH_M);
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
    let coefficients = Coefficients::new(
        speed,
        cfg.emissivity.unwrap_or(boundary::EMISSIVITY_RUBBER),
        fraction,
        note,
        &cfg.h,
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

/// `t_c` (C) if it lies above absolute zero; errors name `what`.
pub(crate) fn checked_temperature(t_c: f64, what: &str) -> Result<f64, Error> {
    if !(t_c > ABSOLUTE_ZERO_C && t_c.is_finite()) {
        return Err(Error::Input(format!(
            "{what} {t_c} C is below absolute zero (-273.15 C)"
        )));
    }
    Ok(t_c)
}
