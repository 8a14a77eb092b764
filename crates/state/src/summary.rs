//! `summary.csv`: the headline results of a stage as rows `quantity,value,unit`, so that
//! spreadsheets and scripts read results without parsing RON. Units are spelt with powers as
//! `^` (`m^2`, `m^3`, `W/(m^2 K)`), and `-` marks a number without a unit (a count, a ratio) or a
//! text.

use crate::atomic::write_atomic;
use crate::StateError;
use std::path::Path;

/// One headline result.
#[derive(Debug, Clone, PartialEq)]
pub struct SummaryRow {
    pub quantity: String,
    pub value: String,
    pub unit: String,
}

/// The rows of a `summary.csv`, in the order they were added.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Summary {
    pub rows: Vec<SummaryRow>,
}

impl Summary {
    pub fn new() -> Self {
        Self::default()
    }

    /// A numeric result, written with enough digits to round-trip.
    pub fn num(&mut self, quantity: &str, value: f64, unit: &str) -> &mut Self {
        self.text(quantity, &format!("{value}"), unit)
    }

    /// A textual result (a name, a verdict).
    pub fn text(&mut self, quantity: &str, value: &str, unit: &str) -> &mut Self {
        self.rows.push(SummaryRow {
            quantity: quantity.to_string(),
            value: value.to_string(),
            unit: unit.to_string(),
        });
        self
    }

    /// The value of a quantity, if present.
    pub fn get(&self, quantity: &str) -> Option<&str> {
        self.rows
            .iter()
            .find(|r| r.quantity == quantity)
            .map(|r| r.value.as_str())
    }

    pub fn to_csv(&self) -> String {
        let mut s = String::from("quantity,value,unit\n");
        for r in &self.rows {
            s.push_str(&format!(
                "{},{},{}\n",
                csv_field(&r.quantity),
                csv_field(&r.value),
                csv_field(&r.unit)
            ));
        }
        s
    }

    pub fn write(&self, path: &Path) -> Result<(), StateError> {
        write_atomic(path, self.to_csv().as_bytes())
    }

    /// A one-screen table for the terminal.
    pub fn to_screen(&self) -> String {
        let w = self
            .rows
            .iter()
            .map(|r| r.quantity.len())
            .max()
            .unwrap_or(0);
        self.rows
            .iter()
            .map(|r| format!("  {:<w$}  {} {}\n", r.quantity, r.value, r.unit))
            .collect()
    }
}

/// Quote a CSV field when it holds a comma, quote or newline.
pub fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_and_rows() {
        let mut s = Summary::new();
        s.num("footprint_length", 160.2, "mm")
            .text("method", "nnls, pruned", "-");
        assert_eq!(
            s.to_csv(),
            "quantity,value,unit\nfootprint_length,160.2,mm\nmethod,\"nnls, pruned\",-\n"
        );
        assert_eq!(s.get("footprint_length"), Some("160.2"));
    }
}
