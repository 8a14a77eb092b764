//! The tire presets embedded from `data/tires/` and reading of user specifications.

use roadgrip_state::document::{parse_document, parse_ron};
use roadgrip_state::tire::TireSpec;
use roadgrip_state::StateError;
use std::path::Path;

/// (name, RON text) of every preset.
pub const PRESETS: [(&str, &str); 4] = [
    (
        "piarc-165r15",
        include_str!("../../../data/tires/piarc-165r15.ron"),
    ),
    (
        "astm-e524",
        include_str!("../../../data/tires/astm-e524.ron"),
    ),
    (
        "astm-e501",
        include_str!("../../../data/tires/astm-e501.ron"),
    ),
    (
        "passenger-185-60r15",
        include_str!("../../../data/tires/passenger-185-60r15.ron"),
    ),
];

/// The preset of that name, validated; the error lists the known names.
pub fn preset(name: &str) -> Result<(TireSpec, &'static str), StateError> {
    let Some(&(n, text)) = PRESETS.iter().find(|(n, _)| *n == name) else {
        return Err(StateError::invalid(
            "--preset",
            name,
            format!(
                "is not a known tire; presets are {}",
                PRESETS.map(|p| p.0).join(", ")
            ),
        ));
    };
    let context = format!("data/tires/{n}.ron (embedded)");
    let spec = parse_spec(Path::new(&context), text)?;
    Ok((spec, text))
}

/// Parse a tire specification: either a bare `TireSpec` (as in `data/tires/`) or a
/// `roadgrip.tire` state document; validated.
pub fn parse_spec(path: &Path, text: &str) -> Result<TireSpec, StateError> {
    let spec = if text.contains("schema:") && text.contains("payload:") {
        parse_document::<TireSpec>(path, text)?.payload
    } else {
        parse_ron(path, text)?
    };
    spec.validate(&path.display().to_string())?;
    Ok(spec)
}

/// Whether `tire` names a tire the stages can mesh: a preset, or a specification file (`.ron`)
/// that reads and validates; otherwise what is wrong (for checking a scenario before it runs).
pub fn known(tire: &str) -> Result<(), String> {
    if tire.ends_with(".ron") {
        let path = Path::new(tire);
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read the tire specification: {e}"))?;
        return parse_spec(path, &text)
            .map(|_| ())
            .map_err(|e| e.to_string());
    }
    if PRESETS.iter().any(|(n, _)| *n == tire) {
        Ok(())
    } else {
        Err(format!(
            "is not a tire preset ({}) nor a specification file (.ron)",
            PRESETS.map(|p| p.0).join(", ")
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_parses_and_validates() {
        for (name, _) in PRESETS {
            let (s, _) = preset(name).unwrap();
            assert_eq!(s.name, name);
        }
        let e = preset("nope").unwrap_err().to_string();
        assert!(e.contains("piarc-165r15"), "{e}");
        assert!(known("astm-e524").is_ok());
        let e = known("piarc").unwrap_err();
        assert!(e.contains("piarc-165r15"), "{e}");
    }

    #[test]
    fn test_tire_spec_with_an_unknown_field_is_refused_naming_it() {
        let text =
            PRESETS[0]
                .1
                .replacen("section_width_m", "rim_colour: \"red\", section_width_m", 1);
        let e = parse_spec(Path::new("my.ron"), &text)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("my.ron:") && e.contains("rim_colour"), "{e}");
    }

    #[test]
    fn a_spec_with_a_typo_names_file_and_line() {
        let text = PRESETS[0].1.replace("section_width_m", "section_widht_m");
        let e = parse_spec(Path::new("my.ron"), &text)
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("my.ron:") && e.contains("section_width_m"),
            "{e}"
        );
    }
}
