//! Bad input to `tire-static` is refused before any work, with the flag or file and field
//! named and nothing written.

use std::path::PathBuf;
use std::process::Command;

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("tire-static-bad-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// Run tire-static with `args` and `--out DIR`; it must fail, say `expect` and write nothing.
fn refused(name: &str, args: &[&str], expect: &[&str]) {
    let out = scratch(name);
    let o = Command::new(env!("CARGO_BIN_EXE_tire-static"))
        .args(args)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "{name}: accepted");
    assert!(!err.contains("panicked"), "{name}: {err}");
    for e in expect {
        assert!(err.contains(e), "{name}: expected {e:?} in {err}");
    }
    assert!(!out.exists(), "{name}: wrote {}", out.display());
}

#[test]
fn test_impossible_loads_pressure_and_mesh_densities_are_refused_before_any_work() {
    let p = ["--preset", "piarc-165r15"];
    let with = |extra: &[&'static str]| [&p[..], extra].concat();
    refused(
        "negative-load",
        &with(&["--loads", "-4000N"]),
        &["--loads", "> 0 N"],
    );
    refused(
        "descending",
        &with(&["--loads", "4000,2000N"]),
        &["--loads", "ascending"],
    );
    refused(
        "pressure",
        &with(&["--pressure", "-2kPa"]),
        &["--pressure", "(0, 2 MPa)"],
    );
    refused("unit", &with(&["--pressure", "200kg"]), &["200kg"]);
    refused(
        "segments",
        &with(&["--segments", "3"]),
        &["mesh.segments", "8..=100000"],
    );
    refused(
        "element",
        &with(&["--element-size", "80mm"]),
        &["--element-size"],
    );
    refused(
        "contact-segments",
        &with(&["--contact-segments", "47"]),
        &["mesh.contact_segments", "even"],
    );
    refused(
        "tread-width-grid",
        &[
            &["calibrate"][..],
            &with(&["--tread-width-grid", "110,-5mm"]),
        ]
        .concat(),
        &["--tread-width-grid", "lengths > 0"],
    );
    refused(
        "e-belt",
        &with(&["--e-belt", "-1GPa"]),
        &["--e-belt", "> 0"],
    );
    refused(
        "element-negative",
        &with(&["--element-size", "-4mm"]),
        &["--element-size"],
    );
    refused(
        "absolute-zero",
        &with(&["--temperature", "-300C"]),
        &["-300C"],
    );
}

#[test]
fn test_unknown_preset_missing_file_and_wrong_state_are_refused_with_the_name() {
    refused(
        "preset",
        &["--preset", "nope"],
        &["--preset", "piarc-165r15"],
    );
    refused(
        "tire",
        &["--tire", "/nonexistent/spec.ron"],
        &["/nonexistent/spec.ron"],
    );
    let dir = scratch("state");
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("not_a_mesh.ron");
    std::fs::write(&f, "(schema: \"roadgrip.hydro\", version: 1)").unwrap();
    let fs = f.display().to_string();
    refused("mesh", &["--mesh", &fs], &[&fs]);
    refused(
        "mesh-densities",
        &["--mesh", &fs, "--segments", "72"],
        &[&fs, "prebuilt mesh", "--segments"],
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
