//! The estimator interface and the basic estimators of the seed notes.

use mc_core::{Float, Sampler, UniformSource};

use crate::uniform::CanonicalUniform;
use crate::{Accumulator, Estimate, EstimateError, NonFinitePolicy};

/// A Monte Carlo estimator: something that turns canonical uniforms into i.i.d. terms whose
/// mean estimates an integral. Each term is one call of [`UniformSource::start_sample`] with a
/// running index, then as many dimensions as the term needs.
pub trait Estimator<F: Float> {
    /// Adds the terms of samples `first_index .. first_index + count` to `into`.
    fn accumulate<S: UniformSource<F> + ?Sized>(
        &mut self,
        source: &mut S,
        first_index: u64,
        count: u64,
        into: &mut Accumulator,
    );

    /// The estimate from `samples` terms, with samples numbered from 0, under the default
    /// [`NonFinitePolicy::Reject`] (a NaN or ±∞ term makes it untrustworthy). For 0 samples,
    /// every estimator gives the same: value 0, variance +∞, not trustworthy.
    fn estimate<S: UniformSource<F> + ?Sized>(&mut self, source: &mut S, samples: u64) -> Estimate {
        self.estimate_with(source, samples, NonFinitePolicy::Reject)
    }

    /// The estimate from `samples` terms under the given [`NonFinitePolicy`].
    fn estimate_with<S: UniformSource<F> + ?Sized>(
        &mut self,
        source: &mut S,
        samples: u64,
        policy: NonFinitePolicy,
    ) -> Estimate {
        let mut accumulator = Accumulator::new();
        self.accumulate(source, 0, samples, &mut accumulator);
        accumulator.to_estimate_with(policy)
    }
}

/// Errors unless `lower ≤ upper`, both finite and their difference finite.
pub(crate) fn check_bounds<F: Float>(
    dimension: usize,
    lower: F,
    upper: F,
) -> Result<(), EstimateError> {
    if !(lower.is_finite() && upper.is_finite() && (upper - lower).is_finite()) {
        return Err(EstimateError::NonFiniteDomain {
            dimension,
            lower: lower.into_f64(),
            upper: upper.into_f64(),
        });
    }
    if lower > upper {
        return Err(EstimateError::InvertedDomain {
            dimension,
            lower: lower.into_f64(),
            upper: upper.into_f64(),
        });
    }
    Ok(())
}

/// V = Π (upperᵢ − lowerᵢ) in f64, after checking every dimension's bounds; errors for zero
/// dimensions and for a volume that overflows.
pub(crate) fn box_volume<F: Float, const D: usize>(
    lower: &[F; D],
    upper: &[F; D],
) -> Result<f64, EstimateError> {
    if D == 0 {
        return Err(EstimateError::ZeroCount { what: "dimensions" });
    }
    let mut volume = 1.0f64;
    for dimension in 0..D {
        check_bounds(dimension, lower[dimension], upper[dimension])?;
        volume *= (upper[dimension] - lower[dimension]).into_f64();
    }
    if !volume.is_finite() {
        return Err(EstimateError::VolumeOverflow { volume });
    }
    Ok(volume)
}

/// `lower + width·u`, kept inside `[lower, upper)` against rounding (or `lower` when the
/// interval is a point).
#[inline]
fn affine<F: Float>(lower: F, upper: F, width: F, u: F) -> F {
    let x = lower + width * u;
    if x >= upper && upper > lower {
        upper.next_down()
    } else {
        x
    }
}

/// The basic uniform estimator on [a, b]: F_N = (b − a)/N Σ f(Xᵢ), Xᵢ ~ U[a, b).
///
/// ```
/// use mc_estimate::{Estimator, UniformInterval};
/// use mc_rng::Pcg32;
/// // ∫₀² x² dx = 8/3.
/// let mut estimator = UniformInterval::new(0.0f64, 2.0, |x: f64| x * x).unwrap();
/// let estimate = estimator.estimate(&mut Pcg32::new(1, 2), 100_000);
/// assert!((estimate.value - 8.0 / 3.0).abs() <= 5.0 * estimate.standard_error());
/// ```
pub struct UniformInterval<F, I> {
    lower: F,
    upper: F,
    width: F,
    integrand: I,
}

impl<F: Float, I: FnMut(F) -> F> UniformInterval<F, I> {
    /// The estimator of ∫ₐᵇ f. Errors on NaN or infinite bounds (or an infinite width) and on
    /// a > b. A point interval a = b is allowed: its estimate is exactly 0 and f is never
    /// called.
    pub fn new(a: F, b: F, integrand: I) -> Result<Self, EstimateError> {
        check_bounds(0, a, b)?;
        Ok(Self {
            lower: a,
            upper: b,
            width: b - a,
            integrand,
        })
    }
}

impl<F: Float, I: FnMut(F) -> F> Estimator<F> for UniformInterval<F, I> {
    fn accumulate<S: UniformSource<F> + ?Sized>(
        &mut self,
        source: &mut S,
        first_index: u64,
        count: u64,
        into: &mut Accumulator,
    ) {
        let width = self.width.into_f64();
        for index in first_index..first_index + count {
            if width == 0.0 {
                into.push(0.0);
                continue;
            }
            source.start_sample(index);
            let x = affine(self.lower, self.upper, self.width, source.next_1d());
            into.push(width * (self.integrand)(x).into_f64());
        }
    }
}

/// The N-dimensional basic estimator on a box: F_N = V/N Σ f(Xᵢ), Xᵢ uniform in the box,
/// V = Π (bᵢ − aᵢ). The dimension is a const generic, so no allocation is needed.
///
/// ```
/// use mc_estimate::{Estimator, UniformBox};
/// use mc_rng::Pcg32;
/// // ∫ over [0,1]×[0,2]×[0,3] of (x + y + z) = 6·(0.5 + 1 + 1.5) = 18.
/// let mut estimator =
///     UniformBox::new([0.0f64; 3], [1.0, 2.0, 3.0], |p: &[f64; 3]| p[0] + p[1] + p[2]).unwrap();
/// let estimate = estimator.estimate(&mut Pcg32::new(3, 4), 100_000);
/// assert!((estimate.value - 18.0).abs() <= 5.0 * estimate.standard_error());
/// ```
pub struct UniformBox<F, I, const D: usize> {
    lower: [F; D],
    upper: [F; D],
    width: [F; D],
    volume: f64,
    integrand: I,
}

impl<F: Float, I: FnMut(&[F; D]) -> F, const D: usize> UniformBox<F, I, D> {
    /// The estimator of ∫ f over Π [lowerᵢ, upperᵢ]. Errors name the offending dimension.
    pub fn new(lower: [F; D], upper: [F; D], integrand: I) -> Result<Self, EstimateError> {
        let volume = box_volume(&lower, &upper)?;
        let width = core::array::from_fn(|i| upper[i] - lower[i]);
        Ok(Self {
            lower,
            upper,
            width,
            volume,
            integrand,
        })
    }

    /// V = Π (bᵢ − aᵢ), in f64.
    pub fn volume(&self) -> f64 {
        self.volume
    }
}

impl<F: Float, I: FnMut(&[F; D]) -> F, const D: usize> Estimator<F> for UniformBox<F, I, D> {
    fn accumulate<S: UniformSource<F> + ?Sized>(
        &mut self,
        source: &mut S,
        first_index: u64,
        count: u64,
        into: &mut Accumulator,
    ) {
        if self.volume == 0.0 {
            for _ in 0..count {
                into.push(0.0);
            }
            return;
        }
        let mut point = self.lower;
        for index in first_index..first_index + count {
            source.start_sample(index);
            source.next_point(&mut point);
            let bounds = self.lower.iter().zip(&self.upper).zip(&self.width);
            for (x, ((lower, upper), width)) in point.iter_mut().zip(bounds) {
                *x = affine(*lower, *upper, *width, *x);
            }
            into.push(self.volume * (self.integrand)(&point).into_f64());
        }
    }
}

/// The importance-sampled estimator F_N = 1/N Σ f(Xᵢ)/p(Xᵢ), Xᵢ drawn by any
/// [`Sampler`] (an mc-inversion distribution or an mc-hemisphere warp).
///
/// A sample with p(Xᵢ) = 0 contributes 0; if f(Xᵢ) ≠ 0 there, the sampler does not cover the
/// integrand's support, so the estimate is biased: [`ImportanceSampled::support_misses`]
/// counts those, and the caller decides.
///
/// ```
/// use mc_estimate::{Estimator, ImportanceSampled};
/// use mc_hemisphere::CosineHemisphere;
/// use mc_rng::Pcg32;
/// // ∫_H cos θ dω = π, sampled by cos θ/π: every term is exactly π.
/// let mut estimator = ImportanceSampled::new(CosineHemisphere, |w: glam::DVec3| w.z);
/// let estimate = estimator.estimate(&mut Pcg32::new(5, 6), 1000);
/// assert!((estimate.value - core::f64::consts::PI).abs() <= 1e-12);
/// assert!(estimate.standard_error() <= 1e-12);
/// ```
pub struct ImportanceSampled<S, I> {
    sampler: S,
    integrand: I,
    support_misses: u64,
}

impl<S, I> ImportanceSampled<S, I> {
    /// The estimator of ∫ f with samples from `sampler`.
    pub fn new(sampler: S, integrand: I) -> Self {
        Self {
            sampler,
            integrand,
            support_misses: 0,
        }
    }

    /// Samples so far where the density was 0 but the integrand was not: each is bias.
    pub fn support_misses(&self) -> u64 {
        self.support_misses
    }
}

impl<F, Smp, I> Estimator<F> for ImportanceSampled<Smp, I>
where
    F: Float,
    Smp: Sampler<F>,
    Smp::Uniform: CanonicalUniform<F>,
    I: FnMut(Smp::Point) -> F,
{
    fn accumulate<S: UniformSource<F> + ?Sized>(
        &mut self,
        source: &mut S,
        first_index: u64,
        count: u64,
        into: &mut Accumulator,
    ) {
        for index in first_index..first_index + count {
            source.start_sample(index);
            let (x, pdf) = self.sampler.sample_with_pdf(Smp::Uniform::draw(source));
            let value = (self.integrand)(x);
            if pdf > F::ZERO {
                into.push(value.into_f64() / pdf.into_f64());
            } else if pdf.is_nan() {
                // A NaN uniform (a strict QMC source out of range) or a broken sampler: a
                // non-finite term, for the policy to judge, never a silent 0.
                into.push(f64::NAN);
            } else {
                if value != F::ZERO {
                    self.support_misses += 1;
                }
                into.push(0.0);
            }
        }
    }
}
