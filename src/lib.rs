#![doc = include_str!("../README.md")]
#![no_std]
#![forbid(unsafe_code)]

#[cfg(feature = "std")]
extern crate std;

/// The numeric layer: [`Float`], constants, safe math, ulp distances, the [`Sampler`] and
/// [`UniformSource`] interfaces.
#[doc(inline)]
pub use mc_core as core;

/// PCG32 streams and exact uniform floats (feature `rng`).
#[cfg(feature = "rng")]
#[doc(inline)]
pub use mc_rng as rng;

/// Quasi-random point sets behind one interface (feature `qmc`).
#[cfg(feature = "qmc")]
#[doc(inline)]
pub use mc_qmc as qmc;

/// Inverse-CDF samplers: exponential, normal, logistic, linear, tent, tabulated 1D/2D (regular,
/// irregular, bilinear, conditional), alias tables, weighted reservoirs (feature `inversion`).
#[cfg(feature = "inversion")]
#[doc(inline)]
pub use mc_inversion as inversion;

/// Hemisphere, sphere, cone and disk warps, triangles, spherical triangles and rectangles, the
/// equal-area and lat-long maps, with their pdfs and inverses (feature `hemisphere`).
#[cfg(feature = "hemisphere")]
#[doc(inline)]
pub use mc_hemisphere as hemisphere;

/// Scattering lobes: GGX and Beckmann visible normals and reflection, Henyey–Greenstein,
/// von Mises–Fisher (feature `scatter`).
#[cfg(feature = "scatter")]
#[doc(inline)]
pub use mc_scatter as scatter;

/// Estimators with error bars, adaptive stopping and parallel runs (feature `estimate`).
#[cfg(feature = "estimate")]
#[doc(inline)]
pub use mc_estimate as estimate;

pub use mc_core::{Float, Sampler, UniformSource, glam};

/// Everything a first program needs, in one import: `use montecarlo::prelude::*;` brings the
/// traits (`next_2d`, `estimate`, and the sampler traits for generic code; a sampler's own
/// methods are inherent and need no import), glam's vector types, the generator and the most
/// used samplers and estimators of the enabled features.
///
/// ```
/// use montecarlo::prelude::*;
///
/// let mut rng = Pcg32::new(7, 1);
/// let u: [f64; 2] = rng.next_2d(); // the precision is chosen here
/// let (direction, pdf) = CosineHemisphere.sample_with_pdf(u);
/// assert!(direction.z >= 0.0 && pdf >= 0.0);
/// let frame = Frame::from_normal(DVec3::new(0.0, 0.6, 0.8));
/// assert!(frame.to_world(direction).dot(frame.normal) >= 0.0);
/// ```
pub mod prelude {
    pub use mc_core::glam::{DVec2, DVec3, Vec2, Vec3};
    pub use mc_core::{Float, Sampler, UniformSource};
    #[cfg(feature = "estimate")]
    pub use mc_estimate::{Accumulator, Estimate, Estimator};
    #[cfg(feature = "hemisphere")]
    pub use mc_hemisphere::{
        ConcentricDisk, CosineHemisphere, Frame, UniformCone, UniformHemisphere, UniformSphere,
    };
    #[cfg(feature = "inversion")]
    pub use mc_inversion::{
        AliasTable, ContinuousSampler, DiscreteSampler, Exponential, PiecewiseConstant1D,
        PiecewiseConstant2D,
    };
    #[cfg(feature = "qmc")]
    pub use mc_qmc::{PointSet, Sobol};
    #[cfg(feature = "rng")]
    pub use mc_rng::Pcg32;
}
#[cfg(feature = "rng")]
pub use mc_rng::{Pcg32, Pcg32x4};
