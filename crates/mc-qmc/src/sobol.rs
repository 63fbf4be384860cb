//! Sobol sequences from the Joe–Kuo direction numbers, unscrambled, digitally shifted or
//! Owen-scrambled, and the padded Owen-scrambled Sobol sampler of Burley (2020).
//!
//! (Over 600 lines: the three scramblings share the direction-number walk and the cursor that
//! steps through it in order; their tests pin each one's values.)

use mc_core::Float;

use crate::hash::{
    ScrambleKey, hash2, hash3, laine_karras_keyed, mix64, nested_uniform_scramble, seed32,
};
use crate::joe_kuo::{JOE_KUO_6_21201, SOBOL_ROW_WIDTH, SOBOL_TABLE_DIMENSIONS};
use crate::sequence::CursorSlot;
use crate::{PointSet, QmcError, SequenceCursor, sample_point_one_at_a_time};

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

/// The number of leading dimensions whose values [`crate::SequenceCursor`] steps from one
/// point to the next, and whose randomization words [`Sobol`] keeps at hand.
pub(crate) const STEPPED_DIMENSIONS: usize = 16;

/// `STEPS[d][t]` holds `w = v_{d,0} ⊕ … ⊕ v_{d,t}` in its low half and `R(w)` in its high
/// half: going from index `i − 1` to `i` flips index bits `0..=t` with `t` the number of
/// trailing zeros of `i`, so the Sobol value changes by `w`, and its bit reversal by `R(w)`.
static STEPS: [[u64; 32]; STEPPED_DIMENSIONS] = build_steps();

const fn build_steps() -> [[u64; 32]; STEPPED_DIMENSIONS] {
    let mut table = [[0u64; 32]; STEPPED_DIMENSIONS];
    let mut d = 0;
    while d < STEPPED_DIMENSIONS {
        let v = direction_vectors(&JOE_KUO_6_21201[d]);
        let mut prefix = 0u32;
        let mut t = 0;
        while t < 32 {
            prefix ^= v[t];
            table[d][t] = prefix as u64 | ((prefix.reverse_bits() as u64) << 32);
            t += 1;
        }
        d += 1;
    }
    table
}

/// Byte tables for dimensions 0–3 of the padded sampler, indexed by the bytes of the
/// *bit-reversed* shuffled index `r = R(π(i))` (the Laine–Karras output before its final
/// reversal), so no reversal of the shuffled index is needed: entry `[byte][value]` holds the
/// XOR of the direction vectors that the 8 bits `value` at byte `byte` of `r` select, for
/// dimensions 0 and 1 in word 0 and 2 and 3 in word 1 (low half, high half), so that one XOR
/// serves two dimensions. `REVERSED_BYTE_TABLES_4D` holds those values bit-reversed, the form
/// the value's own Owen scramble starts from; `PLAIN_BYTE_TABLES_4D` holds them as they are
/// (the f64 path hashes them). 16 KiB each.
static REVERSED_BYTE_TABLES_4D: [[[u64; 2]; 256]; 4] = build_byte_tables(true);
static PLAIN_BYTE_TABLES_4D: [[[u64; 2]; 256]; 4] = build_byte_tables(false);

const fn build_byte_tables(reversed: bool) -> [[[u64; 2]; 256]; 4] {
    let directions = build_directions_4d();
    let mut tables = [[[0u64; 2]; 256]; 4];
    let mut byte = 0;
    while byte < 4 {
        let mut value = 0;
        while value < 256 {
            // Byte `byte` of r is byte `3 − byte` of the index, its bits reversed.
            let index_bits = (value as u8).reverse_bits() as usize;
            let index_byte = 3 - byte;
            let mut dimension = 0;
            while dimension < 4 {
                let mut x = 0u32;
                let mut bit = 0;
                while bit < 8 {
                    if (index_bits >> bit) & 1 == 1 {
                        x ^= directions[dimension][index_byte * 8 + bit];
                    }
                    bit += 1;
                }
                let x = if reversed { x.reverse_bits() } else { x };
                tables[byte][value][dimension / 2] |= (x as u64) << (32 * (dimension % 2));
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

/// The unscrambled value of point `index` (low half) and its bit reversal (high half) in the
/// dimension of `slot` and `steps`, stepped from the slot's previous point when that point is
/// `index − 1` (one XOR), evaluated from the index otherwise; the slot then holds `index`.
#[inline(always)]
fn step_slot(slot: &mut CursorSlot, steps: &[u64; 32], index: u32, dimension: usize) -> u64 {
    let next = index as u64 + 1;
    if slot.next_index == index as u64 {
        // The slot holds point index − 1 (next_index ≥ 1, so index ≥ 1 here).
        slot.both ^= steps[(index.trailing_zeros() & 31) as usize];
    } else if slot.next_index != next {
        let x = sobol_u32_unchecked(index, dimension);
        slot.both = x as u64 | ((x.reverse_bits() as u64) << 32);
    }
    slot.next_index = next;
    slot.both
}

/// The XOR over the four bytes of `r` of the table entries: dimensions 0–3 of the Sobol
/// point with the bit-reversed shuffled index `r`, as two pairs (see the tables).
#[inline(always)]
fn lookup_pairs(table: &[[[u64; 2]; 256]; 4], r: u32) -> [u64; 2] {
    let bytes = r.to_le_bytes();
    let a = &table[0][bytes[0] as usize];
    let b = &table[1][bytes[1] as usize];
    let c = &table[2][bytes[2] as usize];
    let d = &table[3][bytes[3] as usize];
    [a[0] ^ b[0] ^ c[0] ^ d[0], a[1] ^ b[1] ^ c[1] ^ d[1]]
}

/// Dimension `lane` (0–3) of a pair lookup.
#[inline(always)]
fn lookup_lane(table: &[[[u64; 2]; 256]; 4], r: u32, lane: usize) -> u32 {
    let bytes = r.to_le_bytes();
    let word = lane >> 1;
    let pair = table[0][bytes[0] as usize][word]
        ^ table[1][bytes[1] as usize][word]
        ^ table[2][bytes[2] as usize][word]
        ^ table[3][bytes[3] as usize][word];
    (pair >> (32 * (lane & 1))) as u32
}

/// Bit-reverses two 32-bit values with one 64-bit reversal: returns `(R(a) << 32) | R(b)`.
#[inline(always)]
fn reverse_pair(a: u32, b: u32) -> u64 {
    ((a as u64) | ((b as u64) << 32)).reverse_bits()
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
///
/// **Cost.** [`Sobol::new`] hashes the randomization words of the first 16 dimensions once, so
/// that drawing a coordinate there costs no seed hash. [`Sequence`](crate::Sequence) steps the
/// first 16 dimensions from point `i − 1` to point `i` with one XOR each (the same values as
/// random access, see [`PointSet::sample_in_sequence`]); its
/// [`UniformSource::next_point`](mc_core::UniformSource::next_point) draws a whole point there
/// in one call, with one Owen bit reversal per two dimensions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Sobol {
    scramble: SobolScramble,
    seed: u64,
    /// The randomization word of dimensions `0..16` (the 64-bit shift for
    /// [`SobolScramble::DigitalShift`], the Owen seed for [`SobolScramble::Owen`], 0 for none)
    /// with the Laine–Karras key of the Owen seed.
    words: [(u64, ScrambleKey); STEPPED_DIMENSIONS],
}

/// The 64-bit digital shift of `dimension`.
#[inline(always)]
const fn shift_word(seed: u64, dimension: u32) -> u64 {
    hash3(seed, 0x5eed_5417, dimension as u64)
}

/// The 64-bit Owen scramble seed of `dimension`.
#[inline(always)]
const fn owen_word(seed: u64, dimension: u32) -> u64 {
    hash3(seed, 0x0e3e_5c7a, dimension as u64)
}

/// The randomization word of `dimension` (see [`Sobol`]'s `words`).
#[inline(always)]
const fn randomization_word(scramble: SobolScramble, seed: u64, dimension: u32) -> u64 {
    match scramble {
        SobolScramble::None => 0,
        SobolScramble::DigitalShift => shift_word(seed, dimension),
        SobolScramble::Owen => owen_word(seed, dimension),
    }
}

impl Sobol {
    /// A Sobol sequence with the given randomization; `seed` picks the random shift or
    /// scramble (ignored by [`SobolScramble::None`]).
    #[inline]
    pub const fn new(scramble: SobolScramble, seed: u64) -> Self {
        let mut words = [(0u64, ScrambleKey::new(0)); STEPPED_DIMENSIONS];
        let mut d = 0;
        while d < STEPPED_DIMENSIONS {
            let word = randomization_word(scramble, seed, d as u32);
            words[d] = (word, ScrambleKey::new(seed32(word)));
            d += 1;
        }
        Self {
            scramble,
            seed,
            words,
        }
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
        check_dimension(dimension)?;
        Ok(sobol_u32_unchecked(index, dimension as usize))
    }

    /// The randomized 32-bit value of point `index` in `dimension` (the top 32 bits of the
    /// 64-bit digital shift for [`SobolScramble::DigitalShift`]).
    #[inline]
    pub fn sample_u32(&self, index: u32, dimension: u32) -> Result<u32, QmcError> {
        let x = Self::unscrambled_u32(index, dimension)?;
        let word = self.word(dimension);
        Ok(match self.scramble {
            SobolScramble::None => x,
            SobolScramble::DigitalShift => x ^ (word >> 32) as u32,
            SobolScramble::Owen => nested_uniform_scramble(x, seed32(word)),
        })
    }

    /// The randomization word of `dimension`, from the table for the first 16.
    #[inline(always)]
    fn word(&self, dimension: u32) -> u64 {
        match self.words.get(dimension as usize) {
            Some((word, _)) => *word,
            None => randomization_word(self.scramble, self.seed, dimension),
        }
    }

    /// Randomizes the unscrambled value `x` of `dimension` (`reversed` = its bit reversal).
    #[inline(always)]
    fn randomize<F: Float>(&self, x: u32, reversed: u32, dimension: u32) -> F {
        let (word, key) = match self.words.get(dimension as usize) {
            Some(word_and_key) => *word_and_key,
            None => {
                let word = randomization_word(self.scramble, self.seed, dimension);
                (word, ScrambleKey::new(seed32(word)))
            }
        };
        self.randomize_with(x, reversed, word, key)
    }

    /// Randomizes `x` (`reversed` = its bit reversal) with a dimension's randomization word
    /// and, for Owen scrambling, the word's key.
    #[inline(always)]
    fn randomize_with<F: Float>(&self, x: u32, reversed: u32, word: u64, key: ScrambleKey) -> F {
        randomize_as(self.scramble, x, reversed, word, key)
    }

    /// Steps the dimensions `first_dimension ..` of `point` (all below 16, one cursor slot
    /// each) to point `index` and randomizes them with `randomize`, which is
    /// [`randomize_as`] for one fixed scramble, so that the match on the scramble is made once
    /// per point, not once per coordinate.
    #[inline(always)]
    fn step_point<F: Float>(
        &self,
        index: u32,
        first_dimension: usize,
        slots: &mut [CursorSlot],
        point: &mut [F],
        randomize: impl Fn(u32, u32, u64, ScrambleKey) -> F,
    ) {
        let steps = STEPS.get(first_dimension..).unwrap_or(&[]);
        let words = self.words.get(first_dimension..).unwrap_or(&[]);
        let lanes = slots.iter_mut().zip(steps).zip(words);
        for (offset, (x, ((slot, steps), &(word, key)))) in point.iter_mut().zip(lanes).enumerate()
        {
            let both = step_slot(slot, steps, index, first_dimension + offset);
            *x = randomize(both as u32, (both >> 32) as u32, word, key);
        }
    }

    /// [`Sobol::step_point`] for Owen scrambling, two dimensions at a time so that one 64-bit
    /// bit reversal ([`reverse_pair`]) serves both scrambled values: the same values as
    /// [`randomize_as`] with [`SobolScramble::Owen`].
    #[inline(always)]
    fn step_point_owen<F: Float>(
        &self,
        index: u32,
        first_dimension: usize,
        slots: &mut [CursorSlot],
        point: &mut [F],
    ) {
        // Cut to the point's length, so that the four remainders below line up.
        let end = first_dimension + point.len();
        let steps = STEPS.get(first_dimension..end).unwrap_or(&[]);
        let words = self.words.get(first_dimension..end).unwrap_or(&[]);
        let mut point_pairs = point.chunks_exact_mut(2);
        let mut slot_pairs = slots.chunks_exact_mut(2);
        let mut step_pairs = steps.chunks_exact(2);
        let mut word_pairs = words.chunks_exact(2);
        let mut dimension = first_dimension;
        let pairs = (&mut point_pairs)
            .zip(&mut slot_pairs)
            .zip(&mut step_pairs)
            .zip(&mut word_pairs);
        for (((x, slot), steps), words) in pairs {
            if let ([x0, x1], [slot0, slot1], [steps0, steps1], [(word0, key0), (word1, key1)]) =
                (x, slot, steps, words)
            {
                let both0 = step_slot(slot0, steps0, index, dimension);
                let both1 = step_slot(slot1, steps1, index, dimension + 1);
                let scrambled = reverse_pair(
                    laine_karras_keyed((both0 >> 32) as u32, *key0),
                    laine_karras_keyed((both1 >> 32) as u32, *key1),
                );
                *x0 = to_unit((scrambled >> 32) as u32, || {
                    owen_low_bits(both0 as u32, *word0)
                });
                *x1 = to_unit(scrambled as u32, || owen_low_bits(both1 as u32, *word1));
            }
            dimension += 2;
        }
        let rest = point_pairs.into_remainder().iter_mut();
        let rest = rest.zip(slot_pairs.into_remainder().iter_mut());
        let rest = rest.zip(step_pairs.remainder()).zip(word_pairs.remainder());
        for (((x, slot), steps), &(word, key)) in rest {
            let both = step_slot(slot, steps, index, dimension);
            *x = randomize_as(
                SobolScramble::Owen,
                both as u32,
                (both >> 32) as u32,
                word,
                key,
            );
        }
    }

    /// Point `index` in `dimension` as `F`, with the index as `u32` (no range check needed).
    #[inline]
    pub fn sample_f<F: Float>(&self, index: u32, dimension: u32) -> Result<F, QmcError> {
        let x = Self::unscrambled_u32(index, dimension)?;
        Ok(self.randomize(x, x.reverse_bits(), dimension))
    }
}

/// [`Sobol`]'s randomization of the unscrambled value `x` (`reversed` = its bit reversal) with
/// a dimension's randomization word and, for Owen scrambling, the word's key.
#[inline(always)]
fn randomize_as<F: Float>(
    scramble: SobolScramble,
    x: u32,
    reversed: u32,
    word: u64,
    key: ScrambleKey,
) -> F {
    match scramble {
        SobolScramble::None => F::from_canonical_u32(x),
        SobolScramble::DigitalShift => to_unit(x ^ (word >> 32) as u32, || word),
        SobolScramble::Owen => to_unit(laine_karras_keyed(reversed, key).reverse_bits(), || {
            owen_low_bits(x, word)
        }),
    }
}

#[inline(always)]
const fn check_dimension(dimension: u32) -> Result<(), QmcError> {
    if dimension >= SOBOL_DIMENSIONS {
        Err(QmcError::DimensionOutOfRange {
            dimension,
            limit: SOBOL_DIMENSIONS,
        })
    } else {
        Ok(())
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
    /// Steps dimensions `0..16` from the cursor's point `index − 1` with one XOR: index
    /// `i` differs from `i − 1` in bits `0..=t`, `t` = trailing zeros of `i`, so
    /// `x_d(i) = x_d(i − 1) ⊕ (v_{d,0} ⊕ … ⊕ v_{d,t})`, one precomputed word (the same single
    /// XOR per point as a Gray-code walk, in natural order). Any other index is evaluated
    /// from scratch.
    #[inline]
    fn sample_in_sequence(
        &self,
        index: u64,
        dimension: u32,
        cursor: &mut SequenceCursor,
    ) -> Result<F, QmcError> {
        let index = checked_index(index)?;
        let d = dimension as usize;
        if let (Some(slot), Some(steps), Some(&(word, key))) =
            (cursor.slots.get_mut(d), STEPS.get(d), self.words.get(d))
        {
            let both = step_slot(slot, steps, index, d);
            return Ok(self.randomize_with(both as u32, (both >> 32) as u32, word, key));
        }
        self.sample_f(index, dimension)
    }
    /// Exactly the coordinates of [`PointSet::sample_in_sequence`]; when they all lie in the
    /// stepped dimensions `0..16`, the index is checked once and the scramble chosen once for
    /// the whole point. Otherwise one coordinate at a time.
    #[inline]
    fn sample_point_in_sequence(
        &self,
        index: u64,
        first_dimension: u32,
        cursor: &mut SequenceCursor,
        point: &mut [F],
    ) -> Result<(), QmcError> {
        let first = first_dimension as usize;
        let slots = first
            .checked_add(point.len())
            .and_then(|end| cursor.slots.get_mut(first..end));
        let Some(slots) = slots else {
            return sample_point_one_at_a_time(self, index, first_dimension, cursor, point);
        };
        let index = checked_index(index)?;
        match self.scramble {
            SobolScramble::None => self.step_point(index, first, slots, point, |x, r, w, k| {
                randomize_as(SobolScramble::None, x, r, w, k)
            }),
            SobolScramble::DigitalShift => {
                self.step_point(index, first, slots, point, |x, r, w, k| {
                    randomize_as(SobolScramble::DigitalShift, x, r, w, k)
                })
            }
            SobolScramble::Owen => self.step_point_owen(index, first, slots, point),
        }
        Ok(())
    }
    #[inline]
    fn reseeded(&self, seed: u64) -> Self {
        Self::new(self.scramble, seed)
    }
}

/// The number of leading sets of four dimensions whose seeds [`OwenSobol`] keeps at hand.
const CACHED_SETS: usize = 4;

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
/// **Cost.** [`OwenSobol::new`] hashes the seeds of dimensions `0..16` (four sets) once, so
/// points there cost no seed hash; the tables are indexed by the bit-reversed shuffled index
/// and hold bit-reversed values, which saves two of the four bit reversals per coordinate.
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
    /// The index-shuffle keys of sets `0..CACHED_SETS`.
    set_keys: [ScrambleKey; CACHED_SETS],
    /// The value-scramble seeds of dimensions `0..4·CACHED_SETS`.
    dimension_seeds: [u64; 4 * CACHED_SETS],
    /// Their Laine–Karras keys.
    dimension_keys: [ScrambleKey; 4 * CACHED_SETS],
}

/// The index-shuffle seed of `set`.
#[inline(always)]
const fn set_seed(seed: u64, set: u32) -> u32 {
    seed32(hash3(seed, 0x0051_ff1e, set as u64))
}

/// The value-scramble seed of `dimension`: one hash of the seed, then a cheap per-dimension mix.
#[inline(always)]
const fn dimension_seed(seed: u64, dimension: u32) -> u64 {
    mix64(seed ^ 0x0e3e_5c7a_0000_0000 ^ (dimension as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15))
}

impl OwenSobol {
    /// The sampler for one seed (a pixel, a task); different seeds are independent
    /// randomizations.
    #[inline]
    pub const fn new(seed: u64) -> Self {
        let mut set_keys = [ScrambleKey::new(0); CACHED_SETS];
        let mut set = 0;
        while set < CACHED_SETS {
            set_keys[set] = ScrambleKey::new(set_seed(seed, set as u32));
            set += 1;
        }
        let mut dimension_seeds = [0u64; 4 * CACHED_SETS];
        let mut dimension_keys = [ScrambleKey::new(0); 4 * CACHED_SETS];
        let mut dimension = 0;
        while dimension < 4 * CACHED_SETS {
            dimension_seeds[dimension] = self::dimension_seed(seed, dimension as u32);
            dimension_keys[dimension] = ScrambleKey::new(seed32(dimension_seeds[dimension]));
            dimension += 1;
        }
        Self {
            seed,
            set_keys,
            dimension_seeds,
            dimension_keys,
        }
    }

    /// The seed.
    #[inline]
    pub const fn seed(&self) -> u64 {
        self.seed
    }

    /// The bit-reversed shuffled index `R(π_set(index)) = LK(R(index), h(seed, set))`.
    #[inline(always)]
    fn reversed_shuffled_index(&self, index: u32, set: u32) -> u32 {
        let key = match self.set_keys.get(set as usize) {
            Some(key) => *key,
            None => ScrambleKey::new(set_seed(self.seed, set)),
        };
        laine_karras_keyed(index.reverse_bits(), key)
    }

    /// The value-scramble seed of `dimension` and its key.
    #[inline(always)]
    fn dimension_seed_and_key(&self, dimension: u32) -> (u64, ScrambleKey) {
        match (
            self.dimension_seeds.get(dimension as usize),
            self.dimension_keys.get(dimension as usize),
        ) {
            (Some(seed), Some(key)) => (*seed, *key),
            _ => {
                let seed = dimension_seed(self.seed, dimension);
                (seed, ScrambleKey::new(seed32(seed)))
            }
        }
    }

    /// The 32-bit scrambled value of point `index` in `dimension`.
    #[inline]
    pub fn sample_u32(&self, index: u32, dimension: u32) -> u32 {
        let r = self.reversed_shuffled_index(index, dimension >> 2);
        let reversed = lookup_lane(&REVERSED_BYTE_TABLES_4D, r, (dimension & 3) as usize);
        let (_, key) = self.dimension_seed_and_key(dimension);
        laine_karras_keyed(reversed, key).reverse_bits()
    }

    /// Point `index` in `dimension` as `F` (infallible: every `u32` index and dimension).
    #[inline]
    pub fn sample_f<F: Float>(&self, index: u32, dimension: u32) -> F {
        let r = self.reversed_shuffled_index(index, dimension >> 2);
        let lane = (dimension & 3) as usize;
        let (seed, key) = self.dimension_seed_and_key(dimension);
        let reversed = lookup_lane(&REVERSED_BYTE_TABLES_4D, r, lane);
        to_unit(laine_karras_keyed(reversed, key).reverse_bits(), || {
            owen_low_bits(lookup_lane(&PLAIN_BYTE_TABLES_4D, r, lane), seed)
        })
    }

    /// Dimensions `4·set .. 4·set + 4` of point `index` at once; identical to four
    /// [`OwenSobol::sample_f`] calls.
    #[inline]
    pub fn sample_4d<F: Float>(&self, index: u32, set: u32) -> [F; 4] {
        let r = self.reversed_shuffled_index(index, set);
        let reversed = lookup_pairs(&REVERSED_BYTE_TABLES_4D, r);
        let base = set.wrapping_mul(4);
        let (seeds, keys) = match (
            self.dimension_seeds.get(base as usize..base as usize + 4),
            self.dimension_keys.get(base as usize..base as usize + 4),
        ) {
            (Some(&[s0, s1, s2, s3]), Some(&[k0, k1, k2, k3])) => {
                ([s0, s1, s2, s3], [k0, k1, k2, k3])
            }
            _ => {
                let seeds = [
                    dimension_seed(self.seed, base),
                    dimension_seed(self.seed, base.wrapping_add(1)),
                    dimension_seed(self.seed, base.wrapping_add(2)),
                    dimension_seed(self.seed, base.wrapping_add(3)),
                ];
                let keys = [
                    ScrambleKey::new(seed32(seeds[0])),
                    ScrambleKey::new(seed32(seeds[1])),
                    ScrambleKey::new(seed32(seeds[2])),
                    ScrambleKey::new(seed32(seeds[3])),
                ];
                (seeds, keys)
            }
        };
        let scrambled = [
            laine_karras_keyed(reversed[0] as u32, keys[0]),
            laine_karras_keyed((reversed[0] >> 32) as u32, keys[1]),
            laine_karras_keyed(reversed[1] as u32, keys[2]),
            laine_karras_keyed((reversed[1] >> 32) as u32, keys[3]),
        ];
        // R(a) in the high half, R(b) in the low half.
        let first = reverse_pair(scrambled[0], scrambled[1]);
        let second = reverse_pair(scrambled[2], scrambled[3]);
        let high = [
            (first >> 32) as u32,
            first as u32,
            (second >> 32) as u32,
            second as u32,
        ];
        if F::MANTISSA_DIGITS <= 32 {
            return high.map(F::from_canonical_u32);
        }
        let plain = lookup_pairs(&PLAIN_BYTE_TABLES_4D, r);
        let unscrambled = [
            plain[0] as u32,
            (plain[0] >> 32) as u32,
            plain[1] as u32,
            (plain[1] >> 32) as u32,
        ];
        let mut out = [F::ZERO; 4];
        for lane in 0..4 {
            out[lane] = to_unit(high[lane], || owen_low_bits(unscrambled[lane], seeds[lane]));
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
        // The tables take the bit-reversed index.
        for index in [0u32, 1, 2, 3, 255, 256, 0x1234_5678, u32::MAX, 0x8000_0000] {
            let r = index.reverse_bits();
            let plain = lookup_pairs(&PLAIN_BYTE_TABLES_4D, r);
            let reversed = lookup_pairs(&REVERSED_BYTE_TABLES_4D, r);
            for d in 0..4 {
                let expected = sobol_u32_unchecked(index, d);
                assert_eq!((plain[d / 2] >> (32 * (d % 2))) as u32, expected);
                assert_eq!(
                    (reversed[d / 2] >> (32 * (d % 2))) as u32,
                    expected.reverse_bits()
                );
                assert_eq!(lookup_lane(&PLAIN_BYTE_TABLES_4D, r, d), expected);
                assert_eq!(
                    lookup_lane(&REVERSED_BYTE_TABLES_4D, r, d),
                    expected.reverse_bits()
                );
            }
        }
    }

    #[test]
    fn reverse_pair_reverses_both_halves() {
        for (a, b) in [
            (0u32, 0u32),
            (1, 0),
            (0, 1),
            (0x1234_5678, 0x9abc_def0),
            (u32::MAX, 7),
        ] {
            let pair = reverse_pair(a, b);
            assert_eq!((pair >> 32) as u32, a.reverse_bits());
            assert_eq!(pair as u32, b.reverse_bits());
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
