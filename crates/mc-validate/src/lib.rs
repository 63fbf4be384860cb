//! Statistical tests for Monte Carlo samplers: the harness behind `cargo xtask validate`, for
//! your own samplers too.
//!
//! Anything that implements [`Sampler`] (canonical uniforms in, a real, an index, a point of the
//! plane or a direction out, with its pdf) can be tested in one call:
//!
//! - [`ks_test`]: Kolmogorov–Smirnov of a 1D sampler against a cdf, with the exact finite-n
//!   p-value (Marsaglia, Tsang and Wang 2003);
//! - [`chi2_test`]: Pearson's χ² over the cells of a [`Domain`] (line, rectangle, disk, sphere,
//!   hemisphere, cone), the expected counts by adaptive quadrature of the sampler's own pdf;
//! - [`index_test`]: χ² of a discrete sampler's indices against given probabilities;
//! - [`mutant`]: wrappers that make a sampler slightly wrong (pdf scaled, sample perturbed, an
//!   index shifted), to prove that a test rejects what it should;
//! - [`Suite`]: many cases in parallel under Holm's correction, with second-level tests (the
//!   p-values of many seeds must be uniform), a table, and a CSV and an SVG per failure.
//!
//! Each returns an [`Outcome`] with the statistic, the p-value and the histogram. The uniforms
//! come from a PCG32 stream chosen by the seed, so every outcome is reproducible.
//!
//! Validating a lobe of your own, p(ω) = 3cos²θ/(2π), in a dozen lines:
//!
//! ```
//! use mc_validate::{Domain, Sampler, glam::DVec3, mutant::ScaledPdf};
//!
//! struct CosineSquaredLobe; // cos θ = (1 − u₀)^(1/3), φ = 2πu₁
//! impl Sampler<f64> for CosineSquaredLobe {
//!     type Uniform = [f64; 2];
//!     type Point = DVec3;
//!     fn sample(&self, u: [f64; 2]) -> DVec3 {
//!         let (z, phi) = ((1.0 - u[0]).cbrt(), std::f64::consts::TAU * u[1]);
//!         let r = (1.0 - z * z).max(0.0).sqrt();
//!         DVec3::new(r * phi.cos(), r * phi.sin(), z)
//!     }
//!     fn pdf(&self, w: DVec3) -> f64 {
//!         if w.z > 0.0 { 1.5 * w.z * w.z / std::f64::consts::PI } else { 0.0 }
//!     }
//!     fn invert(&self, w: DVec3) -> [f64; 2] {
//!         [1.0 - w.z.powi(3), w.y.atan2(w.x).rem_euclid(std::f64::consts::TAU) / std::f64::consts::TAU]
//!     }
//! }
//!
//! let domain = Domain::hemisphere(8, 8);
//! let outcome = mc_validate::chi2_test(&CosineSquaredLobe, &domain, 100_000, 1);
//! assert!(!outcome.rejects(1e-3), "p = {}", outcome.p_value);
//! // And the test has power: a pdf 3% too large is rejected.
//! let wrong = ScaledPdf::new(CosineSquaredLobe, 1.03);
//! assert!(mc_validate::chi2_test(&wrong, &domain, 400_000, 1).rejects(1e-6));
//! ```
//!
//! False alarms: a correct sampler is rejected at level α with probability α, whatever the
//! sample count; choose α for the number of tests you run (or use a [`Suite`], which applies
//! Holm's correction over all its rows at [`ALPHA`]).

#![forbid(unsafe_code)]

pub mod domain;
pub mod erased;
pub mod mutant;
#[cfg(feature = "plots")]
pub mod plot;
pub mod report;
pub mod rng;
pub mod stats;
pub mod suite;
pub mod typed;

pub use domain::{Domain, epsilon_of};
pub use erased::{DynSampler, ErasedSampler, Point};
pub use mc_core::{Float, Sampler, glam};
pub use suite::{ALPHA, Case, Check, Histogram, Report, Row, Suite};
pub use typed::{CanonicalUniform, Erased, Outcome, SamplePoint, chi2_test, index_test, ks_test};
