//! Progress of long work inside a stage, on stderr: Newton increments and iterations of a
//! static solve, time steps of a transient.
//!
//! Three modes ([`ProgressMode::detect`]):
//! - [`ProgressMode::Live`] (stderr is a terminal): one line redrawn in place with the stage,
//!   where the work is (increment, Newton iteration and relative residual; or time step, step
//!   size and simulated time), the elapsed time and an estimate of the rest;
//! - [`ProgressMode::Log`] (stderr is a file or pipe, as in CI logs): one line per stage, when
//!   it ends ([`Progress::finish`]);
//! - [`ProgressMode::Quiet`] (`--quiet`): nothing.
//!
//! The estimate of the rest is elapsed x (1 - f) / f for the fraction f of the work done
//! (simulated time over end time; steps and load factor for a static solve), shown from
//! f = 1 % on. Updates are cheap: a live line is redrawn at most every [`REDRAW_MS`] ms, and
//! the text of an update is only formatted when it will be drawn.

use indicatif::{ProgressBar, ProgressStyle};
use std::io::{IsTerminal, Write};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

/// Shortest interval between two redraws of a live line, ms.
pub const REDRAW_MS: u64 = 100;

/// Where progress goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ProgressMode {
    /// A live line on a terminal.
    Live,
    /// One line per stage (logs).
    Log,
    /// Nothing.
    Quiet,
}

impl ProgressMode {
    /// `Quiet` when `quiet` (the `--quiet` flag), otherwise `Live` when stderr is a terminal
    /// and `Log` when it is not.
    pub fn detect(quiet: bool) -> Self {
        if quiet {
            ProgressMode::Quiet
        } else if std::io::stderr().is_terminal() {
            ProgressMode::Live
        } else {
            ProgressMode::Log
        }
    }
}

/// Newton's state during a static solve, as the driver reports it after each iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonStatus<'a> {
    /// Name of the load step ("inflation", "wheel load 4000 N").
    pub step: &'a str,
    /// Index of the step (0-based) and number of steps of the solve.
    pub step_index: usize,
    pub steps: usize,
    /// Increment of the step (1-based) and its load factor reached so far, 0..1.
    pub increment: usize,
    pub load_factor: f64,
    /// Newton iteration of the increment (0-based) and |R_free| / reference force.
    pub iteration: usize,
    pub residual: f64,
}

/// A time-stepping loop's state after an accepted step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeStatus {
    /// Accepted steps so far.
    pub step: u64,
    /// Simulated time reached and the end time, s.
    pub time_s: f64,
    pub end_s: f64,
    /// Size of the last step, s.
    pub dt_s: f64,
}

impl NewtonStatus<'_> {
    /// Fraction of the solve done: (steps done + load factor) / steps.
    pub fn fraction(&self) -> f64 {
        ((self.step_index as f64 + self.load_factor) / self.steps.max(1) as f64).clamp(0.0, 1.0)
    }

    /// The live text: `wheel load 4000 N (3/3): increment 2, load 0.50, iteration 4, residual 3.1e-5`.
    pub fn describe(&self) -> String {
        format!(
            "{} ({}/{}): increment {}, load {:.2}, iteration {}, residual {:.1e}",
            self.step,
            self.step_index + 1,
            self.steps,
            self.increment,
            self.load_factor,
            self.iteration,
            self.residual
        )
    }
}

impl TimeStatus {
    /// Fraction of the run done: simulated time over end time.
    pub fn fraction(&self) -> f64 {
        if self.end_s > 0.0 {
            (self.time_s / self.end_s).clamp(0.0, 1.0)
        } else {
            1.0
        }
    }

    /// The live text: `step 120, t = 1200 s of 2500 s, dt 12.5 s`.
    pub fn describe(&self) -> String {
        format!(
            "step {}, t = {} of {}, dt {}",
            self.step,
            seconds(self.time_s),
            seconds(self.end_s),
            seconds(self.dt_s)
        )
    }
}

/// A duration or simulated time for people: `0.0123 s`, `12.3 s`, `4 min 05 s`, `2 h 03 min`.
pub fn seconds(s: f64) -> String {
    if !s.is_finite() {
        return format!("{s} s");
    }
    if s < 1.0 {
        format!("{s:.3e} s")
    } else if s < 60.0 {
        format!("{s:.1} s")
    } else if s < 3600.0 {
        let m = (s / 60.0).floor();
        format!("{m:.0} min {:02.0} s", (s - 60.0 * m).floor())
    } else {
        let h = (s / 3600.0).floor();
        format!("{h:.0} h {:02.0} min", ((s - 3600.0 * h) / 60.0).floor())
    }
}

/// Estimate of the time left, s: elapsed x (1 - f) / f; `None` below f = 1 % (too early to
/// tell).
pub fn time_left_s(elapsed_s: f64, fraction: f64) -> Option<f64> {
    (fraction >= 0.01).then(|| elapsed_s * (1.0 - fraction.min(1.0)) / fraction)
}

/// The progress reporter of one stage.
#[derive(Debug)]
pub struct Progress {
    stage: String,
    mode: ProgressMode,
    started: Instant,
    bar: Option<ProgressBar>,
    /// Time of the last redraw, ms after `started` (+1, so that 0 means never drawn).
    drawn_ms: AtomicU64,
}

impl Progress {
    /// A reporter for `stage` (the binary or stage name shown first on the line).
    pub fn new(stage: &str, mode: ProgressMode) -> Self {
        let bar = (mode == ProgressMode::Live).then(|| {
            let bar = ProgressBar::new(1000);
            bar.set_style(
                ProgressStyle::with_template("{prefix} [{bar:24}] {percent:>3}% {wide_msg}")
                    .expect("valid progress template")
                    .progress_chars("=> "),
            );
            bar.set_prefix(stage.to_string());
            bar
        });
        Progress {
            stage: stage.to_string(),
            mode,
            started: Instant::now(),
            bar,
            drawn_ms: AtomicU64::new(0),
        }
    }

    /// A reporter that shows nothing.
    pub fn quiet() -> Self {
        Progress::new("", ProgressMode::Quiet)
    }

    pub fn mode(&self) -> ProgressMode {
        self.mode
    }

    /// Seconds since the reporter was made.
    pub fn elapsed_s(&self) -> f64 {
        self.started.elapsed().as_secs_f64()
    }

    /// Report Newton's state (call after each iteration).
    pub fn newton(&self, s: &NewtonStatus) {
        self.update(s.fraction(), || s.describe());
    }

    /// Report a time-stepping loop's state (call after each accepted step).
    pub fn time(&self, s: &TimeStatus) {
        self.update(s.fraction(), || s.describe());
    }

    /// Redraw the live line with `fraction` done and the text `describe()`, at most every
    /// [`REDRAW_MS`] ms; nothing in the other modes.
    pub fn update(&self, fraction: f64, describe: impl FnOnce() -> String) {
        let Some(bar) = &self.bar else { return };
        let now_ms = self.started.elapsed().as_millis() as u64 + 1;
        let last = self.drawn_ms.load(Ordering::Relaxed);
        if last != 0 && now_ms < last + REDRAW_MS {
            return;
        }
        self.drawn_ms.store(now_ms, Ordering::Relaxed);
        let elapsed = self.elapsed_s();
        let left = time_left_s(elapsed, fraction)
            .map_or_else(|| "?".to_string(), |t| format!("~{}", seconds(t)));
        bar.set_position((1000.0 * fraction.clamp(0.0, 1.0)) as u64);
        bar.set_message(format!(
            "{} | {} elapsed, {left} left",
            describe(),
            seconds(elapsed)
        ));
    }

    /// The stage is over: clear the live line; in a log, write the one line of the stage,
    /// `<stage>: <summary> (<elapsed>)`.
    pub fn finish(&self, summary: &str) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
        if self.mode == ProgressMode::Log {
            let _ = writeln!(std::io::stderr(), "{}", self.log_line(summary));
        }
    }

    /// The line [`Progress::finish`] writes in a log.
    pub fn log_line(&self, summary: &str) -> String {
        format!("{}: {summary} ({})", self.stage, seconds(self.elapsed_s()))
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn test_time_left_is_elapsed_times_remaining_over_done_and_unknown_below_one_percent() {
        assert_eq!(time_left_s(10.0, 0.25), Some(30.0));
        assert_eq!(time_left_s(10.0, 1.0), Some(0.0));
        assert_eq!(time_left_s(10.0, 0.005), None);
    }

    #[test]
    fn test_newton_fraction_counts_finished_steps_and_the_load_factor_of_the_current_one() {
        let s = NewtonStatus {
            step: "wheel load 4000 N",
            step_index: 2,
            steps: 4,
            increment: 3,
            load_factor: 0.5,
            iteration: 4,
            residual: 3.1e-5,
        };
        assert_eq!(s.fraction(), 0.625);
        assert_eq!(
            s.describe(),
            "wheel load 4000 N (3/4): increment 3, load 0.50, iteration 4, residual 3.1e-5"
        );
    }

    #[test]
    fn test_time_fraction_is_simulated_over_end_time_and_the_text_names_step_time_and_dt() {
        let s = TimeStatus {
            step: 120,
            time_s: 1250.0,
            end_s: 2500.0,
            dt_s: 12.5,
        };
        assert_eq!(s.fraction(), 0.5);
        assert_eq!(
            s.describe(),
            "step 120, t = 20 min 50 s of 41 min 40 s, dt 12.5 s"
        );
    }

    #[test]
    fn test_seconds_reads_as_seconds_minutes_or_hours() {
        assert_eq!(seconds(0.0123), "1.230e-2 s");
        assert_eq!(seconds(12.34), "12.3 s");
        assert_eq!(seconds(245.0), "4 min 05 s");
        assert_eq!(seconds(7380.0), "2 h 03 min");
    }

    #[test]
    fn test_quiet_and_log_modes_draw_no_live_line_and_log_names_the_stage() {
        let p = Progress::new("tire-heat", ProgressMode::Log);
        p.time(&TimeStatus {
            step: 1,
            time_s: 1.0,
            end_s: 2.0,
            dt_s: 1.0,
        });
        assert!(p.bar.is_none());
        assert!(p
            .log_line("transient, 10 steps to 2500 s")
            .starts_with("tire-heat: transient, 10 steps to 2500 s ("));
        assert!(Progress::quiet().bar.is_none());
    }
}
