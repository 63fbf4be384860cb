//! Sobol sequences from the Joe–Kuo direction numbers, unscrambled, digitally shifted or
//! Owen-scrambled, and the padded Owen-scrambled Sobol sampler of Burley (2020).

use mc_core::Float;

use crate::hash::{hash2, hash3, mix64, nested_uniform_scramble, seed32};
use crate::joe_kuo::{JOE_KUO_6_21201, SOBOL_ROW_WIDTH, SOBOL_TABLE_DIMENSIONS};
use crate::{PointSet, QmcError};

/// The number of Sobol dimensions in the built-in Joe–Kuo table.
pub const SOBOL_DIMENSIONS: u32 = SOBOL_TABLE_DIMENSIONS as u32;

/// The number of points of every Sobol sequence here: indices are `0..2³²`.
pub const SOBOL_POINTS: u64 = 1 << 32;

/// The 32 direction vectors `v_j = m_j · 2^(31−j)` of one dimension, from the Bratley–Fox
/// recurrence `m_j = m_{j−s} ⊕ 2^s m_{j−s} ⊕ ⊕_{k=1}^{s−1} 2^k a_k m_{j−k}` over the
/// primitive polynomial `x^s + a_1 x^{s−1} + … + a_{s−1} x + 1`.
const fn direction_vectors(row: &[u16; SOBOL_ROW_WIDTH]) -> [u32; 32] {
    let polynomial = row[0] as u32;
    let degree = (31 - polynomial.leading_zeros()) as usize;
    let mut m = [0u64; 32];
    let mut j = 0;
    while j < 32 {
        if degree == 0 {
            // Dimension 0: the van der Corput sequence, every m_j = 1.
            m[j] = 1;
        } else if j < degree {
            m[j] = row[1 + j] as u64;
        } else {
            let mut value = m[j - degree] ^ (m[j - degree] << degree);
            let mut k = 1;
            while k < degree {
                if (polynomial >> (degree - k)) & 1 == 1 {
                    value ^= m[j - k] << k;
                }
                k += 1;
            }
            m[j] = value;
        }
        j += 1;
    }
    let mut v = [0u32; 32];
    let mut j = 0;
    while j < 32 {
        v[j] = (m[j] << (31 - j)) as u32;
        j += 1;
    }
    v
}

const fn build_directions() -> [[u32; 32]; SOBOL_TABLE_DIMENSIONS] {
    let mut table = [[0u32; 32]; SOBOL_TABLE_DIMENSIONS];
    let mut d = 0;
    while d < SOBOL_TABLE_DIMENSIONS {
        table[d] = direction_vectors(&JOE_KUO_6_21201[d]);
        d += 1;
    }
    table
}

/// The 32-bit direction vectors of every dimension, computed at compile time (128 KiB).
static DIRECTIONS: [[u32; 32]; SOBOL_TABLE_DIMENSIONS] = build_directions();

/// Byte tables for dimensions 0–3: entry `[byte][value][dimension]` is the XOR of the
/// direction vectors selected by the 8 index bits `value` at byte position `byte` (16 KiB).
/// Four lookups replace the 32-step bit loop in the padded sampler.
static BYTE_TABLES_4D: [[[u32; 4]; 256]; 4] = build_byte_tables();

const fn build_byte_tables() -> [[[u32; 4]; 256]; 4] {
    let directions = build_directions_4d();
    let mut tables = [[[0u32; 4]; 256]; 4];
    let mut byte = 0;
    while byte < 4 {
        let mut value = 0;
        while value < 256 {
            let mut dimension = 0;
            while dimension < 4 {
                let mut x = 0u32;
                let mut bit = 0;
                while bit < 8 {
                    if (value >> bit) & 1 == 1 {
                        x ^= directions[dimension][byte * 8 + bit];
                    }
                    bit += 1;
                }
                tables[byte][value][dimension] = x;
                dimension += 1;
            }
            value += 1;
        }
        byte += 1;
    }
    tables
}

const fn build_directions_4d() -> [[u32; 32]; 4] {
    let mut table = [[0u32; 32]; 4];
    let mut d = 0;
    while d < 4 {
        table[d] = direction_vectors(&JOE_KUO_6_21201[d]);
        d += 1;
    }
    table
}

/// The unscrambled Sobol integer `x = ⊕_j b_j(index) v_j` of a table dimension.
#[inline]
fn sobol_u32_unchecked(index: u32, dimension: usize) -> u32 {
    let v = &DIRECTIONS[dimension];
    let mut x = 0u32;
    let mut i = index;
    let mut j = 0;
    while i != 0 {
        // Branch-free: the mask is all ones when bit j of the index is set.
        x ^= v[j & 31] & 0u32.wrapping_sub(i & 1);
        i >>= 1;
        j += 1;
    }
    x
}

/// Dimensions 0–3 of the unscrambled Sobol point `index`, by four byte-table lookups.
#[inline(always)]
fn sobol_4d_u32(index: u32) -> [u32; 4] {
    let t0 = &BYTE_TABLES_4D[0][(index & 0xff) as usize];
    let t1 = &BYTE_TABLES_4D[1][((index >> 8) & 0xff) as usize];
    let t2 = &BYTE_TABLES_4D[2][((index >> 16) & 0xff) as usize];
    let t3 = &BYTE_TABLES_4D[3][(index >> 24) as usize];
    [
        t0[0] ^ t1[0] ^ t2[0] ^ t3[0],
        t0[1] ^ t1[1] ^ t2[1] ^ t3[1],
        t0[2] ^ t1[2] ^ t2[2] ^ t3[2],
        t0[3] ^ t1[3] ^ t2[3] ^ t3[3],
    ]
}

/// The 21 bits below the 32 scrambled ones of an Owen-scrambled coordinate, for f64.
///
/// Below digit 32 every unscrambled Sobol digit is 0, and under nested uniform scrambling
/// each of those digits is flipped by an independent random function of all digits above
/// it. The 32 digits above are distinct for distinct indices `< 2³²`, so the deeper digits
/// are independent uniform bits per point: a hash of (scramble seed, unscrambled value).
#[inline(always)]
fn owen_low_bits(unscrambled: u32, seed: u64) -> u64 {
    hash2(seed, unscrambled as u64) >> 32
}

/// Converts a scrambled 32-bit Sobol value to `F`: the top 24 bits for f32; for f64, the
/// 32 bits followed by the 32 bits `low` (so 53 significant bits reach the output).
#[inline(always)]
fn to_unit<F: Float>(high: u32, low: impl FnOnce() -> u64) -> F {
    if F::MANTISSA_DIGITS <= 32 {
        F::from_canonical_u32(high)
    } else {
        F::from_canonical_u64(((high as u64) << 32) | (low() & 0xffff_ffff))
    }
}

/// How a [`Sobol`] sequence is randomized.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SobolScramble {
    /// The plain Joe–Kuo sequence: deterministic, point 0 is the origin.
    None,
    /// A random digital shift: every coordinate XORed with one random 64-bit word per
    /// dimension. Keeps the (t, m, s)-net structure; makes each point uniform.
    DigitalShift,
    /// Hash-based nested uniform (Owen) scrambling (Burley 2020), independently per
    /// dimension. Keeps the net structure, makes each point uniform, and gives the
    /// `O(N^{-3/2})` RMSE of scrambled nets on smooth integrands.
    Owen,
}

/// The Sobol sequence with the Joe–Kuo `new-joe-kuo-6.21201` direction numbers, in
/// [`SOBOL_DIMENSIONS`] = 1024 dimensions and [`SOBOL_POINTS`] = 2³² points.
///
/// Point `i` in dimension `d` is the binary fraction `x = (⊕_j b_j(i) v_{d,j}) · 2⁻³²`,
/// where `b_j(i)` is bit `j` of `i` and `v_{d,j}` the direction vectors (natural, not Gray
/// code, order; the first 2ᵐ points are the same set either way). The scrambles:
/// - [`SobolScramble::DigitalShift`]: `x ⊕ s_d` with a random 64-bit `s_d`, so f64 output has
///   53 random-shifted bits;
/// - [`SobolScramble::Owen`]: `x' = R(LK(R(x), h(seed, d)))`, `R` = bit reversal and `LK` the
///   Laine–Karras-style hash; f64 output gets 21 further nested-uniform bits (see the
///   crate docs), so it also carries 53 significant random bits.
///
/// Unscrambled f64 output is `x · 2⁻³²` exactly; f32 output keeps the top 24 bits. Every value
/// is below 1. The first 2ᵐ points of dimensions 0 and 1 form a (0, m, 2)-net, scrambled or not.
///
/// ```
/// use mc_qmc::{PointSet, Sobol, SobolScramble};
/// let plain = Sobol::new(SobolScramble::None, 0);
/// let x: f64 = plain.sample(3, 1).unwrap();
/// assert_eq!(x, 0.25);
/// let owen = Sobol::new(SobolScramble::Owen, 7);
/// let y: f32 = owen.sample(3, 1).unwrap();
/// assert!((0.0..1.0).contains(&y));
/// assert!(PointSet::<f64>::sample(&owen, 0, 1024).is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Sobol {
    scramble: SobolScramble,
    seed: u64,
}

impl Sobol {
    /// A Sobol sequence with the given randomization; `seed` picks the random shift or
    /// scramble (ignored by [`SobolScramble::None`]).
    #[inline]
    pub const fn new(scramble: SobolScramble, seed: u64) -> Self {
        Self { scramble, seed }
    }

    /// The randomization.
    #[inline]
    pub const fn scramble(&self) -> SobolScramble {
        self.scramble
    }

    /// The seed.
    #[inline]
    pub const fn seed(&self) -> u64 {
        self.seed
    }

    /// The unscrambled Sobol integer of point `index` in `dimension`:
    /// `⊕_j b_j(index) v_{d,j}`, a 32-bit binary fraction.
    ///
    /// ```
    /// assert_eq!(mc_qmc::Sobol::unscrambled_u32(1, 5), Ok(0x8000_0000));
    /// ```
    #[inline]
    pub fn unscrambled_u32(index: u32, dimension: u32) -> Result<u32, QmcError> {
        if dimension >= SOBOL_DIMENSIONS {
            return Err(QmcError::DimensionOutOfRange {
                dimension,
                limit: SOBOL_DIMENSIONS,
            });
        }
        Ok(sobol_u32_unchecked(index, dimension as usize))
    }

    /// The randomized 32-bit value of point `index` in `dimension` (the top 32 bits of the
    /// 64-bit digital shift for [`SobolScramble::DigitalShift`]).
    #[inline]
    pub fn sample_u32(&self, index: u32, dimension: u32) -> Result<u32, QmcError> {
        let x = Self::unscrambled_u32(index, dimension)?;
        Ok(match self.scramble {
            SobolScramble::None => x,
            SobolScramble::DigitalShift => x ^ (self.shift(dimension) >> 32) as u32,
            SobolScramble::Owen => nested_uniform_scramble(x, seed32(self.owen_seed(dimension))),
        })
    }

    #[inline(always)]
    fn shift(&self, dimension: u32) -> u64 {
        hash3(self.seed, 0x5eed_5417, dimension as u64)
    }

    #[inline(always)]
    fn owen_seed(&self, dimension: u32) -> u64 {
        hash3(self.seed, 0x0e3e_5c7a, dimension as u64)
    }

    /// Point `index` in `dimension` as `F`, with the index as `u32` (no range check needed).
    #[inline]
    pub fn sample_f<F: Float>(&self, index: u32, dimension: u32) -> Result<F, QmcError> {
        let x = Self::unscrambled_u32(index, dimension)?;
        Ok(match self.scramble {
            SobolScramble::None => F::from_canonical_u32(x),
            SobolScramble::DigitalShift => {
                let shift = self.shift(dimension);
                to_unit(x ^ (shift >> 32) as u32, || shift)
            }
            SobolScramble::Owen => {
                let seed = self.owen_seed(dimension);
                to_unit(nested_uniform_scramble(x, seed32(seed)), || {
                    owen_low_bits(x, seed)
                })
            }
        })
    }
}

const fn checked_index(index: u64) -> Result<u32, QmcError> {
    if index >= SOBOL_POINTS {
        Err(QmcError::IndexOutOfRange {
            index,
            limit: SOBOL_POINTS,
        })
    } else {
        Ok(index as u32)
    }
}

impl<F: Float> PointSet<F> for Sobol {
    #[inline]
    fn index_limit(&self) -> Option<u64> {
        Some(SOBOL_POINTS)
    }
    #[inline]
    fn dimension_limit(&self) -> Option<u32> {
        Some(SOBOL_DIMENSIONS)
    }
    #[inline]
    fn sample(&self, index: u64, dimension: u32) -> Result<F, QmcError> {
        self.sample_f(checked_index(index)?, dimension)
    }
    #[inline]
    fn reseeded(&self, seed: u64) -> Self {
        Self::new(self.scramble, seed)
    }
}

/// The padded Owen-scrambled Sobol sampler of Burley (2020, "Practical Hash-based Owen
/// Scrambling"): every dimension `u32` is available, and 2³² points.
///
/// Dimension `d` belongs to the set `k = ⌊d/4⌋` and uses Sobol dimension `d mod 4` of the
/// point with the *shuffled* index `π_k(i) = R(LK(R(i), h(seed, k)))`, an Owen scramble of
/// the index itself. Its value is Owen-scrambled with its own seed:
/// `x = R(LK(R(sobol_{d mod 4}(π_k(i))), h(seed, d)))`. Within one set of four the points
/// are a scrambled (t, m, 4)-net (a (0, m, 2)-net in dimensions 4k, 4k+1); different
/// sets are independent randomizations ("padding"). The index shuffle maps each block of
/// 2ᵐ indices onto a block of 2ᵐ, so every prefix of 2ᵐ points keeps the net property.
///
/// f32 output keeps the top 24 bits; f64 output has 32 scrambled bits followed by 21
/// nested-uniform bits (one extra hash), 53 in all. Every value is below 1.
///
/// [`OwenSobol::sample_4d`] computes a whole set of four with one index shuffle and four byte
/// lookups; it returns exactly what four [`OwenSobol::sample_f`] calls return.
///
/// ```
/// use mc_qmc::{OwenSobol, PointSet};
/// let pixel = OwenSobol::new(0x1234);
/// let x: [f32; 4] = pixel.sample_4d(5, 2);
/// for (lane, value) in x.iter().enumerate() {
///     assert_eq!(*value, pixel.sample_f::<f32>(5, 8 + lane as u32));
/// }
/// let far: f64 = pixel.sample(u32::MAX as u64, 1_000_000).unwrap();
/// assert!((0.0..1.0).contains(&far));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct OwenSobol {
    seed: u64,
}

impl OwenSobol {
    /// The sampler for one seed (a pixel, a task); different seeds are independent
    /// randomizations.
    #[inline]
    pub const fn new(seed: u64) -> Self {
        Self { seed }
    }

    /// The seed.
    #[inline]
    pub const fn seed(&self) -> u64 {
        self.seed
    }

    #[inline(always)]
    fn shuffled_index(&self, index: u32, set: u32) -> u32 {
        nested_uniform_scramble(index, seed32(hash3(self.seed, 0x0051_ff1e, set as u64)))
    }

    #[inline(always)]
    fn dimension_seed(&self, dimension: u32) -> u64 {
        // One hash of the seed, then a cheap per-dimension mix: keeps the 4D batch fast.
        mix64(
            self.seed
                ^ 0x0e3e_5c7a_0000_0000
                ^ (dimension as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15),
        )
    }

    /// The 32-bit scrambled value of point `index` in `dimension`.
    #[inline]
    pub fn sample_u32(&self, index: u32, dimension: u32) -> u32 {
        let x = sobol_4d_u32(self.shuffled_index(index, dimension >> 2))[(dimension & 3) as usize];
        nested_uniform_scramble(x, seed32(self.dimension_seed(dimension)))
    }

    /// Point `index` in `dimension` as `F` (infallible: every `u32` index and dimension).
    #[inline]
    pub fn sample_f<F: Float>(&self, index: u32, dimension: u32) -> F {
        let x = sobol_4d_u32(self.shuffled_index(index, dimension >> 2))[(dimension & 3) as usize];
        let seed = self.dimension_seed(dimension);
        to_unit(nested_uniform_scramble(x, seed32(seed)), || {
            owen_low_bits(x, seed)
        })
    }

    /// Dimensions `4·set .. 4·set + 4` of point `index` at once; identical to four
    /// [`OwenSobol::sample_f`] calls.
    #[inline]
    pub fn sample_4d<F: Float>(&self, index: u32, set: u32) -> [F; 4] {
        let x = sobol_4d_u32(self.shuffled_index(index, set));
        let base = set.wrapping_mul(4);
        let seeds = [
            self.dimension_seed(base),
            self.dimension_seed(base.wrapping_add(1)),
            self.dimension_seed(base.wrapping_add(2)),
            self.dimension_seed(base.wrapping_add(3)),
        ];
        let mut out = [F::ZERO; 4];
        for lane in 0..4 {
            out[lane] = to_unit(
                nested_uniform_scramble(x[lane], seed32(seeds[lane])),
                || owen_low_bits(x[lane], seeds[lane]),
            );
        }
        out
    }
}

impl<F: Float> PointSet<F> for OwenSobol {
    #[inline]
    fn index_limit(&self) -> Option<u64> {
        Some(SOBOL_POINTS)
    }
    #[inline]
    fn dimension_limit(&self) -> Option<u32> {
        None
    }
    #[inline]
    fn sample(&self, index: u64, dimension: u32) -> Result<F, QmcError> {
        Ok(self.sample_f(checked_index(index)?, dimension))
    }
    #[inline]
    fn reseeded(&self, seed: u64) -> Self {
        Self::new(seed)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn byte_tables_agree_with_the_bit_loop() {
        for index in [0u32, 1, 2, 3, 255, 256, 0x1234_5678, u32::MAX, 0x8000_0000] {
            let batch = sobol_4d_u32(index);
            for (d, value) in batch.iter().enumerate() {
                assert_eq!(*value, sobol_u32_unchecked(index, d));
            }
        }
    }

    #[test]
    fn dimension_zero_is_van_der_corput() {
        for index in [0u32, 1, 2, 3, 12345, u32::MAX] {
            assert_eq!(sobol_u32_unchecked(index, 0), index.reverse_bits());
        }
    }

    #[test]
    fn direction_integers_are_odd_and_in_range() {
        // v_j = m_j · 2^(31−j) with m_j odd and below 2^(j+1): lowest set bit at 31 − j.
        for (d, row) in DIRECTIONS.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                assert_eq!(v.trailing_zeros() as usize, 31 - j, "dimension {d}, j {j}");
            }
        }
    }
}
