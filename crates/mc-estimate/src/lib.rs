//! Monte Carlo estimators with error bars you can trust.
//!
//! F_N = 1/N Σ f(Xᵢ)/p(Xᵢ), for every piece of a renderer's integrals:
//!
//! | estimator | what it computes |
//! |---|---|
//! | [`UniformInterval`] | (b − a)/N Σ f(Xᵢ) on [a, b] |
//! | [`UniformBox`] | V/N Σ f(Xᵢ) on an N-dimensional box |
//! | [`ImportanceSampled`] | 1/N Σ f(Xᵢ)/p(Xᵢ) with any [`mc_core::Sampler`] |
//! | [`DirectLighting`] | E = ∫_H L cos θ dω: uniform, cosine, any [`Light`], light + cosine MIS |
//! | [`MultiSampleMis`], [`OneSampleMis`] | MIS over any number of strategies (Veach 1997, §9) |
//! | [`SphereLight`], [`DiskLight`], [`RectangleLight`], [`TriangleLight`], `EnvironmentLight` | lights: sample, pdf (solid angle), radiance, invert |
//! | [`StratifiedInterval`], [`Antithetic`], [`ControlVariate`] | variance reduction |
//! | [`replicated`] | randomized QMC: R scrambles, a t-interval over replicates |
//! | `replicated_with_means`, `bootstrap_t_interval` | RQMC on heavy tails: the bootstrap-t interval over 128 replicates |
//! | [`run_until`], `run_replicated_until` | adaptive stopping on a half-width target |
//! | `parallel` (feature) | rayon, bit-identical for any thread count |
//!
//! Every estimator is generic over `F: Float` (f32/f64) and over the [`mc_core::UniformSource`]
//! (a PCG32 stream or a QMC point set). Terms are accumulated in f64 by [`Accumulator`]
//! (Welford/Chan); the result is an [`Estimate`] with value, variance of the mean and
//! confidence intervals (Student-t for few degrees of freedom, normal beyond 10⁴).
//!
//! The seed notes' three examples:
//!
//! ```
//! use mc_estimate::{DirectLighting, Estimator, LightingStrategy, UniformBox, UniformInterval};
//! use mc_rng::Pcg32;
//! let mut rng = Pcg32::new(2026, 12);
//!
//! // The basic estimator: ∫₀^π sin x dx = 2.
//! let estimate = UniformInterval::new(0.0, core::f64::consts::PI, f64::sin).unwrap()
//!     .estimate(&mut rng, 100_000);
//! assert!((estimate.value - 2.0).abs() <= 5.0 * estimate.standard_error());
//!
//! // The N-d box: ∫_[0,1]⁴ x₀x₁x₂x₃ = 1/16.
//! let estimate = UniformBox::new([0.0f64; 4], [1.0; 4], |p: &[f64; 4]| p.iter().product())
//!     .unwrap().estimate(&mut rng, 100_000);
//! assert!((estimate.value - 0.0625).abs() <= 5.0 * estimate.standard_error());
//!
//! // Direct lighting under a uniform sky of radiance 1, by 2π/N Σ L cos θ: E = π.
//! let estimate = DirectLighting::new(LightingStrategy::UniformHemisphere, |_w: glam::DVec3| 1.0)
//!     .estimate(&mut rng, 100_000);
//! assert!((estimate.value - core::f64::consts::PI).abs() <= 5.0 * estimate.standard_error());
//! ```
#![no_std]
#![forbid(unsafe_code)]

#[cfg(feature = "alloc")]
extern crate alloc;
#[cfg(feature = "std")]
extern crate std;

mod accumulator;
mod adaptive;
#[cfg(feature = "alloc")]
mod bootstrap;
mod error;
mod estimate;
mod estimator;
#[cfg(feature = "serde")]
mod exact_float;
mod lighting;
mod lights;
#[cfg(feature = "parallel")]
pub mod parallel;
mod replicated;
mod special;
mod uniform;
mod variance_reduction;

pub use accumulator::{Accumulator, CovarianceAccumulator, NonFinitePolicy};
#[cfg(feature = "alloc")]
pub use adaptive::run_replicated_until;
pub use adaptive::{AdaptiveEstimate, StoppingRule, run_until};
#[cfg(feature = "alloc")]
pub use bootstrap::{BOOTSTRAP_RESAMPLES, bootstrap_t_interval};
pub use error::EstimateError;
pub use estimate::{ConfidenceInterval, Estimate};
pub use estimator::{Estimator, ImportanceSampled, UniformBox, UniformInterval};
pub use lighting::{
    DirectLighting, LightingStrategy, MisHeuristic, MultiSampleMis, OneSampleMis, SamplingStrategy,
    balance_heuristic, balance_heuristic_n, power_heuristic, power_heuristic_n,
};
#[cfg(feature = "alloc")]
pub use lights::EnvironmentLight;
pub use lights::{
    DiskLight, Light, LightSample, PolygonSampling, RectangleLight, SphereLight, TriangleLight,
};
#[cfg(feature = "alloc")]
pub use replicated::{ReplicateMeans, replicated_with_means};
pub use replicated::{
    ReplicatedEstimate, replicated, replicated_with, replicated_with_diagnostics,
};
pub use special::{normal_quantile, student_t_quantile};
pub use uniform::CanonicalUniform;
pub use variance_reduction::{Antithetic, ControlVariate, StratifiedInterval, jitter};
