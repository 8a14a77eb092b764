//! `roadgrip.tire`: a tire specification, the input of the tire mesher. Geometry of the
//! cross-section, grooves, rebar layers (thesis Table 3.1), the rubber of each component by
//! reference, mesh density, and the assumptions made where the sources give no number.
//!
//! All lengths in m, moduli in Pa, angles in degrees (`_deg`). The section is described by its
//! outer contour (crown arc of radius `tread_crown_radius_m` over `tread_width_m`, a shoulder
//! round down to the maximum section width, a sidewall S-curve down to the rim flange) and the
//! wall thicknesses measured from the inner (cavity) surface along its normal.

use crate::tire_mesh::RebarLayer;
use crate::{StateError, StateKind};
use serde::{Deserialize, Serialize};

/// Outer dimensions and wall build-up of the cross-section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TireGeometry {
    /// Outside diameter of the new, mounted, uninflated tire.
    pub outer_diameter_m: f64,
    /// Section width (maximum axial width of the outer surface).
    pub section_width_m: f64,
    /// Rim diameter (bead seat).
    pub rim_diameter_m: f64,
    /// Rim width between the flanges.
    pub rim_width_m: f64,
    /// Rim flange height: the outer bead surface below this height above the bead seat sits on
    /// the rim.
    pub flange_height_m: f64,
    /// Width of the tread (extent of the crown arc).
    pub tread_width_m: f64,
    /// Radius of the tread surface in the cross-section (crown radius).
    pub tread_crown_radius_m: f64,
    /// Total wall thickness at the crown: liner + carcass + belt package + tread.
    pub tread_thickness_m: f64,
    /// Total wall thickness at the maximum section width.
    pub sidewall_thickness_m: f64,
    /// Inner liner thickness.
    pub liner_thickness_m: f64,
    /// Rubber between successive reinforcement layers in the crown (carcass, belts, cap).
    pub ply_gap_m: f64,
    /// Axial thickness of the wall at the bead seat.
    pub bead_width_m: f64,
    /// Radial extent of the bead core above the bead seat (measured along the section).
    pub bead_height_m: f64,
    /// Extent of the apex filler above the bead core (along the section).
    pub apex_height_m: f64,
    /// Height of the maximum section width above the bead seat, as a fraction of the section
    /// height (outer radius - rim radius).
    pub max_width_height_ratio: f64,
}

/// Circumferential grooves: straight, parallel to the tread arc, centred at `centres_m`
/// (axial position z of each groove centre line).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CircumferentialGrooves {
    pub centres_m: Vec<f64>,
    pub width_m: f64,
}

/// Lateral grooves cut across the tread at `count` equal angular pitches, between
/// |z| = `inner_z_m` and the tread edge on both sides.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LateralGrooves {
    pub count: u32,
    /// Width along the circumference, measured on the tread surface.
    pub width_m: f64,
    pub inner_z_m: f64,
}

/// Tread grooves. All grooves share one depth (new depth; wear lowers it).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Grooves {
    /// Groove depth of the new tire, m.
    #[serde(default)]
    pub depth_m: f64,
    #[serde(default)]
    pub circumferential: Option<CircumferentialGrooves>,
    #[serde(default)]
    pub lateral: Option<LateralGrooves>,
}

/// Where a rebar layer lies in the section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum RebarPlacement {
    /// Along the whole section from bead to bead, on the liner.
    Carcass,
    /// A belt under the tread over `width_m` (axial extent); `level` 1 is the lowest belt.
    Belt { level: u8, width_m: f64 },
    /// A cap ply over the belts over `width_m`.
    Cap { width_m: f64 },
}

/// A rebar layer and its place.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RebarSpec {
    pub layer: RebarLayer,
    pub placement: RebarPlacement,
}

/// Rubber used when no `material` state is given: the long-term response (thesis Table 2.1
/// g_inf; Table 3.1 Poisson's ratio and density).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RubberDefaults {
    pub shear_modulus_pa: f64,
    pub poisson: f64,
    pub density_kg_m3: f64,
}

/// The material of a rubber component (region), by reference: the name of a `material` state
/// (for example the output of `prony-fit`) or of the built-in default rubber.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Component {
    pub region: String,
    pub material: String,
}

/// Mesh density of the cross-section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshDensity {
    /// Target element length along the section contour.
    pub element_size_m: f64,
    /// Element layers in the tread above the reinforcement package.
    pub tread_layers: u32,
    /// Total circumferential segments of the 3D revolve.
    pub segments: u32,
    /// Arc around theta = 0 (the contact patch) meshed finely, degrees.
    pub contact_arc_deg: f64,
    /// Segments in the contact arc (even, at least 2, fewer than `segments - 1`); by default
    /// three times the uniform density (`tiremesh::revolve::section_angles`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contact_segments: Option<u32>,
}

impl MeshDensity {
    /// Check the densities; `bad(field, problem)` makes the error, `field` names this block.
    fn validate(
        &self,
        bad: &dyn Fn(&str, String) -> Result<(), StateError>,
        field: &str,
        section_width_m: f64,
    ) -> Result<(), StateError> {
        if self.tread_layers == 0 || self.tread_layers > 50 {
            return bad(
                &format!("{field}.tread_layers"),
                "must lie in 1..=50".into(),
            );
        }
        if self.segments < 8 || self.segments > 100_000 {
            return bad(
                &format!("{field}.segments"),
                format!("must lie in 8..=100000, got {}", self.segments),
            );
        }
        if !(self.contact_arc_deg > 0.0 && self.contact_arc_deg <= 360.0) {
            return bad(
                &format!("{field}.contact_arc_deg"),
                "must lie in (0, 360] degrees".into(),
            );
        }
        if let Some(n) = self.contact_segments {
            if n < 2 || n % 2 != 0 || n + 2 > self.segments {
                return bad(
                    &format!("{field}.contact_segments"),
                    format!(
                        "must be even, at least 2 and leave at least 2 of the {} segments outside the contact arc, got {n}",
                        self.segments
                    ),
                );
            }
        }
        if self.element_size_m > section_width_m / 4.0 {
            return bad(
                &format!("{field}.element_size_m"),
                "must be at most a quarter of the section width".into(),
            );
        }
        Ok(())
    }
}

/// A tire specification.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TireSpec {
    pub name: String,
    pub description: String,
    /// "radial", "belted bias", ...
    pub construction: String,
    pub geometry: TireGeometry,
    #[serde(default)]
    pub grooves: Grooves,
    pub rebar: Vec<RebarSpec>,
    pub components: Vec<Component>,
    pub rubber: RubberDefaults,
    pub mesh: MeshDensity,
    /// The mesh of the static footprint (tire-static) where it differs from `mesh`: the
    /// footprint needs the fine circumferential spacing over the contact arc, not the fine
    /// section of the thermal and rolling meshes, and an implicit solve costs the cube of the
    /// separator size.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub static_mesh: Option<MeshDensity>,
    /// Values chosen where the sources give no number, and why.
    #[serde(default)]
    pub assumptions: Vec<String>,
    /// Facts and where they come from.
    #[serde(default)]
    pub sources: Vec<String>,
}

impl StateKind for TireSpec {
    const SCHEMA: &'static str = "roadgrip.tire";
    const VERSION: u32 = 1;
    fn check(&self, context: &str) -> Result<(), StateError> {
        self.validate(context)
    }
}

impl TireSpec {
    /// Outer radius, m.
    pub fn outer_radius(&self) -> f64 {
        self.geometry.outer_diameter_m / 2.0
    }

    /// Section height (outer radius - rim radius), m.
    pub fn section_height(&self) -> f64 {
        (self.geometry.outer_diameter_m - self.geometry.rim_diameter_m) / 2.0
    }

    /// Thickness of the reinforcement package above the cavity at the crown: liner plus one
    /// ply gap per belt and cap, m.
    pub fn package_thickness(&self) -> f64 {
        let layers = self
            .rebar
            .iter()
            .filter(|r| !matches!(r.placement, RebarPlacement::Carcass))
            .count();
        self.geometry.liner_thickness_m + layers as f64 * self.geometry.ply_gap_m
    }

    /// The same tire worn to groove depth `depth_m`: wear removes rubber from the tread
    /// surface, so the outer diameter, the tread thickness and the crown radius (concentric
    /// arc) all shrink by the worn depth.
    pub fn worn_to(&self, depth_m: f64, context: &str) -> Result<TireSpec, StateError> {
        let new = self.grooves.depth_m;
        if new <= 0.0 {
            return Err(StateError::invalid(
                context,
                "groove-depth",
                format!("tire \"{}\" has no grooves to set a depth for", self.name),
            ));
        }
        // Unit conversion of "9.8mm" may differ from the stored 0.0098 in the last bit.
        if !(depth_m > 0.0 && depth_m <= new * (1.0 + 1e-9)) {
            return Err(StateError::invalid(
                context,
                "groove-depth",
                format!(
                    "must be > 0 and at most the new depth {} mm (wear only lowers it), got {} mm",
                    new * 1e3,
                    depth_m * 1e3
                ),
            ));
        }
        let wear = (new - depth_m).max(0.0);
        if wear <= new * 1e-9 {
            return Ok(self.clone());
        }
        let mut s = self.clone();
        s.geometry.outer_diameter_m -= 2.0 * wear;
        s.geometry.tread_thickness_m -= wear;
        s.geometry.tread_crown_radius_m -= wear;
        s.grooves.depth_m = depth_m;
        s.name = format!("{} (worn to {} mm)", self.name, depth_m * 1e3);
        Ok(s)
    }

    /// Refuse an impossible specification before any meshing; `context` names the file.
    pub fn validate(&self, context: &str) -> Result<(), StateError> {
        let bad = |field: &str, problem: String| Err(StateError::invalid(context, field, problem));
        let g = &self.geometry;
        let lengths = [
            ("geometry.outer_diameter_m", g.outer_diameter_m),
            ("geometry.section_width_m", g.section_width_m),
            ("geometry.rim_diameter_m", g.rim_diameter_m),
            ("geometry.rim_width_m", g.rim_width_m),
            ("geometry.flange_height_m", g.flange_height_m),
            ("geometry.tread_width_m", g.tread_width_m),
            ("geometry.tread_crown_radius_m", g.tread_crown_radius_m),
            ("geometry.tread_thickness_m", g.tread_thickness_m),
            ("geometry.sidewall_thickness_m", g.sidewall_thickness_m),
            ("geometry.liner_thickness_m", g.liner_thickness_m),
            ("geometry.ply_gap_m", g.ply_gap_m),
            ("geometry.bead_width_m", g.bead_width_m),
            ("geometry.bead_height_m", g.bead_height_m),
            ("geometry.apex_height_m", g.apex_height_m),
            ("mesh.element_size_m", self.mesh.element_size_m),
        ];
        for (field, v) in lengths {
            if !(v > 0.0 && v.is_finite()) {
                return bad(field, format!("must be a finite length > 0 m, got {v}"));
            }
        }
        if g.outer_diameter_m <= g.rim_diameter_m {
            return bad(
                "geometry.outer_diameter_m",
                format!(
                    "{} m must exceed the rim diameter {} m",
                    g.outer_diameter_m, g.rim_diameter_m
                ),
            );
        }
        if !(g.max_width_height_ratio > 0.1 && g.max_width_height_ratio < 0.9) {
            return bad(
                "geometry.max_width_height_ratio",
                format!(
                    "must lie in (0.1, 0.9) of the section height, got {}",
                    g.max_width_height_ratio
                ),
            );
        }
        if g.tread_width_m >= g.section_width_m {
            return bad(
                "geometry.tread_width_m",
                format!(
                    "{} m must be less than the section width {} m (the shoulder rounds off between them)",
                    g.tread_width_m, g.section_width_m
                ),
            );
        }
        if g.tread_crown_radius_m <= g.tread_width_m / 2.0 {
            return bad(
                "geometry.tread_crown_radius_m",
                "must exceed half the tread width".into(),
            );
        }
        if g.rim_width_m >= g.section_width_m {
            return bad(
                "geometry.rim_width_m",
                "must be less than the section width".into(),
            );
        }
        if g.bead_width_m >= g.rim_width_m / 2.0 {
            return bad(
                "geometry.bead_width_m",
                "must be less than half the rim width".into(),
            );
        }
        if g.sidewall_thickness_m
            >= g.section_width_m / 2.0 - (g.rim_width_m / 2.0 - g.bead_width_m)
        {
            return bad(
                "geometry.sidewall_thickness_m",
                "leaves no cavity: the inner sidewall would reach the bead toe".into(),
            );
        }
        let h = self.section_height();
        let hw = g.max_width_height_ratio * h;
        if g.flange_height_m >= hw {
            return bad(
                "geometry.flange_height_m",
                format!("must be below the maximum-width height {hw} m"),
            );
        }
        if g.bead_height_m + g.apex_height_m >= hw {
            return bad(
                "geometry.apex_height_m",
                format!("bead + apex must stay below the maximum-width height {hw} m"),
            );
        }
        if g.liner_thickness_m >= g.sidewall_thickness_m || g.liner_thickness_m >= g.bead_width_m {
            return bad(
                "geometry.liner_thickness_m",
                "must be less than the sidewall thickness and the bead width".into(),
            );
        }
        if g.tread_thickness_m >= h / 2.0 {
            return bad(
                "geometry.tread_thickness_m",
                format!("must be less than half the section height {h} m"),
            );
        }
        // Grooves.
        let gr = &self.grooves;
        if !(gr.depth_m >= 0.0 && gr.depth_m.is_finite()) {
            return bad("grooves.depth_m", "must be >= 0 m".into());
        }
        let has = gr.circumferential.is_some() || gr.lateral.is_some();
        if has && gr.depth_m <= 0.0 {
            return bad(
                "grooves.depth_m",
                "must be > 0 m when grooves are given".into(),
            );
        }
        let base = self.package_thickness();
        if has && g.tread_thickness_m - gr.depth_m <= base {
            return bad(
                "grooves.depth_m",
                format!(
                    "{} m cuts into the reinforcement package (tread thickness {} m, package {} m)",
                    gr.depth_m, g.tread_thickness_m, base
                ),
            );
        }
        if let Some(c) = &gr.circumferential {
            if !(c.width_m > 0.0 && c.width_m.is_finite()) {
                return bad("grooves.circumferential.width_m", "must be > 0 m".into());
            }
            for (i, &z) in c.centres_m.iter().enumerate() {
                if z.abs() + c.width_m / 2.0 >= g.tread_width_m / 2.0 {
                    return bad(
                        &format!("grooves.circumferential.centres_m[{i}]"),
                        format!(
                            "groove at z = {z} m leaves the tread (half width {} m)",
                            g.tread_width_m / 2.0
                        ),
                    );
                }
            }
            let mut z: Vec<f64> = c.centres_m.clone();
            z.sort_by(f64::total_cmp);
            if z.windows(2).any(|w| w[1] - w[0] <= c.width_m) {
                return bad(
                    "grooves.circumferential.centres_m",
                    "grooves overlap (centre spacing must exceed the width)".into(),
                );
            }
        }
        if let Some(l) = &gr.lateral {
            let pitch = std::f64::consts::TAU * self.outer_radius() / l.count.max(1) as f64;
            if l.count == 0 || !(l.width_m > 0.0 && l.width_m < pitch) {
                return bad(
                    "grooves.lateral",
                    format!("needs count > 0 and 0 < width_m < pitch {pitch} m"),
                );
            }
            if !(l.inner_z_m >= 0.0 && l.inner_z_m < g.tread_width_m / 2.0) {
                return bad(
                    "grooves.lateral.inner_z_m",
                    "must lie in [0, tread half width)".into(),
                );
            }
        }
        // Rebar.
        let inner_half_width = g.section_width_m / 2.0 - g.sidewall_thickness_m;
        let mut carcass = 0;
        let mut levels = Vec::new();
        for (i, r) in self.rebar.iter().enumerate() {
            let f = |x: &str| format!("rebar[{i}].{x}");
            let l = &r.layer;
            for (name, v) in [
                ("layer.area_m2", l.area_m2),
                ("layer.spacing_m", l.spacing_m),
                (
                    "layer.material.youngs_modulus_pa",
                    l.material.youngs_modulus_pa,
                ),
                ("layer.material.density_kg_m3", l.material.density_kg_m3),
            ] {
                if !(v > 0.0 && v.is_finite()) {
                    return bad(&f(name), format!("must be finite and > 0, got {v}"));
                }
            }
            if !(l.angle_deg.abs() <= 90.0 && l.angle_deg.is_finite()) {
                return bad(
                    &f("layer.angle_deg"),
                    "must lie in [-90, 90] degrees".into(),
                );
            }
            if !(l.material.poisson > -1.0 && l.material.poisson < 0.5) {
                return bad(&f("layer.material.poisson"), "must lie in (-1, 0.5)".into());
            }
            if l.area_m2 >= l.spacing_m * l.spacing_m {
                return bad(
                    &f("layer.area_m2"),
                    "cords wider than their spacing (area per bar >= spacing^2)".into(),
                );
            }
            match r.placement {
                RebarPlacement::Carcass => carcass += 1,
                RebarPlacement::Belt { level, width_m } => {
                    levels.push(level);
                    if !(width_m > 0.0 && width_m < 2.0 * inner_half_width) {
                        return bad(
                            &f("placement.width_m"),
                            format!(
                                "belt of width {width_m} m lies outside the rubber (the wall spans |z| < {inner_half_width} m inside)"
                            ),
                        );
                    }
                }
                RebarPlacement::Cap { width_m } => {
                    if !(width_m > 0.0 && width_m < 2.0 * inner_half_width) {
                        return bad(
                            &f("placement.width_m"),
                            format!(
                                "cap of width {width_m} m lies outside the rubber (the wall spans |z| < {inner_half_width} m inside)"
                            ),
                        );
                    }
                }
            }
        }
        if carcass == 0 {
            return bad(
                "rebar",
                "needs at least one carcass ply (placement: Carcass)".into(),
            );
        }
        let mut sorted = levels.clone();
        sorted.sort();
        if sorted.iter().enumerate().any(|(i, &l)| l as usize != i + 1) {
            return bad(
                "rebar",
                format!("belt levels must be 1, 2, ... without gaps, got {levels:?}"),
            );
        }
        if base >= g.tread_thickness_m {
            return bad(
                "geometry.ply_gap_m",
                format!(
                    "the reinforcement package ({base} m) lies outside the rubber: it does not fit in the tread thickness {} m",
                    g.tread_thickness_m
                ),
            );
        }
        if base >= g.sidewall_thickness_m {
            return bad(
                "geometry.ply_gap_m",
                format!(
                    "the reinforcement package ({base} m) does not fit in the sidewall thickness {} m",
                    g.sidewall_thickness_m
                ),
            );
        }
        let r = &self.rubber;
        if !(r.shear_modulus_pa > 0.0 && r.shear_modulus_pa.is_finite()) {
            return bad("rubber.shear_modulus_pa", "must be > 0 Pa".into());
        }
        if !(r.poisson > -1.0 && r.poisson < 0.5) {
            return bad("rubber.poisson", "must lie in (-1, 0.5)".into());
        }
        if !(r.density_kg_m3 > 0.0 && r.density_kg_m3.is_finite()) {
            return bad("rubber.density_kg_m3", "must be > 0".into());
        }
        self.mesh.validate(&bad, "mesh", g.section_width_m)?;
        if let Some(m) = &self.static_mesh {
            m.validate(&bad, "static_mesh", g.section_width_m)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::document::{parse_document, to_ron};
    use crate::provenance::ProvenanceBuilder;
    use crate::{Document, RunOutcome};
    use std::path::Path;

    const PIARC: &str = include_str!("../../../data/tires/piarc-165r15.ron");

    fn piarc() -> TireSpec {
        ron::from_str(PIARC).expect("the PIARC preset parses")
    }

    #[test]
    fn tire_spec_round_trips_through_a_document() {
        let spec = piarc();
        spec.validate("piarc").unwrap();
        let doc = Document::new(
            spec,
            ProvenanceBuilder::new("t", "0").finish(RunOutcome::Completed),
        );
        let text = to_ron(&doc).unwrap();
        let back: Document<TireSpec> = parse_document(Path::new("x.ron"), &text).unwrap();
        assert_eq!(back, doc);
    }

    #[test]
    fn static_mesh_is_checked_like_the_mesh_and_named_in_the_error() {
        let mut s = piarc();
        let mut m = s.mesh.clone();
        m.segments = 4;
        s.static_mesh = Some(m);
        let e = s.validate("spec.ron").unwrap_err().to_string();
        assert!(e.contains("static_mesh.segments"), "{e}");
    }

    #[test]
    fn negative_tread_thickness_is_refused_with_its_field() {
        let mut s = piarc();
        s.geometry.tread_thickness_m = -0.01;
        let e = s.validate("spec.ron").unwrap_err().to_string();
        assert!(
            e.contains("spec.ron") && e.contains("geometry.tread_thickness_m"),
            "{e}"
        );
    }

    #[test]
    fn belt_wider_than_the_wall_is_refused_as_outside_the_rubber() {
        let mut s = piarc();
        s.rebar[1].placement = RebarPlacement::Belt {
            level: 1,
            width_m: 0.2,
        };
        let e = s.validate("spec.ron").unwrap_err().to_string();
        assert!(
            e.contains("rebar[1].placement.width_m") && e.contains("outside the rubber"),
            "{e}"
        );
    }

    #[test]
    fn reinforcement_package_thicker_than_the_tread_is_refused() {
        let mut s = piarc();
        s.geometry.ply_gap_m = 0.006;
        let e = s.validate("spec.ron").unwrap_err().to_string();
        assert!(e.contains("geometry.ply_gap_m"), "{e}");
    }

    #[test]
    fn wear_lowers_diameter_and_tread_by_the_worn_depth() {
        let mut s = piarc();
        assert!(
            s.worn_to(0.005, "cli").is_err(),
            "a smooth tire has no groove depth"
        );
        s.grooves.depth_m = 0.0098;
        let w = s.worn_to(0.005, "cli").unwrap();
        assert!(
            (s.geometry.outer_diameter_m - w.geometry.outer_diameter_m - 2.0 * 0.0048).abs()
                < 1e-15
        );
        assert!(s.worn_to(0.012, "cli").is_err());
        assert_eq!(
            s.worn_to(9.8 * 1e-3, "cli").unwrap(),
            s,
            "the new depth is the new tire"
        );
    }
}
