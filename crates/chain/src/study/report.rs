//! The study's pictures and `report.md`: each collected numeric quantity against each varied
//! numeric parameter (one figure per pair, one series per combination of the other
//! parameters when there are at most eight of them), the regressions and the failed cases.

use super::collect::{outcome_word, GroupFit};
use super::file::Level;
use super::plan::Plan;
use super::record::CaseRecord;
use rayon::prelude::*;
use roadgrip_plot::{Chart, Mark, Series};
use std::fmt::Write;
use std::path::Path;

/// Most series in one figure; beyond, the points share one series.
const MAX_SERIES: usize = 8;

/// Draw `plots/<quantity>-vs-<parameter>.png/.svg` (the figures in parallel); returns the
/// stems written.
pub fn plots(
    dir: &Path,
    plan: &Plan,
    records: &[Option<CaseRecord>],
) -> Result<Vec<String>, roadgrip_plot::PlotError> {
    let numeric = |p: &str| {
        plan.cases.iter().all(|c| {
            c.parameters
                .iter()
                .any(|(k, l)| k == p && matches!(l, Level::Number(_)))
        })
    };
    let pairs: Vec<(&str, &str)> = plan
        .collect
        .iter()
        .flat_map(|q| {
            plan.parameters
                .iter()
                .filter(|p| numeric(p))
                .map(move |x| (q.quantity.as_str(), x.as_str()))
        })
        .collect();
    let drawn: Vec<Option<String>> = pairs
        .par_iter()
        .map(|(q, x)| figure(dir, plan, records, q, x))
        .collect::<Result<_, _>>()?;
    Ok(drawn.into_iter().flatten().collect())
}

/// One figure: quantity `q` against parameter `x`, a series per combination of the others.
fn figure(
    dir: &Path,
    plan: &Plan,
    records: &[Option<CaseRecord>],
    q: &str,
    x: &str,
) -> Result<Option<String>, roadgrip_plot::PlotError> {
    let Some(unit) = records
        .iter()
        .flatten()
        .find_map(|r| r.value(q))
        .map(|c| c.unit.clone())
    else {
        return Ok(None);
    };
    let mut series: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
    for (case, rec) in plan.cases.iter().zip(records) {
        let Some(y) = rec
            .as_ref()
            .filter(|r| r.completed())
            .and_then(|r| r.value(q))
            .and_then(|c| c.value.parse::<f64>().ok())
        else {
            continue;
        };
        let mut xv = 0.0;
        let mut others = Vec::new();
        for (k, l) in &case.parameters {
            match (k == x, l) {
                (true, Level::Number(v)) => xv = *v,
                (true, _) => {}
                (false, l) => others.push(format!("{k}={l}")),
            }
        }
        let label = others.join(", ");
        match series.iter_mut().find(|(l, _)| *l == label) {
            Some((_, pts)) => pts.push((xv, y)),
            None => series.push((label, vec![(xv, y)])),
        }
    }
    if series.is_empty() {
        return Ok(None);
    }
    if series.len() > MAX_SERIES {
        let all = series.into_iter().flat_map(|(_, p)| p).collect();
        series = vec![("all cases".into(), all)];
    }
    let y_label = if unit == "-" {
        q.to_string()
    } else {
        format!("{q} [{unit}]")
    };
    let mut chart = Chart::new(&format!("{}: {q} against {x}", plan.name), x, &y_label);
    for (label, mut pts) in series {
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut s = Series::points(if label.is_empty() { "cases" } else { &label }, pts);
        s.mark = Mark::LineAndPoints;
        chart = chart.with(s);
    }
    let stem = format!("plots/{q}-vs-{}", x.replace('.', "_"));
    chart.write(&dir.join(&stem))?;
    Ok(Some(stem))
}

/// `report.md`: what ran, the tables, the regressions, the figures and the failures.
pub fn report(
    plan: &Plan,
    records: &[Option<CaseRecord>],
    fits: &[GroupFit],
    plots: &[String],
    summary: &str,
) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# Study {}\n", plan.name);
    let _ = writeln!(
        s,
        "From `{}`: {} cases over {}. Results per case: [results.csv](results.csv); \
         totals: [summary.csv](summary.csv); fits: [regressions.csv](regressions.csv).\n",
        plan.study_file.display(),
        plan.cases.len(),
        plan.parameters.join(", ")
    );
    let _ = writeln!(s, "| quantity | value | unit |\n|---|---|---|");
    for line in summary.lines().skip(1) {
        let _ = writeln!(s, "| {} |", line.replace(',', " | "));
    }
    let _ = writeln!(s, "\n## Collected quantities\n");
    for c in &plan.collect {
        let unit = records
            .iter()
            .flatten()
            .find_map(|r| r.value(&c.quantity))
            .map_or("?".to_string(), |v| v.unit.clone());
        let _ = writeln!(s, "- `{}` [{unit}] from stage {}", c.quantity, c.stage);
    }
    if !fits.is_empty() {
        let _ = writeln!(s, "\n## Regressions\n");
        for g in fits {
            let _ = writeln!(s, "`{}`, group {}:", g.regression.formula, g.group);
            match &g.fit {
                Ok(f) => {
                    let _ = writeln!(
                        s,
                        "n = {}, R^2 = {:.4}, adjusted R^2 = {:.4}\n\n| term | coefficient | std. error |\n|---|---|---|",
                        f.n, f.r2, f.adjusted_r2
                    );
                    for (j, t) in g.regression.terms.iter().enumerate() {
                        let _ = writeln!(
                            s,
                            "| {t} | {:.6e} | {:.3e} |",
                            f.coefficients[j], f.std_errors[j]
                        );
                    }
                    s.push('\n');
                }
                Err(e) => {
                    let _ = writeln!(s, "not fitted: {e}\n");
                }
            }
        }
    }
    if !plots.is_empty() {
        let _ = writeln!(s, "## Figures\n");
        for p in plots {
            let _ = writeln!(s, "![{p}]({p}.png) ([SVG]({p}.svg))\n");
        }
    }
    let unfinished: Vec<_> = plan
        .cases
        .iter()
        .zip(records)
        .filter(|(_, r)| !r.as_ref().is_some_and(CaseRecord::completed))
        .collect();
    if !unfinished.is_empty() {
        let _ = writeln!(s, "## Cases that did not complete\n");
        for (case, rec) in unfinished {
            let why = match rec.as_ref().map(|r| &r.outcome) {
                Some(roadgrip_state::RunOutcome::Failed { message }) => message.clone(),
                Some(roadgrip_state::RunOutcome::Interrupted { at }) => {
                    format!("interrupted at {at}")
                }
                _ => "no record (not run, or cut off)".into(),
            };
            let _ = writeln!(
                s,
                "- [{}]({}/) ({}): {}",
                case.id,
                case.dir_name(),
                outcome_word(rec.as_ref()),
                why
            );
        }
    }
    s
}
