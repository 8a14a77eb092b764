//! Asphalt mix specifications (`data/mixes/*.ron`): composition, aggregate gradation, binder,
//! densities and air voids (thesis Tables 3.4 and 7.1), plus the generator settings that model
//! compaction and mastic distribution. [`MixSpec::validate`] refuses a specification that is not
//! physical, naming the file and the field.
//!
//! Volumetrics per unit bulk volume (all from the mix's own numbers):
//!   rho_max = rho_bulk / (1 - V_a)                 when the maximum density is not given
//!   rho_agg = (1 - P_b) / (1 / rho_max - P_b / rho_b)   (P_b binder mass fraction)
//!   binder volume     = P_b rho_bulk / rho_b
//!   aggregate volume  = (1 - P_b) rho_bulk / rho_agg
//!   coarse aggregate  = aggregate volume (1 - p(d_c)),  p(d_c) passing fraction at the cutoff
//!   mastic            = binder + aggregate finer than d_c (filler and fines)

use roadgrip_state::StateError;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Mass composition of the mix, % of the total mix mass (thesis Table 3.4 / 7.1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Composition {
    pub agg_4_10_pct: f64,
    pub agg_2_6p3_pct: f64,
    pub agg_0_4_pct: f64,
    pub limestone_filler_pct: f64,
    pub binder_pct: f64,
}

/// Settings of the synthetic surface generator (see `deposit` and `specimen`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GeneratorSettings {
    /// Compacted layer thickness the aggregate volume is drawn for, mm.
    pub layer_thickness_mm: f64,
    /// Aggregate finer than this goes into the mastic instead of being placed as a particle, mm.
    pub mastic_cutoff_mm: f64,
    /// Ellipsoid semi-axes relative to the intermediate one: long axis in
    /// [elongation.0, elongation.1], short axis in [flatness.0, flatness.1].
    pub elongation: (f64, f64),
    pub flatness: (f64, f64),
    /// Compaction (the paver's screed spreading the mix): each particle is offered this many
    /// random drop positions and goes where it comes to rest lowest (1 = pure random drop).
    pub drop_trials: usize,
    /// Compaction: how many downhill steps a particle may roll after it first touches the bed.
    pub roll_steps: usize,
    /// Compaction: fraction of particles turned to lie flat (short axis vertical) by rolling.
    pub flat_lying_fraction: f64,
    /// Share of the mastic that stays on the particles as a film during placement (the rest fills
    /// the narrowest gaps of the bed).
    pub coating_share: f64,
    /// Depth under the roller's level that the gap-filling mastic does not reach, mm: the roller
    /// (and traffic) press the mastic off the stone tops into the bed, leaving the gaps between
    /// the top stones open to that depth.
    pub mastic_recess_mm: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MixSpec {
    pub name: String,
    pub description: String,
    pub composition: Composition,
    /// Sieve sizes, mm, from the largest down.
    pub sieves_mm: Vec<f64>,
    /// Mass passing each sieve, % of the aggregate.
    pub passing_pct: Vec<f64>,
    pub max_density_kg_m3: Option<f64>,
    pub bulk_density_kg_m3: f64,
    /// Air voids of the compacted mix, % of the bulk volume.
    pub air_voids_pct: f64,
    pub voids_10_gyrations_pct: Option<f64>,
    pub voids_50_gyrations_pct: Option<f64>,
    /// Measured (sand patch) texture depth, mm, where known.
    pub measured_texture_depth_mm: Option<f64>,
    pub binder_density_kg_m3: f64,
    pub generator: GeneratorSettings,
}

/// The volume fractions of a mix per unit bulk volume.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Volumetrics {
    pub binder: f64,
    pub aggregate: f64,
    pub coarse: f64,
    pub mastic: f64,
    pub air_voids: f64,
    pub aggregate_density_kg_m3: f64,
}

/// Tolerance on the composition summing to 100 %, percentage points (Table 3.4 rounds each entry
/// to 0.1 %; SMA sums to 99.7).
pub const COMPOSITION_TOLERANCE_PCT: f64 = 0.5;

/// The mixes shipped in `data/mixes/`.
pub const PRESETS: &[(&str, &str)] = &[
    ("SMA", include_str!("../../../data/mixes/sma.ron")),
    ("UTS", include_str!("../../../data/mixes/uts.ron")),
    ("PA", include_str!("../../../data/mixes/pa.ron")),
    ("AC-10", include_str!("../../../data/mixes/ac10.ron")),
];

impl MixSpec {
    /// A preset by name (case-insensitive) or a specification file.
    pub fn load(name_or_path: &str) -> Result<(Self, String, Vec<u8>), StateError> {
        if let Some((n, text)) = PRESETS
            .iter()
            .find(|(n, _)| n.eq_ignore_ascii_case(name_or_path))
        {
            let context = format!("data/mixes/{} (embedded)", n);
            return Ok((
                Self::parse(&context, text)?,
                context,
                text.as_bytes().to_vec(),
            ));
        }
        let path = Path::new(name_or_path);
        if path.extension().is_some_and(|e| e == "ron") || path.exists() {
            let text = std::fs::read_to_string(path).map_err(|source| StateError::Io {
                path: path.to_path_buf(),
                action: "read",
                source,
            })?;
            let context = path.display().to_string();
            return Ok((Self::parse(&context, &text)?, context, text.into_bytes()));
        }
        Err(StateError::invalid(
            "--mix",
            name_or_path,
            format!(
                "is not a known mix (known: {}) nor a mix specification file (.ron)",
                PRESETS.iter().map(|p| p.0).collect::<Vec<_>>().join(", ")
            ),
        ))
    }

    /// Whether `name_or_path` is a mix [`MixSpec::load`] reads (a preset or a valid
    /// specification file); otherwise what is wrong (for checking a scenario before it runs).
    pub fn known(name_or_path: &str) -> Result<(), String> {
        if PRESETS
            .iter()
            .any(|(n, _)| n.eq_ignore_ascii_case(name_or_path))
        {
            return Ok(());
        }
        if Path::new(name_or_path)
            .extension()
            .is_some_and(|e| e == "ron")
        {
            return Self::load(name_or_path)
                .map(|_| ())
                .map_err(|e| e.to_string());
        }
        Err(format!(
            "is not a known mix ({}) nor a mix specification file (.ron)",
            PRESETS.iter().map(|p| p.0).collect::<Vec<_>>().join(", ")
        ))
    }

    /// Parse and validate RON text; `context` names the file in errors.
    pub fn parse(context: &str, text: &str) -> Result<Self, StateError> {
        let spec: MixSpec = roadgrip_state::parse_ron(Path::new(context), text)?;
        spec.validate(context)?;
        Ok(spec)
    }

    pub fn validate(&self, context: &str) -> Result<(), StateError> {
        let bad = |field: &str, problem: String| StateError::invalid(context, field, problem);
        let c = &self.composition;
        let parts = [
            ("composition.agg_4_10_pct", c.agg_4_10_pct),
            ("composition.agg_2_6p3_pct", c.agg_2_6p3_pct),
            ("composition.agg_0_4_pct", c.agg_0_4_pct),
            ("composition.limestone_filler_pct", c.limestone_filler_pct),
            ("composition.binder_pct", c.binder_pct),
        ];
        for (f, v) in parts {
            if !(0.0..=100.0).contains(&v) {
                return Err(bad(f, format!("is {v} %, expected 0 to 100 %")));
            }
        }
        let sum: f64 = parts.iter().map(|p| p.1).sum();
        if (sum - 100.0).abs() > COMPOSITION_TOLERANCE_PCT {
            return Err(bad(
                "composition",
                format!("sums to {sum} %, expected 100 % (within {COMPOSITION_TOLERANCE_PCT})"),
            ));
        }
        if c.binder_pct <= 0.0 {
            return Err(bad("composition.binder_pct", "must be positive".into()));
        }
        if self.sieves_mm.len() < 2 || self.sieves_mm.len() != self.passing_pct.len() {
            return Err(bad(
                "passing_pct",
                format!(
                    "has {} values for {} sieves, expected one per sieve (at least two sieves)",
                    self.passing_pct.len(),
                    self.sieves_mm.len()
                ),
            ));
        }
        for (k, &s) in self.sieves_mm.iter().enumerate() {
            if !(s > 0.0 && s.is_finite()) {
                return Err(bad(
                    &format!("sieves_mm[{k}]"),
                    format!("is {s}, expected a positive size in mm"),
                ));
            }
            if k > 0 && s >= self.sieves_mm[k - 1] {
                return Err(bad(
                    &format!("sieves_mm[{k}]"),
                    "must be smaller than the sieve before it (largest first)".into(),
                ));
            }
        }
        for (k, &p) in self.passing_pct.iter().enumerate() {
            if !(0.0..=100.0).contains(&p) {
                return Err(bad(
                    &format!("passing_pct[{k}]"),
                    format!("is {p} %, expected 0 to 100 %"),
                ));
            }
            if k > 0 && p > self.passing_pct[k - 1] {
                return Err(bad(
                    &format!("passing_pct[{k}]"),
                    format!(
                        "is {p} % on the {} mm sieve, more than the {} % passing the larger {} mm sieve: a gradation never increases as the sieves get finer",
                        self.sieves_mm[k], self.passing_pct[k - 1], self.sieves_mm[k - 1]
                    ),
                ));
            }
        }
        if (self.passing_pct[0] - 100.0).abs() > 1e-9 {
            return Err(bad(
                "passing_pct[0]",
                format!(
                    "is {} %, expected 100 % passing the largest sieve ({} mm)",
                    self.passing_pct[0], self.sieves_mm[0]
                ),
            ));
        }
        let positive = [
            ("bulk_density_kg_m3", self.bulk_density_kg_m3),
            ("binder_density_kg_m3", self.binder_density_kg_m3),
            (
                "generator.layer_thickness_mm",
                self.generator.layer_thickness_mm,
            ),
            (
                "generator.mastic_cutoff_mm",
                self.generator.mastic_cutoff_mm,
            ),
        ];
        for (f, v) in positive {
            if !(v > 0.0 && v.is_finite()) {
                return Err(bad(f, format!("is {v}, expected a positive value")));
            }
        }
        if let Some(m) = self.max_density_kg_m3 {
            if m <= self.bulk_density_kg_m3 {
                return Err(bad(
                    "max_density_kg_m3",
                    format!(
                        "is {m}, expected more than the bulk density {}",
                        self.bulk_density_kg_m3
                    ),
                ));
            }
        }
        if !(0.0..100.0).contains(&self.air_voids_pct) {
            return Err(bad(
                "air_voids_pct",
                format!("is {} %, expected 0 to 100 %", self.air_voids_pct),
            ));
        }
        let g = &self.generator;
        if g.mastic_cutoff_mm >= self.sieves_mm[0] {
            return Err(bad(
                "generator.mastic_cutoff_mm",
                "must be smaller than the largest sieve".into(),
            ));
        }
        for (f, (lo, hi), max) in [
            ("generator.elongation", g.elongation, 3.0),
            ("generator.flatness", g.flatness, 1.0),
        ] {
            if !(lo > 0.0 && lo <= hi && hi <= max) {
                return Err(bad(
                    f,
                    format!("is ({lo}, {hi}), expected 0 < low <= high <= {max}"),
                ));
            }
        }
        if !(0.0..g.layer_thickness_mm).contains(&g.mastic_recess_mm) {
            return Err(bad(
                "generator.mastic_recess_mm",
                format!(
                    "is {} mm, expected 0 up to the layer thickness {} mm",
                    g.mastic_recess_mm, g.layer_thickness_mm
                ),
            ));
        }
        if g.drop_trials == 0 {
            return Err(bad("generator.drop_trials", "must be at least 1".into()));
        }
        if g.elongation.0 < 1.0 {
            return Err(bad(
                "generator.elongation",
                "low end must be at least 1 (long axis >= intermediate axis)".into(),
            ));
        }
        for (f, v) in [
            ("generator.flat_lying_fraction", g.flat_lying_fraction),
            ("generator.coating_share", g.coating_share),
        ] {
            if !(0.0..=1.0).contains(&v) {
                return Err(bad(f, format!("is {v}, expected 0 to 1")));
            }
        }
        let v = self.volumetrics();
        if !(v.aggregate_density_kg_m3 > 1000.0 && v.aggregate_density_kg_m3 < 4000.0) {
            return Err(bad(
                "max_density_kg_m3",
                format!(
                    "with the binder content implies an aggregate density of {:.0} kg/m3, expected 1000 to 4000",
                    v.aggregate_density_kg_m3
                ),
            ));
        }
        Ok(())
    }

    /// Mass fraction of the aggregate passing size `d_mm`, by log-linear interpolation of the
    /// gradation between sieves (0 below the finest sieve's share is spread down to zero size).
    pub fn passing_fraction(&self, d_mm: f64) -> f64 {
        let s = &self.sieves_mm;
        let p = &self.passing_pct;
        if d_mm >= s[0] {
            return 1.0;
        }
        for k in 1..s.len() {
            if d_mm >= s[k] {
                let t = (d_mm.ln() - s[k].ln()) / (s[k - 1].ln() - s[k].ln());
                return (p[k] + t * (p[k - 1] - p[k])) / 100.0;
            }
        }
        p[s.len() - 1] / 100.0 * d_mm / s[s.len() - 1]
    }

    pub fn volumetrics(&self) -> Volumetrics {
        let pb = self.composition.binder_pct / 100.0;
        let va = self.air_voids_pct / 100.0;
        let rho_max = self
            .max_density_kg_m3
            .unwrap_or(self.bulk_density_kg_m3 / (1.0 - va));
        let rho_agg = (1.0 - pb) / (1.0 / rho_max - pb / self.binder_density_kg_m3);
        let binder = pb * self.bulk_density_kg_m3 / self.binder_density_kg_m3;
        let aggregate = (1.0 - pb) * self.bulk_density_kg_m3 / rho_agg;
        let fines = aggregate * self.passing_fraction(self.generator.mastic_cutoff_mm);
        Volumetrics {
            binder,
            aggregate,
            coarse: aggregate - fines,
            mastic: binder + fines,
            air_voids: 1.0 - binder - aggregate,
            aggregate_density_kg_m3: rho_agg,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sma_text() -> &'static str {
        PRESETS[0].1
    }

    #[test]
    fn presets_load_and_validate() {
        for (name, _) in PRESETS {
            let (m, _, _) = MixSpec::load(name).unwrap();
            assert_eq!(&m.name, name);
        }
        assert!(MixSpec::load("ac-10").is_ok());
    }

    #[test]
    fn volumetrics_reproduce_the_tabulated_air_voids() {
        // With the maximum density given, 1 - binder - aggregate must equal 1 - rho_bulk/rho_max
        // (Table 3.4: SMA 2294 / 2400 -> 4.4 %).
        let (m, _, _) = MixSpec::load("SMA").unwrap();
        let v = m.volumetrics();
        assert!((v.air_voids - (1.0 - 2294.0 / 2400.0)).abs() < 1e-12);
        assert!((v.aggregate_density_kg_m3 - 2640.0).abs() < 10.0);
    }

    #[test]
    fn unknown_mix_is_refused_with_the_list() {
        let e = MixSpec::load("OGFC").unwrap_err().to_string();
        assert!(
            e.contains("OGFC") && e.contains("SMA") && e.contains("AC-10"),
            "{e}"
        );
    }

    #[test]
    fn composition_not_summing_to_100_is_refused() {
        let text = sma_text().replace("binder_pct: 6.4", "binder_pct: 9.4");
        let e = MixSpec::parse("bad.ron", &text).unwrap_err().to_string();
        assert!(
            e.contains("bad.ron") && e.contains("composition") && e.contains("102.7"),
            "{e}"
        );
    }

    #[test]
    fn increasing_gradation_is_refused() {
        let text = sma_text().replace("[100, 90, 47,", "[100, 90, 95,");
        let e = MixSpec::parse("bad.ron", &text).unwrap_err().to_string();
        assert!(
            e.contains("passing_pct[2]") && e.contains("never increases"),
            "{e}"
        );
    }

    #[test]
    fn negative_size_is_refused() {
        let text = sma_text().replace("0.063]", "-0.063]");
        let e = MixSpec::parse("bad.ron", &text).unwrap_err().to_string();
        assert!(e.contains("sieves_mm[6]") && e.contains("positive"), "{e}");
        let text = sma_text().replace("layer_thickness_mm: 20.0", "layer_thickness_mm: -5.0");
        let e = MixSpec::parse("bad.ron", &text).unwrap_err().to_string();
        assert!(e.contains("layer_thickness_mm"), "{e}");
    }

    #[test]
    fn largest_sieve_must_pass_everything() {
        let text = sma_text().replace("[100, 90, 47,", "[98, 90, 47,");
        let e = MixSpec::parse("bad.ron", &text).unwrap_err().to_string();
        assert!(e.contains("passing_pct[0]") && e.contains("100 %"), "{e}");
    }

    #[test]
    fn test_mix_with_an_unknown_field_is_refused_naming_it() {
        let text = sma_text().replace("binder_pct: 6.4", "binder_pct: 6.4, bindr_pct: 6.4");
        let e = MixSpec::parse("my_mix.ron", &text).unwrap_err().to_string();
        assert!(e.contains("my_mix.ron") && e.contains("bindr_pct"), "{e}");
    }

    #[test]
    fn test_mix_with_a_byte_order_mark_is_read() {
        let text = format!("\u{feff}{}", sma_text());
        assert!(MixSpec::parse("bom.ron", &text).is_ok());
    }

    #[test]
    fn test_scenario_check_of_mix_names_the_known_ones() {
        assert!(MixSpec::known("sma").is_ok());
        let e = MixSpec::known("SMAX").unwrap_err();
        assert!(e.contains("AC-10"), "{e}");
    }
}
