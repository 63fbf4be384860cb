//! Distances in units in the last place, for tests in every crate.
//!
//! Every check here fails on NaN: a NaN is at distance `u64::MAX` from everything, itself
//! included, so `ulp_distance(a, b) <= bound` is false whenever either side is NaN.
//!
//! ```
//! use mc_core::ulp::{ulp_distance, within_ulps};
//! assert_eq!(ulp_distance(1.0f32, 1.0f32.next_up()), 1);
//! assert_eq!(ulp_distance(-0.0f64, 0.0f64), 0);
//! assert!(!within_ulps(f32::NAN, f32::NAN, 1000));
//! ```

use crate::Float;

/// The number of representable values between `a` and `b` (0 when equal, `-0 == +0`).
/// `u64::MAX` if either is NaN. Infinities sit one step past the largest finite value.
#[inline]
pub fn ulp_distance<F: Float>(a: F, b: F) -> u64 {
    if a.is_nan() || b.is_nan() {
        return u64::MAX;
    }
    a.to_ordered_i64().abs_diff(b.to_ordered_i64())
}

/// `true` iff both are numbers and at most `max_ulps` apart. NaN makes it `false`.
#[inline]
pub fn within_ulps<F: Float>(a: F, b: F, max_ulps: u64) -> bool {
    ulp_distance(a, b) <= max_ulps
}

/// The distance in ulps of `computed` from an exact f64 `reference`, measured in `F`'s grid:
/// the reference is rounded to `F` first, and half an ulp is the error of that rounding, so
/// a correctly rounded result scores 0. `u64::MAX` on NaN.
#[inline]
pub fn ulps_from_reference<F: Float>(computed: F, reference: f64) -> u64 {
    if reference.is_nan() {
        return u64::MAX;
    }
    ulp_distance(computed, F::from_f64(reference))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_counts_representable_steps() {
        assert_eq!(ulp_distance(1.0f64, 1.0f64), 0);
        assert_eq!(ulp_distance(1.0f32, 1.0f32.next_up().next_up()), 2);
        assert_eq!(ulp_distance(1.0f32.next_down(), 1.0f32.next_up()), 2);
        // Across zero: the smallest subnormals on each side are 2 steps apart.
        let tiny = f32::from_bits(1);
        assert_eq!(ulp_distance(-tiny, tiny), 2);
        assert_eq!(ulp_distance(f32::MAX, f32::INFINITY), 1);
        assert_eq!(
            ulp_distance(f64::NEG_INFINITY, f64::INFINITY),
            2 * 0x7ff0_0000_0000_0000
        );
    }

    #[test]
    fn nan_fails_every_check() {
        assert_eq!(ulp_distance(f32::NAN, 1.0), u64::MAX);
        assert_eq!(ulp_distance(1.0, f64::NAN), u64::MAX);
        assert!(!within_ulps(f64::NAN, f64::NAN, u64::MAX - 1));
        assert_eq!(ulps_from_reference(1.0f32, f64::NAN), u64::MAX);
        assert_eq!(ulps_from_reference(f32::NAN, 1.0), u64::MAX);
    }

    #[test]
    fn reference_is_rounded_first() {
        assert_eq!(ulps_from_reference(0.1f32, 0.1f64), 0);
        assert_eq!(ulps_from_reference(0.1f32.next_up(), 0.1f64), 1);
    }
}
