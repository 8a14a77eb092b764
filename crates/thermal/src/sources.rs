//! Heat sources of the cross-section: a `heat-source` state from the dissipation stage, or one
//! built from prescribed per-region rates (`--region-source TREAD=50000,...`, W/m^3), which the
//! file and the summary then call `prescribed`.

use crate::Error;
use roadgrip_state::heat_source::{HeatSource, SourceOrigin};
use roadgrip_state::tire_mesh::{Cell2d, TireMesh};
use roadgrip_state::{read_document, StateError};
use std::path::Path;

/// Parse `REGION=W_PER_M3,REGION=W_PER_M3,...` (W/m^3; a region given twice keeps its last
/// rate); the regions and rates are checked against the mesh by [`check_region_rates`].
pub fn parse_region_rates(text: &str) -> Result<Vec<(String, f64)>, Error> {
    let mut out: Vec<(String, f64)> = Vec::new();
    for item in text.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let (name, value) = item.split_once('=').ok_or_else(|| {
            Error::Input(format!(
                "--region-source \"{item}\": expected REGION=W_PER_M3, for example TREAD=50000"
            ))
        })?;
        let name = name.trim();
        let value: f64 = value.trim().parse().map_err(|_| {
            Error::Input(format!(
                "--region-source \"{item}\": \"{value}\" is not a number (W/m^3)"
            ))
        })?;
        out.retain(|(n, _)| n != name);
        out.push((name.to_string(), value));
    }
    Ok(out)
}

/// Check per-region rates (W/m^3) against `mesh`: at least one, each region once and in the
/// mesh, every rate finite and >= 0 (dissipation does not cool).
pub fn check_region_rates(rates: &[(String, f64)], mesh: &TireMesh) -> Result<(), Error> {
    if rates.is_empty() {
        return Err(Error::Input(
            "--region-source: no REGION=W_PER_M3 entries given".into(),
        ));
    }
    for (i, (name, value)) in rates.iter().enumerate() {
        if rates[..i].iter().any(|(n, _)| n == name) {
            return Err(Error::Input(format!(
                "--region-source {name}: the region is given twice"
            )));
        }
        if mesh.region(name).is_none() {
            return Err(Error::Input(format!(
                "--region-source {name}: the mesh has no region \"{name}\" (it has {})",
                mesh.regions.join(", ")
            )));
        }
        if !(*value >= 0.0 && value.is_finite()) {
            return Err(Error::Input(format!(
                "--region-source {name}={value}: a dissipation rate must be finite and >= 0 W/m^3"
            )));
        }
    }
    Ok(())
}

/// A heat-source state from per-region rates; `volumes` are the cells' volumes of
/// revolution (m^3).
pub fn prescribed(mesh: &TireMesh, rates: &[(String, f64)], volumes: &[f64]) -> HeatSource {
    let mut per_region = vec![0.0; mesh.regions.len()];
    for (name, q) in rates {
        if let Some(i) = mesh.region(name) {
            per_region[i as usize] = *q;
        }
    }
    let volumetric: Vec<f64> = mesh
        .mesh2d
        .cell_region
        .iter()
        .map(|&r| per_region[r as usize])
        .collect();
    let total = volumetric.iter().zip(volumes).map(|(q, v)| q * v).sum();
    HeatSource {
        mesh_name: mesh.name.clone(),
        volumetric_w_m3: volumetric,
        surface_flux: vec![],
        total_volumetric_w: total,
        total_surface_w: 0.0,
        origin: SourceOrigin::Prescribed {
            region_rates_w_m3: rates.to_vec(),
        },
    }
}

/// Share of the rolling loss per group of regions used by `roadgrip run` until the
/// dissipation stage exists: a representative split of a passenger tire's rolling loss (most of
/// it in the tread rubber, then the belt package, sidewall and bead area), not a result of this
/// program. Within a group the rate (W/m^3) is uniform; groups the mesh lacks give their share
/// to the others in proportion.
pub const ROLLING_LOSS_SPLIT: [(&[&str], f64); 6] = [
    (&["TREAD", "SHOULDER"], 0.55),
    (&["BELT", "BELT_EDGE"], 0.15),
    (&["SIDEWALL"], 0.12),
    (&["APEX"], 0.08),
    (&["BEAD"], 0.05),
    (&["LINER"], 0.05),
];

/// Rolling-resistance coefficient used for the prescribed chain sources (a typical passenger
/// tire value, 0.008-0.012).
pub const ROLLING_RESISTANCE_COEFFICIENT: f64 = 0.010;

/// Per-region rates (W/m^3) that dissipate `power_w` split as [`ROLLING_LOSS_SPLIT`]; a mesh
/// with none of those regions gets the power spread uniformly over its volume.
pub fn rolling_loss_rates(mesh: &TireMesh, volumes: &[f64], power_w: f64) -> Vec<(String, f64)> {
    let mut region_volume = vec![0.0; mesh.regions.len()];
    for (&r, v) in mesh.mesh2d.cell_region.iter().zip(volumes) {
        region_volume[r as usize] += v;
    }
    let groups: Vec<(Vec<usize>, f64, f64)> = ROLLING_LOSS_SPLIT
        .iter()
        .map(|(names, share)| {
            let ids: Vec<usize> = names
                .iter()
                .filter_map(|n| mesh.region(n).map(|i| i as usize))
                .filter(|&i| region_volume[i] > 0.0)
                .collect();
            let v = ids.iter().map(|&i| region_volume[i]).sum();
            (ids, *share, v)
        })
        .filter(|g| g.2 > 0.0)
        .collect();
    let share_sum: f64 = groups.iter().map(|g| g.1).sum();
    if groups.is_empty() {
        let total: f64 = region_volume.iter().sum();
        return mesh
            .regions
            .iter()
            .map(|r| (r.clone(), power_w / total))
            .collect();
    }
    groups
        .iter()
        .flat_map(|(ids, share, v)| {
            ids.iter()
                .map(move |&i| (mesh.regions[i].clone(), power_w * share / share_sum / v))
        })
        .collect()
}

/// Read a heat-source state and check that it fits the mesh.
pub fn read(path: &Path, mesh: &TireMesh) -> Result<HeatSource, Error> {
    let doc = read_document::<HeatSource>(path)?;
    let ctx = path.display().to_string();
    let cells = &mesh.mesh2d.cells;
    doc.payload
        .validate(&ctx, cells.len(), |c| match cells[c] {
            Cell2d::Quad(_) => 4,
            Cell2d::Tri(_) => 3,
        })?;
    if let Some(i) = doc.payload.volumetric_w_m3.iter().position(|&q| q < 0.0) {
        return Err(StateError::invalid(
            &ctx,
            format!("volumetric_w_m3[{i}]"),
            "is negative; a dissipation rate is >= 0 W/m^3",
        )
        .into());
    }
    Ok(doc.payload)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::cell_volumes;
    use crate::sample::tire_section;

    #[test]
    fn rolling_loss_split_dissipates_the_power_and_renormalises_missing_groups() {
        // the sample section has TREAD, SIDEWALL, BEAD, LINER (no shoulder, belt, apex)
        let mesh = tire_section(40, 4);
        let v = cell_volumes(&mesh).unwrap();
        let rates = rolling_loss_rates(&mesh, &v, 500.0);
        let src = prescribed(&mesh, &rates, &v);
        assert!((src.total_volumetric_w - 500.0).abs() < 1e-9);
        let tread_w: f64 = (0..v.len())
            .filter(|&c| mesh.mesh2d.cell_region[c] == 0)
            .map(|c| src.volumetric_w_m3[c] * v[c])
            .sum();
        // 0.55 of the 0.77 present
        assert!((tread_w - 500.0 * 0.55 / 0.77).abs() < 1e-9, "{tread_w}");
        assert_eq!(src.origin.label(), "prescribed");
    }

    #[test]
    fn test_region_source_list_is_checked() {
        let mesh = tire_section(10, 2);
        let read = |text: &str| {
            parse_region_rates(text).and_then(|r| check_region_rates(&r, &mesh).map(|_| r))
        };
        assert_eq!(
            read("TREAD=5e4, SIDEWALL=100").unwrap(),
            vec![("TREAD".to_string(), 5e4), ("SIDEWALL".to_string(), 100.0)]
        );
        for bad in ["TREAD", "TREAD=x", "NOPE=1", "TREAD=-1", ""] {
            assert!(read(bad).is_err(), "{bad}");
        }
    }
}
