//! Memory of a grid before it is allocated: a stage estimates the bytes its arrays will take
//! and refuses, with the figure, a size this machine cannot hold, instead of dying in the
//! allocator after minutes of work.

/// Share of the machine's physical memory one run may plan to use.
pub const MEMORY_SHARE: f64 = 0.8;

/// Memory a run may use, bytes: [`MEMORY_SHARE`] of `MemTotal` in `/proc/meminfo`, or 8 GiB
/// where that cannot be read.
pub fn limit_bytes() -> f64 {
    let total = std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("MemTotal:"))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|kb| kb.parse::<f64>().ok())
        })
        .map(|kb| kb * 1024.0);
    MEMORY_SHARE * total.unwrap_or(8.0 * 1024f64.powi(3) / MEMORY_SHARE)
}

/// `bytes` as a person reads it: `812 GB`, `3.4 MB`.
pub fn human_bytes(bytes: f64) -> String {
    let units = ["B", "kB", "MB", "GB", "TB", "PB"];
    let mut v = bytes;
    let mut u = 0;
    while v >= 1000.0 && u + 1 < units.len() {
        v /= 1000.0;
        u += 1;
    }
    if v >= 100.0 || u == 0 {
        format!("{v:.0} {}", units[u])
    } else {
        let digits = format!("{v:.2}");
        format!(
            "{} {}",
            digits.trim_end_matches('0').trim_end_matches('.'),
            units[u]
        )
    }
}

/// `Err(problem)` when `bytes` exceed [`limit_bytes`]; `what` says what needs them (`a grid of
/// 400000 x 250000 cells`).
pub fn check_fits(what: &str, bytes: f64) -> Result<(), String> {
    let limit = limit_bytes();
    if bytes.is_finite() && bytes <= limit {
        return Ok(());
    }
    Err(format!(
        "{what} needs {}, more than the limit of {} ({:.0} % of this machine's memory)",
        human_bytes(bytes),
        human_bytes(limit),
        100.0 * MEMORY_SHARE
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn test_a_grid_larger_than_the_machine_is_refused_with_the_figure() {
        let e = check_fits("a grid of 1e11 cells", 8.12e11).unwrap_err();
        assert!(e.contains("812 GB") && e.contains("limit"), "{e}");
        assert!(check_fits("a small grid", 1e6).is_ok());
        assert_eq!(human_bytes(3.4e6), "3.4 MB");
    }
}
