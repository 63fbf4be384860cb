//! Inverse-CDF samplers: map a canonical uniform `u ∈ [0, 1)` through the inverse of a
//! normalized CDF, for every distribution a renderer needs from a formula or a table.
//!
//! | sampler | support | pdf measure | needs `alloc` |
//! |---|---|---|---|
//! | [`Exponential`] (rate λ) | `[0, ∞)` | length | no |
//! | [`TruncatedExponential`] (rate λ ≥ 0, max) | `[0, max]` | length | no |
//! | [`PowerLaw`] (exponent a > 0), Beta(a, 1) | `[0, 1]` | length | no |
//! | [`Linear`] (a, b) | `[0, 1]` | length | no |
//! | [`Tent`] (radius) | `[−r, r]` | length | no |
//! | [`Bilinear`] (four corners) | `[0, 1]²` | area | no |
//! | [`Normal`] (μ, σ), [`StandardNormal`] | `ℝ` | length | no |
//! | [`LogNormal`] (μ, σ) | `(0, ∞)` | length | no |
//! | [`Logistic`] (μ, s) | `ℝ` | length | no |
//! | [`TrimmedLogistic`] (s, a, b) | `[a, b]` | length | no |
//! | [`PiecewiseConstant1D`] | `[min, max]` | length | yes |
//! | [`PiecewiseLinear1D`] | `[min, max]` | length | yes |
//! | [`IrregularPiecewiseLinear1D`] (nodes at any increasing positions) | `[x₀, xₙ]` | length | yes |
//! | [`PiecewiseConstant2D`] | rectangle | area | yes |
//! | [`PiecewiseBilinear2D`] (grid of nodes) | rectangle | area | yes |
//! | [`ConditionalBilinear2D`] (slices over 1–3 parameters, interpolated) | rectangle | area | yes |
//! | [`AliasTable`] | `0..n` | counting | yes |
//! | [`WeightedReservoir`] (streaming, mergeable) | the items offered | counting | no |
//!
//! Every sampler implements [`mc_core::Sampler`] (`sample`, `pdf`, `invert`,
//! `sample_with_pdf`); the 1D continuous ones add [`ContinuousSampler`] (`cdf`, `support`),
//! and the discrete ones [`DiscreteSampler`] (index, probability, remaining uniform).
//! Everything is generic over `F: mc_core::Float` (f32 and f64); tables are accumulated in f64
//! whatever `F` is. Bad input is a typed [`InversionError`], never a panic or a silent fix-up.
//!
//! # Guarantees (tested in f32 and f64)
//! - For every `u ∈ [0, 1)`, `0` and `F::ONE_MINUS_EPSILON` included, the output is finite and
//!   inside the support, and its pdf is positive: no zero-probability bin, cell, segment or
//!   end point is ever returned.
//! - The continuous 1D samplers are monotone non-decreasing in `u` (stratified and QMC inputs
//!   rely on it), down to adjacent floats: every rounded operation of each sampler is
//!   monotone in `u`.
//! - `sample_with_pdf(u).1 == pdf(sample(u))` exactly.
//! - `invert(sample(u))` is within the bound below of `u`.
//!
//! # Measured accuracy
//! Measured over `u ∈ {0, F::MIN_POSITIVE, 10⁻³⁰, 10⁻¹⁰, ε, 1/3, ½ ± ulp, F::ONE_MINUS_EPSILON, …} ∪ {k/2¹⁶}`
//! for the `checked` parameter sets of the continuous 1D entries of the workspace's one sampler
//! catalogue (`xtask/src/catalogue/`: ordinary to extreme parameters, tables with leading,
//! interior and trailing zeros, domains away from 0), printed by
//! `cargo test -p xtask --release -- --ignored --nocapture print_accuracy_table`.
//!
//! - **sample vs f64**: the largest distance in ulps of the f32 sample from the f64 sampler's
//!   (same parameters), correctly rounded to f32. For the exponential the figure is over all
//!   2²⁴ lattice points (`tests/exponential_lattice.rs`).
//! - **round trip**: the largest `|invert(sample(u)) − u|` in units of `ε + p(x)·ulp(x)`
//!   (ε = 2⁻²³ or 2⁻⁵²; rounding `x` alone moves `P(x)` by `p(x)·ulp(x)/2`), then in raw ε.
//!   The tests assert the *stated* bound.
//! - **steps back**: between adjacent floats `u < u⁺`, over 2²⁴ pairs, the largest
//!   `sample(u) − sample(u⁺) > 0`, in ulps of the sample.
//!
//! | sampler | f32 sample vs f64 | f32 round trip | f64 round trip | stated round-trip bound | steps back f32 / f64 |
//! |---|---|---|---|---|---|
//! | [`Exponential`] | ≤ 1 ulp at λ = 1 (every lattice point), ≤ 2 ulps other λ | 0.42 / 0.5 ε | 0.42 / 0.5 ε | 2 | 0 / 0 |
//! | [`TruncatedExponential`] (λ = 0 … 50) | 0 ulps | 0.30 / 0.5 ε | 0.77 / 1.0 ε | 2 | 0 / 0 |
//! | [`PowerLaw`] (a = 0.2 … 10⁵)⁴ | 0 ulps from the correctly rounded `u^(1/a)` (every lattice point) | 0.53 / 1.5 ε (a ≤ 3.7), 1.00 at a ≥ 10³ | 0.58 / 1.5 ε (a ≤ 3.7), 1.00 at a ≥ 10³ | 2 | 0 / 0 |
//! | [`Linear`] | ≤ 1 ulp | 0.30 / 0.5 ε | 1.58 / 3.0 ε | 2 | 0 / 0 |
//! | [`Tent`] | ≤ 1 ulp | 0.11 / 0.12 ε | 1.00 / 1.0 ε | 2 | 0 / 0 |
//! | [`PiecewiseConstant1D`] | ≤ 1 ulp | 0.70 / 3.5 ε | 1.17 / 3.0 ε | 4 | 0 / 0 |
//! | [`PiecewiseLinear1D`] | ≤ 1 ulp | 0.33 / 0.75 ε | 0.83 / 2.0 ε | 4 | 0 / 0 |
//! | [`PiecewiseConstant2D`] (5 × 4, zeros) | 0 ulps | 0.5 ε per coordinate | 1.0 ε per coordinate | 8 ε·(1 + Σv) | — |
//! | [`AliasTable`] (12 weights, 7 zero) | pmf and remaining u: 0 ulps | — | — | `sample(invert(i)) = i` | — |
//! | [`IrregularPiecewiseLinear1D`] (6 tables¹) | ≤ 1 ulp | 0.50 / 1.25 ε² | 1.24 / 2.5 ε² | 4 | 0 / — ³ |
//! | [`Bilinear`] (7 corner sets¹) | ≤ 1 ulp | 0.33 / 0.5 ε per coordinate | 1.81 / 3.5 ε per coordinate | 4 | — |
//! | [`PiecewiseBilinear2D`] (4 tables¹) | ≤ 1 ulp | 0.44 / 3.0 ε per coordinate | 0.81 / 3.0 ε per coordinate | 8 | — |
//! | [`ConditionalBilinear2D`] (P = 1 and 2; 3 and 4 slices¹) | f64 inverse of the f32 sample within 0.68 ε | 0.39 / 1.0 ε per coordinate | 1.32 / 3.0 ε per coordinate | 8 | — |
//!
//! - ¹ Measured by `tests/bilinear_irregular_reservoir.rs` (`-- --nocapture`) on its own
//!   cases and grids (k/2¹⁴ plus the edge values in 1D, 133 × 133 points with the edges in
//!   2D), not by `tests/measure.rs`. In 2D the round trip is measured against the marginal
//!   density for `u₁` and the conditional for `u₀`; samples moved off an underflowing zero
//!   corner (pdf subnormal in `F`, 4 of the 17 689 points in the one-corner tables) are not
//!   counted.
//! - ² Raw 3.6·10³ ε on `[10⁴, 10⁴ + 3]`, all of it the `p(x)·ulp(x)` of rounding `x`.
//! - ³ Over pairs `(u, u⁺)` of the test grid, not all 2²⁴.
//! - ⁴ The f32 sample against `powf` in f64 over all 2²⁴ lattice points for a = 0.1544 … 8·10⁶
//!   (`tests/power_law_lattice.rs`), not against the f64 sampler, whose smallest sample (where
//!   the density stops being finite and positive) differs. For a ≥ 10³ the raw round trip is
//!   the `p(x)·ulp(x)` of rounding `x` (499.5 ε at a = 10³): the density is a·e^(−a(1−x))
//!   on the last floats below 1.
//!
//! The linear roots are written so that every rounded step is monotone in `u`: on an
//! increasing density the root is divided through by `r`, `t = (a + b)/(a/r + √((a²/r + b² −
//! a²)/r))` (see `math::invert_linear`), where every term grows as `r` shrinks. The f32
//! samplers are computed in f64 and rounded, which is monotone too.
//!
//! Sampling a [`PiecewiseConstant1D`] goes through a guide table rather than a binary search:
//! measured (release, one shared core, f64, `sample` including the pdf-consistency check),
//! 35 vs 30 ns at 16 bins, 37 vs 65 ns at 256, 40 vs 93 ns at 4096, 54 vs 188 ns at 65 536 and
//! 172 vs 830 ns at 2²⁰ bins, for 4 bytes per bin.
//!
//! # Feature flags
//! - `std` (default): implies `alloc`.
//! - `alloc`: the tabulated samplers.
//! - `rand`: `rand::distr::Distribution` for every sampler (`rng.sample(&exponential)`),
//!   drawing the uniform as the top 24 (f32) or 53 (f64) random bits.
//!
//! Every method is also inherent (no trait import needed, as below), and the precision is
//! inferred from the argument where the type does not name it ([`StandardNormal`]).
//!
//! ```
//! use mc_inversion::{Exponential, PiecewiseConstant1D};
//! let distance = Exponential::<f32>::new(0.5)?.sample(0.25);
//! assert!(distance > 0.0);
//! let table = PiecewiseConstant1D::<f64>::new(&[1.0, 2.0, 1.0], -1.0, 1.0)?;
//! let pick = table.sample_discrete(0.5);
//! assert_eq!((pick.index, pick.probability), (1, 0.5));
//! # Ok::<(), mc_inversion::InversionError>(())
//! ```
#![no_std]
#![forbid(unsafe_code)]
// `!(x >= 0.0)` and friends are deliberate throughout: unlike `x < 0.0` they are true for NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

#[cfg(feature = "alloc")]
extern crate alloc;
#[cfg(feature = "std")]
extern crate std;

mod analytic;
mod bilinear;
mod error;
mod logistic;
mod math;
mod normal;
mod reservoir;

#[cfg(feature = "alloc")]
mod alias;
#[cfg(feature = "alloc")]
mod irregular;
#[cfg(feature = "alloc")]
mod piecewise_constant;
#[cfg(feature = "alloc")]
mod piecewise_linear;
#[cfg(feature = "alloc")]
mod table;

#[cfg(feature = "rand")]
pub mod distr;

pub use analytic::{Exponential, Linear, PowerLaw, Tent, TruncatedExponential};
pub use bilinear::Bilinear;
pub use error::InversionError;
pub use logistic::{Logistic, TrimmedLogistic};
/// The traits every sampler here implements, and glam (for the 2D tables' points), re-exported
/// so that depending on this crate alone is enough.
pub use mc_core::{Float, Sampler, glam};
pub use normal::{LogNormal, Normal, StandardNormal};
pub use reservoir::WeightedReservoir;

#[cfg(feature = "alloc")]
pub use alias::AliasTable;
#[cfg(feature = "alloc")]
pub use bilinear::{BilinearSlice, ConditionalBilinear2D, PiecewiseBilinear2D};
#[cfg(feature = "alloc")]
pub use irregular::IrregularPiecewiseLinear1D;
#[cfg(feature = "alloc")]
pub use piecewise_constant::{PiecewiseConstant1D, PiecewiseConstant2D};
#[cfg(feature = "alloc")]
pub use piecewise_linear::PiecewiseLinear1D;

/// A 1D continuous distribution sampled by inversion: a [`Sampler`] from one uniform to one
/// value, with its CDF and its support.
///
/// Contract (beyond [`Sampler`]'s): `sample` is monotone non-decreasing in `u`;
/// `cdf(x) ∈ [0, 1]` is non-decreasing, 0 below the support and 1 above it; `invert(x)` is
/// `cdf(x)` clamped below 1; NaN in gives NaN out for `cdf` and `invert` and 0 for `pdf`.
pub trait ContinuousSampler<F: Float>: Sampler<F, Uniform = F, Point = F> {
    /// `P(X ≤ x)`.
    fn cdf(&self, x: F) -> F;
    /// The closed interval `(lower, upper)` holding every sample (the upper end may be `+∞`).
    fn support(&self) -> (F, F);
}

/// The result of a discrete draw.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct DiscreteSample<F> {
    /// The chosen outcome, in `0..len()`.
    pub index: usize,
    /// Its probability, `pmf(index)`, always positive.
    pub probability: F,
    /// What is left of the uniform after the choice, rescaled into `[0, 1)` (clamped below
    /// 1) and independent of the choice, so that one `u` can drive a second decision.
    pub remaining_u: F,
}

/// A distribution over the indices `0..len()`.
///
/// Contract: `sample_discrete(u).index` never has `pmf = 0`, for every `u ∈ [0, 1)`
/// (`F::ONE_MINUS_EPSILON` included); its `probability` equals `pmf(index)` exactly.
pub trait DiscreteSampler<F: Float> {
    /// Chooses an index with one uniform `u ∈ [0, 1)`.
    fn sample_discrete(&self, u: F) -> DiscreteSample<F>;
    /// The probability of `index`; 0 out of range.
    fn pmf(&self, index: usize) -> F;
    /// The number of outcomes (at least 1 for every sampler in this crate).
    fn len(&self) -> usize;
    /// `len() == 0`; never true for this crate's samplers.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Inherent [`DiscreteSampler`] methods (`sample_discrete`, `pmf`, `len`, `is_empty`) for the
/// discrete samplers, so that, as with [`mc_core::sampler_methods!`] for the [`Sampler`]
/// methods, no trait needs importing. They forward to the trait impl.
#[cfg(feature = "alloc")]
macro_rules! discrete_methods {
    ($($ty:ident),*) => {$(
        impl<F: Float> $ty<F> {
            /// Chooses an index with one canonical uniform `u ∈ [0, 1)`, with its probability
            /// and the remaining uniform. Callable without importing [`DiscreteSampler`]; debug
            /// builds assert that `u` is canonical.
            #[inline]
            pub fn sample_discrete(&self, u: F) -> DiscreteSample<F> {
                <Self as DiscreteSampler<F>>::sample_discrete(self, u)
            }

            /// The probability of `index` (per unit counting measure); 0 out of range. Callable
            /// without importing [`DiscreteSampler`].
            #[inline]
            pub fn pmf(&self, index: usize) -> F {
                <Self as DiscreteSampler<F>>::pmf(self, index)
            }

            /// The number of outcomes, at least 1. Callable without importing
            /// [`DiscreteSampler`].
            #[inline]
            pub fn len(&self) -> usize {
                <Self as DiscreteSampler<F>>::len(self)
            }

            /// Always `false`: every table has at least one outcome. Callable without
            /// importing [`DiscreteSampler`].
            #[inline]
            pub fn is_empty(&self) -> bool {
                <Self as DiscreteSampler<F>>::is_empty(self)
            }
        }
    )*};
}

#[cfg(feature = "alloc")]
discrete_methods!(AliasTable, PiecewiseConstant1D);

/// Debug builds assert that every `sample` (and `sample_with_pdf`, `sample_slice`,
/// `sample_discrete`) gets a canonical uniform: `u = 1`, NaN or a negative `u` panics, naming
/// the sampler and the value; `−0` (which equals 0) and `1 − ε` pass. Release builds keep the
/// documented clamp instead (tested in `tests/continuous.rs` and `tests/discrete.rs`).
#[cfg(all(test, debug_assertions, feature = "alloc"))]
mod canonical_uniforms {
    use super::*;
    use alloc::vec;

    macro_rules! rejects {
        ($($name:ident: $call:expr;)*) => {$(
            #[test]
            #[should_panic(expected = "is outside [0, 1)")]
            fn $name() {
                let _ = $call;
            }
        )*};
    }

    fn table<F: Float>() -> PiecewiseConstant1D<F> {
        PiecewiseConstant1D::new(&[F::ZERO, F::ONE, F::ZERO], F::ZERO, F::from_f64(3.0)).unwrap()
    }

    fn alias<F: Float>() -> AliasTable<F> {
        AliasTable::new(&[F::ZERO, F::ONE, F::TWO]).unwrap()
    }

    rejects! {
        exponential_at_one: Exponential::<f64>::new(1.0).unwrap().sample(1.0);
        exponential_at_nan: Exponential::<f32>::new(1.0).unwrap().sample(f32::NAN);
        standard_normal_at_one: StandardNormal.sample(1.0f64);
        normal_below_zero: Normal::<f32>::new(0.0, 1.0).unwrap().sample(-0.25);
        linear_at_one: Linear::<f64>::new(0.0, 1.0).unwrap().sample_with_pdf(1.0);
        table_at_one: table::<f64>().sample(1.0);
        table_at_minus_one: table::<f32>().sample_with_pdf(-1.0);
        table_discrete_at_nan: table::<f64>().sample_discrete(f64::NAN);
        piecewise_linear_at_one: PiecewiseLinear1D::<f64>::new(&[0.0, 1.0, 0.0], 0.0, 1.0)
            .unwrap()
            .sample(1.0);
        alias_at_one: alias::<f32>().sample(1.0);
        alias_discrete_at_nan: alias::<f64>().sample_discrete(f64::NAN);
        alias_slice_with_one: alias::<f64>().sample_slice(&[0.5, 1.0], &mut [0; 2]);
        table_2d_at_one: PiecewiseConstant2D::<f64>::new(&[1.0; 4], 2, 2, [0.0; 2], [1.0; 2])
            .unwrap()
            .sample([0.5, 1.0]);
        reservoir_add_at_one: WeightedReservoir::<u8, f64>::default().add(1, 1.0, 1.0);
        reservoir_merge_at_nan: WeightedReservoir::<u8, f32>::default()
            .merge(WeightedReservoir::default(), f32::NAN);
        bilinear_at_nan: Bilinear::<f32>::new([1.0, 2.0, 3.0, 4.0]).unwrap().sample([f32::NAN, 0.5]);
    }

    #[test]
    fn negative_zero_and_the_largest_uniform_pass() {
        for u in [-0.0, f64::ONE_MINUS_EPSILON] {
            let _ = Exponential::<f64>::new(1.0).unwrap().sample(u);
            let _ = StandardNormal.sample(u);
            let _ = table::<f64>().sample_with_pdf(u);
            let _ = table::<f64>().sample_discrete(u);
            let _ = alias::<f64>().sample_discrete(u);
            let mut out = vec![0; 1];
            alias::<f64>().sample_slice(&[u], &mut out).unwrap();
            let _ = Bilinear::<f64>::new([1.0, 2.0, 3.0, 4.0])
                .unwrap()
                .sample([u, u]);
        }
    }
}
