//! From a study file to its plan: every case with its scenario and id, and for every stage of
//! every case the key of its inputs. A stage whose key several cases share is upstream work,
//! computed once into the study's cache; a stage whose key is the case's alone runs in the
//! case directory. The whole study is checked here, before any case runs.

use super::file::{self, Axis, Level, SlurmResources, StudyFile};
use super::params;
use super::regression::{Formula, INTERCEPT};
use crate::hash;
use crate::stages::{self, Stage, STAGES};
use crate::ChainError;
use roadgrip_state::scenario::Scenario;
use roadgrip_state::StateError;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Where a collected quantity comes from and its column in `results.csv`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Collect {
    pub stage: String,
    pub quantity: String,
}

/// One stage of one case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlannedStage {
    pub stage: String,
    /// SHA-256 of the stage name, the program version, its scenario inputs and the keys of
    /// its upstream stages.
    pub key: String,
    /// Shared with other cases: computed once in `cache/`.
    pub shared: bool,
}

/// One case: its parameters, the scenario they make, its stages.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Case {
    /// First 12 hex digits of the SHA-256 of its parameters (sorted by name): the same case
    /// has the same id however the study lists its axes.
    pub id: String,
    pub parameters: Vec<(String, Level)>,
    pub scenario: Scenario,
    pub stages: Vec<PlannedStage>,
}

impl Case {
    pub fn dir_name(&self) -> String {
        format!("case-{}", self.id)
    }
}

/// A regression checked against the study.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Regression {
    pub formula: String,
    pub response: String,
    pub terms: Vec<String>,
    pub by: Vec<String>,
}

/// Everything a case runner needs, written to `plan.ron` so Slurm tasks run exactly the
/// submitted plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Plan {
    pub name: String,
    pub study_file: PathBuf,
    /// The varied parameters, as the study names them, in its order.
    pub parameters: Vec<String>,
    pub cases: Vec<Case>,
    pub collect: Vec<Collect>,
    pub regressions: Vec<Regression>,
    pub slurm: SlurmResources,
    pub case_plots: bool,
}

impl roadgrip_state::StateKind for Plan {
    const SCHEMA: &'static str = "roadgrip.study-plan";
    const VERSION: u32 = 1;
    /// A record of keys, paths and outcomes: nothing physical to range-check.
    fn check(&self, _context: &str) -> Result<(), roadgrip_state::StateError> {
        Ok(())
    }
}

impl Plan {
    /// Read, check and expand a study file.
    pub fn load(path: &Path) -> Result<Plan, ChainError> {
        let text = std::fs::read_to_string(path).map_err(|source| StateError::Io {
            path: path.to_path_buf(),
            action: "read",
            source,
        })?;
        Plan::from_text(path, &text)
    }

    pub fn from_text(path: &Path, text: &str) -> Result<Plan, ChainError> {
        let ctx = path.display().to_string();
        let study = file::parse(path, text)?;
        let dir = path.parent().unwrap_or(Path::new(""));
        let base = base_scenario(&study, dir, &ctx)?;
        let base_value = params::to_value(&base);
        let stages = stage_closure(&study, &ctx)?;
        let collect = collected(&study, &stages, &ctx)?;
        let axes = axes(&study, &base_value, &ctx)?;
        let names: Vec<String> = axes
            .iter()
            .flat_map(|a| a.iter().map(|p| p.field.clone()))
            .collect();
        let mut cases = Vec::new();
        for combo in product(&axes) {
            let mut value = base_value.clone();
            for (p, level) in &combo {
                params::set(&mut value, &p.path, level, &p.field, &ctx, dir)?;
            }
            let parameters: Vec<(String, Level)> = combo
                .iter()
                .map(|(p, l)| (p.field.clone(), (*l).clone()))
                .collect();
            let mut scenario = params::to_scenario(value, &ctx)?;
            let id = case_id(&parameters);
            scenario.name = format!("{}-{id}", study.name);
            check_case(&scenario, &parameters, &stages, &ctx)?;
            cases.push(Case {
                id,
                parameters,
                scenario,
                stages: Vec::new(),
            });
        }
        if let Some(dup) = first_duplicate(cases.iter().map(|c| c.id.as_str())) {
            return Err(ChainError::Study {
                context: ctx,
                field: "parameters".into(),
                problem: format!("give two cases with the same parameters (case {dup})"),
            });
        }
        key_stages(&mut cases, &stages)?;
        let regressions = regressions(&study, &names, &collect, &cases, &ctx)?;
        Ok(Plan {
            name: study.name.clone(),
            study_file: path.to_path_buf(),
            parameters: names,
            cases,
            collect,
            regressions,
            slurm: study.slurm.clone(),
            case_plots: study.case_plots,
        })
    }

    /// Upstream work: each shared (stage, key) with the cases that use it, in stage order.
    pub fn shared_work(&self) -> Vec<(String, String, usize)> {
        let mut seen: BTreeMap<(usize, String), (String, usize)> = BTreeMap::new();
        for case in &self.cases {
            for (i, s) in case.stages.iter().enumerate().filter(|(_, s)| s.shared) {
                seen.entry((i, s.key.clone()))
                    .or_insert_with(|| (s.stage.clone(), 0))
                    .1 += 1;
            }
        }
        seen.into_iter()
            .map(|((_, key), (stage, n))| (stage, key, n))
            .collect()
    }
}

/// A case id: 12 hex digits of the SHA-256 of `name=value` lines sorted by name.
pub fn case_id(parameters: &[(String, Level)]) -> String {
    let mut pairs: Vec<(String, String)> = parameters
        .iter()
        .map(|(k, v)| (k.clone(), v.to_string()))
        .collect();
    pairs.sort();
    hash::key(&hash::canonical(&pairs))[..12].to_string()
}

fn first_duplicate<'a>(ids: impl Iterator<Item = &'a str>) -> Option<&'a str> {
    let mut seen = std::collections::HashSet::new();
    ids.into_iter().find(|id| !seen.insert(*id))
}

/// The base scenario: a scenario file relative to the study, or written inline. Unknown
/// fields are refused either way.
fn base_scenario(study: &StudyFile, dir: &Path, ctx: &str) -> Result<Scenario, ChainError> {
    let reference = params::to_value(&crate::run::load_scenario(None)?.0);
    let value = match &study.base {
        ron::Value::String(p) => {
            let path = dir.join(p);
            let text = std::fs::read_to_string(&path).map_err(|source| StateError::Io {
                path: path.clone(),
                action: "read (the study's base scenario)",
                source,
            })?;
            let scenario = Scenario::parse(&path, &text)?;
            let value: ron::Value = ron::from_str(&text).map_err(|e| ChainError::Parse {
                path: path.display().to_string(),
                line: e.span.start.line,
                column: e.span.start.col,
                message: e.code.to_string(),
            })?;
            check_unknown(&value, &reference, &path.display().to_string(), "")?;
            return Ok(scenario);
        }
        v => v.clone(),
    };
    check_unknown(&value, &reference, ctx, "base.")?;
    let mut s = params::to_scenario(value, ctx)?;
    if let Some(r) = &s.rheology {
        if r.is_relative() {
            s.rheology = Some(dir.join(r));
        }
    }
    s.validate(&format!("{ctx}: base"))?;
    Ok(s)
}

fn check_unknown(
    value: &ron::Value,
    reference: &ron::Value,
    ctx: &str,
    prefix: &str,
) -> Result<(), ChainError> {
    match params::unknown_fields(value, reference, prefix).first() {
        Some(f) => Err(ChainError::Study {
            context: ctx.into(),
            field: f.clone(),
            problem: "is no scenario field (misspelt?)".into(),
        }),
        None => Ok(()),
    }
}

/// The requested stages and the stages they read from, in chain order.
fn stage_closure(study: &StudyFile, ctx: &str) -> Result<Vec<&'static Stage>, ChainError> {
    if study.stages.is_empty() {
        return Err(ChainError::Study {
            context: ctx.into(),
            field: "stages".into(),
            problem: format!("is empty (stages: {})", stages::stage_names()),
        });
    }
    let mut wanted: Vec<&str> = Vec::new();
    for (i, name) in study.stages.iter().enumerate() {
        let s = stages::stage(name).ok_or_else(|| ChainError::Study {
            context: ctx.into(),
            field: format!("stages[{i}]"),
            problem: format!("\"{name}\" is no stage (stages: {})", stages::stage_names()),
        })?;
        let mut todo = vec![s];
        while let Some(s) = todo.pop() {
            if !wanted.contains(&s.name) {
                wanted.push(s.name);
                todo.extend(s.needs.iter().filter_map(|n| stages::stage(n)));
            }
        }
    }
    Ok(STAGES.iter().filter(|s| wanted.contains(&s.name)).collect())
}

fn collected(
    study: &StudyFile,
    run: &[&'static Stage],
    ctx: &str,
) -> Result<Vec<Collect>, ChainError> {
    let bad = |i: usize, problem: String| ChainError::Study {
        context: ctx.into(),
        field: format!("collect[{i}]"),
        problem,
    };
    if study.collect.is_empty() {
        return Err(ChainError::Study {
            context: ctx.into(),
            field: "collect".into(),
            problem: "is empty: name the quantities to collect, as `stage.quantity`".into(),
        });
    }
    let mut out: Vec<Collect> = Vec::new();
    for (i, c) in study.collect.iter().enumerate() {
        let (stage, quantity) = c
            .split_once('.')
            .ok_or_else(|| bad(i, format!("\"{c}\" must be `stage.quantity`")))?;
        let s = run.iter().find(|s| s.name == stage).ok_or_else(|| {
            bad(
                i,
                format!(
                    "\"{c}\": stage {stage} does not run in this study (it runs: {})",
                    run.iter().map(|s| s.name).collect::<Vec<_>>().join(", ")
                ),
            )
        })?;
        if !s.writes(quantity) {
            return Err(bad(
                i,
                format!(
                    "\"{c}\": no stage writes {quantity} ({stage} writes: {})",
                    s.writes.join(", ")
                ),
            ));
        }
        if out.iter().any(|o| o.quantity == quantity) {
            return Err(bad(
                i,
                format!("\"{c}\": column {quantity} is collected twice"),
            ));
        }
        out.push(Collect {
            stage: stage.into(),
            quantity: quantity.into(),
        });
    }
    Ok(out)
}

/// A parameter with its resolved scenario path and levels.
struct Resolved {
    field: String,
    path: Vec<String>,
    levels: Vec<Level>,
}

fn axes(study: &StudyFile, base: &ron::Value, ctx: &str) -> Result<Vec<Vec<Resolved>>, ChainError> {
    let mut out: Vec<Vec<Resolved>> = Vec::new();
    let mut seen: Vec<Vec<String>> = Vec::new();
    for axis in &study.parameters {
        let group: Vec<(&String, &file::Levels)> = match axis {
            Axis::Vary { field, values } => vec![(field, values)],
            Axis::Zip(ps) => ps.iter().map(|p| (&p.field, &p.values)).collect(),
        };
        let mut resolved = Vec::new();
        for (field, values) in group {
            let path = params::resolve(base, field, ctx)?;
            if seen.contains(&path) {
                return Err(ChainError::Study {
                    context: ctx.into(),
                    field: format!("parameters.{field}"),
                    problem: "is varied twice".into(),
                });
            }
            seen.push(path.clone());
            resolved.push(Resolved {
                field: field.clone(),
                path,
                levels: values.expand(ctx, field)?,
            });
        }
        if let Some(r) = resolved
            .iter()
            .find(|r| r.levels.len() != resolved[0].levels.len())
        {
            return Err(ChainError::Study {
                context: ctx.into(),
                field: format!("parameters.{}", r.field),
                problem: format!(
                    "has {} values but {} in the same Zip has {}: zipped lists step together",
                    r.levels.len(),
                    resolved[0].field,
                    resolved[0].levels.len()
                ),
            });
        }
        if !resolved.is_empty() {
            out.push(resolved);
        }
    }
    Ok(out)
}

/// The cartesian product of the axes (a zipped axis steps its parameters together), the
/// last axis varying fastest.
fn product(axes: &[Vec<Resolved>]) -> Vec<Vec<(&Resolved, &Level)>> {
    let mut combos: Vec<Vec<(&Resolved, &Level)>> = vec![Vec::new()];
    for axis in axes {
        let n = axis[0].levels.len();
        combos = combos
            .into_iter()
            .flat_map(|c| {
                (0..n).map(move |i| {
                    let mut c = c.clone();
                    c.extend(axis.iter().map(|p| (p, &p.levels[i])));
                    c
                })
            })
            .collect();
    }
    combos
}

/// A case's scenario must be physically possible and name a tire and a mix that exist.
fn check_case(
    s: &Scenario,
    parameters: &[(String, Level)],
    run: &[&'static Stage],
    ctx: &str,
) -> Result<(), ChainError> {
    let case: Vec<String> = parameters.iter().map(|(k, v)| format!("{k}={v}")).collect();
    let blame = |field: &str, problem: String| {
        let given = parameters
            .iter()
            .find(|(k, _)| k == field || k.ends_with(&format!(".{field}")));
        ChainError::Study {
            context: ctx.into(),
            field: given.map_or(format!("base.{field}"), |(k, _)| format!("parameters.{k}")),
            problem: format!("{problem} (case {})", case.join(", ")),
        }
    };
    if let Err(e) = s.validate("case") {
        return Err(match e {
            StateError::Invalid { field, problem, .. } => blame(&field, problem),
            e => e.into(),
        });
    }
    let runs = |name: &str| run.iter().any(|s| s.name == name);
    if runs("tire-mesh") || runs("tire-static") {
        let known = if s.tire.ends_with(".ron") {
            Path::new(&s.tire).exists()
        } else {
            roadgrip_tiremesh::presets::preset(&s.tire).is_ok()
        };
        if !known {
            return Err(blame(
                "tire",
                format!("\"{}\" is neither a tire preset nor a tire file", s.tire),
            ));
        }
    }
    if runs("pave-surface") {
        if let Err(e) = roadgrip_pavement::mix::MixSpec::load(&s.mix) {
            return Err(blame("mix", format!("\"{}\": {e}", s.mix)));
        }
    }
    if let Some(r) = &s.rheology {
        if runs("prony-fit") && !r.exists() {
            return Err(blame("rheology", format!("{} does not exist", r.display())));
        }
    }
    Ok(())
}

/// Give every stage of every case its key; a key that several cases share is upstream work.
fn key_stages(cases: &mut [Case], run: &[&'static Stage]) -> Result<(), ChainError> {
    let mut uses: BTreeMap<String, usize> = BTreeMap::new();
    for case in cases.iter_mut() {
        let mut keys: BTreeMap<&str, String> = BTreeMap::new();
        for stage in run {
            let mut pairs: Vec<(String, String)> = vec![
                ("stage".into(), stage.name.into()),
                ("version".into(), env!("CARGO_PKG_VERSION").into()),
            ];
            let inputs = (stage.inputs)(&case.scenario).map_err(|message| ChainError::Stage {
                stage: stage.name.into(),
                message,
            })?;
            pairs.extend(inputs.into_iter().map(|(k, v)| (k.to_string(), v)));
            for need in stage.needs.iter().chain(stage.uses) {
                if let Some(k) = keys.get(need) {
                    pairs.push((format!("upstream.{need}"), k.clone()));
                }
            }
            let key = hash::key(&hash::canonical(&pairs));
            *uses.entry(key.clone()).or_default() += 1;
            keys.insert(stage.name, key.clone());
            case.stages.push(PlannedStage {
                stage: stage.name.into(),
                key,
                shared: false,
            });
        }
    }
    for case in cases.iter_mut() {
        for s in &mut case.stages {
            s.shared = uses[&s.key] > 1;
        }
    }
    Ok(())
}

fn regressions(
    study: &StudyFile,
    names: &[String],
    collect: &[Collect],
    cases: &[Case],
    ctx: &str,
) -> Result<Vec<Regression>, ChainError> {
    let mut out = Vec::new();
    for (i, spec) in study.regressions.iter().enumerate() {
        let bad = |field: &str, problem: String| ChainError::Study {
            context: ctx.into(),
            field: format!("regressions[{i}].{field}"),
            problem,
        };
        let f = Formula::parse(&spec.formula).map_err(|e| bad("formula", e))?;
        let columns: Vec<&str> = collect.iter().map(|c| c.quantity.as_str()).collect();
        if !columns.contains(&f.response.as_str()) {
            return Err(bad(
                "formula",
                format!(
                    "the response {} is not collected (collected: {})",
                    f.response,
                    columns.join(", ")
                ),
            ));
        }
        for t in f.terms.iter().filter(|t| *t != INTERCEPT) {
            if !names.contains(t) && !columns.contains(&t.as_str()) {
                return Err(bad(
                    "formula",
                    format!(
                        "the term {t} is neither a varied parameter ({}) nor a collected quantity",
                        names.join(", ")
                    ),
                ));
            }
        }
        for b in &spec.by {
            if !names.contains(b) {
                return Err(bad(
                    "by",
                    format!("{b} is not a varied parameter ({})", names.join(", ")),
                ));
            }
        }
        let reg = Regression {
            formula: spec.formula.clone(),
            response: f.response.clone(),
            terms: f.terms.clone(),
            by: spec.by.clone(),
        };
        // Enough cases per group, and parameter terms that are not collinear by design.
        for (group, members) in super::collect::groups(&reg, cases) {
            let param_terms: Vec<&String> = reg
                .terms
                .iter()
                .filter(|t| *t == INTERCEPT || names.contains(t))
                .collect();
            if param_terms.len() < reg.terms.len() {
                continue;
            }
            let rows: Vec<Vec<f64>> = members
                .iter()
                .map(|c| super::collect::design_row(&reg, c, None))
                .collect::<Result<_, _>>()
                .map_err(|e| bad("formula", e))?;
            let y: Vec<f64> = (0..rows.len()).map(|k| k as f64).collect();
            if let Err(e) = super::regression::ols(&rows, &y, f.has_intercept()) {
                return Err(bad(
                    "formula",
                    format!("cannot be fitted in group {group}: {e}"),
                ));
            }
        }
        out.push(reg);
    }
    Ok(out)
}
