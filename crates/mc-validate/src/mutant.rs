//! Deliberately wrong samplers that a test must reject: the proof that it has power.
//!
//! A test that passes a correct sampler says little until it also fails a nearly correct one.
//! Each wrapper here is a [`Sampler`] that differs from the one it wraps by a stated amount:
//! run the same test on it and check that it is rejected.
//!
//! ```
//! use mc_hemisphere::CosineHemisphere;
//! use mc_validate::{Domain, mutant::ScaledPdf};
//! let domain = Domain::hemisphere(8, 8);
//! let wrong = ScaledPdf::new(CosineHemisphere, 1.05);
//! let outcome = mc_validate::chi2_test::<f64, _>(&wrong, &domain, 200_000, 1);
//! assert!(outcome.rejects(1e-6), "p = {}", outcome.p_value);
//! ```

use mc_core::{Float, Sampler};

/// The same samples, the pdf multiplied by `factor`: the expected counts no longer match.
#[derive(Clone, Copy, Debug)]
pub struct ScaledPdf<S> {
    inner: S,
    factor: f64,
}

impl<S> ScaledPdf<S> {
    /// `inner` with its pdf multiplied by `factor`.
    pub fn new(inner: S, factor: f64) -> Self {
        Self { inner, factor }
    }
}

impl<F: Float, S: Sampler<F>> Sampler<F> for ScaledPdf<S> {
    type Uniform = S::Uniform;
    type Point = S::Point;
    fn sample(&self, u: S::Uniform) -> S::Point {
        self.inner.sample(u)
    }
    fn pdf(&self, x: S::Point) -> F {
        self.inner.pdf(x) * F::from_f64(self.factor)
    }
    fn invert(&self, x: S::Point) -> S::Uniform {
        self.inner.invert(x)
    }
}

/// The same pdf, the samples drawn from a perturbed first uniform u₀ → u₀^(1 + δ): a smooth
/// shift of mass towards small u₀ of relative size about δ.
#[derive(Clone, Copy, Debug)]
pub struct PerturbedSample<S> {
    inner: S,
    exponent: f64,
}

impl<S> PerturbedSample<S> {
    /// `inner` fed u₀^(1 + `delta`) in place of its first uniform.
    pub fn new(inner: S, delta: f64) -> Self {
        Self {
            inner,
            exponent: 1.0 + delta,
        }
    }
}

/// A canonical uniform whose first coordinate can be replaced.
pub trait FirstCoordinate<F>: Copy {
    /// The uniform with its first coordinate mapped by `f`.
    fn map_first(self, f: impl Fn(F) -> F) -> Self;
}

impl<F: Float> FirstCoordinate<F> for F {
    fn map_first(self, f: impl Fn(F) -> F) -> Self {
        f(self)
    }
}

impl<F: Float, const N: usize> FirstCoordinate<F> for [F; N] {
    fn map_first(mut self, f: impl Fn(F) -> F) -> Self {
        if N > 0 {
            self[0] = f(self[0]);
        }
        self
    }
}

impl<F: Float, S> Sampler<F> for PerturbedSample<S>
where
    S: Sampler<F>,
    S::Uniform: FirstCoordinate<F>,
{
    type Uniform = S::Uniform;
    type Point = S::Point;
    fn sample(&self, u: S::Uniform) -> S::Point {
        let exponent = self.exponent;
        self.inner
            .sample(u.map_first(|u0| F::from_f64(u0.into_f64().powf(exponent)).clamp_below_one()))
    }
    fn pdf(&self, x: S::Point) -> F {
        self.inner.pdf(x)
    }
    fn invert(&self, x: S::Point) -> S::Uniform {
        let exponent = self.exponent;
        self.inner
            .invert(x)
            .map_first(|u0| F::from_f64(u0.into_f64().powf(1.0 / exponent)).clamp_below_one())
    }
}

/// The same pmf, a `fraction` of the draws moved to the next index (mod `count`): the first
/// `1 − fraction` of u draws as the inner sampler does, the rest draws again and adds one.
#[derive(Clone, Copy, Debug)]
pub struct ShiftedIndex<S> {
    inner: S,
    count: usize,
    fraction: f64,
}

impl<S> ShiftedIndex<S> {
    /// `inner` (over indices `0..count`) with `fraction ∈ (0, 1)` of its draws shifted by one.
    pub fn new(inner: S, count: usize, fraction: f64) -> Self {
        Self {
            inner,
            count: count.max(1),
            fraction,
        }
    }
}

impl<F: Float, S: Sampler<F, Uniform = F, Point = usize>> Sampler<F> for ShiftedIndex<S> {
    type Uniform = F;
    type Point = usize;
    fn sample(&self, u: F) -> usize {
        let (u, keep) = (u.into_f64(), 1.0 - self.fraction);
        if u < keep {
            self.inner.sample(F::from_f64(u / keep).clamp_below_one())
        } else {
            let v = F::from_f64((u - keep) / self.fraction).clamp_below_one();
            (self.inner.sample(v) + 1) % self.count
        }
    }
    fn pdf(&self, x: usize) -> F {
        self.inner.pdf(x)
    }
    fn invert(&self, x: usize) -> F {
        self.inner.invert(x)
    }
}
