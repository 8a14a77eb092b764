//! Linear 6-node wedge (triangular prism): triangle coordinates (xi, eta) with xi, eta >= 0,
//! xi + eta <= 1, and zeta in [-1, 1] (Abaqus C3D6 ordering: nodes 1-3 on zeta = -1
//! counter-clockwise seen from the top face, nodes 4-6 above them).

use super::{Reference, ShapeEval};

pub struct Wedge6;

const NODES: [[f64; 3]; 6] = [
    [0.0, 0.0, -1.0],
    [1.0, 0.0, -1.0],
    [0.0, 1.0, -1.0],
    [0.0, 0.0, 1.0],
    [1.0, 0.0, 1.0],
    [0.0, 1.0, 1.0],
];

const G: f64 = 0.577_350_269_189_625_8;
const S: f64 = 1.0 / 6.0;
const T: f64 = 2.0 / 3.0;
/// Three-point triangle rule (degree 2) times two-point Gauss in zeta.
static GAUSS: [([f64; 3], f64); 6] = [
    ([S, S, -G], S),
    ([T, S, -G], S),
    ([S, T, -G], S),
    ([S, S, G], S),
    ([T, S, G], S),
    ([S, T, G], S),
];

/// The one-point rule at the centroid.
pub static CENTRE: [([f64; 3], f64); 1] = [([1.0 / 3.0, 1.0 / 3.0, 0.0], 1.0)];

impl Wedge6 {
    /// Local nodes of the triangular faces S1, S2 (Abaqus C3D6 face numbering), ordered so that
    /// the right-hand normal points out of the element (as [`super::Hex8::FACES`]).
    pub const TRI_FACES: [[usize; 3]; 2] = [[0, 2, 1], [3, 4, 5]];
    /// Local nodes of the quadrilateral faces S3..S5, outward as the triangles.
    pub const QUAD_FACES: [[usize; 4]; 3] = [[0, 1, 4, 3], [1, 2, 5, 4], [2, 0, 3, 5]];
}

impl Reference<6, 3> for Wedge6 {
    /// N = L_k (1 -+ zeta) / 2 with L = (1 - xi - eta, xi, eta).
    fn eval(xi: &[f64; 3]) -> ShapeEval<6, 3> {
        let l = [1.0 - xi[0] - xi[1], xi[0], xi[1]];
        let dl = [[-1.0, -1.0], [1.0, 0.0], [0.0, 1.0]];
        let mut n = [0.0; 6];
        let mut dn = [[0.0; 3]; 6];
        for (half, s) in [(0usize, -1.0f64), (1, 1.0)] {
            let z = 0.5 * (1.0 + s * xi[2]);
            for k in 0..3 {
                let a = 3 * half + k;
                n[a] = l[k] * z;
                dn[a] = [dl[k][0] * z, dl[k][1] * z, 0.5 * s * l[k]];
            }
        }
        ShapeEval { n, dn }
    }
    fn gauss() -> &'static [([f64; 3], f64)] {
        &GAUSS
    }
    fn nodes() -> &'static [[f64; 3]; 6] {
        &NODES
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn reference_checks() {
        super::super::checks::check::<super::Wedge6, 6, 3>(1.0);
    }

    #[test]
    fn faces_point_out_of_the_element() {
        use super::super::checks::outward;
        use super::{Wedge6, NODES};
        for f in &Wedge6::TRI_FACES {
            outward(&NODES, f);
        }
        for f in &Wedge6::QUAD_FACES {
            outward(&NODES, f);
        }
    }
}
