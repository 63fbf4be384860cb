//! Quasi-Monte Carlo point sets behind one interface.
//!
//! | type | points | index range | dimensions |
//! |---|---|---|---|
//! | [`Sobol`] (none / digital shift / Owen) | Joe–Kuo `new-joe-kuo-6.21201` | `0..2³²` | `0..1024` |
//! | [`OwenSobol`] (Burley 2020, padded) | 4D Sobol sets, shuffled and Owen-scrambled | `0..2³²` | every `u32` |
//! | [`Halton`] (none / digit permutations / Owen) | radical inverse in prime bases | every `u64` | `0..1024` |
//! | [`Kronecker`] (R-sequence, Roberts) | `{s + i·α}` | every `u64` | `1..=64`, fixed at construction |
//! | [`Stratified`] 1D / 2D jittered | one jittered point per stratum | `0..strata` | every `u32` |
//! | [`LatinHypercube`] | one point per row and column | `0..points` | every `u32` |
//! | [`Independent`] | PCG32 (`mc_rng::Pcg32`) | every `u64` | every `u32` |
//!
//! Every point set implements [`PointSet`]: random access by `(index, dimension)`, a seed
//! (pass a different one per pixel or task with [`PointSet::reseeded`]), and typed errors for
//! indices or dimensions out of range. [`Sequence`] wraps any of them into an
//! [`mc_core::UniformSource`] (`start_sample`, `next_1d`, `next_2d`), which the estimators consume.
//!
//! Values are in `[0, 1)` in f32 and f64, never 1. They are computed with integer hashing and
//! fixed-point arithmetic only, so `(seed, index, dimension)` gives the same bits on every
//! platform. Conversions to `F` round toward zero (or truncate fixed-point bits), never up to 1.
//!
//! **f64 precision of Sobol.** The unscrambled sequence has 32 bits (it is exact: `x·2⁻³²`).
//! The digital shift is 64 bits wide, and Owen scrambling adds 21 bits below the 32 scrambled
//! ones (the digits below 2⁻³² of a nested-uniform scramble are independent random bits,
//! because the 32 digits above are distinct for distinct points), so both randomized
//! variants give f64 values with 53 random bits.
//!
//! ```
//! use mc_core::UniformSource;
//! use mc_qmc::{OwenSobol, PointSet, Sequence};
//!
//! // Estimate ∫∫ x·y dx dy = 1/4 with 256 Owen-scrambled Sobol points.
//! let mut source = Sequence::new(OwenSobol::new(42));
//! let mut sum = 0.0;
//! for i in 0..256 {
//!     source.start_sample(i);
//!     let [x, y]: [f64; 2] = source.next_2d();
//!     sum += x * y;
//! }
//! assert!((sum / 256.0 - 0.25).abs() < 1e-3);
//! assert_eq!(source.error(), None);
//! ```
#![no_std]
#![forbid(unsafe_code)]

#[cfg(feature = "alloc")]
extern crate alloc;
#[cfg(feature = "std")]
extern crate std;

mod error;
mod halton;
mod hash;
mod independent;
mod joe_kuo;
mod kronecker;
mod open;
mod replicates;
mod sequence;
mod sobol;
mod stratified;

pub use error::QmcError;
pub use halton::{
    HALTON_DIMENSIONS, Halton, HaltonScramble, halton_prime, owen_scrambled_radical_inverse,
    radical_inverse,
};
pub use independent::{Independent, IndependentSource};
pub use kronecker::{KRONECKER_MAX_DIMENSIONS, Kronecker};
/// The traits this crate implements, re-exported so that depending on it alone is enough.
pub use mc_core::{Float, UniformSource};
pub use open::{OpenInterval, open_unit};
pub use replicates::{ReplicateSeeds, replicate_seed, replicate_seeds};
pub use sequence::{OutOfRange, Sequence, SequenceCursor};
pub use sobol::{OwenSobol, SOBOL_DIMENSIONS, SOBOL_POINTS, Sobol, SobolScramble};
pub use stratified::{LatinHypercube, Stratified};

/// A point set in `[0, 1)^s` with random access by sample index and dimension.
///
/// Contract, tested for every implementation:
/// - `sample(index, dimension)` is `Ok` and in `[0, 1)` for every index below
///   [`PointSet::index_limit`] and every dimension below [`PointSet::dimension_limit`]
///   (`None` = no limit), in f32 and in f64; otherwise it is the matching [`QmcError`];
/// - it is a pure function of `(seed, index, dimension)`, identical on every platform;
/// - [`PointSet::reseeded`] returns the same kind of point set with another seed, an
///   independent randomization (except for the deterministic, unscrambled variants).
pub trait PointSet<F: Float> {
    /// The number of points: valid indices are `0..limit`. `None`: every `u64`.
    fn index_limit(&self) -> Option<u64>;
    /// The number of dimensions: valid dimensions are `0..limit`. `None`: every `u32`.
    fn dimension_limit(&self) -> Option<u32>;
    /// Coordinate `dimension` of point `index`, in `[0, 1)`.
    fn sample(&self, index: u64, dimension: u32) -> Result<F, QmcError>;
    /// Coordinates `dimension` and `dimension + 1` of point `index`.
    #[inline]
    fn sample_2d(&self, index: u64, dimension: u32) -> Result<[F; 2], QmcError> {
        let next = dimension
            .checked_add(1)
            .ok_or(QmcError::DimensionOutOfRange {
                dimension: u32::MAX,
                limit: u32::MAX,
            })?;
        Ok([self.sample(index, dimension)?, self.sample(index, next)?])
    }
    /// Exactly [`PointSet::sample`]`(index, dimension)`, for a caller that walks the points in
    /// order and keeps `cursor` between calls ([`Sequence`] does): a point set that can step
    /// from point `index − 1` to `index` faster than it evaluates a point from scratch keeps
    /// what it needs there. The default ignores the cursor.
    #[inline]
    fn sample_in_sequence(
        &self,
        index: u64,
        dimension: u32,
        cursor: &mut SequenceCursor,
    ) -> Result<F, QmcError> {
        let _ = cursor;
        self.sample(index, dimension)
    }
    /// Coordinates `first_dimension, first_dimension + 1, …` (wrapping after `u32::MAX`, as
    /// [`Sequence`] counts) of point `index` into `point`: exactly `point.len()` calls of
    /// [`PointSet::sample_in_sequence`], made in one call so that a point set can do the
    /// per-call work once per point. On the first error it stops and returns it; `point` then
    /// holds unspecified values. The default is that loop.
    #[inline]
    fn sample_point_in_sequence(
        &self,
        index: u64,
        first_dimension: u32,
        cursor: &mut SequenceCursor,
        point: &mut [F],
    ) -> Result<(), QmcError> {
        sample_point_one_at_a_time(self, index, first_dimension, cursor, point)
    }
    /// The same point set with another seed (per pixel, per task).
    fn reseeded(&self, seed: u64) -> Self
    where
        Self: Sized;
}

/// [`PointSet::sample_point_in_sequence`]'s default: one `sample_in_sequence` per coordinate.
#[inline]
pub(crate) fn sample_point_one_at_a_time<F: Float, P: PointSet<F> + ?Sized>(
    point_set: &P,
    index: u64,
    first_dimension: u32,
    cursor: &mut SequenceCursor,
    point: &mut [F],
) -> Result<(), QmcError> {
    let mut dimension = first_dimension;
    for x in point {
        *x = point_set.sample_in_sequence(index, dimension, cursor)?;
        dimension = dimension.wrapping_add(1);
    }
    Ok(())
}

/// Converts a value in `[0, 1]` computed in f64 to `F` by rounding toward zero (to the largest
/// `F` not above it), so that no value rounds up to 1; 1 itself (reached only through
/// rounding in f64) and anything above map to `ONE_MINUS_EPSILON`. NaN stays NaN.
#[inline(always)]
pub(crate) fn unit_from_f64<F: Float>(x: f64) -> F {
    let y = F::from_f64(x);
    let y = if y.into_f64() > x { y.next_down() } else { y };
    y.clamp_below_one()
}
