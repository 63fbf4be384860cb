#![doc = include_str!("../README.md")]
#![no_std]
#![forbid(unsafe_code)]

#[cfg(feature = "std")]
extern crate std;

/// The numeric layer: [`Float`], constants, safe math, ulp distances, the [`Sampler`] and
/// [`UniformSource`] interfaces.
pub use mc_core as core;

/// PCG32 streams and exact uniform floats (feature `rng`).
#[cfg(feature = "rng")]
pub use mc_rng as rng;

/// Quasi-random point sets behind one interface (feature `qmc`).
#[cfg(feature = "qmc")]
pub use mc_qmc as qmc;

/// Inverse-CDF samplers: exponential, normal, logistic, linear, tent, tabulated 1D/2D (regular,
/// irregular, bilinear, conditional), alias tables, weighted reservoirs (feature `inversion`).
#[cfg(feature = "inversion")]
pub use mc_inversion as inversion;

/// Hemisphere, sphere, cone and disk warps, triangles, spherical triangles and rectangles, the
/// equal-area and lat-long maps, with their pdfs and inverses (feature `hemisphere`).
#[cfg(feature = "hemisphere")]
pub use mc_hemisphere as hemisphere;

/// Scattering lobes: GGX and Beckmann visible normals and reflection, Henyey–Greenstein,
/// von Mises–Fisher (feature `scatter`).
#[cfg(feature = "scatter")]
pub use mc_scatter as scatter;

/// Estimators with error bars, adaptive stopping and parallel runs (feature `estimate`).
#[cfg(feature = "estimate")]
pub use mc_estimate as estimate;

pub use mc_core::{Float, Sampler, UniformSource};
#[cfg(feature = "rng")]
pub use mc_rng::{Pcg32, Pcg32x4};
