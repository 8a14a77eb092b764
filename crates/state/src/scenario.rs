//! A scenario for `roadgrip run`: which rubber, tire and pavement, and the operating
//! condition. Paths inside a scenario are relative to the scenario file. Fields a stage adds
//! later are optional, so older scenarios keep working.

use crate::document::parse_ron;
use crate::operating::Operating;
use crate::StateError;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    pub name: String,
    /// Rheometer isotherms (CSV); `None` is the embedded synthetic DSR set of the PIARC tread.
    #[serde(default)]
    pub rheology: Option<PathBuf>,
    /// Modulus measured by the rheometer: "shear" (DSR) or "tensile" (DMA).
    #[serde(default = "default_modulus")]
    pub modulus: String,
    /// Reference temperature of the master curve, degC.
    #[serde(default = "default_tref")]
    pub t_ref_c: f64,
    /// Tire preset name or a tire specification file.
    #[serde(default = "default_tire")]
    pub tire: String,
    /// Asphalt mix name (SMA, UTS, PA, AC-10).
    #[serde(default = "default_mix")]
    pub mix: String,
    /// Seed of every random draw in the run.
    #[serde(default = "default_seed")]
    pub seed: u64,
    pub operating: Operating,
}

fn default_modulus() -> String {
    "shear".into()
}
fn default_tref() -> f64 {
    30.0
}
fn default_tire() -> String {
    "piarc-165r15".into()
}
fn default_mix() -> String {
    "SMA".into()
}
fn default_seed() -> u64 {
    1
}

impl Scenario {
    /// Parse a scenario; `path` names it in errors and anchors relative paths.
    pub fn parse(path: &Path, text: &str) -> Result<Self, StateError> {
        let mut s: Scenario = parse_ron(path, text)?;
        let base = path.parent().unwrap_or(Path::new(""));
        if let Some(r) = &s.rheology {
            if r.is_relative() {
                s.rheology = Some(base.join(r));
            }
        }
        if s.tire.ends_with(".ron") && Path::new(&s.tire).is_relative() {
            s.tire = base.join(&s.tire).display().to_string();
        }
        s.validate(&path.display().to_string())?;
        Ok(s)
    }

    /// Check every field on its own: the name (used as a directory name), the modulus kind,
    /// the reference temperature and the operating condition ([`Operating::validate`]).
    pub fn validate(&self, context: &str) -> Result<(), StateError> {
        check_name(context, &self.name)?;
        if self.modulus != "shear" && self.modulus != "tensile" {
            return Err(StateError::invalid(
                context,
                "modulus",
                "must be \"shear\" or \"tensile\"",
            ));
        }
        if !(self.t_ref_c > -273.15 && self.t_ref_c.is_finite()) {
            return Err(StateError::invalid(
                context,
                "t_ref_c",
                "must be a temperature above -273.15 C",
            ));
        }
        self.operating.validate(&format!("{context}: operating"))
    }

    /// Check what the scenario refers to before the first stage runs, so that a misspelt tire or
    /// mix is refused at once and named as the scenario's field: the rheology file must exist,
    /// and `tire` and `mix` must be known to `tire_known` and `mix_known` (the stage crates that
    /// hold the presets; each returns what is wrong).
    pub fn check_references(
        &self,
        context: &str,
        tire_known: impl Fn(&str) -> Result<(), String>,
        mix_known: impl Fn(&str) -> Result<(), String>,
    ) -> Result<(), StateError> {
        if let Some(r) = self.rheology.as_ref().filter(|r| !r.is_file()) {
            return Err(StateError::invalid(
                context,
                "rheology",
                format!("names {}, which is not a file", r.display()),
            ));
        }
        tire_known(&self.tire).map_err(|problem| {
            StateError::invalid(context, "tire", format!("\"{}\": {problem}", self.tire))
        })?;
        mix_known(&self.mix).map_err(|problem| {
            StateError::invalid(context, "mix", format!("\"{}\": {problem}", self.mix))
        })
    }
}

/// A scenario's name becomes a directory name (`runs/<name>-<time>`): letters, digits, `-`, `_`
/// and `.`, not starting with `.`, so that no name reaches outside the runs directory.
fn check_name(context: &str, name: &str) -> Result<(), StateError> {
    let allowed = |c: char| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.');
    if name.is_empty() || name.starts_with('.') || !name.chars().all(allowed) {
        return Err(StateError::invalid(
            context,
            "name",
            format!(
                "is \"{name}\"; a scenario name is used as a directory name, so it takes letters, digits, '-', '_' and '.' (not first), and no path separators or \"..\""
            ),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn optional_fields_take_defaults_and_paths_are_relative_to_the_file() {
        let text = r#"(name: "x", rheology: Some("r.csv"), operating: (load_n: 4000, inflation_pa: 200000,
            speed_m_s: 19.4, slip_ratio: 0.2, ambient_c: 20, pavement_c: 25))"#;
        let s = Scenario::parse(Path::new("/a/b/s.ron"), text).unwrap();
        assert_eq!(s.rheology, Some(PathBuf::from("/a/b/r.csv")));
        assert_eq!(s.tire, "piarc-165r15");
        assert_eq!(s.operating.contained_air(), 35.0);
    }

    #[test]
    fn a_negative_load_is_refused_with_its_field() {
        let text = r#"(name: "x", operating: (load_n: -1, inflation_pa: 200000,
            speed_m_s: 19.4, slip_ratio: 0.2, ambient_c: 20, pavement_c: 25))"#;
        let e = Scenario::parse(Path::new("s.ron"), text)
            .unwrap_err()
            .to_string();
        assert!(e.contains("s.ron") && e.contains("load_n"), "{e}");
    }

    const OPERATING: &str = "operating: (load_n: 4000, inflation_pa: 200000, speed_m_s: 19.4, slip_ratio: 0.2, ambient_c: 20, pavement_c: 25)";

    #[test]
    fn test_scenario_with_misspelt_field_is_refused_naming_it() {
        for (field, text) in [
            (
                "rheology_file",
                format!(r#"(name: "x", rheology_file: Some("my_dsr.csv"), {OPERATING})"#),
            ),
            (
                "tyre",
                format!(r#"(name: "x", tyre: "astm-e524", {OPERATING})"#),
            ),
            (
                "contained_air_C",
                format!(
                    r#"(name: "x", {})"#,
                    OPERATING.replace(
                        "pavement_c: 25",
                        "pavement_c: 25, contained_air_C: Some(40)"
                    )
                ),
            ),
        ] {
            let e = Scenario::parse(Path::new("s.ron"), &text)
                .unwrap_err()
                .to_string();
            assert!(e.contains("s.ron") && e.contains(field), "{field}: {e}");
        }
    }

    #[test]
    fn test_scenario_with_a_byte_order_mark_is_read() {
        let text = format!("\u{feff}(name: \"x\", {OPERATING})");
        assert_eq!(
            Scenario::parse(Path::new("s.ron"), &text).unwrap().name,
            "x"
        );
    }

    #[test]
    fn test_scenario_name_with_a_path_is_refused_naming_the_field() {
        for name in ["../escaped", "/tmp/anywhere", "a/b", "..", "", "c:\\x"] {
            let text = format!(r#"(name: "{}", {OPERATING})"#, name.replace('\\', "\\\\"));
            let e = Scenario::parse(Path::new("s.ron"), &text)
                .unwrap_err()
                .to_string();
            assert!(e.contains("s.ron") && e.contains("`name`"), "{name}: {e}");
        }
    }

    #[test]
    fn test_scenario_ambient_below_absolute_zero_names_the_file_field() {
        let text = format!(
            r#"(name: "x", {})"#,
            OPERATING.replace("ambient_c: 20", "ambient_c: -300")
        );
        let e = Scenario::parse(Path::new("s.ron"), &text)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("s.ron") && e.contains("ambient_c") && !e.contains("--"),
            "{e}"
        );
    }

    #[test]
    fn test_scenario_inflation_1e30_is_refused() {
        let text = format!(r#"(name: "x", {})"#, OPERATING.replace("200000", "1e30"));
        let e = Scenario::parse(Path::new("s.ron"), &text)
            .unwrap_err()
            .to_string();
        assert!(e.contains("inflation_pa"), "{e}");
    }

    #[test]
    fn test_scenario_unknown_tire_or_mix_is_named_as_its_field() {
        let s = Scenario::parse(
            Path::new("s.ron"),
            &format!(r#"(name: "x", tire: "piarc", mix: "SMAX", {OPERATING})"#),
        )
        .unwrap();
        let known = |list: &'static [&'static str]| {
            move |n: &str| {
                if list.contains(&n) {
                    Ok(())
                } else {
                    Err(format!("is not one of {}", list.join(", ")))
                }
            }
        };
        let e = s
            .check_references("s.ron", known(&["piarc-165r15"]), known(&["SMA"]))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("s.ron") && e.contains("`tire`") && e.contains("piarc-165r15"),
            "{e}"
        );
        let e = s
            .check_references("s.ron", known(&["piarc"]), known(&["SMA"]))
            .unwrap_err()
            .to_string();
        assert!(e.contains("`mix`") && e.contains("SMAX"), "{e}");
        assert!(s
            .check_references("s.ron", known(&["piarc"]), known(&["SMAX"]))
            .is_ok());
    }
}
