//! How rank 0 turns the gathered per-item accumulators into the one-process estimate.
//!
//! `Accumulator::merge` is not associative in floating point, so per-rank partial sums merged
//! in a tree would differ from one process in the last bits. Rank 0 therefore receives every
//! item's own accumulator (its serialized state, exact bit for bit) and folds them in item
//! order, the fold the one-process functions do:
//!
//! - plain MC: `total.merge(chunk)` for chunk 0, 1, 2, … from an empty total, then
//!   `total.to_estimate()`, which is `estimate_chunked`'s loop ([`crate::distributed_mc`]);
//! - RQMC: the replicates' accumulators are replayed through `replicated_with_diagnostics`
//!   itself ([`replay_replicates`]), so the replicate means, the t-interval and the skewness
//!   come from the library's own code.

use mc_core::UniformSource;
use mc_estimate::{
    Accumulator, EstimateError, Estimator, NonFinitePolicy, ReplicatedEstimate,
    replicated_with_diagnostics,
};

use crate::DistributedError;

/// Serializes accumulators (in mc-estimate's exact-float JSON form, which round-trips every
/// field bit for bit).
pub fn encode(states: &[Accumulator]) -> Result<Vec<u8>, DistributedError> {
    serde_json::to_vec(states).map_err(|error| DistributedError::Encode {
        message: error.to_string(),
    })
}

/// Reads what [`encode`] wrote on rank `rank`.
pub fn decode(bytes: &[u8], rank: u64) -> Result<Vec<Accumulator>, DistributedError> {
    serde_json::from_slice(bytes).map_err(|error| DistributedError::Decode {
        rank,
        message: error.to_string(),
    })
}

/// Puts one wave's gathered accumulators back in item order: `per_rank[r]` holds rank r's
/// items of `wave` in increasing order (see [`crate::partition::items_of_rank`]). Errors if a
/// rank sent a different number of accumulators than it owns.
pub fn assemble(
    wave: core::ops::Range<u64>,
    per_rank: Vec<Vec<Accumulator>>,
) -> Result<Vec<Accumulator>, DistributedError> {
    let ranks = per_rank.len() as u64;
    for (rank, states) in per_rank.iter().enumerate() {
        let expected = crate::partition::items_of_rank(wave.clone(), ranks, rank as u64).count();
        if states.len() != expected {
            return Err(DistributedError::WrongCount {
                rank: rank as u64,
                expected: expected as u64,
                received: states.len() as u64,
            });
        }
    }
    let mut iterators: Vec<_> = per_rank.into_iter().map(Vec::into_iter).collect();
    Ok(wave
        .map(|item| {
            let owner = crate::partition::owner(item, ranks) as usize;
            // The counts were checked above, so every owner has its next item.
            iterators[owner].next().unwrap_or_default()
        })
        .collect())
}

/// Replays recorded replicate accumulators: replicate r's `accumulate` merges `states[r]` into
/// the (empty) accumulator it is given, which reproduces it exactly (merging into an empty
/// accumulator gives the same moments and counts).
struct Replay<'a> {
    states: core::slice::Iter<'a, Accumulator>,
}

impl Estimator<f64> for Replay<'_> {
    fn accumulate<S: UniformSource<f64> + ?Sized>(
        &mut self,
        _source: &mut S,
        _first_index: u64,
        _count: u64,
        into: &mut Accumulator,
    ) {
        if let Some(state) = self.states.next() {
            into.merge(state);
        }
    }
}

/// A source that is never drawn from: the replay ignores its source.
struct Unused;

impl UniformSource<f64> for Unused {
    fn start_sample(&mut self, _index: u64) {}
    fn next_1d(&mut self) -> f64 {
        f64::NAN
    }
}

/// The replicated (RQMC) estimate from every replicate's accumulator, in replicate order, by
/// `replicated_with_diagnostics` itself, with `points` the points per replicate that were run.
pub fn replay_replicates(
    states: &[Accumulator],
    points: u64,
) -> Result<ReplicatedEstimate, EstimateError> {
    replicated_with_diagnostics(
        &mut Replay {
            states: states.iter(),
        },
        |_| Unused,
        states.len() as u64,
        points,
        NonFinitePolicy::Reject,
    )
}
