/// A bijective 64-bit finalizer with full avalanche: every input bit flips each output bit
/// with probability ≈ 1/2.
///
/// It is the SplitMix64 / Stafford "Mix13" finalizer: `x ^= x >> 30; x *= 0xbf58476d1ce4e5b9;
/// x ^= x >> 27; x *= 0x94d049bb133111eb; x ^= x >> 31`. Being a bijection, distinct inputs give
/// distinct outputs.
///
/// ```
/// assert_ne!(mc_rng::mix64(1), mc_rng::mix64(2));
/// assert_eq!(mc_rng::mix64(0), 0);
/// ```
#[inline]
pub const fn mix64(mut x: u64) -> u64 {
    x ^= x >> 30;
    x = x.wrapping_mul(0xbf58_476d_1ce4_e5b9);
    x ^= x >> 27;
    x = x.wrapping_mul(0x94d0_49bb_1331_11eb);
    x ^ (x >> 31)
}
