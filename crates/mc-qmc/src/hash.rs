//! Integer hashes and hash-based permutations. Integer arithmetic only, so every value is
//! the same on every platform.

/// A 64-bit finalizer with full avalanche (the SplitMix64 output function, constants from
/// Stafford's "mix13" variant).
#[inline(always)]
pub(crate) const fn mix64(mut x: u64) -> u64 {
    x ^= x >> 30;
    x = x.wrapping_mul(0xbf58_476d_1ce4_e5b9);
    x ^= x >> 27;
    x = x.wrapping_mul(0x94d0_49bb_1331_11eb);
    x ^ (x >> 31)
}

/// Hashes a seed and one key into 64 well-mixed bits.
#[inline(always)]
pub(crate) const fn hash2(seed: u64, key: u64) -> u64 {
    mix64(seed ^ mix64(key.wrapping_add(0x9e37_79b9_7f4a_7c15)))
}

/// Hashes a seed and two keys into 64 well-mixed bits.
#[inline(always)]
pub(crate) const fn hash3(seed: u64, key_a: u64, key_b: u64) -> u64 {
    hash2(hash2(seed, key_a), key_b)
}

/// A 32-bit seed for the Laine–Karras permutation from 64 bits.
#[inline(always)]
pub(crate) const fn seed32(bits: u64) -> u32 {
    (bits >> 32) as u32 ^ bits as u32
}

/// The seed of a [`laine_karras`] permutation together with its odd multiplier
/// `(seed >> 16) | 1`, derived once per dimension instead of once per point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) struct ScrambleKey {
    seed: u32,
    multiplier: u32,
}

impl ScrambleKey {
    /// The key of `seed`.
    #[inline(always)]
    pub(crate) const fn new(seed: u32) -> Self {
        Self {
            seed,
            multiplier: (seed >> 16) | 1,
        }
    }
}

/// The Laine–Karras-style permutation of 32 bits in which output bit `k` depends only on
/// input bits `0..=k` (carries only move upwards), with the improved constants of
/// N. Vegdahl, "Building a better LK hash" (2021), as used by Burley's hash-based Owen
/// scrambling. Applied to bit-reversed values, it is a nested uniform (Owen) scramble.
#[inline(always)]
pub(crate) const fn laine_karras(x: u32, seed: u32) -> u32 {
    laine_karras_keyed(x, ScrambleKey::new(seed))
}

/// [`laine_karras`] with the key's multiplier already derived.
#[inline(always)]
pub(crate) const fn laine_karras_keyed(mut x: u32, key: ScrambleKey) -> u32 {
    x ^= x.wrapping_mul(0x3d20_adea);
    x = x.wrapping_add(key.seed);
    x = x.wrapping_mul(key.multiplier);
    x ^= x.wrapping_mul(0x0552_6c56);
    x ^= x.wrapping_mul(0x53a2_2864);
    x
}

/// Hash-based nested uniform (Owen) scrambling of a 32-bit binary fraction
/// (Burley 2020): reverse the bits, apply [`laine_karras`], reverse back. Each output digit
/// is the input digit flipped by a pseudo-random function of the digits above it.
#[inline(always)]
pub(crate) const fn nested_uniform_scramble(x: u32, seed: u32) -> u32 {
    laine_karras(x.reverse_bits(), seed).reverse_bits()
}

/// A bijection of `[0, 2^bits)` (`mask = 2^bits − 1`) keyed by `seed`: xor, odd multiply
/// and xor-shift steps, each invertible modulo 2^bits.
#[inline(always)]
const fn masked_bijection(mut x: u64, seed: u64, mask: u64, half_bits: u32) -> u64 {
    x ^= seed & mask;
    x = x.wrapping_mul(0xe170_893d_u64 | 1) & mask;
    x ^= (x >> half_bits) ^ ((seed >> 32) & mask);
    x = x.wrapping_mul(0x0929_eb3f_u64 | ((seed >> 17) & !1) | 1) & mask;
    x ^= x >> half_bits;
    x = x.wrapping_mul(0x6935_fa69) & mask;
    x ^= x >> half_bits;
    x
}

/// Element `index` of a pseudo-random permutation of `0..count` chosen by `seed`
/// (Kensler-style cycle walking over a bijection of the next power of two).
/// Requires `index < count`; `count ≥ 1`.
#[inline]
pub(crate) fn permutation_element(index: u32, count: u32, seed: u64) -> u32 {
    if count <= 1 {
        return 0;
    }
    let bits = 32 - (count - 1).leading_zeros();
    let mask = (1u64 << bits) - 1;
    let half_bits = bits.div_ceil(2).max(1);
    let mut x = index as u64;
    // Cycle walking: the bijection permutes [0, 2^bits), so the orbit of `index` returns
    // into [0, count) after fewer than 2^bits steps (fewer than 2 on average).
    loop {
        x = masked_bijection(x, seed, mask, half_bits);
        if x < count as u64 {
            return x as u32;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn permutation_element_is_a_permutation() {
        for count in [1u32, 2, 3, 7, 8, 9, 100, 1000, 4097] {
            for seed in [0u64, 1, 0xdead_beef_1234_5678] {
                let mut seen = [false; 4097];
                for i in 0..count {
                    let p = permutation_element(i, count, seed) as usize;
                    assert!(p < count as usize);
                    assert!(!seen[p]);
                    seen[p] = true;
                }
            }
        }
    }

    #[test]
    fn a_key_derives_the_multiplier_of_its_seed() {
        for seed in [0u32, 1, 0xffff, 0x1_0000, 0x1234_5678, u32::MAX] {
            let key = ScrambleKey::new(seed);
            assert_eq!(key.multiplier, (seed >> 16) | 1);
            for x in [0u32, 1, 0x8000_0000, 0xdead_beef, u32::MAX] {
                assert_eq!(laine_karras_keyed(x, key), laine_karras(x, seed));
            }
        }
    }

    #[test]
    fn laine_karras_only_carries_upwards() {
        // Output bit k depends on input bits 0..=k only: changing bit j leaves bits below j.
        for seed in [0u32, 0x1234_5678, u32::MAX] {
            for x in [0u32, 1, 0xffff_ffff, 0x8000_0001, 0x1357_9bdf] {
                for j in 0..32 {
                    let a = laine_karras(x, seed);
                    let b = laine_karras(x ^ (1 << j), seed);
                    let below = (1u64 << j) as u32 - 1;
                    assert_eq!(a & below, b & below);
                    assert_ne!((a ^ b) >> j & 1, 0, "bit {j} must be a bijection");
                }
            }
        }
    }
}
