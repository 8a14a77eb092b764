//! Conductivity k (W/(m K)) and volumetric heat capacity rho c (J/(m^3 K)) per mesh region:
//! from the compound table `data/thermal/materials.ron` (sources stated there), the tread rubber
//! from the `material` state when one is given, and command-line overrides last.

use crate::Error;
use roadgrip_state::material::Material;
use roadgrip_state::tire_mesh::TireMesh;
use roadgrip_state::StateError;
use serde::Deserialize;
use std::path::Path;

/// The embedded compound table.
pub const MATERIALS_RON: &str = include_str!("../../../data/thermal/materials.ron");

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Compound {
    pub name: String,
    pub conductivity_w_mk: f64,
    pub density_kg_m3: f64,
    pub specific_heat_j_kgk: f64,
    pub source: String,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialTable {
    pub compounds: Vec<Compound>,
    pub regions: Vec<(String, String)>,
    pub fallback: String,
}

impl MaterialTable {
    /// Parse a table; `context` names the file.
    pub fn parse(context: &str, text: &str) -> Result<Self, Error> {
        let t: MaterialTable = roadgrip_state::parse_ron(Path::new(context), text)?;
        for c in &t.compounds {
            for (field, v) in [
                ("conductivity_w_mk", c.conductivity_w_mk),
                ("density_kg_m3", c.density_kg_m3),
                ("specific_heat_j_kgk", c.specific_heat_j_kgk),
            ] {
                if !(v > 0.0 && v.is_finite()) {
                    return Err(StateError::invalid(
                        context,
                        format!("compounds[{}].{field}", c.name),
                        "must be positive and finite",
                    )
                    .into());
                }
            }
        }
        for (region, compound) in t.regions.iter().chain(std::iter::once(&(
            "fallback".to_string(),
            t.fallback.clone(),
        ))) {
            if t.compound(compound).is_none() {
                return Err(StateError::invalid(
                    context,
                    format!("regions[{region}]"),
                    format!("names compound \"{compound}\" which the table does not define"),
                )
                .into());
            }
        }
        Ok(t)
    }

    /// The embedded default table.
    pub fn embedded() -> Self {
        Self::parse("data/thermal/materials.ron (embedded)", MATERIALS_RON)
            .expect("the embedded material table is valid")
    }

    pub fn compound(&self, name: &str) -> Option<&Compound> {
        self.compounds.iter().find(|c| c.name == name)
    }
}

/// Thermal properties of one region.
#[derive(Debug, Clone, PartialEq)]
pub struct RegionProperties {
    pub region: String,
    /// W/(m K)
    pub k: f64,
    /// J/(m^3 K)
    pub rho_c: f64,
    /// Where the values came from.
    pub source: String,
}

/// A `REGION=VALUE` override from the command line.
#[derive(Debug, Clone, PartialEq)]
pub struct Override {
    pub region: String,
    pub value: f64,
}

/// Parse `REGION=VALUE` (`what` names the option in errors).
pub fn parse_override(text: &str, what: &str) -> Result<Override, Error> {
    let (name, value) = text.split_once('=').ok_or_else(|| {
        Error::Input(format!(
            "{what} \"{text}\": expected NAME=VALUE, for example TREAD=0.25"
        ))
    })?;
    let value: f64 = value.trim().parse().map_err(|_| {
        Error::Input(format!(
            "{what} \"{text}\": \"{value}\" is not a number (SI units)"
        ))
    })?;
    if !value.is_finite() {
        return Err(Error::Input(format!(
            "{what} \"{text}\": the value is not finite"
        )));
    }
    Ok(Override {
        region: name.trim().to_string(),
        value,
    })
}

/// Properties of every region of `mesh` (indexed like `mesh.regions`), and warnings.
///
/// The tread rubber (the `tread` compound) comes from `material` when given. Overrides of `k`
/// and `rho_c` must name regions of the mesh and be positive.
pub fn resolve(
    mesh: &TireMesh,
    table: &MaterialTable,
    material: Option<(&Material, &str)>,
    k_over: &[Override],
    rho_c_over: &[Override],
) -> Result<(Vec<RegionProperties>, Vec<String>), Error> {
    let mut warnings = Vec::new();
    for (o, what, unit) in k_over
        .iter()
        .map(|o| (o, "--k", "W/(m K)"))
        .chain(rho_c_over.iter().map(|o| (o, "--rho-c", "J/(m^3 K)")))
    {
        if mesh.region(&o.region).is_none() {
            return Err(Error::Input(format!(
                "{what} {}={}: the mesh has no region \"{}\" (it has {})",
                o.region,
                o.value,
                o.region,
                mesh.regions.join(", ")
            )));
        }
        if o.value <= 0.0 {
            return Err(Error::Input(format!(
                "{what} {}={}: must be positive ({unit}); a negative or zero value is not physical",
                o.region, o.value
            )));
        }
    }
    let mut out = Vec::with_capacity(mesh.regions.len());
    for region in &mesh.regions {
        let name = match table.regions.iter().find(|(r, _)| r == region) {
            Some((_, c)) => c.clone(),
            None => {
                warnings.push(format!(
                    "region \"{region}\" is not in the thermal material table; it gets the \"{}\" compound (override with --k {region}=... --rho-c {region}=...)",
                    table.fallback
                ));
                table.fallback.clone()
            }
        };
        let c = table
            .compound(&name)
            .expect("checked when the table was read");
        let mut p = RegionProperties {
            region: region.clone(),
            k: c.conductivity_w_mk,
            rho_c: c.density_kg_m3 * c.specific_heat_j_kgk,
            source: format!("compound {name}: {}", c.source),
        };
        if let (Some((m, path)), "tread") = (material, name.as_str()) {
            p.k = m.conductivity_w_mk.value;
            p.rho_c = m.density_kg_m3.value * m.specific_heat_j_kgk.value;
            p.source = format!("tread rubber of {path} ({})", m.name);
        }
        if let Some(o) = k_over.iter().rev().find(|o| &o.region == region) {
            p.k = o.value;
            p.source = format!("{}; k from --k", p.source);
        }
        if let Some(o) = rho_c_over.iter().rev().find(|o| &o.region == region) {
            p.rho_c = o.value;
            p.source = format!("{}; rho c from --rho-c", p.source);
        }
        if !(p.k > 0.0 && p.rho_c > 0.0 && p.k.is_finite() && p.rho_c.is_finite()) {
            return Err(Error::Input(format!(
                "region {region}: conductivity {} W/(m K) and heat capacity {} J/(m^3 K) must be positive",
                p.k, p.rho_c
            )));
        }
        out.push(p);
    }
    Ok((out, warnings))
}

/// Read a compound table file.
pub fn read_table(path: &Path) -> Result<MaterialTable, Error> {
    let text = std::fs::read_to_string(path).map_err(|source| StateError::Io {
        path: path.to_path_buf(),
        action: "read",
        source,
    })?;
    MaterialTable::parse(&path.display().to_string(), &text)
}

#[cfg(test)]
mod tests {
    use super::*;
    use roadgrip_state::tire_mesh::Mesh2d;

    fn mesh(regions: &[&str]) -> TireMesh {
        TireMesh {
            name: "m".into(),
            regions: regions.iter().map(|s| s.to_string()).collect(),
            rebar: vec![],
            mesh2d: Mesh2d::default(),
            mesh3d: None,
        }
    }

    #[test]
    fn embedded_table_covers_the_tire_regions() {
        let t = MaterialTable::embedded();
        let (p, w) = resolve(
            &mesh(&["TREAD", "SIDEWALL", "LINER", "BEAD", "APEX"]),
            &t,
            None,
            &[],
            &[],
        )
        .unwrap();
        assert!(w.is_empty());
        assert_eq!(p[0].k, 0.28);
        assert!((p[3].rho_c - 5173.0 * 564.0).abs() < 1e-6);
    }

    #[test]
    fn test_negative_conductivity_is_refused() {
        let t = MaterialTable::embedded();
        let o = parse_override("TREAD=-0.2", "--k").unwrap();
        let e = resolve(&mesh(&["TREAD"]), &t, None, &[o], &[])
            .unwrap_err()
            .to_string();
        assert!(e.contains("--k") && e.contains("positive"), "{e}");
    }

    #[test]
    fn test_unknown_region_in_override_is_refused() {
        let t = MaterialTable::embedded();
        let o = parse_override("TRED=0.2", "--rho-c").unwrap();
        let e = resolve(&mesh(&["TREAD"]), &t, None, &[], &[o])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("no region \"TRED\"") && e.contains("TREAD"),
            "{e}"
        );
        assert!(parse_override("TREAD", "--k").is_err());
        assert!(parse_override("TREAD=abc", "--k").is_err());
    }

    #[test]
    fn tread_rubber_comes_from_the_material_state() {
        use roadgrip_state::material::{FitReport, Sourced, Wlf};
        let src = |v: f64| Sourced {
            value: v,
            source: "test".into(),
        };
        let m = Material {
            name: "tread".into(),
            g_inf_pa: 1e6,
            terms: vec![],
            wlf: Wlf {
                c1: 8.86,
                c2_k: 101.6,
                t_ref_c: 30.0,
            },
            poisson: src(0.49),
            density_kg_m3: src(1200.0),
            conductivity_w_mk: src(0.31),
            specific_heat_j_kgk: src(1500.0),
            fit: FitReport::default(),
        };
        let t = MaterialTable::embedded();
        let (p, _) = resolve(
            &mesh(&["TREAD", "SHOULDER", "SIDEWALL"]),
            &t,
            Some((&m, "material.ron")),
            &[],
            &[],
        )
        .unwrap();
        // TREAD and SHOULDER use the tread compound, so both take the rubber of the state
        assert_eq!((p[0].k, p[0].rho_c), (0.31, 1.8e6));
        assert_eq!((p[1].k, p[1].rho_c), (0.31, 1.8e6));
        assert!(p[0].source.contains("material.ron"));
        assert_eq!(p[2].k, 0.25);
    }

    #[test]
    fn unknown_mesh_region_takes_the_fallback_with_a_warning() {
        let (p, w) = resolve(&mesh(&["EALL"]), &MaterialTable::embedded(), None, &[], &[]).unwrap();
        assert_eq!(p[0].k, 0.28);
        assert!(w[0].contains("EALL"));
    }

    #[test]
    fn test_material_table_with_an_unknown_field_is_refused_naming_it() {
        let text = MATERIALS_RON.replacen(
            "conductivity_w_mk",
            "conductivity: 1.0, conductivity_w_mk",
            1,
        );
        let Err(e) = MaterialTable::parse("table.ron", &text) else {
            panic!("a table with an unknown field must be refused");
        };
        let e = e.to_string();
        assert!(e.contains("table.ron") && e.contains("conductivity"), "{e}");
        let bom = format!("\u{feff}{MATERIALS_RON}");
        assert!(MaterialTable::parse("bom.ron", &bom).is_ok());
    }
}
