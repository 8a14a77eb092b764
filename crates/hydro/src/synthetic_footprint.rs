//! A synthetic `footprint` document with a known answer, for checking the rigid-tire case's
//! reading of the structure stage's state without running the structure stage: the outer part
//! of a torus (major radius R0 to the tube centre, tube radius a, outer radius R = R0 + a,
//! tube angle |psi| <= `open_angle`, so it is open on the rim side like the FE tire's outer
//! surface) flattened on the road at a deflection delta: every point below the road plane is
//! moved onto it. The flat patch is then an oval of length 2 sqrt(R^2 - (R - delta)^2) and
//! width 2 sqrt(a^2 - (a - delta)^2); its area is that of the flat triangles.
//!
//! Frame of the state: x = r sin(theta), y = a sin(psi), z = -r cos(theta) with
//! r = R0 + a cos(psi), theta = 0 at the road; the axle at the origin; the road plane at
//! z = -(R - delta).

use roadgrip_state::footprint::{Footprint, LoadPoint, NodePressure, PressureImage};
use roadgrip_state::trisurface::TriSurface;

/// Dimensions of the synthetic tire, m and rad.
#[derive(Debug, Clone, PartialEq)]
pub struct FlattenedTorus {
    pub outer_radius: f64,
    pub tube_radius: f64,
    pub deflection: f64,
    /// Largest tube angle from the crown; the surface is open beyond it (rim side).
    pub open_angle: f64,
    pub n_theta: usize,
    pub n_psi: usize,
    pub load_n: f64,
    pub inflation_pa: f64,
}

impl FlattenedTorus {
    /// A tire of the PIARC 165R15's size: R = 0.323 m, a = 0.08 m, deflection 10 mm, so the
    /// flat patch is about 160 mm x 78 mm; 4 kN at 200 kPa.
    pub fn piarc_like() -> Self {
        FlattenedTorus {
            outer_radius: 0.323,
            tube_radius: 0.08,
            deflection: 0.010,
            open_angle: 2.0,
            n_theta: 720,
            n_psi: 96,
            load_n: 4000.0,
            inflation_pa: 200e3,
        }
    }

    /// A small tire for fast tests: R = 0.12 m, a = 0.03 m, deflection 6 mm.
    pub fn small() -> Self {
        FlattenedTorus {
            outer_radius: 0.12,
            tube_radius: 0.03,
            deflection: 0.006,
            open_angle: 2.0,
            n_theta: 240,
            n_psi: 32,
            load_n: 400.0,
            inflation_pa: 200e3,
        }
    }

    /// Height of the road plane in the axle frame, m.
    pub fn road_z(&self) -> f64 {
        -(self.outer_radius - self.deflection)
    }

    /// Length and width of the flat patch (closed form), m.
    pub fn patch_size(&self) -> (f64, f64) {
        let (r, a, d) = (self.outer_radius, self.tube_radius, self.deflection);
        (
            2.0 * (r * r - (r - d) * (r - d)).sqrt(),
            2.0 * (a * a - (a - d) * (a - d)).sqrt(),
        )
    }

    /// The flattened, open, outward surface in the axle frame.
    pub fn surface(&self) -> TriSurface {
        let (a, r0) = (self.tube_radius, self.outer_radius - self.tube_radius);
        let road = self.road_z();
        let (nt, np) = (self.n_theta, self.n_psi);
        let mut nodes = Vec::with_capacity(nt * (np + 1));
        for t in 0..nt {
            let th = 2.0 * std::f64::consts::PI * t as f64 / nt as f64;
            for p in 0..=np {
                let psi = -self.open_angle + 2.0 * self.open_angle * p as f64 / np as f64;
                let r = r0 + a * psi.cos();
                nodes.push([r * th.sin(), a * psi.sin(), (-r * th.cos()).max(road)]);
            }
        }
        let id = |t: usize, p: usize| ((t % nt) * (np + 1) + p) as u32;
        let mut triangles = Vec::with_capacity(2 * nt * np);
        for t in 0..nt {
            for p in 0..np {
                // psi then theta: (d/dpsi) x (d/dtheta) points out of the tube
                let (q0, q1, q2, q3) = (id(t, p), id(t, p + 1), id(t + 1, p + 1), id(t + 1, p));
                triangles.push([q0, q1, q2]);
                triangles.push([q0, q2, q3]);
            }
        }
        TriSurface {
            nodes,
            velocities: vec![],
            triangles,
        }
    }

    /// Area of the triangles lying in the road plane, m^2.
    pub fn flat_area(s: &TriSurface, road: f64) -> f64 {
        (0..s.triangles.len())
            .filter(|&t| {
                s.triangles[t]
                    .iter()
                    .all(|&q| s.nodes[q as usize][2] <= road + 1e-12)
            })
            .map(|t| {
                let n = s.area_normal(t);
                0.5 * (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt()
            })
            .sum()
    }

    /// The footprint document: the surface, the patch figures, a uniform contact pressure
    /// load / area at the nodes on the road.
    pub fn footprint(&self) -> Footprint {
        let s = self.surface();
        let road = self.road_z();
        let area = Self::flat_area(&s, road);
        let (length, width) = self.patch_size();
        let mean = self.load_n / area;
        let point = LoadPoint {
            load_n: self.load_n,
            deflection_m: self.deflection,
            loaded_radius_m: -road,
            length_m: length,
            width_m: width,
            area_m2: area,
            mean_pressure_pa: mean,
            peak_pressure_pa: mean,
        };
        let contact = s
            .nodes
            .iter()
            .enumerate()
            .filter(|(_, x)| x[2] <= road + 1e-12)
            .map(|(i, x)| NodePressure {
                node: i as u32,
                position_m: *x,
                pressure_pa: mean,
            })
            .collect();
        Footprint {
            tire: format!(
                "synthetic flattened torus R = {} m, a = {} m",
                self.outer_radius, self.tube_radius
            ),
            inflation_pa: self.inflation_pa,
            rubber_shear_modulus_pa: 1.0e6,
            rubber_bulk_modulus_pa: 1.0e8,
            rebar_youngs_pa: vec![],
            contact_penalty_pa_m: 0.0,
            contact_smoothing_m: 0.0,
            mesh_file: None,
            temperature_c: 20.0,
            inflated_radius_m: self.outer_radius,
            result: point.clone(),
            load_deflection: vec![point],
            contact,
            image: PressureImage::default(),
            deformed_nodes_m: s.nodes.clone(),
            outer_surface: s,
            definitions: "synthetic: torus flattened by the road plane; length and width of the \
                          flat patch in closed form; area of the flat triangles"
                .into(),
        }
    }
}
