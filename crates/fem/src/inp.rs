//! The blocks every Abaqus/CalculiX input file (`.inp`) roadgrip writes is made of: nodes,
//! elements, sets of node or element numbers and element-face surfaces. Nodes and elements
//! are given by their 0-based index and written as index + 1; coordinates with 13 significant
//! digits (ccx reads at most 20 characters per field); set members 16 to a line.

use std::fmt::Write;

/// `*NODE, NSET={nset}` and a line `number, x, y[, z]` per node, numbered from `first` + 1.
pub fn nodes<const D: usize>(s: &mut String, nset: &str, first: usize, nodes: &[[f64; D]]) {
    let _ = writeln!(s, "*NODE, NSET={nset}");
    for (i, p) in nodes.iter().enumerate() {
        let _ = write!(s, "{}", first + i + 1);
        for x in p {
            let _ = write!(s, ", {x:.12e}");
        }
        s.push('\n');
    }
}

/// `*ELEMENT, {options}` (e.g. `TYPE=C3D8, ELSET=SOLIDS`) and a line per element (index,
/// nodes); nothing at all when there is no element.
pub fn elements<'a>(
    s: &mut String,
    options: &str,
    elements: impl IntoIterator<Item = (usize, &'a [u32])>,
) {
    let mut elements = elements.into_iter().peekable();
    if elements.peek().is_some() {
        let _ = writeln!(s, "*ELEMENT, {options}");
        element_lines(s, elements);
    }
}

/// The data lines of elements, `number, node, node, ...`, under a keyword line written by the
/// caller.
pub fn element_lines<'a>(s: &mut String, elements: impl IntoIterator<Item = (usize, &'a [u32])>) {
    for (e, nodes) in elements {
        let _ = write!(s, "{}", e + 1);
        for n in nodes {
            let _ = write!(s, ", {}", n + 1);
        }
        s.push('\n');
    }
}

/// `*NSET, NSET={name}` and its nodes.
pub fn node_set(s: &mut String, name: &str, nodes: impl IntoIterator<Item = u32>) {
    let _ = writeln!(s, "*NSET, NSET={name}");
    numbers(s, nodes);
}

/// `*ELSET, ELSET={name}` and its elements.
pub fn element_set(s: &mut String, name: &str, elements: impl IntoIterator<Item = u32>) {
    let _ = writeln!(s, "*ELSET, ELSET={name}");
    numbers(s, elements);
}

/// `*SURFACE, NAME={name}, TYPE=ELEMENT` and a line `element, S<face>` per (element index,
/// Abaqus face number).
pub fn element_surface(s: &mut String, name: &str, faces: impl IntoIterator<Item = (u32, u8)>) {
    let _ = writeln!(s, "*SURFACE, NAME={name}, TYPE=ELEMENT");
    for (e, k) in faces {
        let _ = writeln!(s, "{}, S{k}", e + 1);
    }
}

/// Indices written + 1, 16 to a line.
fn numbers(s: &mut String, ids: impl IntoIterator<Item = u32>) {
    for (k, i) in ids.into_iter().enumerate() {
        if k > 0 {
            s.push_str(if k % 16 == 0 { ",\n" } else { ", " });
        }
        let _ = write!(s, "{}", i + 1);
    }
    s.push('\n');
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocks_number_from_one_and_wrap_sets_at_16() {
        let mut s = String::new();
        nodes(&mut s, "NALL", 0, &[[0.0, 1.5], [2.0, -0.25]]);
        elements(&mut s, "TYPE=CAX3", [(0, &[0u32, 1, 0][..])]);
        elements(&mut s, "TYPE=CAX4", std::iter::empty());
        element_set(&mut s, "E", 0..17);
        element_surface(&mut s, "TOP", [(0, 2)]);
        assert_eq!(
            s,
            "*NODE, NSET=NALL\n1, 0.000000000000e0, 1.500000000000e0\n2, 2.000000000000e0, -2.500000000000e-1\n\
             *ELEMENT, TYPE=CAX3\n1, 1, 2, 1\n\
             *ELSET, ELSET=E\n1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16,\n17\n\
             *SURFACE, NAME=TOP, TYPE=ELEMENT\n1, S2\n"
        );
    }
}
