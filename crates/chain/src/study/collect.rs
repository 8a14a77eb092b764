//! The study's tables: `results.csv` (one row per case: id, parameters, collected quantities,
//! how it ended, its wall time and host), `regressions.csv` (one row per fitted term) and
//! `summary.csv` (`quantity,value,unit`).

use super::file::Level;
use super::plan::{Case, Plan, Regression};
use super::record::CaseRecord;
use super::regression::{ols, Fit, INTERCEPT};
use roadgrip_state::summary::csv_field;
use roadgrip_state::StateError;
use std::path::Path;

/// The cases of a regression's groups, in the order the groups first occur; the label is
/// `field=value;...` of the `by` fields, `all` without them.
pub fn groups<'a>(reg: &Regression, cases: &'a [Case]) -> Vec<(String, Vec<&'a Case>)> {
    let mut out: Vec<(String, Vec<&Case>)> = Vec::new();
    for c in cases {
        let label = if reg.by.is_empty() {
            "all".to_string()
        } else {
            reg.by
                .iter()
                .map(|b| {
                    format!(
                        "{b}={}",
                        level(c, b).map_or(String::new(), |l| l.to_string())
                    )
                })
                .collect::<Vec<_>>()
                .join(";")
        };
        match out.iter_mut().find(|(l, _)| *l == label) {
            Some((_, members)) => members.push(c),
            None => out.push((label, vec![c])),
        }
    }
    out
}

fn level<'a>(case: &'a Case, field: &str) -> Option<&'a Level> {
    case.parameters
        .iter()
        .find(|(k, _)| k == field)
        .map(|(_, l)| l)
}

/// One row of the design matrix: 1 for the intercept, a parameter's level or a collected
/// quantity of the case's record.
pub fn design_row(
    reg: &Regression,
    case: &Case,
    record: Option<&CaseRecord>,
) -> Result<Vec<f64>, String> {
    reg.terms
        .iter()
        .map(|t| {
            if t == INTERCEPT {
                return Ok(1.0);
            }
            match level(case, t) {
                Some(Level::Number(v)) => Ok(*v),
                Some(Level::Text(_)) => Err(format!(
                    "the term {t} takes names, not numbers: fit by it instead (`by: [\"{t}\"]`)"
                )),
                None => collected_number(record, t),
            }
        })
        .collect()
}

fn collected_number(record: Option<&CaseRecord>, q: &str) -> Result<f64, String> {
    let c = record
        .and_then(|r| r.value(q))
        .ok_or_else(|| format!("{q} was not collected"))?;
    c.value
        .parse::<f64>()
        .map_err(|_| format!("{q} = \"{}\" is not a number", c.value))
}

/// A fitted group, or why it could not be fitted.
pub struct GroupFit {
    pub regression: Regression,
    pub group: String,
    pub fit: Result<Fit, String>,
}

/// Fit every regression in every group on the completed cases.
pub fn fit_all(plan: &Plan, records: &[Option<CaseRecord>]) -> Vec<GroupFit> {
    let mut out = Vec::new();
    for reg in &plan.regressions {
        for (group, members) in groups(reg, &plan.cases) {
            let mut rows = Vec::new();
            let mut y = Vec::new();
            let mut problem = None;
            for case in members {
                let idx = plan.cases.iter().position(|c| c.id == case.id);
                let Some(rec) = idx
                    .and_then(|i| records[i].as_ref())
                    .filter(|r| r.completed())
                else {
                    continue;
                };
                match (
                    design_row(reg, case, Some(rec)),
                    collected_number(Some(rec), &reg.response),
                ) {
                    (Ok(r), Ok(v)) => {
                        rows.push(r);
                        y.push(v);
                    }
                    (Err(e), _) | (_, Err(e)) => problem = Some(format!("case {}: {e}", case.id)),
                }
            }
            let fit = match problem {
                Some(e) => Err(e),
                None => ols(&rows, &y, reg.terms.iter().any(|t| t == INTERCEPT)),
            };
            out.push(GroupFit {
                regression: reg.clone(),
                group,
                fit,
            });
        }
    }
    out
}

/// `results.csv`.
pub fn results_csv(plan: &Plan, records: &[Option<CaseRecord>]) -> String {
    let mut header = vec!["case".to_string()];
    header.extend(plan.parameters.iter().cloned());
    header.extend(plan.collect.iter().map(|c| c.quantity.clone()));
    header.extend(["outcome", "wall_time_s", "host"].map(String::from));
    let mut s = header.join(",") + "\n";
    for (case, rec) in plan.cases.iter().zip(records) {
        let mut row = vec![case.id.clone()];
        row.extend(
            plan.parameters
                .iter()
                .map(|p| level(case, p).map_or(String::new(), |l| csv_field(&l.to_string()))),
        );
        for c in &plan.collect {
            let v = rec
                .as_ref()
                .and_then(|r| r.value(&c.quantity))
                .map_or(String::new(), |v| csv_field(&v.value));
            row.push(v);
        }
        row.push(outcome_word(rec.as_ref()).into());
        row.push(
            rec.as_ref()
                .map_or(String::new(), |r| format!("{:.4}", r.wall_time_s)),
        );
        row.push(rec.as_ref().map_or(String::new(), |r| csv_field(&r.host)));
        s.push_str(&(row.join(",") + "\n"));
    }
    s
}

pub fn outcome_word(rec: Option<&CaseRecord>) -> &'static str {
    match rec.map(|r| &r.outcome) {
        None => "not run",
        Some(roadgrip_state::RunOutcome::Completed) => "completed",
        Some(roadgrip_state::RunOutcome::Failed { .. }) => "failed",
        Some(roadgrip_state::RunOutcome::Interrupted { .. }) => "interrupted",
    }
}

/// `regressions.csv`: columns response,group,term,coefficient,std_error,adjusted_r2; a group
/// that could not be fitted is left out (report.md says why).
pub fn regressions_csv(fits: &[GroupFit]) -> String {
    let mut s = String::from("response,group,term,coefficient,std_error,adjusted_r2\n");
    for g in fits {
        if let Ok(fit) = &g.fit {
            for (j, term) in g.regression.terms.iter().enumerate() {
                s.push_str(&format!(
                    "{},{},{},{},{},{}\n",
                    csv_field(&g.regression.response),
                    csv_field(&g.group),
                    csv_field(term),
                    fit.coefficients[j],
                    fit.std_errors[j],
                    fit.adjusted_r2
                ));
            }
        }
    }
    s
}

pub fn write(path: &Path, text: &str) -> Result<(), StateError> {
    roadgrip_state::atomic::write_atomic(path, text.as_bytes())
}

/// Fit the regressions and write `results.csv` and `regressions.csv`.
pub fn fits_and_tables(
    plan: &Plan,
    records: &[Option<CaseRecord>],
    dir: &Path,
) -> Result<Vec<GroupFit>, StateError> {
    write(&dir.join("results.csv"), &results_csv(plan, records))?;
    let fits = fit_all(plan, records);
    write(&dir.join("regressions.csv"), &regressions_csv(&fits))?;
    Ok(fits)
}
