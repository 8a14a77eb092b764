//! The `hydroplane tire` stage: a typed [`Config`] (SI numbers, paths) and [`run_to_dir`],
//! which reads the footprint (and the tire mesh it names) and the rubber's material, runs the
//! coupled water film and FE tire at each speed ([`crate::point`]), locates the hydroplaning
//! speed and writes the files ([`crate::output`]).
//!
//! The rubber: by default its shear relaxation modulus G(t_c) at the contact time
//! t_c = L / V of a tread element passing the footprint (L the footprint length, at the
//! footprint's temperature, the material's WLF): at 80 km/h on the PIARC's 167 mm footprint,
//! 7.5 ms.
//! `Rubber::Footprint` keeps the footprint's own modulus (the tire exactly as tire-static
//! left it: the rigid-limit check).
//!
//! Hydroplaning speed (thesis 7.2.2): where the contact force W - L(V) falls to zero,
//! interpolated linearly in V^2 (lift grows as V^2) between the last speed with contact and
//! the first without; without a bracket, extrapolated linearly in V^2 from the two highest
//! speeds (the coupled lift grows faster than V^2 as the tire gives way, so a fitted
//! L = a V^2 would place it too high), or by L = a V^2 from a single speed; the summary
//! says which.

use crate::error::Error;
use crate::output;
use crate::point::{run_point, PointInputs, PointRun};
use crate::scheme::Options;
use roadgrip_state::footprint::Footprint;
use roadgrip_state::hydro::CoupledPoint;
use roadgrip_state::material::Material;
use roadgrip_state::provenance::ProvenanceBuilder;
use roadgrip_state::summary::Summary;
use roadgrip_state::tire_mesh::TireMesh;
use roadgrip_state::{read_document, Document, InputFile};
use std::path::{Path, PathBuf};

/// The tire's rubber.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Rubber {
    /// The material's G(t_c) at the contact time of each speed.
    ContactTime,
    /// The footprint's shear modulus.
    Footprint,
}

/// Everything a `hydroplane tire` run needs (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    pub footprint: PathBuf,
    pub material: PathBuf,
    /// Water film depth, m.
    pub water_depth: f64,
    /// Water speeds, m/s.
    pub speeds: Vec<f64>,
    /// Slip ratio in [0, 1] (1: locked wheel).
    pub slip_ratio: f64,
    /// Slip angle, deg (only 0 is built: the half water box needs the symmetric flow).
    pub slip_angle_deg: f64,
    /// A textured road (`surface` state; not built yet).
    pub surface: Option<PathBuf>,
    /// Cell size, m.
    pub cell: f64,
    pub rubber: Rubber,
    pub coupling: Options,
    pub quiet: bool,
    pub plots: bool,
}

/// Largest cell, m: coarser cells do not see the footprint's few centimetres.
pub const MAX_CELL: f64 = 0.01;

impl Config {
    /// Refuse impossible inputs before any work.
    pub fn validate(&self) -> Result<(), Error> {
        let positive = |field: &str, v: f64| {
            if v > 0.0 && v.is_finite() {
                Ok(())
            } else {
                Err(Error::input(field, format!("must be > 0, got {v}")))
            }
        };
        positive("--water-depth", self.water_depth)?;
        positive("--cell", self.cell)?;
        if self.speeds.is_empty() {
            return Err(Error::input("--speeds", "needs one or more speeds > 0"));
        }
        for &v in &self.speeds {
            positive("--speeds", v)?;
        }
        if !(0.0..=1.0).contains(&self.slip_ratio) {
            return Err(Error::input(
                "--slip-ratio",
                format!(
                    "{}: a slip ratio lies in [0, 1] (0 free rolling, 1 locked)",
                    self.slip_ratio
                ),
            ));
        }
        if !self.slip_angle_deg.is_finite() || self.slip_angle_deg.abs() > 45.0 {
            return Err(Error::input(
                "--slip-angle",
                format!(
                    "{} deg: a slip angle lies within +-45 deg",
                    self.slip_angle_deg
                ),
            ));
        }
        if self.slip_angle_deg != 0.0 {
            return Err(Error::input(
                "--slip-angle",
                "not built yet: the water box holds half the tire behind its centre plane, \
                 which needs the symmetric flow of zero slip angle",
            ));
        }
        if let Some(s) = &self.surface {
            return Err(Error::input(
                "--surface",
                format!(
                    "{}: a textured road under the water film is not built yet (the water \
                     solver's floor is the plane pavement)",
                    s.display()
                ),
            ));
        }
        if self.cell > MAX_CELL {
            return Err(Error::input(
                "--cell",
                format!(
                    "{:.1} mm: at most {:.0} mm (the footprint is a few cells long at that)",
                    self.cell * 1e3,
                    MAX_CELL * 1e3
                ),
            ));
        }
        if self.water_depth > 0.05 {
            return Err(Error::input(
                "--water-depth",
                "must be at most 50 mm (the box height)",
            ));
        }
        let c = &self.coupling;
        positive("--flow-throughs", c.flow_throughs)?;
        positive("--tolerance", c.tolerance)?;
        if c.max_iterations == 0 {
            return Err(Error::input("--max-iterations", "must be at least 1"));
        }
        Ok(())
    }
}

/// The inputs read and checked.
pub struct Inputs {
    pub footprint: Footprint,
    pub mesh: TireMesh,
    pub material: Material,
}

/// Read the footprint, its mesh and the material; record them in the provenance.
pub fn read_inputs(cfg: &Config, prov: &mut ProvenanceBuilder) -> Result<Inputs, Error> {
    let ctx = cfg.footprint.display().to_string();
    let fp: Document<Footprint> = read_document(&cfg.footprint)?;
    fp.payload.validate(&ctx)?;
    prov.input(InputFile::hash(&cfg.footprint)?);
    let fp = fp.payload;
    if !(fp.result.load_n > 0.0 && fp.result.area_m2 > 0.0 && fp.result.length_m > 0.0) {
        return Err(Error::input(
            &ctx,
            "result: the footprint has no wheel load in contact (load_n, area_m2, length_m > 0)",
        ));
    }
    let mesh_file = fp.mesh_file.as_deref().ok_or_else(|| {
        Error::input(
            &ctx,
            "mesh_file: the footprint names no tire mesh (a synthetic footprint, or one from \
             before version 2); the deforming tire needs tire-static's footprint",
        )
    })?;
    let dir = cfg.footprint.parent().unwrap_or(Path::new("."));
    let mesh_path = dir.join(mesh_file);
    let mesh: Document<TireMesh> = read_document(&mesh_path)?;
    mesh.payload.validate(&mesh_path.display().to_string())?;
    prov.input(InputFile::hash(&mesh_path)?);
    let n3 = mesh.payload.mesh3d.as_ref().map_or(0, |m| m.nodes.len());
    if fp.deformed_nodes_m.len() != n3 {
        return Err(Error::input(
            &ctx,
            format!(
                "deformed_nodes_m: {} nodes, but its mesh {} has {n3}: a footprint of another mesh",
                fp.deformed_nodes_m.len(),
                mesh_path.display()
            ),
        ));
    }
    let mat: Document<Material> = read_document(&cfg.material)?;
    mat.payload.validate(&cfg.material.display().to_string())?;
    prov.input(InputFile::hash(&cfg.material)?);
    Ok(Inputs {
        footprint: fp,
        mesh: mesh.payload,
        material: mat.payload,
    })
}

/// The rubber's shear modulus at speed `v` (m/s), Pa.
pub fn shear_modulus(cfg: &Config, inp: &Inputs, v: f64) -> f64 {
    match cfg.rubber {
        Rubber::Footprint => inp.footprint.rubber_shear_modulus_pa,
        Rubber::ContactTime => inp.material.relaxation_at(
            inp.footprint.result.length_m / v,
            inp.footprint.temperature_c,
        ),
    }
}

/// The hydroplaning speed (m/s) of `points` for wheel load `load` (N) and how it was found.
pub fn hydroplaning_speed(points: &[CoupledPoint], load: f64) -> (Option<f64>, &'static str) {
    let mut p: Vec<&CoupledPoint> = points.iter().collect();
    p.sort_by(|a, b| a.speed_m_s.total_cmp(&b.speed_m_s));
    let c = |q: &CoupledPoint| load - q.lift_n;
    match p.iter().position(|q| c(q) <= 0.0 || q.hydroplaned) {
        Some(0) => (Some(p[0].speed_m_s), "at or below the lowest speed run"),
        Some(i) => {
            let (a, b) = (p[i - 1], p[i]);
            let (ca, cb) = (c(a), c(b).min(0.0));
            let (va2, vb2) = (a.speed_m_s.powi(2), b.speed_m_s.powi(2));
            let t = ca / (ca - cb);
            (Some((va2 + t * (vb2 - va2)).sqrt()), "interpolated")
        }
        None if p.len() >= 2 => {
            // the lift grows faster than V^2 as the tire gives way: follow the last two speeds
            let (a, b) = (p[p.len() - 2], p[p.len() - 1]);
            let (va2, vb2) = (a.speed_m_s.powi(2), b.speed_m_s.powi(2));
            let slope = (c(b) - c(a)) / (vb2 - va2);
            if slope < 0.0 {
                (
                    Some((vb2 - c(b) / slope).sqrt()),
                    "extrapolated linearly in V^2 from the two highest speeds",
                )
            } else {
                (None, "the contact force does not fall with speed")
            }
        }
        None => {
            let q = p[0];
            if q.lift_n > 0.0 {
                (
                    Some(q.speed_m_s * (load / q.lift_n).sqrt()),
                    "extrapolated by lift = a V^2 from one speed",
                )
            } else {
                (None, "no lift")
            }
        }
    }
}

/// Run every speed and write the run's files into `out`.
pub fn run_to_dir(cfg: &Config, out: &Path) -> Result<Summary, Error> {
    cfg.validate()?;
    let mut prov = ProvenanceBuilder::new("hydroplane tire", env!("CARGO_PKG_VERSION"));
    prov.parameter("water_depth_m", cfg.water_depth)
        .parameter("speeds_m_s", format!("{:?}", cfg.speeds))
        .parameter("slip_ratio", cfg.slip_ratio)
        .parameter("cell_m", cfg.cell)
        .parameter("rubber", format!("{:?}", cfg.rubber))
        .parameter("coupling", format!("{:?}", cfg.coupling));
    let inp = read_inputs(cfg, &mut prov)?;
    roadgrip_state::atomic::create_dir(out)?;
    let mut speeds = cfg.speeds.clone();
    speeds.sort_by(f64::total_cmp);
    let ctx = cfg.footprint.display().to_string();
    let mut runs: Vec<PointRun> = Vec::new();
    let mut failure = None;
    for &v in &speeds {
        let vtu = out.join(output::stem("tire", v) + ".vtu");
        let pi = PointInputs {
            footprint: &inp.footprint,
            mesh: &inp.mesh,
            context: &ctx,
            speed_m_s: v,
            slip_ratio: cfg.slip_ratio,
            shear_modulus_pa: shear_modulus(cfg, &inp, v),
            water_depth_m: cfg.water_depth,
            cell_m: cfg.cell,
            coupling: &cfg.coupling,
            quiet: cfg.quiet,
            tire_vtu: &vtu,
        };
        if !cfg.quiet {
            eprintln!("hydroplane tire: {:.0} km/h", v * 3.6);
        }
        match run_point(&pi) {
            Ok(r) => {
                if !cfg.quiet {
                    let p = &r.point;
                    eprintln!(
                        "hydroplane tire: {:.0} km/h: lift {:.0} N, contact {:.0} N, {} passes{}",
                        v * 3.6,
                        p.lift_n,
                        p.contact_force_n,
                        p.iterations,
                        if p.converged { "" } else { " (not converged)" }
                    );
                }
                output::write_point(&r, out, cfg.plots)?;
                runs.push(r);
            }
            Err(e) => {
                failure = Some(e);
                break;
            }
        }
    }
    let head = output::Headline::of(&inp, &runs);
    output::write_run(cfg, &inp, &runs, &head, failure.as_ref(), out, prov)?;
    let summary = output::summary(cfg, &inp, &runs, &head, failure.as_ref());
    summary.write(&out.join("summary.csv"))?;
    match failure {
        Some(e) => Err(e),
        None => Ok(summary),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(v: f64, lift: f64, hydroplaned: bool) -> CoupledPoint {
        CoupledPoint {
            speed_m_s: v,
            omega_rad_s: v / 0.28,
            slip_ratio: 0.0,
            rubber_shear_modulus_pa: 1e6,
            lift_n: lift,
            applied_lift_n: lift,
            drag_n: 0.0,
            fx_n: 0.0,
            fy_n: 0.0,
            contact_force_n: 4000.0 - lift,
            axle_load_n: 4000.0,
            contact_area_m2: 0.01,
            wetted_fraction: 0.0,
            min_gap_m: 0.0,
            iterations: 3,
            converged: true,
            lift_residual: 0.0,
            hydroplaned,
        }
    }

    #[test]
    fn test_hydroplaning_speed_is_interpolated_in_the_square_of_the_speed() {
        // lift = 10 V^2: contact vanishes at V = 20 m/s
        let pts = [
            point(22.0, 4840.0, true),
            point(15.0, 2250.0, false),
            point(18.0, 3240.0, false),
        ];
        let (v, how) = hydroplaning_speed(&pts, 4000.0);
        assert_eq!(how, "interpolated");
        assert!((v.unwrap() - 20.0).abs() < 1e-9, "{v:?}");
    }

    #[test]
    fn test_hydroplaning_speed_beyond_the_speeds_is_extrapolated_and_says_so() {
        // contact 4000 - lift falls linearly in V^2: 3000 at 10 m/s, 1750 at 15 m/s, so it
        // vanishes at V^2 = 225 + 1750 / 10 = 400
        let pts = [point(10.0, 1000.0, false), point(15.0, 2250.0, false)];
        let (v, how) = hydroplaning_speed(&pts, 4000.0);
        assert!(how.starts_with("extrapolated linearly"), "{how}");
        assert!((v.unwrap() - 20.0).abs() < 1e-9);
        let (v, how) = hydroplaning_speed(&pts[..1], 4000.0);
        assert!(how.ends_with("one speed"), "{how}");
        assert!((v.unwrap() - 20.0).abs() < 1e-9);
        let (v, how) = hydroplaning_speed(&[point(30.0, 5000.0, true)], 4000.0);
        assert_eq!((v, how), (Some(30.0), "at or below the lowest speed run"));
    }

    fn config() -> Config {
        Config {
            footprint: "fp/footprint.ron".into(),
            material: "mat/material.ron".into(),
            water_depth: 0.007,
            speeds: vec![22.0],
            slip_ratio: 0.0,
            slip_angle_deg: 0.0,
            surface: None,
            cell: 0.004,
            rubber: Rubber::ContactTime,
            coupling: Options::default(),
            quiet: true,
            plots: false,
        }
    }

    #[test]
    fn test_impossible_and_unbuilt_inputs_are_refused_with_their_option() {
        assert!(config().validate().is_ok());
        let cases: Vec<(Config, &str)> = vec![
            (
                Config {
                    slip_ratio: 1.2,
                    ..config()
                },
                "--slip-ratio",
            ),
            (
                Config {
                    slip_ratio: -0.1,
                    ..config()
                },
                "--slip-ratio",
            ),
            (
                Config {
                    slip_angle_deg: 5.0,
                    ..config()
                },
                "not built yet",
            ),
            (
                Config {
                    surface: Some("s.ron".into()),
                    ..config()
                },
                "--surface",
            ),
            (
                Config {
                    cell: 0.02,
                    ..config()
                },
                "--cell",
            ),
            (
                Config {
                    speeds: vec![-3.0],
                    ..config()
                },
                "--speeds",
            ),
            (
                Config {
                    water_depth: 0.0,
                    ..config()
                },
                "--water-depth",
            ),
        ];
        for (c, needle) in cases {
            let e = c.validate().unwrap_err().to_string();
            assert!(e.contains(needle), "{needle}: {e}");
        }
    }
}
