use core::convert::Infallible;

use mc_core::{Float, UniformSource};
use rand_core::{SeedableRng, TryRng};

use crate::mix64;
use crate::pcg::{Jump, MULTIPLIER, Pcg32, output};

/// `N` independent PCG32 streams served in turn, so that filling a slice is not bound by one
/// serial LCG dependency: the `N` lanes step side by side and their states stay in registers.
///
/// **This is a different sequence from [`Pcg32`]'s**, and from any single `Pcg32`: draw `j`
/// (counted from construction) comes from lane `j mod N`. A draw is one call of
/// [`Pcg32Lanes::next_u32`] (one 32-bit output, also one f32 uniform) or of
/// [`Pcg32Lanes::next_u64`] (two consecutive outputs of the same lane, low half first, also one
/// f64 uniform). Each lane advances exactly as a `Pcg32` with its parameters would for the
/// same calls, so lane `k` of a slice filled with f64 uniforms holds the f64 uniforms of that
/// `Pcg32`. Any mix of scalar and slice calls gives the same sequence.
///
/// The lanes have distinct increments (different streams, not one stream cut into pieces):
/// blocks of one stream `2⁶⁴/N` apart differ in their top state bits only, which PCG's output
/// function reads. The increments are hashed ([`mix64`]) rather than consecutive, since streams
/// with increments in a small ratio (1, 3, 5, …) are visibly correlated.
///
/// `N` is a parameter so that a caller can trade registers for independent work. The lanes
/// are scalar 64-bit multiply-adds: baseline x86-64 (SSE2) and aarch64 (NEON) have neither a
/// 64-bit vector multiply nor a per-lane rotation, so the gain is instruction-level
/// parallelism, not SIMD. 4 lanes (the default, [`Pcg32x4`]) hide the multiply-add latency
/// behind the output function's shifts and rotation and keep the 8 state and increment words
/// in registers; on an x86-64 core 8 lanes measured no faster and 2 slower. `N = 0` is
/// rejected at compile time.
///
/// ```
/// use mc_rng::{Pcg32, Pcg32Lanes};
/// let mut rng = Pcg32Lanes::<4>::new(42, 54);
/// let mut lane_1 = rng.lanes()[1].clone();
/// let mut buffer = [0.0f32; 4096];
/// rng.fill_uniform(&mut buffer);
/// assert!(buffer.iter().all(|x| (0.0..1.0).contains(x)));
/// // Elements 1, 5, 9, … come from lane 1, an ordinary Pcg32.
/// assert_eq!(buffer[1], lane_1.uniform::<f32>());
/// assert_eq!(buffer[5], lane_1.uniform::<f32>());
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Pcg32Lanes<const N: usize = 4> {
    states: [u64; N],
    increments: [u64; N],
    /// The lane that serves the next draw, in `[0, N)`.
    next_lane: usize,
}

/// Four PCG32 lanes: [`Pcg32Lanes`] with its default width.
pub type Pcg32x4 = Pcg32Lanes<4>;

impl<const N: usize> Pcg32Lanes<N> {
    /// Compile-time check, referenced by every constructor.
    const AT_LEAST_ONE_LANE: () = assert!(N > 0, "Pcg32Lanes needs at least one lane");

    /// Lane `k` is `Pcg32::new(initstate, mix64(N·initseq + k))` (wrapping arithmetic), so
    /// distinct `initseq` below 2⁶⁴/N give disjoint sets of streams.
    ///
    /// ```
    /// use mc_rng::{Pcg32, Pcg32Lanes, mix64};
    /// let rng = Pcg32Lanes::<4>::new(42, 54);
    /// assert_eq!(rng.lanes()[3], Pcg32::new(42, mix64(4 * 54 + 3)));
    /// ```
    #[inline]
    pub fn new(initstate: u64, initseq: u64) -> Self {
        let () = Self::AT_LEAST_ONE_LANE;
        Self::from_lanes(core::array::from_fn(|k| {
            Pcg32::new(
                initstate,
                mix64(initseq.wrapping_mul(N as u64).wrapping_add(k as u64)),
            )
        }))
    }

    /// An independent generator for the pair (`seed`, `index`): lane `k` is
    /// `Pcg32::from_seed_and_index(seed, N·index + k)` (wrapping), so the lanes of distinct
    /// indices below 2⁶⁴/N are distinct derived generators.
    ///
    /// ```
    /// use mc_rng::{Pcg32, Pcg32Lanes};
    /// let rng = Pcg32Lanes::<4>::from_seed_and_index(2026, 7);
    /// assert_eq!(rng.lanes()[2], Pcg32::from_seed_and_index(2026, 4 * 7 + 2));
    /// ```
    #[inline]
    pub fn from_seed_and_index(seed: u64, index: u64) -> Self {
        let () = Self::AT_LEAST_ONE_LANE;
        Self::from_lanes(core::array::from_fn(|k| {
            Pcg32::from_seed_and_index(seed, index.wrapping_mul(N as u64).wrapping_add(k as u64))
        }))
    }

    /// Lanes from any `N` generators; lane 0 serves the next draw. Generators on the same
    /// stream (equal increments) make correlated lanes.
    #[inline]
    pub fn from_lanes(lanes: [Pcg32; N]) -> Self {
        let () = Self::AT_LEAST_ONE_LANE;
        Self {
            states: lanes.each_ref().map(Pcg32::state),
            increments: lanes.each_ref().map(Pcg32::increment),
            next_lane: 0,
        }
    }

    /// The current generator of each lane.
    #[inline]
    pub fn lanes(&self) -> [Pcg32; N] {
        core::array::from_fn(|k| Pcg32::from_parts(self.states[k], self.increments[k]))
    }

    /// The lane that serves the next draw, in `[0, N)`.
    #[inline]
    pub const fn next_lane(&self) -> usize {
        self.next_lane
    }

    /// The lane of the next draw, and the cursor moved to the one after it.
    #[inline(always)]
    fn take_lane(&mut self) -> usize {
        // `% N` keeps the index provably in bounds; it is an AND for a power of two.
        let lane = self.next_lane % N;
        self.next_lane = if lane + 1 == N { 0 } else { lane + 1 };
        lane
    }

    /// The next 32 random bits: one output of the next lane.
    #[inline]
    pub fn next_u32(&mut self) -> u32 {
        let lane = self.take_lane();
        let old = self.states[lane];
        self.states[lane] = old
            .wrapping_mul(MULTIPLIER)
            .wrapping_add(self.increments[lane]);
        output(old)
    }

    /// The next 64 random bits: two consecutive outputs of the next lane, the first in the low
    /// half (as [`Pcg32::next_u64`]).
    #[inline]
    pub fn next_u64(&mut self) -> u64 {
        let lane = self.take_lane();
        let (state, increment) = (self.states[lane], self.increments[lane]);
        self.states[lane] = const { Jump::of(2) }.apply(state, increment);
        pair(state, increment)
    }

    /// A canonical uniform in `[0, 1)` from the next draw, exactly as [`Pcg32::uniform`]
    /// makes it: one output × 2⁻²⁴ (top 24 bits) for f32, two outputs × 2⁻⁵³ (top 53 bits)
    /// for f64. The largest value is [`Float::ONE_MINUS_EPSILON`], never 1.
    #[inline]
    pub fn uniform<F: Float>(&mut self) -> F {
        if F::MANTISSA_DIGITS <= 32 {
            F::from_canonical_u32(self.next_u32())
        } else {
            F::from_canonical_u64(self.next_u64())
        }
    }

    /// Fills `out` with draws of 32 bits, element `i` from lane `(next_lane + i) mod N`.
    #[inline]
    pub fn fill_u32(&mut self, out: &mut [u32]) {
        self.fill_narrow(out, |bits| bits);
    }

    /// Fills `out` with draws of 64 bits, element `i` from lane `(next_lane + i) mod N`.
    #[inline]
    pub fn fill_u64(&mut self, out: &mut [u64]) {
        self.fill_wide(out, |bits| bits);
    }

    /// Fills `out` with uniforms in `[0, 1)`, the same values as `out.len()` calls of
    /// [`Pcg32Lanes::uniform`]. Whole rounds of `N` elements step all lanes side by side.
    ///
    /// ```
    /// let mut rng = mc_rng::Pcg32x4::new(1, 2);
    /// let mut again = rng.clone();
    /// let mut buffer = [0.0f64; 11];
    /// rng.fill_uniform(&mut buffer);
    /// assert!(buffer.iter().all(|&x| x == again.uniform::<f64>()));
    /// assert_eq!(rng, again);
    /// ```
    #[inline]
    pub fn fill_uniform<F: Float>(&mut self, out: &mut [F]) {
        if F::MANTISSA_DIGITS <= 32 {
            self.fill_narrow(out, F::from_canonical_u32);
        } else {
            self.fill_wide(out, F::from_canonical_u64);
        }
    }

    /// The number of draws in `out` before lane 0 comes round again (the rest is whole rounds
    /// and a tail).
    #[inline(always)]
    fn lead_length<T>(&self, out: &[T]) -> usize {
        ((N - self.next_lane % N) % N).min(out.len())
    }

    /// The fill loop for one output per draw, converted by `convert`.
    #[inline(always)]
    fn fill_narrow<T>(&mut self, out: &mut [T], convert: impl Fn(u32) -> T) {
        let lead = self.lead_length(out);
        let (head, body) = out.split_at_mut(lead);
        for x in head {
            *x = convert(self.next_u32());
        }
        let (rounds, tail) = body.as_chunks_mut::<N>();
        let mut states = self.states;
        let increments = self.increments;
        for round in rounds {
            for k in 0..N {
                round[k] = convert(output(states[k]));
                states[k] = states[k]
                    .wrapping_mul(MULTIPLIER)
                    .wrapping_add(increments[k]);
            }
        }
        self.states = states;
        for x in tail {
            *x = convert(self.next_u32());
        }
    }

    /// The fill loop for two outputs per draw, converted by `convert`.
    #[inline(always)]
    fn fill_wide<T>(&mut self, out: &mut [T], convert: impl Fn(u64) -> T) {
        let lead = self.lead_length(out);
        let (head, body) = out.split_at_mut(lead);
        for x in head {
            *x = convert(self.next_u64());
        }
        let (rounds, tail) = body.as_chunks_mut::<N>();
        let mut states = self.states;
        let increments = self.increments;
        for round in rounds {
            for k in 0..N {
                round[k] = convert(pair(states[k], increments[k]));
                states[k] = const { Jump::of(2) }.apply(states[k], increments[k]);
            }
        }
        self.states = states;
        for x in tail {
            *x = convert(self.next_u64());
        }
    }

    /// Jumps every lane `delta` of its own steps forward in O(log delta), modulo 2⁶⁴; the
    /// lane of the next draw does not change.
    ///
    /// ```
    /// let mut stepped = mc_rng::Pcg32x4::new(1, 2);
    /// for _ in 0..4 * 1000 { stepped.next_u32(); }
    /// let mut jumped = mc_rng::Pcg32x4::new(1, 2);
    /// jumped.advance(1000);
    /// assert_eq!(stepped, jumped);
    /// ```
    #[inline]
    pub fn advance(&mut self, delta: u64) {
        for (state, &increment) in self.states.iter_mut().zip(&self.increments) {
            let mut lane = Pcg32::from_parts(*state, increment);
            lane.advance(delta);
            *state = lane.state();
        }
    }

    /// Jumps every lane `delta` steps backward: the inverse of [`Pcg32Lanes::advance`].
    #[inline]
    pub fn retreat(&mut self, delta: u64) {
        self.advance(delta.wrapping_neg());
    }
}

/// The two outputs from `state` and the state after it, the first in the low half.
#[inline(always)]
fn pair(state: u64, increment: u64) -> u64 {
    let low = u64::from(output(state));
    let high = u64::from(output(const { Jump::of(1) }.apply(state, increment)));
    (high << 32) | low
}

impl<const N: usize> TryRng for Pcg32Lanes<N> {
    type Error = Infallible;

    #[inline]
    fn try_next_u32(&mut self) -> Result<u32, Infallible> {
        Ok(Pcg32Lanes::next_u32(self))
    }

    #[inline]
    fn try_next_u64(&mut self) -> Result<u64, Infallible> {
        Ok(Pcg32Lanes::next_u64(self))
    }

    /// The 32-bit draws in order, little-endian; a partial last word uses one whole draw.
    #[inline]
    fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Infallible> {
        let (words, tail) = dst.as_chunks_mut::<4>();
        for bytes in words {
            *bytes = Pcg32Lanes::next_u32(self).to_le_bytes();
        }
        if !tail.is_empty() {
            let bytes = Pcg32Lanes::next_u32(self).to_le_bytes();
            tail.copy_from_slice(&bytes[..tail.len()]);
        }
        Ok(())
    }
}

impl<const N: usize> SeedableRng for Pcg32Lanes<N> {
    type Seed = [u8; 16];

    /// [`Pcg32Lanes::new`] with `initstate` and `initseq` read little-endian from the first and
    /// last 8 bytes.
    fn from_seed(seed: [u8; 16]) -> Self {
        let mut initstate = [0u8; 8];
        let mut initseq = [0u8; 8];
        initstate.copy_from_slice(&seed[..8]);
        initseq.copy_from_slice(&seed[8..]);
        Self::new(u64::from_le_bytes(initstate), u64::from_le_bytes(initseq))
    }
}

/// A plain sequential source: `start_sample` is ignored, and consecutive dimensions come from
/// consecutive lanes.
impl<F: Float, const N: usize> UniformSource<F> for Pcg32Lanes<N> {
    #[inline]
    fn start_sample(&mut self, _index: u64) {}

    #[inline]
    fn next_1d(&mut self) -> F {
        self.uniform()
    }
}
