//! Where validate's uniforms come from: an `mc_rng::Pcg32` stream per row, keyed by the row's
//! name, so that `--filter` does not change the numbers any other row sees.

pub use mc_rng::Pcg32;

/// FNV-1a (64 bits) of a row's key.
pub fn key_hash(key: &str) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in key.bytes() {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// The stream for a row: `(seed, hash(key))`.
pub fn stream_for(seed: u64, key: &str) -> Pcg32 {
    Pcg32::from_seed_and_index(seed, key_hash(key))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reference_stream_42_54() {
        let mut rng = Pcg32::new(42, 54);
        let want = [
            0xa15c02b7u32,
            0x7b47f409,
            0xba1d3330,
            0x83d2f293,
            0xbfa4784b,
            0xcbed606e,
        ];
        for w in want {
            assert_eq!(rng.next_u32(), w);
        }
    }

    #[test]
    fn streams_depend_on_the_key_and_seed() {
        let a = stream_for(1, "exponential").next_u64();
        assert_eq!(a, stream_for(1, "exponential").next_u64());
        assert_ne!(a, stream_for(1, "exponentia1").next_u64());
        assert_ne!(a, stream_for(2, "exponential").next_u64());
    }
}
