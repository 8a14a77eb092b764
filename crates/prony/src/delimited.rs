//! Lines and cells of a delimited text export as instruments and spreadsheets write them:
//! an optional UTF-8 byte-order mark, LF or CRLF line ends, `,`, `;` or tab separators (with
//! `;` or tab, a decimal comma is read as a decimal point: the European locale export),
//! cells in double quotes (`""` inside is one quote), trailing empty cells, and blank lines
//! (also lines of separators only). Lines starting with `#` are comments.

use roadgrip_state::table::is_comment;

/// How the cells of one file are separated and how its numbers are written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Dialect {
    pub separator: char,
    /// `1,5` means 1.5 (only with a separator other than `,`).
    pub decimal_comma: bool,
}

impl Dialect {
    /// The dialect of a file from its header line: `;` if it holds one, else a tab if it holds
    /// one, else `,`.
    pub fn of_header(header: &str) -> Self {
        let separator = if header.contains(';') {
            ';'
        } else if header.contains('\t') {
            '\t'
        } else {
            ','
        };
        Dialect {
            separator,
            decimal_comma: separator != ',',
        }
    }

    /// The cells of a line, trimmed and unquoted, trailing empty cells dropped.
    pub fn cells(&self, line: &str) -> Vec<String> {
        let mut out = Vec::new();
        let mut cell = String::new();
        let mut quoted = false;
        let mut chars = line.chars().peekable();
        while let Some(c) = chars.next() {
            match c {
                '"' if quoted && chars.peek() == Some(&'"') => {
                    cell.push('"');
                    chars.next();
                }
                '"' => quoted = !quoted,
                c if c == self.separator && !quoted => {
                    out.push(cell.trim().to_string());
                    cell.clear();
                }
                c => cell.push(c),
            }
        }
        out.push(cell.trim().to_string());
        while out.last().is_some_and(|c| c.is_empty()) {
            out.pop();
        }
        out
    }

    /// A finite number written in this dialect, or `None`.
    pub fn number(&self, cell: &str) -> Option<f64> {
        let v = if self.decimal_comma && cell.contains(',') {
            cell.replace(',', ".").parse::<f64>().ok()
        } else {
            cell.parse::<f64>().ok()
        };
        v.filter(|v| v.is_finite())
    }
}

/// The lines of `text` that hold data or headers, numbered from 1: the byte-order mark
/// removed, comments (`#`) and blank lines (also lines of separators, spaces and quotes only)
/// skipped. CRLF line ends are removed by [`str::lines`].
pub fn content_lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    text.lines().enumerate().filter_map(|(i, l)| {
        let t = l.trim();
        let blank = t.chars().all(|c| matches!(c, ',' | ';' | '\t' | '"' | ' '));
        (!blank && !is_comment(t)).then_some((i + 1, l))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quoted_cells_keep_their_separators_and_trailing_empties_are_dropped() {
        let d = Dialect::of_header("f;E_stor");
        assert_eq!(d.separator, ';');
        assert_eq!(
            d.cells("\"1,5\"; \"a \"\"b\"\"\";;"),
            vec!["1,5", "a \"b\""]
        );
        assert_eq!(d.number("1,5E+03"), Some(1500.0));
        let c = Dialect::of_header("f,E_stor");
        assert_eq!(c.number("1,5"), None);
    }

    #[test]
    fn bom_comments_and_separator_only_lines_are_skipped() {
        let lines: Vec<(usize, &str)> =
            content_lines("\u{feff}a,b\r\n# note\r\n,,\r\n\r\n1,2\r\n").collect();
        assert_eq!(lines, vec![(1, "a,b"), (5, "1,2")]);
    }
}
