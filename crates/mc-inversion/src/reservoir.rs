//! Streaming weighted selection of one item: [`WeightedReservoir`].

use mc_core::Float;

use crate::InversionError;

/// Weighted reservoir sampling of one item (Chao 1982): items arrive one at a time with
/// non-negative weights, and after any number of them the reservoir holds one, item `k` with
/// probability `w_k / Σw`, in O(1) memory and without knowing the stream's length in advance.
/// pbrt-v4's `WeightedReservoirSampler`, the building block of ReSTIR.
///
/// - add `(item, w, u)`: `W ← W + w`, then the item replaces the held one when `u < w/W`
///   (so the first item of positive weight is always taken, and a zero weight never is);
/// - merge `(other, u)`: `W ← W + W_other`, then `other`'s item replaces the held one when
///   `u < W_other/W`, and **its own weight comes with it**. pbrt-v4's merge took the other
///   reservoir's weight *sum* as the item's weight (its issue #250); here the held item's
///   weight is always the weight it was added with;
/// - the held item's probability is `selected_weight/weight_sum`.
///
/// Each decision takes a uniform `u ∈ [0, 1)` rather than a generator, so any
/// [`mc_core::UniformSource`] (PCG32, a hash, a QMC dimension) can drive it. The weight sum is
/// accumulated in f64 whatever `F` is. With `u` quantized to `F` (steps of 2⁻²⁴ in f32), each
/// decision's probability `P(u < p)` exceeds `p` by less than one step.
///
/// ```
/// use mc_inversion::WeightedReservoir;
/// let mut reservoir = WeightedReservoir::<&str, f32>::new();
/// reservoir.add("sky", 1.0, 0.9)?; // the first positive weight is always taken
/// reservoir.add("ground", 0.0, 0.0)?; // a zero weight never is
/// reservoir.add("sun", 3.0, 0.5)?; // taken: 0.5 < 3/4
/// assert_eq!(reservoir.selected(), Some(&"sun"));
/// assert_eq!(reservoir.selected_weight(), 3.0);
/// assert_eq!(reservoir.weight_sum(), 4.0);
/// assert_eq!(reservoir.selected_probability(), 0.75);
/// assert!(reservoir.add("moon", -1.0, 0.5).is_err());
/// # Ok::<(), mc_inversion::InversionError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WeightedReservoir<T, F: Float> {
    selected: Option<T>,
    selected_weight: F,
    weight_sum: f64,
    count: u64,
}

impl<T, F: Float> Default for WeightedReservoir<T, F> {
    fn default() -> Self {
        Self::new()
    }
}

impl<T, F: Float> WeightedReservoir<T, F> {
    /// An empty reservoir: no item, weight sum 0.
    #[inline]
    pub const fn new() -> Self {
        Self {
            selected: None,
            selected_weight: F::ZERO,
            weight_sum: 0.0,
            count: 0,
        }
    }

    /// Offers `item` with weight `weight ≥ 0`, deciding with the uniform `u ∈ [0, 1)`: the item
    /// is taken when `u < weight / weight_sum` (the sum including this weight). Returns whether
    /// it was taken. A zero weight is counted and never taken.
    ///
    /// # Errors
    /// [`InversionError::InvalidWeight`] (negative, NaN or infinite; it carries the item's
    /// position in the stream) and [`InversionError::SumOverflow`] (the weight sum would
    /// overflow f64). The reservoir is unchanged on error.
    #[inline]
    pub fn add(&mut self, item: T, weight: F, u: F) -> Result<bool, InversionError> {
        mc_core::debug_assert_canonical!(u);
        let w = weight.into_f64();
        if !(w.is_finite() && w >= 0.0) {
            return Err(InversionError::InvalidWeight {
                index: self.count,
                value: w,
            });
        }
        let sum = self.weight_sum + w;
        if sum.is_infinite() {
            return Err(InversionError::SumOverflow {
                entries: self.count.saturating_add(1),
            });
        }
        self.weight_sum = sum;
        self.count = self.count.saturating_add(1);
        // w > 0 implies sum > 0; w = 0 gives probability 0 (and never 0/0).
        let taken = w > 0.0 && u.into_f64() < w / sum;
        if taken {
            self.selected = Some(item);
            self.selected_weight = weight;
        }
        Ok(taken)
    }

    /// Merges `other` (a reservoir over another stream: another thread, pixel or tile) into
    /// this one, deciding with the uniform `u ∈ [0, 1)`; afterwards the held item is
    /// distributed as if one reservoir had seen both streams. `other`'s item replaces the held
    /// one when `u < other.weight_sum / (self.weight_sum + other.weight_sum)`, and keeps its
    /// own weight. Returns whether it did.
    ///
    /// # Errors
    /// [`InversionError::SumOverflow`] if the combined weight sum overflows f64; the
    /// reservoir is then unchanged.
    #[inline]
    pub fn merge(&mut self, other: Self, u: F) -> Result<bool, InversionError> {
        mc_core::debug_assert_canonical!(u);
        let sum = self.weight_sum + other.weight_sum;
        if sum.is_infinite() {
            return Err(InversionError::SumOverflow {
                entries: self.count.saturating_add(other.count),
            });
        }
        self.weight_sum = sum;
        self.count = self.count.saturating_add(other.count);
        let taken = other.weight_sum > 0.0 && u.into_f64() < other.weight_sum / sum;
        if taken {
            self.selected = other.selected;
            self.selected_weight = other.selected_weight;
        }
        Ok(taken)
    }

    /// The held item, `None` until an item of positive weight has been added.
    #[inline]
    pub fn selected(&self) -> Option<&T> {
        self.selected.as_ref()
    }

    /// The held item and its weight, consuming the reservoir.
    #[inline]
    pub fn into_selected(self) -> Option<(T, F)> {
        self.selected.map(|item| (item, self.selected_weight))
    }

    /// The weight the held item was added with; 0 when there is none.
    #[inline]
    pub fn selected_weight(&self) -> F {
        self.selected_weight
    }

    /// `Σw` over every item offered (merged reservoirs included), accumulated in f64.
    #[inline]
    pub fn weight_sum(&self) -> f64 {
        self.weight_sum
    }

    /// The probability that the held item is the one held: `selected_weight / weight_sum`,
    /// computed in f64 and rounded; 0 when there is none.
    #[inline]
    pub fn selected_probability(&self) -> F {
        if self.selected.is_some() {
            F::from_f64(self.selected_weight.into_f64() / self.weight_sum)
        } else {
            F::ZERO
        }
    }

    /// The number of items offered, zero weights and merged reservoirs' items included (the
    /// `M` of ReSTIR).
    #[inline]
    pub fn count(&self) -> u64 {
        self.count
    }

    /// Whether an item is held.
    #[inline]
    pub fn has_selected(&self) -> bool {
        self.selected.is_some()
    }
}
