//! The per-index computations of the GPU kernels, as plain Rust that both sides call.
//!
//! Each function here computes what one GPU thread computes for its index `i`: the kernel crate
//! (`mc-gpu-kernels`, built to PTX) calls it once per thread, and the host runner
//! (`mc-gpu-runner`) calls it in a loop for its CPU reference. Because both run *this* code
//! (compiled by the same rustc, once for `nvptx64-nvidia-cuda`, once for the host), a CPU/GPU
//! difference can only come from code generation (fused multiply-adds, flushed subnormals,
//! approximate division or square root), never from two hand-written versions drifting apart.
//!
//! | function | what thread `i` computes | library code it runs |
//! |---|---|---|
//! | [`sobol_point`] | dimensions 0 and 1 of Owen-scrambled Sobol point `i` | `mc_qmc::OwenSobol` |
//! | [`exponential_sample`] | an exponential sample from dimension 0 | `mc_inversion::Exponential` |
//! | [`table_sample`] | a piecewise-constant table sample from dimension 0 | [`TableCdf`] (here) |
//! | [`cosine_direction`] | a cosine-weighted hemisphere direction from dimensions 0, 1 | `mc_hemisphere::CosineHemisphere` |
//! | [`cone_direction`] | a uniform cone direction from dimensions 0, 1 | `mc_hemisphere::UniformCone` |
//! | [`lighting_term`] | one direct-lighting term under [`sky_radiance`] | `mc_estimate::DirectLighting` |
//! | [`block_sum`] | the sum of one block's terms, in index order | (here) |
//!
//! Every value is a pure function of `(parameters, seed, i)`: the same bits for every launch
//! shape and thread order. Nothing allocates, nothing panics on valid indices, no `unsafe`.
//!
//! ```
//! use mc_gpu_shared::{OwenSobol, cosine_direction, lighting_term};
//! let points = OwenSobol::new(7);
//! let w = cosine_direction(&points, 3);
//! assert!(w[2] >= 0.0 && ((w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) - 1.0).abs() <= 1e-6);
//! // Cosine sampling makes the term π·L(ω), here π·(1 + cos θ).
//! let term = lighting_term(&points, 3);
//! assert_eq!(term, core::f64::consts::PI * f64::from(1.0 + w[2]));
//! ```
#![no_std]
#![forbid(unsafe_code)]

use mc_core::Sampler;
use mc_estimate::{Accumulator, DirectLighting, Estimator, LightingStrategy};
use mc_hemisphere::CosineHemisphere;
use mc_qmc::Sequence;

pub use mc_core::glam::Vec3;
/// The samplers the kernels are parameterized by, re-exported so that the host builds them (and
/// checks their parameters) with the same types.
pub use mc_hemisphere::{UniformCone, WarpError};
pub use mc_inversion::{Exponential, InversionError};
pub use mc_qmc::OwenSobol;

/// The number of lighting terms one block of the lighting kernel reduces: the block size of
/// every launch (kernels read it from the launch, the CPU reference from here).
pub const BLOCK_SIZE: u32 = 256;

/// Dimensions 0 and 1 of the Owen-scrambled Sobol point `index` (Burley's padded sampler,
/// [`OwenSobol::sample_f`]): integer hashing and a table lookup, then a conversion to f32 that
/// keeps the top 24 bits. No floating-point arithmetic, so the GPU must agree bit for bit.
#[inline]
pub fn sobol_point(points: &OwenSobol, index: u32) -> [f32; 2] {
    [points.sample_f(index, 0), points.sample_f(index, 1)]
}

/// An exponential sample `x = −ln_1p(−u)/λ` ([`Exponential::sample`], evaluated in f64 and
/// rounded once to f32) from dimension 0 of Sobol point `index`.
#[inline]
pub fn exponential_sample(exponential: &Exponential<f32>, points: &OwenSobol, index: u32) -> f32 {
    Sampler::sample(exponential, points.sample_f(index, 0))
}

/// A piecewise-constant density on `[min, max]` given by its normalized CDF over `n` equal bins:
/// `cdf[0] = 0`, `cdf[n] = 1`, non-decreasing, accumulated in f64 (what
/// `mc_inversion::PiecewiseConstant1D` builds internally). A borrowed view, so it needs no
/// allocation: the host builds the CDF, the GPU reads it from a device buffer.
///
/// `mc_inversion` offers no non-allocating table sampler over a borrowed CDF
/// (`PiecewiseConstant1D` owns its tables behind the `alloc` feature), so this view does the
/// lookup itself, with `PiecewiseConstant1D`'s arithmetic (bin search on the same f64 CDF,
/// edges measured from the nearer end of the domain, one rounding to f32); its tests check it
/// against `PiecewiseConstant1D` on the same tables: the same value, bit for bit, for every `u`
/// tried.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TableCdf<'a> {
    cdf: &'a [f64],
    min: f64,
    max: f64,
}

/// Why a [`TableCdf`] was refused.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum TableError {
    /// The CDF has fewer than 2 entries (at least one bin is needed).
    TooShort {
        /// The number of entries given.
        len: usize,
    },
    /// An entry is out of order: `cdf[0] = 0`, `cdf[n] = 1`, `cdf[i] ≤ cdf[i+1]`, all in `[0, 1]`.
    NotACdf {
        /// The index of the first offending entry.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// The domain is not finite with `min < max`.
    InvalidDomain {
        /// The lower end.
        min: f64,
        /// The upper end.
        max: f64,
    },
}

impl core::fmt::Display for TableError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::TooShort { len } => {
                write!(
                    f,
                    "the CDF has {len} entries: it needs at least 2 (one bin)"
                )
            }
            Self::NotACdf { index, value } => write!(
                f,
                "cdf[{index}] = {value}: a CDF starts at 0, ends at 1 and never decreases"
            ),
            Self::InvalidDomain { min, max } => {
                write!(f, "domain [{min}, {max}]: must be finite with min < max")
            }
        }
    }
}

impl core::error::Error for TableError {}

impl<'a> TableCdf<'a> {
    /// The view of `cdf` (`n + 1` entries for `n` bins) over `[min, max]`.
    ///
    /// # Errors
    /// [`TableError::TooShort`], [`TableError::NotACdf`] (with the first bad index),
    /// [`TableError::InvalidDomain`].
    pub fn new(cdf: &'a [f64], min: f32, max: f32) -> Result<Self, TableError> {
        let (min, max) = (f64::from(min), f64::from(max));
        if cdf.len() < 2 {
            return Err(TableError::TooShort { len: cdf.len() });
        }
        if !(min.is_finite() && max.is_finite() && min < max) {
            return Err(TableError::InvalidDomain { min, max });
        }
        let last = cdf.len() - 1;
        let mut previous = 0.0;
        for (index, &value) in cdf.iter().enumerate() {
            let required = match index {
                0 => value == 0.0,
                i if i == last => value == 1.0 && previous <= 1.0,
                _ => value >= previous && value <= 1.0,
            };
            if !required {
                return Err(TableError::NotACdf { index, value });
            }
            previous = value;
        }
        Ok(Self { cdf, min, max })
    }

    /// The number of bins, `n`.
    #[inline]
    pub fn bin_count(&self) -> usize {
        self.cdf.len() - 1
    }

    /// The sample for `u ∈ [0, 1)`: the bin `i` with `cdf[i] ≤ u < cdf[i+1]` (binary search;
    /// never a bin of zero mass), then `x = xᵢ + t·h` with `t = (u − cdf[i])/(cdf[i+1] −
    /// cdf[i])`, `h = (max − min)/n` and `xᵢ = min + i·h`, in f64 (measured from the nearer
    /// end of the domain), clamped into `[min, max]` and rounded to f32 (stepped back into bin
    /// `i` if the rounding put it on a neighbour's edge). `u` is
    /// clamped into `[0, 1 − 2⁻⁵³]` (NaN to 0) first, so every input reaches a bin of positive
    /// mass.
    #[inline]
    pub fn sample(&self, u: f32) -> f32 {
        let u = f64::from(u);
        let u = if u >= 0.0 {
            <f64 as mc_core::Float>::clamp_below_one(u)
        } else {
            0.0
        };
        let n = self.bin_count();
        // The first entry above u, among cdf[1..=n]; cdf[n] = 1 > u, so it exists.
        let bin = self.cdf[1..].partition_point(|&c| c <= u).min(n - 1);
        let (lower, upper) = (self.cdf[bin], self.cdf[bin + 1]);
        let width = upper - lower;
        let t = if width > 0.0 {
            (u - lower) / width
        } else {
            0.0
        };
        let t = <f64 as mc_core::Float>::clamp_below_one(t.clamp(0.0, 1.0));
        let domain = self.max - self.min;
        let h = domain / n as f64;
        // Bin edges are measured from the nearer end of the domain, and a point from the edge
        // nearer the bin's centre: measuring from `min` alone would leave points near 0 of a
        // domain like [−1, 3] only within ulp(1) (`PiecewiseConstant1D` does the same).
        let edge = |i: usize| {
            if 2 * i <= n {
                self.min + i as f64 * h
            } else {
                self.max - (n - i) as f64 * h
            }
        };
        let x = if 2 * bin + 1 > n {
            edge(bin + 1) - (1.0 - t) * h
        } else {
            edge(bin) + t * h
        };
        let x = if x < self.min {
            self.min
        } else if x > self.max {
            self.max
        } else {
            x
        };
        // Rounding to f32 can land on the edge of a neighbouring bin (which may have no mass):
        // step back into `bin`, so that the sample's density is the sampled bin's.
        let scale = n as f64 / domain;
        let bin_of = |x: f32| {
            let b = (f64::from(x) - self.min) * scale;
            if b >= 0.0 { (b as usize).min(n - 1) } else { 0 }
        };
        let mut x = x as f32;
        for _ in 0..4 {
            let found = bin_of(x);
            if found == bin {
                break;
            }
            x = if found > bin {
                x.next_down()
            } else {
                x.next_up()
            };
        }
        x
    }
}

/// A table sample ([`TableCdf::sample`]) from dimension 0 of Sobol point `index`.
#[inline]
pub fn table_sample(table: &TableCdf<'_>, points: &OwenSobol, index: u32) -> f32 {
    table.sample(points.sample_f(index, 0))
}

/// A cosine-weighted direction on the +z hemisphere ([`CosineHemisphere::sample`], Shirley's
/// concentric disk lifted to the hemisphere) from dimensions 0 and 1 of Sobol point `index`.
#[inline]
pub fn cosine_direction(points: &OwenSobol, index: u32) -> [f32; 3] {
    let w: Vec3 = Sampler::<f32>::sample(&CosineHemisphere, sobol_point(points, index));
    w.to_array()
}

/// A uniform direction in the cone θ ≤ θmax around +z ([`UniformCone::sample`]) from dimensions
/// 0 and 1 of Sobol point `index`.
#[inline]
pub fn cone_direction(cone: &UniformCone<f32>, points: &OwenSobol, index: u32) -> [f32; 3] {
    Sampler::sample(cone, sobol_point(points, index)).to_array()
}

/// The sky the lighting kernel integrates: `L(ω) = 1 + cos θ` (brightest at the zenith).
/// Irradiance `E = ∫_H L cos θ dω = π + 2π/3 = 5π/3`.
#[inline]
pub fn sky_radiance(w: Vec3) -> f32 {
    1.0 + w.z
}

/// `E = 5π/3`, the exact irradiance under [`sky_radiance`].
pub const SKY_IRRADIANCE: f64 = 5.0 * core::f64::consts::PI / 3.0;

/// Term `index` of the direct-lighting estimator of `E = ∫_H L cos θ dω` under
/// [`sky_radiance`], sampling ω ∝ cos θ: `mc_estimate::DirectLighting` with
/// [`LightingStrategy::CosineHemisphere`], fed by an [`OwenSobol`] [`Sequence`] that starts
/// sample `index` (dimensions 0, 1). The term is `π·L(ω)` in f64; the mean of the terms
/// estimates [`SKY_IRRADIANCE`].
#[inline]
pub fn lighting_term(points: &OwenSobol, index: u32) -> f64 {
    let mut estimator = DirectLighting::new(LightingStrategy::CosineHemisphere, sky_radiance);
    let mut source = Sequence::new(*points);
    let mut accumulator = Accumulator::new();
    estimator.accumulate(&mut source, u64::from(index), 1, &mut accumulator);
    // One finite term: its mean is the term itself (a non-finite one would be counted, not
    // added, and show up as a 0 here and as a CPU/GPU match on both sides).
    accumulator.mean()
}

/// The sum of one block's terms, left to right in index order: the reduction thread 0 of each
/// block performs, so the GPU's block sums are the CPU's bit for bit.
#[inline]
pub fn block_sum(terms: &[f64]) -> f64 {
    terms.iter().fold(0.0, |sum, &term| sum + term)
}
