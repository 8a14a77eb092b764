//! Plain CSV tables (a header row, then numeric rows) written atomically, for spreadsheets, and
//! the comment lines (`#` first) of the CSV files the stages read.

use crate::atomic::write_atomic;
use crate::summary::csv_field;
use crate::StateError;
use std::fmt::Write;
use std::path::Path;

/// A table of named columns; every row has one value per column.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub columns: Vec<String>,
    pub rows: Vec<Vec<String>>,
}

impl Table {
    pub fn new(columns: &[&str]) -> Self {
        Table {
            columns: columns.iter().map(|c| c.to_string()).collect(),
            rows: Vec::new(),
        }
    }

    /// Append a row of numbers.
    ///
    /// # Panics
    /// If the row does not have one value per column (a programming error).
    pub fn push(&mut self, values: &[f64]) {
        assert_eq!(
            values.len(),
            self.columns.len(),
            "row length does not match the columns"
        );
        self.rows
            .push(values.iter().map(|v| format!("{v}")).collect());
    }

    /// Append a row of already formatted cells.
    pub fn push_cells(&mut self, cells: Vec<String>) {
        assert_eq!(
            cells.len(),
            self.columns.len(),
            "row length does not match the columns"
        );
        self.rows.push(cells);
    }

    pub fn to_csv(&self) -> String {
        let mut s = String::new();
        let head: Vec<String> = self.columns.iter().map(|c| csv_field(c)).collect();
        let _ = writeln!(s, "{}", head.join(","));
        for r in &self.rows {
            let cells: Vec<String> = r.iter().map(|c| csv_field(c)).collect();
            let _ = writeln!(s, "{}", cells.join(","));
        }
        s
    }

    pub fn write(&self, path: &Path) -> Result<(), StateError> {
        write_atomic(path, self.to_csv().as_bytes())
    }
}

/// Whether `line` is a comment of a CSV file (`#` as its first character).
pub fn is_comment(line: &str) -> bool {
    line.starts_with('#')
}

/// The lines of `text` that are not comments ([`is_comment`]).
pub fn uncommented_lines(text: &str) -> impl Iterator<Item = &str> {
    text.lines().filter(|l| !is_comment(l))
}
