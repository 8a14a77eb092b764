//! Content keys: the SHA-256 of a canonical text, in hex. A case is named by the key of its
//! parameters, a shared stage output by the key of the stage's inputs.

use sha2::{Digest, Sha256};

/// The SHA-256 of `text`, lower-case hex (64 digits).
pub fn key(text: &str) -> String {
    Sha256::digest(text.as_bytes())
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// The canonical text of (name, value) pairs: one `name=value` line each, in the given order.
pub fn canonical(pairs: &[(String, String)]) -> String {
    pairs.iter().map(|(k, v)| format!("{k}={v}\n")).collect()
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_key_of_abc_is_the_fips_180_2_test_vector() {
        assert_eq!(
            super::key("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
    }
}
