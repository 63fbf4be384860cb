//! `rand::distr::Distribution` for every sampler (feature `rand`).
//!
//! The canonical uniform is drawn exactly: for f32 the top 24 bits of a `u32`, for f64 the
//! top 53 bits of a `u64`, times 2⁻²⁴ or 2⁻⁵³ ([`Float::from_canonical_u32`],
//! [`Float::from_canonical_u64`]), so it is in `[0, 1)` and `F::ONE_MINUS_EPSILON` is reached.

use mc_core::{Float, Sampler};
use rand::Rng;
use rand::distr::Distribution;

#[cfg(feature = "alloc")]
use crate::{AliasTable, PiecewiseConstant1D, PiecewiseConstant2D, PiecewiseLinear1D};
use crate::{Exponential, Linear, Tent, TruncatedExponential};
use crate::{LogNormal, Logistic, Normal, StandardNormal, TrimmedLogistic};

/// One canonical uniform in `[0, 1)` from `rng`.
#[inline]
pub fn canonical<F: Float, R: Rng + ?Sized>(rng: &mut R) -> F {
    if F::MANTISSA_DIGITS <= 32 {
        F::from_canonical_u32(rng.next_u32())
    } else {
        F::from_canonical_u64(rng.next_u64())
    }
}

macro_rules! continuous {
    ($($t:ident),*) => {$(
        impl<F: Float> Distribution<F> for $t<F> {
            #[inline]
            fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> F {
                Sampler::sample(self, canonical(rng))
            }
        }
    )*};
}

continuous!(Exponential, TruncatedExponential, Linear, Tent);
continuous!(Normal, LogNormal, Logistic, TrimmedLogistic);

impl<F: Float> Distribution<F> for StandardNormal {
    #[inline]
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> F {
        Sampler::<F>::sample(self, canonical(rng))
    }
}

#[cfg(feature = "alloc")]
continuous!(PiecewiseConstant1D, PiecewiseLinear1D);

#[cfg(feature = "alloc")]
impl<F: Float> Distribution<F::Vec2> for PiecewiseConstant2D<F> {
    #[inline]
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> F::Vec2 {
        let u = [canonical(rng), canonical(rng)];
        Sampler::sample(self, u)
    }
}

/// Draws an index.
#[cfg(feature = "alloc")]
impl<F: Float> Distribution<usize> for AliasTable<F> {
    /// The index-only path of [`Sampler::sample`](mc_core::Sampler::sample).
    #[inline]
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> usize {
        mc_core::Sampler::sample(self, canonical::<F, R>(rng))
    }
}
