//! The solver's physical and numerical parameters, and the body as the grid sees it.

use crate::grid::Side;
use crate::Error;

/// Physical and numerical parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct Params {
    /// Water density at zero pressure, kg/m^3.
    pub rho0: f64,
    /// Sound speed of the weakly compressible water, m/s.
    pub sound_speed: f64,
    /// Kinematic viscosity, m^2/s (0: inviscid).
    pub viscosity: f64,
    /// Gravity, m/s^2 (acts along minus the vertical axis).
    pub gravity: f64,
    /// Courant number of dt = CFL dx / (c + |u|max), at most 80 % of the acoustic limit
    /// 1/sqrt(2 dim) (see [`Fluid::new`]): 0.4 in 2D, 0.33 in 3D.
    pub cfl: f64,
    /// Lowest (gauge) pressure water can carry before it cavitates, Pa (positive number).
    pub cavitation_pa: f64,
    /// Boundary of each side: `sides[axis][0]` low, `[1]` high.
    pub sides: [[Side; 2]; 3],
}

impl Params {
    pub fn water(sound_speed: f64, sides: [[Side; 2]; 3]) -> Self {
        Params {
            rho0: 1000.0,
            sound_speed,
            viscosity: 0.0,
            gravity: 9.81,
            cfl: 0.4,
            cavitation_pa: 1.0e5,
            sides,
        }
    }

    pub fn validate(&self) -> Result<(), Error> {
        let pos = |name: &str, v: f64| {
            if v > 0.0 && v.is_finite() {
                Ok(())
            } else {
                Err(Error::input(name, format!("must be > 0, got {v}")))
            }
        };
        pos("density", self.rho0)?;
        pos("--sound-speed", self.sound_speed)?;
        pos("cavitation pressure", self.cavitation_pa)?;
        if !(self.viscosity >= 0.0 && self.viscosity.is_finite()) {
            return Err(Error::input("--viscosity", "must be >= 0"));
        }
        if !(self.cfl > 0.0 && self.cfl <= 0.5) {
            return Err(Error::input(
                "Courant number (Params::cfl)",
                "must lie in (0, 0.5]",
            ));
        }
        Ok(())
    }
}

/// A body as the grid sees it: solid fraction, velocity and outward surface normal per cell
/// (filled by [`crate::body::rasterize`]).
#[derive(Debug, Clone, Default)]
pub struct BodyField {
    pub phi: Vec<f64>,
    pub velocity: Vec<[f64; 3]>,
    pub normal: Vec<[f64; 3]>,
    /// Whether the surface moves along its normal (a translating or deforming body); when it
    /// only slides within itself (a tire spinning about a fixed axle, a body at rest) its shape
    /// is fixed in space and no water crosses its faces.
    pub moves_normally: bool,
}
