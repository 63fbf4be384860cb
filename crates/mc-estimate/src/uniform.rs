//! Drawing canonical uniforms of any arity from a [`UniformSource`].

use mc_core::{Float, UniformSource};

/// A canonical uniform that a [`UniformSource`] can supply: `F`, `[F; 2]` or `[F; 3]`.
/// This is what lets one estimator drive any [`mc_core::Sampler`].
pub trait CanonicalUniform<F: Float>: Copy {
    /// Draws the next dimensions of the current sample.
    fn draw<S: UniformSource<F> + ?Sized>(source: &mut S) -> Self;
}

impl<F: Float> CanonicalUniform<F> for F {
    #[inline]
    fn draw<S: UniformSource<F> + ?Sized>(source: &mut S) -> Self {
        source.next_1d()
    }
}

impl<F: Float> CanonicalUniform<F> for [F; 2] {
    #[inline]
    fn draw<S: UniformSource<F> + ?Sized>(source: &mut S) -> Self {
        source.next_2d()
    }
}

impl<F: Float> CanonicalUniform<F> for [F; 3] {
    #[inline]
    fn draw<S: UniformSource<F> + ?Sized>(source: &mut S) -> Self {
        let mut point = [F::ZERO; 3];
        source.next_point(&mut point);
        point
    }
}
