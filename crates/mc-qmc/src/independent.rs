//! Independent uniforms from PCG32, behind the point-set interface.

use mc_core::{Float, UniformSource};
use mc_rng::Pcg32;

use crate::{PointSet, QmcError};

/// Plain Monte Carlo: coordinate `d` of point `i` is output `d` of the PCG32 stream
/// `Pcg32::from_seed_and_index(seed, i)` (one `u32` per f32 coordinate, two per f64, as
/// `Pcg32::uniform` consumes them). Every `u64` index and `u32` dimension is valid.
///
/// Random access jumps ahead in `O(log d)`; [`Independent::source`] gives the sequential,
/// `O(1)` per value [`UniformSource`] with the same values.
///
/// ```
/// use mc_core::UniformSource;
/// use mc_qmc::{Independent, PointSet};
/// let mc = Independent::new(5);
/// let mut source = mc.source();
/// source.start_sample(9);
/// let first: f64 = source.next_1d();
/// let second: f64 = source.next_1d();
/// assert_eq!(mc.sample(9, 0), Ok(first));
/// assert_eq!(mc.sample(9, 1), Ok(second));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Independent {
    seed: u64,
}

impl Independent {
    /// Independent uniforms for `seed`.
    #[inline]
    pub const fn new(seed: u64) -> Self {
        Self { seed }
    }

    /// The seed.
    #[inline]
    pub const fn seed(&self) -> u64 {
        self.seed
    }

    /// The sequential source (starts at sample 0).
    #[inline]
    pub const fn source(&self) -> IndependentSource {
        IndependentSource {
            seed: self.seed,
            rng: Pcg32::from_seed_and_index(self.seed, 0),
        }
    }
}

impl<F: Float> PointSet<F> for Independent {
    #[inline]
    fn index_limit(&self) -> Option<u64> {
        None
    }
    #[inline]
    fn dimension_limit(&self) -> Option<u32> {
        None
    }
    #[inline]
    fn sample(&self, index: u64, dimension: u32) -> Result<F, QmcError> {
        let mut rng = Pcg32::from_seed_and_index(self.seed, index);
        let words_per_value = if F::MANTISSA_DIGITS <= 32 { 1 } else { 2 };
        rng.advance(dimension as u64 * words_per_value);
        Ok(rng.uniform())
    }
    #[inline]
    fn reseeded(&self, seed: u64) -> Self {
        Self::new(seed)
    }
}

/// The sequential form of [`Independent`]: `start_sample(i)` switches to the stream
/// `Pcg32::from_seed_and_index(seed, i)`; each `next_1d` is its next uniform.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct IndependentSource {
    seed: u64,
    rng: Pcg32,
}

impl IndependentSource {
    /// Switches to the stream of sample `index` (the same as [`UniformSource::start_sample`],
    /// callable without naming the float type).
    #[inline]
    pub fn start_sample(&mut self, index: u64) {
        self.rng = Pcg32::from_seed_and_index(self.seed, index);
    }
}

impl<F: Float> UniformSource<F> for IndependentSource {
    #[inline]
    fn start_sample(&mut self, index: u64) {
        IndependentSource::start_sample(self, index);
    }
    #[inline]
    fn next_1d(&mut self) -> F {
        self.rng.uniform()
    }
}
