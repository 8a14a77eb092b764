//! Rheometer files as instruments and spreadsheets write them: each variant of one pyvisco
//! layout export (`f,E_stor,E_loss,T,Set` with a units row) must read to the same isotherms as
//! the plain file.

use roadgrip_prony::csv_input::{read_isotherms, ModulusKind, ReadOptions, Reading};
use roadgrip_prony::isotherm::Isotherm;

const PLAIN: &str = "f,E_stor,E_loss,T,Set\nHz,MPa,MPa,C,-\n\
0.1,2400.5,60.25,-50.1,1\n1,2450,55,-50,1\n10,2500.75,50.5,-49.9,1\n\
0.1,300.5,250.25,-20,2\n1,600,300,-20.1,2\n10,1000.25,320.5,-19.9,2\n\
0.1,3.5,0.25,30,3\n1,3.75,0.3,30,3\n10,4.25,0.45,30.1,3\n";

fn read(text: &str) -> Reading {
    read_isotherms(
        "export.csv",
        text,
        &ReadOptions {
            modulus: None,
            poisson: 0.45,
            temperature_tolerance_c: 1.0,
        },
    )
    .unwrap_or_else(|e| panic!("{e}\n{text}"))
}

fn plain() -> Vec<Isotherm> {
    read(PLAIN).isotherms
}

#[test]
fn test_pyvisco_layout_with_units_row_is_tensile_and_converted_to_shear_by_2_1_plus_nu() {
    let r = read(PLAIN);
    assert_eq!(r.modulus, ModulusKind::Tensile);
    assert_eq!(r.isotherms.len(), 3);
    // G = E / (2 (1 + nu)), nu = 0.45: E' = 2400.5 MPa -> G' = 827.76 MPa.
    let g = r.isotherms[0].storage[0];
    assert!((g - 2400.5e6 / 2.9).abs() < 1e-3, "{g}");
    assert!((r.isotherms[0].temperature_c + 50.0).abs() < 1e-9);
}

#[test]
fn test_utf8_byte_order_mark_is_read() {
    assert_eq!(read(&format!("\u{feff}{PLAIN}")).isotherms, plain());
}

#[test]
fn test_crlf_line_ends_are_read() {
    assert_eq!(read(&PLAIN.replace('\n', "\r\n")).isotherms, plain());
}

#[test]
fn test_semicolon_separators_with_decimal_commas_are_read() {
    let european = PLAIN.replace(',', ";").replace('.', ",");
    assert!(european.contains("2400,5;60,25;-50,1"));
    assert_eq!(read(&european).isotherms, plain());
}

#[test]
fn test_quoted_cells_are_read_also_with_decimal_commas_inside() {
    let quoted: String = PLAIN
        .lines()
        .map(|l| {
            let cells: Vec<String> = l.split(',').map(|c| format!("\"{c}\"")).collect();
            cells.join(",") + "\n"
        })
        .collect();
    assert_eq!(read(&quoted).isotherms, plain());
    let european: String = PLAIN
        .lines()
        .map(|l| {
            let cells: Vec<String> = l
                .split(',')
                .map(|c| format!("\"{}\"", c.replace('.', ",")))
                .collect();
            cells.join(";") + "\n"
        })
        .collect();
    assert!(european.contains("\"2400,5\";\"60,25\""));
    assert_eq!(read(&european).isotherms, plain(), "{european}");
}

#[test]
fn test_trailing_empty_columns_and_blank_lines_are_ignored() {
    let padded: String = PLAIN
        .lines()
        .enumerate()
        .map(|(i, l)| {
            let blank = if i % 3 == 2 { "\n,,,,,,\n" } else { "" };
            format!("{l},,{blank}\n")
        })
        .collect();
    assert!(padded.contains("\n\n"));
    assert_eq!(read(&format!("\n{padded}\n\n")).isotherms, plain());
}

#[test]
fn test_units_rows_in_pa_kpa_mpa_gpa_give_the_same_moduli() {
    let base = plain();
    for (unit, scale) in [("Pa", 1e6), ("kPa", 1e3), ("MPa", 1.0), ("GPa", 1e-3)] {
        let mut text = format!("f,E_stor,E_loss,T,Set\nHz,{unit},{unit},C,-\n");
        for l in PLAIN.lines().skip(2) {
            let c: Vec<&str> = l.split(',').collect();
            let e1: f64 = c[1].parse().unwrap();
            let e2: f64 = c[2].parse().unwrap();
            text.push_str(&format!(
                "{},{:e},{:e},{},{}\n",
                c[0],
                e1 * scale,
                e2 * scale,
                c[3],
                c[4]
            ));
        }
        let r = read(&text).isotherms;
        for (a, b) in r.iter().zip(&base) {
            for i in 0..a.len() {
                assert!(
                    (a.storage[i] / b.storage[i] - 1.0).abs() < 1e-12
                        && (a.loss[i] / b.loss[i] - 1.0).abs() < 1e-12,
                    "{unit}"
                );
            }
        }
    }
}

#[test]
fn test_all_of_it_at_once_bom_crlf_semicolons_quotes_padding_kpa() {
    let mut text = String::from("\u{feff}\"f\";\"E_stor\";\"E_loss\";\"T\";\"Set\";;\r\n");
    text.push_str("\"Hz\";\"kPa\";\"kPa\";\"°C\";\"-\";;\r\n;;;;;;\r\n");
    for l in PLAIN.lines().skip(2) {
        let c: Vec<&str> = l.split(',').collect();
        let e1: f64 = c[1].parse().unwrap();
        let e2: f64 = c[2].parse().unwrap();
        let kpa = |v: f64| format!("{}", v * 1e3).replace('.', ",");
        text.push_str(&format!(
            "\"{}\";{};{};\"{}\";{};;\r\n",
            c[0].replace('.', ","),
            kpa(e1),
            kpa(e2),
            c[3].replace('.', ","),
            c[4]
        ));
    }
    let r = read(&text).isotherms;
    let base = plain();
    assert_eq!(r.len(), base.len());
    for (a, b) in r.iter().zip(&base) {
        assert_eq!(a.omega, b.omega);
        assert!((a.temperature_c - b.temperature_c).abs() < 1e-9);
        for i in 0..a.len() {
            assert!((a.storage[i] / b.storage[i] - 1.0).abs() < 1e-12);
            assert!((a.loss[i] / b.loss[i] - 1.0).abs() < 1e-12);
        }
    }
}
