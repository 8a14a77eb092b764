//! Trilinear 8-node hexahedron on [-1, 1]^3 (Abaqus C3D8 ordering: nodes 1-4 counter-clockwise
//! on the face zeta = -1, nodes 5-8 above them).

use super::{Reference, ShapeEval};

pub struct Hex8;

const NODES: [[f64; 3]; 8] = [
    [-1.0, -1.0, -1.0],
    [1.0, -1.0, -1.0],
    [1.0, 1.0, -1.0],
    [-1.0, 1.0, -1.0],
    [-1.0, -1.0, 1.0],
    [1.0, -1.0, 1.0],
    [1.0, 1.0, 1.0],
    [-1.0, 1.0, 1.0],
];

const G: f64 = 0.577_350_269_189_625_8; // 1/sqrt(3)
static GAUSS: [([f64; 3], f64); 8] = [
    ([-G, -G, -G], 1.0),
    ([G, -G, -G], 1.0),
    ([G, G, -G], 1.0),
    ([-G, G, -G], 1.0),
    ([-G, -G, G], 1.0),
    ([G, -G, G], 1.0),
    ([G, G, G], 1.0),
    ([-G, G, G], 1.0),
];

/// The one-point rule at the centre (mean dilatation, selective reduced integration).
pub static CENTRE: [([f64; 3], f64); 1] = [([0.0, 0.0, 0.0], 8.0)];

impl Hex8 {
    /// Local nodes of the faces S1..S6 (Abaqus C3D8 face numbering), each ordered so that its
    /// right-hand normal points out of the element (the reverse of the Abaqus listing 1-2-3-4,
    /// 5-8-7-6, ..., whose normal points in). Every mesher and model takes its faces from here.
    pub const FACES: [[usize; 4]; 6] = [
        [0, 3, 2, 1],
        [4, 5, 6, 7],
        [0, 1, 5, 4],
        [1, 2, 6, 5],
        [2, 3, 7, 6],
        [3, 0, 4, 7],
    ];
}

impl Reference<8, 3> for Hex8 {
    /// N_a = (1 + xi xi_a)(1 + eta eta_a)(1 + zeta zeta_a) / 8
    fn eval(xi: &[f64; 3]) -> ShapeEval<8, 3> {
        let mut n = [0.0; 8];
        let mut dn = [[0.0; 3]; 8];
        for (a, p) in NODES.iter().enumerate() {
            let f = [1.0 + xi[0] * p[0], 1.0 + xi[1] * p[1], 1.0 + xi[2] * p[2]];
            n[a] = 0.125 * f[0] * f[1] * f[2];
            dn[a] = [
                0.125 * p[0] * f[1] * f[2],
                0.125 * f[0] * p[1] * f[2],
                0.125 * f[0] * f[1] * p[2],
            ];
        }
        ShapeEval { n, dn }
    }
    fn gauss() -> &'static [([f64; 3], f64)] {
        &GAUSS
    }
    fn nodes() -> &'static [[f64; 3]; 8] {
        &NODES
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn reference_checks() {
        super::super::checks::check::<super::Hex8, 8, 3>(8.0);
    }

    #[test]
    fn faces_point_out_of_the_element() {
        use super::super::checks::outward;
        use super::{Hex8, NODES};
        for f in &Hex8::FACES {
            outward(&NODES, f);
        }
    }
}
