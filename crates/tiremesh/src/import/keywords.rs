//! The lexical layer of an Abaqus input file: keyword lines with their parameters and data
//! lines, the fields of a line, and the file's name on every error with its line.

use crate::Error;

/// The file being read, named by every error.
pub(super) struct Source<'a> {
    pub file: &'a str,
}

impl Source<'_> {
    /// An import error at `line` (0: the file as a whole).
    pub fn err(&self, line: usize, message: String) -> Error {
        Error::Import {
            file: self.file.to_string(),
            line,
            message,
        }
    }

    /// Field `s` of line `l` as a number.
    pub fn num(&self, l: &Line, s: &str) -> Result<f64, Error> {
        s.parse::<f64>()
            .map_err(|_| self.err(l.no, format!("expected a number, found \"{s}\"")))
    }

    /// Field `s` of line `l` as an integer id.
    pub fn int(&self, l: &Line, s: &str) -> Result<i64, Error> {
        s.parse::<i64>()
            .map_err(|_| self.err(l.no, format!("expected an integer id, found \"{s}\"")))
    }
}

/// A data line and its number in the file.
pub(super) struct Line {
    pub no: usize,
    pub text: String,
}

/// A keyword with its parameters (upper-case keys; values as written).
pub(super) struct Keyword {
    pub no: usize,
    pub name: String,
    pub params: Vec<(String, String)>,
    pub data: Vec<Line>,
}

impl Keyword {
    pub fn param(&self, key: &str) -> Option<&str> {
        self.params
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }
    pub fn flag(&self, key: &str) -> bool {
        self.params.iter().any(|(k, _)| k == key)
    }
}

/// The keywords of `text` with their data lines: comments (`**`) and blank lines skipped, a
/// data line ending in a comma joined with the next.
pub(super) fn split_keywords(text: &str) -> Vec<Keyword> {
    let mut out: Vec<Keyword> = Vec::new();
    let mut pending: Option<Line> = None;
    for (i, raw) in text.lines().enumerate() {
        let t = raw.trim();
        if t.is_empty() || t.starts_with("**") {
            continue;
        }
        if let Some(kw) = t.strip_prefix('*') {
            pending = None;
            let mut parts = kw.split(',').map(str::trim);
            let name = parts.next().unwrap_or("").to_ascii_uppercase();
            let params = parts
                .filter(|p| !p.is_empty())
                .map(|p| match p.split_once('=') {
                    Some((k, v)) => (k.trim().to_ascii_uppercase(), v.trim().to_string()),
                    None => (p.to_ascii_uppercase(), String::new()),
                })
                .collect();
            out.push(Keyword {
                no: i + 1,
                name,
                params,
                data: Vec::new(),
            });
            continue;
        }
        let line = match pending.take() {
            Some(mut p) => {
                p.text.push_str(t);
                p
            }
            None => Line {
                no: i + 1,
                text: t.to_string(),
            },
        };
        if line.text.ends_with(',') {
            pending = Some(line);
        } else if let Some(k) = out.last_mut() {
            k.data.push(line);
        }
    }
    if let (Some(p), Some(k)) = (pending, out.last_mut()) {
        k.data.push(p);
    }
    out
}

/// The non-empty comma-separated fields of a data line.
pub(super) fn fields(l: &Line) -> Vec<&str> {
    l.text
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect()
}
