//! The road as a rigid surface below the tire, in the axle frame (x rolling direction, y the
//! axle, z up): a plane, or a measured or synthetic texture (a `surface` height field) placed
//! under the tire. The road moves rigidly with its reference node, whose displacement
//! `w = (w_x, w_y, w_z)` is an unknown of the model (today only w_z is free: the wheel load is
//! reached by load control on it).
//!
//! Both kinds are a height function over the road plane, z_road(x, y) = z0 + w_z + h(x - o_x -
//! w_x, y - o_y - w_y) (h = 0 for the plane), so a query is a lookup, never a search: cheap
//! enough for an explicit step at every contact node.
//!
//! The gap of a point x against the road is its height above the tangent plane of the road
//! below it, measured along the normal: g = (x_3 - z_road(x_1, x_2)) n_3, with the upward unit
//! normal n = (-h_x, -h_y, 1) / sqrt(1 + h_x^2 + h_y^2) (thesis eq. 4.16-4.17: g < 0 is
//! penetration). For the plane g = x_3 - z0 - w_z and n = e_z exactly. Its derivatives are
//! dg/dx = n (exact for the plane; for a textured road up to the curvature term
//! (x_3 - z_road) dn_3/dx, of the order of the penetration times the curvature) and
//! dg/dw_z = -n_3 ([`Road::gap_and_normal`] returns both).

use roadgrip_state::surface::Surface;
use roadgrip_state::StateError;

/// Where a height field lies under the tire.
#[derive(Debug, Clone, PartialEq)]
pub struct Placement {
    /// Axle-frame (x, y) of the surface's grid origin (its node (0, 0)), m.
    pub origin_m: [f64; 2],
    /// Repeat the field beyond its extent (a periodic field repeats by itself; a scan with
    /// this set wraps at its last node, seam included).
    pub tiled: bool,
}

/// A stretch of plane road with the texture laid in it: the texture lies between `from_m` and
/// `to_m` of the field's own x (grid coordinate, m), faded in and out linearly over `ramp_m`
/// at both ends (h_eff = rho(s) h, dh_eff/ds = rho h_s + rho' h), and the road is the plane
/// z = z0 elsewhere, so a tire rolls onto the texture and off it again.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Window {
    pub from_m: f64,
    pub to_m: f64,
    pub ramp_m: f64,
}

impl Window {
    /// The fade rho(s) in [0, 1] and its slope d rho / ds (1/m).
    #[inline]
    pub fn fade(&self, s: f64) -> (f64, f64) {
        if s <= self.from_m || s >= self.to_m {
            (0.0, 0.0)
        } else if self.ramp_m > 0.0 && s < self.from_m + self.ramp_m {
            ((s - self.from_m) / self.ramp_m, 1.0 / self.ramp_m)
        } else if self.ramp_m > 0.0 && s > self.to_m - self.ramp_m {
            ((self.to_m - s) / self.ramp_m, -1.0 / self.ramp_m)
        } else {
            (1.0, 0.0)
        }
    }
}

/// A textured road: a `surface` height field placed in the axle frame.
#[derive(Debug, Clone, PartialEq)]
pub struct HeightField {
    pub surface: Surface,
    pub placement: Placement,
    /// Height of the field's zero in the axle frame before the road moves, m.
    pub z0_m: f64,
    /// Where along its x the texture lies in a plane road (`None`: everywhere).
    pub window: Option<Window>,
}

/// The road surface.
#[derive(Debug, Clone, PartialEq)]
pub enum Road {
    /// The plane z = z0 + w_z (normal +z).
    Plane { z0_m: f64 },
    /// The texture z = z0 + w_z + h(x - o_x - w_x, y - o_y - w_y).
    HeightField(Box<HeightField>),
}

/// The road below one point: signed normal gap (m, negative where the point penetrates),
/// upward unit normal, and dg/dw_z (the derivative of the gap by the road's vertical dof).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoadPoint {
    pub gap_m: f64,
    pub normal: [f64; 3],
    pub dgap_dw: f64,
}

impl HeightField {
    /// Place `surface` (checked) with its grid origin at `origin_m` and its zero at `z0_m`;
    /// `context` names the file.
    pub fn new(
        surface: Surface,
        placement: Placement,
        z0_m: f64,
        context: &str,
    ) -> Result<Self, StateError> {
        surface.validate(context)?;
        if !(placement.origin_m.iter().all(|v| v.is_finite()) && z0_m.is_finite()) {
            return Err(StateError::invalid(
                context,
                "placement",
                "origin and height must be finite lengths in m",
            ));
        }
        Ok(HeightField {
            surface,
            placement,
            z0_m,
            window: None,
        })
    }

    /// Height h (m, relative to z0) and slopes h_x, h_y at grid coordinates (s, t), m, faded
    /// by the window where there is one.
    #[inline]
    fn height_and_slope(&self, s: f64, t: f64) -> (f64, f64, f64) {
        match &self.window {
            None => self.texture(s, t),
            Some(w) => {
                let (rho, drho) = w.fade(s);
                if rho == 0.0 {
                    return (0.0, 0.0, 0.0);
                }
                let (h, hx, hy) = self.texture(s, t);
                (rho * h, rho * hx + drho * h, rho * hy)
            }
        }
    }

    /// The texture's height and slopes at grid coordinates (s, t), m.
    #[inline]
    fn texture(&self, s: f64, t: f64) -> (f64, f64, f64) {
        let f = &self.surface;
        let (s, t) = if self.placement.tiled && !f.periodic {
            let (lx, ly) = f.extent_m();
            (
                if f.nx > 1 { s.rem_euclid(lx) } else { s },
                if f.ny > 1 { t.rem_euclid(ly) } else { t },
            )
        } else {
            (s, t)
        };
        f.height_and_slope(s, t)
    }
}

impl Road {
    /// Height of the road's zero before it moves, m.
    pub fn z0_m(&self) -> f64 {
        match self {
            Road::Plane { z0_m } => *z0_m,
            Road::HeightField(f) => f.z0_m,
        }
    }

    /// Gap and normal of the point `x` (axle frame, m) against the road displaced by `w` (m).
    #[inline]
    pub fn gap_and_normal(&self, x: &[f64; 3], w: &[f64; 3]) -> RoadPoint {
        match self {
            Road::Plane { z0_m } => RoadPoint {
                gap_m: x[2] - (z0_m + w[2]),
                normal: [0.0, 0.0, 1.0],
                dgap_dw: -1.0,
            },
            Road::HeightField(f) => {
                let s = x[0] - f.placement.origin_m[0] - w[0];
                let t = x[1] - f.placement.origin_m[1] - w[1];
                let (h, hx, hy) = f.height_and_slope(s, t);
                let n3 = 1.0 / (1.0 + hx * hx + hy * hy).sqrt();
                RoadPoint {
                    gap_m: (x[2] - (f.z0_m + w[2] + h)) * n3,
                    normal: [-hx * n3, -hy * n3, n3],
                    dgap_dw: -n3,
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use roadgrip_state::surface::TextureMetrics;
    use std::f64::consts::PI;

    /// A sine texture h = a sin(2 pi x / L) cos(2 pi y / L) sampled on a periodic grid.
    fn sine(a: f64, l: f64, n: usize) -> (Surface, impl Fn(f64, f64) -> (f64, f64, f64)) {
        let d = l / n as f64;
        let k = 2.0 * PI / l;
        let mut heights = Vec::with_capacity(n * n);
        for j in 0..n {
            for i in 0..n {
                heights.push(a * (k * i as f64 * d).sin() * (k * j as f64 * d).cos());
            }
        }
        let surface = Surface {
            source: "sine texture".into(),
            nx: n,
            ny: n,
            dx_m: d,
            dy_m: d,
            periodic: true,
            heights_m: heights,
            metrics: TextureMetrics {
                mpd_m: 0.0,
                etd_m: 0.0,
                rms_height_m: 0.0,
                baseline_m: l,
                segments: 0,
            },
            voids: None,
        };
        let exact = move |x: f64, y: f64| {
            (
                a * (k * x).sin() * (k * y).cos(),
                a * k * (k * x).cos() * (k * y).cos(),
                -a * k * (k * x).sin() * (k * y).sin(),
            )
        };
        (surface, exact)
    }

    #[test]
    fn test_height_field_gap_and_normal_of_a_sine_texture_within_the_bilinear_error() {
        // 1 mm amplitude, 8 mm wavelength (a coarse macrotexture), 64 nodes per wavelength.
        // Bilinear interpolation misses the height by at most (d^2/8)(max|h_xx| + max|h_yy|)
        // = a k^2 d^2 / 4 (0.25 um here: the xy term is reproduced exactly), and each slope
        // by at most (d/2)(max|h_xx| + max|h_xy|) = a k^2 d (0.077); the normal, a function
        // of the slope with derivative at most 1, moves by at most sqrt(2) of that, and its
        // third component, with derivative at most |grad h| <= a k, scales the gap of a point
        // `above` the texture: gap error <= a k^2 d^2 / 4 + |above| a k sqrt(2) a k^2 d.
        let (a, l, n) = (1.0e-3, 8.0e-3, 64);
        let (surface, exact) = sine(a, l, n);
        let d = l / n as f64;
        let k = 2.0 * PI / l;
        let (o, z0) = ([0.013, -0.021], -0.3);
        let road = Road::HeightField(Box::new(
            HeightField::new(
                surface,
                Placement {
                    origin_m: o,
                    tiled: true,
                },
                z0,
                "sine",
            )
            .unwrap(),
        ));
        let w = [1.7e-3, -0.4e-3, 2.0e-3];
        let above_m = 0.1e-3;
        let slope_err = a * k * k * d;
        let h_err = 0.25 * a * k * k * d * d + above_m * a * k * 2f64.sqrt() * slope_err;
        let n_err = 2f64.sqrt() * slope_err;
        let mut worst = (0.0f64, 0.0f64);
        for i in 0..40 {
            for j in 0..40 {
                // points over two wavelengths, 0.1 mm above or below the texture
                let (x, y) = (i as f64 * 0.41e-3 - 3.0e-3, j as f64 * 0.37e-3 + 1.0e-3);
                let (s, t) = (x - o[0] - w[0], y - o[1] - w[1]);
                let (h, hx, hy) = exact(s, t);
                let above = if (i + j) % 2 == 0 { above_m } else { -above_m };
                let z = z0 + w[2] + h + above;
                let q = road.gap_and_normal(&[x, y, z], &w);
                let len = (1.0 + hx * hx + hy * hy).sqrt();
                let n_exact = [-hx / len, -hy / len, 1.0 / len];
                let g_exact = above / len;
                worst.0 = worst.0.max((q.gap_m - g_exact).abs());
                let dn = (0..3)
                    .map(|c| (q.normal[c] - n_exact[c]).powi(2))
                    .sum::<f64>()
                    .sqrt();
                worst.1 = worst.1.max(dn);
                assert!((q.dgap_dw + q.normal[2]).abs() < 1e-15);
            }
        }
        assert!(
            worst.0 <= h_err,
            "gap error {:.3e} m > {h_err:.3e}",
            worst.0
        );
        assert!(
            worst.1 <= n_err,
            "normal error {:.3e} > {n_err:.3e}",
            worst.1
        );
        // the bounds are not so loose that any interpolant would pass
        assert!(
            worst.0 > 0.05 * h_err && worst.1 > 0.05 * n_err,
            "{worst:?}"
        );
    }

    #[test]
    fn test_plane_road_gap_is_height_above_the_moved_plane() {
        let road = Road::Plane { z0_m: -0.3 };
        let q = road.gap_and_normal(&[0.1, 0.2, -0.29], &[0.5, 0.5, 0.004]);
        assert!((q.gap_m - 0.006).abs() < 1e-15);
        assert_eq!(q.normal, [0.0, 0.0, 1.0]);
        assert_eq!(q.dgap_dw, -1.0);
    }
}
