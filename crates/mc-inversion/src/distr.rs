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
use crate::{Bilinear, Exponential, Linear, PowerLaw, Tent, TruncatedExponential};
#[cfg(feature = "alloc")]
use crate::{BilinearSlice, IrregularPiecewiseLinear1D, PiecewiseBilinear2D};
use crate::{LogNormal, Logistic, Normal, StandardNormal, TrimmedLogistic};

/// The canonical uniforms these impls draw, from mc-core (one definition for every sampler crate).
pub use mc_core::rand_uniform::{canonical, canonical_2d};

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

continuous!(Exponential, TruncatedExponential, PowerLaw, Linear, Tent);
continuous!(Normal, LogNormal, Logistic, TrimmedLogistic);

impl<F: Float> Distribution<F> for StandardNormal {
    #[inline]
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> F {
        Sampler::<F>::sample(self, canonical(rng))
    }
}

#[cfg(feature = "alloc")]
continuous!(
    PiecewiseConstant1D,
    PiecewiseLinear1D,
    IrregularPiecewiseLinear1D
);

macro_rules! planar {
    ($($t:ident),*) => {$(
        impl<F: Float> Distribution<F::Vec2> for $t<F> {
            #[inline]
            fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> F::Vec2 {
                Sampler::sample(self, canonical_2d(rng))
            }
        }
    )*};
}

planar!(Bilinear);
#[cfg(feature = "alloc")]
planar!(PiecewiseConstant2D, PiecewiseBilinear2D);

/// A slice of a [`ConditionalBilinear2D`](crate::ConditionalBilinear2D) at one parameter
/// vector.
#[cfg(feature = "alloc")]
impl<F: Float, const P: usize> Distribution<F::Vec2> for BilinearSlice<'_, F, P> {
    #[inline]
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> F::Vec2 {
        Sampler::sample(self, canonical_2d(rng))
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
