//! Reading a stage's `summary.csv` (rows `quantity,value,unit`, fields quoted when they hold
//! a comma), for the quantities a study collects.

use roadgrip_state::summary::{Summary, SummaryRow};
use roadgrip_state::StateError;
use std::path::Path;

/// Read `summary.csv`; a file without the `quantity,value,unit` header is refused.
pub fn read(path: &Path) -> Result<Summary, StateError> {
    let text = std::fs::read_to_string(path).map_err(|source| StateError::Io {
        path: path.to_path_buf(),
        action: "read",
        source,
    })?;
    let mut lines = text.lines();
    if lines.next().map(str::trim) != Some("quantity,value,unit") {
        return Err(StateError::invalid(
            path.display().to_string(),
            "header",
            "must be `quantity,value,unit`",
        ));
    }
    let mut s = Summary::new();
    for (i, line) in lines.enumerate().filter(|(_, l)| !l.trim().is_empty()) {
        let cells = split(line);
        if cells.len() != 3 {
            return Err(StateError::Parse {
                path: path.to_path_buf(),
                line: i + 2,
                column: 1,
                message: format!(
                    "expected 3 fields quantity,value,unit, found {}",
                    cells.len()
                ),
            });
        }
        let mut c = cells.into_iter();
        let (quantity, value, unit) = (c.next(), c.next(), c.next());
        s.rows.push(SummaryRow {
            quantity: quantity.unwrap_or_default(),
            value: value.unwrap_or_default(),
            unit: unit.unwrap_or_default(),
        });
    }
    Ok(s)
}

/// Split one CSV line, undoing the quoting of `roadgrip_state::summary::csv_field`.
pub fn split(line: &str) -> Vec<String> {
    let mut cells = vec![String::new()];
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(ch) = chars.next() {
        match (ch, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                chars.next();
                cells.last_mut().expect("a cell").push('"');
            }
            ('"', _) => quoted = !quoted,
            (',', false) => cells.push(String::new()),
            (c, _) => cells.last_mut().expect("a cell").push(c),
        }
    }
    cells
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_written_summary_reads_back_with_quoted_fields() {
        let mut s = Summary::new();
        s.num("peak_temperature", 61.25, "C")
            .text("method", "nnls, \"pruned\"", "-");
        let p = std::env::temp_dir().join(format!("roadgrip-summary-{}.csv", std::process::id()));
        s.write(&p).unwrap();
        assert_eq!(read(&p).unwrap(), s);
        std::fs::remove_file(p).unwrap();
    }
}
