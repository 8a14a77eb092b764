//! Wrong inputs give errors naming the file, the line, the column and what was expected.

mod common;

use common::{fit, scratch, write};

fn error_of(name: &str, text: &str, extra: &[&str]) -> String {
    let dir = scratch(name);
    let input = write(&dir, "in.csv", text);
    match fit(&input, &dir, extra) {
        Ok(_) => panic!("{name}: the fit should have been refused"),
        Err(e) => e.to_string(),
    }
}

const GOOD_ROWS: &str = "20,1,2e6,5e5\n20,10,3e6,8e5\n20,100,4e6,1e6\n\
                         40,1,1e6,2e5\n40,10,2e6,5e5\n40,100,3e6,8e5\n";

#[test]
fn test_unknown_column_is_named_with_line() {
    let e = error_of(
        "unknown",
        &format!(
            "# a comment\ntemperature_c,frequency_hz,storage_pa,loss_pa,humidity\n{GOOD_ROWS}"
        ),
        &[],
    );
    assert!(
        e.contains("in.csv:2:") && e.contains("`humidity`") && e.contains("unknown column"),
        "{e}"
    );
}

#[test]
fn test_non_numeric_cell_is_named_with_line_and_column() {
    let e = error_of(
        "nonnumeric",
        "temperature_c,frequency_hz,storage_pa,loss_pa\n20,1,2e6,5e5\n20,10,abc,8e5\n",
        &[],
    );
    assert!(
        e.contains("in.csv:3:")
            && e.contains("`storage_pa`")
            && e.contains("not a number: \"abc\""),
        "{e}"
    );
}

#[test]
fn test_negative_modulus_is_refused() {
    let e = error_of(
        "negative",
        "f,G_stor,G_loss,T,Set\nHz,MPa,MPa,C,-\n1,2,0.5,20,1\n10,3,-0.8,20,1\n",
        &[],
    );
    assert!(
        e.contains("in.csv:4:") && e.contains("`G_loss`") && e.contains("must be > 0"),
        "{e}"
    );
}

#[test]
fn test_phase_outside_0_90_degrees_is_refused() {
    for (case, phase) in [("phase-high", "95"), ("phase-zero", "0")] {
        let e = error_of(
            case,
            &format!("temperature_c,frequency_hz,complex_modulus_pa,phase_deg\n20,1,2e6,30\n20,10,3e6,{phase}\n"),
            &[],
        );
        assert!(
            e.contains("in.csv:3:") && e.contains("`phase_deg`") && e.contains("(0, 90)"),
            "{e}"
        );
    }
}

#[test]
fn test_single_isotherm_without_shift_file_is_refused() {
    let e = error_of(
        "single",
        "temperature_c,frequency_hz,storage_pa,loss_pa\n20,1,2e6,5e5\n20,10,3e6,8e5\n20,100,4e6,1e6\n",
        &[],
    );
    assert!(
        e.contains("in.csv") && e.contains("single isotherm") && e.contains("--shift-factors"),
        "{e}"
    );
}

#[test]
fn test_single_isotherm_with_shift_file_is_fitted() {
    let dir = scratch("single-ok");
    let input = write(
        &dir,
        "in.csv",
        "temperature_c,frequency_hz,storage_pa,loss_pa\n20,0.1,1.5e6,3e5\n20,1,2e6,5e5\n20,10,3e6,8e5\n20,100,4e6,1e6\n",
    );
    let sf = write(&dir, "aT.csv", "T,log_aT\n20,0.9\n40,-0.8\n");
    let o = fit(&input, &dir, &["--shift-factors", &sf, "--tref", "30"]).unwrap();
    assert!((o.fit.log_at[0] - 0.9).abs() < 1e-12);
    // The card's WLF goes through the table's rows (the one isotherm cannot place it).
    let w = o.material.wlf;
    assert!(
        (w.log10_at(20.0) - 0.9).abs() < 0.05 && (w.log10_at(40.0) + 0.8).abs() < 0.05,
        "{w:?}"
    );
}

#[test]
fn test_isotherm_with_too_few_points_is_refused() {
    let e = error_of(
        "few",
        "temperature_c,frequency_hz,storage_pa,loss_pa\n20,1,2e6,5e5\n20,10,3e6,8e5\n20,100,4e6,1e6\n40,1,1e6,2e5\n",
        &[],
    );
    assert!(
        e.contains("40.0 C has 1 points") && e.contains("at least 3"),
        "{e}"
    );
}

#[test]
fn test_missing_modulus_columns_are_named() {
    let e = error_of(
        "missing",
        "temperature_c,frequency_hz,storage_pa\n20,1,2e6\n",
        &[],
    );
    assert!(
        e.contains("in.csv:1:") && e.contains("storage_pa + loss_pa"),
        "{e}"
    );
}

#[test]
fn test_unit_row_with_unknown_unit_is_refused() {
    let e = error_of(
        "unit",
        "f,G_stor,G_loss,T,Set\nHz,psi,MPa,C,-\n1,2,0.5,20,1\n",
        &[],
    );
    assert!(
        e.contains("in.csv:2:") && e.contains("`G_stor`") && e.contains("\"psi\""),
        "{e}"
    );
}

#[test]
fn test_tensile_columns_with_shear_flag_are_refused() {
    let e = error_of(
        "tensile-flag",
        "f,E_stor,E_loss,T,Set\nHz,MPa,MPa,C,-\n1,2,0.5,20,1\n",
        &["--modulus", "shear"],
    );
    assert!(e.contains("`E_stor`") && e.contains("tensile"), "{e}");
}

#[test]
fn test_impossible_poisson_ratio_is_refused_before_reading() {
    let e = error_of(
        "poisson",
        &format!("temperature_c,frequency_hz,storage_pa,loss_pa\n{GOOD_ROWS}"),
        &["--poisson", "0.5"],
    );
    assert!(e.contains("--poisson") && e.contains("(-1, 0.5)"), "{e}");
}

#[test]
fn test_max_temp_dropping_every_isotherm_is_refused() {
    let e = error_of(
        "maxtemp",
        &format!("temperature_c,frequency_hz,storage_pa,loss_pa\n{GOOD_ROWS}"),
        &["--max-temp", "10C"],
    );
    assert!(e.contains("no isotherm left"), "{e}");
}

#[test]
fn test_shift_file_not_covering_an_isotherm_is_refused() {
    let dir = scratch("shift-range");
    let input = write(
        &dir,
        "in.csv",
        &format!("temperature_c,frequency_hz,storage_pa,loss_pa\n{GOOD_ROWS}"),
    );
    let sf = write(&dir, "aT.csv", "T,log_aT\n20,0.9\n30,0\n");
    let e = fit(&input, &dir, &["--shift-factors", &sf])
        .unwrap_err()
        .to_string();
    assert!(e.contains("aT.csv") && e.contains("40.0 C"), "{e}");
}

#[test]
fn test_two_isotherms_cannot_determine_wlf_c1_and_c2_and_are_refused() {
    let e = error_of(
        "two-isotherms",
        &format!("temperature_c,frequency_hz,storage_pa,loss_pa\n{GOOD_ROWS}"),
        &[],
    );
    assert!(
        e.contains("in.csv")
            && e.contains("two isotherms (20.0 C and 40.0 C)")
            && e.contains("cannot determine the two WLF constants")
            && e.contains("--shift-factors")
            && e.contains("--wlf-c2"),
        "{e}"
    );
}

#[test]
fn test_two_isotherms_with_c2_fixed_on_request_give_the_measured_shift() {
    // The synthetic Table 2.1 set at 20 and 40 C only.
    let text: String = roadgrip_prony::stage::DEFAULT_RHEOLOGY
        .lines()
        .filter(|l| {
            !l.starts_with(|c: char| c.is_ascii_digit() || c == '-')
                || l.starts_with("20,")
                || l.starts_with("40,")
        })
        .map(|l| format!("{l}\n"))
        .collect();
    let dir = scratch("two-c2");
    let input = write(&dir, "in.csv", &text);
    let o = fit(&input, &dir, &["--wlf-c2", "101.6K"]).unwrap();
    assert_eq!(o.fit.isotherms.len(), 2);
    assert_eq!(o.material.wlf.c2_k, 101.6);
    // With c2 at its true value, c1 follows from the one shift: 8.86 within 2 %.
    use roadgrip_prony::synth::SYNTH_WLF;
    assert!(
        (o.material.wlf.c1 / SYNTH_WLF.c1 - 1.0).abs() < 0.02,
        "{:?}",
        o.material.wlf
    );
    assert!(o.material.fit.notes.iter().any(|n| n.contains("--wlf-c2")));
}

#[test]
fn test_wlf_c2_outside_the_physical_range_is_refused() {
    let e = error_of(
        "c2-range",
        &format!("temperature_c,frequency_hz,storage_pa,loss_pa\n{GOOD_ROWS}"),
        &["--wlf-c2", "3582"],
    );
    assert!(e.contains("--wlf-c2") && e.contains("20 .. 400 K"), "{e}");
}

#[test]
fn test_contradictory_duplicate_isotherms_by_set_are_refused_naming_the_lines() {
    // Sets 1 and 2 are both the 20 C sweep; set 2 has twice the loss modulus.
    let e = error_of(
        "dup-set",
        "f,G_stor,G_loss,T,Set\nHz,MPa,MPa,C,-\n\
         1,2,0.5,20,1\n10,3,0.8,20,1\n100,4,1,20,1\n\
         1,2,1.0,20,2\n10,3,1.6,20,2\n100,4,2,20,2\n\
         1,1,0.2,40,3\n10,2,0.5,40,3\n100,3,0.8,40,3\n\
         1,0.5,0.1,60,4\n10,1,0.2,60,4\n100,2,0.5,60,4\n",
        &[],
    );
    assert!(
        e.contains("in.csv")
            && e.contains("lines 3 and 6")
            && e.contains("(sets `1` and `2`, both at 20.0 C)")
            && e.contains("loss moduli differ by 0.30 decades")
            && e.contains("not averaged"),
        "{e}"
    );
}

#[test]
fn test_contradictory_duplicate_rows_without_set_are_refused_naming_the_lines() {
    let e = error_of(
        "dup-rows",
        &format!(
            "temperature_c,frequency_hz,storage_pa,loss_pa\n{GOOD_ROWS}20,10,6e6,8e5\n\
             60,1,5e5,1e5\n60,10,1e6,2e5\n60,100,2e6,5e5\n"
        ),
        &[],
    );
    assert!(
        e.contains("lines 3 and 8") && e.contains("storage moduli differ by 0.30 decades"),
        "{e}"
    );
}

#[test]
fn test_agreeing_repeat_sweeps_at_one_temperature_are_one_isotherm_and_reported() {
    use roadgrip_prony::csv_input::{read_isotherms, ReadOptions};
    let r = read_isotherms(
        "in.csv",
        "f,G_stor,G_loss,T,Set\nHz,MPa,MPa,C,-\n1,2,0.5,20,a\n10,3,0.8,20,a\n\
         1,2.04,0.51,20.2,b\n10,3.03,0.79,20.2,b\n1,1,0.2,40,c\n10,2,0.5,40,c\n",
        &ReadOptions {
            modulus: None,
            poisson: 0.45,
            temperature_tolerance_c: 1.0,
        },
    )
    .unwrap();
    assert_eq!(r.isotherms.len(), 2);
    assert_eq!(r.isotherms[0].len(), 4);
    assert!(
        r.merges.len() == 1 && r.merges[0].contains("`a` (20.0 C), `b` (20.2 C)"),
        "{:?}",
        r.merges
    );
}

#[test]
fn test_duplicate_shift_factor_temperatures_are_refused_naming_the_lines() {
    let dir = scratch("dup-shift");
    let input = write(
        &dir,
        "in.csv",
        &format!("temperature_c,frequency_hz,storage_pa,loss_pa\n{GOOD_ROWS}"),
    );
    let sf = write(&dir, "aT.csv", "T,log_aT\n20,0.9\n30,0\n40,-0.8\n20,0.4\n");
    let e = fit(&input, &dir, &["--shift-factors", &sf])
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("aT.csv")
            && e.contains("lines 2 and 5")
            && e.contains("one temperature (20 C: 0.9 and 20 C: 0.4)"),
        "{e}"
    );
}

#[test]
fn test_isotherms_1_c_apart_joined_by_temp_tol_are_named_in_the_message() {
    let e = error_of(
        "temp-tol",
        "temperature_c,frequency_hz,storage_pa,loss_pa\n\
         20,1,2e6,5e5\n20,10,3e6,8e5\n20,100,4e6,1e6\n\
         21,1,1.9e6,4.8e5\n21,10,2.9e6,7.8e5\n21,100,3.9e6,9.8e5\n\
         22,1,1.8e6,4.6e5\n22,10,2.8e6,7.6e5\n22,100,3.8e6,9.6e5\n",
        &[],
    );
    assert!(
        e.contains("single isotherm")
            && e.contains("the sweeps at 20.0 .. 22.0 C (lines 2..10) were joined")
            && e.contains("--temp-tol 1 C"),
        "{e}"
    );
}
