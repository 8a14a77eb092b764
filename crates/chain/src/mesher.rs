//! The tire-mesh stage behind the structure stage's [`Mesher`] interface, so tire-static can
//! mesh a `--preset` or a specification in memory when the chain calls it.

use roadgrip_state::tire::TireSpec;
use roadgrip_state::tire_mesh::TireMesh;
use roadgrip_structure::cli::Mesher;
use roadgrip_tiremesh::mesh::{build, RevolveOptions};
use std::path::Path;

/// The tire-mesh stage as a mesher.
pub struct TireMesher;

impl Mesher for TireMesher {
    fn preset(&self, name: &str) -> Result<(TireSpec, String), String> {
        roadgrip_tiremesh::presets::preset(name)
            .map(|(s, t)| (s, t.to_string()))
            .map_err(|e| e.to_string())
    }
    fn parse_spec(&self, path: &Path, text: &str) -> Result<TireSpec, String> {
        roadgrip_tiremesh::presets::parse_spec(path, text).map_err(|e| e.to_string())
    }
    fn mesh(&self, spec: &TireSpec) -> Result<TireMesh, String> {
        build(spec, RevolveOptions::from(&spec.mesh))
            .map(|(m, _)| m)
            .map_err(|e| e.to_string())
    }
}
