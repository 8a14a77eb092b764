//! CalculiX (ccx) input decks of the same thermal problem, for an independent cross-check:
//! DCAX4/DCAX3 heat-transfer elements on the same nodes, one material per region
//! (*CONDUCTIVITY, *DENSITY = 1 and *SPECIFIC HEAT = rho c), *DFLUX BF for the volumetric
//! sources and `S<n>` for surface fluxes, `*FILM F<n>` and `*RADIATE R<n>` on the boundary faces,
//! with *PHYSICAL CONSTANTS in degC. [`run`] runs `ccx` and reads the nodal temperatures
//! (NT) of the last increment from the .dat file. Numbers are written with 13 significant
//! digits (ccx reads at most 20 characters per field).

use crate::boundary::Condition;
use crate::properties::RegionProperties;
use crate::Error;
use roadgrip_fem::axisym::STEFAN_BOLTZMANN;
use roadgrip_fem::inp;
use roadgrip_state::atomic::create_dir;
use roadgrip_state::heat_source::HeatSource;
use roadgrip_state::tire_mesh::{Cell2d, TireMesh};
use std::fmt::Write;
use std::path::Path;
use std::time::Instant;

/// The analysis of the deck.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CcxAnalysis {
    Steady,
    /// Fixed increments `dt_s` up to `until_s` (backward Euler in ccx); with `stop_at_s`, a
    /// second step from there on with the sources removed (`*DFLUX, OP=NEW`).
    Transient {
        dt_s: f64,
        until_s: f64,
        stop_at_s: Option<f64>,
    },
}

/// Write the deck text. Node and element numbers are the 0-based indices + 1 ([`inp`]).
pub fn deck(
    mesh: &TireMesh,
    props: &[RegionProperties],
    source: &HeatSource,
    conds: &[Condition],
    initial_c: f64,
    analysis: CcxAnalysis,
) -> String {
    let m = &mesh.mesh2d;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "*HEADING\nroadgrip tire-heat cross-check, mesh {}",
        mesh.name
    );
    inp::nodes(&mut s, "NALL", 0, &m.nodes);
    for (ri, region) in mesh.regions.iter().enumerate() {
        for (ty, quad) in [("DCAX4", true), ("DCAX3", false)] {
            let cells = m.cells.iter().enumerate().filter_map(|(c, cell)| {
                let nodes: &[u32] = match cell {
                    Cell2d::Quad(q) => q,
                    Cell2d::Tri(t) => t,
                };
                (m.cell_region[c] as usize == ri && matches!(cell, Cell2d::Quad(_)) == quad)
                    .then_some((c, nodes))
            });
            inp::elements(&mut s, &format!("TYPE={ty}, ELSET=E{ri}"), cells);
        }
        let p = &props[ri];
        let _ = writeln!(
            s,
            "** region {region}\n*MATERIAL, NAME=M{ri}\n*CONDUCTIVITY\n{:.12e}\n*DENSITY\n1.0\n*SPECIFIC HEAT\n{:.12e}\n*SOLID SECTION, ELSET=E{ri}, MATERIAL=M{ri}",
            p.k, p.rho_c
        );
    }
    let _ = writeln!(
        s,
        "*PHYSICAL CONSTANTS, ABSOLUTE ZERO=-273.15, STEFAN BOLTZMANN={STEFAN_BOLTZMANN:.10e}\n*INITIAL CONDITIONS, TYPE=TEMPERATURE\nNALL, {initial_c:.12e}"
    );
    s.push_str("*STEP, INC=1000000\n");
    match analysis {
        CcxAnalysis::Steady => s.push_str("*HEAT TRANSFER, STEADY STATE\n1.0, 1.0\n"),
        CcxAnalysis::Transient {
            dt_s,
            until_s,
            stop_at_s,
        } => {
            let first = stop_at_s.map_or(until_s, |t| t.min(until_s));
            let _ = writeln!(s, "*HEAT TRANSFER, DIRECT\n{dt_s:.12e}, {first:.12e}");
        }
    }
    let bf: Vec<usize> = (0..m.cells.len())
        .filter(|&c| source.volumetric_w_m3[c] != 0.0)
        .collect();
    if !bf.is_empty() || !source.surface_flux.is_empty() {
        s.push_str("*DFLUX\n");
        for c in bf {
            let _ = writeln!(s, "{}, BF, {:.12e}", c + 1, source.volumetric_w_m3[c]);
        }
        for f in &source.surface_flux {
            let _ = writeln!(s, "{}, S{}, {:.12e}", f.cell + 1, f.face, f.flux_w_m2);
        }
    }
    for c in conds {
        if c.h > 0.0 {
            let _ = writeln!(s, "** {} film\n*FILM", c.set);
            for &(e, f) in &c.faces {
                let _ = writeln!(s, "{}, F{f}, {:.12e}, {:.12e}", e + 1, c.sink_c, c.h);
            }
        }
        if c.emissivity > 0.0 {
            let _ = writeln!(s, "** {} radiation\n*RADIATE", c.set);
            for &(e, f) in &c.faces {
                let _ = writeln!(
                    s,
                    "{}, R{f}, {:.12e}, {:.12e}",
                    e + 1,
                    c.sink_c,
                    c.emissivity
                );
            }
        }
    }
    s.push_str("*NODE PRINT, NSET=NALL, FREQUENCY=1000000\nNT\n*END STEP\n");
    if let CcxAnalysis::Transient {
        dt_s,
        until_s,
        stop_at_s: Some(stop),
    } = analysis
    {
        if stop < until_s {
            let _ = writeln!(
                s,
                "** cool-down: sources off\n*STEP, INC=1000000\n*HEAT TRANSFER, DIRECT\n{dt_s:.12e}, {:.12e}\n*DFLUX, OP=NEW\n*NODE PRINT, NSET=NALL, FREQUENCY=1000000\nNT\n*END STEP",
                until_s - stop
            );
        }
    }
    s
}

/// Nodal temperatures of the last `temperatures` block of a ccx .dat file, by node number.
pub fn parse_dat(text: &str, n_nodes: usize) -> Result<Vec<f64>, Error> {
    let start = text
        .rfind("temperatures")
        .ok_or_else(|| Error::Input("ccx .dat file holds no temperature block (NT)".into()))?;
    let mut t = vec![f64::NAN; n_nodes];
    for line in text[start..].lines().skip(1) {
        let mut it = line.split_whitespace();
        let (Some(a), Some(b)) = (it.next(), it.next()) else {
            continue;
        };
        let (Ok(node), Ok(v)) = (a.parse::<usize>(), b.parse::<f64>()) else {
            break;
        };
        if (1..=n_nodes).contains(&node) {
            t[node - 1] = v;
        }
    }
    if let Some(i) = t.iter().position(|v| v.is_nan()) {
        return Err(Error::Input(format!(
            "ccx .dat file has no temperature for node {}",
            i + 1
        )));
    }
    Ok(t)
}

/// Run `ccx` on `deck` in `dir` as job `job`; the nodal temperatures and the wall time (s).
pub fn run(deck: &str, dir: &Path, job: &str, n_nodes: usize) -> Result<(Vec<f64>, f64), Error> {
    create_dir(dir)?;
    let inp = dir.join(format!("{job}.inp"));
    roadgrip_state::atomic::write_atomic(&inp, deck.as_bytes())?;
    let started = Instant::now();
    let out = std::process::Command::new("ccx")
        .arg("-i")
        .arg(job)
        .current_dir(dir)
        .output()
        .map_err(|e| Error::Input(format!("cannot run ccx: {e}")))?;
    let secs = started.elapsed().as_secs_f64();
    if !out.status.success() {
        return Err(Error::Input(format!(
            "ccx failed on {}: {}",
            inp.display(),
            String::from_utf8_lossy(&out.stdout)
                .lines()
                .rev()
                .take(5)
                .collect::<Vec<_>>()
                .join(" | ")
        )));
    }
    let dat = dir.join(format!("{job}.dat"));
    let text = std::fs::read_to_string(&dat).map_err(|source| roadgrip_state::StateError::Io {
        path: dat.clone(),
        action: "read",
        source,
    })?;
    Ok((parse_dat(&text, n_nodes)?, secs))
}
