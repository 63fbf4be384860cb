//! The numeric layer shared by every montecarlo crate.
//!
//! - [`Float`]: one sealed trait, implemented for `f32` and `f64` only, whose math goes through
//!   num-traits with libm (so it works without `std`), with glam's vectors as associated types.
//! - Constants per precision: [`Float::ONE_MINUS_EPSILON`], π, 2π, 1/π, 1/(2π), 1/(4π).
//! - Exact canonical uniforms from random bits: [`Float::from_canonical_u32`],
//!   [`Float::from_canonical_u64`], always in `[0, 1)`.
//! - Safe math with a stated NaN policy: [`safe_sqrt`], [`safe_asin`], [`safe_acos`].
//! - Math kernels with verified error bounds, fast and vectorizable: [`kernels`].
//! - Distances in ulps for tests: [`ulp`].
//! - The interfaces the crates meet at: [`Sampler`] (uniforms → distribution, with pdf and
//!   inverse) and [`UniformSource`] (where the uniforms come from).
//! - What samplers share: [`Canonical`] and [`debug_assert_canonical!`] (debug builds check that
//!   every `sample` gets a uniform in `[0, 1)`), [`Precision`] and [`sampler_methods!`] (every
//!   sampler's methods callable without importing [`Sampler`], the precision inferred from the
//!   argument).
//!
//! ```
//! use mc_core::Float;
//! fn half_turn<F: Float>() -> F { F::TWO_PI * F::from_f64(0.5) }
//! assert_eq!(half_turn::<f32>(), core::f32::consts::PI);
//! assert!(f64::ONE_MINUS_EPSILON < 1.0);
//! ```
#![no_std]
#![forbid(unsafe_code)]

#[cfg(feature = "std")]
extern crate std;

mod canonical;
mod float;
pub mod kernels;
mod methods;
#[cfg(feature = "rand")]
pub mod rand_uniform;
mod safe;
mod sampler;
pub mod ulp;
mod vector;

pub use canonical::{Canonical, Precision};
pub use float::Float;
pub use safe::{safe_acos, safe_asin, safe_sqrt};
pub use sampler::{Sampler, SliceLengthMismatch, UniformSource};
pub use vector::{Vector2, Vector3};

/// Re-exported so that downstream crates name one glam version.
pub use glam;

mod sealed {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}
