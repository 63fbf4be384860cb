//! Pseudo-random generators for montecarlo: [`Pcg32`] streams and exact uniform floats.
//!
//! - [`Pcg32`] is PCG-XSH-RR 64/32 (O'Neill 2014), bit-identical to the reference
//!   `pcg32_srandom_r` and to `rand_pcg::Pcg32`.
//! - [`Pcg32::advance`] jumps by any signed distance in O(log n); [`Pcg32::distance`] measures
//!   the steps between two generators on one stream.
//! - [`Pcg32::from_seed_and_index`] derives an independent, well-mixed generator per
//!   (seed, pixel / sample / task), so parallel and distributed runs reproduce bit for bit.
//! - Uniform floats take the top 24 (f32) or 53 (f64) bits × 2⁻²⁴ or 2⁻⁵³: exact, evenly
//!   spaced, and never 1.0. [`Pcg32::uniform_open`] is the (0, 1] variant.
//! - [`Pcg32::bounded_u32`] draws unbiased integers in `[0, n)` (Lemire's method).
//! - Calls that draw several outputs (`next_u64`, f64 uniforms, points, slices) compute the
//!   successive states from the current one in parallel: one multiply-add of serial
//!   dependency per call, and 4 independent chains for slices; the same values as stepping.
//! - [`Pcg32Lanes`] ([`Pcg32x4`]) serves `N` independent PCG32 streams in turn, for filling
//!   slices without any serial dependency between lanes; it is a different sequence from
//!   [`Pcg32`]'s.
//! - Both implement rand_core 0.10's `TryRng` (hence `Rng`) and `SeedableRng`, and
//!   [`mc_core::UniformSource`].
//!
//! ```
//! use mc_rng::Pcg32;
//! let mut rng = Pcg32::new(42, 54);
//! assert_eq!(rng.next_u32(), 0xa15c02b7);
//! let x: f32 = rng.uniform();
//! assert!((0.0..1.0).contains(&x));
//! ```
#![no_std]
#![forbid(unsafe_code)]

#[cfg(feature = "std")]
extern crate std;

mod lanes;
mod mix;
mod pcg;

pub use lanes::{Pcg32Lanes, Pcg32x4};
/// The traits this crate implements, re-exported so that depending on it alone is enough.
pub use mc_core::{Float, UniformSource};
pub use mix::mix64;
pub use pcg::Pcg32;
