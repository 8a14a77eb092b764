//! Helpers of the workspace integration tests (stages chained through their state files).

use std::path::{Path, PathBuf};

/// A fresh, empty scratch directory for one test.
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("roadgrip-chain-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create scratch directory");
    dir
}

/// The tire-mesh stage on the PIARC 165R15 preset (its default density) into `out`.
pub fn piarc_mesh(out: PathBuf) {
    use roadgrip_tiremesh::stage::{run, Config, Source};
    run(&Config::new(Source::Preset("piarc-165r15".into())), &out)
        .expect("tire-mesh on the PIARC preset");
}

/// The static footprint of the coarse PIARC 165R15 (24 segments, 16 mm section elements: about
/// 20 000 unknowns, the footprint within 1 % of the default mesh's) at 200 kPa and `load_n`
/// with the rubber `material`, written by the tire-static stage into `dir/tire-static`.
pub fn coarse_piarc_footprint(dir: &Path, material: &Path, load_n: f64) -> PathBuf {
    use roadgrip_structure::stage::{run, Case, Config, TireSource};
    let fp_dir = dir.join("tire-static");
    let mut case = Case::new(TireSource::Preset("piarc-165r15".into()));
    case.material = Some(material.to_path_buf());
    case.segments = Some(24);
    case.element_size_m = Some(0.016);
    let cfg = Config {
        case,
        loads_n: vec![load_n],
    };
    run(&cfg, &fp_dir, Some(&roadgrip_chain::TireMesher)).expect("tire-static on the coarse PIARC");
    fp_dir
}

/// The prony-fit stage on the embedded synthetic DSR set, as `roadgrip run` calls it (shear,
/// T_ref 30 C), into `dir`; returns the path of its `material.ron`.
pub fn embedded_material(dir: &Path) -> PathBuf {
    use roadgrip_prony::csv_input::ModulusKind;
    use roadgrip_prony::stage::{run, Config, Data};
    let mut cfg = Config::new(Data::Embedded);
    cfg.modulus = Some(ModulusKind::Shear);
    cfg.fit.t_ref_c = Some(30.0);
    run(&cfg, dir).expect("prony-fit on the embedded set");
    dir.join("material.ron")
}
