//! Monte Carlo estimates sharded over MPI ranks, bit-identical to one process.
//!
//! The samples of an estimate are cut into chunks (or, for randomized QMC, into replicates),
//! each addressable on its own: chunk c draws from the stream `(seed, c)` and numbers its
//! samples from c·chunk_size; replicate r is the Owen scramble `mix64(seed) ^ r` of the Sobol
//! points `0..points`, taken by index. So any rank can compute any item, and:
//!
//! - [`partition`]: item c is computed on rank `c mod ranks` (round robin; ranks with no item
//!   are fine);
//! - [`engine`]: rank 0 gathers every item's serialized [`Accumulator`] (in waves, to bound
//!   its memory) and receives them in item order;
//! - [`merge`]: rank 0 folds them exactly as the one-process functions do (`estimate_chunked`'s
//!   left fold; the library's `replicated_with_diagnostics` replayed on the replicates), so the
//!   estimate is bit-identical for every number of ranks;
//! - [`problem`]: the integral the binary estimates and its one-process references;
//! - [`check`]: the self-check the binary's `--check` runs; [`cli`]: its command line.
//!
//! [`simulate_mc`] and [`simulate_rqmc`] run the same partition, wire format and fold in one
//! process without MPI, for tests.
#![forbid(unsafe_code)]

pub mod check;
pub mod cli;
pub mod engine;
pub mod merge;
pub mod partition;
pub mod problem;

use core::fmt;

use mc_estimate::{Accumulator, EstimateError, ReplicatedEstimate};
use mpi::traits::Communicator;

use crate::problem::{McProblem, RqmcProblem};

/// What can go wrong in a distributed run (beyond MPI itself, which aborts the job).
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum DistributedError {
    /// A rank's accumulators could not be serialized.
    Encode {
        /// The serializer's message.
        message: String,
    },
    /// Rank 0 could not read what rank `rank` sent.
    Decode {
        /// The sending rank.
        rank: u64,
        /// The parser's message.
        message: String,
    },
    /// Rank `rank` sent `received` accumulators for a wave in which it owns `expected`.
    WrongCount {
        /// The sending rank.
        rank: u64,
        /// The number of items the rank owns in the wave.
        expected: u64,
        /// The number it sent.
        received: u64,
    },
    /// The serialized accumulators of one wave exceed MPI's `int` byte count.
    WaveTooLarge {
        /// The wave's items.
        wave: core::ops::Range<u64>,
    },
    /// Chunks of 0 samples were asked for.
    ZeroChunkSize,
    /// The estimator rejected the problem.
    Estimate(EstimateError),
}

impl fmt::Display for DistributedError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Encode { message } => write!(f, "could not serialize accumulators: {message}"),
            Self::Decode { rank, message } => {
                write!(
                    f,
                    "could not read the accumulators rank {rank} sent: {message}"
                )
            }
            Self::WrongCount {
                rank,
                expected,
                received,
            } => write!(
                f,
                "rank {rank} sent {received} accumulators for a wave in which it owns {expected}"
            ),
            Self::WaveTooLarge { wave } => write!(
                f,
                "the accumulators of items {}..{} exceed 2³¹ − 1 bytes",
                wave.start, wave.end
            ),
            Self::ZeroChunkSize => write!(f, "`chunk_size` = 0: must be at least 1"),
            Self::Estimate(error) => write!(f, "{error}"),
        }
    }
}

impl std::error::Error for DistributedError {}

impl From<EstimateError> for DistributedError {
    fn from(error: EstimateError) -> Self {
        Self::Estimate(error)
    }
}

/// Plain MC over the ranks of `comm`: on rank 0 the merged accumulator of every chunk (its
/// `estimate()` is `estimate_chunked`'s, bit for bit), `None` elsewhere. Collective: every
/// rank calls it with the same problem.
pub fn distributed_mc<C: Communicator>(
    comm: &C,
    problem: &McProblem,
) -> Result<Option<Accumulator>, DistributedError> {
    if problem.chunk_size == 0 {
        return Err(DistributedError::ZeroChunkSize);
    }
    let mut total = Accumulator::new();
    let is_root = engine::run_items(
        comm,
        problem.chunks(),
        |chunk| problem.chunk_state(chunk),
        |state| total.merge(&state),
    )?;
    Ok(is_root.then_some(total))
}

/// RQMC over the ranks of `comm`: on rank 0 the replicated estimate (equal to
/// `replicated_with_diagnostics` in one process, bit for bit), `None` elsewhere. Collective.
pub fn distributed_rqmc<C: Communicator>(
    comm: &C,
    problem: &RqmcProblem,
) -> Result<Option<ReplicatedEstimate>, DistributedError> {
    let mut states = Vec::new();
    let is_root = engine::run_items(
        comm,
        problem.replicates,
        |replicate| problem.replicate_state(replicate),
        |state| states.push(state),
    )?;
    if !is_root {
        return Ok(None);
    }
    Ok(Some(merge::replay_replicates(&states, problem.points)?))
}

/// [`distributed_mc`] as it would run on `ranks` ranks, in one process without MPI.
pub fn simulate_mc(problem: &McProblem, ranks: u64) -> Result<Accumulator, DistributedError> {
    if problem.chunk_size == 0 {
        return Err(DistributedError::ZeroChunkSize);
    }
    let mut total = Accumulator::new();
    engine::simulate_items(
        ranks,
        problem.chunks(),
        |chunk| problem.chunk_state(chunk),
        |state| total.merge(&state),
    )?;
    Ok(total)
}

/// [`distributed_rqmc`] as it would run on `ranks` ranks, in one process without MPI.
pub fn simulate_rqmc(
    problem: &RqmcProblem,
    ranks: u64,
) -> Result<ReplicatedEstimate, DistributedError> {
    let mut states = Vec::new();
    engine::simulate_items(
        ranks,
        problem.replicates,
        |replicate| problem.replicate_state(replicate),
        |state| states.push(state),
    )?;
    Ok(merge::replay_replicates(&states, problem.points)?)
}
