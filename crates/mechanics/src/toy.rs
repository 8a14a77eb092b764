//! A small "toy tire" `tire-mesh` document built in code: an elliptic arch of rubber (bead to
//! bead) revolved about the axle, with a radial carcass ply along its mid-surface and two
//! +-20 degree steel belts under the crown. It has every set a real tire mesh has (RIM,
//! CAVITY, TREAD_SURFACE, SIDEWALL_SURFACE) and serves the tests, the chain test and the
//! benchmarks before (and besides) the mesher's PIARC mesh.

use roadgrip_fem::shape::{min_jacobian, Hex8};
use roadgrip_state::tire_mesh::{
    sets, Cell2d, Cell3d, FaceSet, Mesh2d, Mesh3d, NodeSet, RebarLayer, RebarMaterial, TireMesh,
};
use std::f64::consts::PI;

/// Size and resolution of the toy tire.
#[derive(Debug, Clone, PartialEq)]
pub struct ToyTire {
    /// Rim (bead) radius, m.
    pub rim_radius: f64,
    /// Height of the arch mid-surface above the rim, m.
    pub height: f64,
    /// Width of the arch mid-surface at the beads, m.
    pub width: f64,
    /// Wall thickness, m.
    pub thickness: f64,
    /// Elements along the arch and through the thickness.
    pub n_arch: usize,
    pub n_thick: usize,
    /// Sections around the circumference (graded finer towards theta = 0).
    pub n_theta: usize,
}

impl Default for ToyTire {
    fn default() -> Self {
        ToyTire {
            rim_radius: 0.2,
            height: 0.09,
            width: 0.15,
            thickness: 0.012,
            n_arch: 16,
            n_thick: 2,
            n_theta: 48,
        }
    }
}

fn rebar(name: &str, e: f64, nu: f64, rho: f64, area: f64, spacing: f64, angle: f64) -> RebarLayer {
    RebarLayer {
        name: name.into(),
        material: RebarMaterial {
            name: name.into(),
            youngs_modulus_pa: e,
            poisson: nu,
            density_kg_m3: rho,
        },
        area_m2: area,
        spacing_m: spacing,
        angle_deg: angle,
    }
}

/// Section angles over [0, 2 pi): finer within +-45 degrees of the road (theta = 0).
fn section_angles(n: usize) -> Vec<f64> {
    // map s in [0, 1) -> theta with d theta / ds three times smaller near the road
    let f = |s: f64| {
        let t = 2.0 * PI * s;
        t - 0.6 * t.sin()
    };
    (0..n).map(|i| f(i as f64 / n as f64)).collect()
}

impl ToyTire {
    /// Build the mesh document (2D section and 3D revolve).
    pub fn mesh(&self) -> TireMesh {
        let (na, nt) = (self.n_arch, self.n_thick);
        // 2D: node (i along the arch, j through the thickness); arch phi in [0, pi]
        let mut nodes2 = Vec::new();
        for j in 0..=nt {
            let off = self.thickness * (j as f64 / nt as f64 - 0.5);
            for i in 0..=na {
                let phi = PI * i as f64 / na as f64;
                let (r, z) = (
                    self.rim_radius + self.height * phi.sin(),
                    -0.5 * self.width * phi.cos(),
                );
                // outward normal of the arch (away from the cavity)
                let (dr, dz) = (self.height * phi.cos(), 0.5 * self.width * phi.sin());
                let l = (dr * dr + dz * dz).sqrt();
                let (nr, nz) = (dz / l, -dr / l);
                nodes2.push([r + off * nr, z + off * nz]);
            }
        }
        let id2 = |i: usize, j: usize| (i + (na + 1) * j) as u32;
        let mut cells2 = Vec::new();
        for j in 0..nt {
            for i in 0..na {
                cells2.push(Cell2d::Quad([
                    id2(i, j),
                    id2(i + 1, j),
                    id2(i + 1, j + 1),
                    id2(i, j + 1),
                ]));
            }
        }
        let mid = nt / 2;
        let crown = |i: usize| {
            let phi = PI * i as f64 / na as f64;
            (phi - 0.5 * PI).abs() < 0.55
        };
        let carcass: Vec<[u32; 2]> = (0..na).map(|i| [id2(i, mid), id2(i + 1, mid)]).collect();
        let belt: Vec<[u32; 2]> = (0..na)
            .filter(|&i| crown(i) && crown(i + 1))
            .map(|i| [id2(i, mid), id2(i + 1, mid)])
            .collect();
        let rim2: Vec<u32> = (0..=nt).flat_map(|j| [id2(0, j), id2(na, j)]).collect();
        let cavity2: Vec<u32> = (0..=na).map(|i| id2(i, 0)).collect();
        let tread2: Vec<u32> = (0..=na).filter(|&i| crown(i)).map(|i| id2(i, nt)).collect();
        let side2: Vec<u32> = (1..na).filter(|&i| !crown(i)).map(|i| id2(i, nt)).collect();
        let mesh2d = Mesh2d {
            nodes: nodes2.clone(),
            cells: cells2.clone(),
            cell_region: cells2
                .iter()
                .enumerate()
                .map(|(e, _)| u16::from(crown(e % na)))
                .collect(),
            rebar_lines: vec![(0, carcass.clone()), (1, belt.clone()), (2, belt.clone())],
            node_sets: vec![
                NodeSet {
                    name: sets::RIM.into(),
                    nodes: rim2.clone(),
                },
                NodeSet {
                    name: sets::CAVITY.into(),
                    nodes: cavity2.clone(),
                },
                NodeSet {
                    name: sets::TREAD_SURFACE.into(),
                    nodes: tread2.clone(),
                },
                NodeSet {
                    name: sets::SIDEWALL_SURFACE.into(),
                    nodes: side2.clone(),
                },
            ],
            face_sets: vec![FaceSet {
                name: sets::CAVITY.into(),
                faces: (0..na as u32).map(|i| (i, 1)).collect(),
            }],
        };
        // 3D revolve
        let angles = section_angles(self.n_theta);
        let nn = nodes2.len();
        let mut nodes3 = Vec::with_capacity(nn * angles.len());
        for &t in &angles {
            for p in &nodes2 {
                nodes3.push([p[0] * t.sin(), p[1], -p[0] * t.cos()]);
            }
        }
        let id3 = |k: usize, n: u32| (k % angles.len() * nn) as u32 + n;
        let mut cells3 = Vec::new();
        let mut region3 = Vec::new();
        let mut cav_faces = Vec::new();
        for k in 0..angles.len() {
            for (e, c) in cells2.iter().enumerate() {
                let Cell2d::Quad(q) = c else {
                    unreachable!("the toy section is all quads")
                };
                let mut h = [0u32; 8];
                for a in 0..4 {
                    h[a] = id3(k + 1, q[a]);
                    h[a + 4] = id3(k, q[a]);
                }
                let x: [[f64; 3]; 8] = std::array::from_fn(|a| nodes3[h[a] as usize]);
                if min_jacobian::<Hex8, 8, 3>(&x) <= 0.0 {
                    h = [h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]];
                }
                if e < na {
                    // inner edge (q0, q1) of the 2D quad: local nodes 0, 1, 4, 5 -> S3
                    cav_faces.push((cells3.len() as u32, 3u8));
                }
                cells3.push(Cell3d::Hex(h));
                region3.push(mesh2d.cell_region[e]);
            }
        }
        let ring = |ids: &[u32]| -> Vec<u32> {
            (0..angles.len())
                .flat_map(|k| ids.iter().map(move |&n| id3(k, n)))
                .collect()
        };
        let membranes = |lines: &[[u32; 2]]| -> Vec<[u32; 4]> {
            (0..angles.len())
                .flat_map(|k| {
                    lines.iter().map(move |l| {
                        [
                            id3(k, l[0]),
                            id3(k, l[1]),
                            id3(k + 1, l[1]),
                            id3(k + 1, l[0]),
                        ]
                    })
                })
                .collect()
        };
        let mesh3d = Mesh3d {
            nodes: nodes3,
            cells: cells3,
            cell_region: region3,
            rebar_membranes: vec![
                (0, membranes(&carcass)),
                (1, membranes(&belt)),
                (2, membranes(&belt)),
            ],
            section_angles_rad: angles.clone(),
            node_sets: vec![
                NodeSet {
                    name: sets::RIM.into(),
                    nodes: ring(&rim2),
                },
                NodeSet {
                    name: sets::CAVITY.into(),
                    nodes: ring(&cavity2),
                },
                NodeSet {
                    name: sets::TREAD_SURFACE.into(),
                    nodes: ring(&tread2),
                },
                NodeSet {
                    name: sets::SIDEWALL_SURFACE.into(),
                    nodes: ring(&side2),
                },
            ],
            face_sets: vec![FaceSet {
                name: sets::CAVITY.into(),
                faces: cav_faces,
            }],
        };
        TireMesh {
            name: "toy tire".into(),
            regions: vec!["SIDEWALL".into(), "TREAD".into()],
            rebar: vec![
                // thesis Table 3.1 cords (calibrated moduli of section 3.3.3)
                rebar("carcass ply", 13.0e9, 0.3, 1500.0, 0.41e-6, 0.97e-3, 90.0),
                rebar("belt 1", 193.4e9, 0.3, 6500.0, 0.20e-6, 1.14e-3, 20.0),
                rebar("belt 2", 193.4e9, 0.3, 6500.0, 0.20e-6, 1.14e-3, -20.0),
            ],
            mesh2d,
            mesh3d: Some(mesh3d),
        }
    }
}
