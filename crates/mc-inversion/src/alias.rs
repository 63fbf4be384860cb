//! Walker's alias method with Vose's construction: [`AliasTable`].

use alloc::vec::Vec;

use mc_core::{Float, Sampler};

use crate::math::below_one;
use crate::table::validate;
use crate::{DiscreteSample, DiscreteSampler, InversionError};

/// One slot of the table: keep the slot's own index when the in-slot fraction is below
/// `threshold`, otherwise take `alias`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Slot {
    threshold: f64,
    alias: usize,
}

/// An alias table over `n` outcomes with weights `wᵢ`: O(1) sampling by Walker's alias method,
/// built in O(n) with Vose's stable construction, in f64 whatever `F` is.
///
/// - pmf `P(i) = wᵢ/Σw` (counting measure);
/// - sample: `v = u·n`, slot `j = ⌊v⌋`, `f = v − j`; return `j` if `f < τⱼ`, with remaining
///   uniform `f/τⱼ`, else `aliasⱼ`, with remaining uniform `(f − τⱼ)/(1 − τⱼ)`. The remaining
///   uniform is in `[0, 1)` (clamped below 1) and independent of the choice, so one `u` can
///   drive a second decision (at the cost of `log₂ n` of its bits).
/// - A zero-weight outcome is never returned, at `u = F::ONE_MINUS_EPSILON` included: its own
///   slot has `τ = 0` and every alias points at a positive-weight outcome.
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
    slots: Vec<Slot>,
    probability: Vec<F>,
}

impl<F: Float> AliasTable<F> {
    /// The table for outcomes `0..weights.len()` with probabilities proportional to `weights`.
    ///
    /// # Errors
    /// [`InversionError::EmptyTable`], [`InversionError::InvalidEntry`],
    /// [`InversionError::AllZero`], [`InversionError::SumOverflow`], and
    /// [`InversionError::UnrepresentableBin`] if a positive weight's probability rounds to 0
    /// in `F`.
    pub fn new(weights: &[F]) -> Result<Self, InversionError> {
        let (weights, sum) = validate(weights)?;
        let n = weights.len();
        let mut probability = Vec::with_capacity(n);
        for (index, &w) in weights.iter().enumerate() {
            let p = F::from_f64(w / sum);
            if w > 0.0 && !(p > F::ZERO) {
                return Err(InversionError::UnrepresentableBin { index });
            }
            probability.push(p);
        }
        // Scaled so that the mean is 1.
        let mut scaled: Vec<f64> = weights.iter().map(|&w| w / sum * n as f64).collect();
        let heaviest = (0..n).fold(
            0,
            |best, i| if weights[i] > weights[best] { i } else { best },
        );
        let mut slots = alloc::vec![
            Slot {
                threshold: 1.0,
                alias: heaviest,
            };
            n
        ];
        let mut small: Vec<usize> = Vec::new();
        let mut large: Vec<usize> = Vec::new();
        for (i, &q) in scaled.iter().enumerate() {
            if q < 1.0 {
                small.push(i)
            } else {
                large.push(i)
            }
        }
        while let (Some(&s), Some(&l)) = (small.last(), large.last()) {
            small.pop();
            large.pop();
            slots[s] = Slot {
                threshold: if scaled[s] > 0.0 { scaled[s] } else { 0.0 },
                alias: l,
            };
            scaled[l] = (scaled[l] + scaled[s]) - 1.0;
            if scaled[l] < 1.0 {
                small.push(l);
            } else {
                large.push(l);
            }
        }
        // What is left is 1 up to rounding: keep it whole, except that an outcome of zero
        // weight must never keep its slot.
        for i in large.into_iter().chain(small) {
            slots[i] = if weights[i] > 0.0 {
                Slot {
                    threshold: 1.0,
                    alias: i,
                }
            } else {
                Slot {
                    threshold: 0.0,
                    alias: heaviest,
                }
            };
        }
        Ok(Self { slots, probability })
    }
}

impl<F: Float> DiscreteSampler<F> for AliasTable<F> {
    #[inline]
    fn sample_discrete(&self, u: F) -> DiscreteSample<F> {
        let n = self.slots.len();
        let v = u.into_f64() * n as f64;
        let j = if v >= 0.0 { (v as usize).min(n - 1) } else { 0 };
        let f = crate::math::clamp(v - j as f64, 0.0, 1.0);
        let slot = self.slots[j];
        let (index, remaining) = if f < slot.threshold {
            (j, f / slot.threshold)
        } else {
            (slot.alias, (f - slot.threshold) / (1.0 - slot.threshold))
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

    #[inline]
    fn sample(&self, u: F) -> usize {
        self.sample_discrete(u).index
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
        if self.slots[index].threshold > 0.0
            && let Some(u) = search(index as f64 / n)
        {
            return u;
        }
        for (j, slot) in self.slots.iter().enumerate() {
            if slot.alias == index
                && slot.threshold < 1.0
                && let Some(u) = search((j as f64 + slot.threshold) / n)
            {
                return u;
            }
        }
        F::nan()
    }
}
