//! Walker's alias method: [`AliasTable`], built by Vose's pairing of light and heavy outcomes
//! in exact integer arithmetic, stored as packed 8-byte slots.

use alloc::vec::Vec;

use mc_core::{Float, Sampler, SliceLengthMismatch};

use crate::math::below_one;
use crate::table::validated_sum;
use crate::{DiscreteSample, DiscreteSampler, InversionError};

/// The mass of one slot, in units of `2⁻³²` of a slot.
const SLOT_MASS: u64 = 1 << 32;

/// `2³²` (a slot's mass) and `2⁶⁴` (the fixed-point scale of `u`).
const TWO_32: f64 = 4_294_967_296.0;
const TWO_64: f64 = 18_446_744_073_709_551_616.0;

/// Tables up to this many outcomes build their work list on the stack.
const STACK_WORK: usize = 256;

/// One slot: the threshold `τ` in the low 32 bits, the alias in the high 32.
#[inline(always)]
fn pack(threshold: u32, alias: u32) -> u64 {
    (u64::from(alias) << 32) | u64::from(threshold)
}

#[inline(always)]
fn threshold_of(slot: u64) -> u32 {
    slot as u32
}

#[inline(always)]
fn alias_of(slot: u64) -> usize {
    (slot >> 32) as usize
}

/// An alias table over `n` outcomes with weights `wᵢ`: O(1) sampling by Walker's alias method,
/// built in O(n).
///
/// - pmf `P(i) = wᵢ/Σw` rounded to `F` (counting measure), with `Σw` accumulated in f64.
/// - Slots: slot `j` holds a threshold `τⱼ ∈ [0, 2³²)` and an alias `aⱼ`, packed in 8 bytes (one
///   memory access per sample). Slot `j` keeps a share `τⱼ/2³²` of its mass `1/n` for outcome
///   `j` and gives the rest to `aⱼ`; a slot whose outcome keeps all of it has `τ = 0` and
///   `a = j`.
/// - sample: `u` is read as the fixed-point fraction `x = ⌊u·2⁶⁴⌋` (exact for every `u ≥ 2⁻¹¹`,
///   in f32 and f64 alike); `x·n` gives the slot `j = ⌊x·n/2⁶⁴⌋` and the position
///   `φ ∈ [0, 1)` inside it; return `j` if `φ < τⱼ/2³²`,
///   with remaining uniform `φ/(τⱼ/2³²)`, else `aⱼ`, with remaining uniform
///   `(φ − τⱼ/2³²)/(1 − τⱼ/2³²)`. The remaining uniform is in `[0, 1)` (clamped below 1) and
///   independent of the choice, so one `u` can drive a second decision (at the cost of
///   `log₂ n` of its bits). [`Sampler::sample`] returns the index alone, with integer
///   arithmetic and no division.
/// - Resolution: thresholds are integers, units of `2⁻³²` of a slot, so the table realizes
///   `P(i) = wᵢ/Σw` to within `2⁻³²/n + 2⁻⁵¹·P(i)` (one threshold unit, and the f64 rounding
///   of `wᵢ/Σw·n·2³²`) for every outcome with `P(i) < 1/n`. The outcomes with `P(i) ≥ 1/n`
///   also absorb, in index order, what the rounding of all the others adds up to: each is
///   within `2⁻³² + (n + 8)·2⁻⁵³` absolute. The construction is exact (integers): the slots
///   realize `P̂(i) = (τᵢ + Σ_{aⱼ = i} (2³² − τⱼ)) / (n·2³²)`, with `P̂(i) > 0` for every
///   positive weight and `P̂(i) = 0` for every zero weight; equal weights give `n` full slots.
///   A uniform has finitely many bits, so in f32 probabilities below about `n·2⁻²⁴` are
///   further coarsened (that is `u`'s resolution, not the table's).
/// - A zero-weight outcome is never returned, for any `u` (`F::ONE_MINUS_EPSILON`, NaN and
///   out-of-range values included): its slot has `τ = 0`, and every alias points at an
///   outcome of positive weight.
/// - invert: a `u` that samples `i` (the smallest in its own slot if it has one, else at the
///   start of a slot that aliases to it); NaN for an outcome that no `u` of `F` samples: zero
///   weight, out of range, or a probability so far below the resolution of `F`'s uniforms
///   (about n·2⁻²⁴ in f32) that its share of the slot rounds away. It is not monotone: an alias table does not preserve
///   stratification, use [`crate::PiecewiseConstant1D`]'s [`DiscreteSampler`] for that.
///
/// ```
/// use mc_core::Float;
/// use mc_inversion::{AliasTable, DiscreteSampler};
/// let lights = AliasTable::<f32>::new(&[0.0, 3.0, 1.0, 0.0])?;
/// let choice = lights.sample_discrete(0.1);
/// assert!(choice.index == 1 || choice.index == 2);
/// assert_eq!(choice.probability, lights.pmf(choice.index));
/// assert!(choice.remaining_u >= 0.0 && choice.remaining_u < 1.0);
/// assert_eq!(lights.pmf(1), 0.75);
/// assert_ne!(lights.sample_discrete(f32::ONE_MINUS_EPSILON).index, 3);
/// # Ok::<(), mc_inversion::InversionError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct AliasTable<F: Float> {
    slots: Vec<u64>,
    probability: Vec<F>,
}

impl<F: Float> AliasTable<F> {
    /// The table for outcomes `0..weights.len()` with probabilities proportional to `weights`.
    ///
    /// # Errors
    /// [`InversionError::EmptyTable`], [`InversionError::InvalidEntry`],
    /// [`InversionError::AllZero`], [`InversionError::SumOverflow`],
    /// [`InversionError::SizeOverflow`] for more than `u32::MAX` outcomes (an alias is 32
    /// bits), and [`InversionError::UnrepresentableBin`] if a positive weight's probability
    /// rounds to 0 in `F`.
    pub fn new(weights: &[F]) -> Result<Self, InversionError> {
        let sum = validated_sum(weights)?;
        let n = weights.len();
        if n > u32::MAX as usize {
            return Err(InversionError::SizeOverflow {
                requested: n as u128,
                limit: u32::MAX as usize,
            });
        }
        let mut probability: Vec<F> = Vec::with_capacity(n);
        probability.extend(
            weights
                .iter()
                .map(|&w| F::from_f64((w.into_f64() + 0.0) / sum)),
        );
        let mut slots: Vec<u64> = Vec::with_capacity(n);
        if n <= STACK_WORK {
            let mut work = [0u32; STACK_WORK];
            build(weights, &probability, sum, &mut slots, &mut work[..n])?;
        } else {
            let mut work = alloc::vec![0u32; n];
            build(weights, &probability, sum, &mut slots, &mut work)?;
        }
        Ok(Self { slots, probability })
    }

    /// The slot and the position inside it: `(j, φ·2⁶⁴)`.
    #[inline(always)]
    fn locate(&self, u: F) -> (usize, u64) {
        let n = self.slots.len() as u64;
        // Saturating: NaN and negatives give 0, u ≥ 1 the last slot. The same fixed point
        // for f32 and f64 (an f32 widens exactly), so both pick the same outcomes.
        let x = (u.into_f64() * TWO_64) as u64;
        let wide = u128::from(x) * u128::from(n);
        ((wide >> 64) as usize, wide as u64)
    }

    /// The outcome for `u`: the index-only path.
    #[inline(always)]
    fn index_of(&self, u: F) -> usize {
        let (j, position) = self.locate(u);
        let slot = self.slots[j];
        if ((position >> 32) as u32) < threshold_of(slot) {
            j
        } else {
            alias_of(slot)
        }
    }
}

/// Fills `slots` (empty, with capacity `n`) from the weights, their probabilities and sum.
///
/// Each outcome gets an integer mass `Mᵢ = round(wᵢ/Σw · n·2³²)` (at least 1 for a positive
/// weight), corrected on the heavy outcomes so that `ΣMᵢ = n·2³²` exactly. Light outcomes
/// (`M < 2³²`) and heavy ones sit on one work list, lights growing from the front and heavies
/// from the back; each light outcome takes `τ = M` and aliases to the heavy one on top, which
/// gives up `2³² − τ` and turns light when it drops below `2³²`. In integers every step is
/// exact, so when one side runs out every outcome left has exactly `2³²`: a full slot.
/// `slots` holds the masses until a slot is final.
fn build<F: Float>(
    weights: &[F],
    probability: &[F],
    sum: f64,
    slots: &mut Vec<u64>,
    work: &mut [u32],
) -> Result<(), InversionError> {
    let n = work.len();
    // n·2³² is exact in f64 (n < 2³²).
    let scale = n as f64 * TWO_32 / sum;
    let mut light = 0usize;
    let mut heavy_start = n;
    let mut unrepresentable = false;
    // Σ M mod 2⁶⁴: the excess over n·2³² is far below 2⁶³, so it comes out exactly.
    let mut total = 0u64;
    slots.resize(n, 0);
    for (i, ((&w, &p), slot)) in weights
        .iter()
        .zip(probability)
        .zip(slots.iter_mut())
        .enumerate()
    {
        let w = w.into_f64();
        let positive = w > 0.0;
        unrepresentable |= positive & !(p > F::ZERO);
        // Saturating conversion; a positive weight keeps at least one unit.
        let mass = ((w * scale + 0.5) as u64).max(u64::from(positive));
        *slot = mass;
        total = total.wrapping_add(mass);
        // Branch-free push onto one end or the other.
        let is_light = mass < SLOT_MASS;
        work[light] = i as u32;
        work[heavy_start - 1] = i as u32;
        light += usize::from(is_light);
        heavy_start -= usize::from(!is_light);
    }
    if unrepresentable {
        let index = weights
            .iter()
            .zip(probability)
            .position(|(&w, &p)| w > F::ZERO && !(p > F::ZERO))
            .unwrap_or(0);
        return Err(InversionError::UnrepresentableBin { index });
    }
    // The rounding excess (or deficit) of Σ M over n·2³², taken from the heavy outcomes'
    // excess over 2³² in list order (or given to the first heavy one), so that no outcome
    // changes side.
    let target = (n as u64) << 32;
    let excess = total.wrapping_sub(target) as i64;
    if excess < 0 {
        if heavy_start == n {
            // Every outcome is light: the largest one, given the deficit, holds at least a
            // slot's mass (the others are below one and the total is n slots). Move it over.
            let position = (0..light).fold(0, |best, k| {
                if slots[work[k] as usize] > slots[work[best] as usize] {
                    k
                } else {
                    best
                }
            });
            let largest = work[position];
            work[position] = work[light - 1];
            light -= 1;
            heavy_start -= 1;
            work[heavy_start] = largest;
        }
        slots[work[heavy_start] as usize] += excess.unsigned_abs();
    } else if excess > 0 {
        let mut left = excess as u64;
        for &i in &work[heavy_start..] {
            let mass = &mut slots[i as usize];
            let take = left.min(*mass - SLOT_MASS);
            *mass -= take;
            left -= take;
            if left == 0 {
                break;
            }
        }
    }
    // Pair light outcomes with heavy ones; the heavy one's mass stays in a register.
    while light > 0 && heavy_start < n {
        let big = work[heavy_start] as usize;
        let mut big_mass = slots[big];
        loop {
            light -= 1;
            let small = work[light] as usize;
            let small_mass = slots[small];
            slots[small] = pack(small_mass as u32, big as u32);
            big_mass -= SLOT_MASS - small_mass;
            if big_mass < SLOT_MASS {
                // It turns light: off the heavy end, onto the light end (next to be paired).
                slots[big] = big_mass;
                heavy_start += 1;
                work[light] = big as u32;
                light += 1;
                break;
            }
            if light == 0 {
                slots[big] = big_mass;
                break;
            }
        }
    }
    // What is left has exactly one slot's mass. A light leftover cannot happen in exact
    // arithmetic; were it there, a zero weight must still never keep its slot.
    for &i in work[..light].iter().chain(&work[heavy_start..]) {
        let i = i as usize;
        slots[i] = if slots[i] > 0 {
            pack(0, i as u32)
        } else {
            let positive = weights.iter().position(|&w| w > F::ZERO).unwrap_or(0);
            pack(0, positive as u32)
        };
    }
    Ok(())
}

impl<F: Float> DiscreteSampler<F> for AliasTable<F> {
    #[inline]
    fn sample_discrete(&self, u: F) -> DiscreteSample<F> {
        mc_core::debug_assert_canonical!(u);
        let (j, position) = self.locate(u);
        let slot = self.slots[j];
        let threshold = threshold_of(slot);
        let cut = u64::from(threshold) << 32;
        let (index, remaining) = if position < cut {
            (j, position as f64 / cut as f64)
        } else {
            (
                alias_of(slot),
                (position - cut) as f64 / ((SLOT_MASS - u64::from(threshold)) as f64 * TWO_32),
            )
        };
        DiscreteSample {
            index,
            probability: self.probability[index],
            remaining_u: F::from_f64(below_one(remaining)).clamp_below_one(),
        }
    }

    #[inline]
    fn pmf(&self, index: usize) -> F {
        self.probability.get(index).copied().unwrap_or(F::ZERO)
    }

    #[inline]
    fn len(&self) -> usize {
        self.slots.len()
    }
}

impl<F: Float> Sampler<F> for AliasTable<F> {
    type Uniform = F;
    type Point = usize;

    /// The index alone: integer arithmetic on one 8-byte slot, no division.
    #[inline]
    fn sample(&self, u: F) -> usize {
        mc_core::debug_assert_canonical!(u);
        self.index_of(u)
    }

    /// The pmf (counting measure).
    #[inline]
    fn pdf(&self, index: usize) -> F {
        self.pmf(index)
    }

    fn invert(&self, index: usize) -> F {
        if !(self.pmf(index) > F::ZERO) {
            return F::nan();
        }
        let n = self.slots.len() as f64;
        let hits = |u: F| self.sample(u) == index;
        let search = |start: f64| {
            let mut u = F::from_f64(start).clamp_below_one();
            for _ in 0..8 {
                if hits(u) {
                    return Some(u);
                }
                u = u.next_up().clamp_below_one();
            }
            None
        };
        if threshold_of(self.slots[index]) > 0
            && let Some(u) = search(index as f64 / n)
        {
            return u;
        }
        for (j, &slot) in self.slots.iter().enumerate() {
            let share = f64::from(threshold_of(slot)) / TWO_32;
            if alias_of(slot) == index
                && let Some(u) = search((j as f64 + share) / n)
            {
                return u;
            }
        }
        F::nan()
    }

    /// The loop of [`Sampler::sample`] over a slice, bit for bit.
    fn sample_slice(&self, uniforms: &[F], out: &mut [usize]) -> Result<(), SliceLengthMismatch> {
        SliceLengthMismatch::check(uniforms.len(), out.len())?;
        for (x, &u) in out.iter_mut().zip(uniforms) {
            mc_core::debug_assert_canonical!(u);
            *x = self.index_of(u);
        }
        Ok(())
    }
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for AliasTable<F> {
        uniform: F,
        point: usize,
        measure: "counting measure (the probability of the index)",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    impl<F: Float> AliasTable<F> {
        /// The probability each outcome gets from the slots, exactly, as a count of
        /// `2⁻³²/n` units (summing to `n·2³²`).
        fn realized_mass(&self) -> Vec<u64> {
            let mut mass = alloc::vec![0u64; self.slots.len()];
            for (j, &slot) in self.slots.iter().enumerate() {
                let threshold = u64::from(threshold_of(slot));
                mass[j] += threshold;
                mass[alias_of(slot)] += SLOT_MASS - threshold;
            }
            mass
        }
    }

    /// Checks the documented resolution of the realized pmf against `wᵢ/Σw` (f64), with
    /// the slack of one f64 rounding in computing both sides.
    fn check_resolution<F: Float>(weights: &[f64]) -> AliasTable<F> {
        let table_weights: Vec<F> = weights.iter().map(|&w| F::from_f64(w)).collect();
        let table = AliasTable::<F>::new(&table_weights).unwrap();
        let n = weights.len();
        let total_units = (n as u64) << 32;
        let mass = table.realized_mass();
        assert_eq!(
            mass.iter().fold(0u64, |a, &m| a.wrapping_add(m)),
            total_units
        );
        let widened: Vec<f64> = table_weights.iter().map(|&w| w.into_f64()).collect();
        let sum: f64 = widened.iter().sum();
        let unit = 1.0 / (n as f64 * TWO_32);
        for (i, (&w, &m)) in widened.iter().zip(&mass).enumerate() {
            let realized = m as f64 / total_units as f64;
            let expected = w / sum;
            let error = (realized - expected).abs();
            let slack = 4.0 * f64::EPSILON * expected;
            let light_bound = unit + 2f64.powi(-51) * expected + slack;
            let heavy_bound = 2f64.powi(-32) + (n as f64 + 8.0) * 2f64.powi(-53) + slack;
            if expected < 1.0 / n as f64 {
                assert!(
                    error <= light_bound,
                    "outcome {i}: {realized:e} vs {expected:e}"
                );
            } else {
                assert!(
                    error <= heavy_bound,
                    "outcome {i}: {realized:e} vs {expected:e}"
                );
            }
            if w > 0.0 {
                assert!(m >= 1, "outcome {i} of positive weight is unreachable");
            } else {
                assert_eq!(m, 0, "outcome {i} of zero weight");
            }
        }
        // Every slot's alias has positive weight, and a zero weight keeps no share.
        for (j, &slot) in table.slots.iter().enumerate() {
            assert!(widened[alias_of(slot)] > 0.0, "slot {j}");
            if widened[j] == 0.0 {
                assert_eq!(threshold_of(slot), 0, "slot {j}");
            }
        }
        table
    }

    fn resolution<F: Float>() {
        // One huge weight and many tiny ones.
        let mut spike = alloc::vec![1e-6; 5000];
        spike[1234] = 1e6;
        check_resolution::<F>(&spike);
        // Tiny ones that round to a single threshold unit.
        let mut needle = alloc::vec![1.0; 64];
        needle[7] = 1e-15;
        check_resolution::<F>(&needle);
        // A zero among positives, zeros at both ends.
        check_resolution::<F>(&[0.0, 1.0, 2.0, 0.0, 3.0, 1e-12, 7.0, 0.0]);
        check_resolution::<F>(&[0.0, 0.37, 0.0, 11.0, 0.0, 0.25, 0.0]);
        // n = 1: one full slot.
        let single = check_resolution::<F>(&[5.0]);
        assert_eq!(single.slots, alloc::vec![pack(0, 0)]);
        // Equal weights: no aliasing at all.
        for n in [1usize, 3, 7, 10, 1000] {
            for w in [1.0, 0.1, 3.7e-5] {
                let table = check_resolution::<F>(&alloc::vec![w; n]);
                for (j, &slot) in table.slots.iter().enumerate() {
                    assert_eq!(slot, pack(0, j as u32), "n = {n}, w = {w}");
                }
            }
        }
        // Random shapes, with many zeros, over a range of sizes.
        let mut state = 99u64;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for n in [2usize, 5, 16, 255, 256, 257, 4096] {
            let weights: Vec<f64> = (0..n)
                .map(|_| {
                    let r = next();
                    if r < 0.3 { 0.0 } else { next().powi(6) }
                })
                .chain([1.0])
                .collect();
            check_resolution::<F>(&weights);
        }
    }

    #[test]
    fn realized_pmf_is_within_the_documented_resolution_f32() {
        resolution::<f32>();
    }

    #[test]
    fn realized_pmf_is_within_the_documented_resolution_f64() {
        resolution::<f64>();
    }

    #[test]
    fn slots_realize_the_masses_exactly() {
        let weights = [0.0f64, 1.0, 2.0, 0.0, 3.0, 1e-12, 7.0];
        let table = AliasTable::<f64>::new(&weights).unwrap();
        let mass = table.realized_mass();
        assert_eq!(mass.iter().sum::<u64>(), (weights.len() as u64) << 32);
        assert_eq!((mass[0], mass[3]), (0, 0));
        assert!(mass[5] >= 1);
    }
}
