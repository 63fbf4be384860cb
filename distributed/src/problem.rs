//! The fixed integral the binary estimates, and the one-process references it must equal.
//!
//! I = ∫ over \[0, 1\]⁴ of exp(−|x|²) dx = (√π/2 · erf 1)⁴ ≈ 0.3110: smooth, so that plain
//! Monte Carlo and randomized QMC both have something to show.
//!
//! - Plain MC ([`McProblem`]): `samples` points cut into chunks of `chunk_size`; chunk c draws
//!   from its own PCG32 stream `Pcg32::from_seed_and_index(seed, c)` and numbers its samples
//!   from c·chunk_size, exactly as `mc_estimate::parallel::estimate_chunked` runs it.
//! - RQMC ([`RqmcProblem`]): `replicates` Owen scrambles of the Sobol sequence, replicate r
//!   with seed `mix64(seed) ^ r`, each taking points `0..points` by index
//!   (`Sequence::strict`, so running out of points or dimensions would show as NaN terms).

use mc_estimate::parallel::{estimate_chunked, estimate_parallel};
use mc_estimate::{
    Accumulator, Estimate, EstimateError, Estimator, NonFinitePolicy, ReplicatedEstimate,
    UniformBox, replicated_with_diagnostics,
};
use mc_qmc::{Sequence, Sobol, SobolScramble};
use mc_rng::Pcg32;

/// The dimension of the integral.
pub const DIMENSIONS: usize = 4;

/// The exact value, (√π/2 · erf 1)⁴.
pub const EXACT: f64 = 0.311_080_918_822_876_6;

/// The integrand exp(−|x|²).
#[inline]
pub fn integrand(point: &[f64; DIMENSIONS]) -> f64 {
    let squared_norm: f64 = point.iter().map(|x| x * x).sum();
    mc_core::kernels::exp(-squared_norm)
}

/// The estimator of I: the basic box estimator on the unit cube.
pub type CubeEstimator = UniformBox<f64, fn(&[f64; DIMENSIONS]) -> f64, DIMENSIONS>;

/// A fresh estimator of I.
pub fn make_estimator() -> CubeEstimator {
    match UniformBox::new(
        [0.0; DIMENSIONS],
        [1.0; DIMENSIONS],
        integrand as fn(&_) -> _,
    ) {
        Ok(estimator) => estimator,
        // The unit cube is a valid box: this arm is never taken.
        Err(error) => unreachable!("the unit cube was rejected: {error}"),
    }
}

/// A plain Monte Carlo run: `samples` points in chunks of `chunk_size` (≥ 1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct McProblem {
    /// The total number of samples.
    pub samples: u64,
    /// Samples per chunk (the last chunk may be shorter); at least 1.
    pub chunk_size: u64,
    /// The seed of every chunk's stream.
    pub seed: u64,
}

impl McProblem {
    /// The number of chunks, ⌈samples/chunk_size⌉ (0 for 0 samples).
    pub fn chunks(&self) -> u64 {
        self.samples.div_ceil(self.chunk_size.max(1))
    }

    /// Chunk `chunk`'s source.
    pub fn source(&self, chunk: u64) -> Pcg32 {
        Pcg32::from_seed_and_index(self.seed, chunk)
    }

    /// Chunk `chunk`'s accumulator, built as `estimate_chunked` builds it: a fresh estimator
    /// and source, samples `chunk·chunk_size ..` (at most `chunk_size` of them), a fresh
    /// accumulator.
    pub fn chunk_state(&self, chunk: u64) -> Accumulator {
        let first = chunk * self.chunk_size;
        let count = self.chunk_size.min(self.samples - first);
        let mut accumulator = Accumulator::new();
        make_estimator().accumulate(&mut self.source(chunk), first, count, &mut accumulator);
        accumulator
    }

    /// The one-process reference: `estimate_chunked` with the same chunking.
    pub fn reference(&self) -> Result<Estimate, EstimateError> {
        estimate_chunked(
            make_estimator,
            |chunk| self.source(chunk),
            self.samples,
            self.chunk_size,
        )
    }

    /// The same on rayon's threads: `estimate_parallel`.
    pub fn reference_parallel(&self) -> Result<Estimate, EstimateError> {
        estimate_parallel(
            make_estimator,
            |chunk| self.source(chunk),
            self.samples,
            self.chunk_size,
        )
    }
}

/// A randomized QMC run: `replicates` Owen-scrambled Sobol point sets of `points` points.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RqmcProblem {
    /// The number of independent scrambles R.
    pub replicates: u64,
    /// Points per replicate, at most `mc_qmc::SOBOL_POINTS` (2³²).
    pub points: u64,
    /// The seed the scrambles are derived from.
    pub seed: u64,
}

impl RqmcProblem {
    /// Replicate `replicate`'s source: the Owen scramble with seed `mix64(seed) ^ replicate`.
    pub fn source(&self, replicate: u64) -> Sequence<Sobol> {
        Sequence::strict(Sobol::new(
            SobolScramble::Owen,
            mc_rng::mix64(self.seed) ^ replicate,
        ))
    }

    /// Replicate `replicate`'s accumulator of its `points` terms, as `replicated` builds it.
    pub fn replicate_state(&self, replicate: u64) -> Accumulator {
        let mut accumulator = Accumulator::new();
        make_estimator().accumulate(
            &mut self.source(replicate),
            0,
            self.points,
            &mut accumulator,
        );
        accumulator
    }

    /// The one-process reference: `replicated_with_diagnostics` under the default policy.
    pub fn reference(&self) -> Result<ReplicatedEstimate, EstimateError> {
        replicated_with_diagnostics(
            &mut make_estimator(),
            |replicate| self.source(replicate),
            self.replicates,
            self.points,
            NonFinitePolicy::Reject,
        )
    }
}
