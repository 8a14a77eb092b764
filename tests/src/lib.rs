//! Helpers of the workspace integration tests (stages chained through their state files).

use std::path::PathBuf;

/// A fresh, empty scratch directory for one test.
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("roadgrip-chain-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create scratch directory");
    dir
}

/// The tire-mesh stage on the PIARC 165R15 preset (its default density) into `out`.
pub fn piarc_mesh(out: PathBuf) {
    let args = roadgrip_tiremesh::cli::Args {
        command: None,
        spec: None,
        preset: Some("piarc-165r15".into()),
        groove_depth: None,
        segments: None,
        contact_arc: None,
        material: None,
        inflation: None,
        out: Some(out),
    };
    roadgrip_tiremesh::cli::run(&args).expect("tire-mesh on the PIARC preset");
}
