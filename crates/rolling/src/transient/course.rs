//! The course of a transient run: the tire rolls `settle` on the smooth road (the explicit
//! model finds its own equilibrium from the steady state it starts from), then over the
//! textured stretch of `length` laid in the plane road, and on until its contact patch has
//! left it.
//!
//! The road moves at -V (cos alpha, sin alpha) past the axle, so the road point under the axle
//! at time t is s = V cos(alpha) t along the texture's x (its grid origin under the axle at
//! t = 0). With the contact patch reaching a ahead of and behind the axle, the texture lies on
//! s in [a + settle, a + settle + length] (faded in and out over `ramp` at both ends); the
//! patch's centre is on the full texture for s in [a + settle + ramp, a + settle + length -
//! ramp] (the averaging window), and the run ends when the patch's rear has left the texture,
//! s = 2 a + settle + length.
//!
//! The texture's heights are taken about their mean: the smooth road continues the texture's
//! mean plane, and the load servo finds the height at which the texture carries the load.

use roadgrip_mechanics::road::{HeightField, Placement, Road, Window};
use roadgrip_state::surface::Surface;
use roadgrip_state::StateError;

/// Where the texture lies and when the run is where.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Course {
    /// Smooth road before the texture, m.
    pub settle_m: f64,
    /// Length of the textured stretch, m.
    pub length_m: f64,
    /// Half-length of the contact patch, m.
    pub patch_half_m: f64,
    /// Fade of the texture at its ends, m.
    pub ramp_m: f64,
    /// Speed of the road along the texture's x, V cos(alpha), m/s.
    pub speed_m_s: f64,
}

impl Course {
    /// A course of `length` after `settle` for a patch of half-length `patch_half` at road speed
    /// `speed` (along the texture); the fade is 10 mm or a fifth of the length if shorter.
    pub fn new(settle_m: f64, length_m: f64, patch_half_m: f64, speed_m_s: f64) -> Self {
        Course {
            settle_m,
            length_m,
            patch_half_m,
            ramp_m: (0.2 * length_m).min(0.01),
            speed_m_s,
        }
    }

    /// The texture's stretch of road.
    pub fn window(&self) -> Window {
        let from = self.patch_half_m + self.settle_m;
        Window {
            from_m: from,
            to_m: from + self.length_m,
            ramp_m: self.ramp_m,
        }
    }

    /// The time the patch's centre is on the full texture: (start, end), s.
    pub fn averaging_s(&self) -> [f64; 2] {
        let w = self.window();
        [
            (w.from_m + self.ramp_m) / self.speed_m_s,
            (w.to_m - self.ramp_m) / self.speed_m_s,
        ]
    }

    /// The time the patch's rear leaves the texture: the end of the run, s.
    pub fn end_s(&self) -> f64 {
        (self.window().to_m + self.patch_half_m) / self.speed_m_s
    }

    /// The road: `surface` (heights about their mean, repeated beyond its extent, centred on
    /// the axle across) in the plane z = `z0_m`, on this course's stretch; `context` names the
    /// file.
    pub fn road(&self, surface: &Surface, z0_m: f64, context: &str) -> Result<Road, StateError> {
        let mut s = surface.clone();
        let mean = s.heights_m.iter().sum::<f64>() / s.heights_m.len().max(1) as f64;
        s.heights_m.iter_mut().for_each(|h| *h -= mean);
        let (_, width) = s.extent_m();
        let placement = Placement {
            origin_m: [0.0, -0.5 * width],
            tiled: true,
        };
        let mut field = HeightField::new(s, placement, z0_m, context)?;
        field.window = Some(self.window());
        Ok(Road::HeightField(Box::new(field)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn test_the_patch_centre_is_on_the_texture_in_the_averaging_window() {
        let c = Course::new(0.04, 0.2, 0.055, 19.44);
        let w = c.window();
        let [t0, t1] = c.averaging_s();
        // the centre (s = V t) is past the fade at t0 and before it at t1
        assert!((c.speed_m_s * t0 - (w.from_m + w.ramp_m)).abs() < 1e-12);
        assert!((c.speed_m_s * t1 - (w.to_m - w.ramp_m)).abs() < 1e-12);
        // the rear of the patch leaves the texture at the end
        assert!((c.speed_m_s * c.end_s() - c.patch_half_m - w.to_m).abs() < 1e-12);
        assert!(t0 < t1 && t1 < c.end_s());
    }
}
