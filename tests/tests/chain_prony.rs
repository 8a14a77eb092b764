//! Stage 1 chained as users chain it: fit the embedded rheometer set, write material.ron, and
//! read it back the way a later stage does (schema and version checked, physics validated),
//! then use its G(t), G*(w) and aT(T).

use roadgrip_chain_tests::scratch;
use roadgrip_state::material::Material;
use roadgrip_state::{read_document, Document};

#[test]
fn test_chain_prony_material_is_read_back_by_a_later_stage() {
    let dir = scratch("prony");
    let summary = std::fs::read_to_string(
        roadgrip_chain_tests::embedded_material(&dir).with_file_name("summary.csv"),
    )
    .unwrap();
    assert!(summary.lines().any(|l| l == "t_ref,30,C"), "{summary}");

    // A later stage opens the file by path only.
    let doc: Document<Material> = read_document(&dir.join("material.ron")).unwrap();
    let m = doc.payload;
    m.validate("material.ron").unwrap();
    assert_eq!(doc.provenance.program, "prony-fit");

    // Thesis Table 2.1 (G_0 = 1.17e6 + 4742623 + 2814458 + 1365902 + 105709 Pa) within 1 %.
    let g0_table = 1.17e6 + 4742623.0 + 2814458.0 + 1365902.0 + 105709.0;
    assert!((m.g0() / g0_table - 1.0).abs() < 0.01, "G_0 {}", m.g0());
    // G(t) falls from G_0 to g_inf; G(t) at 30 C equals the master curve.
    assert!((m.relaxation(0.0) - m.g0()).abs() < 1e-6 * m.g0());
    assert!((m.relaxation(1e12) / 1.17e6 - 1.0).abs() < 0.02);
    assert_eq!(m.relaxation_at(1.0, 30.0), m.relaxation(1.0));
    // Warmer rubber relaxes faster: G(1 s) at 60 C below G(1 s) at 20 C.
    assert!(m.relaxation_at(1.0, 60.0) < m.relaxation_at(1.0, 20.0));
    // The loss modulus at 10 Hz and 30 C against Table 2.1 directly (within 3 %).
    let w = 2.0 * std::f64::consts::PI * 10.0;
    let table: f64 = roadgrip_state::material::TABLE_2_1
        .iter()
        .map(|&(g, tau): &(f64, f64)| g * w * tau / (1.0 + (w * tau).powi(2)))
        .sum();
    let (_, loss) = m.complex_at(w, 30.0);
    assert!((loss / table - 1.0).abs() < 0.03, "G'' {loss} vs {table}");
    // The card beside it says the same WLF.
    let card = std::fs::read_to_string(dir.join("material.inp")).unwrap();
    assert!(card.contains("*TRS, DEFINITION=WLF"));
    assert!(card.contains(&format!("{:.8}", m.wlf.c1)));
}
