//! Reading CalculiX's `.dat` output (`*NODE PRINT`, `*CONTACT PRINT`) and running `ccx`.
//!
//! A `.dat` file is a sequence of blocks, each a header line such as
//! ` displacements (vx,vy,vz) for set CONTACT and time  0.1000000E+01` followed by rows of
//! an integer id and numbers. [`DatFile`] keeps every block; [`DatFile::last`] gives the last
//! block of a kind for a set (ccx prints every increment, so the last one is the converged
//! end of the last step), [`DatFile::at_time`] the last block up to a step time.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// One block of a `.dat` file.
#[derive(Debug, Clone, PartialEq)]
pub struct DatBlock {
    /// What is printed: "displacements", "forces", "contact stress", ...
    pub kind: String,
    /// The node or element set ("" for "all contact elements").
    pub set: String,
    /// The total time of the increment (ccx adds up the step times).
    pub time: f64,
    /// (id, values) per row.
    pub rows: Vec<(u32, Vec<f64>)>,
}

/// A parsed `.dat` file.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DatFile {
    pub blocks: Vec<DatBlock>,
}

/// ccx numbers such as `1.234E-01`, and `-1.2-100` without the E for three-digit exponents.
fn number(t: &str) -> Option<f64> {
    t.parse().ok().or_else(|| {
        let k = t[1..].rfind(['-', '+'])? + 1;
        format!("{}E{}", &t[..k], &t[k..]).parse().ok()
    })
}

fn header(line: &str) -> Option<(String, String, f64)> {
    let (head, time) = line.rsplit_once(" and time")?;
    let time = number(time.trim())?;
    let kind = head.split(" (").next()?.trim().to_string();
    let set = head
        .rsplit_once(" for set ")
        .map_or(String::new(), |(_, s)| s.trim().to_string());
    Some((kind, set, time))
}

impl DatFile {
    pub fn parse(text: &str) -> Self {
        let mut blocks: Vec<DatBlock> = Vec::new();
        for line in text.lines() {
            if let Some((kind, set, time)) = header(line) {
                blocks.push(DatBlock {
                    kind,
                    set,
                    time,
                    rows: vec![],
                });
                continue;
            }
            let Some(b) = blocks.last_mut() else { continue };
            let mut f = line.split_whitespace();
            let Some(id) = f.next().and_then(|t| t.parse::<u32>().ok()) else {
                continue;
            };
            let v: Option<Vec<f64>> = f.map(number).collect();
            if let Some(v) = v.filter(|v| !v.is_empty()) {
                b.rows.push((id, v));
            }
        }
        DatFile { blocks }
    }

    /// The last block of `kind` (its start, e.g. "displacements") for `set`.
    pub fn last(&self, kind: &str, set: &str) -> Option<&DatBlock> {
        self.blocks
            .iter()
            .rev()
            .find(|b| b.kind.starts_with(kind) && b.set.eq_ignore_ascii_case(set))
    }

    /// Every block of `kind` for `set`, in the order printed.
    pub fn all<'a>(&'a self, kind: &'a str, set: &'a str) -> impl Iterator<Item = &'a DatBlock> {
        self.blocks
            .iter()
            .filter(move |b| b.kind.starts_with(kind) && b.set.eq_ignore_ascii_case(set))
    }

    /// The last block of `kind` for `set` at a total time <= `time` (+ 1e-9).
    pub fn at_time(&self, kind: &str, set: &str, time: f64) -> Option<&DatBlock> {
        self.blocks.iter().rev().find(|b| {
            b.kind.starts_with(kind) && b.set.eq_ignore_ascii_case(set) && b.time <= time + 1e-9
        })
    }
}

/// A failed ccx run.
#[derive(Debug, thiserror::Error)]
pub enum CcxError {
    #[error("could not start ccx ({0}): install CalculiX (apt-get install calculix-ccx)")]
    Missing(std::io::Error),
    #[error("ccx failed on {input}: {message}")]
    Failed { input: PathBuf, message: String },
    #[error("could not read or write {0}: {1}")]
    Io(PathBuf, std::io::Error),
}

/// A finished ccx run.
#[derive(Debug, Clone)]
pub struct CcxRun {
    pub dat: DatFile,
    /// Wall time of the ccx process, s.
    pub wall_s: f64,
    /// ccx's standard output.
    pub log: String,
    /// The `*ERROR` line (or exit status) of a run that stopped early; the `.dat` then holds
    /// the increments that converged.
    pub error: Option<String>,
}

/// Write `deck` to `dir/stem.inp`, run `ccx -i stem` there with `threads` threads and read
/// `dir/stem.dat`. A run that prints `*ERROR` (e.g. too many cut-backs) or exits with an
/// error is returned with [`CcxRun::error`] set when it wrote a `.dat`, a failure otherwise.
pub fn run_ccx(dir: &Path, stem: &str, deck: &str, threads: usize) -> Result<CcxRun, CcxError> {
    let inp = dir.join(format!("{stem}.inp"));
    std::fs::write(&inp, deck).map_err(|e| CcxError::Io(inp.clone(), e))?;
    let started = Instant::now();
    let out = Command::new("ccx")
        .arg("-i")
        .arg(stem)
        .current_dir(dir)
        .env("OMP_NUM_THREADS", threads.to_string())
        .env("CCX_NPROC_EQUATION_SOLVER", threads.to_string())
        .env("CCX_NPROC_RESULTS", threads.to_string())
        .output()
        .map_err(CcxError::Missing)?;
    let wall_s = started.elapsed().as_secs_f64();
    let log = String::from_utf8_lossy(&out.stdout).to_string();
    let _ = std::fs::write(dir.join(format!("{stem}.log")), &log);
    let fail = |message: String| CcxError::Failed {
        input: inp.clone(),
        message,
    };
    let mut error = log
        .lines()
        .find(|l| l.contains("*ERROR"))
        .map(|l| l.trim().to_string());
    if error.is_none() && !out.status.success() {
        let tail: Vec<&str> = log.lines().rev().take(5).collect();
        error = Some(format!(
            "exit status {}; last lines: {}",
            out.status,
            tail.into_iter().rev().collect::<Vec<_>>().join(" | ")
        ));
    }
    let dat_path = dir.join(format!("{stem}.dat"));
    let text = match std::fs::read_to_string(&dat_path) {
        Ok(t) => t,
        Err(e) => {
            return Err(match error {
                Some(message) => fail(message),
                None => CcxError::Io(dat_path, e),
            })
        }
    };
    Ok(CcxRun {
        dat: DatFile::parse(&text),
        wall_s,
        log,
        error,
    })
}

/// The `.dat` of an earlier run `dir/stem` (wall time unknown: NaN).
pub fn read_ccx(dir: &Path, stem: &str) -> Result<CcxRun, CcxError> {
    let dat_path = dir.join(format!("{stem}.dat"));
    let text = std::fs::read_to_string(&dat_path).map_err(|e| CcxError::Io(dat_path, e))?;
    Ok(CcxRun {
        dat: DatFile::parse(&text),
        wall_s: f64::NAN,
        log: String::new(),
        error: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn test_dat_blocks_parse_with_sets_times_and_short_exponents() {
        let text = "
 displacements (vx,vy,vz) for set CONTACT and time  0.5000000E+00

         1  1.000000E-03 -2.0E-04  3.0-101
         7  0.0 0.0 0.0

 forces (fx,fy,fz) for set ROADREF and time  0.1000000E+01

       101  1.0E+00  2.0E+00  4.0E+03

 contact stress (slave node,press,tang1,tang2) for all contact elements and time  0.1000000E+01

        12  2.5E+05  0.0  0.0
";
        let d = DatFile::parse(text);
        assert_eq!(d.blocks.len(), 3);
        let u = d.last("displacements", "contact").unwrap();
        assert_eq!(u.time, 0.5);
        assert_eq!(u.rows[0], (1, vec![1e-3, -2e-4, 3.0e-101]));
        assert_eq!(u.rows.len(), 2);
        assert_eq!(d.last("forces", "ROADREF").unwrap().rows[0].1[2], 4.0e3);
        let c = d.last("contact stress", "").unwrap();
        assert_eq!(c.rows[0], (12, vec![2.5e5, 0.0, 0.0]));
        assert!(d.at_time("displacements", "CONTACT", 0.4).is_none());
    }
}
