//! Canonical uniforms drawn from any [`rand_core::Rng`] (feature `rand`): what the sampler crates'
//! `rand::distr::Distribution` impls feed their samplers.
//!
//! The uniform is exact: the top 24 bits of one `u32` for f32, the top 53 bits of one `u64` for
//! f64, times 2⁻²⁴ or 2⁻⁵³ ([`Float::from_canonical_u32`], [`Float::from_canonical_u64`]), so it
//! lies in `[0, 1)` and reaches [`Float::ONE_MINUS_EPSILON`].

use rand_core::Rng;

use crate::Float;

/// One canonical uniform in `[0, 1)` from `rng`.
///
/// ```
/// // A generator whose every bit is 1: the largest canonical uniform, 1 − ε/2, in each precision.
/// struct AllOnes;
/// impl rand_core::TryRng for AllOnes {
///     type Error = core::convert::Infallible;
///     fn try_next_u32(&mut self) -> Result<u32, Self::Error> { Ok(u32::MAX) }
///     fn try_next_u64(&mut self) -> Result<u64, Self::Error> { Ok(u64::MAX) }
///     fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Self::Error> { dst.fill(0xff); Ok(()) }
/// }
/// use mc_core::rand_uniform::canonical;
/// assert_eq!(canonical::<f32, _>(&mut AllOnes), 1.0 - f32::EPSILON / 2.0);
/// assert_eq!(canonical::<f64, _>(&mut AllOnes), 1.0 - f64::EPSILON / 2.0);
/// ```
#[inline]
pub fn canonical<F: Float, R: Rng + ?Sized>(rng: &mut R) -> F {
    if F::MANTISSA_DIGITS <= 32 {
        F::from_canonical_u32(rng.next_u32())
    } else {
        F::from_canonical_u64(rng.next_u64())
    }
}

/// Two canonical uniforms `[u₀, u₁]` from `rng`, `u₀` drawn first (the order every 2D sampler
/// consumes them in).
#[inline]
pub fn canonical_2d<F: Float, R: Rng + ?Sized>(rng: &mut R) -> [F; 2] {
    let u0 = canonical(rng);
    let u1 = canonical(rng);
    [u0, u1]
}
