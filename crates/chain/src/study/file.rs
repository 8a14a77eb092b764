//! The study file (`STUDY.ron`): a base scenario, the parameters to vary, the stages to run,
//! the quantities to collect, the regressions to fit and the cluster resources. Every struct
//! refuses unknown fields, so a misspelt field is an error naming it, not a silent default.

use crate::ChainError;
use serde::{Deserialize, Serialize};
use std::path::Path;

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyFile {
    pub name: String,
    /// The scenario every case starts from: a scenario file (relative to the study file) or a
    /// scenario written inline.
    pub base: ron::Value,
    /// The axes of the study; the cases are their cartesian product.
    pub parameters: Vec<Axis>,
    /// The stages to run per case; the stages they read from are added and shared.
    pub stages: Vec<String>,
    /// Quantities to collect into `results.csv`, as `stage.quantity` (a row of the stage's
    /// `summary.csv`); the column is named by the quantity.
    pub collect: Vec<String>,
    #[serde(default)]
    pub regressions: Vec<RegressionSpec>,
    /// Resources of each Slurm array task; the command line overrides them.
    #[serde(default)]
    pub slurm: SlurmResources,
    /// Draw each case's own stage plots (off: a study draws its own plots of the table).
    #[serde(default)]
    pub case_plots: bool,
}

/// One axis of the study.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum Axis {
    /// One parameter over its levels.
    Vary { field: String, values: Levels },
    /// Several parameters stepped together (level i of each); all lists of the same length.
    Zip(Vec<Parameter>),
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Parameter {
    pub field: String,
    pub values: Levels,
}

/// The levels of a parameter.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum Levels {
    /// Listed values: numbers or names.
    List(Vec<Level>),
    /// from, from + step, ... up to and including `to`.
    Range { from: f64, to: f64, step: f64 },
    /// `count` evenly spaced values from `from` to `to`, both included.
    Linspace { from: f64, to: f64, count: usize },
}

/// One value of a parameter.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Level {
    Number(f64),
    Text(String),
}

impl std::fmt::Display for Level {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Level::Number(v) => write!(f, "{v}"),
            Level::Text(s) => f.write_str(s),
        }
    }
}

/// `response ~ 1 + term + ...`, fitted separately for every combination of the `by` fields.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RegressionSpec {
    pub formula: String,
    #[serde(default)]
    pub by: Vec<String>,
}

/// `sbatch` resources of one array task.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SlurmResources {
    #[serde(default)]
    pub partition: Option<String>,
    /// Wall-time limit, Slurm syntax (`00:10:00`).
    #[serde(default)]
    pub time: Option<String>,
    #[serde(default)]
    pub cpus_per_task: Option<u32>,
    /// Memory per task, Slurm syntax (`2G`).
    #[serde(default)]
    pub mem: Option<String>,
}

impl SlurmResources {
    /// These resources with every field `other` sets taken from `other`.
    pub fn overridden_by(&self, other: &SlurmResources) -> SlurmResources {
        SlurmResources {
            partition: other.partition.clone().or_else(|| self.partition.clone()),
            time: other.time.clone().or_else(|| self.time.clone()),
            cpus_per_task: other.cpus_per_task.or(self.cpus_per_task),
            mem: other.mem.clone().or_else(|| self.mem.clone()),
        }
    }
}

impl Levels {
    /// The levels in order; `field` names the parameter in errors.
    pub fn expand(&self, context: &str, field: &str) -> Result<Vec<Level>, ChainError> {
        let bad = |problem: String| ChainError::Study {
            context: context.into(),
            field: format!("parameters.{field}"),
            problem,
        };
        let levels = match self {
            Levels::List(v) => v.clone(),
            Levels::Range { from, to, step } => {
                if !(from.is_finite() && to.is_finite() && step.is_finite()) || *step == 0.0 {
                    return Err(bad(format!(
                        "Range(from: {from}, to: {to}, step: {step}) needs finite bounds and a step other than 0"
                    )));
                }
                let span = (to - from) / step;
                if span < -1e-9 {
                    return Err(bad(format!(
                        "Range(from: {from}, to: {to}, step: {step}) is empty: the step goes away from `to`"
                    )));
                }
                // Inclusive of `to` up to rounding of the step (1e-9 of a step).
                let n = (span + 1e-9).floor() as usize + 1;
                (0..n)
                    .map(|i| Level::Number(from + i as f64 * step))
                    .collect()
            }
            Levels::Linspace { from, to, count } => {
                if !(from.is_finite() && to.is_finite()) {
                    return Err(bad(format!(
                        "Linspace(from: {from}, to: {to}) needs finite bounds"
                    )));
                }
                match count {
                    0 => Vec::new(),
                    1 => vec![Level::Number(*from)],
                    n => (0..*n)
                        .map(|i| Level::Number(from + (to - from) * i as f64 / (n - 1) as f64))
                        .collect(),
                }
            }
        };
        if levels.is_empty() {
            return Err(bad("has no values (an empty range or list)".into()));
        }
        Ok(levels)
    }
}

/// Parse a study file's text; `path` names it in errors.
pub fn parse(path: &Path, text: &str) -> Result<StudyFile, ChainError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    // Optional fields are written plainly (`time: "00:10:00"`, not `Some("00:10:00")`).
    ron::Options::default()
        .with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME)
        .from_str(text)
        .map_err(|e| ChainError::Parse {
            path: path.display().to_string(),
            line: e.span.start.line,
            column: e.span.start.col,
            message: e.code.to_string(),
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn levels(l: Levels) -> Result<Vec<Level>, ChainError> {
        l.expand("s.ron", "ambient_c")
    }

    #[test]
    fn a_range_includes_its_end_despite_rounding_of_the_step() {
        let v = levels(Levels::Range {
            from: 0.0,
            to: 0.3,
            step: 0.1,
        })
        .unwrap();
        assert_eq!(v.len(), 4);
        let v = levels(Levels::Linspace {
            from: 0.0,
            to: 60.0,
            count: 7,
        })
        .unwrap();
        assert_eq!(v[6], Level::Number(60.0));
    }

    #[test]
    fn an_empty_range_is_refused_naming_the_parameter() {
        for l in [
            Levels::Range {
                from: 10.0,
                to: 0.0,
                step: 5.0,
            },
            Levels::Linspace {
                from: 0.0,
                to: 1.0,
                count: 0,
            },
            Levels::List(vec![]),
        ] {
            let e = levels(l).unwrap_err().to_string();
            assert!(
                e.contains("parameters.ambient_c") && e.contains("empty"),
                "{e}"
            );
        }
    }
}
