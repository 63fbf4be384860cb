//! Open-interval uniforms: every coordinate in (0, 1), for integrands composed with Φ⁻¹ or log.

use mc_core::Float;

use crate::{PointSet, QmcError, SequenceCursor};

/// Moves `u` ∈ [0, 1) into (0, 1) without leaving its cell: `u + 2^−(p+1)` rounded toward zero,
/// p = `F::MANTISSA_DIGITS` (24 for f32, 53 for f64).
///
/// **What it does.** The point sets here give multiples of 2⁻ᵖ (Sobol and Owen-Sobol do in both
/// precisions: f32 keeps the top 24 bits, randomized f64 the top 53), so a value `u` stands for
/// the cell [u, u + 2⁻ᵖ) at the finest resolution the precision carries. The result is that
/// cell's midpoint u + 2^−(p+1) where `F` can represent it (u < 1/2), and `u` itself above 1/2,
/// where `F`'s spacing is 2⁻ᵖ and the cell holds no other value; rounding is toward zero, so
/// the result never reaches the next cell. Hence:
/// - it is never 0 (the smallest result is 2^−(p+1), from u = 0) and never 1 (every result lies
///   in [u, u + 2⁻ᵖ), and u ≤ 1 − 2⁻ᵖ);
/// - it keeps the point set's stratification: a value stays in its own 2⁻ᵖ cell, so it stays in
///   every coarser elementary interval [j·2⁻ᵏ, (j + 1)·2⁻ᵏ), k ≤ p, and a (t, m, s)-net stays a
///   (t, m, s)-net;
/// - for a randomized point set whose points are uniform on the 2⁻ᵖ grid (Owen-scrambled or
///   digitally shifted Sobol), each coordinate is uniform on the cells' representatives, so an
///   estimator stays unbiased up to the midpoint rule's error over 2ᵖ cells (below the
///   precision's own resolution).
///
/// A value that is not on the 2⁻ᵖ grid (Halton, Kronecker) moves up by at most 2^−(p+1): still
/// in (0, 1) and in the same elementary intervals up to a set of measure 2^−(p+1). NaN stays NaN.
///
/// ```
/// use mc_qmc::open_unit;
/// assert_eq!(open_unit(0.0f32), 2f32.powi(-25));
/// assert_eq!(open_unit(0.25f64), 0.25 + 2f64.powi(-54));
/// let top = 1.0 - f32::EPSILON / 2.0;
/// assert_eq!(open_unit(top), top);
/// ```
#[inline]
pub fn open_unit<F: Float>(u: F) -> F {
    let half_cell = 1.0 / (1u64 << (F::MANTISSA_DIGITS + 1)) as f64;
    let wide = u.into_f64();
    // Exact in f64 for f32 inputs; for f64 inputs rounded to nearest, then corrected downward.
    let shifted = wide + half_cell;
    let mut y = F::from_f64(shifted);
    // Toward zero: never past u + 2^−(p+1), so never into the next 2⁻ᵖ cell (nor to 1).
    if y.into_f64() - wide > half_cell {
        y = y.next_down();
    }
    y
}

/// A point set whose every coordinate is moved into the open interval (0, 1) by [`open_unit`]:
/// the form for integrands composed with Φ⁻¹ or log, which a coordinate of exactly 0 (point 0
/// of the unscrambled Sobol sequence, or any f32 coordinate below 2⁻²⁴) sends to −∞.
///
/// The wrapped set's limits, errors, cursor fast path and reseeding are kept: only the values
/// change, each within its own 2⁻ᵖ cell (see [`open_unit`] for why the stratification and, for
/// scrambled Sobol, the unbiasedness are kept).
///
/// ```
/// use mc_core::UniformSource;
/// use mc_qmc::{OpenInterval, PointSet, Sequence, Sobol, SobolScramble};
/// let plain = Sobol::new(SobolScramble::None, 0);
/// let closed: f64 = plain.sample(0, 0).unwrap();
/// assert_eq!(closed, 0.0);
/// let open = OpenInterval::new(plain);
/// let x: f64 = open.sample(0, 0).unwrap();
/// assert!(x > 0.0 && x < 1e-15);
/// let mut source = Sequence::strict(OpenInterval::new(Sobol::new(SobolScramble::Owen, 3)));
/// source.start_sample(0);
/// let [a, b]: [f32; 2] = source.next_2d();
/// assert!(a > 0.0 && a < 1.0 && b > 0.0 && b < 1.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct OpenInterval<P> {
    inner: P,
}

impl<P> OpenInterval<P> {
    /// Wraps `point_set`.
    #[inline]
    pub const fn new(point_set: P) -> Self {
        Self { inner: point_set }
    }

    /// The wrapped point set.
    #[inline]
    pub const fn inner(&self) -> &P {
        &self.inner
    }

    /// Unwraps the point set.
    #[inline]
    pub fn into_inner(self) -> P {
        self.inner
    }
}

impl<F: Float, P: PointSet<F>> PointSet<F> for OpenInterval<P> {
    #[inline]
    fn index_limit(&self) -> Option<u64> {
        self.inner.index_limit()
    }
    #[inline]
    fn dimension_limit(&self) -> Option<u32> {
        self.inner.dimension_limit()
    }
    #[inline]
    fn sample(&self, index: u64, dimension: u32) -> Result<F, QmcError> {
        self.inner.sample(index, dimension).map(open_unit)
    }
    #[inline]
    fn sample_in_sequence(
        &self,
        index: u64,
        dimension: u32,
        cursor: &mut SequenceCursor,
    ) -> Result<F, QmcError> {
        self.inner
            .sample_in_sequence(index, dimension, cursor)
            .map(open_unit)
    }
    #[inline]
    fn sample_point_in_sequence(
        &self,
        index: u64,
        first_dimension: u32,
        cursor: &mut SequenceCursor,
        point: &mut [F],
    ) -> Result<(), QmcError> {
        self.inner
            .sample_point_in_sequence(index, first_dimension, cursor, point)?;
        for x in point.iter_mut() {
            *x = open_unit(*x);
        }
        Ok(())
    }
    #[inline]
    fn reseeded(&self, seed: u64) -> Self {
        Self::new(self.inner.reseeded(seed))
    }
}
