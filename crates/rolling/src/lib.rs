//! roadgrip-rolling: steady-state rolling of the tire (thesis 4.2.1.1), the way a steady-state
//! transport analysis does it: the mesh stays put around the axle while the material flows
//! through it along the circumferential rings of the revolved mesh.
//!
//! Frame and conventions (the axle frame of the tire mesh): x forward, y along the axle, z up,
//! the axle on the y axis, the road below. The vehicle moves at V along the heading; in the
//! axle frame the road moves at -V (cos alpha, sin alpha, 0). The tire spins at omega > 0 about
//! +y, so a material point at the bottom moves backwards (-x) at omega r, and material flows
//! towards decreasing section angle theta (x = r sin theta, z = -r cos theta). Slip ratio
//! kappa = (V - omega R_e) / V (thesis eq. 7.89; > 0 braking), R_e = V / omega_free.
//!
//! Reading order: [`streamline`] and [`points`] (the rings as streamlines), [`inertia`]
//! (convective inertia), [`transport`] (viscoelastic history along the rings), [`friction`]
//! (frictional contact along the tread rings), [`problem`] (the residual and tangent),
//! [`krylov`], [`preconditioner`] and [`newton_krylov`] (the solver), [`steady`] (operating points, free rolling),
//! [`stage`] (the `tire-roll steady` stage: config, run, outputs).

pub mod cli;
pub mod contact_schur;
pub mod drive;
pub mod friction;
pub mod inertia;
pub mod newton_krylov;
pub mod output;
pub mod points;
pub mod preconditioner;
pub mod problem;
pub mod section;
pub mod stage;
pub mod steady;
pub mod streamline;
pub mod transient;
pub mod transport;
