use core::fmt::{Debug, Display, LowerExp};
use core::iter::Sum;
use core::ops::{AddAssign, DivAssign, MulAssign, SubAssign};

use crate::canonical::{Canonical, Precision};
use crate::kernels;
use crate::sealed::Sealed;
use crate::vector::{Vector2, Vector3};

/// A floating-point type montecarlo computes in: `f32` or `f64`, nothing else (sealed).
///
/// All of [`num_traits::Float`]'s math (`sqrt`, `ln_1p`, `exp_m1`, `sin_cos`, …) is available
/// and goes through libm, so it is identical with and without `std`.
///
/// Conversions: [`Float::into_f64`] is exact; [`Float::from_f64`] rounds to nearest.
pub trait Float:
    Sealed
    + num_traits::Float
    + Default
    + Debug
    + Display
    + LowerExp
    + Send
    + Sync
    + 'static
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
    + Sum
    + Canonical
    + Precision<Float = Self>
{
    /// glam's 2-vector of this precision: `Vec2` for f32, `DVec2` for f64.
    type Vec2: Vector2<Self> + Precision<Float = Self>;
    /// glam's 3-vector of this precision: `Vec3` for f32, `DVec3` for f64.
    type Vec3: Vector3<Self> + Precision<Float = Self>;

    /// The type's name, `"f32"` or `"f64"`.
    const NAME: &'static str;
    /// Significand precision in bits, the implicit bit included: 24 or 53.
    const MANTISSA_DIGITS: u32;
    /// The largest value below 1: 1 − 2⁻²⁴ (f32) or 1 − 2⁻⁵³ (f64).
    const ONE_MINUS_EPSILON: Self;
    /// 0.
    const ZERO: Self;
    /// 1/2.
    const HALF: Self;
    /// 1.
    const ONE: Self;
    /// 2.
    const TWO: Self;
    /// π.
    const PI: Self;
    /// 2π.
    const TWO_PI: Self;
    /// π/2.
    const FRAC_PI_2: Self;
    /// π/4.
    const FRAC_PI_4: Self;
    /// 1/π.
    const INV_PI: Self;
    /// 1/(2π).
    const INV_TWO_PI: Self;
    /// 1/(4π).
    const INV_FOUR_PI: Self;

    /// Rounds an f64 to the nearest value of this type (exact for f64).
    fn from_f64(x: f64) -> Self;
    /// Widens to f64; always exact.
    fn into_f64(self) -> f64;
    /// Widens an f32; always exact.
    fn from_f32(x: f32) -> Self;
    /// Converts an unsigned count, rounding to nearest.
    fn from_u64(n: u64) -> Self;

    /// A canonical uniform in `[0, 1)` from 32 random bits.
    ///
    /// f32: the top 24 bits × 2⁻²⁴. f64: all 32 bits × 2⁻³². Every result is exact, so the
    /// largest is `1 − 2⁻²⁴` (f32) or `1 − 2⁻³²` (f64), never 1.
    fn from_canonical_u32(bits: u32) -> Self;
    /// A canonical uniform in `[0, 1)` from 64 random bits: the top 24 (f32) or 53 (f64)
    /// bits × 2⁻²⁴ or 2⁻⁵³. Exact, so the largest is [`Float::ONE_MINUS_EPSILON`].
    fn from_canonical_u64(bits: u64) -> Self;
    /// A canonical uniform in `(0, 1]` from 64 random bits: (top bits + 1) × 2⁻ᵖ.
    /// The smallest value is 2⁻²⁴ (f32) or 2⁻⁵³ (f64); 1 is reached.
    fn from_canonical_u64_open(bits: u64) -> Self;

    /// The bits reinterpreted as a sign-magnitude integer mapped onto a monotone `i64` line,
    /// so that adjacent floats differ by 1 and `-0.0` and `+0.0` coincide.
    fn to_ordered_i64(self) -> i64;
    /// The next representable value towards +∞ (NaN stays NaN, +∞ stays +∞).
    fn next_up(self) -> Self;
    /// The next representable value towards −∞ (NaN stays NaN, −∞ stays −∞).
    fn next_down(self) -> Self;

    /// [`crate::kernels::ln_1p`] for this type.
    #[doc(hidden)]
    fn kernel_ln_1p(self) -> Self;
    /// [`crate::kernels::sign_bit_as_unit`] for this type.
    #[doc(hidden)]
    fn kernel_sign_bit_as_unit(self) -> Self;
    /// [`crate::kernels::sqrt`] for this type.
    #[doc(hidden)]
    fn kernel_sqrt(self) -> Self;
    /// [`crate::kernels::ln_1p_wide`] for this type.
    #[doc(hidden)]
    fn kernel_ln_1p_wide(self) -> f64;
    /// [`crate::kernels::ln`] for this type.
    #[doc(hidden)]
    fn kernel_ln(self) -> Self;
    /// [`crate::kernels::exp`] for this type.
    #[doc(hidden)]
    fn kernel_exp(self) -> Self;
    /// [`crate::kernels::exp_m1`] for this type.
    #[doc(hidden)]
    fn kernel_exp_m1(self) -> Self;
    /// [`crate::kernels::sin_cos_turns`] for this type.
    #[doc(hidden)]
    fn kernel_sin_cos_turns(self) -> (Self, Self);

    /// `min(self, ONE_MINUS_EPSILON)`: keeps a computed uniform strictly below 1.
    /// NaN propagates.
    #[inline]
    fn clamp_below_one(self) -> Self {
        if self > Self::ONE_MINUS_EPSILON {
            Self::ONE_MINUS_EPSILON
        } else {
            self
        }
    }
}

macro_rules! impl_float {
    ($t:ident, $bits:ty, $signed:ty, $vec2:ty, $vec3:ty, $digits:expr,
     $sign_bit:path, $sqrt:path, $ln_1p:path, $ln_1p_wide:path, $ln:path, $exp:path, $exp_m1:path, $sin_cos_turns:path) => {
        impl Float for $t {
            #[inline(always)]
            fn kernel_sign_bit_as_unit(self) -> Self {
                $sign_bit(self)
            }
            #[inline(always)]
            fn kernel_sqrt(self) -> Self {
                $sqrt(self)
            }
            #[inline(always)]
            fn kernel_ln_1p_wide(self) -> f64 {
                $ln_1p_wide(self)
            }
            #[inline(always)]
            fn kernel_ln_1p(self) -> Self {
                $ln_1p(self)
            }
            #[inline(always)]
            fn kernel_ln(self) -> Self {
                $ln(self)
            }
            #[inline(always)]
            fn kernel_exp(self) -> Self {
                $exp(self)
            }
            #[inline(always)]
            fn kernel_exp_m1(self) -> Self {
                $exp_m1(self)
            }
            #[inline(always)]
            fn kernel_sin_cos_turns(self) -> (Self, Self) {
                $sin_cos_turns(self)
            }

            type Vec2 = $vec2;
            type Vec3 = $vec3;

            const NAME: &'static str = stringify!($t);
            const MANTISSA_DIGITS: u32 = $digits;
            const ONE_MINUS_EPSILON: Self = 1.0 - $t::EPSILON / 2.0;
            const ZERO: Self = 0.0;
            const HALF: Self = 0.5;
            const ONE: Self = 1.0;
            const TWO: Self = 2.0;
            const PI: Self = core::$t::consts::PI;
            const TWO_PI: Self = core::$t::consts::TAU;
            const FRAC_PI_2: Self = core::$t::consts::FRAC_PI_2;
            const FRAC_PI_4: Self = core::$t::consts::FRAC_PI_4;
            const INV_PI: Self = core::$t::consts::FRAC_1_PI;
            // Rounded from the exact values, not computed as (1/π)/2, which is also exact here
            // because halving a binary float only changes the exponent.
            const INV_TWO_PI: Self = core::$t::consts::FRAC_1_PI / 2.0;
            const INV_FOUR_PI: Self = core::$t::consts::FRAC_1_PI / 4.0;

            #[inline(always)]
            fn from_f64(x: f64) -> Self {
                x as $t
            }
            #[inline(always)]
            fn into_f64(self) -> f64 {
                self as f64
            }
            #[inline(always)]
            fn from_f32(x: f32) -> Self {
                x as $t
            }
            #[inline(always)]
            fn from_u64(n: u64) -> Self {
                n as $t
            }

            #[inline(always)]
            fn from_canonical_u32(bits: u32) -> Self {
                if $digits <= 32 {
                    (bits >> (32 - $digits.min(32))) as $t * (1.0 / (1u64 << $digits.min(32)) as $t)
                } else {
                    bits as $t * (1.0 / (1u64 << 32) as $t)
                }
            }
            #[inline(always)]
            fn from_canonical_u64(bits: u64) -> Self {
                (bits >> (64 - $digits)) as $t * (1.0 / (1u64 << $digits) as $t)
            }
            #[inline(always)]
            fn from_canonical_u64_open(bits: u64) -> Self {
                ((bits >> (64 - $digits)) + 1) as $t * (1.0 / (1u64 << $digits) as $t)
            }

            #[inline]
            fn to_ordered_i64(self) -> i64 {
                let bits = self.to_bits() as $signed;
                let magnitude = (bits & <$signed>::MAX) as i64;
                if bits < 0 { -magnitude } else { magnitude }
            }
            #[inline]
            fn next_up(self) -> Self {
                $t::next_up(self)
            }
            #[inline]
            fn next_down(self) -> Self {
                $t::next_down(self)
            }
        }
    };
}

impl_float!(
    f32,
    u32,
    i32,
    glam::Vec2,
    glam::Vec3,
    24,
    kernels::sign_bit_as_unit_f32,
    kernels::sqrt_f32,
    kernels::ln_1p_f32,
    kernels::ln_1p_wide_f32,
    kernels::ln_f32,
    kernels::exp_f32,
    kernels::exp_m1_f32,
    kernels::sin_cos_turns_f32
);
impl_float!(
    f64,
    u64,
    i64,
    glam::DVec2,
    glam::DVec3,
    53,
    kernels::sign_bit_as_unit_f64,
    kernels::sqrt_f64,
    kernels::ln_1p_f64,
    kernels::ln_1p_f64,
    kernels::ln_f64,
    kernels::exp_f64,
    kernels::exp_m1_f64,
    kernels::sin_cos_turns_f64
);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_minus_epsilon_is_the_largest_value_below_one() {
        assert_eq!(f32::ONE_MINUS_EPSILON.to_bits(), 0x3f7f_ffff);
        assert_eq!(f64::ONE_MINUS_EPSILON.to_bits(), 0x3fef_ffff_ffff_ffff);
        assert_eq!(f32::ONE_MINUS_EPSILON, 1.0 - 2f32.powi(-24));
        assert_eq!(f64::ONE_MINUS_EPSILON, 1.0 - 2f64.powi(-53));
        assert_eq!(f32::ONE_MINUS_EPSILON.next_up(), 1.0);
        assert_eq!(f64::ONE_MINUS_EPSILON.next_up(), 1.0);
    }

    #[test]
    fn constants_are_correctly_rounded() {
        let pi = core::f64::consts::PI;
        assert_eq!(<f64 as Float>::INV_TWO_PI, 1.0 / (2.0 * pi));
        assert_eq!(<f64 as Float>::INV_FOUR_PI, 1.0 / (4.0 * pi));
        assert_eq!(<f32 as Float>::INV_TWO_PI, (1.0 / (2.0 * pi)) as f32);
        assert_eq!(<f32 as Float>::INV_FOUR_PI, (1.0 / (4.0 * pi)) as f32);
        assert_eq!(<f32 as Float>::TWO_PI, (2.0 * pi) as f32);
        assert_eq!(<f32 as Float>::INV_PI, (1.0 / pi) as f32);
    }

    #[test]
    fn canonical_from_bits_is_below_one_at_the_top() {
        assert_eq!(f32::from_canonical_u32(u32::MAX), f32::ONE_MINUS_EPSILON);
        assert_eq!(f32::from_canonical_u64(u64::MAX), f32::ONE_MINUS_EPSILON);
        assert_eq!(f64::from_canonical_u64(u64::MAX), f64::ONE_MINUS_EPSILON);
        assert_eq!(f64::from_canonical_u32(u32::MAX), 1.0 - 2f64.powi(-32));
        assert_eq!(f32::from_canonical_u32(0), 0.0);
        assert_eq!(f64::from_canonical_u64(0), 0.0);
        assert_eq!(f32::from_canonical_u64_open(u64::MAX), 1.0);
        assert_eq!(f64::from_canonical_u64_open(u64::MAX), 1.0);
        assert_eq!(f32::from_canonical_u64_open(0), 2f32.powi(-24));
        assert_eq!(f64::from_canonical_u64_open(0), 2f64.powi(-53));
    }

    #[test]
    fn canonical_from_bits_is_exact_and_monotone_over_the_f32_lattice() {
        // Every top-24-bit value maps to k·2⁻²⁴ exactly.
        for k in (0u32..1 << 24).step_by(4093) {
            let bits = (k << 8) | 0xff;
            assert_eq!(
                f32::from_canonical_u32(bits) as f64,
                k as f64 / (1u64 << 24) as f64
            );
        }
    }

    #[test]
    fn ordered_bits_are_monotone_and_merge_signed_zeros() {
        assert_eq!(0.0f32.to_ordered_i64(), (-0.0f32).to_ordered_i64());
        assert_eq!(
            1.0f64.next_up().to_ordered_i64() - 1.0f64.to_ordered_i64(),
            1
        );
        assert_eq!(
            f32::MIN_POSITIVE.to_ordered_i64() + (-f32::MIN_POSITIVE).to_ordered_i64(),
            0
        );
        assert!((-1.0f64).to_ordered_i64() < (-0.5f64).to_ordered_i64());
    }

    #[test]
    fn conversions_round_trip() {
        assert_eq!(f32::from_f64(0.1f32 as f64), 0.1f32);
        assert_eq!(0.1f32.into_f64(), 0.1f32 as f64);
        assert_eq!(f64::from_f32(0.25), 0.25);
        assert_eq!(f32::from_u64(16_777_217), 16_777_216.0);
        assert_eq!(f32::HALF.clamp_below_one(), 0.5);
        assert_eq!(f32::ONE.clamp_below_one(), f32::ONE_MINUS_EPSILON);
        assert!(f64::NAN.clamp_below_one().is_nan());
    }
}
