//! Square root and inverse trigonometry that tolerate the rounding error of their callers.
//!
//! **NaN policy.** Arguments a little outside the domain, produced by rounding (`-1e-9` for a
//! square root, `1 + 1e-7` for an arcsine), are clamped to the domain's edge. NaN is *never*
//! clamped: it propagates, so that a bug upstream stays visible instead of turning into a
//! plausible number.

use crate::Float;

/// √max(x, 0). NaN propagates.
///
/// ```
/// assert_eq!(mc_core::safe_sqrt(-1e-9f32), 0.0);
/// assert_eq!(mc_core::safe_sqrt(4.0f64), 2.0);
/// assert!(mc_core::safe_sqrt(f64::NAN).is_nan());
/// ```
#[inline]
pub fn safe_sqrt<F: Float>(x: F) -> F {
    crate::kernels::sqrt(if x < F::ZERO { F::ZERO } else { x })
}

#[inline]
fn clamp_unit<F: Float>(x: F) -> F {
    if x < -F::ONE {
        -F::ONE
    } else if x > F::ONE {
        F::ONE
    } else {
        x
    }
}

/// asin(clamp(x, −1, 1)). NaN propagates.
///
/// ```
/// assert_eq!(mc_core::safe_asin(1.0000001f32), core::f32::consts::FRAC_PI_2);
/// assert!(mc_core::safe_asin(f32::NAN).is_nan());
/// ```
#[inline]
pub fn safe_asin<F: Float>(x: F) -> F {
    clamp_unit(x).asin()
}

/// acos(clamp(x, −1, 1)). NaN propagates.
///
/// ```
/// assert_eq!(mc_core::safe_acos(-1.5f64), core::f64::consts::PI);
/// assert!(mc_core::safe_acos(f64::NAN).is_nan());
/// ```
#[inline]
pub fn safe_acos<F: Float>(x: F) -> F {
    clamp_unit(x).acos()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check<F: Float>() {
        let tiny = F::from_f64(1e-7);
        assert_eq!(safe_sqrt(-tiny), F::ZERO);
        assert_eq!(safe_sqrt(-F::ZERO), F::ZERO);
        assert_eq!(safe_sqrt(F::from_f64(9.0)), F::from_f64(3.0));
        assert_eq!(safe_sqrt(F::infinity()), F::infinity());
        assert_eq!(safe_sqrt(F::neg_infinity()), F::ZERO);
        assert!(safe_sqrt(F::nan()).is_nan());

        assert_eq!(safe_asin(F::ONE + tiny), F::FRAC_PI_2);
        assert_eq!(safe_asin(-F::ONE - tiny), -F::FRAC_PI_2);
        assert_eq!(safe_asin(F::ZERO), F::ZERO);
        assert!(safe_asin(F::nan()).is_nan());

        assert_eq!(safe_acos(F::ONE + tiny), F::ZERO);
        assert_eq!(safe_acos(-F::ONE - tiny), F::PI);
        assert_eq!(safe_acos(F::ZERO), F::FRAC_PI_2);
        assert!(safe_acos(F::nan()).is_nan());
    }

    #[test]
    fn safe_functions_clamp_rounding_and_propagate_nan_f32() {
        check::<f32>();
    }

    #[test]
    fn safe_functions_clamp_rounding_and_propagate_nan_f64() {
        check::<f64>();
    }
}
