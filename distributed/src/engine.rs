//! Running work items over MPI ranks, and the same without MPI for tests.
//!
//! Each wave ([`crate::partition::wave_bounds`]): every rank computes the accumulators of its
//! items of the wave ([`crate::partition::items_of_rank`]), serializes them, and rank 0
//! gathers all of them (`MPI_Gather` of the byte counts, `MPI_Gatherv` of the bytes), puts
//! them back in item order and hands them to the caller one by one.

use mc_estimate::Accumulator;
use mpi::Count;
use mpi::datatype::PartitionMut;
use mpi::traits::{Communicator, Root};

use crate::DistributedError;
use crate::merge::{assemble, decode, encode};
use crate::partition::{items_of_rank, wave_bounds};

/// Runs `items` work items on the ranks of `comm`: rank `c mod size` calls `compute(c)`, and on
/// rank 0 `consume` receives every item's accumulator in item order 0, 1, 2, …. Returns
/// whether this rank is rank 0 (the one that consumed). Collective: every rank must call it
/// with the same `items`. Errors (a rank's bytes unreadable, a wrong count) are found on
/// rank 0, which still completes every gather, stops consuming and returns the first one.
pub fn run_items<C: Communicator>(
    comm: &C,
    items: u64,
    compute: impl Fn(u64) -> Accumulator,
    mut consume: impl FnMut(Accumulator),
) -> Result<bool, DistributedError> {
    let ranks = comm.size() as u64;
    let rank = comm.rank() as u64;
    let root = comm.process_at_rank(0);
    let mut failure = None;
    for wave in wave_bounds(items, ranks) {
        let states: Vec<Accumulator> = items_of_rank(wave.clone(), ranks, rank)
            .map(&compute)
            .collect();
        // On an encoding failure (not expected: accumulators always serialize) the rank sends
        // nothing, so that the collective still completes, and rank 0 reports a wrong count.
        let bytes = encode(&states).unwrap_or_default();
        let (length, bytes) = match Count::try_from(bytes.len()) {
            Ok(length) => (length, &bytes[..]),
            Err(_) => (0, &[][..]),
        };
        if rank != 0 {
            root.gather_into(&length);
            root.gather_varcount_into(bytes);
            continue;
        }
        let mut lengths = vec![0 as Count; ranks as usize];
        root.gather_into_root(&length, &mut lengths[..]);
        let mut displacements = Vec::with_capacity(lengths.len());
        let mut total: Count = 0;
        for &length in &lengths {
            displacements.push(total);
            match total.checked_add(length) {
                Some(sum) => total = sum,
                None => {
                    // The other ranks are already sending: a Gatherv that cannot hold them
                    // cannot be posted, so the job ends here. Unreachable while a wave's
                    // accumulators (ITEMS_PER_WAVE of about 220 bytes) fit in 2³¹ − 1 bytes.
                    eprintln!(
                        "mc-distributed: {}",
                        DistributedError::WaveTooLarge { wave }
                    );
                    comm.abort(1);
                }
            }
        }
        let mut buffer = vec![0u8; total as usize];
        {
            let mut partition =
                PartitionMut::new(&mut buffer[..], &lengths[..], &displacements[..]);
            root.gather_varcount_into_root(bytes, &mut partition);
        }
        // After a failure rank 0 keeps taking part in the gathers, so that no rank is left
        // waiting in one, and reports the first failure at the end.
        if failure.is_some() {
            continue;
        }
        let per_rank = lengths
            .iter()
            .zip(&displacements)
            .enumerate()
            .map(|(rank, (&length, &start))| {
                let start = start as usize;
                decode(&buffer[start..start + length as usize], rank as u64)
            })
            .collect::<Result<Vec<_>, _>>();
        match per_rank.and_then(|per_rank| assemble(wave, per_rank)) {
            Ok(states) => states.into_iter().for_each(&mut consume),
            Err(error) => failure = Some(error),
        }
    }
    match failure {
        Some(error) => Err(error),
        None => Ok(rank == 0),
    }
}

/// What [`run_items`] does on `ranks` ranks, in one process and without MPI: each simulated
/// rank computes its items of each wave, they are serialized and read back, put in item order
/// and consumed. The same partition, wire format and reassembly, only the transport missing.
pub fn simulate_items(
    ranks: u64,
    items: u64,
    compute: impl Fn(u64) -> Accumulator,
    mut consume: impl FnMut(Accumulator),
) -> Result<(), DistributedError> {
    let ranks = ranks.max(1);
    for wave in wave_bounds(items, ranks) {
        let per_rank = (0..ranks)
            .map(|rank| {
                let states: Vec<Accumulator> = items_of_rank(wave.clone(), ranks, rank)
                    .map(&compute)
                    .collect();
                decode(&encode(&states)?, rank)
            })
            .collect::<Result<Vec<_>, _>>()?;
        assemble(wave, per_rank)?.into_iter().for_each(&mut consume);
    }
    Ok(())
}
