//! Multi-threaded runs that are bit-identical for any number of threads.
//!
//! The samples are cut into fixed chunks; chunk c gets its own estimator and its own source
//! (for example [`mc_rng::Pcg32::from_seed_and_index`]`(seed, c)`), starts at sample index
//! c·chunk_size, and the chunk accumulators are merged in chunk order. Which thread ran which
//! chunk cannot change a bit of the result, so [`estimate_chunked`] on one thread and
//! [`estimate_parallel`] on many agree exactly.

use mc_core::{Float, UniformSource};
use rayon::prelude::*;

use crate::{Accumulator, Estimate, EstimateError, Estimator};

fn chunk_accumulator<F, E, S>(
    make_estimator: &(impl Fn() -> E + Sync),
    make_source: &(impl Fn(u64) -> S + Sync),
    samples: u64,
    chunk_size: u64,
    chunk: u64,
) -> Accumulator
where
    F: Float,
    E: Estimator<F>,
    S: UniformSource<F>,
{
    let first = chunk * chunk_size;
    let count = chunk_size.min(samples - first);
    let mut estimator = make_estimator();
    let mut source = make_source(chunk);
    let mut accumulator = Accumulator::new();
    estimator.accumulate(&mut source, first, count, &mut accumulator);
    accumulator
}

/// The most chunks whose partial results are held at once by [`estimate_parallel`].
const WAVE: u64 = 1 << 12;

/// The number of chunks; an error for chunks of 0 samples. Zero samples make zero chunks, and
/// the estimate of 0 samples (value 0, variance +∞), as `estimate(source, 0)` gives everywhere.
fn check(samples: u64, chunk_size: u64) -> Result<u64, EstimateError> {
    if chunk_size == 0 {
        return Err(EstimateError::ZeroCount {
            what: "samples per chunk",
        });
    }
    Ok(samples.div_ceil(chunk_size))
}

/// The chunked estimate on the current thread: the reference [`estimate_parallel`] matches.
pub fn estimate_chunked<F, E, S>(
    make_estimator: impl Fn() -> E + Sync,
    make_source: impl Fn(u64) -> S + Sync,
    samples: u64,
    chunk_size: u64,
) -> Result<Estimate, EstimateError>
where
    F: Float,
    E: Estimator<F>,
    S: UniformSource<F>,
{
    let chunks = check(samples, chunk_size)?;
    let mut total = Accumulator::new();
    for chunk in 0..chunks {
        total.merge(&chunk_accumulator(
            &make_estimator,
            &make_source,
            samples,
            chunk_size,
            chunk,
        ));
    }
    Ok(total.to_estimate())
}

/// The same estimate as [`estimate_chunked`], bit for bit, with chunks spread over rayon's
/// thread pool.
///
/// ```
/// use mc_estimate::parallel::{estimate_chunked, estimate_parallel};
/// use mc_estimate::UniformInterval;
/// use mc_rng::Pcg32;
/// let make = || UniformInterval::new(0.0f64, 1.0, |x: f64| x.sin()).unwrap();
/// let source = |chunk| Pcg32::from_seed_and_index(42, chunk);
/// let parallel = estimate_parallel(make, source, 100_000, 4096).unwrap();
/// let serial = estimate_chunked(make, source, 100_000, 4096).unwrap();
/// assert_eq!(parallel, serial);
/// ```
pub fn estimate_parallel<F, E, S>(
    make_estimator: impl Fn() -> E + Sync,
    make_source: impl Fn(u64) -> S + Sync,
    samples: u64,
    chunk_size: u64,
) -> Result<Estimate, EstimateError>
where
    F: Float,
    E: Estimator<F>,
    S: UniformSource<F>,
{
    let chunks = check(samples, chunk_size)?;
    let mut total = Accumulator::new();
    let mut partials = std::vec::Vec::new();
    let mut first_chunk = 0u64;
    // Waves of at most WAVE chunks bound the memory held for partial results (and keep the
    // chunk numbers of a wave within usize); each wave's partials are merged in chunk order,
    // so the result is the serial left fold of estimate_chunked whatever ran where.
    while first_chunk < chunks {
        let wave = (chunks - first_chunk).min(WAVE);
        // Small rayon jobs: by default rayon stops splitting after about log₂(threads)
        // halvings and runs the rest of each piece sequentially, where no idle thread can
        // steal from it, so a thread slowed down near the end (another process, a late
        // wake-up) holds up to a quarter of the chunks while the others wait. Pieces of at
        // most 1/64 of a thread's share (one chunk when there are few) leave the others
        // everything but the piece in progress, and keep the cost of a job negligible
        // when there are many small chunks.
        let piece = (wave as usize / (rayon::current_num_threads() * 64)).max(1);
        (0..wave as usize)
            .into_par_iter()
            .with_max_len(piece)
            .map(|offset| {
                let chunk = first_chunk + offset as u64;
                chunk_accumulator(&make_estimator, &make_source, samples, chunk_size, chunk)
            })
            .collect_into_vec(&mut partials);
        for partial in &partials {
            total.merge(partial);
        }
        first_chunk += wave;
    }
    Ok(total.to_estimate())
}
