//! The two interfaces every montecarlo crate meets at.
//!
//! - [`Sampler`]: a warp from canonical uniforms to a distribution, with its density and its
//!   inverse. mc-inversion's and mc-hemisphere's samplers implement it, and mc-estimate's
//!   importance-sampled estimators take any of them.
//! - [`UniformSource`]: where canonical uniforms come from: a PCG32 stream, an Owen-scrambled
//!   Sobol sequence, a GPU hash. Estimators are generic over it.

use crate::Float;

/// A map from canonical uniforms `u ∈ [0,1)^k` to a distribution, with the density it draws
/// from and its inverse. Knows nothing of random number generators.
///
/// Contract, tested for every implementation:
/// - `sample(u)` is finite and inside the support for every `u` in `[0,1)^k`, the edges
///   `0` and [`Float::ONE_MINUS_EPSILON`] included;
/// - `pdf(x)` is the density `sample` draws from, with respect to the measure the
///   implementation documents (length, area, solid angle or counting), and 0 outside the
///   support;
/// - `invert(sample(u)) ≈ u`, within a bound each implementation states.
pub trait Sampler<F: Float> {
    /// The canonical uniform input: `F` for one dimension, `[F; 2]` for two.
    type Uniform: Copy;
    /// The sampled value: `F`, `F::Vec2`, `F::Vec3` or an index.
    type Point: Copy;

    /// Maps a canonical uniform to a sample.
    fn sample(&self, u: Self::Uniform) -> Self::Point;
    /// The density of `x` under the distribution `sample` draws from; 0 outside the support.
    fn pdf(&self, x: Self::Point) -> F;
    /// The uniform that `sample` maps to `x`: the inverse of [`Sampler::sample`].
    fn invert(&self, x: Self::Point) -> Self::Uniform;

    /// The sample together with its density. The default calls `sample` then `pdf`;
    /// implementations override it where the density falls out of the sampling for free.
    #[inline]
    fn sample_with_pdf(&self, u: Self::Uniform) -> (Self::Point, F) {
        let x = self.sample(u);
        (x, self.pdf(x))
    }

    /// The batch form of [`Sampler::sample`]: `out[i] = sample(uniforms[i])` for every `i`.
    ///
    /// The default is that loop; samplers override it where the batch is faster (a loop the
    /// compiler vectorizes, tables hoisted out). Every override returns the same values as the
    /// scalar path, bit for bit.
    ///
    /// # Errors
    /// [`SliceLengthMismatch`] if the two slices differ in length; `out` is then untouched.
    #[inline]
    fn sample_slice(
        &self,
        uniforms: &[Self::Uniform],
        out: &mut [Self::Point],
    ) -> Result<(), SliceLengthMismatch> {
        SliceLengthMismatch::check(uniforms.len(), out.len())?;
        for (x, &u) in out.iter_mut().zip(uniforms) {
            *x = self.sample(u);
        }
        Ok(())
    }
}

/// A batch call ([`Sampler::sample_slice`]) was given an output slice whose length differs from
/// the input's. Valid: `outputs == inputs`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub struct SliceLengthMismatch {
    /// The length of the input slice (uniforms).
    pub inputs: usize,
    /// The length of the output slice.
    pub outputs: usize,
}

impl SliceLengthMismatch {
    /// `Ok` when `inputs == outputs`, else the error carrying both lengths.
    #[inline]
    pub fn check(inputs: usize, outputs: usize) -> Result<(), Self> {
        if inputs == outputs {
            Ok(())
        } else {
            Err(Self { inputs, outputs })
        }
    }
}

impl core::fmt::Display for SliceLengthMismatch {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "the output slice has {} elements but the input has {}: they must be equal",
            self.outputs, self.inputs
        )
    }
}

impl core::error::Error for SliceLengthMismatch {}

/// A source of canonical uniforms in `[0, 1)`, consumed one sample (one path, one estimate
/// term) at a time. Dimensions restart at 0 on each [`UniformSource::start_sample`].
pub trait UniformSource<F: Float> {
    /// Begins sample `index`; the next call to `next_1d` returns its dimension 0.
    /// Sequential generators that have no notion of an index may ignore it.
    fn start_sample(&mut self, index: u64);
    /// The next dimension of the current sample, in `[0, 1)`.
    fn next_1d(&mut self) -> F;
    /// The next two dimensions of the current sample, in `[0, 1)²`.
    #[inline]
    fn next_2d(&mut self) -> [F; 2] {
        let x = self.next_1d();
        [x, self.next_1d()]
    }
    /// The next `point.len()` dimensions of the current sample, in `[0, 1)`: `point[k]` is
    /// what the k-th of that many [`UniformSource::next_1d`] calls returns, and the source
    /// ends where those calls leave it.
    ///
    /// The default is that loop; a source overrides it where a whole point is cheaper in one
    /// call (the per-call bookkeeping done once). Every override gives the loop's values, bit
    /// for bit.
    #[inline]
    fn next_point(&mut self, point: &mut [F]) {
        for x in point {
            *x = self.next_1d();
        }
    }
}

impl<F: Float, S: UniformSource<F> + ?Sized> UniformSource<F> for &mut S {
    #[inline]
    fn start_sample(&mut self, index: u64) {
        (**self).start_sample(index)
    }
    #[inline]
    fn next_1d(&mut self) -> F {
        (**self).next_1d()
    }
    #[inline]
    fn next_2d(&mut self) -> [F; 2] {
        (**self).next_2d()
    }
    #[inline]
    fn next_point(&mut self, point: &mut [F]) {
        (**self).next_point(point)
    }
}
