//! The reference programs of the cross-check tests: CalculiX (`ccx`).
//!
//! A cross-check that cannot run must not show as passed. The tests that need `ccx` are marked
//! `#[ignore = "needs CalculiX (ccx): run with --ignored"]`, so `cargo test --release
//! --workspace` lists them as ignored with that reason; they run with `-- --ignored` (CI does,
//! after installing Debian's `calculix-ccx`). Each such test starts with [`ccx_or_skip`]:
//!
//! - `ccx` found: the test runs;
//! - `ccx` missing, `ROADGRIP_REQUIRE_CCX` unset or `0`: the test prints
//!   `SKIPPED: <test>: ccx not found (install calculix-ccx)` on the terminal (past the test
//!   harness's output capture) and returns;
//! - `ccx` missing, `ROADGRIP_REQUIRE_CCX=1` (CI): the test fails with that reason.

use std::io::Write;
use std::process::Command;

/// The environment switch that makes a missing `ccx` a test failure.
pub const REQUIRE_CCX_VAR: &str = "ROADGRIP_REQUIRE_CCX";

/// Whether `ccx` can be started from the PATH.
pub fn ccx_available() -> bool {
    Command::new("ccx").arg("-v").output().is_ok()
}

/// Whether a missing `ccx` must fail the test: `ROADGRIP_REQUIRE_CCX` is `1`. Unset, empty or
/// `0` is not required; any other value is refused (a typo must not turn the switch off).
pub fn ccx_required() -> bool {
    match std::env::var(REQUIRE_CCX_VAR) {
        Err(_) => false,
        Ok(v) => match v.trim() {
            "" | "0" => false,
            "1" => true,
            other => panic!("{REQUIRE_CCX_VAR} must be 0 or 1, found `{other}`"),
        },
    }
}

/// Start of a test that needs `ccx`: `true` when `ccx` is there and the test should go on;
/// `false` after printing the skip reason for `test` when it is missing and not required;
/// panics with the reason when it is missing and `ROADGRIP_REQUIRE_CCX=1`.
pub fn ccx_or_skip(test: &str) -> bool {
    if ccx_available() {
        return true;
    }
    let reason = "ccx not found (install calculix-ccx)";
    if ccx_required() {
        panic!("{test}: {reason}, and {REQUIRE_CCX_VAR}=1 requires it");
    }
    // Straight to the stderr handle: the test harness captures `print!`/`eprint!` of a
    // passing test, and this line must be seen.
    let _ = writeln!(
        std::io::stderr(),
        "SKIPPED: {test}: {reason}; set {REQUIRE_CCX_VAR}=1 to make this a failure"
    );
    false
}
