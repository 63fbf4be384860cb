//! The sequential view of a point set: [`mc_core::UniformSource`].

use mc_core::{Float, UniformSource};

use crate::hash::hash3;
use crate::sobol::STEPPED_DIMENSIONS;
use crate::{PointSet, QmcError};

/// One dimension's memory in a [`SequenceCursor`]: the point `next_index − 1`, its
/// unscrambled value in the low half of `both` and that value bit-reversed in the high half.
#[derive(Clone, Copy, Debug)]
pub(crate) struct CursorSlot {
    pub(crate) next_index: u64,
    pub(crate) both: u64,
}

/// What a [`Sequence`] remembers of the points it has produced, so that a point set can step
/// from point `i − 1` to point `i` instead of evaluating point `i` from scratch (see
/// [`PointSet::sample_in_sequence`]; [`crate::Sobol`] uses it for its first 16 dimensions).
///
/// It holds only functions of `(index, dimension)`, never of a seed, so a cursor can never
/// change a value: any cursor gives what [`PointSet::sample`] gives. A new cursor holds point 0.
#[derive(Clone, Debug)]
pub struct SequenceCursor {
    pub(crate) slots: [CursorSlot; STEPPED_DIMENSIONS],
}

impl SequenceCursor {
    /// A cursor at point 0 of every dimension.
    #[inline]
    pub const fn new() -> Self {
        // Point 0 of every Sobol dimension is 0.
        Self {
            slots: [CursorSlot {
                next_index: 1,
                both: 0,
            }; STEPPED_DIMENSIONS],
        }
    }
}

impl Default for SequenceCursor {
    #[inline]
    fn default() -> Self {
        Self::new()
    }
}

/// Walks the dimensions of one sample of a [`PointSet`] at a time: the
/// [`mc_core::UniformSource`] the estimators consume.
///
/// `start_sample(i)` selects point `i` and resets the dimension to 0; each `next_1d` returns
/// `point_set.sample(i, dimension)` and moves to the next dimension; `next_2d` takes two.
///
/// **Out of range.** [`UniformSource::next_1d`] cannot return an error. When the point set
/// reports one (index or dimension beyond its limits), the first such error is kept and is
/// returned by [`Sequence::error`], and what is returned instead is the caller's choice,
/// [`OutOfRange`]:
/// - [`Sequence::strict`] ([`OutOfRange::NotANumber`]): NaN, so that every term built on the
///   coordinate is non-finite and an estimator that rejects non-finite terms (mc-estimate's
///   default) reports the run as failed, even when the sequence itself is owned and dropped
///   by the estimator (replicated and adaptive RQMC runs);
/// - [`Sequence::new`] ([`OutOfRange::HashedUniform`]): an explicit fallback, an independent
///   uniform hashed from (index, dimension), so that the estimate stays unbiased though it
///   loses its QMC convergence; the error is still recorded.
///
/// Callers that want to fail fast use [`Sequence::try_next_1d`], or check
/// [`Sequence::error`] at the end.
///
/// ```
/// use mc_core::UniformSource;
/// use mc_qmc::{QmcError, Sequence, Sobol, SobolScramble};
/// let mut source = Sequence::new(Sobol::new(SobolScramble::None, 0));
/// source.start_sample(3);
/// let x: [f64; 2] = source.next_2d();
/// assert_eq!(x, [0.75, 0.25]);
/// source.start_sample(1 << 32);
/// assert_eq!(
///     source.try_next_1d::<f64>(),
///     Err(QmcError::IndexOutOfRange { index: 1 << 32, limit: 1 << 32 })
/// );
/// ```
///
/// ```
/// use mc_core::UniformSource;
/// use mc_qmc::{OutOfRange, Sequence, Sobol, SobolScramble};
/// let mut strict = Sequence::strict(Sobol::new(SobolScramble::Owen, 7));
/// assert_eq!(strict.out_of_range(), OutOfRange::NotANumber);
/// strict.start_sample(5);
/// strict.skip_to_dimension(1024);
/// let beyond: f64 = strict.next_1d();
/// assert!(beyond.is_nan());
/// assert!(strict.error().is_some());
/// ```
///
/// **In order.** Consecutive indices are the fast path: the sequence keeps a
/// [`SequenceCursor`], so a point set such as [`crate::Sobol`] steps each dimension from the
/// previous point with one XOR. Jumps are allowed and give the same values.
/// [`UniformSource::next_point`] fills several dimensions in one call
/// ([`PointSet::sample_point_in_sequence`]), the same values as that many `next_1d` calls.
#[derive(Clone, Debug)]
pub struct Sequence<P> {
    point_set: P,
    index: u64,
    dimension: u32,
    error: Option<QmcError>,
    out_of_range: OutOfRange,
    cursor: SequenceCursor,
}

/// What a [`Sequence`] returns for a coordinate its point set cannot supply (an index or a
/// dimension beyond the set's limits). Either way the first error is kept in
/// [`Sequence::error`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum OutOfRange {
    /// NaN: the failure reaches every term built on the coordinate, and an estimator that
    /// rejects non-finite terms reports it. [`Sequence::strict`].
    NotANumber,
    /// An independent uniform in [0, 1) hashed from (index, dimension): unbiased, without QMC
    /// convergence. [`Sequence::new`], an explicit fallback.
    HashedUniform,
}

/// Equal when the point sets, positions and recorded errors are: the cursor is a cache that
/// never changes a value, so it is left out.
impl<P: PartialEq> PartialEq for Sequence<P> {
    fn eq(&self, other: &Self) -> bool {
        self.point_set == other.point_set
            && self.index == other.index
            && self.dimension == other.dimension
            && self.error == other.error
            && self.out_of_range == other.out_of_range
    }
}

impl<P> Sequence<P> {
    /// Starts at sample 0, dimension 0, with the fallback [`OutOfRange::HashedUniform`] for
    /// coordinates the point set cannot supply (see [`Sequence::strict`] for the failing form).
    #[inline]
    pub const fn new(point_set: P) -> Self {
        Self::with_out_of_range(point_set, OutOfRange::HashedUniform)
    }

    /// Starts at sample 0, dimension 0, returning NaN ([`OutOfRange::NotANumber`]) for any
    /// coordinate the point set cannot supply: the form to hand to estimators that own and drop
    /// their sources, so that a run needing more dimensions or points than the set has fails
    /// instead of silently losing its QMC convergence.
    #[inline]
    pub const fn strict(point_set: P) -> Self {
        Self::with_out_of_range(point_set, OutOfRange::NotANumber)
    }

    /// Starts at sample 0, dimension 0, with the given choice for out-of-range coordinates.
    #[inline]
    pub const fn with_out_of_range(point_set: P, out_of_range: OutOfRange) -> Self {
        Self {
            point_set,
            index: 0,
            dimension: 0,
            error: None,
            out_of_range,
            cursor: SequenceCursor::new(),
        }
    }

    /// What this sequence returns for a coordinate its point set cannot supply.
    #[inline]
    pub const fn out_of_range(&self) -> OutOfRange {
        self.out_of_range
    }

    /// The wrapped point set.
    #[inline]
    pub const fn point_set(&self) -> &P {
        &self.point_set
    }

    /// The current sample index.
    #[inline]
    pub const fn index(&self) -> u64 {
        self.index
    }

    /// The dimension the next `next_1d` returns.
    #[inline]
    pub const fn dimension(&self) -> u32 {
        self.dimension
    }

    /// The first error met by `next_1d`/`next_2d` since construction or the last
    /// [`Sequence::clear_error`]; `None` if every value came from the point set.
    #[inline]
    pub const fn error(&self) -> Option<QmcError> {
        self.error
    }

    /// Forgets the recorded error.
    #[inline]
    pub fn clear_error(&mut self) {
        self.error = None;
    }

    /// Begins sample `index` at dimension 0 (the same as [`UniformSource::start_sample`],
    /// callable without naming the float type).
    #[inline]
    pub fn start_sample(&mut self, index: u64) {
        self.index = index;
        self.dimension = 0;
    }

    /// Moves to dimension `dimension` of the current sample.
    #[inline]
    pub fn skip_to_dimension(&mut self, dimension: u32) {
        self.dimension = dimension;
    }

    /// The next dimension, or the point set's error (the dimension still advances).
    #[inline]
    pub fn try_next_1d<F: Float>(&mut self) -> Result<F, QmcError>
    where
        P: PointSet<F>,
    {
        let dimension = self.dimension;
        self.dimension = self.dimension.wrapping_add(1);
        self.point_set
            .sample_in_sequence(self.index, dimension, &mut self.cursor)
    }
}

impl<F: Float, P: PointSet<F>> UniformSource<F> for Sequence<P> {
    #[inline]
    fn start_sample(&mut self, index: u64) {
        Sequence::start_sample(self, index);
    }

    #[inline]
    fn next_1d(&mut self) -> F {
        let dimension = self.dimension;
        match self.try_next_1d() {
            Ok(x) => x,
            Err(error) => {
                self.error.get_or_insert(error);
                match self.out_of_range {
                    OutOfRange::NotANumber => F::nan(),
                    OutOfRange::HashedUniform => fallback_uniform(self.index, dimension),
                }
            }
        }
    }

    /// The two dimensions in one [`UniformSource::next_point`] call.
    #[inline]
    fn next_2d(&mut self) -> [F; 2] {
        let mut pair = [F::ZERO; 2];
        UniformSource::<F>::next_point(self, &mut pair);
        pair
    }

    /// The whole point from [`PointSet::sample_point_in_sequence`]; if the point set reports
    /// an error, the point is drawn again one [`UniformSource::next_1d`] at a time, which
    /// records the error and substitutes the same [`OutOfRange`] values.
    #[inline]
    fn next_point(&mut self, point: &mut [F]) {
        let first_dimension = self.dimension;
        match self.point_set.sample_point_in_sequence(
            self.index,
            first_dimension,
            &mut self.cursor,
            point,
        ) {
            // Truncation is the wrapping count: the dimension advances by `len` mod 2³².
            Ok(()) => self.dimension = first_dimension.wrapping_add(point.len() as u32),
            Err(_) => self.next_point_one_at_a_time(point),
        }
    }
}

impl<P> Sequence<P> {
    /// [`UniformSource::next_point`]'s default loop, out of line: the path taken after an error.
    #[cold]
    #[inline(never)]
    fn next_point_one_at_a_time<F: Float>(&mut self, point: &mut [F])
    where
        P: PointSet<F>,
    {
        for x in point {
            *x = UniformSource::<F>::next_1d(self);
        }
    }
}

/// The independent uniform returned in place of an out-of-range coordinate. Kept out of line,
/// so that the compiler does not hoist its hashing into the in-range path.
#[cold]
#[inline(never)]
fn fallback_uniform<F: Float>(index: u64, dimension: u32) -> F {
    F::from_canonical_u64(hash3(0xfa11_bac4, index, dimension as u64))
}
