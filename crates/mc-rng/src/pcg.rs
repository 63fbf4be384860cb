use core::convert::Infallible;
use core::num::{NonZeroU32, NonZeroU64};

use mc_core::{Float, UniformSource};
use rand_core::{SeedableRng, TryRng};

use crate::mix64;

/// The LCG multiplier of PCG32, 0x5851f42d4c957f2d.
pub(crate) const MULTIPLIER: u64 = 0x5851_f42d_4c95_7f2d;

/// The affine map of `k` LCG steps, `s ↦ aᵏ·s + Sₖ·c` with `Sₖ = 1 + a + … + aᵏ⁻¹`: both
/// factors depend on `k` only, so they are compile-time constants and the increment `Sₖ·c`
/// costs one multiplication per call (hoisted out of loops where `c` does not change).
#[derive(Clone, Copy)]
pub(crate) struct Jump {
    /// `aᵏ`.
    multiplier: u64,
    /// `Sₖ = (aᵏ − 1)/(a − 1)`, computed as the sum so that it is exact modulo 2⁶⁴.
    increment_factor: u64,
}

impl Jump {
    /// No step: the identity.
    const IDENTITY: Self = Self {
        multiplier: 1,
        increment_factor: 0,
    };

    /// One step: `s ↦ a·s + c`.
    const ONE_STEP: Self = Self {
        multiplier: MULTIPLIER,
        increment_factor: 1,
    };

    /// `self`, then `next`: `s ↦ A₂·(A₁·s + S₁·c) + S₂·c`.
    const fn then(self, next: Self) -> Self {
        Self {
            multiplier: next.multiplier.wrapping_mul(self.multiplier),
            increment_factor: next
                .multiplier
                .wrapping_mul(self.increment_factor)
                .wrapping_add(next.increment_factor),
        }
    }

    /// The map of `steps` steps, by repeated squaring (compile time only).
    pub(crate) const fn of(mut steps: usize) -> Self {
        let mut result = Self::IDENTITY;
        let mut power = Self::ONE_STEP;
        while steps > 0 {
            if steps & 1 == 1 {
                result = result.then(power);
            }
            power = power.then(power);
            steps >>= 1;
        }
        result
    }

    /// The maps of `offset`, `offset + stride`, …, `offset + (L − 1)·stride` steps.
    pub(crate) const fn table<const L: usize>(stride: usize, offset: usize) -> [Self; L] {
        let mut table = [Self::IDENTITY; L];
        let step = Self::of(stride);
        let mut current = Self::of(offset);
        let mut index = 0;
        while index < L {
            table[index] = current;
            current = current.then(step);
            index += 1;
        }
        table
    }

    /// The state `steps` steps after `state` on the stream with increment `increment`.
    #[inline(always)]
    pub(crate) const fn apply(self, state: u64, increment: u64) -> u64 {
        self.multiplier
            .wrapping_mul(state)
            .wrapping_add(self.increment_factor.wrapping_mul(increment))
    }
}

/// The PCG-XSH-RR output function of one state: `rotr((s ⊕ s≫18)≫27, s≫59)`.
#[inline(always)]
pub(crate) const fn output(state: u64) -> u32 {
    let xorshifted = (((state >> 18) ^ state) >> 27) as u32;
    xorshifted.rotate_right((state >> 59) as u32)
}

/// How many values [`Pcg32::fill_uniform`] computes side by side (4 independent chains hide
/// the multiply-add latency), and the number of outputs `try_fill_bytes` draws per state.
const BLOCK: usize = 4;

/// Up to this many outputs, [`Pcg32::uniform_array`] computes every state from the current
/// one; beyond, the constants would no longer fit in registers and it fills in rounds.
const DIRECT_OUTPUTS: usize = 8;

/// PCG-XSH-RR 64/32: a 64-bit LCG state `s ← a·s + c` (c odd selects one of 2⁶³ streams),
/// output `rotr((s ⊕ s≫18)≫27, s≫59)` taken from the state before the step.
///
/// Period 2⁶⁴ per stream. Bit-identical to the reference C `pcg32_random_r` and to
/// `rand_pcg::Pcg32`.
///
/// Calls that draw several outputs (`next_u64`, f64 uniforms, points) compute the successive
/// states from the current one in parallel, `sₖ = aᵏ·s + Sₖ·c` (`Sₖ = 1 + a + … + aᵏ⁻¹`), so
/// their serial dependency is one multiply-add per call, not one per output; slices walk 4
/// interleaved sub-sequences with independent dependency chains. The values are the same as
/// stepping one output at a time. For slices of independent streams, see [`crate::Pcg32Lanes`].
///
/// ```
/// use mc_rng::Pcg32;
/// let mut a = Pcg32::new(42, 54);
/// let first = a.next_u32();
/// a.retreat(1);
/// assert_eq!(a.next_u32(), first);
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Pcg32 {
    state: u64,
    increment: u64,
}

impl Pcg32 {
    /// Seeds exactly like the reference `pcg32_srandom_r(initstate, initseq)`: stream
    /// `c = 2·initseq + 1`, then `s = 0`, one step, `s += initstate`, one step.
    ///
    /// ```
    /// let mut rng = mc_rng::Pcg32::new(42, 54);
    /// assert_eq!(rng.next_u32(), 0xa15c02b7);
    /// assert_eq!(rng.next_u32(), 0x7b47f409);
    /// ```
    #[inline]
    pub const fn new(initstate: u64, initseq: u64) -> Self {
        let increment = (initseq << 1) | 1;
        Self::from_state_and_increment(initstate, increment)
    }

    /// `s = (initstate + c)·a + c`, which is what `new` computes, with `c` given directly
    /// (forced odd).
    #[inline]
    const fn from_state_and_increment(initstate: u64, increment: u64) -> Self {
        let increment = increment | 1;
        let state = initstate.wrapping_add(increment);
        Self {
            state: state.wrapping_mul(MULTIPLIER).wrapping_add(increment),
            increment,
        }
    }

    /// An independent generator for the pair (`seed`, `index`): a pixel, a sample or a task.
    ///
    /// Both the initial state and the stream are full-avalanche hashes ([`mix64`]) of the pair,
    /// so neighbouring indices give unrelated sequences, and the same pair gives the same
    /// sequence on every machine and thread. It costs three hashes and one LCG step.
    ///
    /// ```
    /// use mc_rng::Pcg32;
    /// let mut pixel_7 = Pcg32::from_seed_and_index(2026, 7);
    /// let mut again = Pcg32::from_seed_and_index(2026, 7);
    /// assert_eq!(pixel_7.next_u32(), again.next_u32());
    /// assert_ne!(Pcg32::from_seed_and_index(2026, 8), Pcg32::from_seed_and_index(2026, 7));
    /// ```
    #[inline]
    pub const fn from_seed_and_index(seed: u64, index: u64) -> Self {
        let keyed = mix64(seed ^ 0x9e37_79b9_7f4a_7c15);
        let state = mix64(keyed ^ index.wrapping_mul(0xd1b5_4a32_d192_ed03));
        let stream = mix64(state ^ 0xa076_1d64_78bd_642f);
        Self::new(state, stream)
    }

    /// The current LCG state `s`.
    #[inline]
    pub const fn state(&self) -> u64 {
        self.state
    }

    /// The stream's odd increment `c`.
    #[inline]
    pub const fn increment(&self) -> u64 {
        self.increment
    }

    /// A generator with this exact state and increment (the increment must be odd).
    #[inline]
    pub(crate) const fn from_parts(state: u64, increment: u64) -> Self {
        Self { state, increment }
    }

    /// The next 32 random bits.
    #[inline]
    pub fn next_u32(&mut self) -> u32 {
        let old = self.state;
        self.state = old.wrapping_mul(MULTIPLIER).wrapping_add(self.increment);
        output(old)
    }

    /// The next `L` outputs, all computed from the current state in parallel: output `k`
    /// comes from `aᵏ·s + Sₖ·c`, and the state becomes `aᴸ·s + Sᴸ·c`.
    #[inline(always)]
    fn next_u32_array<const L: usize>(&mut self) -> [u32; L] {
        let jumps: [Jump; L] = const { Jump::table::<L>(1, 0) };
        let (state, increment) = (self.state, self.increment);
        self.state = const { Jump::of(L) }.apply(state, increment);
        core::array::from_fn(|k| output(jumps[k].apply(state, increment)))
    }

    /// The next `L` pairs of outputs as 64-bit words, the first of each pair in the low half,
    /// all computed from the current state in parallel.
    #[inline(always)]
    fn next_u64_array<const L: usize>(&mut self) -> [u64; L] {
        let lows: [Jump; L] = const { Jump::table::<L>(2, 0) };
        let highs: [Jump; L] = const { Jump::table::<L>(2, 1) };
        let (state, increment) = (self.state, self.increment);
        self.state = const { Jump::of(2 * L) }.apply(state, increment);
        core::array::from_fn(|k| {
            let low = u64::from(output(lows[k].apply(state, increment)));
            let high = u64::from(output(highs[k].apply(state, increment)));
            (high << 32) | low
        })
    }

    /// The next 64 random bits: two outputs, the first in the low half (as rand_core does).
    /// Both states are computed from the current one: one multiply-add of dependency.
    #[inline]
    pub fn next_u64(&mut self) -> u64 {
        let [word] = self.next_u64_array::<1>();
        word
    }

    /// Jumps `delta` steps forward in O(log delta), modulo the period 2⁶⁴, so that
    /// `advance(n.wrapping_neg())` goes back `n` steps.
    ///
    /// Uses `s_{k+n} = Aₙ·s_k + Cₙ` with `Aₙ = aⁿ`, `Cₙ = c·(aⁿ − 1)/(a − 1)`, built by
    /// repeated squaring (Brown 1994).
    ///
    /// ```
    /// use mc_rng::Pcg32;
    /// let mut stepped = Pcg32::new(1, 2);
    /// for _ in 0..1000 { stepped.next_u32(); }
    /// let mut jumped = Pcg32::new(1, 2);
    /// jumped.advance(1000);
    /// assert_eq!(stepped, jumped);
    /// ```
    #[inline]
    pub fn advance(&mut self, mut delta: u64) {
        let mut accumulated_multiplier: u64 = 1;
        let mut accumulated_increment: u64 = 0;
        let mut multiplier = MULTIPLIER;
        let mut increment = self.increment;
        while delta > 0 {
            if delta & 1 == 1 {
                accumulated_multiplier = accumulated_multiplier.wrapping_mul(multiplier);
                accumulated_increment = accumulated_increment
                    .wrapping_mul(multiplier)
                    .wrapping_add(increment);
            }
            increment = multiplier.wrapping_add(1).wrapping_mul(increment);
            multiplier = multiplier.wrapping_mul(multiplier);
            delta >>= 1;
        }
        self.state = accumulated_multiplier
            .wrapping_mul(self.state)
            .wrapping_add(accumulated_increment);
    }

    /// Jumps `delta` steps backward in O(log delta): the inverse of [`Pcg32::advance`].
    #[inline]
    pub fn retreat(&mut self, delta: u64) {
        self.advance(delta.wrapping_neg());
    }

    /// The number of steps `n` in `[0, 2⁶⁴)` with `self.advance(n) == *other`, or `None` if the
    /// two generators are on different streams (different increments).
    ///
    /// Determines `n` bit by bit from the low bits of the states, in 64 iterations at most.
    ///
    /// ```
    /// use mc_rng::Pcg32;
    /// let a = Pcg32::new(7, 3);
    /// let mut b = a.clone();
    /// b.advance(123_456_789);
    /// assert_eq!(a.distance(&b), Some(123_456_789));
    /// assert_eq!(b.distance(&a), Some(123_456_789u64.wrapping_neg()));
    /// assert_eq!(a.distance(&Pcg32::new(7, 4)), None);
    /// ```
    pub fn distance(&self, other: &Self) -> Option<u64> {
        if self.increment != other.increment {
            return None;
        }
        let mut current = self.state;
        let target = other.state;
        let mut multiplier = MULTIPLIER;
        let mut increment = self.increment;
        let mut bit: u64 = 1;
        let mut steps: u64 = 0;
        while current != target {
            // Invariant: `current` agrees with `target` on every bit below `bit`. A jump of
            // 2^k steps changes bit k of the state and no lower bit, so bit k of `steps` is set
            // exactly when bit k of the states still differs.
            if (current ^ target) & bit != 0 {
                current = current.wrapping_mul(multiplier).wrapping_add(increment);
                steps |= bit;
            }
            increment = multiplier.wrapping_add(1).wrapping_mul(increment);
            multiplier = multiplier.wrapping_mul(multiplier);
            bit = bit.wrapping_shl(1);
        }
        Some(steps)
    }

    /// A canonical uniform in `[0, 1)`: the top 24 bits of one output × 2⁻²⁴ for f32, the top
    /// 53 bits of two outputs × 2⁻⁵³ for f64. Every value is a multiple of 2⁻²⁴ (2⁻⁵³), all
    /// equally likely; the largest is [`Float::ONE_MINUS_EPSILON`], never 1.
    ///
    /// ```
    /// let mut rng = mc_rng::Pcg32::new(42, 54);
    /// let x: f64 = rng.uniform();
    /// assert!(x < 1.0);
    /// ```
    #[inline]
    pub fn uniform<F: Float>(&mut self) -> F {
        if F::MANTISSA_DIGITS <= 32 {
            F::from_canonical_u32(self.next_u32())
        } else {
            F::from_canonical_u64(self.next_u64())
        }
    }

    /// A uniform in `(0, 1]`: (top bits + 1) × 2⁻ᵖ. Never 0, so `ln(u)` is finite.
    ///
    /// ```
    /// let mut rng = mc_rng::Pcg32::new(1, 1);
    /// let u: f32 = rng.uniform_open();
    /// assert!(u > 0.0 && u <= 1.0 && u.ln().is_finite());
    /// ```
    #[inline]
    pub fn uniform_open<F: Float>(&mut self) -> F {
        if F::MANTISSA_DIGITS <= 32 {
            F::from_canonical_u64_open(u64::from(self.next_u32()) << 32)
        } else {
            F::from_canonical_u64_open(self.next_u64())
        }
    }

    /// A point in `[0, 1)²`.
    #[inline]
    pub fn uniform_2d<F: Float>(&mut self) -> [F; 2] {
        self.uniform_array()
    }

    /// A point in `[0, 1)³`.
    #[inline]
    pub fn uniform_3d<F: Float>(&mut self) -> [F; 3] {
        self.uniform_array()
    }

    /// A point in `[0, 1)^D`, coordinates drawn in order: the same values as `D` calls of
    /// [`Pcg32::uniform`]. Up to 8 outputs, every state is computed from the current one;
    /// longer points go through [`Pcg32::fill_uniform`].
    ///
    /// ```
    /// let point: [f32; 5] = mc_rng::Pcg32::new(3, 4).uniform_array();
    /// assert!(point.iter().all(|x| (0.0..1.0).contains(x)));
    /// ```
    #[inline]
    pub fn uniform_array<F: Float, const D: usize>(&mut self) -> [F; D] {
        if F::MANTISSA_DIGITS <= 32 {
            if D <= DIRECT_OUTPUTS {
                return self.next_u32_array::<D>().map(F::from_canonical_u32);
            }
        } else if 2 * D <= DIRECT_OUTPUTS {
            return self.next_u64_array::<D>().map(F::from_canonical_u64);
        }
        let mut point = [F::ZERO; D];
        self.fill_uniform(&mut point);
        point
    }

    /// Fills `out` with uniforms in `[0, 1)^d`, `d = out.len()`, in order: the same values as
    /// `d` calls of [`Pcg32::uniform`].
    ///
    /// The stream is walked as interleaved sub-sequences: for f32 the 4 states `s, s₁, s₂, s₃`,
    /// for f64 the 8 states `s, …, s₇` (the two outputs of 4 values), are computed once from
    /// `s`, then each jumps one round (4 values) ahead with the same constant map per round, so
    /// the dependency chains are independent and each costs one multiply-add per output.
    ///
    /// ```
    /// let mut rng = mc_rng::Pcg32::new(3, 4);
    /// let mut again = rng.clone();
    /// let mut buffer = [0.0f64; 7];
    /// rng.fill_uniform(&mut buffer);
    /// assert!(buffer.iter().all(|&x| x == again.uniform::<f64>()));
    /// ```
    #[inline]
    pub fn fill_uniform<F: Float>(&mut self, out: &mut [F]) {
        if F::MANTISSA_DIGITS <= 32 {
            let (rounds, rest) = out.as_chunks_mut::<BLOCK>();
            if !rounds.is_empty() {
                let increment = self.increment;
                let mut states = self.next_states::<1>();
                let round_jump = const { Jump::of(BLOCK) };
                let round_increment = round_jump.increment_factor.wrapping_mul(increment);
                for round in rounds {
                    for (x, state) in round.iter_mut().zip(&mut states) {
                        *x = F::from_canonical_u32(output(*state));
                        *state = round_jump
                            .multiplier
                            .wrapping_mul(*state)
                            .wrapping_add(round_increment);
                    }
                }
                self.state = states[0];
            }
            match rest {
                [x] => *x = F::from_canonical_u32(self.next_u32()),
                [x, y] => [*x, *y] = self.next_u32_array::<2>().map(F::from_canonical_u32),
                [x, y, z] => {
                    [*x, *y, *z] = self.next_u32_array::<3>().map(F::from_canonical_u32);
                }
                _ => {}
            }
        } else {
            let (rounds, rest) = out.as_chunks_mut::<BLOCK>();
            if !rounds.is_empty() {
                let increment = self.increment;
                let lows: [Jump; BLOCK] = const { Jump::table::<BLOCK>(2, 0) };
                let highs: [Jump; BLOCK] = const { Jump::table::<BLOCK>(2, 1) };
                let mut states = lows.map(|jump| jump.apply(self.state, increment));
                let mut seconds = highs.map(|jump| jump.apply(self.state, increment));
                let round_jump = const { Jump::of(2 * BLOCK) };
                let round_increment = round_jump.increment_factor.wrapping_mul(increment);
                for round in rounds {
                    for k in 0..BLOCK {
                        let low = u64::from(output(states[k]));
                        let high = u64::from(output(seconds[k]));
                        round[k] = F::from_canonical_u64((high << 32) | low);
                        states[k] = round_jump
                            .multiplier
                            .wrapping_mul(states[k])
                            .wrapping_add(round_increment);
                        seconds[k] = round_jump
                            .multiplier
                            .wrapping_mul(seconds[k])
                            .wrapping_add(round_increment);
                    }
                }
                self.state = states[0];
            }
            match rest {
                [x] => *x = F::from_canonical_u64(self.next_u64()),
                [x, y] => [*x, *y] = self.next_u64_array::<2>().map(F::from_canonical_u64),
                [x, y, z] => {
                    [*x, *y, *z] = self.next_u64_array::<3>().map(F::from_canonical_u64);
                }
                _ => {}
            }
        }
    }

    /// The states `s, s_STRIDE, s_2·STRIDE, s_3·STRIDE` of the 4 sub-sequences that
    /// [`Pcg32::fill_uniform`] walks, all computed from the current state `s`.
    #[inline(always)]
    fn next_states<const STRIDE: usize>(&self) -> [u64; BLOCK] {
        let jumps: [Jump; BLOCK] = const { Jump::table::<BLOCK>(STRIDE, 0) };
        jumps.map(|jump| jump.apply(self.state, self.increment))
    }

    /// An unbiased integer in `[0, bound)`, by Lemire's multiply-and-reject method (2019):
    /// one multiplication, and a division only in the rare rejection branch.
    ///
    /// ```
    /// use core::num::NonZeroU32;
    /// let mut rng = mc_rng::Pcg32::new(5, 6);
    /// let die = NonZeroU32::new(6).unwrap();
    /// assert!(rng.bounded_u32(die) < 6);
    /// ```
    #[inline]
    pub fn bounded_u32(&mut self, bound: NonZeroU32) -> u32 {
        let bound = bound.get();
        let mut product = u64::from(self.next_u32()) * u64::from(bound);
        let mut low = product as u32;
        if low < bound {
            // 2³² mod bound: the number of values to reject so that every outcome has
            // exactly ⌊2³²/bound⌋ preimages.
            let threshold = bound.wrapping_neg() % bound;
            while low < threshold {
                product = u64::from(self.next_u32()) * u64::from(bound);
                low = product as u32;
            }
        }
        (product >> 32) as u32
    }

    /// An unbiased integer in `[0, bound)` from 64-bit draws (Lemire's method).
    #[inline]
    pub fn bounded_u64(&mut self, bound: NonZeroU64) -> u64 {
        let bound = bound.get();
        let mut product = u128::from(self.next_u64()) * u128::from(bound);
        let mut low = product as u64;
        if low < bound {
            let threshold = bound.wrapping_neg() % bound;
            while low < threshold {
                product = u128::from(self.next_u64()) * u128::from(bound);
                low = product as u64;
            }
        }
        (product >> 64) as u64
    }
}

impl TryRng for Pcg32 {
    type Error = Infallible;

    #[inline]
    fn try_next_u32(&mut self) -> Result<u32, Infallible> {
        Ok(Pcg32::next_u32(self))
    }

    #[inline]
    fn try_next_u64(&mut self) -> Result<u64, Infallible> {
        Ok(Pcg32::next_u64(self))
    }

    /// Little-endian outputs in order, as rand_pcg writes them; 4 outputs per state.
    #[inline]
    fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Infallible> {
        let (blocks, rest) = dst.as_chunks_mut::<{ 4 * BLOCK }>();
        for block in blocks {
            let outputs = self.next_u32_array::<BLOCK>();
            for (bytes, word) in block.as_chunks_mut::<4>().0.iter_mut().zip(outputs) {
                *bytes = word.to_le_bytes();
            }
        }
        let (words, tail) = rest.as_chunks_mut::<4>();
        for bytes in words {
            *bytes = Pcg32::next_u32(self).to_le_bytes();
        }
        if !tail.is_empty() {
            let bytes = Pcg32::next_u32(self).to_le_bytes();
            tail.copy_from_slice(&bytes[..tail.len()]);
        }
        Ok(())
    }
}

impl SeedableRng for Pcg32 {
    type Seed = [u8; 16];

    /// The same layout as `rand_pcg::Pcg32::from_seed`: the initial state, then the increment
    /// (forced odd), both little-endian.
    fn from_seed(seed: [u8; 16]) -> Self {
        let mut state = [0u8; 8];
        let mut increment = [0u8; 8];
        state.copy_from_slice(&seed[..8]);
        increment.copy_from_slice(&seed[8..]);
        Self::from_state_and_increment(u64::from_le_bytes(state), u64::from_le_bytes(increment))
    }
}

/// A plain sequential stream: `start_sample` is ignored. For per-sample reproducibility, derive
/// a generator per sample with [`Pcg32::from_seed_and_index`].
impl<F: Float> UniformSource<F> for Pcg32 {
    #[inline]
    fn start_sample(&mut self, _index: u64) {}

    #[inline]
    fn next_1d(&mut self) -> F {
        self.uniform()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lemire_is_exact_on_powers_of_two() {
        let mut a = Pcg32::new(9, 9);
        let mut b = a.clone();
        let eight = NonZeroU32::new(8).unwrap();
        for _ in 0..100 {
            assert_eq!(a.bounded_u32(eight), b.next_u32() >> 29);
        }
    }
}
