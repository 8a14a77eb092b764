//! The region of each solid element: the ELSET of its `*ELEMENT` line, else the first
//! `*ELSET` holding it that no surface or rebar section uses, else `UNASSIGNED`.

use super::deck::Deck;
use std::collections::HashMap;

/// The region names and the region of each solid (in the order of `deck.solids`).
pub(super) fn assign(deck: &Deck, cell_index: &HashMap<i64, u32>) -> (Vec<String>, Vec<u16>) {
    let mut used_elsewhere: Vec<String> = deck
        .surfaces
        .iter()
        .flat_map(|(_, f, _)| f.iter().map(|(s, _)| s.to_ascii_uppercase()))
        .collect();
    used_elsewhere.extend(
        deck.rebar_sections
            .iter()
            .map(|(e, _, _)| e.to_ascii_uppercase()),
    );
    used_elsewhere.extend(
        deck.lines
            .iter()
            .filter_map(|l| l.2.as_ref().map(|s| s.to_ascii_uppercase())),
    );
    let mut regions: Vec<String> = Vec::new();
    let region_id = |name: &str, regions: &mut Vec<String>| -> u16 {
        match regions.iter().position(|r| r == name) {
            Some(i) => i as u16,
            None => {
                regions.push(name.to_string());
                (regions.len() - 1) as u16
            }
        }
    };
    let mut cell_region = vec![u16::MAX; deck.solids.len()];
    for (i, (_, _, e)) in deck.solids.iter().enumerate() {
        if let Some(e) = e {
            cell_region[i] = region_id(e, &mut regions);
        }
    }
    for (name, ids) in &deck.elsets {
        if used_elsewhere.contains(&name.to_ascii_uppercase()) {
            continue;
        }
        for id in ids {
            if let Some(&c) = cell_index.get(id) {
                if cell_region[c as usize] == u16::MAX {
                    cell_region[c as usize] = region_id(name, &mut regions);
                }
            }
        }
    }
    for r in &mut cell_region {
        if *r == u16::MAX {
            *r = region_id("UNASSIGNED", &mut regions);
        }
    }
    (regions, cell_region)
}
