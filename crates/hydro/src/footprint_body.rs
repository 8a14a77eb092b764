//! The loaded FE tire as the rigid body of the rigid-tire case: the structure stage's
//! `footprint` state (`roadgrip.footprint`) read, checked and placed in the water frame of
//! [`crate::tire_body`].
//!
//! Fields used: `outer_surface` (the deformed outer surface, tread and sidewalls, outward
//! triangles, axle frame: x forward, y along the axle, z up, axle at the origin),
//! `result.loaded_radius_m` (axle to road: the road plane is z = -loaded radius and the
//! rolling radius of the spin), `result.load_n` (the wheel load of the lift-off speed),
//! `result.area_m2` (A of C_L = 2 F / (rho V^2 A)), `result.length_m` (box margins),
//! `inflation_pa` (the NASA comparison) and `tire`; the provenance must say the static run
//! completed.
//!
//! Placement: the surface keeps its shape and orientation; it is shifted up by the loaded
//! radius (pavement at z = 0) and across so that the centre plane of its y extent is y = 0
//! (the water box holds the half y >= 0 behind a symmetry plane, so the tire is taken as
//! symmetric about its mid-plane). Tread nodes below the road are the penalty contact's
//! penetration (a fraction of a millimetre); they are moved onto the road plane, so the gap is
//! zero over the contact patch. The open rim side (the two bead circles where the sidewalls
//! end) is closed by capping each boundary loop with a disc ([`crate::cap`]).

use crate::cap::{cap_boundary_loops, Capped, NotClosable};
use crate::tire_body::TireBody;
use crate::Error;
use roadgrip_state::footprint::Footprint;
use roadgrip_state::trisurface::TriSurface;
use roadgrip_state::{read_document, StateError};
use std::path::Path;

/// How far the lowest tread node may lie from the road plane, m: the penalty contact's
/// penetration is p / k = 0.1 mm at 500 kPa with the structure stage's 5e9 Pa/m; a larger
/// distance means the surface and `result.loaded_radius_m` do not belong together.
pub const ROAD_TOLERANCE: f64 = 1.0e-3;

/// Read `path` and build the rigid tire body.
pub fn read(path: &Path) -> Result<TireBody, Error> {
    // read_document refuses the footprint of a failed or interrupted run.
    let doc = read_document::<Footprint>(path)?;
    let ctx = path.display().to_string();
    let mut body = body_of(&doc.payload, &ctx)?;
    body.label = format!("FE footprint of {} ({})", doc.payload.tire, path.display());
    Ok(body)
}

/// The tire's outer surface `s` (axle frame) in the water frame: shifted up by `-road` (the
/// road plane's z in the axle frame) and across by `-yc` (the tire's centre plane), the nodes
/// below the road moved onto it, the rim side capped ([`cap_boundary_loops`]). The nodes keep
/// their numbers; the caps' centre nodes follow them.
pub fn place(s: &TriSurface, road: f64, yc: f64) -> Result<Capped, NotClosable> {
    let mut placed = s.clone();
    placed.velocities.clear();
    for x in &mut placed.nodes {
        *x = [x[0], x[1] - yc, (x[2] - road).max(0.0)];
    }
    cap_boundary_loops(&placed)
}

/// Check a footprint and place its outer surface in the water frame; `ctx` names the file.
pub fn body_of(fp: &Footprint, ctx: &str) -> Result<TireBody, Error> {
    fp.validate(ctx)?;
    let bad = |field: &str, problem: String| Error::State(StateError::invalid(ctx, field, problem));
    let r = &fp.result;
    for (field, v) in [
        ("result.load_n", r.load_n),
        ("result.area_m2", r.area_m2),
        ("result.length_m", r.length_m),
        ("result.width_m", r.width_m),
        ("result.loaded_radius_m", r.loaded_radius_m),
        ("inflation_pa", fp.inflation_pa),
    ] {
        if !(v > 0.0 && v.is_finite()) {
            return Err(bad(
                field,
                format!("is {v}; the rigid-tire case needs a loaded tire in contact (> 0)"),
            ));
        }
    }
    let s = &fp.outer_surface;
    if s.triangles.is_empty() || s.nodes.is_empty() {
        return Err(bad(
            "outer_surface.triangles",
            "is empty; expected the deformed outer surface (tread and sidewalls) of the loaded tire"
                .into(),
        ));
    }
    if let Some(i) = s
        .nodes
        .iter()
        .position(|x| x.iter().any(|c| !c.is_finite()))
    {
        return Err(bad(
            &format!("outer_surface.nodes[{i}]"),
            "is not finite".into(),
        ));
    }
    let road = -r.loaded_radius_m;
    let zmin = s.nodes.iter().map(|x| x[2]).fold(f64::INFINITY, f64::min);
    if (zmin - road).abs() > ROAD_TOLERANCE {
        return Err(bad(
            "outer_surface.nodes",
            format!(
                "reach down to z = {zmin:.5} m, but the road plane (-result.loaded_radius_m) is at \
                 z = {road:.5} m; the loaded tire must touch the road within {:.1} mm",
                ROAD_TOLERANCE * 1e3
            ),
        ));
    }
    let (ylo, yhi) = s
        .nodes
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |a, x| {
            (a.0.min(x[1]), a.1.max(x[1]))
        });
    let capped = place(s, road, 0.5 * (ylo + yhi))
        .map_err(|e| bad(&format!("outer_surface.{}", e.field), e.problem))?;
    let volume = capped.surface.enclosed_volume();
    if volume.is_nan() || volume <= 0.0 {
        return Err(bad(
            "outer_surface.triangles",
            format!(
                "enclose a volume of {volume:.3e} m^3 once the rim side is capped; expected outward \
                 triangles (counter-clockwise seen from outside) around the tire"
            ),
        ));
    }
    Ok(TireBody {
        shape: "fe-footprint",
        label: format!("FE footprint of {}", fp.tire),
        surface: capped.surface,
        axle_z: r.loaded_radius_m,
        footprint_area: r.area_m2,
        footprint_length: r.length_m,
        load_n: r.load_n,
        inflation_pa: fp.inflation_pa,
        caps: capped.loops,
    })
}
