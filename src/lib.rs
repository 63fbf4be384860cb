#![doc = include_str!("../README.md")]
#![no_std]
#![forbid(unsafe_code)]

#[cfg(feature = "std")]
extern crate std;

/// The numeric layer: [`core::Float`], constants, safe math, ulp distances.
pub use mc_core as core;

/// PCG32 streams and exact uniform floats (feature `rng`).
#[cfg(feature = "rng")]
pub use mc_rng as rng;

pub use mc_core::Float;
#[cfg(feature = "rng")]
pub use mc_rng::Pcg32;
