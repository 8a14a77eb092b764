//! A tire mesh from a specification (or an imported section): mesh the section, revolve it,
//! cut the lateral grooves, and check everything before anything is written.

use crate::checks;
use crate::revolve::{revolve, section_angles, with_lateral_grooves};
use crate::section::mesh_section;
use crate::Error;
use roadgrip_state::tire::{MeshDensity, TireSpec};
use roadgrip_state::tire_mesh::{Mesh2d, TireMesh};

/// Circumferential mesh options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RevolveOptions {
    pub segments: u32,
    pub contact_arc_deg: f64,
    /// Segments in the contact arc; `None`: the default rule of [`section_angles`].
    pub contact_segments: Option<u32>,
}

impl From<&MeshDensity> for RevolveOptions {
    fn from(d: &MeshDensity) -> Self {
        RevolveOptions {
            segments: d.segments,
            contact_arc_deg: d.contact_arc_deg,
            contact_segments: d.contact_segments,
        }
    }
}

/// Headline figures of a built mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshReport {
    pub section_area_m2: f64,
    /// integral(r dA) of the section, m^3.
    pub section_moment_m3: f64,
    /// Volume of the 3D mesh by quadrature, m^3.
    pub volume_3d_m3: f64,
    /// The exact chord-faceted volume sum_k sin(dtheta_k) integral(r dA) of the uncut
    /// revolution, m^3 (equal to `volume_3d_m3` without lateral grooves).
    pub volume_faceted_m3: f64,
    /// 2 pi integral(r dA), m^3.
    pub volume_smooth_m3: f64,
    pub lateral_grooves_cut: usize,
    pub smallest_segment_deg: f64,
    pub largest_segment_deg: f64,
}

/// Mesh a tire: the 2D section and its 3D revolve, checked.
pub fn build(spec: &TireSpec, opts: RevolveOptions) -> Result<(TireMesh, MeshReport), Error> {
    let section = mesh_section(spec)?;
    checks::check_jacobians_2d(&section.mesh)?;
    let angles = section_angles(opts.segments, opts.contact_arc_deg, opts.contact_segments);
    let (angles, in_groove) = match &spec.grooves.lateral {
        Some(l) => with_lateral_grooves(&angles, l.count, 0.5 * l.width_m / spec.outer_radius()),
        None => {
            let n = angles.len();
            (angles, vec![false; n])
        }
    };
    let zone = &section.lateral_zone;
    let m3 = revolve(&section.mesh, &angles, |c, k| in_groove[k] && zone[c]);
    let cut = in_groove.iter().filter(|&&g| g).count();
    let mesh = TireMesh {
        name: spec.name.clone(),
        regions: section.regions,
        rebar: section.rebar,
        mesh2d: section.mesh,
        mesh3d: Some(m3),
    };
    let report = check(&mesh, cut)?;
    Ok((mesh, report))
}

/// Revolve an imported section (no grooves to cut) and check it.
pub fn revolve_section(mesh: &mut TireMesh, opts: RevolveOptions) -> Result<MeshReport, Error> {
    checks::check_jacobians_2d(&mesh.mesh2d)?;
    let angles = section_angles(opts.segments, opts.contact_arc_deg, opts.contact_segments);
    mesh.mesh3d = Some(revolve(&mesh.mesh2d, &angles, |_, _| false));
    check(mesh, 0)
}

/// Report of a section without a 3D mesh.
pub fn section_report(m: &Mesh2d) -> Result<MeshReport, Error> {
    checks::check_jacobians_2d(m)?;
    checks::check_rebar_hosts(m, None)?;
    let moment: f64 = checks::cell_moments(m).iter().sum();
    Ok(MeshReport {
        section_area_m2: checks::cell_areas(m).iter().sum(),
        section_moment_m3: moment,
        volume_3d_m3: 0.0,
        volume_faceted_m3: 0.0,
        volume_smooth_m3: std::f64::consts::TAU * moment,
        lateral_grooves_cut: 0,
        smallest_segment_deg: 0.0,
        largest_segment_deg: 0.0,
    })
}

fn check(mesh: &TireMesh, cut: usize) -> Result<MeshReport, Error> {
    mesh.validate(&format!("tire mesh \"{}\"", mesh.name))?;
    let m3 = mesh.mesh3d.as_ref().expect("checked after the revolve");
    checks::check_jacobians_3d(m3)?;
    checks::check_rebar_hosts(&mesh.mesh2d, Some(m3))?;
    let mut r = section_report(&mesh.mesh2d)?;
    r.volume_3d_m3 = checks::volume_3d(m3);
    r.volume_faceted_m3 = checks::faceted_volume(&mesh.mesh2d, &m3.section_angles_rad);
    let w = checks::segment_widths(&m3.section_angles_rad);
    r.smallest_segment_deg = w.iter().copied().fold(f64::INFINITY, f64::min).to_degrees();
    r.largest_segment_deg = w.iter().copied().fold(0.0, f64::max).to_degrees();
    r.lateral_grooves_cut = cut;
    if cut == 0 {
        let rel = (r.volume_3d_m3 - r.volume_faceted_m3).abs() / r.volume_faceted_m3;
        if rel > 1e-9 {
            return Err(Error::Check {
                what: "3D volume".into(),
                message: format!(
                    "{} m3 differs from the chord-faceted revolution {} m3 by {rel:e} (relative)",
                    r.volume_3d_m3, r.volume_faceted_m3
                ),
            });
        }
    }
    Ok(r)
}
