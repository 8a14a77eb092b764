//! Scenario fields as study parameters: any field of the scenario (`mix`, `seed`, `tire`, ...)
//! or of its operating condition (`ambient_c`, `load_n`, ...; also written
//! `operating.ambient_c`) is set on the base scenario through its RON value, so a parameter is
//! checked against the field's type and the scenario's own validation.

use super::file::Level;
use crate::ChainError;
use roadgrip_state::scenario::Scenario;
use ron::value::{Map, Number};
use ron::Value;
use std::path::Path;

/// The base scenario as a RON value tree (structs are maps keyed by field name).
pub fn to_value(s: &Scenario) -> Value {
    let text = ron::to_string(s).expect("a scenario always serialises");
    ron::from_str(&text).expect("a serialised scenario always parses back")
}

/// Fields of `value` that `reference` (the same document as the program writes it) lacks:
/// misspelt or unknown fields, as dotted paths.
pub fn unknown_fields(value: &Value, reference: &Value, prefix: &str) -> Vec<String> {
    let (Value::Map(given), Value::Map(known)) = (value, reference) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for (k, v) in given.iter() {
        let name = match k {
            Value::String(s) => s.clone(),
            other => format!("{other:?}"),
        };
        let path = format!("{prefix}{name}");
        match known.get(k) {
            None => out.push(path),
            Some(r) => out.extend(unknown_fields(v, r, &format!("{path}."))),
        }
    }
    out
}

/// The names of all settable fields, for messages.
fn field_names(root: &Map) -> Vec<String> {
    let mut names = Vec::new();
    for (k, v) in root.iter() {
        if let Value::String(k) = k {
            match v {
                Value::Map(inner) => {
                    for (ik, _) in inner.iter() {
                        if let Value::String(ik) = ik {
                            names.push(ik.clone());
                        }
                    }
                }
                _ => names.push(k.clone()),
            }
        }
    }
    names
}

/// The path of `field` in the scenario: `operating.ambient_c` as written, or a bare name
/// looked up among the top-level fields and then the operating fields.
pub fn resolve(base: &Value, field: &str, context: &str) -> Result<Vec<String>, ChainError> {
    let Value::Map(root) = base else {
        unreachable!("a scenario is a struct")
    };
    let path: Vec<String> = if field.contains('.') {
        field.split('.').map(str::to_string).collect()
    } else if root.get(&Value::String(field.into())).is_some() {
        vec![field.to_string()]
    } else {
        vec!["operating".into(), field.to_string()]
    };
    let mut node = base;
    for part in &path {
        node = match node {
            Value::Map(m) => m.get(&Value::String(part.clone())),
            _ => None,
        }
        .ok_or_else(|| ChainError::Study {
            context: context.into(),
            field: format!("parameters.{field}"),
            problem: format!(
                "is no scenario field (fields: {})",
                field_names(root).join(", ")
            ),
        })?;
    }
    if matches!(node, Value::Map(_)) {
        return Err(ChainError::Study {
            context: context.into(),
            field: format!("parameters.{field}"),
            problem: "is a group of fields; vary one of its fields (e.g. operating.ambient_c)"
                .into(),
        });
    }
    Ok(path)
}

/// Set the field at `path` to `level`, keeping the field's type: a float, a whole number, a
/// name, or an optional value.
pub fn set(
    scenario: &mut Value,
    path: &[String],
    level: &Level,
    field: &str,
    context: &str,
    study_dir: &Path,
) -> Result<(), ChainError> {
    let bad = |problem: String| ChainError::Study {
        context: context.into(),
        field: format!("parameters.{field}"),
        problem,
    };
    let mut node = scenario;
    for part in path {
        node = match node {
            Value::Map(m) => m.get_mut(&Value::String(part.clone())),
            _ => None,
        }
        .expect("the path was resolved on the same scenario");
    }
    let new = match (&*node, level) {
        (Value::Number(n), Level::Number(v)) if is_integer(n) => {
            if v.fract() != 0.0 || *v < 0.0 || *v > u64::MAX as f64 {
                return Err(bad(format!("takes whole numbers >= 0, not {v}")));
            }
            Value::Number(Number::U64(*v as u64))
        }
        (Value::Number(_), Level::Number(v)) => Value::Number(Number::new(*v)),
        (Value::String(_), Level::Text(t)) => Value::String(t.clone()),
        (Value::Option(_), Level::Number(v)) => {
            Value::Option(Some(Box::new(Value::Number(Number::new(*v)))))
        }
        (Value::Option(_), Level::Text(t)) => {
            // An optional path (the rheology file) is relative to the study file.
            let p = Path::new(t);
            let t = if p.is_relative() {
                study_dir.join(p).display().to_string()
            } else {
                t.clone()
            };
            Value::Option(Some(Box::new(Value::String(t))))
        }
        (Value::Number(_), Level::Text(t)) => {
            return Err(bad(format!("takes numbers, not the name \"{t}\"")))
        }
        (_, level) => return Err(bad(format!("cannot take the value {level}"))),
    };
    *node = new;
    Ok(())
}

fn is_integer(n: &Number) -> bool {
    !matches!(n, Number::F32(_) | Number::F64(_))
}

/// The scenario a value tree describes, checked like a scenario file.
pub fn to_scenario(value: Value, context: &str) -> Result<Scenario, ChainError> {
    let s: Scenario = value.into_rust().map_err(|e| ChainError::Study {
        context: context.into(),
        field: "base".into(),
        problem: format!("is no scenario: {e}"),
    })?;
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn base() -> Value {
        let (s, _) = crate::run::load_scenario(None).unwrap();
        to_value(&s)
    }

    #[test]
    fn a_bare_operating_field_and_a_dotted_path_resolve_alike() {
        let b = base();
        assert_eq!(
            resolve(&b, "ambient_c", "s").unwrap(),
            resolve(&b, "operating.ambient_c", "s").unwrap()
        );
        assert_eq!(resolve(&b, "mix", "s").unwrap(), vec!["mix".to_string()]);
    }

    #[test]
    fn an_unknown_parameter_is_refused_naming_it_and_the_known_fields() {
        let e = resolve(&base(), "ambient_C", "s.ron")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("parameters.ambient_C") && e.contains("ambient_c"),
            "{e}"
        );
    }

    #[test]
    fn a_set_field_keeps_its_type_and_reaches_the_scenario() {
        let mut b = base();
        let dir = Path::new(".");
        let seed = resolve(&b, "seed", "s").unwrap();
        set(&mut b, &seed, &Level::Number(7.0), "seed", "s", dir).unwrap();
        let air = resolve(&b, "contained_air_c", "s").unwrap();
        set(
            &mut b,
            &air,
            &Level::Number(50.0),
            "contained_air_c",
            "s",
            dir,
        )
        .unwrap();
        let e = set(&mut b, &seed, &Level::Number(1.5), "seed", "s", dir)
            .unwrap_err()
            .to_string();
        assert!(e.contains("whole numbers"), "{e}");
        let s = to_scenario(b, "s").unwrap();
        assert_eq!((s.seed, s.operating.contained_air_c), (7, Some(50.0)));
    }

    #[test]
    fn a_misspelt_scenario_field_is_found() {
        let given: Value = ron::from_str(
            "(name: \"x\", tyre: \"a\", operating: (load_n: 1.0, contained_air_C: 3.0))",
        )
        .unwrap();
        assert_eq!(
            unknown_fields(&given, &base(), "base."),
            vec!["base.operating.contained_air_C", "base.tyre"]
        );
    }
}
