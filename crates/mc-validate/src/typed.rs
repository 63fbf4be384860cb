//! One-call tests of any [`Sampler`]: [`ks_test`], [`chi2_test`] and [`index_test`], each
//! returning an [`Outcome`].
//!
//! The uniforms come from an `mc_rng::Pcg32` stream chosen by `seed`, so an outcome is a pure
//! function of the sampler, the test, the sample count and the seed.

use crate::domain::Domain;
use crate::erased::{ErasedSampler, Point};
use crate::suite::{Check, Histogram, run_once};
use mc_core::glam::{DVec2, DVec3, Vec2, Vec3};
use mc_core::{Float, Sampler};
use std::sync::Arc;

/// The canonical uniform a sampler takes, built from a slice of `F`: `F` itself or `[F; N]`.
pub trait CanonicalUniform<F: Float>: Copy {
    /// How many uniforms one sample takes.
    const COUNT: usize;
    /// From the first [`CanonicalUniform::COUNT`] values of `u`.
    fn from_slice(u: &[F]) -> Self;
}

/// What a sampler draws, seen as a [`Point`]: a real, an index, a point of the plane or a
/// direction (glam's `Vec2`/`DVec2`, `Vec3`/`DVec3`).
pub trait SamplePoint<F: Float>: Copy {
    /// As a [`Point`].
    fn to_point(self) -> Point<F>;
    /// Back from a [`Point`] of the same shape (`None` for another shape).
    fn from_point(point: &Point<F>) -> Option<Self>;
}

macro_rules! precision_impls {
    ($f:ty, $vec2:ty, $vec3:ty) => {
        impl CanonicalUniform<$f> for $f {
            const COUNT: usize = 1;
            fn from_slice(u: &[$f]) -> Self {
                u[0]
            }
        }
        impl<const N: usize> CanonicalUniform<$f> for [$f; N] {
            const COUNT: usize = N;
            fn from_slice(u: &[$f]) -> Self {
                core::array::from_fn(|i| u[i])
            }
        }
        impl SamplePoint<$f> for $f {
            fn to_point(self) -> Point<$f> {
                Point::Scalar(self)
            }
            fn from_point(point: &Point<$f>) -> Option<Self> {
                match *point {
                    Point::Scalar(x) => Some(x),
                    _ => None,
                }
            }
        }
        impl SamplePoint<$f> for usize {
            fn to_point(self) -> Point<$f> {
                Point::Index(self)
            }
            fn from_point(point: &Point<$f>) -> Option<Self> {
                match *point {
                    Point::Index(i) => Some(i),
                    _ => None,
                }
            }
        }
        impl SamplePoint<$f> for $vec2 {
            fn to_point(self) -> Point<$f> {
                Point::Planar(self.x, self.y)
            }
            fn from_point(point: &Point<$f>) -> Option<Self> {
                match *point {
                    Point::Planar(x, y) => Some(<$vec2>::new(x, y)),
                    _ => None,
                }
            }
        }
        impl SamplePoint<$f> for $vec3 {
            fn to_point(self) -> Point<$f> {
                Point::Direction(self.x, self.y, self.z)
            }
            fn from_point(point: &Point<$f>) -> Option<Self> {
                match *point {
                    Point::Direction(x, y, z) => Some(<$vec3>::new(x, y, z)),
                    _ => None,
                }
            }
        }
    };
}
precision_impls!(f32, Vec2, Vec3);
precision_impls!(f64, DVec2, DVec3);

/// A borrowed [`Sampler`] seen as an [`ErasedSampler`].
pub struct Erased<'a, S>(pub &'a S);

impl<F, S> ErasedSampler<F> for Erased<'_, S>
where
    F: Float,
    S: Sampler<F>,
    S::Uniform: CanonicalUniform<F>,
    S::Point: SamplePoint<F>,
{
    fn uniforms(&self) -> usize {
        <S::Uniform as CanonicalUniform<F>>::COUNT
    }
    fn sample(&self, u: &[F]) -> Point<F> {
        self.0.sample(S::Uniform::from_slice(u)).to_point()
    }
    fn pdf(&self, x: Point<F>) -> F {
        S::Point::from_point(&x).map_or(F::ZERO, |x| self.0.pdf(x))
    }
}

/// The result of one test: its statistic, p-value and histogram.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// The test's statistic: KS's D, or Pearson's χ².
    pub statistic: f64,
    /// The probability, under the null hypothesis (the sampler draws from the stated
    /// distribution), of a statistic at least this large.
    pub p_value: f64,
    /// Samples drawn.
    pub samples: usize,
    /// Observed and expected counts per cell (for KS, 50 equal cells of the cdf's value; for
    /// χ², the domain's cells and a last "outside" cell that should stay empty).
    pub histogram: Histogram,
}

impl Outcome {
    /// Whether the test rejects at false-alarm rate `alpha`: `p ≤ alpha`. A NaN p-value rejects.
    pub fn rejects(&self, alpha: f64) -> bool {
        !(self.p_value > alpha)
    }
}

fn stream(seed: u64, test: &str) -> mc_rng::Pcg32 {
    crate::rng::stream_for(seed, test)
}

/// Kolmogorov–Smirnov test of a 1D sampler against `cdf` (the sampler's own `cdf`, or better an
/// independent one), with the exact finite-n p-value.
///
/// ```
/// use mc_inversion::Exponential;
/// let exponential = Exponential::<f64>::new(2.0)?;
/// let outcome = mc_validate::ks_test(&exponential, |x| 1.0 - (-2.0 * x).exp(), 10_000, 1);
/// assert!(!outcome.rejects(1e-3), "p = {}", outcome.p_value);
/// # Ok::<(), mc_inversion::InversionError>(())
/// ```
pub fn ks_test<F, S>(
    sampler: &S,
    cdf: impl Fn(F) -> f64 + Send + Sync + 'static,
    samples: usize,
    seed: u64,
) -> Outcome
where
    F: Float + CanonicalUniform<F> + SamplePoint<F>,
    S: Sampler<F, Uniform = F, Point = F>,
{
    let check = Check::Ks {
        label: String::new(),
        cdf: Arc::new(cdf),
    };
    run(&Erased(sampler), &check, samples, seed, "ks")
}

/// Pearson's χ² test of a sampler of points or directions over the cells of `domain`, the
/// expected counts from adaptive quadrature of the sampler's own pdf over each cell. Samples
/// outside the domain (or not finite) fall into a last cell whose expected count is 0, and
/// reject at once.
///
/// ```
/// use mc_hemisphere::CosineHemisphere;
/// use mc_validate::Domain;
/// let outcome = mc_validate::chi2_test::<f64, _>(&CosineHemisphere, &Domain::hemisphere(8, 8), 100_000, 1);
/// assert!(!outcome.rejects(1e-3), "p = {}", outcome.p_value);
/// ```
pub fn chi2_test<F, S>(sampler: &S, domain: &Domain, samples: usize, seed: u64) -> Outcome
where
    F: Float,
    S: Sampler<F>,
    S::Uniform: CanonicalUniform<F>,
    S::Point: SamplePoint<F>,
{
    run(
        &Erased(sampler),
        &Check::Grid(domain.clone()),
        samples,
        seed,
        "chi2",
    )
}

/// χ² test of a discrete sampler's indices against `probabilities` (which should sum to 1);
/// an index beyond them falls into a last cell of expected count 0.
///
/// ```
/// use mc_inversion::AliasTable;
/// let table = AliasTable::<f64>::new(&[1.0, 2.0, 3.0, 4.0])?;
/// let outcome = mc_validate::index_test(&table, &[0.1, 0.2, 0.3, 0.4], 100_000, 1);
/// assert!(!outcome.rejects(1e-3), "p = {}", outcome.p_value);
/// # Ok::<(), mc_inversion::InversionError>(())
/// ```
pub fn index_test<F, S>(sampler: &S, probabilities: &[f64], samples: usize, seed: u64) -> Outcome
where
    F: Float,
    S: Sampler<F, Point = usize>,
    S::Uniform: CanonicalUniform<F>,
    usize: SamplePoint<F>,
{
    let check = Check::Indices {
        label: String::new(),
        probabilities: probabilities.to_vec(),
    };
    run(&Erased(sampler), &check, samples, seed, "indices")
}

fn run<F: Float>(
    sampler: &dyn ErasedSampler<F>,
    check: &Check<F>,
    samples: usize,
    seed: u64,
    test: &str,
) -> Outcome {
    let prepared = match check {
        Check::Grid(domain) => domain.cell_probabilities(sampler),
        _ => Vec::new(),
    };
    let mut rng = stream(seed, test);
    let (statistic, p_value, histogram) = run_once(sampler, check, &prepared, samples, &mut rng);
    Outcome {
        statistic,
        p_value,
        samples,
        histogram,
    }
}

impl<F: Float> crate::erased::DynSampler<F> {
    /// Any [`Sampler`] whose uniform is `F` or `[F; N]` and whose point is a real, an index,
    /// a point of the plane or a direction, owned and shareable across threads.
    pub fn of<S>(sampler: S) -> Self
    where
        F: 'static,
        S: Sampler<F> + Send + Sync + 'static,
        S::Uniform: CanonicalUniform<F>,
        S::Point: SamplePoint<F>,
    {
        let sampler = Arc::new(sampler);
        let for_pdf = sampler.clone();
        Self::new(
            <S::Uniform as CanonicalUniform<F>>::COUNT,
            move |u| sampler.sample(S::Uniform::from_slice(u)).to_point(),
            move |x| S::Point::from_point(&x).map_or(F::ZERO, |x| for_pdf.pdf(x)),
        )
    }
}
